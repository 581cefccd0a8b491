"""A DDPG/TD3 policy with the two safeguards of the HER authors' DDPG, inside SB3's own ``train``.

With a sparse reward in [-1, 0] every return lies in [-1/(1-gamma), 0]. The authors clip their TD
target to that range (``clip_return``); SB3 does not, and an overestimating target can then feed
on itself. Clamping the target network's estimate to the same range keeps
``r + gamma * Q_target`` inside it. The authors also add ``action_l2 * mean(a**2)`` to the actor's
loss, which keeps the tanh actor off its bounds; SB3's TD3/DDPG compute the actor's loss, and
nothing else, from the critic's ``q1_forward``, so subtracting the penalty there adds exactly that
term. Their exploration adds a share of uniformly random actions (``random_eps`` 0.3); here that
is the policy's non-deterministic ``predict``, which SB3's off-policy algorithms call only to explore.
"""

from __future__ import annotations

from typing import Any

import torch as th
from stable_baselines3.common.policies import ContinuousCritic
from stable_baselines3.common.torch_layers import BaseFeaturesExtractor
from stable_baselines3.td3.policies import MultiInputPolicy


class BoundedCritic(ContinuousCritic):
    """A ``ContinuousCritic`` whose Q-values are clamped to ``q_bounds`` (None: not clamped) and
    whose ``q1_forward``, the actor's objective, is less ``action_l2 * mean(actions**2)``."""

    def __init__(self, *args: Any, q_bounds: tuple[float, float] | None = None, action_l2: float = 0.0, **kwargs: Any):
        super().__init__(*args, **kwargs)
        self.q_bounds = q_bounds
        self.action_l2 = action_l2

    def forward(self, obs: th.Tensor, actions: th.Tensor) -> tuple[th.Tensor, ...]:
        q_values = super().forward(obs, actions)
        if self.q_bounds is None:
            return q_values
        return tuple(q.clamp(*self.q_bounds) for q in q_values)

    def q1_forward(self, obs: th.Tensor, actions: th.Tensor) -> th.Tensor:
        q_value = super().q1_forward(obs, actions)
        if not self.action_l2:
            return q_value
        return q_value - self.action_l2 * actions.pow(2).mean(dim=1, keepdim=True)


class TargetBoundedMultiInputPolicy(MultiInputPolicy):
    """SB3's ``MultiInputPolicy`` for DDPG/TD3 with the target critic clamped to ``target_q_bounds``,
    with ``action_l2`` > 0 the actor's loss raised by ``action_l2 * mean(a**2)`` (scaled actions),
    and with ``random_action_prob`` > 0 that share of exploring actions drawn uniformly.

    For a reward in [-1, 0] and discount gamma, pass ``target_q_bounds=(-1 / (1 - gamma), 0)``; the
    authors' ``action_l2`` is 1 and their share of random actions 0.3. The online critic is not
    clamped: its gradient must not vanish outside the range. Random actions replace the actor's
    output only when ``predict`` is not deterministic (exploration; evaluation is deterministic),
    before SB3 adds its action noise, and are drawn from torch's generator, which SB3 seeds.
    """

    def __init__(
        self,
        *args: Any,
        target_q_bounds: tuple[float, float] | None = None,
        action_l2: float = 0.0,
        random_action_prob: float = 0.0,
        **kwargs: Any,
    ):
        if target_q_bounds is not None:
            low, high = (float(bound) for bound in target_q_bounds)
            if not low < high:
                raise ValueError(f"target_q_bounds must be (low, high) with low < high, got {target_q_bounds!r}")
            target_q_bounds = (low, high)
        if not action_l2 >= 0:
            raise ValueError(f"action_l2 must be >= 0, got {action_l2!r}")
        if not 0.0 <= random_action_prob <= 1.0:
            raise ValueError(f"random_action_prob must be in [0, 1], got {random_action_prob!r}")
        self.target_q_bounds = target_q_bounds  # before super().__init__, which builds the critics
        self.action_l2 = float(action_l2)
        self.random_action_prob = float(random_action_prob)
        super().__init__(*args, **kwargs)

    def make_critic(self, features_extractor: BaseFeaturesExtractor | None = None) -> BoundedCritic:
        critic_kwargs = self._update_features_extractor(self.critic_kwargs, features_extractor)
        return BoundedCritic(**critic_kwargs).to(self.device)

    def _build(self, lr_schedule: Any) -> None:
        super()._build(lr_schedule)
        self.critic_target.q_bounds = self.target_q_bounds
        self.critic.action_l2 = self.action_l2

    def _predict(self, observation: Any, deterministic: bool = False) -> th.Tensor:
        actions = super()._predict(observation, deterministic)
        if deterministic or not self.random_action_prob:
            return actions
        draw = th.rand((actions.shape[0], 1), device=actions.device) < self.random_action_prob
        return th.where(draw, th.rand_like(actions) * 2 - 1, actions)  # the actor's range is [-1, 1]

    def _get_constructor_parameters(self) -> dict[str, Any]:
        return {
            **super()._get_constructor_parameters(),
            "target_q_bounds": self.target_q_bounds,
            "action_l2": self.action_l2,
            "random_action_prob": self.random_action_prob,
        }
