"""PointRooms: gymnasium-robotics' point mass in rooms read off a maze map; the four rooms are a cheap stand-in for the ant.

Goal: the point's xy (2 values); the goal lies in a room other than the start room. Success (and
the sparse reward, 0 or -1) within 0.45 m of the goal, as in gymnasium-robotics' PointMaze. The
episode runs its full length (no termination at the goal) unless ``continuing_task=False``: then it
ends when the point reaches the goal (PointMaze's option). ``action_repeat=k`` applies each action
for k physics steps, so the agent decides every k-th step (give ``gym.make`` ``max_episode_steps=700 // k``
to keep the episode's length in time).
"""

from __future__ import annotations

from collections.abc import Sequence

import gymnasium as gym
import numpy as np
from gymnasium_robotics.envs.maze.point_maze import PointMazeEnv

from sb3_plan.envs.rooms_goals import RoomCells, TorsoSubgoalMarker
from sb3_plan.envs.rooms_layout import RoomsLayout, four_rooms_map

SUCCESS_DISTANCE = 0.45


class PointRoomsEnv(RoomCells, TorsoSubgoalMarker, PointMazeEnv):
    """The point mass in the rooms of ``maze_map`` (1 m cells; the four rooms by default); start and
    goal rooms differ in every episode. ``kwargs`` go to PointMazeEnv (``continuing_task``: True)."""

    def __init__(
        self,
        render_mode: str | None = None,
        maze_map: Sequence[Sequence] | None = None,
        action_repeat: int = 1,
        **kwargs,
    ):
        if isinstance(action_repeat, bool) or not isinstance(action_repeat, int) or action_repeat < 1:
            raise ValueError(f"action_repeat must be an int >= 1 (physics steps per action), got {action_repeat!r}")
        self.action_repeat = action_repeat
        self.maze_map = [list(row) for row in (maze_map if maze_map is not None else four_rooms_map())]
        self.layout = RoomsLayout(self.maze_map, scaling=1.0)
        kwargs.setdefault("continuing_task", True)
        super().__init__(maze_map=self.maze_map, render_mode=render_mode, **kwargs)
        self._index_room_cells()

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        gym.Env.reset(self, seed=seed)  # seeds np_random before the rooms are drawn
        obs, info = super().reset(seed=seed, options=self._draw_cells(options))
        info["is_success"] = float(info.pop("success"))
        return obs, info

    def step(self, action):
        for _ in range(self.action_repeat):
            obs, _, terminated, truncated, info = super().step(action)
            if terminated or truncated:
                break
        info["is_success"] = float(info.pop("success"))
        return obs, float(self.compute_reward(obs["achieved_goal"], self.goal, info)), terminated, truncated, info

    def render(self):
        self._add_subgoal_marker(self.point_env, size=0.2, alpha=0.6, height=0.2)
        return super().render()

    def compute_reward(self, achieved_goal, desired_goal, info):
        distance = np.linalg.norm(np.asarray(achieved_goal) - np.asarray(desired_goal), axis=-1)
        return -(distance > SUCCESS_DISTANCE).astype(np.float64)[()]
