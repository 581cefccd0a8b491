"""SB3 callbacks that log what the planner and the subgoals do, beside SB3's own statistics,
a checkpoint callback that bounds the disk its replay buffers take, two that turn on scripted
starts in the training env (a fixed spread, or a reverse curriculum in plan steps), and one that
acts and evaluates with an averaged actor.

The logging ones read the ``info`` that :class:`~sb3_plan.wrappers.PlannerSubgoalWrapper` writes, so
they work under any VecEnv and with rl-zoo3 (``callback: sb3_plan.callbacks.SubgoalMetricsCallback``).
"""

from __future__ import annotations

import math
import re
import weakref
from collections import deque
from pathlib import Path
from typing import Any

import numpy as np
import torch
from stable_baselines3.common.callbacks import BaseCallback, CheckpointCallback, EvalCallback


class _EpisodeStats:
    """Per-env accumulators of one episode's subgoal statistics, the episodes finished since the last
    record, and (with ``window``) the last ``window`` finished episodes."""

    def __init__(self, window: int | None = None) -> None:
        self.finished: list[dict[str, float]] = []
        self.recent: deque[dict[str, float]] = deque(maxlen=window)
        self._running: dict[int, dict[str, float]] = {}

    def add(self, env_index: int, info: dict[str, Any], done: bool) -> None:
        if "subgoals_reached" not in info:
            return
        ep = self._running.setdefault(env_index, {"steps": 0, "planner_time": 0.0, "plan_length": 0.0})
        ep["steps"] += 1
        ep["planner_time"] += float(info["planner_time"])
        ep["plan_length"] += max(float(info["plan_length"]), 0.0)
        ep["hits"], ep["misses"] = float(info["planner_cache_hits"]), float(info["planner_cache_misses"])
        if done:
            self.finished.append(
                {
                    "success": float(info["is_success"]),
                    "subgoals_reached": float(info["subgoals_reached"]),
                    "plan_progress": float(info["plan_progress"]),
                    "plan_length": ep["plan_length"] / ep["steps"],
                    "planner_time_per_step": ep["planner_time"] / ep["steps"],
                    "no_plan": float(info["episode_no_plan"] > 0),
                    "cache_hit_rate": ep["hits"] / max(ep["hits"] + ep["misses"], 1.0),
                }
            )
            self.recent.append(self.finished[-1])
            del self._running[env_index]

    def record(self, logger, prefix: str, timesteps: int = 0, csv_path: str | None = None) -> None:
        """The CSV row: the episodes finished since the last record; the logger: those, or with a
        window the last ``window`` episodes, as SB3's ``rollout/`` statistics are."""
        if not self.finished:
            return
        if csv_path is not None:
            _append_csv(csv_path, {"timesteps": timesteps, "episodes": len(self.finished), **_mean(self.finished)})
        episodes = list(self.recent) if self.recent.maxlen else self.finished
        mean = _mean(episodes)
        logger.record(f"{prefix}/subgoals_reached", mean["subgoals_reached"])
        logger.record(f"{prefix}/plan_progress", mean["plan_progress"])
        logger.record(f"{prefix}/plan_length", mean["plan_length"])
        logger.record(f"{prefix}/cache_hit_rate", mean["cache_hit_rate"])
        logger.record(f"{prefix}/planner_time_per_step", mean["planner_time_per_step"])
        logger.record(f"{prefix}/episodes_without_plan", mean["no_plan"])
        logger.record(f"{prefix}/episodes", len(episodes))
        self.finished.clear()


def _mean(episodes: list[dict[str, float]]) -> dict[str, float]:
    return {k: float(np.mean([e[k] for e in episodes])) for k in episodes[0]}


def _append_csv(path: str, row: dict[str, float]) -> None:
    import csv
    import os

    new = not os.path.exists(path)
    with open(path, "a", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(row))
        if new:
            writer.writeheader()
        writer.writerow(row)


