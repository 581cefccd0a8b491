"""ScriptedStartWrapper and the callbacks that turn it on in the training env only."""

import gymnasium as gym
import numpy as np
import pytest
from stable_baselines3 import DDPG, HerReplayBuffer
from stable_baselines3.common.vec_env import DummyVecEnv

import sb3_plan  # noqa: F401  (registers the sb3_plan/ envs)
from sb3_plan.callbacks import PlanStepCurriculum, ScriptedStartsInTraining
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


def test_min_steps_keeps_the_starts_to_the_later_part_of_the_run():
    wrapped = ScriptedStartWrapper(PointGoalEnv(), toward_goal, max_steps=5, prob=1.0, min_steps=3)
    wrapped.reset(seed=0)
    assert {wrapped.reset()[1]["scripted_steps"] for _ in range(40)} == {3, 4, 5}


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
    for fewest in (0, 11):
        with pytest.raises(
            ValueError, match=r"min_steps is the fewest scripted steps at a reset, from 1 to max_steps \(10\)"
        ):
            ScriptedStartWrapper(PointGoalEnv(), toward_goal, max_steps=10, min_steps=fewest)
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


def test_kept_scripted_steps_are_the_transitions_that_led_to_the_start():
    wrapped = ScriptedStartWrapper(PointGoalEnv(), toward_goal, max_steps=5, prob=1.0, keep_steps=True)
    obs, info = wrapped.reset(seed=1)
    steps = wrapped.pop_scripted_steps()
    assert len(steps) == info["scripted_steps"] >= 1 and wrapped.pop_scripted_steps() == []
    for (_, _, _, next_obs), (following, *_) in zip(steps, steps[1:]):
        np.testing.assert_array_equal(next_obs["observation"], following["observation"])
    np.testing.assert_array_equal(steps[-1][3]["observation"], obs["observation"])  # the last one ends at the start
    first, action, reward, _ = steps[0]
    np.testing.assert_allclose(action, toward_goal(first))
    assert isinstance(reward, float)
    unkept = ScriptedStartWrapper(PointGoalEnv(), toward_goal, max_steps=5, prob=1.0)
    unkept.reset(seed=1)
    assert unkept.pop_scripted_steps() == []


def test_replayed_scripted_steps_go_into_the_buffer_at_the_head_of_their_episode():
    def make():
        return gym.wrappers.TimeLimit(ScriptedStartWrapper(PointGoalEnv(), toward_goal, max_steps=5), 20)

    train = DummyVecEnv([make])
    model = DDPG("MultiInputPolicy", train, replay_buffer_class=HerReplayBuffer, learning_starts=1000, seed=0)
    callback = ScriptedStartsInTraining(prob=1.0, replay=True)
    model.learn(200, callback=callback)
    buffer = model.replay_buffer
    assert callback.replayed > 0 and buffer.pos == 200 + callback.replayed
    obs, next_obs = buffer.observations["observation"][: buffer.pos, 0], buffer.next_observations["observation"]
    starts = sorted(set(buffer.ep_start[: buffer.pos, 0]))
    for start, end in zip(starts, starts[1:]):  # every finished episode is one unbroken run of steps
        np.testing.assert_allclose(next_obs[start : end - 1, 0], obs[start + 1 : end])
    assert len(starts) >= 200 // 20


def test_replay_needs_an_off_policy_learner_and_one_env():
    from stable_baselines3 import PPO

    def make():
        return ScriptedStartWrapper(PointGoalEnv(), toward_goal, max_steps=5)

    with pytest.raises(ValueError, match=r"replay=True\) needs an off-policy learner.*PPO"):
        ppo = PPO("MultiInputPolicy", DummyVecEnv([make]), n_steps=16, batch_size=16)
        ppo.learn(16, callback=ScriptedStartsInTraining(1.0, replay=True))
    two = DummyVecEnv([make, make])
    with pytest.raises(ValueError, match="one training env; got DDPG with 2 envs"):
        DDPG("MultiInputPolicy", two, replay_buffer_class=HerReplayBuffer).learn(
            10, callback=ScriptedStartsInTraining(1.0, replay=True)
        )


