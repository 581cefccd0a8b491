"""The pyperplan back end: parse and ground once, then search per (S, G)."""

from __future__ import annotations

import copy
import time
from collections.abc import Mapping
from typing import Literal

import numpy as np
from pyperplan import grounding
from pyperplan.heuristics.relaxation import hFFHeuristic
from pyperplan.pddl.errors import ParseError
from pyperplan.pddl.parser import Parser
from pyperplan.pddl.tree_visitor import SemanticError
from pyperplan.search import breadth_first_search, greedy_best_first_search
from pyperplan.task import Task

from sb3_plan.planning.base import PDDLError, Plan, SearchLimitReached, State
from sb3_plan.planning.strips import atom_parts

SearchName = Literal["bfs", "gbfs_ff"]


class _LimitedTask(Task):
    """A pyperplan Task that stops the search after ``max_nodes`` expansions or ``time_limit`` s."""

    def __init__(self, base: Task, state: State, goal: State, max_nodes: int, time_limit: float | None):
        super().__init__(base.name, base.facts, frozenset(state), frozenset(goal), base.operators)
        self.max_nodes = max_nodes
        self.deadline = None if time_limit is None else time.perf_counter() + time_limit
        self.expanded = 0

    def get_successor_states(self, state):
        self.expanded += 1
        if self.expanded > self.max_nodes:
            raise SearchLimitReached(f"search expanded more than {self.max_nodes} nodes")
        if self.deadline is not None and time.perf_counter() > self.deadline:
            raise SearchLimitReached("search ran past its time limit")
        return super().get_successor_states(state)


def _checked(search: str) -> SearchName:
    if search not in ("bfs", "gbfs_ff"):
        raise ValueError(f"search must be 'bfs' or 'gbfs_ff', got {search!r}")
    return search


def _ground_without_statics(problem) -> Task:
    """pyperplan's grounding, minus its static-fact pruning.

    pyperplan drops operators whose static preconditions are false in the problem's initial
    state. We ground once for every future initial state, so every operator must survive.
    """
    objects = dict(problem.objects)
    objects.update(problem.domain.constants)
    type_map = grounding._create_type_map(objects)
    operators = grounding._ground_actions(problem.domain.actions.values(), type_map, [], set())
    return Task(problem.name, frozenset(grounding._collect_facts(operators)), frozenset(), frozenset(), operators)


def _checked_limits(max_nodes: int, time_limit: float | None) -> tuple[int, float | None]:
    if isinstance(max_nodes, bool) or not isinstance(max_nodes, (int, np.integer)) or max_nodes <= 0:
        raise ValueError(
            f"max_nodes must be an int > 0 (node expansions before the search gives up), got {max_nodes!r}"
        )
    if time_limit is not None and not (isinstance(time_limit, (int, float)) and time_limit > 0):
        raise ValueError(f"time_limit must be > 0 seconds, or None for no limit; got {time_limit!r}")
    return int(max_nodes), time_limit


class PyperplanPlanner:
    """Plans over a STRIPS PDDL domain with pyperplan.

    Args:
        domain_pddl: the domain's PDDL text.
        source: where the text came from, named in error messages.
        complements: atom -> complement atom, from :class:`~sb3_plan.planning.StripsDomain`; the
            complements of the false atoms are added to each start state.
        search: ``"bfs"`` (breadth first, optimal plans) or ``"gbfs_ff"`` (greedy best first
            with h_FF: faster on large domains, plans not always shortest).
        max_nodes: expansions before :class:`SearchLimitReached`.
        time_limit: seconds before :class:`SearchLimitReached`; None for no limit.
    """

    def __init__(
        self,
        domain_pddl: str,
        source: str = "<generated domain>",
        complements: Mapping[str, str] | None = None,
        search: SearchName = "bfs",
        max_nodes: int = 100_000,
        time_limit: float | None = None,
    ):
        self.source = source
        self.search = _checked(search)
        self.max_nodes, self.time_limit = _checked_limits(max_nodes, time_limit)
        self.complements = dict(complements or {})
        self.task, domain = self._parse_and_ground(domain_pddl, source)
        self.predicates = {p.name: len(p.signature) for p in domain.predicates.values()}
        self.constants = frozenset(domain.constants)
        self.nodes_expanded = 0

    def configured(
        self, search: SearchName = "bfs", max_nodes: int = 100_000, time_limit: float | None = None
    ) -> PyperplanPlanner:
        """A planner with other search settings over the same parsed and grounded task."""
        planner = copy.copy(self)
        planner.search = _checked(search)
        planner.max_nodes, planner.time_limit = _checked_limits(max_nodes, time_limit)
        planner.nodes_expanded = 0
        return planner

    @staticmethod
    def _parse_and_ground(domain_pddl: str, source: str):
        parser = Parser(None)
        parser.domInput = domain_pddl
        try:
            domain = parser.parse_domain(read_from_file=False)
            parser.probInput = f"(define (problem sb3plan) (:domain {domain.name}) (:init) (:goal (and)))"
            problem = parser.parse_problem(domain, read_from_file=False)
        except (ParseError, SemanticError, ValueError, KeyError, AttributeError, StopIteration) as err:
            raise PDDLError(
                f"{source}: not a STRIPS PDDL domain pyperplan can read: {type(err).__name__}: {err}. "
                f"pyperplan takes :strips only (no negative preconditions, forall or conditional effects); "
                f"generate such a domain with sb3_plan.planning.StripsDomain, which compiles them away"
            ) from err
        return _ground_without_statics(problem), domain

    def check_atoms(self, atoms) -> None:
        """Raise :class:`PDDLError` naming every atom that is no grounding of a declared predicate."""
        unknown = []
        for atom in atoms:
            name, args = atom_parts(atom)
            if self.predicates.get(name) != len(args) or not set(args) <= self.constants:
                unknown.append(atom)
        if unknown:
            declared = sorted(f"{n}/{a}" for n, a in self.predicates.items())
            raise PDDLError(
                f"{self.source}: the predicate table binds atoms the domain does not declare: {sorted(unknown)}; "
                f"declared predicates (name/arity): {declared}, constants: {sorted(self.constants)}"
            )

    def plan(self, state: State, goal: State) -> Plan | None:
        start = frozenset(state) | {c for a, c in self.complements.items() if a not in state}
        task = _LimitedTask(self.task, start, goal, self.max_nodes, self.time_limit)
        try:
            if self.search == "bfs":
                operators = breadth_first_search(task)
            else:
                operators = greedy_best_first_search(task, hFFHeuristic(task))
        finally:
            self.nodes_expanded += task.expanded
        if operators is None:
            return None
        hidden = set(self.complements.values())
        states = [start]
        for op in operators:
            states.append(op.apply(states[-1]))
        return Plan(
            actions=tuple(op.name.strip("()") for op in operators),
            states=tuple(frozenset(s - hidden) for s in states),
        )
