"""ScriptedStartWrapper and the callback that turns it on in the training env only."""

import gymnasium as gym
import numpy as np
import pytest
from stable_baselines3 import DDPG, HerReplayBuffer
from stable_baselines3.common.vec_env import DummyVecEnv

import sb3_plan  # noqa: F401  (registers the sb3_plan/ envs)
from sb3_plan.callbacks import ScriptedStartsInTraining
from sb3_plan.wrappers import PlannerSubgoalWrapper, ScriptedStartWrapper

from stub_envs import PointGoalEnv


def toward_goal(obs):
    return np.clip(10 * (obs["desired_goal"] - obs["achieved_goal"]), -1, 1).astype(np.float32)


def test_at_prob_zero_a_reset_is_the_envs_own():
    wrapped, own = ScriptedStartWrapper(PointGoalEnv(), toward_goal, max_steps=10), PointGoalEnv()
    obs, info = wrapped.reset(seed=3)
    expected, _ = own.reset(seed=3)
    np.testing.assert_array_equal(obs["observation"], expected["observation"])
    assert info["scripted_steps"] == 0


def test_a_scripted_start_is_the_controllers_run_from_the_usual_start():
    wrapped = ScriptedStartWrapper(PointGoalEnv(), toward_goal, max_steps=5, prob=1.0)
    own = PointGoalEnv()
    for seed in range(5):
        obs, info = wrapped.reset(seed=seed)
        steps = info["scripted_steps"]
        assert 1 <= steps <= 5
        expected, _ = own.reset(seed=seed)
        for _ in range(steps):
            expected, *_ = own.step(toward_goal(expected))
        np.testing.assert_allclose(obs["observation"], expected["observation"])
        assert wrapped.unwrapped.t == steps  # the steps count in the episode


def test_an_episode_that_ends_during_the_scripted_steps_starts_over_from_the_usual_start():
    wrapped = ScriptedStartWrapper(gym.wrappers.TimeLimit(PointGoalEnv(), 3), toward_goal, max_steps=20, prob=1.0)
    wrapped.reset(seed=0)
    seen = {wrapped.reset()[1]["scripted_steps"] for _ in range(30)}
    assert 0 in seen and seen <= {0, 1, 2}


def test_on_the_tool_use_task_starts_reach_past_the_first_subgoal():
    planner = PlannerSubgoalWrapper(gym.make("sb3_plan/FetchToolUse-v0"))
    env = ScriptedStartWrapper(planner, "fetch_rake", max_steps=60, prob=1.0)
    env.reset(seed=0)
    progress = [env.reset()[1]["plan_progress"] for _ in range(8)]
    assert max(progress) >= 2  # the rake moved behind the block by the scripted steps
    obs, info = env.reset()
    assert env.observation_space.contains(obs) and "plan_progress" in info


def test_bad_arguments_are_refused_with_what_is_allowed():
    with pytest.raises(ValueError, match="no scripted controller named 'rake'.*fetch_rake"):
        ScriptedStartWrapper(PointGoalEnv(), "rake", max_steps=10)
    with pytest.raises(ValueError, match="at least 1"):
        ScriptedStartWrapper(PointGoalEnv(), toward_goal, max_steps=0)
    with pytest.raises(ValueError, match=r"probability in \[0, 1\]"):
        ScriptedStartWrapper(PointGoalEnv(), toward_goal, max_steps=10, prob=1.5)
    with pytest.raises(ValueError, match=r"probability in \[0, 1\]"):
        ScriptedStartsInTraining(prob=-0.1)


def test_the_callback_starts_the_training_envs_episodes_along_the_scripted_run_only():
    def make():
        return ScriptedStartWrapper(PointGoalEnv(), toward_goal, max_steps=5)

    train, evaluation = DummyVecEnv([make]), DummyVecEnv([make])
    model = DDPG("MultiInputPolicy", train, replay_buffer_class=HerReplayBuffer, learning_starts=100, seed=0)
    model.learn(120, callback=ScriptedStartsInTraining(prob=1.0))
    assert train.get_attr("prob") == [1.0] and evaluation.get_attr("prob") == [0.0]
    assert train.reset_infos[0]["scripted_steps"] >= 1
    plain = DDPG("MultiInputPolicy", DummyVecEnv([PointGoalEnv]), replay_buffer_class=HerReplayBuffer, seed=0)
    with pytest.raises(ValueError, match="needs a ScriptedStartWrapper in the training env"):
        plain.learn(10, callback=ScriptedStartsInTraining(prob=0.5))
