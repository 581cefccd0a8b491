"""Which values of a goal env's observation and goal vectors belong to which entity.

An object-centric policy (:class:`sb3_plan.extractors.EntityExtractor`) reads one token
per entity: the robot, and each object. An :class:`EntitySpec` declares where an entity's values
lie, once for any number of objects:

- ``observation``: the observation as consecutive groups ``(width, owner)``. ``owner`` is an
  entity's name (``"robot"``, ``"rake"``) or ``"*"``: the group repeats once per object, object
  after object (FetchPickAndPlace's block positions, then the relative positions, ...).
- ``goal``: the owner of each slot of the goal vectors, in order, ``"*"`` for one slot per object.
  A slot is xyz; an ``(owner, width)`` pair declares a slot of another width (FetchToolUse's
  fingers' opening, 1 value). Goal vectors that carry a slot mask after their values
  (``PlannerSubgoalWrapper(subgoal_slots="free")``) give each slot's owner its mask value too.

An observation that pads absent objects (:class:`sb3_plan.wrappers.ObjectCountMixture`) says which
objects are real in its ``object_mask`` key (:data:`OBJECT_MASK`): one value per object, 1 real, 0 padding.

The number of objects follows from the observation's size. A Fetch block task (FetchStack1-3,
FetchPickAndPlace) is ``"fetch_blocks"``: the same spec serves 1, 2 or 3 blocks; FetchToolUse
(robot, rake and block) is ``"fetch_tool_use"``, and ``"fetch_tool_use_grasp"`` with the tool-use domain's
finger slot (``tool_use.domain(grasp=True)``).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from gymnasium import spaces

REPEATED = "*"
OBJECT_MASK = "object_mask"  # the observation key of a padded layout: 1 for each real object, 0 for padding
SLOT = 3  # a goal slot's width unless the spec gives another


@dataclass(frozen=True)
class EntityLayout:
    """An :class:`EntitySpec` resolved for one observation space: per entity (named entities
    first, in order of appearance, then the repeated objects), its observation and goal indices."""

    names: tuple[str, ...]
    kinds: tuple[str, ...]  # the entity's name, or "*" for every repeated object (they share a kind)
    observation: tuple[np.ndarray, ...]
    goal: tuple[np.ndarray, ...]
    masked: bool = False  # whether the goals carry the slot mask after their values

    @property
    def n_objects(self) -> int:
        return sum(kind == REPEATED for kind in self.kinds)


@dataclass(frozen=True)
class EntitySpec:
    """Where each entity's values lie in the observation and goal vectors (module docstring)."""

    observation: tuple[tuple[int, str], ...]
    goal: tuple[str | tuple[str, int], ...]

    def __post_init__(self) -> None:
        object.__setattr__(self, "observation", tuple((int(w), str(o)) for w, o in self.observation))
        object.__setattr__(
            self, "goal", tuple(str(o) if isinstance(o, str) else (str(o[0]), int(o[1])) for o in self.goal)
        )
        if any(width <= 0 for width, _ in self.observation):
            raise ValueError(f"EntitySpec: every observation group needs a width > 0, got {self.observation}")
        if any(width <= 0 for _, width in self.goal_slots):
            raise ValueError(f"EntitySpec: every goal slot needs a width > 0, got {self.goal}")
        if not any(owner == REPEATED for _, owner in self.observation):
            raise ValueError("EntitySpec: no observation group is per object ('*'); an object-centric spec needs one")

    @property
    def goal_slots(self) -> tuple[tuple[str, int], ...]:
        """The goal's slots as ``(owner, width)`` pairs, ``"*"`` once for the objects' slot."""
        return tuple((o, SLOT) if isinstance(o, str) else o for o in self.goal)

    @classmethod
    def from_kwargs(cls, spec: EntitySpec | dict | str) -> EntitySpec:
        """An EntitySpec, a dict of its fields (as a YAML file writes it), or a name in :data:`SPECS`."""
        if isinstance(spec, EntitySpec):
            return spec
        if isinstance(spec, str):
            if spec not in SPECS:
                raise ValueError(f"unknown entity spec {spec!r}; known: {sorted(SPECS)}, or give the fields")
            return SPECS[spec]
        goal = tuple(o if isinstance(o, str) else tuple(o) for o in spec["goal"])
        return cls(observation=tuple(tuple(group) for group in spec["observation"]), goal=goal)

    def n_objects(self, observation_size: int) -> int:
        fixed = sum(width for width, owner in self.observation if owner != REPEATED)
        per_object = sum(width for width, owner in self.observation if owner == REPEATED)
        n, rest = divmod(observation_size - fixed, per_object)
        if n < 1 or rest:
            raise ValueError(
                f"an observation of {observation_size} values does not fit this entity spec: it needs "
                f"{fixed} + {per_object} x n values (n >= 1 objects). Check the env against the spec's groups"
            )
        return n

    def resolve(self, space: spaces.Dict) -> EntityLayout:
        """The layout of this spec in ``space`` (a goal env's Dict observation space)."""
        sizes = {key: int(np.prod(space[key].shape)) for key in ("observation", "achieved_goal", "desired_goal")}
        n = self.n_objects(sizes["observation"])
        named = list(dict.fromkeys(owner for _, owner in self.observation if owner != REPEATED))
        names = named + [f"object{i}" for i in range(n)]
        kinds = named + [REPEATED] * n
        obs: dict[str, list[int]] = {name: [] for name in names}
        at = 0
        for width, owner in self.observation:
            owners = [owner] if owner != REPEATED else [f"object{i}" for i in range(n)]
            for name in owners:
                obs[name] += range(at, at + width)
                at += width
        objects = names[len(named) :]
        slots = [(name, w) for o, w in self.goal_slots for name in ([o] if o != REPEATED else objects)]
        n_values, n_slots = sum(w for _, w in slots), len(slots)
        masked = sizes["achieved_goal"] == n_values + n_slots
        if sizes["achieved_goal"] not in (n_values, n_values + n_slots) or (
            sizes["achieved_goal"] != sizes["desired_goal"]
        ):
            raise ValueError(
                f"goals of {sizes['achieved_goal']} / {sizes['desired_goal']} values do not fit this entity spec: "
                f"with {n} objects its goal slots {list(self.goal)} take {n_values} "
                f"({n_values + n_slots} with their mask)"
            )
        unknown = sorted({o for o, _ in self.goal_slots if o != REPEATED} - set(named))
        if unknown:
            raise ValueError(f"goal slots owned by {unknown}, which own no observation group; owners are {named}")
        goal: dict[str, list[int]] = {name: [] for name in names}
        starts = np.cumsum([0] + [w for _, w in slots])
        for (owner, width), start in zip(slots, starts):
            goal[owner] += range(start, start + width)
        if masked:
            for index, (owner, _) in enumerate(slots):
                goal[owner].append(n_values + index)
        return EntityLayout(
            names=tuple(names),
            kinds=tuple(kinds),
            observation=tuple(np.array(obs[name], dtype=np.int64) for name in names),
            goal=tuple(np.array(goal[name], dtype=np.int64) for name in names),
            masked=masked,
        )


