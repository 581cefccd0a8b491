"""SubgoalObjectMask: the object_mask keeps the objects the subgoal moves or sends the gripper to."""

import re
import sys
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest
from gymnasium import spaces

from sb3_plan.entities import OBJECT_MASK
from sb3_plan.wrappers import ObjectCountMixture, PlannerSubgoalWrapper, SubgoalObjectMask

from stub_envs import FetchShapedEnv

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))


class FixedGoals(FetchShapedEnv):
    """Two blocks; the goals are set by the test."""

    def __init__(self, achieved, desired, mask=None):
        super().__init__(n_blocks=2)
        self.goals = np.ravel(achieved).astype(float), np.ravel(desired).astype(float)
        self.mask = mask
        if mask is not None:
            self.observation_space = spaces.Dict(
                {**self.observation_space.spaces, OBJECT_MASK: spaces.Box(0.0, 1.0, (2,), np.float32)}
            )

    def _obs(self):
        obs = {"observation": np.zeros(40), "achieved_goal": self.goals[0].copy(), "desired_goal": self.goals[1].copy()}
        if self.mask is not None:
            obs[OBJECT_MASK] = np.asarray(self.mask, dtype=np.float32)
        return obs


GRIPPER, O1, O2 = np.array([1.3, 0.7, 0.6]), np.array([1.2, 0.6, 0.425]), np.array([1.4, 0.8, 0.425])


def mask_of(achieved, desired, mask=None, **kwargs):
    env = SubgoalObjectMask(FixedGoals(achieved, desired, mask), **kwargs)
    obs, _ = env.reset(seed=0)
    assert env.observation_space.contains(obs)
    return obs[OBJECT_MASK].tolist()


def test_a_block_the_goal_moves_is_attended_and_one_it_leaves_is_not():
    achieved = [GRIPPER, O1, O2]
    on_o2 = O2 + [0, 0, 0.05]
    assert mask_of(achieved, [on_o2 + [0, 0, 0.02], on_o2, O2]) == [1.0, 0.0]  # o1 on o2: o2 stays out
    assert mask_of(achieved, [GRIPPER, O1, O2]) == [0.0, 0.0]  # nothing moves, nothing is visited


def test_a_block_the_gripper_is_sent_to_is_attended_within_the_radius():
    achieved = [GRIPPER, O1, O2]
    assert mask_of(achieved, [O2 + [0, 0, 0.02], O1, O2]) == [0.0, 1.0]
    assert mask_of(achieved, [O2 + [0, 0, 0.07], O1, O2]) == [0.0, 0.0]
    assert mask_of(achieved, [O2 + [0, 0, 0.07], O1, O2], radius=0.08) == [0.0, 1.0]


def test_with_a_column_a_block_the_gripper_rises_over_is_attended():
    achieved = [GRIPPER, O1, O2]
    over_o2 = [O2 + [0, 0, 0.1], O1, O2]  # lift_from_o2: the gripper 10 cm over the block it leaves
    assert mask_of(achieved, over_o2) == [0.0, 0.0]
    assert mask_of(achieved, over_o2, column=0.12) == [0.0, 1.0]
    assert mask_of(achieved, over_o2, column=0.08) == [0.0, 0.0]  # too high over it
    assert mask_of(achieved, [O2 + [0.06, 0, 0.1], O1, O2], column=0.12) == [0.0, 0.0]  # beside it
    assert mask_of(achieved, [O2 - [0, 0, 0.1], O1, O2], column=0.12) == [0.0, 0.0]  # under it
    carry_onto_o2 = [O2 + [0, 0, 0.07], O2 + [0, 0, 0.05], O2]  # o1 on o2: the gripper 7 cm over o2
    assert mask_of(achieved, carry_onto_o2, column=0.12) == [1.0, 1.0]
    assert mask_of(achieved, carry_onto_o2, column=0.12, column_from=0.085) == [1.0, 0.0]  # o2 stays out
    assert mask_of(achieved, over_o2, column=0.12, column_from=0.085) == [0.0, 1.0]


