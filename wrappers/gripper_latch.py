"""GripperLatchWrapper: the fingers' command as a switch that exploration noise does not flip."""

from __future__ import annotations

from typing import Any

import gymnasium as gym
import numpy as np


class GripperLatchWrapper(gym.ActionWrapper):
    """The fingers close once their command falls below ``-threshold`` and open once it rises
    above ``threshold``; in between they keep the last switch (open after ``reset``).

    Fetch's finger actuators take the command as a change of position: any positive command,
    however small, opens closed fingers within a step or two (+0.03 opens them from the handle's
    3 cm to 4.4 cm in one step, past a 5 mm hold). A hold then lasts only while every step's
    command stays negative, and DDPG's Gaussian exploration noise (0.2) and an action penalty that
    pulls the actor toward 0 break it within a few steps: no drag of the rake lasts long enough to
    be learned. Behind this wrapper the actor's finger output says only when to switch; the
    agent sees the switch's state in the finger joints. Put it first in an rl-zoo3 ``env_wrapper``
    list, so scripted starts' actions go through it too::

        env = GripperLatchWrapper(gym.make("sb3_plan/FetchToolUse-v0"))

    Args:
        env: an env with a Box action space whose ``index`` entry commands the fingers (+1 opens).
        threshold: how far from 0 the command must go to switch, in (0, 1).
        index: the fingers' entry in the action (Fetch: the last).
    """

    def __init__(self, env: gym.Env, threshold: float = 0.5, index: int = -1):
        super().__init__(env)
        space = env.action_space
        if not isinstance(space, gym.spaces.Box) or len(space.shape) != 1:
            raise ValueError(f"GripperLatchWrapper needs a 1-d Box action space, got {space}")
        if not -space.shape[0] <= index < space.shape[0]:
            raise ValueError(f"index {index} is not an entry of the {space.shape[0]}-value action")
        if not 0.0 < threshold < 1.0:
            raise ValueError(f"threshold is how far from 0 a command switches the fingers, in (0, 1); got {threshold}")
        self.threshold, self.index = float(threshold), int(index)
        self.closed = False

    def reset(self, *, seed: int | None = None, options: dict | None = None) -> tuple[Any, dict]:
        self.closed = False
        return self.env.reset(seed=seed, options=options)

    def action(self, action: np.ndarray) -> np.ndarray:
        action = np.array(action, dtype=self.action_space.dtype, copy=True)
        command = action[self.index]
        if command < -self.threshold:
            self.closed = True
        elif command > self.threshold:
            self.closed = False
        action[self.index] = -1.0 if self.closed else 1.0
        return action
