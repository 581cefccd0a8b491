"""FetchStack: the Fetch arm stacks 1-3 blocks of 5 cm into a tower at a random place.

Goal vector (k = 3 + 3n): gripper xyz, then each block's xyz. Observation (10 + 15n values),
laid out like FetchPickAndPlace's: gripper position (0:3), each block's position (3:3+3n), each
block's position relative to the gripper, the two finger joints, each block's rotation (Euler),
linear and angular velocity (block velocities relative to the gripper), the gripper's velocity,
the finger velocities. For n = 1 the layout equals FetchPickAndPlace's 25 values.

Each episode shuffles the tower order, samples the tower position (at least ``target_min_distance``,
0.1 m by default, from every block's start, in xy) and a gripper goal at least 0.1 m from the
tower (in xy) and above it. With one block, ``air_target_prob`` puts that share of the targets up
to 0.45 m above the table, as FetchPickAndPlace puts half of its, with the gripper goal where the
gripper holds the block there (the block cannot stay in the air alone). Success: every slot within
0.025 m of its goal.
"""

from __future__ import annotations

import numpy as np
from gymnasium.utils.ezpickle import EzPickle
from gymnasium_robotics.utils import rotations

from sb3_plan.envs.fetch_assets import COLOURS, marker_sites, model_file
from sb3_plan.envs.fetch_slots import FetchSlotsEnv

BLOCK_SIZE = 0.05
THRESHOLD = 0.025
MIN_SEPARATION = 0.1
AIR_HEIGHT = 0.45  # FetchPickAndPlace's highest target above the table
GRASP_HEIGHT = 0.02  # how far above a held block's centre the gripper is


def block_xml(n_blocks: int) -> str:
    bodies = []
    for i in range(n_blocks):
        bodies.append(
            f"""
    <body name="object{i}" pos="{0.025 + i} 0.025 0.025">
      <joint name="object{i}:joint" type="free" damping="0.01"/>
      <geom size="0.025 0.025 0.025" type="box" condim="3" name="object{i}" rgba="{COLOURS[(i + 1) % len(COLOURS)]}" mass="2"/>
      <site name="object{i}" pos="0 0 0" size="0.002 0.002 0.002" rgba="1 0 0 0" type="sphere"/>
    </body>"""
        )
    return "".join(bodies)