class SubgoalMetricsCallback(BaseCallback):
    """Log the mean subgoals reached and plan steps done (``plan_progress``) per episode, plan
    length, plan-cache hit rate, planner time per step and the share of episodes without a plan,
    over the last ``stats_window_size`` episodes (the model's, 100 by default, as SB3's
    ``rollout/`` statistics), under ``subgoals/`` in SB3's logger (stdout, CSV, TensorBoard). The
    final goal's success is SB3's ``rollout/success_rate``. With ``log_path``, each rollout's
    finished episodes are also a row of a CSV file of their own (rl-zoo3 configures no CSV logger)."""

    def __init__(self, log_path: str | None = None, verbose: int = 0):
        super().__init__(verbose)
        self.log_path = log_path
        self._stats = _EpisodeStats()

    def _init_callback(self) -> None:
        self._stats = _EpisodeStats(window=self.model._stats_window_size)

    def _on_step(self) -> bool:
        for i, (info, done) in enumerate(zip(self.locals["infos"], self.locals["dones"])):
            self._stats.add(i, info, bool(done))
        return True

    def _on_rollout_end(self) -> None:
        self._stats.record(self.logger, "subgoals", self.num_timesteps, self.log_path)


class SubgoalEvalCallback(EvalCallback):
    """SB3's EvalCallback, also logging the evaluation episodes' subgoal statistics under ``eval_subgoals/``."""

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self._eval_stats = _EpisodeStats()

    def _log_success_callback(self, locals_: dict[str, Any], globals_: dict[str, Any]) -> None:
        super()._log_success_callback(locals_, globals_)
        self._eval_stats.add(locals_["i"], locals_["info"], bool(locals_["done"]))

    def _on_step(self) -> bool:
        keep_going = super()._on_step()
        if self._eval_stats.finished:  # EvalCallback has dumped its own numbers: dump ours at the same step
            self._eval_stats.record(self.logger, "eval_subgoals")
            self.logger.dump(self.num_timesteps)
        return keep_going


class PrunedCheckpointCallback(CheckpointCallback):
    """SB3's CheckpointCallback that keeps only the newest ``keep_replay_buffers`` replay buffers of
    its folder; every model and VecNormalize save stays. Each replay buffer is the whole buffer
    (about 0.5 GB for FetchStack2's 500k transitions), so a long run's saves would otherwise fill
    the disk. A resume needs only the newest; an older one is kept for a fork at that step.
    ``keep_replay_buffers=0`` keeps them all."""

    def __init__(self, save_freq: int, save_path: str, keep_replay_buffers: int = 2, **kwargs):
        super().__init__(save_freq, save_path, **kwargs)
        if keep_replay_buffers < 0:
            raise ValueError(f"keep_replay_buffers must be >= 0 (0 keeps all), got {keep_replay_buffers}")
        self.keep_replay_buffers = keep_replay_buffers

    def _on_step(self) -> bool:
        result = super()._on_step()
        if self.keep_replay_buffers and self.n_calls % self.save_freq == 0:
            pattern = re.compile(rf"{re.escape(self.name_prefix)}_replay_buffer_(\d+)_steps\.pkl")
            found = [
                (int(m.group(1)), path)
                for path in Path(self.save_path).iterdir()
                if (m := pattern.fullmatch(path.name))
            ]
            for _, path in sorted(found)[: -self.keep_replay_buffers]:
                path.unlink()
        return result


class ScriptedStartsInTraining(BaseCallback):
    """Start ``prob`` of the training env's episodes along a scripted run: sets the
    :class:`~sb3_plan.wrappers.ScriptedStartWrapper` of the training env (not the evaluation env's,
    which rl-zoo3 builds with the same wrappers) when training starts, so from the second training
    episode on (SB3 resets the env before).

    With ``replay``, the scripted steps go into the replay buffer too, at the head of the episode
    they start, so an off-policy learner (DDPG, TD3, SAC) learns from them as from its own steps and
    HER relabels them with the goals that episode reaches. They land where SB3 would have stored
    them: after the last episode's final transition, which SB3 stores after this callback's step,
    so each start's steps are added at the step after its reset. One training env only.
    rl-zoo3: ``callback: [{sb3_plan.callbacks.ScriptedStartsInTraining: {prob: 0.5, replay: true}}]``."""

    def __init__(self, prob: float, replay: bool = False, verbose: int = 0):
        super().__init__(verbose)
        if not 0.0 <= prob <= 1.0:
            raise ValueError(f"prob is a probability in [0, 1], got {prob}")
        self.prob, self.replay = float(prob), bool(replay)
        self._pending: list[tuple] = []
        self.replayed = 0
        """How many scripted steps went into the replay buffer."""

    def _on_training_start(self) -> None:
        needs = "ScriptedStartsInTraining needs a ScriptedStartWrapper in"
        _set_scripted_starts(self.training_env, "set_start_prob", self.prob, needs)
        _set_scripted_starts(self.training_env, "set_keep_steps", self.replay, needs)
        if self.replay and (self.training_env.num_envs != 1 or getattr(self.model, "replay_buffer", None) is None):
            raise ValueError(
                "ScriptedStartsInTraining(replay=True) needs an off-policy learner with a replay buffer and one "
                f"training env; got {type(self.model).__name__} with {self.training_env.num_envs} envs"
            )

    def _on_step(self) -> bool:
        if self.replay:
            space = self.training_env.action_space
            for obs, action, reward, next_obs in self._pending:
                buffer_action = self.model.policy.scale_action(np.clip(action, space.low, space.high))[None]
                self.model.replay_buffer.add(
                    _one_env(obs), _one_env(next_obs), buffer_action, np.array([reward]), np.array([False]),
                    [{"scripted": True}],
                )  # fmt: skip
            self.replayed += len(self._pending)
            # a start's steps happen in the reset that follows an episode's end, in this step if it ended
            self._pending = self.training_env.env_method("pop_scripted_steps")[0] if self.locals["dones"][0] else []
        return True


