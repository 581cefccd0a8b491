import gymnasium as gym
import numpy as np
import pytest
from stable_baselines3 import DDPG
from stable_baselines3.common.vec_env import DummyVecEnv

import sb3_plan  # noqa: F401
from sb3_plan.replay import WindowedHerReplayBuffer


def _filled_buffer(window: int, strategy: str = "future") -> WindowedHerReplayBuffer:
    env = DummyVecEnv([lambda: gym.make("sb3_plan/PointFourRooms-v0", max_episode_steps=60)])
    kwargs = dict(future_window=window, goal_selection_strategy=strategy)
    model = DDPG("MultiInputPolicy", env, replay_buffer_class=WindowedHerReplayBuffer, replay_buffer_kwargs=kwargs,
                 learning_starts=1000, buffer_size=1000, seed=0)  # fmt: skip
    model.learn(180)  # three episodes, no gradient step
    return model.replay_buffer


def test_relabelled_goals_come_from_the_next_window_of_the_same_episode():
    buffer, window = _filled_buffer(5), 5
    achieved = buffer.next_observations["achieved_goal"][:, 0]
    indices = np.arange(buffer.pos)
    goals = buffer._sample_goals(indices, np.zeros_like(indices))
    for i, goal in zip(indices, goals):
        end = (i // 60 + 1) * 60
        reachable = achieved[i : min(i + window, end)]
        assert np.isclose(reachable, goal).all(axis=1).any(), i
    episode_end = buffer._sample_goals(np.array([59, 119]), np.zeros(2, dtype=int))
    assert np.allclose(episode_end, achieved[[59, 119]])  # the last step relabels with its own next goal


def test_a_window_needs_the_future_strategy_and_a_whole_number_of_steps():
    with pytest.raises(ValueError, match="'future' strategy; got 'final'"):
        _filled_buffer(5, strategy="final")
    with pytest.raises(ValueError, match="future_window must be a whole number"):
        _filled_buffer(0)