def test_it_narrows_a_mixtures_mask_and_keeps_padding_out():
    achieved = [GRIPPER, O1, O1]  # the second block repeats the first: padding
    assert mask_of(achieved, [GRIPPER, O1 + [0.1, 0, 0], O1 + [0.1, 0, 0]], mask=[1.0, 0.0]) == [1.0, 0.0]


def test_bad_arguments_and_envs_are_named():
    with pytest.raises(ValueError, match="column must be >= 0"):
        SubgoalObjectMask(FixedGoals([GRIPPER, O1, O2], [GRIPPER, O1, O2]), column=-0.1)
    with pytest.raises(ValueError, match="column_from must be >= 0 m and below column"):
        SubgoalObjectMask(FixedGoals([GRIPPER, O1, O2], [GRIPPER, O1, O2]), column=0.12, column_from=0.12)
    with pytest.raises(ValueError, match="radius must be > 0"):
        SubgoalObjectMask(FixedGoals([GRIPPER, O1, O2], [GRIPPER, O1, O2]), radius=0.0)
    with pytest.raises(TypeError, match="goal env's Dict observation"):
        SubgoalObjectMask(gym.make("CartPole-v1"))


def test_under_the_scripted_controller_each_step_attends_the_block_its_action_names():
    from sb3_plan.controllers import fetch_blocks

    planner = PlannerSubgoalWrapper(
        gym.make("sb3_plan/FetchStack2-v0"), "blocks", {"n_blocks": 2, "gripper_in_goal": True}
    )
    env = SubgoalObjectMask(planner)
    obs, _ = env.reset(seed=3)
    checked = set()
    for _ in range(100):
        named = re.match(r"move_(?:gripper_to_)?o(\d)", planner.next_action or "")
        if named:
            expected = [float(i == int(named[1]) - 1) for i in range(2)]
            assert obs[OBJECT_MASK].tolist() == expected, planner.next_action
            checked.add(planner.next_action.split("_o")[0])
        obs, _, terminated, truncated, info = env.step(fetch_blocks(obs))
        if terminated or truncated:
            break
    assert info["is_success"]
    assert {"move_gripper_to", "move"} <= checked


def test_under_a_lift_the_column_keeps_the_block_the_gripper_leaves_in_view():
    from sb3_plan.controllers import fetch_blocks

    domain = {"n_blocks": 2, "gripper_in_goal": True, "lift": 0.1}
    planner = PlannerSubgoalWrapper(gym.make("sb3_plan/FetchStack2-v0"), "blocks", domain, settle_steps=2)
    env = SubgoalObjectMask(planner, column=0.12, column_from=0.085)
    obs, _ = env.reset(seed=3)
    lifts, carries = set(), set()
    for _ in range(150):
        named = re.match(r"lift_from_o(\d)", planner.next_action or "")
        if named:
            assert obs[OBJECT_MASK][int(named[1]) - 1] == 1.0, planner.next_action
            lifts.add(planner.next_action)
        carried = re.match(r"move_o(\d)_on_o(\d)", planner.next_action or "")
        if carried:  # the block carried in view, the one below out of it
            assert obs[OBJECT_MASK].tolist() == [float(i == int(carried[1]) - 1) for i in range(2)], planner.next_action
            carries.add(planner.next_action)
        obs, _, terminated, truncated, info = env.step(fetch_blocks(obs))
        if terminated or truncated:
            break
    assert info["is_success"] and lifts and carries


def test_the_mixture_of_counts_takes_it_in_its_env_wrapper():
    env = SubgoalObjectMask(gym.make("sb3_plan/FetchStackMix2-v0", weights=[1.0, 0.0]))  # one-block episodes
    obs, _ = env.reset(seed=0)
    assert obs[OBJECT_MASK][1] == 0.0  # the padded block stays out, whatever the subgoal
    assert obs[OBJECT_MASK][0] == 1.0  # the first subgoal sends the gripper to the block
    assert env.observation_space == gym.make("sb3_plan/FetchStackMix2-v0").observation_space
    assert isinstance(env.unwrapped, ObjectCountMixture)
