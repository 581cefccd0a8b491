"""Grounding f_subg (Algorithm 1): a set of atoms to a continuous subgoal vector."""

from __future__ import annotations

from collections.abc import Iterable, Mapping

import numpy as np

from sb3_plan.predicates import AnyPredicate, Predicate
from sb3_plan.slots import SlotLayout


class GroundingError(RuntimeError):
    """Algorithm 1 did not reach a fixed point: the named predicates keep moving their slots."""


def bound_slots(layout: SlotLayout, predicates: Mapping[str, AnyPredicate], atoms: Iterable[str]) -> np.ndarray:
    """One bool per slot: whether a groundable atom of ``atoms`` sets it (a free subgoal's mask).

    Raises ValueError when no atom sets any slot: such a subgoal would be reached in every state.
    """
    atoms = sorted(atoms)
    mask = np.zeros(len(layout.names), dtype=bool)
    for atom in atoms:
        predicate = predicates.get(atom)
        if isinstance(predicate, Predicate):
            mask[layout.names.index(predicate.slot)] = True
    if not mask.any():
        raise ValueError(
            f"the plan state {atoms} binds no slot (none of its atoms is a groundable Predicate), so a "
            "subgoal with free slots would hold in every state; give the action an effect on a slot, "
            "or use subgoal_slots='held'"
        )
    return mask


def ground_subgoal(
    layout: SlotLayout,
    predicates: Mapping[str, AnyPredicate],
    atoms: Iterable[str],
    achieved: np.ndarray,
    final_goal: np.ndarray,
) -> np.ndarray:
    """Start from ``achieved`` and apply the target of every groundable atom until nothing changes.

    Slots that no atom sets keep their current value. Region atoms are skipped (no target).
    An acyclic chain of n predicates settles within n + 1 passes; a cycle or two atoms that want
    one slot in different places never settles, and raises :class:`GroundingError`.
    """
    active = [predicates[a] for a in sorted(atoms) if isinstance(predicates.get(a), Predicate)]
    goal = np.asarray(final_goal, dtype=np.float64)[None]
    subgoal = np.array(achieved, dtype=np.float64)[None]
    for _ in range(len(active) + 1):
        moved = []
        for p in active:
            idx = layout.index(p.slot)
            value = p.target_of(layout, subgoal, goal)
            if not np.array_equal(subgoal[:, idx], value):
                moved.append(p.atom)
                subgoal[:, idx] = value
        if not moved:
            return subgoal[0]
    raise GroundingError(
        f"grounding did not converge after {len(active) + 1} passes over {len(active)} atoms; "
        f"still moving: {moved}. Two of them set the same slot to different places or their "
        f"targets depend on each other in a cycle: fix the domain so that no plan state holds both"
    )