class PlanStepCurriculum(BaseCallback):
    """A reverse curriculum in plan steps: start the training env's episodes ``steps_left`` plan steps
    from the end of a scripted run (:meth:`~sb3_plan.wrappers.ScriptedStartWrapper.set_plan_starts`),
    and move that frontier one plan step back once ``threshold`` of the last ``window`` episodes
    started there succeed. A share ``frontier_share`` of the episodes start at the frontier, the rest
    spread evenly over the plan steps after it, which it has passed. Once the frontier's starts are
    all the usual start (the plan is no longer than the frontier), it stays.

    A step no stage skips: each stage begins where the last one's starts ended, and lasts as long
    as its own starts need, not a fixed budget. The evaluation env keeps the usual start.
    ``steps_left`` is the first frontier; a resumed run starts there again and walks back at the
    same threshold. The frontier and its success are under ``curriculum/`` in SB3's logger.
    rl-zoo3: ``callback: [{sb3_plan.callbacks.PlanStepCurriculum: {threshold: 0.5, window: 30}}]``."""

    def __init__(
        self, threshold: float, window: int, frontier_share: float = 0.5, steps_left: int = 1, verbose: int = 1
    ):
        super().__init__(verbose)
        if not 0.0 < threshold <= 1.0:
            raise ValueError(f"threshold is the frontier's success rate to move on at, in (0, 1]; got {threshold}")
        if int(window) < 1:
            raise ValueError(f"window is how many frontier episodes the success rate is over, at least 1; got {window}")
        if not 0.0 < frontier_share <= 1.0:
            raise ValueError(f"frontier_share is the share of starts at the frontier, in (0, 1]; got {frontier_share}")
        if int(steps_left) < 1:
            raise ValueError(
                f"steps_left is the first frontier in plan steps from the end, at least 1; got {steps_left}"
            )
        self.threshold, self.frontier_share = float(threshold), float(frontier_share)
        self.steps_left = int(steps_left)
        self._recent: deque[tuple[float, bool]] = deque(maxlen=int(window))
        self.moves: list[tuple[int, int]] = []
        """(timestep, steps_left) at each move of the frontier."""
        self._success: float | None = None  # over the last full window of frontier episodes

    def weights(self) -> list[float]:
        """The start weights for plan steps left 1, 2, ..., ``steps_left``."""
        if self.steps_left == 1:
            return [1.0]
        rest = (1.0 - self.frontier_share) / (self.steps_left - 1)
        return [rest] * (self.steps_left - 1) + [self.frontier_share]

    def _on_training_start(self) -> None:
        needs = "PlanStepCurriculum needs a ScriptedStartWrapper over the planner in"
        _set_scripted_starts(self.training_env, "set_plan_starts", self.weights(), needs)
        self.moves.append((self.num_timesteps, self.steps_left))

    def _on_step(self) -> bool:
        for info, done in zip(self.locals["infos"], self.locals["dones"]):
            if done and info.get("start_steps_left") == self.steps_left:
                self._recent.append((float(info.get("is_success", 0.0)), info.get("scripted_steps", 0) > 0))
                self._frontier_finished()
        return True

    def _frontier_finished(self) -> None:
        """After an episode from the frontier: move the frontier if the full window succeeded."""
        if len(self._recent) < self._recent.maxlen:
            return
        success = self._success = float(np.mean([s for s, _ in self._recent]))
        if success >= self.threshold and any(scripted for _, scripted in self._recent):
            self.steps_left += 1
            self._recent.clear()
            self._success = None  # the new frontier has no full window yet
            self.training_env.env_method("set_plan_starts", self.weights())
            self.moves.append((self.num_timesteps, self.steps_left))
            if self.verbose:
                print(
                    f"PlanStepCurriculum: at step {self.num_timesteps} the starts move to {self.steps_left} plan "
                    f"steps from the end ({success:.0%} of the last {self._recent.maxlen} there succeeded)"
                )

    def _on_rollout_end(self) -> None:
        self.logger.record("curriculum/steps_left", self.steps_left)
        if self._success is not None:
            self.logger.record("curriculum/frontier_success", self._success)


