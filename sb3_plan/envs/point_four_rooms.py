"""PointFourRooms: gymnasium-robotics' point mass in the four rooms; a cheap stand-in for the ant.

Goal: the point's xy (2 values); the goal lies in a room other than the start room. Success (and
the sparse reward, 0 or -1) within 0.45 m of the goal, as in gymnasium-robotics' PointMaze. The
episode runs its full length (no termination at the goal).
"""

from __future__ import annotations

import gymnasium as gym
import mujoco
import numpy as np
from gymnasium_robotics.envs.maze.point_maze import PointMazeEnv

from sb3_plan.envs.four_rooms_layout import POINT_LAYOUT, ROOMS, point_maze_map

SUCCESS_DISTANCE = 0.45


class PointFourRoomsEnv(PointMazeEnv):
    """The point mass in four rooms; start and goal rooms differ in every episode."""

    layout = POINT_LAYOUT

    def __init__(self, render_mode: str | None = None, **kwargs):
        self.maze_map = point_maze_map()
        super().__init__(maze_map=self.maze_map, render_mode=render_mode, continuing_task=True, **kwargs)
        self._cells = {room: [] for room in ROOMS}
        for r, row in enumerate(self.maze_map):
            for c, wall in enumerate(row):
                xy = self.maze.cell_rowcol_to_xy(np.array([r, c]))
                room = str(self.layout.room_of(xy))
                interior = abs(xy[0]) > 0.5 and abs(xy[1]) > 0.5  # not a doorway cell
                if not wall and interior:
                    self._cells[room].append(np.array([r, c]))

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        gym.Env.reset(self, seed=seed)  # seeds np_random before the rooms are drawn
        start, goal = self.np_random.choice(len(ROOMS), size=2, replace=False)
        cells = {
            "reset_cell": self._pick(ROOMS[start]),
            "goal_cell": self._pick(ROOMS[goal]),
            **(options or {}),
        }
        obs, info = super().reset(seed=seed, options=cells)
        info["is_success"] = float(info.pop("success"))
        return obs, info

    def _pick(self, room: str) -> np.ndarray:
        cells = self._cells[room]
        return cells[self.np_random.integers(len(cells))]

    def step(self, action):
        obs, _, terminated, truncated, info = super().step(action)
        info["is_success"] = float(info.pop("success"))
        return obs, float(self.compute_reward(obs["achieved_goal"], self.goal, info)), terminated, truncated, info

    def set_subgoal_marker(self, subgoal: dict[str, np.ndarray] | None) -> None:
        """Show a subgoal, ``{"torso": xy}``, as a translucent sphere in renders; None hides it."""
        self._subgoal_marker = None if subgoal is None or "torso" not in subgoal else np.asarray(subgoal["torso"])

    def render(self):
        marker = getattr(self, "_subgoal_marker", None)
        if marker is not None and self.render_mode is not None:
            viewer = self.point_env.mujoco_renderer._get_viewer(self.render_mode)
            viewer.add_marker(
                pos=np.append(marker[:2], 0.2), size=np.full(3, 0.2), rgba=np.array([1.0, 0.6, 0.0, 0.6]),
                type=mujoco.mjtGeom.mjGEOM_SPHERE, label="",
            )
        return super().render()

    def compute_reward(self, achieved_goal, desired_goal, info):
        distance = np.linalg.norm(np.asarray(achieved_goal) - np.asarray(desired_goal), axis=-1)
        return -(distance > SUCCESS_DISTANCE).astype(np.float64)[()]
