"""HER whose real transitions bootstrap on the goal they were taken for.

SB3's :class:`~stable_baselines3.HerReplayBuffer` stores each transition's next observation as the
env returned it. Behind :class:`~sb3_plan.wrappers.PlannerSubgoalWrapper` that observation carries
the *next* subgoal wherever the step reached one, so a real (not relabelled) sample's target is
``r + gamma * Q(s', next subgoal)``: the value of a subgoal takes in every later step of the plan,
and where the later steps fail (a second block) the critic's values fall alike for every action
at the subgoals the agent can reach. The seed paper's learner (OpenAI baselines' HER) feeds the
transition's own goal to both ``Q(s, g)`` and its target. :class:`SubgoalHerReplayBuffer` does that
here: a real sample's next observation gets the sample's own desired goal, and its reward is
recomputed for it (``compute_reward``, as for the relabelled samples), so every sample values one
goal. On an env whose goal never changes within an episode it samples what HerReplayBuffer samples.

Use it as ``replay_buffer_class`` wherever ``HerReplayBuffer`` goes (rl-zoo3:
``replay_buffer_class: sb3_plan.replay.SubgoalHerReplayBuffer`` takes Python, so
``__import__('sb3_plan.replay', fromlist=['x']).SubgoalHerReplayBuffer``).
"""

from __future__ import annotations

import numpy as np
from stable_baselines3 import HerReplayBuffer
from stable_baselines3.common.type_aliases import DictReplayBufferSamples
from stable_baselines3.common.vec_env import VecNormalize


class SubgoalHerReplayBuffer(HerReplayBuffer):
    """HerReplayBuffer whose real samples keep their own goal in the next observation (module docstring)."""

    def _get_real_samples(
        self, batch_indices: np.ndarray, env_indices: np.ndarray, env: VecNormalize | None = None
    ) -> DictReplayBufferSamples:
        samples = super()._get_real_samples(batch_indices, env_indices, env)
        assert self.env is not None, "SubgoalHerReplayBuffer needs its VecEnv to compute the rewards of its samples"
        rewards = self.env.env_method(
            "compute_reward",
            self.next_observations["achieved_goal"][batch_indices, env_indices],
            self.observations["desired_goal"][batch_indices, env_indices],
            [{}] * len(batch_indices),
            indices=[0],
        )[0].astype(np.float32)
        own_goal = {**samples.next_observations, "desired_goal": samples.observations["desired_goal"]}
        return samples._replace(
            next_observations=own_goal, rewards=self.to_torch(self._normalize_reward(rewards.reshape(-1, 1), env))
        )
