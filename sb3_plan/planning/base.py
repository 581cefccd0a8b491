"""What every planner returns and raises."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

State = frozenset[str]


@dataclass(frozen=True)
class Plan:
    """A sequence of actions and the abstract states it passes through.

    ``states[0]`` is the start state and ``states[i + 1]`` the state after ``actions[i]``, so the
    high-level subgoal G_sub of the paper is ``states[1]``.
    """

    actions: tuple[str, ...]
    states: tuple[State, ...]

    def __len__(self) -> int:
        return len(self.actions)

    @property
    def next_state(self) -> State:
        """G_sub: the state after the first action (the start state for an empty plan)."""
        return self.states[1] if self.actions else self.states[0]


class Planner(Protocol):
    def plan(self, state: State, goal: State) -> Plan | None:
        """An (optimal where the search allows) plan from ``state`` to ``goal``; None if none exists.

        Raises :class:`SearchLimitReached` when the node or time limit ends the search first.
        """


class PDDLError(ValueError):
    """A PDDL domain that does not parse, or that does not declare the atoms bound to it."""


class NoPlanError(RuntimeError):
    """No plan reaches the goal atoms from the current atoms."""


class SearchLimitReached(RuntimeError):
    """The planner's node or time limit ended the search before it found or ruled out a plan."""
