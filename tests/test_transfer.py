"""Starting an agent from one of a smaller task: the widened network computes the source's function."""

import numpy as np
import pytest
import torch as th
from gymnasium import spaces
from stable_baselines3 import DDPG
from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

from sb3_plan.transfer import CriticWarmupCallback, InitFromCallback, fetch_blocks_map, flat_input_map, identity_map

from stub_envs import FetchShapedEnv


def spaces_of(n_blocks):
    return FetchShapedEnv(n_blocks).observation_space


def test_fetch_blocks_map_takes_each_value_of_block_one_for_the_new_block():
    obs_map = fetch_blocks_map(spaces_of(1), spaces_of(2))["observation"]
    assert obs_map.shape == (40,)
    # FetchStack2: gripper, o1 and o2 positions, their relative positions, fingers, 3 x (o1, o2), velocities
    expected = [0, 1, 2, 3, 4, 5, 3, 4, 5, 6, 7, 8, 6, 7, 8, 9, 10]
    expected += [11, 12, 13, 11, 12, 13, 14, 15, 16, 14, 15, 16, 17, 18, 19, 17, 18, 19, 20, 21, 22, 23, 24]
    assert obs_map.tolist() == expected
    assert fetch_blocks_map(spaces_of(1), spaces_of(2))["desired_goal"].tolist() == [0, 1, 2, 3, 4, 5, 3, 4, 5]
    two_to_three = fetch_blocks_map(spaces_of(2), spaces_of(3))["observation"]
    assert two_to_three[:12].tolist() == [0, 1, 2, 3, 4, 5, 6, 7, 8, 6, 7, 8]  # o3 stands for o2
    same = fetch_blocks_map(spaces_of(2), spaces_of(2))
    assert all(same[key].tolist() == list(range(len(same[key]))) for key in same)


def test_maps_refuse_spaces_they_do_not_fit():
    with pytest.raises(ValueError, match="can only add blocks"):
        fetch_blocks_map(spaces_of(2), spaces_of(1))
    not_fetch = spaces.Dict({k: spaces.Box(-1, 1, (3,)) for k in ("achieved_goal", "desired_goal", "observation")})
    with pytest.raises(ValueError, match="not a Fetch block task"):
        fetch_blocks_map(not_fetch, spaces_of(1))
    with pytest.raises(ValueError, match="layout='fetch_blocks'"):
        identity_map(spaces_of(1), spaces_of(2))


def normalized_model(n_blocks, net_arch, path, steps):
    venv = VecNormalize(DummyVecEnv([lambda: FetchShapedEnv(n_blocks)]), norm_reward=False)
    model = DDPG("MultiInputPolicy", venv, policy_kwargs={"net_arch": net_arch}, learning_starts=10, seed=0)
    model.learn(steps)
    model.save(path / f"model{n_blocks}.zip")
    venv.save(path / f"vecnormalize{n_blocks}.pkl")
    return model, venv


