"""SubgoalHerReplayBuffer: real samples bootstrap on their own goal, as the seed paper's learner does."""

import numpy as np
from stable_baselines3 import DDPG, HerReplayBuffer
from stable_baselines3.common.vec_env import DummyVecEnv

from sb3_plan.replay import SubgoalHerReplayBuffer

from stub_envs import PointGoalEnv


def _filled(buffer_class, switch_at=3, steps=6):
    """One episode of the point, its goal switched to another point after step ``switch_at`` (as the
    planner wrapper switches subgoals); the stored reward is the env's for the goal in force."""
    venv = DummyVecEnv([PointGoalEnv])
    env = venv.envs[0]
    buffer = buffer_class(100, env.observation_space, env.action_space, env=venv, n_sampled_goal=4)
    pos, first, second = np.zeros(3), np.full(3, 0.3), np.full(3, -0.3)
    for t in range(steps):
        goal, next_goal = (first if t < switch_at else second), (first if t + 1 < switch_at else second)
        new_pos = first if t + 1 == switch_at else pos + 0.01  # the first goal reached at step switch_at
        obs = {"observation": pos[None], "achieved_goal": pos[None], "desired_goal": goal[None]}
        next_obs = {"observation": new_pos[None], "achieved_goal": new_pos[None], "desired_goal": next_goal[None]}
        reward = env.compute_reward(new_pos, goal, None)
        buffer.add(obs, next_obs, np.zeros((1, 3)), np.array([reward]), np.array([t == steps - 1]), [{}])
        pos = new_pos
    return buffer


def test_a_real_sample_at_a_subgoal_switch_keeps_its_own_goal():
    index, env_index = np.array([2]), np.array([0])  # the step that reaches the first goal
    plain = _filled(HerReplayBuffer)._get_real_samples(index, env_index)
    ours = _filled(SubgoalHerReplayBuffer)._get_real_samples(index, env_index)
    assert np.allclose(plain.next_observations["desired_goal"].numpy(), -0.3)  # SB3: the next subgoal
    assert np.allclose(ours.next_observations["desired_goal"].numpy(), 0.3)  # ours: the goal it was taken for
    assert ours.rewards.item() == 0.0 == plain.rewards.item()  # it reached that goal


def test_away_from_a_switch_real_samples_are_herreplaybuffers():
    index, env_index = np.array([0, 1, 3, 4, 5]), np.zeros(5, dtype=int)
    plain = _filled(HerReplayBuffer)._get_real_samples(index, env_index)
    ours = _filled(SubgoalHerReplayBuffer)._get_real_samples(index, env_index)
    for field in ("observations", "next_observations"):
        for key, values in getattr(plain, field).items():
            assert np.array_equal(getattr(ours, field)[key].numpy(), values.numpy()), (field, key)
    for field in ("actions", "rewards", "dones"):
        assert np.array_equal(getattr(ours, field).numpy(), getattr(plain, field).numpy()), field


def test_ddpg_trains_with_it():
    model = DDPG("MultiInputPolicy", PointGoalEnv(), replay_buffer_class=SubgoalHerReplayBuffer, learning_starts=60,
                 policy_kwargs={"net_arch": [8]}, train_freq=(1, "episode"), gradient_steps=2, seed=0)  # fmt: skip
    model.learn(150)
    batch = model.replay_buffer.sample(16, model.get_vec_normalize_env())
    assert batch.rewards.shape == (16, 1) and set(np.unique(batch.rewards.numpy())) <= {-1.0, 0.0}
