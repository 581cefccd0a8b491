"""FetchToolUse: the Fetch arm must rake a block from beyond its reach to a target within it.

The rake is a handle along x (0.5 m) with a 0.225 m wide head across its far end; its tip is
the head's centre. It lies on an extended table and translates in x and y (no rotation: a
simplification of the seed's free rake, so that a grasp point follows from the tip position).
The block (5 cm, 2 kg) starts beyond the gripper's reach (x >= 1.8 m; the gripper reaches
about 1.76 m, and less at table height); the target lies within reach, nearer the robot, on the block's row
(within 2 cm in y: the head pulls, it cannot push sideways).

Goal vector (9 values): gripper, rake tip, block. The gripper's achieved position is the point
midway between the fingers, the grip site moved along the fingers' axis by half the two joints'
difference: the two agree until a finger is pushed, and when the gripper slides across the
handle it holds (one joint at 0, the other at the handle's width), the grip site leaves the
handle by half its width while the point between the fingers stays on it. The goal of the gripper and of the rake is
where they end a pull: the rake's head just behind the block at its target, the block under the
half of the head on the side the rake starts on (a T-rake drags with an edge: its handle would
hit a block under the head's centre), the gripper at the rake's grasp point. Success: every
slot within its threshold (gripper 0.02, rake 0.08, block 0.03, the seed's). Observation: gripper position, rake tip, block position, block relative to
the gripper, the two finger joints, block rotation, velocities (gripper, rake, block), finger
velocities, the fingers' opening (the joints' sum: it stays put when the gripper slides across the
handle and the joints shift). Episode length 100.
"""

from __future__ import annotations

import numpy as np
from gymnasium.utils.ezpickle import EzPickle
from gymnasium_robotics.utils import rotations

from sb3_plan.envs.fetch_assets import marker_sites, model_file, table
from sb3_plan.envs.fetch_slots import FetchSlotsEnv

HANDLE_HALF = np.array([0.25, 0.016, 0.018])
HEAD_HALF = np.array([0.016, 0.1125, 0.018])
GRASP_OFFSET = np.array([-0.45, 0.0, 0.0])
"""Grasp point on the handle relative to the rake tip."""
OPENING_OBSERVED = 28
"""Where the fingers' opening (m, the two finger joints' sum) lies in the observation."""
OPENING_WIDE = 0.1
"""The opening with the fingers wide open."""
OPENING_HOLD = 0.0306
"""The opening with the fingers closed on the handle: its width, 0.032, less the contact's give
(measured under the scripted rake controller; the two joints then read 0.012-0.019 each as the
gripper slides across the handle, their sum 0.030-0.031)."""
BEHIND = np.array([HEAD_HALF[0] + 0.025 + 0.005, 0.075, 0.0])
"""Rake tip relative to the block when the head touches the block's far side, on the +y side:
the block sits under one half of the head, clear of the handle (the rake drags with an edge)."""


def on_rake_side(block: np.ndarray, rake: np.ndarray, offset: np.ndarray) -> np.ndarray:
    """The block's position plus ``offset`` (xyz, given for the +y side), its y mirrored where the
    rake lies on the block's -y side."""
    side = np.where(rake[..., 1:2] >= block[..., 1:2], 1.0, -1.0)
    return block + np.asarray(offset) * np.concatenate([np.ones_like(side), side, np.ones_like(side)], axis=-1)


def behind(block: np.ndarray, rake: np.ndarray) -> np.ndarray:
    """Where the rake tip pulls the block from: behind it, on the side of y the rake is on."""
    return on_rake_side(block, rake, BEHIND)


TABLE_Z = 0.4
REACH_X = 1.76

RAKE_XML = f"""
    <body name="rake" pos="1.55 0.75 {TABLE_Z + HANDLE_HALF[2] + 0.001}">
      <joint name="rake:x" type="slide" axis="1 0 0" damping="5"/>
      <joint name="rake:y" type="slide" axis="0 1 0" damping="5"/>
      <geom name="rake:handle" type="box" pos="{-HANDLE_HALF[0]} 0 0" size="{HANDLE_HALF[0]} {HANDLE_HALF[1]} {HANDLE_HALF[2]}"
            rgba="0.55 0.35 0.2 1" mass="0.6" friction="0.4 0.005 0.0001" condim="3"/>
      <geom name="rake:head" type="box" pos="0 0 0" size="{HEAD_HALF[0]} {HEAD_HALF[1]} {HEAD_HALF[2]}"
            rgba="0.45 0.28 0.15 1" mass="0.4" friction="0.4 0.005 0.0001" condim="3"/>
      <site name="rake:tip" pos="0 0 0" size="0.002" rgba="0 0 0 0"/>
    </body>
    <body name="object0" pos="1.9 0.75 {TABLE_Z + 0.025}">
      <joint name="object0:joint" type="free" damping="0.01"/>
      <geom size="0.025 0.025 0.025" type="box" condim="3" name="object0" rgba="0.2 0.6 0.9 1" mass="2"/>
      <site name="object0" pos="0 0 0" size="0.002" rgba="1 0 0 0" type="sphere"/>
    </body>"""


