"""The plan a subgoal comes from, and the rule that says when to plan again."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class ActivePlan:
    """What the current subgoal was made from: S and G, the first action and the state after it
    (G_sub), the atoms of S that G_sub keeps, the grounded subgoal and its slot mask (the slots the
    reward tests). ``action`` is None when the subgoal is the final goal (G holds, or no plan was
    found); ``length`` is -1 without a plan."""

    state: frozenset[str]
    goal: frozenset[str]
    action: str | None
    sub_state: frozenset[str]
    subgoal: np.ndarray
    mask: np.ndarray
    length: int

    @property
    def pursuing(self) -> bool:
        return self.action is not None

    @property
    def found(self) -> bool:
        return self.length >= 0

    @property
    def kept(self) -> frozenset[str]:
        return self.state & self.sub_state


class ReplanRule:
    """Plan again after a step whose S differs from the plan's, once the plan's first action is over
    (the seed paper's monitor): its effects G_sub hold, its subgoal is reached, or an atom it should
    keep was lost; or when the env's goal changed, or the subgoal is the final goal and S changed.

    ``patience``: a change of S that would re-plan does so only once it has lasted more than this
    many steps in a row (a reached subgoal or a new goal re-plan at once), so an atom that flickers
    under observation noise does not throw the action under way over. Walking away from an atom
    the action consumes (a room's centre, leaving for its door) is no reason to re-plan.
    """

    def __init__(self, patience: int = 0):
        whole = isinstance(patience, (int, np.integer)) and not isinstance(patience, bool)
        if not whole or patience < 0:
            raise ValueError(f"replan_patience must be >= 0 and a whole number of steps, got {patience!r}")
        self.patience = int(patience)
        self._unsettled = 0

    def reset(self) -> None:
        self._unsettled = 0

    def __call__(self, plan: ActivePlan, state: frozenset[str], reached: bool, goal_changed: bool) -> bool:
        if goal_changed or (reached and plan.pursuing and state != plan.state):
            self._unsettled = 0
            return True
        over = state != plan.state and (not plan.pursuing or plan.sub_state <= state or not plan.kept <= state)
        self._unsettled = self._unsettled + 1 if over else 0
        if self._unsettled > self.patience:
            self._unsettled = 0
            return True
        return False
