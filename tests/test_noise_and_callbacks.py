import numpy as np
import pytest
from stable_baselines3 import DDPG, HerReplayBuffer
from stable_baselines3.common.logger import configure

from sb3_plan.callbacks import (
    AveragedActorCallback,
    PrunedCheckpointCallback,
    SubgoalEvalCallback,
    SubgoalMetricsCallback,
)
from sb3_plan.wrappers import ObservationNoiseWrapper, PlannerSubgoalWrapper

from conftest import make_pick_and_place
from stub_envs import PointGoalEnv, point_domain


class KnownSignal(PointGoalEnv):
    """Observation dimension 0 cycles 0, 1, ..., 99 (IQR 49.5); dimension 1 is constant (IQR 0)."""

    def _obs(self):
        value = float(getattr(self, "t", 0) % 100)
        pos = np.array([value, 7.0, 0.0])
        return {"observation": pos, "achieved_goal": pos.copy(), "desired_goal": np.zeros(3)}


def test_noise_std_is_kappa_times_the_interquartile_range():
    env = ObservationNoiseWrapper(KnownSignal(), kappa=0.1, seed=0)
    env.reset(seed=0)
    assert np.all(env.noise_std["observation"] == 0)  # before the first refresh
    for _ in range(99):
        env.step(np.zeros(3, dtype=np.float32))
    std = env.noise_std["observation"]
    np.testing.assert_allclose(std, [0.1 * 49.5, 0.0, 0.0])
    samples = []
    for _ in range(400):
        obs, *_ = env.step(np.zeros(3, dtype=np.float32))
        samples.append(obs["observation"][1] - 7.0)
    assert np.all(np.array(samples) == 0.0)  # zero spread, zero noise


def test_noise_has_the_right_spread_on_a_wide_signal():
    env = ObservationNoiseWrapper(KnownSignal(), kappa=0.02, seed=1)
    env.reset(seed=1)
    noise = []
    for t in range(1, 3000):
        obs, *_ = env.step(np.zeros(3, dtype=np.float32))
        if t > 200:
            noise.append(obs["observation"][0] - (t % 100))
    assert abs(np.std(noise) - 0.02 * 49.5) < 0.1 * 0.02 * 49.5
    assert abs(np.mean(noise)) < 0.1


def test_kappa_zero_is_the_identity():
    plain, noisy = PointGoalEnv(), ObservationNoiseWrapper(PointGoalEnv(), kappa=0.0)
    a, _ = plain.reset(seed=4)
    b, _ = noisy.reset(seed=4)
    for _ in range(30):
        for key in a:
            np.testing.assert_array_equal(a[key], b[key])
        action = np.full(3, 0.3, dtype=np.float32)
        a, *_ = plain.step(action)
        b, *_ = noisy.step(action)


def test_success_is_judged_on_the_noise_free_state():
    env = PlannerSubgoalWrapper(ObservationNoiseWrapper(PointGoalEnv(), kappa=0.5, refresh=1, seed=0), point_domain())
    env.reset(seed=0)
    inner = env.unwrapped
    inner.pos = inner.goal.copy()
    obs, _, _, _, info = env.step(np.zeros(3, dtype=np.float32))
    assert info["is_success"] == 1.0
    assert not np.allclose(obs["achieved_goal"], inner.goal)  # what the agent sees is noisy


def test_bad_noise_arguments():
    with pytest.raises(ValueError, match="kappa must be >= 0"):
        ObservationNoiseWrapper(PointGoalEnv(), kappa=-0.1)
    with pytest.raises(ValueError, match="keys \\['pixels'\\]"):
        ObservationNoiseWrapper(PointGoalEnv(), kappa=0.1, keys=("pixels",))


