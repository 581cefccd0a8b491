import gymnasium as gym
import numpy as np
import pytest
from stable_baselines3.common.env_checker import check_env

import sb3_plan  # noqa: F401
import sb3_plan.domains
from sb3_plan.domains import blocks
from sb3_plan.wrappers import PlannerSubgoalWrapper

IDS = [f"sb3_plan/FetchStack{n}-v0" for n in (1, 2, 3)]


@pytest.mark.parametrize("env_id", IDS)
def test_spaces_episode_length_and_layout(env_id):
    n = int(env_id[-4])
    env = gym.make(env_id)
    assert env.spec.max_episode_steps == 50 * n
    obs, _ = env.reset(seed=0)
    assert obs["achieved_goal"].shape == obs["desired_goal"].shape == (3 + 3 * n,)
    assert obs["observation"].shape == (10 + 15 * n,)
    np.testing.assert_array_equal(obs["observation"][: 3 + 3 * n], obs["achieved_goal"])


@pytest.mark.parametrize("env_id", IDS)
def test_check_env_raw_and_wrapped(env_id):
    check_env(gym.make(env_id).unwrapped, warn=False)
    check_env(PlannerSubgoalWrapper(gym.make(env_id), sb3_plan.domains.for_env(env_id)), warn=False)


def test_seeded_reset_is_reproducible_and_seeds_differ():
    a, b = gym.make("sb3_plan/FetchStack2-v0"), gym.make("sb3_plan/FetchStack2-v0")
    oa, _ = a.reset(seed=7)
    ob, _ = b.reset(seed=7)
    np.testing.assert_array_equal(oa["desired_goal"], ob["desired_goal"])
    np.testing.assert_array_equal(oa["observation"], ob["observation"])
    oc, _ = b.reset(seed=8)
    assert not np.array_equal(oa["desired_goal"], oc["desired_goal"])


@pytest.mark.parametrize("seed", range(10))
def test_goal_is_a_tower_away_from_the_blocks_and_the_gripper_goal(seed):
    env = gym.make("sb3_plan/FetchStack3-v0")
    obs, _ = env.reset(seed=seed)
    goal = obs["desired_goal"].reshape(4, 3)
    tower = goal[1:][np.argsort(goal[1:, 2])]
    np.testing.assert_allclose(tower[:, :2], np.repeat(tower[:1, :2], 3, axis=0))
    np.testing.assert_allclose(np.diff(tower[:, 2]), 0.05)
    start = obs["achieved_goal"].reshape(4, 3)[1:]
    assert np.all(np.linalg.norm(start[:, :2] - tower[0, :2], axis=1) >= 0.1)
    assert np.linalg.norm(goal[0, :2] - tower[0, :2]) >= 0.1
    assert goal[0, 2] >= tower[-1, 2]


def test_air_targets_lift_the_block_goal_and_hold_the_gripper_above_it():
    lifted = gym.make("sb3_plan/FetchStack1-v0", air_target_prob=1.0)
    table = gym.make("sb3_plan/FetchStack1-v0")
    heights = []
    for seed in range(8):
        goal = lifted.reset(seed=seed)[0]["desired_goal"].reshape(2, 3)
        heights.append(goal[1, 2])
        np.testing.assert_allclose(goal[0], goal[1] + [0.0, 0.0, 0.02])
        assert table.reset(seed=seed)[0]["desired_goal"][5] == pytest.approx(blocks.FETCH_TABLE_Z, abs=1e-3)
    assert min(heights) >= blocks.FETCH_TABLE_Z - 1e-3 and max(heights) > blocks.FETCH_TABLE_Z + 0.05
    env = PlannerSubgoalWrapper(lifted, sb3_plan.domains.for_env("sb3_plan/FetchStack1-v0"))
    env.reset(seed=0)
    assert env.goal_atoms == {"(at_target o1)", "(gripper_at_target)"}


@pytest.mark.parametrize("kwargs", [{"air_target_prob": 1.5}, {"air_target_prob": 0.5, "n_blocks": 2}])
def test_air_targets_refuse_a_bad_share_or_a_tower(kwargs):
    from sb3_plan.envs.fetch_stack import FetchStackEnv

    with pytest.raises(ValueError, match="air"):
        FetchStackEnv(**kwargs)


def test_tower_order_is_shuffled():
    env = gym.make("sb3_plan/FetchStack3-v0")
    orders = set()
    for seed in range(12):
        obs, _ = env.reset(seed=seed)
        orders.add(tuple(np.argsort(obs["desired_goal"].reshape(4, 3)[1:, 2])))
    assert len(orders) > 2


def test_goal_atoms_are_the_tower_and_the_gripper_target():
    env = PlannerSubgoalWrapper(gym.make("sb3_plan/FetchStack3-v0"), blocks.domain(3, gripper_in_goal=True))
    env.reset(seed=0)
    goal = env.goal_atoms
    assert "(gripper_at_target)" in goal
    assert sum(a.startswith("(at_target") for a in goal) == 1
    assert sum(a.startswith("(on") for a in goal) == 2


def test_render_draws_goal_and_subgoal_markers():
    env = PlannerSubgoalWrapper(
        gym.make("sb3_plan/FetchStack2-v0", render_mode="rgb_array"),
        sb3_plan.domains.for_env("sb3_plan/FetchStack2-v0"),
    )
    obs, _ = env.reset(seed=0)
    frame = env.render()
    assert frame.shape == (480, 480, 3) and frame.dtype == np.uint8
    raw = env.unwrapped
    site = raw._mujoco.mj_name2id(raw.model, raw._mujoco.mjtObj.mjOBJ_SITE, "subgoal:gripper")
    np.testing.assert_allclose(raw.data.site_xpos[site], obs["desired_goal"][:3], atol=1e-6)
    site = raw._mujoco.mj_name2id(raw.model, raw._mujoco.mjtObj.mjOBJ_SITE, "goal:o1")
    np.testing.assert_allclose(raw.data.site_xpos[site], raw.goal[3:6], atol=1e-6)
