"""A tiny goal env for wrapper tests: a point that moves in 3-d toward a goal."""

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from sb3_plan import PlanningDomain, Predicate, Slot
from sb3_plan.planning import StripsAction, StripsDomain


class PointGoalEnv(gym.Env):
    """Observation = position; goal = a point; the action moves the point by up to 0.1 per axis."""

    def __init__(self, nan_at_step: int | None = None):
        box = spaces.Box(-np.inf, np.inf, (3,), np.float64)
        self.observation_space = spaces.Dict({"observation": box, "achieved_goal": box, "desired_goal": box})
        self.action_space = spaces.Box(-1.0, 1.0, (3,), np.float32)
        self.nan_at_step = nan_at_step

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        self.pos = self.np_random.uniform(-1, 1, 3)
        self.goal = self.np_random.uniform(-1, 1, 3)
        self.t = 0
        return self._obs(), {}

    def step(self, action):
        self.pos = self.pos + 0.1 * np.clip(action, -1, 1)
        self.t += 1
        obs = self._obs()
        if self.t == self.nan_at_step:
            obs["observation"][1] = np.nan
        success = float(np.linalg.norm(self.pos - self.goal) < 0.05)
        return obs, 0.0, False, self.t >= 50, {"is_success": success}

    def compute_reward(self, achieved, desired, info):
        return -(np.linalg.norm(achieved - desired, axis=-1) >= 0.05).astype(np.float32)

    def _obs(self):
        return {"observation": self.pos.copy(), "achieved_goal": self.pos.copy(), "desired_goal": self.goal.copy()}


def point_domain(reachable: bool = True) -> PlanningDomain:
    """Two atoms: (at_goal), reached by one action, or, when not reachable, by none."""
    actions = [StripsAction("go", add=("(at_goal)",))] if reachable else [StripsAction("noop", add=("(other)",))]
    strips = StripsDomain("point", actions, atoms=["(at_goal)"])
    slots = [Slot("point", ("achieved_goal", 0), ("desired_goal", 0), 0.05)]
    return PlanningDomain.from_strips(strips, slots, [Predicate("(at_goal)", "point", lambda s, g: g["point"])])


class FetchShapedEnv(gym.Env):
    """Random observations with the spaces of a Fetch task of ``n_blocks`` blocks."""

    def __init__(self, n_blocks: int):
        def box(n):
            return spaces.Box(-np.inf, np.inf, (n,), np.float64)

        self.observation_space = spaces.Dict(
            {
                "achieved_goal": box(3 + 3 * n_blocks),
                "desired_goal": box(3 + 3 * n_blocks),
                "observation": box(10 + 15 * n_blocks),
            }
        )
        self.action_space = spaces.Box(-1.0, 1.0, (4,), np.float32)

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        return self._obs(), {}

    def step(self, action):
        return self._obs(), -1.0, False, False, {}

    def _obs(self):
        return {
            key: self.np_random.normal(2.0, 3.0, space.shape) for key, space in self.observation_space.spaces.items()
        }