class FetchToolUseEnv(FetchSlotsEnv, EzPickle):
    """Fetch, a rake and a block out of reach; see the module docstring."""

    slot_names = ["gripper", "rake", "block"]
    thresholds = np.array([0.02, 0.08, 0.03])

    def __init__(self, reward_type: str = "sparse", **kwargs):
        body = (
            RAKE_XML
            + "\n    "
            + marker_sites(self.slot_names, "goal", 0.5)
            + "\n    "
            + marker_sites(self.slot_names, "subgoal", 0.25, size=0.015)
        )
        FetchSlotsEnv.__init__(
            self,
            model_file(body, "fetch_tool_use", table(center_x=1.5, half_x=0.5, half_y=0.4)),
            {"object0:joint": [1.9, 0.75, TABLE_Z + 0.025, 1.0, 0.0, 0.0, 0.0]},
            reward_type,
            **kwargs,
        )
        EzPickle.__init__(self, reward_type=reward_type, **kwargs)

    def _positions(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        get = lambda site: self._utils.get_site_xpos(self.model, self.data, site).copy()  # noqa: E731
        return get("robot0:grip"), get("rake:tip"), get("object0")

    def _between_fingers(self, grip: np.ndarray) -> np.ndarray:
        """The point midway between the fingers (see the module docstring)."""
        joint = lambda name: self._utils.get_joint_qpos(self.model, self.data, name)[0]  # noqa: E731
        shift = (joint("robot0:r_gripper_finger_joint") - joint("robot0:l_gripper_finger_joint")) / 2
        return grip + shift * self._utils.get_site_xmat(self.model, self.data, "robot0:grip")[:, 1]

    def _get_obs(self):
        grip, tip, block = self._positions()
        dt = self.n_substeps * self.model.opt.timestep
        velp = lambda site: self._utils.get_site_xvelp(self.model, self.data, site) * dt  # noqa: E731
        robot_qpos, robot_qvel = self._utils.robot_get_obs(self.model, self.data, self._model_names.joint_names)
        block_rot = rotations.mat2euler(self._utils.get_site_xmat(self.model, self.data, "object0"))
        observation = np.concatenate(
            [
                grip,
                tip,
                block,
                block - grip,
                robot_qpos[-2:],
                block_rot,
                velp("robot0:grip"),
                velp("rake:tip"),
                velp("object0"),
                robot_qvel[-2:] * dt,
                [robot_qpos[-2:].sum()],
            ]
        )
        return {
            "observation": observation,
            "achieved_goal": np.concatenate([self._between_fingers(grip), tip, block]),
            "desired_goal": self.goal.copy(),
        }

    def _reset_sim(self):
        self._reset_robot()
        rng = self.np_random
        block_xy = np.array([rng.uniform(1.8, 1.86), rng.uniform(0.6, 0.9)])
        qpos = self._utils.get_joint_qpos(self.model, self.data, "object0:joint").copy()
        qpos[:2], qpos[2], qpos[3:] = block_xy, TABLE_Z + 0.025, [1.0, 0.0, 0.0, 0.0]
        self._utils.set_joint_qpos(self.model, self.data, "object0:joint", qpos)
        # The rake lies ahead of the gripper, its head clear of the block's row in y.
        side = rng.choice([-1.0, 1.0])
        rake_y = np.clip(block_xy[1] + side * rng.uniform(0.2, 0.3), 0.42, 1.08)
        if abs(rake_y - block_xy[1]) < 0.17:
            rake_y = block_xy[1] - side * rng.uniform(0.2, 0.3)
        self._utils.set_joint_qpos(self.model, self.data, "rake:x", rng.uniform(0.0, 0.05))
        self._utils.set_joint_qpos(self.model, self.data, "rake:y", rake_y - 0.75)
        self._mujoco.mj_forward(self.model, self.data)
        return True

    def _sample_goal(self):
        _, rake, block = self._positions()
        # A straight pull: the head cannot push sideways, so the target lies on the block's row.
        target = np.array(
            [self.np_random.uniform(1.42, 1.55), block[1] + self.np_random.uniform(-0.02, 0.02), block[2]]
        )
        tip = behind(target, rake + (target - block))  # on the side the rake starts on
        grip = tip + GRASP_OFFSET
        return np.concatenate([grip, tip, target])
