"""A DDPG/TD3 policy whose target critic is clamped to the range the returns can take.

With a sparse reward in [-1, 0] every return lies in [-1/(1-gamma), 0]. The HER authors' DDPG
clips its TD target to that range (``clip_return``); SB3's does not, and an overestimating
target can then feed on itself. Clamping the target network's estimate to the same range keeps
``r + gamma * Q_target`` inside it, so SB3's own ``train`` runs unchanged.
"""

from __future__ import annotations

from typing import Any

import torch as th
from stable_baselines3.common.policies import ContinuousCritic
from stable_baselines3.common.torch_layers import BaseFeaturesExtractor
from stable_baselines3.td3.policies import MultiInputPolicy


class BoundedCritic(ContinuousCritic):
    """A ``ContinuousCritic`` whose Q-values are clamped to ``q_bounds`` (None: not clamped)."""

    def __init__(self, *args: Any, q_bounds: tuple[float, float] | None = None, **kwargs: Any):
        super().__init__(*args, **kwargs)
        self.q_bounds = q_bounds

    def forward(self, obs: th.Tensor, actions: th.Tensor) -> tuple[th.Tensor, ...]:
        q_values = super().forward(obs, actions)
        if self.q_bounds is None:
            return q_values
        return tuple(q.clamp(*self.q_bounds) for q in q_values)


class TargetBoundedMultiInputPolicy(MultiInputPolicy):
    """SB3's ``MultiInputPolicy`` for DDPG/TD3 with the target critic clamped to ``target_q_bounds``.

    For a reward in [-1, 0] and discount gamma, pass ``target_q_bounds=(-1 / (1 - gamma), 0)``.
    The online critic is not clamped: its gradient must not vanish outside the range.
    """

    def __init__(self, *args: Any, target_q_bounds: tuple[float, float] | None = None, **kwargs: Any):
        if target_q_bounds is not None:
            low, high = (float(bound) for bound in target_q_bounds)
            if not low < high:
                raise ValueError(f"target_q_bounds must be (low, high) with low < high, got {target_q_bounds!r}")
            target_q_bounds = (low, high)
        self.target_q_bounds = target_q_bounds  # before super().__init__, which builds the critics
        super().__init__(*args, **kwargs)

    def make_critic(self, features_extractor: BaseFeaturesExtractor | None = None) -> BoundedCritic:
        critic_kwargs = self._update_features_extractor(self.critic_kwargs, features_extractor)
        return BoundedCritic(**critic_kwargs).to(self.device)

    def _build(self, lr_schedule: Any) -> None:
        super()._build(lr_schedule)
        self.critic_target.q_bounds = self.target_q_bounds

    def _get_constructor_parameters(self) -> dict[str, Any]:
        return {**super()._get_constructor_parameters(), "target_q_bounds": self.target_q_bounds}
