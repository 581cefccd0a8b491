"""A plan cache keyed by (S, G), one per wrapper instance (no global state)."""

from __future__ import annotations

from collections import OrderedDict

from sb3_plan.planning.base import Plan, Planner, State


class CachedPlanner:
    """Wraps a planner; remembers each (S, G)'s plan (or its absence), least recently used first out.

    Search-limit failures are not cached: a later call may have more luck with a faster machine.
    """

    def __init__(self, planner: Planner, max_entries: int = 100_000):
        self.planner = planner
        self.max_entries = max_entries
        self.hits = 0
        self.misses = 0
        self._plans: OrderedDict[tuple[State, State], Plan | None] = OrderedDict()

    def plan(self, state: State, goal: State) -> Plan | None:
        key = (frozenset(state), frozenset(goal))
        if key in self._plans:
            self.hits += 1
            self._plans.move_to_end(key)
            return self._plans[key]
        self.misses += 1
        plan = self.planner.plan(*key)
        self._plans[key] = plan
        if len(self._plans) > self.max_entries:
            self._plans.popitem(last=False)
        return plan

    def __len__(self) -> int:
        return len(self._plans)

    @property
    def hit_rate(self) -> float:
        calls = self.hits + self.misses
        return self.hits / calls if calls else 0.0
