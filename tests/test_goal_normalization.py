"""share_goal_statistics: relabelled goals are normalised as the achieved goals they come from."""

import numpy as np
import pytest
from stable_baselines3 import DDPG, HerReplayBuffer
from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize, sync_envs_normalization

from sb3_plan.goal_normalization import SharedGoalStatistics, share_goal_statistics

from stub_envs import PointGoalEnv


class FixedSubgoalEnv(PointGoalEnv):
    """The point with a goal that never varies, as a subgoal slot at the table's height."""

    def reset(self, *, seed=None, options=None):
        obs, info = super().reset(seed=seed, options=options)
        self.goal = np.full(3, 0.3)
        return self._obs(), info


def _stepped(share: bool, steps: int = 60) -> VecNormalize:
    venv = VecNormalize(DummyVecEnv([FixedSubgoalEnv]), norm_reward=False)
    if share:
        share_goal_statistics(venv)
    venv.seed(0)
    venv.reset()
    for _ in range(steps):
        venv.step(np.random.default_rng(0).uniform(-1, 1, (1, 3)).astype(np.float32))
    return venv


def _relabelled(venv: VecNormalize) -> dict:
    """An observation whose desired goal is an achieved position, as HER relabels it."""
    achieved = np.array([[0.9, -0.8, 0.5]])
    return venv.normalize_obs({"observation": achieved, "achieved_goal": achieved, "desired_goal": achieved.copy()})


def test_without_sharing_a_relabelled_goal_is_clipped_by_the_subgoals_statistics():
    normalised = _relabelled(_stepped(share=False))
    assert np.allclose(np.abs(normalised["desired_goal"]), 10.0)  # clip_obs: every relabelled goal looks alike


def test_shared_statistics_normalise_a_relabelled_goal_as_the_achieved_goal():
    venv = _stepped(share=True)
    assert venv.obs_rms["desired_goal"] is venv.obs_rms["achieved_goal"]
    normalised = _relabelled(venv)
    assert np.allclose(normalised["desired_goal"], normalised["achieved_goal"])
    assert np.all(np.abs(normalised["desired_goal"]) < 10.0)


def test_the_sharing_survives_a_save_and_the_evaluation_envs_copy(tmp_path):
    venv = _stepped(share=True)
    venv.save(str(tmp_path / "vecnormalize.pkl"))
    loaded = VecNormalize.load(str(tmp_path / "vecnormalize.pkl"), DummyVecEnv([FixedSubgoalEnv]))
    assert loaded.obs_rms["desired_goal"] is loaded.obs_rms["achieved_goal"]
    eval_env = VecNormalize(DummyVecEnv([FixedSubgoalEnv]), training=False, norm_reward=False)
    sync_envs_normalization(venv, eval_env)
    assert eval_env.obs_rms["desired_goal"] is eval_env.obs_rms["achieved_goal"]
    assert np.allclose(eval_env.obs_rms["achieved_goal"].mean, venv.obs_rms["achieved_goal"].mean)


def test_a_normaliser_without_both_goal_keys_is_refused():
    venv = VecNormalize(DummyVecEnv([FixedSubgoalEnv]), norm_obs_keys=["observation", "achieved_goal"])
    with pytest.raises(ValueError, match=r"does not normalise \['desired_goal'\].*norm_obs_keys"):
        share_goal_statistics(venv)


def test_the_callback_shares_the_training_envs_statistics_and_refuses_an_env_without_vecnormalize():
    venv = VecNormalize(DummyVecEnv([FixedSubgoalEnv]), norm_reward=False)
    model = DDPG("MultiInputPolicy", venv, replay_buffer_class=HerReplayBuffer, learning_starts=100, seed=0)
    model.learn(150, callback=SharedGoalStatistics())
    assert venv.obs_rms["desired_goal"] is venv.obs_rms["achieved_goal"]
    plain = DDPG("MultiInputPolicy", DummyVecEnv([FixedSubgoalEnv]), replay_buffer_class=HerReplayBuffer, seed=0)
    with pytest.raises(ValueError, match="needs a VecNormalize training env"):
        plain.learn(10, callback=SharedGoalStatistics())


def test_goal_statistics_reads_saved_statistics_and_tells_the_clipped_from_the_shared(tmp_path, capsys):
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))
    from goal_statistics import print_saved

    for share in (False, True):
        _stepped(share).save(str(tmp_path / f"shared_{share}.pkl"))
    print_saved([str(tmp_path / "shared_False.pkl"), str(tmp_path / "shared_True.pkl")])
    own, shared = capsys.readouterr().out.strip().splitlines()[2:]
    assert own.endswith("| no | 100 % of values |")  # the fixed subgoal's statistics clip every relabelled goal
    assert shared.endswith("| yes | 0 % of values |")
