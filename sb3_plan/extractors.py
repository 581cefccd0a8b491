"""An object-centric features extractor: one token per entity, embedded alike, pooled.

The flat MLP over a fixed vector sees every block count as a new input layout. Here each entity
(the robot, each object) is one token built from its own values: its part of the observation, its
achieved and desired goal slots and their difference, and a one-hot of its kind (robot, rake, ...;
all repeated objects share one kind); with ``robot_context`` the robot's token is appended to each.
A per-token network (one linear layer by default; ``token_layers`` adds hidden ones),
``attention_layers`` self-attention layers (none by default: a deep set) and a pooling (the first
token, the mean and the max over tokens) give the features, with weights that do not depend on the
number of objects: an agent saved on FetchStack1 loads unchanged into FetchStack2 or FetchStack3.
Where the observation pads absent objects and says so in its ``object_mask``
(:class:`sb3_plan.wrappers.ObjectCountMixture`), the padded tokens are left out of the attention
and the pooling, so a padded episode gives the features of its own object count.

Which values belong to which entity comes from an :class:`sb3_plan.entities.EntitySpec` (by name
or as fields), not from the env's class. Use it for DDPG, TD3, SAC or TQC::

    policy_kwargs=dict(features_extractor_class=EntityExtractor,
                       features_extractor_kwargs=dict(entities="fetch_blocks"))
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import torch as th
from gymnasium import spaces
from stable_baselines3.common.torch_layers import BaseFeaturesExtractor
from torch import nn

from sb3_plan.entities import OBJECT_MASK, EntitySpec, check_spec


def _padded_index(indices: tuple[np.ndarray, ...], width: int, pad: int) -> th.Tensor:
    """(entities, width) indices; a shorter entity's rest points at ``pad`` (a zero column)."""
    rows = np.full((len(indices), width), pad, dtype=np.int64)
    for row, ix in zip(rows, indices):
        row[: len(ix)] = ix
    return th.as_tensor(rows)


