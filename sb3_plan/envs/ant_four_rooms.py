"""AntFourRooms: the Gymnasium ant in the four rooms, built on gymnasium-robotics' AntMaze.

Goal: the torso's xyz (the target's z is the ant's standing height); the goal lies in a room
other than the start room. 2 m maze cells: an 18 x 18 m interior, 2 m doorways 6 m from the
centre (the seed's HAC layout is 16 x 16 m with 3 m doorways at 5 m); starts and goals lie in
cells clear of walls. Observation: torso z, orientation, joint angles, then all velocities (27).
Success, as in the seed's
implementation, per dimension: within 0.4 m in x and y and 0.2 m in z. Steps of 15 frames; the
episode runs its full length.
"""

from __future__ import annotations

import sys
from os import path

import gymnasium as gym
import numpy as np
from gymnasium import spaces
from gymnasium.envs.mujoco.ant_v5 import AntEnv
from gymnasium.utils.ezpickle import EzPickle
from gymnasium_robotics.envs.maze.ant_maze_v5 import AntMazeEnv
from gymnasium_robotics.envs.maze.maze_v4 import MazeEnv
from gymnasium_robotics.utils.mujoco_utils import MujocoModelNames

from sb3_plan.envs.rooms_goals import RoomCells, TorsoSubgoalMarker
from sb3_plan.envs.rooms_layout import ANT_LAYOUT, four_rooms_map

TORSO_Z = 0.55
"""Torso height of the standing ant: the z of every goal."""
TOLERANCE = np.array([0.4, 0.4, 0.2])


class AntFourRoomsEnv(RoomCells, TorsoSubgoalMarker, AntMazeEnv):
    """The ant in four rooms; start and goal rooms differ in every episode."""

    layout = ANT_LAYOUT

    def __init__(self, render_mode: str | None = None, frame_skip: int = 15, **kwargs):
        self.maze_map = four_rooms_map()
        # AntMazeEnv fixes 4 m cells; build its parts here with 2 m cells instead.
        MazeEnv.__init__(
            self,
            agent_xml_path=path.join(path.dirname(sys.modules[AntEnv.__module__].__file__), "assets/ant.xml"),
            maze_map=self.maze_map,
            maze_size_scaling=2,
            maze_height=0.5,
            reward_type="sparse",
            continuing_task=True,
            reset_target=False,
        )
        self.ant_env = AntEnv(
            xml_file=self.tmp_xml_file_path,
            exclude_current_positions_from_observation=False,
            render_mode=render_mode,
            reset_noise_scale=0.0,
            frame_skip=frame_skip,
            include_cfrc_ext_in_observation=False,
            default_camera_config={
                "distance": 26.0,
                "elevation": -70.0,
                "azimuth": 90.0,
                "lookat": np.zeros(3),
                "trackbodyid": -1,
            },
            **kwargs,
        )
        self._model_names = MujocoModelNames(self.ant_env.model)
        self.target_site_id = self._model_names.site_name2id["target"]
        self.action_space = self.ant_env.action_space
        goal = spaces.Box(-np.inf, np.inf, shape=(3,), dtype="float64")
        n_obs = self.ant_env.observation_space.shape[0] - 2
        self.observation_space = spaces.Dict(
            {
                "observation": spaces.Box(-np.inf, np.inf, shape=(n_obs,), dtype="float64"),
                "achieved_goal": goal,
                "desired_goal": goal,
            }
        )
        self.render_mode = render_mode
        self._index_room_cells(clear_of_walls=True)  # the ant's legs span about 1.5 m
        EzPickle.__init__(self, render_mode, frame_skip, **kwargs)

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        gym.Env.reset(self, seed=seed)  # seeds np_random before the rooms are drawn
        MazeEnv.reset(self, seed=seed, options=self._draw_cells(options))
        self.ant_env.init_qpos[:2] = self.reset_pos
        obs, info = self.ant_env.reset(seed=seed)
        obs = self._get_obs(obs)
        info["is_success"] = float(self._reached(obs["achieved_goal"], obs["desired_goal"]))
        return obs, info

    def step(self, action):
        ant_obs, _, _, _, info = self.ant_env.step(action)
        obs = self._get_obs(ant_obs)
        info["is_success"] = float(self._reached(obs["achieved_goal"], obs["desired_goal"]))
        if self.render_mode == "human":
            self.render()
        return obs, float(self.compute_reward(obs["achieved_goal"], obs["desired_goal"], info)), False, False, info

    def _get_obs(self, ant_obs: np.ndarray) -> dict[str, np.ndarray]:
        return {
            "observation": ant_obs[2:].copy(),
            "achieved_goal": ant_obs[:3].copy(),
            "desired_goal": np.append(self.goal, TORSO_Z),
        }

    def _reached(self, achieved, desired) -> np.ndarray:
        return np.all(np.abs(np.asarray(achieved) - np.asarray(desired)) < TOLERANCE, axis=-1)

    def compute_reward(self, achieved_goal, desired_goal, info):
        return -(~self._reached(achieved_goal, desired_goal)).astype(np.float64)[()]

    def render(self):
        self._add_subgoal_marker(self.ant_env, size=0.4, alpha=0.5)
        return self.ant_env.render()