class FetchStackEnv(FetchSlotsEnv, EzPickle):
    """Fetch with ``n_blocks`` blocks to stack; see the module docstring for spaces and success."""

    def __init__(
        self,
        n_blocks: int = 2,
        reward_type: str = "sparse",
        target_min_distance: float = MIN_SEPARATION,
        air_target_prob: float = 0.0,
        **kwargs,
    ):
        if not 1 <= n_blocks <= 5:
            raise ValueError(f"n_blocks must be between 1 and 5, got {n_blocks}")
        if not 0.0 <= target_min_distance <= 0.2:
            raise ValueError(f"target_min_distance must be in [0, 0.2] m, got {target_min_distance!r}")
        if not 0.0 <= air_target_prob <= 1.0:
            raise ValueError(f"air_target_prob must be in [0, 1], got {air_target_prob!r}")
        if air_target_prob and n_blocks != 1:
            raise ValueError(f"air targets need one block (a tower cannot stand in the air); got n_blocks={n_blocks}")
        self.n_blocks = n_blocks
        self.air_target_prob = float(air_target_prob)
        self.target_min_distance = float(target_min_distance)
        self.slot_names = ["gripper"] + [f"o{i + 1}" for i in range(n_blocks)]
        self.thresholds = np.full(1 + n_blocks, THRESHOLD)
        body = (
            block_xml(n_blocks)
            + "\n    "
            + marker_sites(self.slot_names, "goal", 0.5)
            + "\n    "
            + marker_sites(self.slot_names, "subgoal", 0.25, size=0.015)
        )
        objects_qpos = {f"object{i}:joint": [1.25, 0.53 + 0.1 * i, 0.4, 1.0, 0.0, 0.0, 0.0] for i in range(n_blocks)}
        FetchSlotsEnv.__init__(self, model_file(body, f"fetch_stack{n_blocks}"), objects_qpos, reward_type, **kwargs)
        EzPickle.__init__(
            self,
            n_blocks=n_blocks,
            reward_type=reward_type,
            target_min_distance=target_min_distance,
            air_target_prob=air_target_prob,
            **kwargs,
        )

    # Simulation --------------------------------------------------------------------------------

    def _block_positions(self) -> np.ndarray:
        return np.array([self._utils.get_site_xpos(self.model, self.data, f"object{i}") for i in range(self.n_blocks)])

    def generate_mujoco_observations(self):
        grip_pos = self._utils.get_site_xpos(self.model, self.data, "robot0:grip")
        dt = self.n_substeps * self.model.opt.timestep
        grip_velp = self._utils.get_site_xvelp(self.model, self.data, "robot0:grip") * dt
        robot_qpos, robot_qvel = self._utils.robot_get_obs(self.model, self.data, self._model_names.joint_names)
        pos, rel, rot, velp, velr = [], [], [], [], []
        for i in range(self.n_blocks):
            site = f"object{i}"
            p = self._utils.get_site_xpos(self.model, self.data, site)
            pos.append(p)
            rel.append(p - grip_pos)
            rot.append(rotations.mat2euler(self._utils.get_site_xmat(self.model, self.data, site)))
            velp.append(self._utils.get_site_xvelp(self.model, self.data, site) * dt - grip_velp)
            velr.append(self._utils.get_site_xvelr(self.model, self.data, site) * dt)
        cat = np.concatenate
        return (
            grip_pos,
            cat(pos),
            cat(rel),
            robot_qpos[-2:],
            cat(rot),
            cat(velp),
            cat(velr),
            grip_velp,
            robot_qvel[-2:] * dt,
        )

    def _get_obs(self):
        parts = self.generate_mujoco_observations()
        grip_pos, block_pos = parts[0], parts[1]
        return {
            "observation": np.concatenate(parts).copy(),
            "achieved_goal": np.concatenate([grip_pos, block_pos]).copy(),
            "desired_goal": self.goal.copy(),
        }

    def _reset_sim(self):
        self._reset_robot()
        origin = self.initial_gripper_xpos[:2]
        placed: list[np.ndarray] = []
        for i in range(self.n_blocks):
            xy = self._sample_xy(origin, avoid=[origin, *placed])
            placed.append(xy)
            qpos = self._utils.get_joint_qpos(self.model, self.data, f"object{i}:joint").copy()
            qpos[:2], qpos[2], qpos[3:] = xy, self.height_offset, [1.0, 0.0, 0.0, 0.0]
            self._utils.set_joint_qpos(self.model, self.data, f"object{i}:joint", qpos)
        self._mujoco.mj_forward(self.model, self.data)
        return True

    def _sample_xy(self, origin: np.ndarray, avoid: list[np.ndarray], separation: float = MIN_SEPARATION) -> np.ndarray:
        """A point within obj_range of ``origin`` at least ``separation`` from every point of ``avoid``."""
        for _ in range(1000):
            xy = origin + self.np_random.uniform(-self.obj_range, self.obj_range, size=2)
            if all(np.linalg.norm(xy - a) >= separation for a in avoid):
                return xy
        raise RuntimeError("could not place the blocks 0.1 m apart; lower n_blocks")

    def _sample_goal(self):
        origin = self.initial_gripper_xpos[:2]
        blocks = list(self._block_positions()[:, :2])
        base = self._sample_xy(origin, avoid=blocks, separation=self.target_min_distance)
        order = self.np_random.permutation(self.n_blocks)
        goal = np.empty((1 + self.n_blocks, 3))
        for level, block in enumerate(order):
            goal[1 + block] = [base[0], base[1], self.height_offset + level * BLOCK_SIZE]
        gripper_xy = self._sample_xy(origin, avoid=[base])
        tower_top = self.height_offset + self.n_blocks * BLOCK_SIZE
        goal[0] = [gripper_xy[0], gripper_xy[1], tower_top + self.np_random.uniform(0.0, 0.15)]
        if self.air_target_prob and self.np_random.uniform() < self.air_target_prob:
            goal[1, 2] += self.np_random.uniform(0.0, AIR_HEIGHT)
            goal[0] = goal[1] + [0.0, 0.0, GRASP_HEIGHT]
        return goal.ravel()
