import gymnasium as gym
import numpy as np
import pytest
from stable_baselines3.common.env_checker import check_env

import sb3_plan  # noqa: F401
from sb3_plan.domains import tool_use
from sb3_plan.grounding import ground_subgoal
from sb3_plan.wrappers import PlannerSubgoalWrapper

ENV_ID = "sb3_plan/FetchToolUse-v0"
DOMAIN = tool_use.domain()


def test_check_env_raw_and_wrapped_and_goal_layout():
    env = gym.make(ENV_ID)
    assert env.spec.max_episode_steps == 100
    check_env(env.unwrapped, warn=False)
    check_env(PlannerSubgoalWrapper(gym.make(ENV_ID), "tool_use"), warn=False)
    obs, _ = env.reset(seed=0)
    assert obs["achieved_goal"].shape == obs["desired_goal"].shape == (9,)


@pytest.mark.parametrize("seed", range(3))
def test_the_gripper_cannot_reach_the_block_without_the_rake(seed):
    env = gym.make(ENV_ID)
    obs, _ = env.reset(seed=seed)
    block = obs["achieved_goal"][6:9].copy()
    closest = np.inf
    for _ in range(60):  # drive the gripper straight at the block's start, as far as the arm goes
        grip = obs["achieved_goal"][:3]
        target = block + [0.0, 0.0, 0.04]  # above it, clear of the rake
        obs, *_ = env.step(np.append(np.clip((target - grip) * 10, -1, 1), 1.0).astype(np.float32))
        closest = min(closest, np.linalg.norm(obs["achieved_goal"][:2] - block[:2]))
    assert closest > 0.04, f"the gripper came within {closest:.3f} m of the block in xy"


def test_plan_is_grasp_rake_then_rake_behind_block_then_pull():
    env = PlannerSubgoalWrapper(gym.make(ENV_ID), DOMAIN)
    env.reset(seed=0)
    assert env.goal_atoms == {"(gripper_at rake)", "(at rake obj)", "(at_target obj)"}
    plan = env.planner.plan(env.abstract_state, env.goal_atoms)
    assert plan.actions == ("move_gripper_to_rake", "move_rake_at_obj", "move_obj_to_target_by_rake")


def test_holding_the_rake_behind_the_block_the_next_step_is_the_pull():
    planner = DOMAIN.make_planner()
    plan = planner.plan(frozenset({"(gripper_at rake)", "(at rake obj)"}), frozenset({"(at_target obj)"}))
    assert plan.actions == ("move_obj_to_target_by_rake",)


@pytest.mark.parametrize("seed", range(8))
def test_grounding_invariant_on_random_env_states(seed):
    env = PlannerSubgoalWrapper(gym.make(ENV_ID), DOMAIN)
    obs, _ = env.reset(seed=seed)
    rng = np.random.default_rng(seed)
    for _ in range(int(rng.integers(0, 40))):  # a random stretch of random actions
        obs, *_ = env.step(rng.uniform(-1, 1, 4).astype(np.float32))
    achieved, final = obs["achieved_goal"], env.final_goal
    plan = env.planner.plan(env.abstract_state, env.goal_atoms)
    for state in plan.states[1:]:
        subgoal = ground_subgoal(DOMAIN.layout, DOMAIN.by_atom, state, achieved, final)
        assert state <= DOMAIN.abstraction.state(subgoal, final)
