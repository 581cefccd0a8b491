"""Abstraction: continuous vectors to sets of true atoms (f_S and f_G, Eq. 2)."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from sb3_plan.predicates import AnyPredicate, Predicate
from sb3_plan.slots import SlotLayout


class Abstraction:
    """f_S and f_G over one domain's predicates.

    A slot is in one place: where several atoms on the same slot hold at once (two blocks side
    by side, the gripper between them, perceptual noise), only the atom whose target is nearest,
    relative to its threshold, is kept, and one that ``yields`` only where no other holds. Without
    this a state could hold ``(gripper_at o2)`` and ``(gripper_at o3)`` together, and no subgoal
    can ground both. An atom that ``shares_slot`` stands outside the rule, but one that yields
    gives way to it too.
    """

    def __init__(self, layout: SlotLayout, predicates: Sequence[AnyPredicate]):
        self.layout = layout
        self.predicates = list(predicates)
        self.atoms = [p.atom for p in self.predicates]
        self._groundable = [i for i, p in enumerate(self.predicates) if isinstance(p, Predicate)]
        self._regions = [i for i, p in enumerate(self.predicates) if not isinstance(p, Predicate)]
        by_slot: dict[str, list[int]] = {}
        sharing: dict[str, list[int]] = {}
        for i in self._groundable:
            slot = self.predicates[i].slot
            (sharing if self.predicates[i].shares_slot else by_slot).setdefault(slot, []).append(i)
        groups = [(group, sharing.get(slot, [])) for slot, group in by_slot.items() if len(group) > 1]
        self._slot_groups = [group for group, _ in groups]
        self._sharing = [shared for _, shared in groups]  # a yielding atom gives way to these too
        self._yielding = [np.array([self.predicates[i].yields for i in group]) for group in self._slot_groups]
        self._groundable_slot = np.array([layout.names.index(self.predicates[i].slot) for i in self._groundable])
        free = {s.name for s in layout.slots if s.goal_from is None}
        self._goal_eligible = [
            i
            for i, p in enumerate(self.predicates)
            if not (p.slot in free if isinstance(p, Predicate) else not p.in_goal)
        ]

    def ratios(self, achieved: np.ndarray, final_goal: np.ndarray) -> np.ndarray:
        """Distance / threshold of every groundable predicate, ``(B, n)``; region predicates get 0 or inf."""
        achieved = np.atleast_2d(np.asarray(achieved, dtype=np.float64))
        final_goal = np.atleast_2d(np.asarray(final_goal, dtype=np.float64))
        out = np.empty((achieved.shape[0], len(self.predicates)))
        for i in self._groundable:
            out[:, i] = self.predicates[i].ratio(self.layout, achieved, final_goal)
        for i in self._regions:
            out[:, i] = np.where(self.predicates[i].truth(self.layout, achieved, final_goal), 0.0, np.inf)
        return out

    def atoms_kept(self, achieved: np.ndarray, desired: np.ndarray, mask: np.ndarray | None = None) -> np.ndarray:
        """Shape ``(...)`` of the broadcast inputs less their last axis: every groundable atom that
        holds in ``desired`` (read as a state) holds in ``achieved``; with a slot ``mask``
        (``(..., n_slots)`` bools), only the atoms on the slots it keeps.

        A function of the vectors alone, so HER can relabel with it. Targets that read the
        final goal read ``desired`` instead: for those the test is the slot's reach test again.
        """
        lead = np.broadcast_shapes(np.shape(achieved), np.shape(desired))[:-1]
        return ~self._unkept(achieved, desired, mask).any(axis=1).reshape(lead)

    def atoms_missing(self, achieved: np.ndarray, desired: np.ndarray) -> list[str]:
        """The groundable atoms of one ``desired`` (read as a state) that ``achieved`` lacks: what
        :meth:`atoms_kept` finds missing, by name."""
        unkept = self._unkept(achieved, desired, None)[0]
        return [self.atoms[i] for i, missing in zip(self._groundable, unkept) if missing]

    def _unkept(self, achieved: np.ndarray, desired: np.ndarray, mask: np.ndarray | None) -> np.ndarray:
        """``(rows, n_groundable)``: the atoms that hold in ``desired`` (on the slots ``mask`` keeps)
        and not in ``achieved``, the inputs broadcast and flattened to rows."""
        lead = np.broadcast_shapes(np.shape(achieved), np.shape(desired))[:-1]
        rows = (-1, self.layout.dim)
        achieved, desired = (np.broadcast_to(v, (*lead, self.layout.dim)).reshape(rows) for v in (achieved, desired))
        wanted = self.ratios(desired, desired)[:, self._groundable] < 1.0
        if mask is not None:
            slots = np.broadcast_to(mask, (*lead, len(self.layout.names))).reshape(-1, len(self.layout.names))
            wanted &= slots[:, self._groundable_slot]
        held = self.ratios(achieved, desired)[:, self._groundable] < 1.0
        return wanted & ~held

    def truth(self, achieved: np.ndarray, final_goal: np.ndarray) -> np.ndarray:
        """Truth of every atom for a batch, ``(B, n)`` bools, one atom per slot at most."""
        ratios = self.ratios(achieved, final_goal)
        truth = ratios < 1.0
        for group, yielding, shared in zip(self._slot_groups, self._yielding, self._sharing):
            near = ratios[:, group]
            if yielding.any():  # a yielding atom gives way to any other that holds
                firm = ((near < 1.0) & ~yielding).any(axis=1, keepdims=True)
                if shared:
                    firm |= (ratios[:, shared] < 1.0).any(axis=1, keepdims=True)
                near = np.where(firm & yielding, np.inf, near)
            keep = np.zeros((len(truth), len(group)), dtype=bool)
            keep[np.arange(len(truth)), np.argmin(near, axis=1)] = True
            truth[:, group] &= keep
        return truth

    def state(self, achieved: np.ndarray, final_goal: np.ndarray) -> frozenset[str]:
        """f_S: the atoms that hold in one achieved slot vector."""
        row = self.truth(achieved, final_goal)[0]
        return frozenset(a for a, true in zip(self.atoms, row) if true)

    def goal(self, final_goal: np.ndarray) -> frozenset[str]:
        """f_G: the atoms that hold when the final goal is read as the achieved state.

        Predicates on a slot the env's goal leaves free are left out: their truth would be an
        accident of where that slot happens to be; so are region predicates marked ``in_goal=False``.
        """
        row = self.truth(final_goal, final_goal)[0]
        return frozenset(self.atoms[i] for i in self._goal_eligible if row[i])
