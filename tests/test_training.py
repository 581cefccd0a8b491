"""A short DDPG + HER training run through the wrapper, save/load, and the switch-step buffer."""

import sys
from pathlib import Path

import numpy as np
from stable_baselines3 import DDPG, HerReplayBuffer

from sb3_plan.her import SingleSubgoalHerReplayBuffer

from conftest import make_pick_and_place

sys.path.insert(0, str(Path(__file__).parents[1] / "benchmarks"))
from controllers import fetch_blocks  # noqa: E402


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


def test_single_subgoal_buffer_stores_switch_steps_against_the_old_subgoal():
    env = make_pick_and_place()
    model = DDPG("MultiInputPolicy", env, replay_buffer_class=SingleSubgoalHerReplayBuffer, seed=2)
    buffer = model.replay_buffer
    switches = 0
    obs, _ = env.reset(seed=0)
    for _ in range(100):  # two scripted episodes, fed to the buffer as SB3's collection loop does
        action = fetch_blocks(obs)
        next_obs, reward, terminated, truncated, info = env.step(action)
        switches += info["subgoal_switched"]
        batch = lambda o: {k: v[None] for k, v in o.items()}  # noqa: E731
        buffer.add(
            batch(obs), batch(next_obs), action[None], np.array([reward]), np.array([terminated or truncated]), [info]
        )
        obs = env.reset()[0] if terminated or truncated else next_obs
    n = buffer.size()
    obs_goal = buffer.observations["desired_goal"][:n, 0]
    next_goal = buffer.next_observations["desired_goal"][:n, 0]
    assert switches >= 2
    np.testing.assert_array_equal(obs_goal, next_goal)
    rewards = env.compute_reward(buffer.next_observations["achieved_goal"][:n, 0], next_goal, None)
    np.testing.assert_array_equal(buffer.rewards[:n, 0], rewards)
    assert np.sum(rewards == 0.0) >= switches, "each switch step is the step that reached the old subgoal"
