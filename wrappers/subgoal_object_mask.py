"""SubgoalObjectMask: an object-centric agent sees only the objects its subgoal is about.

The planner's subgoal moves one block, or sends the gripper to one. The other blocks stay where
they are, and their tokens still enter the agent's attention. A block that stands under the
subgoal ("o1 on o2") then changes what the agent does. With the other block left out, the same
network grasps and carries the block as it does with one block (docs/results.md, session 13).

The wrapper writes the observation's ``object_mask`` (:data:`sb3_plan.entities.OBJECT_MASK`), which
:class:`sb3_plan.extractors.EntityExtractor` reads: an object is attended (1) while the desired goal
moves it (its desired slot lies more than ``moved`` from its achieved slot) or puts a named
entity's slot, such as the gripper's, within ``radius`` of it; else 0. With ``column`` > 0 a named
slot at least ``column_from`` and up to ``column`` above an object, within ``radius`` of it across,
counts too: the blocks domain's ``lift_from_oX`` sends the gripper 10 cm over the block it leaves.
Carrying a block onto another sends the gripper 7 cm over the block below (14 cm under the blocks
domain's hover), which must stay out: ``column_from=0.085, column=0.12`` keeps the one and not the
other (why: docs/results.md, sessions 13, 18 and 20). Under an
:class:`~sb3_plan.wrappers.ObjectCountMixture` it multiplies the mixture's mask, so padding stays
out. The mask is part of the observation, computed for the goal the env gives, and HER's
relabelled goals keep the mask of the step they come from. The reward is unchanged. Normalise only
the goal env's three keys (VecNormalize's ``norm_obs_keys``, as ``sb3_plan.zoo``'s mixture entries
do) and leave the mask as it is.
"""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from sb3_plan.entities import OBJECT_MASK, REPEATED, SLOT, EntitySpec, check_spec


class SubgoalObjectMask(gym.ObservationWrapper):
    """Mask the objects the goal neither moves nor sends a named entity to (module docstring).

    Example::

        >>> import gymnasium as gym, sb3_plan
        >>> from sb3_plan.wrappers import PlannerSubgoalWrapper, SubgoalObjectMask
        >>> env = SubgoalObjectMask(PlannerSubgoalWrapper(gym.make("sb3_plan/FetchStack2-v0"), "blocks",
        ...                         domain_kwargs={"n_blocks": 2, "gripper_in_goal": True}))
        >>> obs, _ = env.reset(seed=0)
        >>> obs["object_mask"].tolist()  # the first subgoal sends the gripper to one block
        [0.0, 1.0]

    Args:
        env: a goal env whose observation ``entities`` lays out; it may carry an ``object_mask``.
        entities: the entity spec (a name in ``sb3_plan.entities.SPECS``).
        moved: how far (m) an object's desired slot must lie from its achieved one to count as moved;
            the blocks domain's reach threshold by default.
        radius: how near (m) a named entity's desired slot must lie to an object's desired slot to
            count as sent to it (the gripper's grasp point is 2 cm above a block's centre).
        column: how far (m) above an object's desired slot a named one may lie, within ``radius``
            of it in x and y, to count as sent to it too; 0 for none.
        column_from: how far (m) above it the column starts (0: at the object's slot).
    """

    def __init__(
        self,
        env: gym.Env,
        entities: EntitySpec | dict | str = "fetch_blocks",
        moved: float = 0.025,
        radius: float = 0.05,
        column: float = 0.0,
        column_from: float = 0.0,
    ):
        super().__init__(env)
        for name, value in (("moved", moved), ("radius", radius)):
            if not value > 0:
                raise ValueError(f"{name} must be > 0 m, got {value!r}")
        if not column >= 0:
            raise ValueError(f"column must be >= 0 m (0: none), got {column!r}")
        if not (column_from == 0 or 0 < column_from < column):  # 0: the column starts at the object
            raise ValueError(f"column_from must be >= 0 m and below column ({column!r}), got {column_from!r}")
        self.moved, self.radius, self.column = float(moved), float(radius), float(column)
        self.column_from = float(column_from)
        layout = check_spec(EntitySpec.from_kwargs(entities), env.observation_space)
        slots = [goal[:SLOT] for goal in layout.goal]  # xyz of each entity's slot (a free-slot mask follows)
        self._objects = np.array([ix for ix, kind in zip(slots, layout.kinds) if kind == REPEATED and len(ix)])
        self._named = np.array([ix for ix, kind in zip(slots, layout.kinds) if kind != REPEATED and len(ix)])
        if len(self._objects) != layout.n_objects:
            raise ValueError(
                f"the entity spec gives the objects no goal slot ({entities!r}: goal owners {layout.names}); "
                "an object is masked by its slot of the subgoal, so the spec's goal needs '*'"
            )
        mask_space = spaces.Box(0.0, 1.0, (layout.n_objects,), dtype=np.float32)
        self.observation_space = spaces.Dict({**env.observation_space.spaces, OBJECT_MASK: mask_space})

    def attended(self, achieved_goal: np.ndarray, desired_goal: np.ndarray) -> np.ndarray:
        """Per object, whether the goal moves it or sends a named entity to it."""
        achieved, desired = achieved_goal[self._objects], desired_goal[self._objects]
        moves = np.linalg.norm(desired - achieved, axis=-1) > self.moved
        if not len(self._named):
            return moves
        offset = desired_goal[self._named][None] - desired[:, None]  # (object, named entity, xyz)
        sent = np.linalg.norm(offset, axis=-1) < self.radius
        if self.column:
            across, up = np.linalg.norm(offset[..., :2], axis=-1), offset[..., 2]
            sent |= (across < self.radius) & (up >= self.column_from) & (up <= self.column)
        return moves | sent.any(axis=1)

    def observation(self, observation: dict[str, Any]) -> dict[str, Any]:
        attended = self.attended(np.asarray(observation["achieved_goal"]), np.asarray(observation["desired_goal"]))
        present = observation.get(OBJECT_MASK, np.ones(len(attended), dtype=np.float32))
        return {**observation, OBJECT_MASK: (present * attended).astype(np.float32)}
