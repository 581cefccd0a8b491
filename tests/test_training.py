"""A short DDPG + HER training run through the wrapper, save/load, and the switch-step buffer."""

import sys
from pathlib import Path

import numpy as np
from stable_baselines3 import DDPG, HerReplayBuffer

from conftest import make_pick_and_place

sys.path.insert(0, str(Path(__file__).parents[1] / "benchmarks"))


def test_three_line_example_trains_for_2000_steps():
    env = make_pick_and_place()
    model = DDPG("MultiInputPolicy", env, replay_buffer_class=HerReplayBuffer, seed=0)
    model.learn(2_000)
    assert model.num_timesteps == 2_000
    assert model.replay_buffer.size() > 0


def test_model_and_replay_buffer_survive_save_and_load(tmp_path):
    env = make_pick_and_place()
    kwargs = dict(replay_buffer_class=HerReplayBuffer, learning_starts=100, train_freq=(1, "episode"), gradient_steps=2)
    model = DDPG("MultiInputPolicy", env, seed=1, **kwargs)
    model.learn(300)
    model.save(tmp_path / "model")
    model.save_replay_buffer(tmp_path / "buffer")
    obs, _ = env.reset(seed=9)
    action, _ = model.predict(obs, deterministic=True)

    loaded = DDPG.load(tmp_path / "model", env=make_pick_and_place())
    loaded.load_replay_buffer(tmp_path / "buffer")
    assert loaded.replay_buffer.size() == model.replay_buffer.size()
    np.testing.assert_array_equal(loaded.predict(obs, deterministic=True)[0], action)
    sample = loaded.replay_buffer.sample(16, env=loaded._vec_normalize_env)
    assert sample.observations["desired_goal"].shape == (16, 6)
    loaded.learn(100, reset_num_timesteps=False)