SPECS: dict[str, EntitySpec] = {
    # FetchPickAndPlace and sb3_plan's FetchStack1-3: gripper position, block positions, positions
    # relative to the gripper, fingers, block rotations, velocities, angular velocities, gripper
    # velocity, finger velocities; goals: gripper xyz, then each block's.
    "fetch_blocks": EntitySpec(
        observation=(
            (3, "robot"),
            (3, REPEATED),
            (3, REPEATED),
            (2, "robot"),
            (3, REPEATED),
            (3, REPEATED),
            (3, REPEATED),
            (3, "robot"),
            (2, "robot"),
        ),  # fmt: skip
        goal=("robot", REPEATED),
    ),
    # sb3_plan's FetchToolUse: gripper, rake tip, block, block relative to the gripper, fingers, block
    # rotation, velocities of gripper, rake tip and block, finger velocities, the fingers' opening; goals:
    # gripper, rake tip, block.
    "fetch_tool_use": EntitySpec(
        observation=(
            (3, "robot"),
            (3, "rake"),
            (3, REPEATED),
            (3, REPEATED),
            (2, "robot"),
            (3, REPEATED),
            (3, "robot"),
            (3, "rake"),
            (3, REPEATED),
            (2, "robot"),
            (1, "robot"),
        ),  # fmt: skip
        goal=("robot", "rake", REPEATED),
    ),
}
# The same with the tool-use domain's fingers slot (tool_use.domain(grasp=True)): the opening, after the block.
SPECS["fetch_tool_use_grasp"] = EntitySpec(
    observation=SPECS["fetch_tool_use"].observation, goal=("robot", "rake", REPEATED, ("robot", 1))
)
FETCH_BLOCKS = SPECS["fetch_blocks"]


def map_per_entity(source: EntityLayout, target: EntityLayout, key: str) -> np.ndarray:
    """For each value of ``key`` (``"observation"`` or a goal key) in ``target``, the index of the value
    it stands for in ``source``: named entities map to themselves, object i to the source's object
    i, or its last one where the target has more. For carrying VecNormalize statistics across counts."""
    field = "observation" if key == "observation" else "goal"
    source_by_name = dict(zip(source.names, getattr(source, field)))
    size = sum(len(ix) for ix in getattr(target, field))
    mapped = np.full(size, -1, dtype=np.int64)
    last_object = f"object{source.n_objects - 1}"
    for name, kind, indices in zip(target.names, target.kinds, getattr(target, field)):
        stands_for = name if name in source_by_name else last_object if kind == REPEATED else None
        if stands_for is None or len(source_by_name[stands_for]) != len(indices):
            raise ValueError(f"the source layout has no entity {name!r} of the same size: entities {source.names}")
        mapped[indices] = source_by_name[stands_for]
    return mapped


def check_spec(spec: EntitySpec, space: spaces.Space) -> EntityLayout:
    """Resolve ``spec`` in a policy's observation space, with an error that names what is missing."""
    if not isinstance(space, spaces.Dict) or not {"observation", "achieved_goal", "desired_goal"} <= set(space.spaces):
        raise TypeError(
            "an entity layout needs a goal env's Dict observation (observation, achieved_goal, "
            f"desired_goal); got {space}"
        )
    layout = spec.resolve(space)
    if OBJECT_MASK in space.spaces and space[OBJECT_MASK].shape != (layout.n_objects,):
        raise ValueError(
            f"the observation's {OBJECT_MASK!r} has shape {space[OBJECT_MASK].shape}; it needs one value per "
            f"object, ({layout.n_objects},) for this layout"
        )
    return layout