def test_metrics_callbacks_log_subgoal_statistics(tmp_path):
    env = make_pick_and_place()
    model = DDPG(
        "MultiInputPolicy",
        env,
        replay_buffer_class=HerReplayBuffer,
        learning_starts=200,
        train_freq=(1, "episode"),
        gradient_steps=1,
        seed=0,
    )
    model.set_logger(configure(str(tmp_path), ["csv"]))
    evaluation = SubgoalEvalCallback(make_pick_and_place(), eval_freq=150, n_eval_episodes=2, verbose=0)
    model.learn(300, callback=[SubgoalMetricsCallback(), evaluation])
    import csv

    rows = list(csv.DictReader(open(tmp_path / "progress.csv")))
    train = [r for r in rows if r.get("subgoals/subgoals_reached")]
    assert train, "no training row logged subgoal statistics"
    assert 0.0 <= float(train[-1]["subgoals/cache_hit_rate"]) <= 1.0
    assert float(train[-1]["subgoals/plan_length"]) > 0
    assert 0.0 <= float(train[-1]["subgoals/plan_progress"]) <= 2.0  # the one-block plan has two steps
    evals = [r for r in rows if r.get("eval_subgoals/episodes")]
    assert evals and float(evals[-1]["eval_subgoals/episodes"]) == 2


def test_checkpoints_keep_only_the_newest_replay_buffers_and_every_model(tmp_path):
    model = DDPG("MultiInputPolicy", PointGoalEnv(), learning_starts=10, buffer_size=500, seed=0)
    saves = PrunedCheckpointCallback(20, str(tmp_path), keep_replay_buffers=2, save_replay_buffer=True)
    model.learn(100, callback=saves)
    names = sorted(path.name for path in tmp_path.iterdir())
    assert [n for n in names if "replay_buffer" in n] == [
        "rl_model_replay_buffer_100_steps.pkl",
        "rl_model_replay_buffer_80_steps.pkl",
    ]
    assert len([n for n in names if n.endswith(".zip")]) == 5  # 20, 40, ..., 100

    everything = tmp_path / "all"
    model.learn(
        60, callback=PrunedCheckpointCallback(20, str(everything), keep_replay_buffers=0, save_replay_buffer=True)
    )
    assert len(list(everything.glob("*replay_buffer*"))) == 3
    with pytest.raises(ValueError, match="keep_replay_buffers must be >= 0"):
        PrunedCheckpointCallback(20, str(tmp_path), keep_replay_buffers=-1)


def test_the_scripted_controller_under_noise_is_judged_on_the_noise_free_state():
    import sys
    from pathlib import Path

    sys.path.insert(0, str(Path(__file__).parents[1] / "benchmarks"))
    from oracle import run

    clean = run("FetchPickAndPlace-v4", episodes=4, seed=0, kappa=0.0, reach_requires_atoms=True)
    assert clean["success_rate"] == 1.0 and clean["kappa"] == 0.0 and clean["reach_requires_atoms"]
    # noise of half the spread from the 101st observation on (episodes 3-4): the controller misses
    noisy = run("FetchPickAndPlace-v4", episodes=4, seed=0, kappa=0.5)
    assert noisy["success_rate"] <= 0.5


def test_subgoal_metrics_average_the_last_episodes_as_sb3s_rollout_statistics_do():
    env = PlannerSubgoalWrapper(PointGoalEnv(), point_domain())
    model = DDPG("MultiInputPolicy", env)
    model._stats_window_size = 4  # what SAC and PPO take as stats_window_size; DDPG does not pass it on
    model.set_logger(configure(None, []))
    callback = SubgoalMetricsCallback()
    callback.init_callback(model)
    info = {"planner_time": 0.0, "plan_length": 1, "planner_cache_hits": 1, "planner_cache_misses": 1,
            "is_success": 0.0, "plan_progress": 0, "episode_no_plan": 0}  # fmt: skip
    for episode, reached in enumerate([1, 2, 3, 4, 5, 6]):  # six one-step episodes, one rollout each
        callback.update_locals({"infos": [{**info, "subgoals_reached": reached}], "dones": [True]})
        callback.on_step()
        callback.on_rollout_end()
    logged = model.logger.name_to_value
    assert logged["subgoals/subgoals_reached"] == np.mean([3, 4, 5, 6]) and logged["subgoals/episodes"] == 4
    assert "subgoals/success_rate" not in logged  # SB3's rollout/success_rate is the one


