"""ScriptedStartWrapper: training episodes that start part of the way along a scripted run."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

import gymnasium as gym
import numpy as np

from sb3_plan import controllers

Controller = Callable[[dict[str, np.ndarray]], np.ndarray]


class ScriptedStartWrapper(gym.Wrapper):
    """With probability ``prob``, end each reset with ``min_steps`` to ``max_steps`` steps of a scripted controller.

    A subgoal the agent has never come near teaches it nothing: HER relabels with the goals it
    reached, and the planner's later subgoals (the rake behind the block, the block at its
    target) lie where random actions never go. Starting some episodes where a scripted run left
    off puts the agent beside each later subgoal in turn, as a reverse curriculum does (Florensa et
    al., 2017), with one fixed spread of starts. The controller reads the wrapper's observation, so
    this wrapper sits over :class:`PlannerSubgoalWrapper`::

        env = ScriptedStartWrapper(PlannerSubgoalWrapper(gym.make("sb3_plan/FetchToolUse-v0")),
                                   "fetch_rake", max_steps=60, prob=0.5)

    The scripted steps happen inside ``reset``: the agent and VecNormalize see none of them (its
    replay buffer neither, unless they are kept: ``keep_steps``), but the env's time limit counts
    them (an episode started after k steps has k fewer left), and so do a Monitor below and the
    plan's progress in ``info``. An episode that ends during them starts over from the usual start.
    ``info["scripted_steps"]`` says how many steps a reset took. Evaluate from the usual start:
    ``prob=0`` (the default) makes the wrapper a pass-through, and rl-zoo3 gives the evaluation env
    the same wrappers, so set ``prob`` in the training env only with
    :class:`~sb3_plan.callbacks.ScriptedStartsInTraining`.

    :meth:`set_plan_starts` counts a start in plan steps instead: the scripted run goes on until the
    plan has ``r`` steps left (``info["plan_length"]``), ``r`` drawn per reset; a reverse curriculum
    (:class:`~sb3_plan.callbacks.PlanStepCurriculum`) moves ``r`` back one plan step at a time.

    Args:
        env: the planner's env (its observation is what the controller reads).
        controller: a function from observation to action, or the name of one in
            :mod:`sb3_plan.controllers` (``"fetch_rake"``, ``"fetch_blocks"``, ``"point_mass"``).
        max_steps: the most scripted steps; the number is drawn uniformly from min_steps..max_steps.
        prob: the share of resets that start along the scripted run.
        seed: seeds the draws; ``reset(seed=...)`` seeds them again.
        keep_steps: keep the last reset's scripted transitions for :meth:`pop_scripted_steps`
            (``ScriptedStartsInTraining(replay=True)`` puts them in the replay buffer).
        min_steps: the fewest scripted steps (1: starts anywhere along the run; more: only its later
            part, a stage that practises the plan's last steps).
        plan_starts: start weights per plan steps left, as :meth:`set_plan_starts` takes them (for
            an env that always starts there, such as a probe's).
    """

    def __init__(
        self,
        env: gym.Env,
        controller: Controller | str,
        max_steps: int,
        prob: float = 0.0,
        seed: int | None = None,
        keep_steps: bool = False,
        min_steps: int = 1,
        plan_starts: Sequence[float] | None = None,
    ):
        super().__init__(env)
        if isinstance(controller, str):
            names = sorted({fn.__name__ for fn in controllers.CONTROLLERS.values()})
            if controller not in names:
                raise ValueError(f"no scripted controller named {controller!r} in sb3_plan.controllers; it has {names}")
            controller = getattr(controllers, controller)
        if not callable(controller):
            raise TypeError(f"controller must be a function from observation to action or its name, got {controller!r}")
        if int(max_steps) < 1:
            raise ValueError(f"max_steps is the most scripted steps at a reset, at least 1; got {max_steps}")
        if not 1 <= int(min_steps) <= int(max_steps):
            raise ValueError(
                f"min_steps is the fewest scripted steps at a reset, from 1 to max_steps ({max_steps}); got {min_steps}"
            )
        self.controller = controller
        self.min_steps, self.max_steps = int(min_steps), int(max_steps)
        self.set_start_prob(prob)
        self._rng = np.random.default_rng(seed)
        self.keep_steps = bool(keep_steps)
        self._kept: list[tuple] = []
        self.plan_starts: np.ndarray | None = None
        self._start_info: dict[str, int] = {}
        self.set_plan_starts(plan_starts)

    def set_keep_steps(self, keep: bool) -> None:
        """Keep (or stop keeping) the scripted transitions of each reset."""
        self.keep_steps = bool(keep)
        self._kept = []

    def pop_scripted_steps(self) -> list[tuple]:
        """The scripted transitions kept since the last call, in order, as ``(obs, action, reward,
        next_obs)``: the steps of the last scripted start and of any before it not yet popped."""
        kept, self._kept = self._kept, []
        return kept

    def set_start_prob(self, prob: float) -> None:
        """Set the share of resets that start along the scripted run."""
        if not 0.0 <= prob <= 1.0:
            raise ValueError(f"prob is a probability in [0, 1], got {prob}")
        self.prob = float(prob)

    def set_plan_starts(self, weights: Sequence[float] | None) -> None:
        """Start every reset where the scripted run leaves ``r`` plan steps, ``r`` drawn with
        probability ``weights[r - 1]`` (normalised). The run stops at the first step whose plan has at
        most ``r`` steps left, or after ``max_steps``; an ``r`` at or past the usual start's plan
        length is the usual start. Each step's ``info["start_steps_left"]`` is the episode's ``r``.
        None goes back to the step counts (``prob``, ``min_steps``, ``max_steps``)."""
        if weights is None:
            self.plan_starts = None
            return
        weights = np.asarray(weights, dtype=float)
        if weights.ndim != 1 or not len(weights) or (weights < 0).any() or not weights.sum() > 0:
            raise ValueError(
                f"plan-step start weights are a list of non-negative numbers, one per plan steps left (1, 2, ...), "
                f"with a positive sum; got {weights.tolist()}"
            )
        self.plan_starts = weights / weights.sum()

    def reset(self, *, seed: int | None = None, options: dict | None = None) -> tuple[dict, dict[str, Any]]:
        if seed is not None:
            self._rng = np.random.default_rng(seed)
        obs, info = self.env.reset(seed=seed, options=options)
        steps, kept, left = 0, [], None
        if self.plan_starts is not None:
            if "plan_length" not in info:
                raise ValueError(
                    "plan-step starts read info['plan_length'], which this env does not give: put the "
                    "ScriptedStartWrapper over a PlannerSubgoalWrapper"
                )
            left = 1 + int(self._rng.choice(len(self.plan_starts), p=self.plan_starts))
            budget = 0 if info["plan_length"] <= left else self.max_steps
        elif self.prob and self._rng.uniform() < self.prob:
            budget = int(self._rng.integers(self.min_steps, self.max_steps + 1))
        else:
            budget = 0
        for _ in range(budget):
            action = self.controller(obs)
            next_obs, reward, terminated, truncated, step_info = self.env.step(action)
            steps += 1
            if terminated or truncated:
                obs, info = self.env.reset(options=options)
                steps, kept = 0, []
                break
            if self.keep_steps:
                copies = [{key: np.array(value) for key, value in o.items()} for o in (obs, next_obs)]
                kept.append((copies[0], np.array(action, dtype=np.float32), float(reward), copies[1]))
            obs, info = next_obs, step_info
            if left is not None and info["plan_length"] <= left:
                break
        self._kept += kept
        self._start_info = (
            {"scripted_steps": steps} if left is None else {"scripted_steps": steps, "start_steps_left": left}
        )
        return obs, {**info, **self._start_info}

    def step(self, action: np.ndarray) -> tuple[dict, float, bool, bool, dict[str, Any]]:
        obs, reward, terminated, truncated, info = self.env.step(action)
        if self.plan_starts is not None:
            info = {**info, **self._start_info}
        return obs, reward, terminated, truncated, info
