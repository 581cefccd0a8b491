"""ScriptedStartWrapper: training episodes that start part of the way along a scripted run."""

from __future__ import annotations

from collections.abc import Callable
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

    def reset(self, *, seed: int | None = None, options: dict | None = None) -> tuple[dict, dict[str, Any]]:
        if seed is not None:
            self._rng = np.random.default_rng(seed)
        obs, info = self.env.reset(seed=seed, options=options)
        steps, kept = 0, []
        if self.prob and self._rng.uniform() < self.prob:
            for _ in range(int(self._rng.integers(self.min_steps, self.max_steps + 1))):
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
        self._kept += kept
        return obs, {**info, "scripted_steps": steps}
