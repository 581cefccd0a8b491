"""A HER buffer that keeps one subgoal per transition, to measure the switch-step alternative."""

from __future__ import annotations

import numpy as np
from stable_baselines3 import HerReplayBuffer


class SingleSubgoalHerReplayBuffer(HerReplayBuffer):
    """Stores the switch step against the subgoal the agent pursued during it.

    :class:`~sb3_plan.wrappers.PlannerSubgoalWrapper` swaps the subgoal on the step that changes
    the abstract state, so SB3 stores ``obs`` with the old subgoal and ``next_obs`` with the new
    one, rewarded for the new one. This buffer rewrites such transitions: ``next_obs`` keeps the
    old subgoal and the reward is recomputed for it, so every stored transition is about one goal.
    Pass it as ``replay_buffer_class``; it takes HerReplayBuffer's arguments. Measured, it does
    worse than SB3's buffer: it pays a real 0 for every re-entry into an intermediate subgoal,
    and the agent learns to loop on it (docs/results.md).
    """

    def add(self, obs, next_obs, action, reward, done, infos) -> None:  # type: ignore[override]
        switched = np.any(obs["desired_goal"] != next_obs["desired_goal"], axis=-1)
        if np.any(switched):
            next_obs = dict(next_obs)
            next_obs["desired_goal"] = np.where(switched[:, None], obs["desired_goal"], next_obs["desired_goal"])
            recomputed = self.env.env_method(
                "compute_reward", next_obs["achieved_goal"], next_obs["desired_goal"], infos, indices=[0]
            )[0]
            reward = np.where(switched, recomputed, reward).astype(np.float32)
        super().add(obs, next_obs, action, reward, done, infos)