def _set_scripted_starts(training_env, method: str, value: Any, needs: str) -> None:
    """Call ``method(value)`` on the training env's ScriptedStartWrapper; without one, say what ``needs`` it."""
    try:
        training_env.env_method(method, value)
    except AttributeError as error:
        raise ValueError(
            f"{needs} the training env (rl-zoo3: add {{sb3_plan.wrappers.ScriptedStartWrapper: {{controller: ..., "
            "max_steps: ...}} after the planner in env_wrapper)"
        ) from error


def _one_env(obs: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
    """A dict observation as a one-env VecEnv's (a leading axis of 1)."""
    return {key: value[None] for key, value in obs.items()}


_ACTING_AVERAGES: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()
"""Each model's AveragedActorCallback, with the learn() run it serves: two in one run would swap
each other's weights."""


class AveragedActorCallback(BaseCallback):
    """Act and evaluate with an exponential moving average of the actor's weights; train the live one.

    An off-policy learner (DDPG, TD3, SAC, TQC) trains its actor between rollouts. This callback puts
    the live weights back into the actor before each training round and, after it, moves an average
    toward them by ``1 - exp(-n / horizon)`` for the ``n`` env steps since the last round and loads the
    average for the next rollout. So the training env's actions, rl-zoo3's evaluations and the
    checkpoints saved during a rollout come from the average, whose time constant is ``horizon`` env
    steps, and one training round cannot turn the agent's command around. The model left when
    training ends holds the average too, so a resumed run trains on from it (its live weights are
    not saved). rl-zoo3: ``callback: [{sb3_plan.callbacks.AveragedActorCallback: {horizon: 10000}}]``."""

    def __init__(self, horizon: float, verbose: int = 0):
        super().__init__(verbose)
        if not horizon > 0:
            raise ValueError(f"horizon is the average's time constant in env steps, > 0; got {horizon}")
        self.horizon = float(horizon)
        self._average: list[torch.Tensor] = []
        self._live: list[torch.Tensor] = []
        self._averaged_at = 0
        self._acting_with_average = False

    def _weights(self) -> list[torch.Tensor]:
        return [parameter.data for parameter in self.model.actor.parameters()]

    def _on_training_start(self) -> None:
        if not isinstance(getattr(self.model, "actor", None), torch.nn.Module):
            raise ValueError(
                "AveragedActorCallback needs an off-policy actor-critic learner with an actor network (DDPG, TD3, "
                f"SAC, TQC); got {type(self.model).__name__}"
            )
        this_run = getattr(self.model, "start_time", None)  # set anew by each learn()
        run, other = _ACTING_AVERAGES.get(self.model, (this_run, self))
        if run == this_run and other is not self:
            raise ValueError(
                "the model already acts with another AveragedActorCallback; give it one (the zoo's SAC entries "
                "have one already)"
            )
        _ACTING_AVERAGES[self.model] = (this_run, self)
        self._average = [weight.clone() for weight in self._weights()]
        self._live = [weight.clone() for weight in self._weights()]
        self._averaged_at = self.model.num_timesteps
        self._acting_with_average = False

    def _act_with_average(self) -> None:
        if self._acting_with_average:
            return
        rate = 1.0 - math.exp(-(self.model.num_timesteps - self._averaged_at) / self.horizon)
        self._averaged_at = self.model.num_timesteps
        with torch.no_grad():
            for average, live, weight in zip(self._average, self._live, self._weights()):
                live.copy_(weight)
                average.lerp_(weight, rate)
                weight.copy_(average)
        self._acting_with_average = True

    def _on_rollout_start(self) -> None:
        self._act_with_average()

    def _on_rollout_end(self) -> None:
        with torch.no_grad():
            for live, weight in zip(self._live, self._weights()):
                weight.copy_(live)
        self._acting_with_average = False

    def _on_step(self) -> bool:
        return True

    def _on_training_end(self) -> None:
        self._act_with_average()
        _ACTING_AVERAGES.pop(self.model, None)
