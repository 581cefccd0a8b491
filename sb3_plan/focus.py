"""A features extractor that puts the block a goal is about first, so one skill serves every block.

A FetchStack2 agent started from a one-block agent (``sb3_plan.transfer``) knows how to move "block
1"; traced, it takes every subgoal about block 2 for one about block 1 and stalls. The blocks are
alike, so the input can name the block that matters instead: per sample, the block whose desired
position differs most from its achieved one less its distance from the desired gripper position
(the block to be moved, or, for a gripper-only subgoal, the block the gripper is sent to) is put
in block 1's place, the others follow in their order. It is a function of the observation alone
and sits in the policy, after the replay buffer: HER relabels canonical vectors, and the reward
never sees the order. With one block it is SB3's ``CombinedExtractor``. Its scores are computed on
what the network receives (VecNormalize's normalised values), which rank the blocks the same way
as long as both blocks' statistics are alike, as they are for blocks spawned alike.

Use: ``policy_kwargs=dict(features_extractor_class=BlockFocusExtractor, ...)``.
"""

from __future__ import annotations

import numpy as np
import torch as th
from gymnasium import spaces
from stable_baselines3.common.torch_layers import BaseFeaturesExtractor

from sb3_plan.envs.fetch_layout import block_index, n_blocks_of


class BlockFocusExtractor(BaseFeaturesExtractor):
    """SB3's flattening of a Fetch block task's Dict observation, its blocks reordered per sample so
    the block the goal is about comes first (module docstring)."""

    def __init__(self, observation_space: spaces.Dict):
        self.n_blocks = n_blocks_of(observation_space, "BlockFocusExtractor: the")
        self.keys = list(observation_space.spaces)
        super().__init__(observation_space, features_dim=sum(s.shape[0] for s in observation_space.spaces.values()))
        for key in self.keys:  # row f: the key's values with block f first
            orders = [
                block_index(self.n_blocks, [f, *(b for b in range(self.n_blocks) if b != f)])[key]
                for f in range(self.n_blocks)
            ]
            self.register_buffer(f"order_{key}", th.as_tensor(np.stack(orders), dtype=th.long), persistent=False)

    def focus(self, observations: dict[str, th.Tensor]) -> th.Tensor:
        """Per sample, the index of the block the goal is about."""
        achieved = observations["achieved_goal"].reshape(-1, 1 + self.n_blocks, 3)
        desired = observations["desired_goal"].reshape(-1, 1 + self.n_blocks, 3)
        moved = (desired[:, 1:] - achieved[:, 1:]).norm(dim=-1)
        from_gripper_goal = (achieved[:, 1:] - desired[:, :1]).norm(dim=-1)
        return (moved - from_gripper_goal).argmax(dim=1)

    def forward(self, observations: dict[str, th.Tensor]) -> th.Tensor:
        focus = self.focus(observations)
        return th.cat(
            [observations[key].flatten(1).gather(1, getattr(self, f"order_{key}")[focus]) for key in self.keys], dim=1
        )