class SelfAttentionBlock(nn.Module):
    """A pre-norm transformer encoder layer without dropout, written out: on a handful of tokens
    torch's ``TransformerEncoderLayer`` took twice as long per gradient step on this CPU."""

    def __init__(self, dim: int, n_heads: int):
        super().__init__()
        self.n_heads = n_heads
        self.norm1, self.norm2 = nn.LayerNorm(dim), nn.LayerNorm(dim)
        self.qkv, self.out = nn.Linear(dim, 3 * dim), nn.Linear(dim, dim)
        self.feed_forward = nn.Sequential(nn.Linear(dim, 2 * dim), nn.ReLU(), nn.Linear(2 * dim, dim))

    def forward(self, x: th.Tensor, present: th.Tensor | None = None) -> th.Tensor:
        """``present``: (batch, tokens) bools; absent tokens are attended by none."""
        batch, n, dim = x.shape
        q, k, v = self.qkv(self.norm1(x)).view(batch, n, 3, self.n_heads, dim // self.n_heads).unbind(2)
        logits = th.einsum("bihd,bjhd->bhij", q, k) * q.shape[-1] ** -0.5
        if present is not None:
            logits = logits.masked_fill(~present[:, None, None, :], float("-inf"))
        weights = logits.softmax(dim=-1)
        x = x + self.out(th.einsum("bhij,bjhd->bihd", weights, v).reshape(batch, n, dim))
        return x + self.feed_forward(self.norm2(x))


class EntityExtractor(BaseFeaturesExtractor):
    """Tokens per entity -> embedding -> ``attention_layers`` of self-attention -> pooled features
    (module docstring; why no attention layer by default: docs/design.md).

    Args:
        observation_space: a goal env's Dict space (observation, achieved_goal, desired_goal).
        entities: an :class:`~sb3_plan.entities.EntitySpec`, its fields as a dict, or a name in
            :data:`sb3_plan.entities.SPECS` (``"fetch_blocks"``).
        embed_dim, attention_layers, n_heads: the width of a token, the number of attention layers
            (pre-norm transformer encoder layers with a feed-forward of twice the width), their heads.
        token_layers: the hidden widths of the per-token network before the embedding (none: one
            linear layer).
        robot_context: append the first entity's (the robot's) values to every token, so that the
            per-token network can relate each object to the robot and its goal slots.
    """

    def __init__(
        self,
        observation_space: spaces.Dict,
        entities: EntitySpec | dict | str = "fetch_blocks",
        embed_dim: int = 64,
        attention_layers: int = 0,
        n_heads: int = 4,
        token_layers: Sequence[int] = (),
        robot_context: bool = False,
    ):
        spec = EntitySpec.from_kwargs(entities)
        layout = check_spec(spec, observation_space)
        token_layers = tuple(int(width) for width in token_layers)
        if (
            embed_dim <= 0
            or attention_layers < 0
            or n_heads <= 0
            or embed_dim % n_heads
            or min(token_layers, default=1) <= 0
        ):
            raise ValueError(
                f"embed_dim ({embed_dim}) must be > 0 and divisible by n_heads ({n_heads}), "
                f"attention_layers ({attention_layers}) >= 0, every token_layers width ({token_layers}) > 0"
            )
        super().__init__(observation_space, features_dim=3 * embed_dim)
        kinds = list(dict.fromkeys(layout.kinds))  # the named entities, then the objects' "*"
        # Token widths come from the spec's kinds, not from the number of objects.
        obs_width = max(sum(w for w, o in spec.observation if o == kind) for kind in kinds)
        goal_width = max(len(ix) for ix in layout.goal)  # the same for every object
        n_obs = int(np.prod(observation_space["observation"].shape))
        n_goal = int(np.prod(observation_space["achieved_goal"].shape))
        self.register_buffer("obs_index", _padded_index(layout.observation, obs_width, n_obs), persistent=False)
        self.register_buffer("goal_index", _padded_index(layout.goal, goal_width, n_goal), persistent=False)
        one_hot = th.zeros(len(layout.names), len(kinds))
        for row, kind in enumerate(layout.kinds):
            one_hot[row, kinds.index(kind)] = 1.0
        self.register_buffer("kind", one_hot, persistent=False)
        self.masked = OBJECT_MASK in observation_space.spaces
        self.n_named = len(layout.names) - layout.n_objects  # the named entities come first, the objects last
        self.robot_context = bool(robot_context)
        width = (obs_width + 3 * goal_width + len(kinds)) * (2 if robot_context else 1)
        widths = (*token_layers, embed_dim)
        self.embed = nn.Linear(width, widths[0])  # then ReLU; the further layers of the per-token network:
        self.token_net = nn.Sequential(
            *(layer for a, b in zip(widths, widths[1:]) for layer in (nn.Linear(a, b), nn.ReLU()))
        )
        self.attention = nn.ModuleList(SelfAttentionBlock(embed_dim, n_heads) for _ in range(attention_layers))
        self.norm = nn.LayerNorm(embed_dim)

    def tokens(self, observations: dict[str, th.Tensor]) -> th.Tensor:
        """(batch, entities, token width): each entity's values, zero where its kind has fewer."""

        def gather(values: th.Tensor, index: th.Tensor) -> th.Tensor:
            values = th.cat([values.flatten(1), values.new_zeros(values.shape[0], 1)], dim=1)
            return values[:, index]

        achieved = gather(observations["achieved_goal"], self.goal_index)
        desired = gather(observations["desired_goal"], self.goal_index)
        obs = gather(observations["observation"], self.obs_index)
        kind = self.kind.expand(obs.shape[0], -1, -1)
        tokens = th.cat([obs, achieved, desired, desired - achieved, kind], dim=2)
        if self.robot_context:
            tokens = th.cat([tokens, tokens[:, :1].expand_as(tokens)], dim=2)
        return tokens

    def present(self, observations: dict[str, th.Tensor]) -> th.Tensor | None:
        """(batch, entities) bools from the ``object_mask``, the named entities always present; None
        without a mask."""
        if not self.masked:
            return None
        objects = observations[OBJECT_MASK] > 0.5
        return th.cat([objects.new_ones(objects.shape[0], self.n_named), objects], dim=1)

    def forward(self, observations: dict[str, th.Tensor]) -> th.Tensor:
        x = self.token_net(th.relu(self.embed(self.tokens(observations))))
        present = self.present(observations)
        for layer in self.attention:
            x = layer(x, present)
        x = self.norm(x)
        if present is None:
            return th.cat([x[:, 0], x.mean(dim=1), x.max(dim=1).values], dim=1)
        weight = present.unsqueeze(-1).to(x.dtype)
        mean = (x * weight).sum(dim=1) / weight.sum(dim=1)
        top = x.masked_fill(~present.unsqueeze(-1), float("-inf")).max(dim=1).values
        return th.cat([x[:, 0], mean, top], dim=1)
