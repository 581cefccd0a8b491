"""The plan a subgoal comes from, and the rule that says when to plan again."""

from __future__ import annotations

import re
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

    ``settle``: the action counts as done (its subgoal reached, or G_sub holding) only once that has
    lasted more than this many steps in a row, so a block carried through its target at speed is
    not let go there: the next subgoal starts from objects that have come to rest.
    ``settle_actions``: a regular expression; only the actions whose names it matches (``re.match``)
    settle, the others move on at once (None: every action). A gripper's reach need not rest
    before the grasp: settling it left a from-scratch agent hovering over the block
    (docs/results.md, session 17).
    """

    def __init__(self, patience: int = 0, settle: int = 0, settle_actions: str | None = None):
        for name, value in (("replan_patience", patience), ("settle_steps", settle)):
            whole = isinstance(value, (int, np.integer)) and not isinstance(value, bool)
            if not whole or value < 0:
                raise ValueError(f"{name} must be >= 0 and a whole number of steps, got {value!r}")
        self.patience, self.settle = int(patience), int(settle)
        try:
            self.settle_actions = None if settle_actions is None else re.compile(settle_actions)
        except (re.error, TypeError) as err:
            raise ValueError(
                f"settle_actions must be a regular expression or None, got {settle_actions!r}: {err}"
            ) from err
        self._run = 0

    def settles(self, action: str | None) -> int:
        """The steps ``action``'s done must outlast: ``settle``, or 0 where ``settle_actions`` leaves it out."""
        if self.settle_actions is None or (action is not None and self.settle_actions.match(action)):
            return self.settle
        return 0

    def reset(self) -> None:
        self._run = 0

    def __call__(self, plan: ActivePlan, state: frozenset[str], reached: bool, goal_changed: bool) -> bool:
        if goal_changed:
            self._run = 0
            return True
        changed = state != plan.state
        done = changed and plan.pursuing and (reached or plan.sub_state <= state)
        lost = changed and (not plan.pursuing or not plan.kept <= state)
        if done and reached:
            needed = self.settles(plan.action)
        elif done:
            needed = max(self.patience, self.settles(plan.action))
        elif lost:
            needed = self.patience
        else:
            self._run = 0
            return False
        self._run += 1
        if self._run > needed:
            self._run = 0
            return True
        return False
