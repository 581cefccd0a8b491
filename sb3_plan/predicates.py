"""Predicates: the link between a PDDL atom and the continuous goal vector (Eq. 1, 2).

A :class:`Predicate` is true when its slot in the achieved vector lies within ``threshold`` of its
target, and the target is a function of the (sub)goal vector and the final goal. A
:class:`RegionPredicate` (``in_room``) only has a truth test: it can be planned with but never
grounded. Every function takes ``(B, k)`` batches through :class:`~sb3_plan.slots.SlotView`.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from sb3_plan.slots import SlotLayout, SlotView

TargetFn = Callable[[SlotView, SlotView], np.ndarray]
"""``target(subgoal, final_goal) -> (B, slot dim)``: where the predicate wants its slot to be."""

RegionFn = Callable[[SlotView, SlotView], np.ndarray]
"""``holds(achieved, final_goal) -> (B,) bool``."""


@dataclass(frozen=True)
class Predicate:
    """A groundable atom: ``atom`` holds when ``|x[slot] - target(x, g)| < threshold``.

    ``threshold`` defaults to the slot's reward threshold. ``yields``: where an atom on the same
    slot that does not yield holds too, this one is false, however near (a gripper that carries
    a block over another is at the one it carries, not over the other; a block at rest is not held
    over another). ``shares_slot``: the atom holds beside the other atoms of its slot, outside the
    one-atom-per-slot rule, for an atom whose target agrees with theirs wherever both hold (a block
    at rest is at rest on its target too); the atoms that yield give way to it all the same.
    """

    atom: str
    slot: str
    target: TargetFn
    threshold: float | None = None
    yields: bool = False
    shares_slot: bool = False

    def __post_init__(self) -> None:
        if self.threshold is not None and not self.threshold > 0:  # NaN fails this too
            raise ValueError(f"predicate {self.atom!r}: threshold must be > 0 metres, got {self.threshold!r}")

    def resolved_threshold(self, layout: SlotLayout) -> float:
        if self.threshold is not None:
            return float(self.threshold)
        return float(layout.slot(self.slot).threshold)

    def target_of(self, layout: SlotLayout, subgoal: np.ndarray, final_goal: np.ndarray) -> np.ndarray:
        try:
            return np.asarray(self.target(SlotView(layout, subgoal), SlotView(layout, final_goal)), dtype=np.float64)
        except KeyError:
            raise
        except Exception as err:
            raise ValueError(
                f"predicate {self.atom!r}: its target function failed on (B, {layout.dim}) batches: "
                f"{type(err).__name__}: {err}. A target takes two SlotViews and returns (B, slot dim)"
            ) from err

    def ratio(self, layout: SlotLayout, achieved: np.ndarray, final_goal: np.ndarray) -> np.ndarray:
        """Distance of the slot from its target over the threshold: the atom holds where < 1."""
        diff = achieved[..., layout.index(self.slot)] - self.target_of(layout, achieved, final_goal)
        return np.sqrt((diff * diff).sum(axis=-1)) / self.resolved_threshold(layout)

    def truth(self, layout: SlotLayout, achieved: np.ndarray, final_goal: np.ndarray) -> np.ndarray:
        return self.ratio(layout, achieved, final_goal) < 1.0


@dataclass(frozen=True)
class RegionPredicate:
    """An atom with a truth test and no target (a region, a static fact about the goal).

    ``in_goal``: whether the atom belongs to f_G when it holds in the final goal. False for a
    region the goal implies and no action needs (a goal in a doorway lies in two rooms at once,
    and no plan could end in both).
    """

    atom: str
    holds: RegionFn
    in_goal: bool = True

    def truth(self, layout: SlotLayout, achieved: np.ndarray, final_goal: np.ndarray) -> np.ndarray:
        return np.asarray(self.holds(SlotView(layout, achieved), SlotView(layout, final_goal)), dtype=bool)


AnyPredicate = Predicate | RegionPredicate


def validate_predicates(layout: SlotLayout, predicates: list[AnyPredicate]) -> None:
    """Check names, slots and target shapes on a probe batch, so mistakes fail at construction."""
    atoms = [p.atom for p in predicates]
    repeated = sorted({a for a in atoms if atoms.count(a) > 1})
    if repeated:
        raise ValueError(f"each atom may be bound to one predicate; repeated: {repeated}")
    probe = np.random.default_rng(0).uniform(-1.0, 1.0, size=(2, layout.dim))
    for p in predicates:
        if isinstance(p, Predicate):
            if p.slot not in layout.names:
                raise ValueError(
                    f"predicate {p.atom!r} is on unknown slot {p.slot!r}; known slots: {list(layout.names)}"
                )
            try:
                target = p.target_of(layout, probe, probe)
            except KeyError as err:
                raise ValueError(f"predicate {p.atom!r}: its target reads an unknown slot: {err}") from err
            dim = layout.slot(p.slot).dim
            if target.shape != (2, dim):
                raise ValueError(
                    f"predicate {p.atom!r}: target must return shape (B, {dim}) for a (B, k) batch; "
                    f"got {target.shape} for B=2"
                )
        else:
            try:
                truth = p.truth(layout, probe, probe)
            except KeyError as err:
                raise ValueError(f"region predicate {p.atom!r} reads an unknown slot: {err}") from err
            if truth.shape != (2,):
                raise ValueError(f"region predicate {p.atom!r} must return shape (B,), got {truth.shape}")
