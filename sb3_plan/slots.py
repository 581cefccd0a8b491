"""Named slots: the goal vector the planner reasons about.

A slot is one chunk of the wrapper's goal vector (the gripper, a block, the rake tip, a torso),
xyz by default, xy for a point mass on a plane.
Each slot says where its current value is read from in the env's observation dict and, when the
env's own goal constrains it, where its final-goal value is read from.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
from gymnasium import spaces

SLOT_DIM = 3
OBS_KEYS = ("observation", "achieved_goal", "desired_goal")


@dataclass(frozen=True)
class Slot:
    """One named chunk of the goal vector (3 values unless ``dim`` says otherwise).

    Args:
        name: unique name, used by predicates (``"gripper"``, ``"o1"``).
        read_from: ``(key, start)``: the slot's current value is ``obs[key][start:start + dim]``.
        goal_from: ``(key, start)`` of the slot's final-goal value, normally in
            ``desired_goal``; ``None`` when the env's goal leaves the slot free (the gripper in
            FetchPickAndPlace). Predicates on a free slot are never goal atoms, and no predicate
            should read a free slot's final goal (it is only the slot's current value).
        threshold: reach tolerance of the sparse reward for this slot (Euclidean, metres).
        dim: number of values (3: xyz; 2: xy).
    """

    name: str
    read_from: tuple[str, int]
    goal_from: tuple[str, int] | None
    threshold: float
    dim: int = SLOT_DIM

    def __post_init__(self) -> None:
        for what, where in (("read_from", self.read_from), ("goal_from", self.goal_from)):
            if where is None:
                continue
            key, start = where
            if key not in OBS_KEYS:
                raise ValueError(
                    f"slot {self.name!r}: {what} key {key!r} is not one of {OBS_KEYS}; "
                    f"name the observation entry the slot is read from"
                )
            if not isinstance(start, (int, np.integer)) or start < 0:
                raise ValueError(f"slot {self.name!r}: {what} start must be an int >= 0, got {start!r}")
        if not (isinstance(self.dim, (int, np.integer)) and self.dim >= 1):
            raise ValueError(f"slot {self.name!r}: dim must be an int >= 1, got {self.dim!r}")
        if not self.threshold > 0:
            raise ValueError(f"slot {self.name!r}: threshold must be > 0, got {self.threshold!r}")


class SlotLayout:
    """The ordered slots of a domain and the vector operations on them.

    Goal vectors have shape ``(..., k)`` with k the sum of the slots' dims, slots in order.
    """

    def __init__(self, slots: Sequence[Slot]):
        names = [s.name for s in slots]
        if not slots:
            raise ValueError("a slot layout needs at least one slot")
        duplicates = sorted({n for n in names if names.count(n) > 1})
        if duplicates:
            raise ValueError(f"slot names must be unique; repeated: {duplicates}")
        self.slots = tuple(slots)
        self.names = tuple(names)
        self._index = {n: i for i, n in enumerate(names)}
        self.thresholds = np.array([s.threshold for s in slots], dtype=np.float64)
        self.offsets = np.cumsum([0] + [s.dim for s in slots])
        self._slices = {s.name: slice(int(a), int(a) + s.dim) for s, a in zip(slots, self.offsets)}

    @property
    def dim(self) -> int:
        return int(self.offsets[-1])

    def slot(self, name: str) -> Slot:
        return self.slots[self._index_of(name)]

    def index(self, name: str) -> slice:
        """The slice of slot ``name`` in a goal vector."""
        self._index_of(name)
        return self._slices[name]

    def _index_of(self, name: str) -> int:
        if name not in self._index:
            raise KeyError(f"unknown slot {name!r}; the layout has slots {list(self.names)}")
        return self._index[name]

    def validate_against(self, observation_space: spaces.Dict) -> None:
        """Raise if a slot reads past the end of (or from a missing key of) the env's space, or if
        the env's desired goal has values that no slot reads (a domain of fewer objects than the env)."""
        for slot in self.slots:
            for what, where in (("read_from", slot.read_from), ("goal_from", slot.goal_from)):
                if where is None:
                    continue
                key, start = where
                if key not in observation_space.spaces:
                    raise ValueError(f"slot {slot.name!r}: the env's observation has no key {key!r}")
                size = int(np.prod(observation_space[key].shape))
                if start + slot.dim > size:
                    raise ValueError(
                        f"slot {slot.name!r}: {what}={where} needs {key}[{start}:{start + slot.dim}] "
                        f"but {key} has only {size} values; fix the slot's start index"
                    )
        read = {i for s in self.slots if s.goal_from and s.goal_from[0] == "desired_goal"
                for i in range(s.goal_from[1], s.goal_from[1] + s.dim)}  # fmt: skip
        if read and "desired_goal" in observation_space.spaces:
            unread = sorted(set(range(int(np.prod(observation_space["desired_goal"].shape)))) - read)
            if unread:
                raise ValueError(
                    f"no slot reads the env's desired_goal values {unread} (slots {list(self.names)}): the domain "
                    "has fewer objects than the env, or a slot's goal_from is off. Build the domain for this env "
                    "(e.g. blocks.domain(n_blocks=2, gripper_in_goal=True) on FetchStack2)"
                )

    def read(self, obs: Mapping[str, np.ndarray]) -> np.ndarray:
        """The achieved slot vector of one env observation."""
        return np.concatenate(
            [
                np.asarray(obs[sl.read_from[0]], dtype=np.float64).ravel()[sl.read_from[1] : sl.read_from[1] + sl.dim]
                for sl in self.slots
            ]
        )

    def final_goal(self, obs: Mapping[str, np.ndarray], achieved: np.ndarray) -> np.ndarray:
        """The final-goal slot vector; free slots take their achieved value (they need not move)."""
        parts = []
        for slot in self.slots:
            if slot.goal_from is None:
                parts.append(achieved[self._slices[slot.name]])
            else:
                key, start = slot.goal_from
                parts.append(np.asarray(obs[key], dtype=np.float64).ravel()[start : start + slot.dim])
        return np.concatenate(parts)

    @property
    def masked_dim(self) -> int:
        """The size of a goal vector that carries its slot mask: the values, then one 0/1 per slot."""
        return self.dim + len(self.slots)

    def with_mask(self, values: np.ndarray, mask: np.ndarray) -> np.ndarray:
        """``values`` (k) and a slot mask (one bool per slot) as one masked goal vector."""
        return np.concatenate([values, np.asarray(mask, dtype=np.float64)])

    def split_mask(self, vectors: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Masked goal vectors ``(..., k + n_slots)`` -> values ``(..., k)`` and mask ``(..., n_slots)`` bools."""
        vectors = np.asarray(vectors)
        return vectors[..., : self.dim], vectors[..., self.dim :] > 0.5

    def slot_distances(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """Euclidean distance per slot, shape ``(..., n_slots)``."""
        diff = np.asarray(a, dtype=np.float64) - np.asarray(b, dtype=np.float64)
        return np.sqrt(np.add.reduceat(diff * diff, self.offsets[:-1], axis=-1))

    def reached(self, achieved: np.ndarray, desired: np.ndarray, mask: np.ndarray | None = None) -> np.ndarray:
        """True where every slot is within its threshold (the paper's max-of-chunks test); with a
        slot ``mask`` (bools, ``(..., n_slots)``), every slot it keeps."""
        within = self.slot_distances(achieved, desired) < self.thresholds
        return np.all(within if mask is None else within | ~np.asarray(mask, dtype=bool), axis=-1)


class SlotView:
    """Read slots of a ``(B, k)`` batch by name: ``view["o1"]`` is ``(B, 3)``.

    Predicate targets receive two views, of the subgoal being built and of the final goal.
    """

    def __init__(self, layout: SlotLayout, vectors: np.ndarray):
        self.layout = layout
        self.vectors = vectors

    def __getitem__(self, name: str) -> np.ndarray:
        return self.vectors[..., self.layout.index(name)]
