"""The parts the sb3_plan Fetch envs share: a goal of named xyz slots, markers, the sparse reward."""

from __future__ import annotations

import numpy as np
from gymnasium_robotics.envs.fetch import MujocoFetchEnv

HIDDEN = np.array([0.0, 0.0, -1.0])  # below the floor


class FetchSlotsEnv(MujocoFetchEnv):
    """A Fetch goal env whose goal is xyz chunks named ``slot_names``, each with a threshold.

    Success and the sparse reward: every chunk within its threshold of its goal. Subclasses set
    ``slot_names`` and ``thresholds`` before calling ``__init__`` and put ``goal:<slot>`` and
    ``subgoal:<slot>`` marker sites in their model (``fetch_assets.marker_sites``).
    """

    slot_names: list[str]
    thresholds: np.ndarray

    def __init__(self, model_path: str, objects_qpos: dict, reward_type: str = "sparse", **kwargs):
        """The Fetch settings every sb3_plan Fetch task shares (those of FetchPickAndPlace)."""
        self._subgoal_marker: dict[str, np.ndarray] | None = None
        super().__init__(
            model_path=model_path,
            has_object=True,
            block_gripper=False,
            n_substeps=20,
            gripper_extra_height=0.2,
            target_in_the_air=False,
            target_offset=0.0,
            obj_range=0.15,
            target_range=0.15,
            distance_threshold=float(self.thresholds.min()),
            initial_qpos={"robot0:slide0": 0.405, "robot0:slide1": 0.48, "robot0:slide2": 0.0, **objects_qpos},
            reward_type=reward_type,
            **kwargs,
        )

    def compute_reward(self, achieved_goal, goal, info):
        if self.reward_type == "sparse":
            return -(~self._reached(achieved_goal, goal)).astype(np.float64)[()]  # a float for one goal
        return -np.linalg.norm(np.asarray(achieved_goal) - np.asarray(goal), axis=-1)

    def _is_success(self, achieved_goal, desired_goal):
        return self._reached(achieved_goal, desired_goal).astype(np.float32)

    def _reached(self, achieved_goal, goal) -> np.ndarray:
        diff = (np.asarray(achieved_goal) - np.asarray(goal)).reshape(*np.shape(goal)[:-1], -1, 3)
        return np.all(np.linalg.norm(diff, axis=-1) < self.thresholds, axis=-1)

    def set_subgoal_marker(self, subgoal: dict[str, np.ndarray] | None) -> None:
        """Show a subgoal, ``{slot name: xyz}``, as translucent markers in renders; None hides them."""
        self._subgoal_marker = (
            None if subgoal is None else {k: np.asarray(v, dtype=np.float64) for k, v in subgoal.items()}
        )

    def _reset_robot(self) -> None:
        """Put the robot back to its initial state (what MujocoFetchEnv._reset_sim does first)."""
        self._mujoco.mj_resetData(self.model, self.data)
        self.data.time = self.initial_time
        self.data.qpos[:] = np.copy(self.initial_qpos)
        self.data.qvel[:] = np.copy(self.initial_qvel)
        if self.model.na != 0:
            self.data.act[:] = None
        self._subgoal_marker = None

    def _render_callback(self):
        offset = (self.data.site_xpos - self.model.site_pos).copy()
        goal = {name: self.goal[3 * i : 3 * i + 3] for i, name in enumerate(self.slot_names)}
        for prefix, where in (("goal", goal), ("subgoal", self._subgoal_marker or {})):
            for name in self.slot_names:
                site = self._mujoco.mj_name2id(self.model, self._mujoco.mjtObj.mjOBJ_SITE, f"{prefix}:{name}")
                self.model.site_pos[site] = where.get(name, HIDDEN) - offset[site]
        self._mujoco.mj_forward(self.model, self.data)
