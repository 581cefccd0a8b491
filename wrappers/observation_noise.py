"""ObservationNoiseWrapper: the seed paper's perceptual noise, scaled to each dimension's spread."""

from __future__ import annotations

from collections import deque
from collections.abc import Sequence
from typing import Any

import gymnasium as gym
import numpy as np


class ObservationNoiseWrapper(gym.Wrapper):
    """Add Gaussian noise, std = ``kappa`` x (75th - 25th percentile) per dimension, to observations.

    Example::

        >>> import gymnasium as gym, sb3_plan
        >>> from sb3_plan.wrappers import ObservationNoiseWrapper, PlannerSubgoalWrapper
        >>> env = PlannerSubgoalWrapper(ObservationNoiseWrapper(gym.make("sb3_plan/FetchStack2-v0"), 0.04), "blocks",
        ...                             domain_kwargs={"n_blocks": 2, "gripper_in_goal": True})

    The percentiles are taken over the last ``history`` noise-free observations and refreshed
    every ``refresh`` observations; until the first refresh the noise is zero. Wrapped inside
    :class:`PlannerSubgoalWrapper`, the noise reaches both the policy and the abstraction, while
    ``info["is_success"]`` stays the inner env's, judged on the noise-free state. ``kappa=0``
    returns the env's observations untouched.

    Args:
        env: a goal env with a Dict observation.
        kappa: noise-to-signal ratio (0.01 is the paper's "1 % noise").
        keys: the observation entries that get noise (the state; ``desired_goal`` is the task's
            goal, not a perception).
    """

    def __init__(
        self,
        env: gym.Env,
        kappa: float,
        keys: Sequence[str] = ("observation", "achieved_goal"),
        history: int = 5000,
        refresh: int = 100,
        seed: int | None = None,
    ):
        super().__init__(env)
        if kappa < 0:
            raise ValueError(f"kappa must be >= 0, got {kappa}")
        missing = [k for k in keys if k not in env.observation_space.spaces]
        if missing:
            raise ValueError(f"keys {missing} are not in the observation; it has {list(env.observation_space.spaces)}")
        self.kappa = float(kappa)
        self.keys = tuple(keys)
        self.refresh = refresh
        self._history = {k: deque(maxlen=history) for k in self.keys}
        self._std = {k: np.zeros(env.observation_space[k].shape) for k in self.keys}
        self._seen = 0
        self._rng = np.random.default_rng(seed)

    @property
    def noise_std(self) -> dict[str, np.ndarray]:
        """The current per-dimension noise std of each noisy entry."""
        return {k: v.copy() for k, v in self._std.items()}

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        if seed is not None:
            self._rng = np.random.default_rng(seed)
        obs, info = self.env.reset(seed=seed, options=options)
        return self._noisy(obs), info

    def step(self, action):
        obs, reward, terminated, truncated, info = self.env.step(action)
        return self._noisy(obs), reward, terminated, truncated, info

    def _noisy(self, obs: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
        if self.kappa == 0.0:
            return obs
        for key in self.keys:
            self._history[key].append(np.array(obs[key], dtype=np.float64))
        self._seen += 1
        if self._seen % self.refresh == 0:
            for key in self.keys:
                q25, q75 = np.percentile(np.stack(self._history[key]), [25, 75], axis=0)
                self._std[key] = self.kappa * (q75 - q25)
        noisy = dict(obs)
        for key in self.keys:
            noisy[key] = obs[key] + self._rng.normal(size=self._std[key].shape) * self._std[key]
        return noisy