def test_tensorboard_gets_the_subgoal_curves(tmp_path):
    from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

    env = PlannerSubgoalWrapper(PointGoalEnv(), point_domain())
    model = DDPG("MultiInputPolicy", env, learning_starts=50, train_freq=(1, "episode"), gradient_steps=1,
                 tensorboard_log=str(tmp_path), seed=0)  # fmt: skip
    model.learn(200, callback=SubgoalMetricsCallback(), log_interval=1)
    (run,) = tmp_path.iterdir()
    events = EventAccumulator(str(run))
    events.Reload()
    assert {"subgoals/plan_progress", "subgoals/subgoals_reached"} <= set(events.Tags()["scalars"])


def _actor_weights(model) -> list[np.ndarray]:
    return [p.detach().numpy().copy() for p in model.actor.parameters()]


def test_the_averaged_actor_acts_between_training_rounds_and_the_live_one_trains():
    import torch

    model = DDPG("MultiInputPolicy", PointGoalEnv(), learning_starts=10, buffer_size=500, seed=0)
    averaged = AveragedActorCallback(horizon=100)
    averaged.init_callback(model)
    averaged.on_training_start({}, {})
    start = _actor_weights(model)
    with torch.no_grad():  # a training round moves the live weights
        for p in model.actor.parameters():
            p.add_(1.0)
    model.num_timesteps += 100
    averaged.on_rollout_start()
    rate = 1 - np.exp(-1.0)
    for acting, before in zip(_actor_weights(model), start):
        np.testing.assert_allclose(acting, before + rate, rtol=1e-5, atol=1e-5)
    averaged.on_rollout_end()  # the next training round starts from the live weights
    for live, before in zip(_actor_weights(model), start):
        np.testing.assert_allclose(live, before + 1.0, rtol=1e-6, atol=1e-6)
    averaged.on_training_end()
    for acting, before in zip(_actor_weights(model), start):
        np.testing.assert_allclose(acting, before + rate, rtol=1e-5, atol=1e-5)


def test_a_model_trained_with_the_averaged_actor_ends_holding_the_average():
    model = DDPG("MultiInputPolicy", PointGoalEnv(), learning_starts=20, buffer_size=500, seed=0,
                 train_freq=(10, "step"), gradient_steps=5)  # fmt: skip
    averaged = AveragedActorCallback(horizon=1e9)  # an average that hardly moves
    start = _actor_weights(model)
    model.learn(200, callback=averaged)
    for acting, before in zip(_actor_weights(model), start):
        np.testing.assert_allclose(acting, before, atol=1e-5)
    assert any(not np.allclose(live.numpy(), before) for live, before in zip(averaged._live, start))


def test_the_averaged_actor_rejects_bad_arguments():
    from stable_baselines3 import PPO

    with pytest.raises(ValueError, match="horizon is the average's time constant"):
        AveragedActorCallback(horizon=0)
    model = PPO("MultiInputPolicy", PointGoalEnv(), n_steps=16, batch_size=16)
    with pytest.raises(ValueError, match="needs an off-policy actor-critic learner"):
        model.learn(16, callback=AveragedActorCallback(horizon=10))


def test_two_averaged_actors_on_one_model_are_refused():
    model = DDPG("MultiInputPolicy", PointGoalEnv(), learning_starts=10, buffer_size=500, seed=0)
    with pytest.raises(ValueError, match="already acts with another AveragedActorCallback"):
        model.learn(20, callback=[AveragedActorCallback(horizon=10), AveragedActorCallback(horizon=10)])
    model.learn(20, callback=AveragedActorCallback(horizon=10))  # one is fine after the refusal
