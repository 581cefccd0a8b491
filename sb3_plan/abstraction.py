"""Abstraction: continuous vectors to sets of true atoms (f_S and f_G, Eq. 2)."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from sb3_plan.predicates import AnyPredicate, Predicate
from sb3_plan.slots import SlotLayout


def truth_table(
    layout: SlotLayout, predicates: Sequence[AnyPredicate], achieved: np.ndarray, final_goal: np.ndarray
) -> np.ndarray:
    """Truth of every predicate for a batch: ``(B, k), (B, k) -> (B, n_predicates)`` bools."""
    achieved = np.atleast_2d(np.asarray(achieved, dtype=np.float64))
    final_goal = np.atleast_2d(np.asarray(final_goal, dtype=np.float64))
    return np.stack([p.truth(layout, achieved, final_goal) for p in predicates], axis=-1)


def abstract_state(
    layout: SlotLayout, predicates: Sequence[AnyPredicate], achieved: np.ndarray, final_goal: np.ndarray
) -> frozenset[str]:
    """f_S: the atoms that hold in one achieved slot vector."""
    row = truth_table(layout, predicates, achieved, final_goal)[0]
    return frozenset(p.atom for p, true in zip(predicates, row) if true)


def goal_atoms(layout: SlotLayout, predicates: Sequence[AnyPredicate], final_goal: np.ndarray) -> frozenset[str]:
    """f_G: the atoms that hold when the final goal is read as the achieved state.

    Predicates on a slot the env's goal leaves free are left out: their truth would be an
    accident of where that slot happens to be.
    """
    eligible = [p for p in predicates if not (isinstance(p, Predicate) and not layout.constrained[_slot_i(layout, p)])]
    if not eligible:
        return frozenset()
    return abstract_state(layout, eligible, final_goal, final_goal)


def _slot_i(layout: SlotLayout, predicate: Predicate) -> int:
    return layout.names.index(predicate.slot)