def test_widened_agent_computes_the_source_function_and_takes_its_statistics(tmp_path):
    source, source_venv = normalized_model(1, [8, 8], tmp_path, 40)
    target_venv = VecNormalize(DummyVecEnv([lambda: FetchShapedEnv(2)]), norm_reward=False)
    target = DDPG("MultiInputPolicy", target_venv, policy_kwargs={"net_arch": [16, 16]}, seed=1)
    callback = InitFromCallback(
        str(tmp_path / "model1.zip"), str(tmp_path / "vecnormalize1.pkl"), layout="fetch_blocks", verbose=0
    )
    callback.init_callback(target)
    callback.on_training_start({}, {})

    input_map = fetch_blocks_map(source.observation_space, target.observation_space)
    rng = np.random.default_rng(0)
    x_source = {
        k: rng.normal(size=(5, *s.shape)).astype(np.float32) for k, s in source.observation_space.spaces.items()
    }
    x_target = {k: x_source[k][:, input_map[k]] for k in x_source}
    for key in x_target:  # the new block's values, anything at all: they start with weight 0
        repeated = np.ones(len(input_map[key]), dtype=bool)
        repeated[np.unique(input_map[key], return_index=True)[1]] = False
        x_target[key][:, repeated] = rng.normal(size=(5, repeated.sum()))
    actions = th.as_tensor(rng.uniform(-1, 1, (5, 4)).astype(np.float32))
    with th.no_grad():
        src, tgt = source.policy, target.policy
        obs_s, obs_t = src.obs_to_tensor(x_source)[0], tgt.obs_to_tensor(x_target)[0]
        th.testing.assert_close(tgt.actor(obs_t), src.actor(obs_s))
        th.testing.assert_close(tgt.actor_target(obs_t), src.actor(obs_s))
        th.testing.assert_close(tgt.critic(obs_t, actions)[0], src.critic(obs_s, actions)[0])
        th.testing.assert_close(tgt.critic_target(obs_t, actions)[0], src.critic(obs_s, actions)[0])
    for key, rms in target_venv.obs_rms.items():
        np.testing.assert_array_equal(rms.mean, source_venv.obs_rms[key].mean[input_map[key]])
        np.testing.assert_array_equal(rms.var, source_venv.obs_rms[key].var[input_map[key]])
    # gradients reach the new block's inputs: one training step changes their weights
    first = target.policy.actor.mu[0].weight
    columns = flat_input_map(input_map, source.observation_space, target.observation_space)
    new_columns = np.ones(len(columns), dtype=bool)
    new_columns[np.unique(columns, return_index=True)[1]] = False
    before = first[:, new_columns].clone()
    assert (before[:8] == 0).all() and (before[8:] != 0).any()
    target.learning_starts = 0
    target.learn(50, reset_num_timesteps=False)
    assert not th.equal(first[:, new_columns][:8], before[:8])


def test_init_from_callback_leaves_a_resumed_run_and_checks_its_arguments(tmp_path):
    normalized_model(1, [8, 8], tmp_path, 20)
    with pytest.raises(ValueError, match="unknown layout"):
        InitFromCallback(str(tmp_path / "model1.zip"), layout="blocks")
    with pytest.raises(FileNotFoundError, match="missing.zip"):
        InitFromCallback(str(tmp_path / "missing.zip"))
    resumed, _ = normalized_model(2, [16, 16], tmp_path, 20)
    weights = resumed.policy.actor.mu[0].weight.clone()
    callback = InitFromCallback(str(tmp_path / "model1.zip"), layout="fetch_blocks", verbose=0)
    callback.init_callback(resumed)
    callback.on_training_start({}, {})
    assert th.equal(resumed.policy.actor.mu[0].weight, weights)


def test_a_narrower_target_is_refused(tmp_path):
    normalized_model(1, [16, 16], tmp_path, 20)
    target = DDPG("MultiInputPolicy", FetchShapedEnv(2), policy_kwargs={"net_arch": [8, 8]})
    callback = InitFromCallback(str(tmp_path / "model1.zip"), layout="fetch_blocks", verbose=0)
    callback.init_callback(target)
    with pytest.raises(ValueError, match="at least as wide"):
        callback.on_training_start({}, {})


def test_critic_warmup_trains_the_critic_alone_until_its_step():
    model = DDPG(
        "MultiInputPolicy", FetchShapedEnv(1), policy_kwargs={"net_arch": [8]}, learning_starts=5, seed=0,
        train_freq=1, gradient_steps=1,
    )  # fmt: skip
    actor, critic = model.policy.actor.mu[0].weight, model.policy.critic.qf0[0].weight
    actor_start, critic_start = actor.clone(), critic.clone()
    warmup = CriticWarmupCallback(30, verbose=0)
    model.learn(20, callback=warmup)
    assert th.equal(actor, actor_start) and not th.equal(critic, critic_start)
    model.learn(20, callback=warmup, reset_num_timesteps=False)  # resumed before its step: still warming
    assert not warmup.frozen and actor.requires_grad
    assert not th.equal(actor, actor_start)  # trained after step 30
    with pytest.raises(ValueError, match="steps must be >= 0"):
        CriticWarmupCallback(-1)