class CountdownPlan(gym.Wrapper):
    """A plan of 5 steps of which each env step does one; every episode succeeds when ``succeed``."""

    def __init__(self, env, succeed=True):
        super().__init__(env)
        self.succeed = succeed

    def reset(self, **kwargs):
        obs, info = self.env.reset(**kwargs)
        self.done = 0
        return obs, {**info, "plan_length": 5}

    def step(self, action):
        obs, reward, terminated, truncated, info = self.env.step(action)
        self.done += 1
        return obs, reward, terminated, truncated, {**info, "plan_length": max(5 - self.done, 0),
                                                    "is_success": float(self.succeed)}  # fmt: skip


def test_plan_step_starts_run_the_script_until_that_many_plan_steps_are_left():
    wrapped = ScriptedStartWrapper(CountdownPlan(PointGoalEnv()), toward_goal, max_steps=20)
    wrapped.set_plan_starts([0, 0, 1])
    obs, info = wrapped.reset(seed=0)
    assert info["scripted_steps"] == 2 and info["plan_length"] == 3 and info["start_steps_left"] == 3
    assert wrapped.step(toward_goal(obs))[4]["start_steps_left"] == 3
    wrapped.set_plan_starts([0, 0, 0, 0, 0, 1])  # more steps left than the plan has: the usual start
    assert wrapped.reset()[1]["scripted_steps"] == 0
    wrapped.set_plan_starts([1, 1])
    assert {wrapped.reset()[1]["scripted_steps"] for _ in range(30)} == {3, 4}
    wrapped.set_plan_starts(None)
    assert "start_steps_left" not in wrapped.reset()[1]
    built = ScriptedStartWrapper(CountdownPlan(PointGoalEnv()), toward_goal, max_steps=20, plan_starts=[0, 1])
    assert built.reset(seed=0)[1]["scripted_steps"] == 3


def test_plan_step_starts_need_the_planners_info_and_sensible_weights():
    wrapped = ScriptedStartWrapper(PointGoalEnv(), toward_goal, max_steps=20)
    wrapped.set_plan_starts([1])
    with pytest.raises(ValueError, match="info\\['plan_length'\\].*over a PlannerSubgoalWrapper"):
        wrapped.reset(seed=0)
    for weights in ([], [-1, 2], [0, 0]):
        with pytest.raises(ValueError, match="one per plan steps left"):
            wrapped.set_plan_starts(weights)


@pytest.mark.parametrize("succeed", [True, False])
def test_the_curriculum_moves_its_frontier_back_only_as_its_starts_succeed(succeed):
    def make():
        return ScriptedStartWrapper(
            gym.wrappers.TimeLimit(CountdownPlan(PointGoalEnv(), succeed), 8), toward_goal, max_steps=20
        )

    train, evaluation = DummyVecEnv([make]), DummyVecEnv([make])
    model = DDPG("MultiInputPolicy", train, replay_buffer_class=HerReplayBuffer, learning_starts=1000, seed=0)
    curriculum = PlanStepCurriculum(threshold=1.0, window=2, verbose=0)
    model.learn(600, callback=curriculum)
    if succeed:  # back to 5 steps left, the whole plan: the usual start, where it stays
        assert [left for _, left in curriculum.moves] == [1, 2, 3, 4, 5]
        assert curriculum.weights() == [0.125, 0.125, 0.125, 0.125, 0.5]
    else:
        assert [left for _, left in curriculum.moves] == [1]
    assert evaluation.get_attr("plan_starts") == [None]
    plain = DDPG("MultiInputPolicy", DummyVecEnv([PointGoalEnv]), replay_buffer_class=HerReplayBuffer, seed=0)
    with pytest.raises(ValueError, match="needs a ScriptedStartWrapper over the planner"):
        plain.learn(10, callback=PlanStepCurriculum(0.5, 10))
    with pytest.raises(ValueError, match=r"threshold .* in \(0, 1\]"):
        PlanStepCurriculum(0.0, 10)


def test_on_the_tool_use_task_plan_step_starts_leave_that_many_steps():
    env = ScriptedStartWrapper(PlannerSubgoalWrapper(gym.make("sb3_plan/FetchToolUse-v0")), "fetch_rake", max_steps=75)
    env.set_plan_starts([0, 1])
    env.reset(seed=0)
    lengths = [env.reset()[1]["plan_length"] for _ in range(4)]
    assert sum(length <= 2 for length in lengths) >= 3  # the scripted controller solves 96 %
