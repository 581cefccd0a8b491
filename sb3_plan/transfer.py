"""Start an agent from one trained on a smaller task of the same kind (one block -> two blocks).

SB3 loads a saved model only into an env of the same observation space, so a FetchStack1 agent
cannot start a FetchStack2 run as it is. :func:`widen_policy` copies the source's MLPs into the
target's wider ones so that the target computes exactly the source's function of the inputs
they share: every target input stands for a source input (``input_map``); the first target
input of each source input carries its weights, the others (the extra block's values) start at
weight 0, as do the hidden units the source lacks in the next layer, whose own input weights
keep their random initialisation (Net2Net's function-preserving widening). Gradients reach all
of them, so fine-tuning starts from what the source knew. The VecNormalize statistics of each
input are the source's statistics of the input it stands for.

With rl-zoo3: ``callback: [{sb3_plan.transfer.InitFromCallback: {model_path: ..., layout:
fetch_blocks}}]``; ``benchmarks/run_grid.py --init-from TRIAL --widen fetch_blocks`` writes it.
"""

from __future__ import annotations

import pickle
from collections.abc import Callable, Mapping
from pathlib import Path

import numpy as np
import torch as th
from gymnasium import spaces
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.save_util import load_from_zip_file
from torch import nn

from sb3_plan.envs.fetch_layout import block_index, n_blocks_of

InputMap = dict[str, np.ndarray]  # per observation key: for each target dimension, the source dimension


def identity_map(source: spaces.Dict, target: spaces.Dict) -> InputMap:
    """Each input stands for itself; the spaces must have the same keys and shapes."""
    if _shapes(source) != _shapes(target):
        raise ValueError(
            f"the source's observation space {_shapes(source)} differs from this env's {_shapes(target)}: "
            "name a layout that maps one onto the other (e.g. layout='fetch_blocks')"
        )
    return {key: np.arange(space.shape[0]) for key, space in target.spaces.items()}


def fetch_blocks_map(source: spaces.Dict, target: spaces.Dict) -> InputMap:
    """Fetch block tasks of n -> m >= n blocks (FetchPickAndPlace, FetchStack1-3, layouts in
    sb3_plan.envs.fetch_layout): block i < n stands for itself, every further one for the source's last."""
    n_from, n_to = n_blocks_of(source, "the source's"), n_blocks_of(target, "this env's")
    if n_to < n_from:
        raise ValueError(f"the source has {n_from} blocks and this env {n_to}: a map can only add blocks")
    return block_index(n_from, [min(i, n_from - 1) for i in range(n_to)])


LAYOUTS: dict[str, Callable[[spaces.Dict, spaces.Dict], InputMap]] = {
    "identity": identity_map,
    "fetch_blocks": fetch_blocks_map,
}


def _shapes(space: spaces.Dict) -> dict[str, tuple[int, ...]]:
    return {key: sub.shape for key, sub in space.spaces.items()}


def flat_input_map(input_map: InputMap, source: spaces.Dict, target: spaces.Dict) -> np.ndarray:
    """The map over SB3's flattened input (the Dict space's keys, in order, concatenated)."""
    offsets, at = {}, 0
    for key, space in source.spaces.items():
        offsets[key], at = at, at + space.shape[0]
    if set(input_map) != set(target.spaces) or set(source.spaces) != set(target.spaces):
        raise ValueError(f"the map's keys {sorted(input_map)} must be the observation keys {sorted(target.spaces)}")
    return np.concatenate([offsets[key] + np.asarray(input_map[key]) for key in target.spaces])


def widen_linear_stack(
    target: dict[str, th.Tensor], source: Mapping[str, th.Tensor], prefix: str, layers: list[str], columns: np.ndarray
) -> None:
    """Write the source's linear layers ``prefix.<layer>`` into ``target`` (a state dict, changed in place).

    ``columns``: for each target input, the source input it stands for. Rows the source lacks keep
    their initial weights; their outgoing weights, and those of repeated inputs, are set to 0.
    """
    first = np.zeros(len(columns), dtype=bool)
    first[np.unique(columns, return_index=True)[1]] = True
    for index, layer in enumerate(layers):
        w_key, b_key = f"{prefix}.{layer}.weight", f"{prefix}.{layer}.bias"
        if w_key not in source:
            raise ValueError(f"the source has no {w_key}: its network is not this policy's kind")
        w_source, w_target = source[w_key], target[w_key]
        rows = w_source.shape[0]
        last = index == len(layers) - 1
        if rows > w_target.shape[0] or (last and rows != w_target.shape[0]):
            raise ValueError(
                f"{w_key}: the source has {rows} units and this policy {w_target.shape[0]}; the target's "
                "hidden layers must be at least as wide as the source's and its outputs the same"
            )
        if columns.max() >= w_source.shape[1]:
            raise ValueError(f"{w_key}: the map names source input {columns.max()}, the source has {w_source.shape[1]}")
        w_target[:rows] = th.where(th.as_tensor(first), w_source[:, columns], th.zeros(()))
        target[b_key][:rows] = source[b_key]
        columns = np.arange(w_target.shape[0])
        columns[rows:] = 0  # any index: ``first`` is False for the new units, so their outgoing weights start at 0
        first = np.zeros(len(columns), dtype=bool)
        first[:rows] = True


def _linear_names(module: nn.Sequential) -> list[str]:
    return [name for name, layer in module.named_children() if isinstance(layer, nn.Linear)]


def widen_policy(policy: nn.Module, source_params: Mapping[str, th.Tensor], columns: np.ndarray, n_inputs: int) -> None:
    """Widen a saved TD3/DDPG policy's actor and critics (state dict ``source_params``) into ``policy``,
    and set its target networks to the result; ``columns`` maps the flattened observation onto the
    source's ``n_inputs`` values."""
    state = {key: value.clone() for key, value in policy.state_dict().items()}
    n_actions = policy.action_space.shape[0]
    with th.no_grad():
        widen_linear_stack(state, source_params, "actor.mu", _linear_names(policy.actor.mu), columns)
        critic_columns = np.concatenate([columns, n_inputs + np.arange(n_actions)])
        for i, q_net in enumerate(policy.critic.q_networks):
            widen_linear_stack(state, source_params, f"critic.qf{i}", _linear_names(q_net), critic_columns)
    policy.load_state_dict(state)
    policy.actor_target.load_state_dict(policy.actor.state_dict())
    policy.critic_target.load_state_dict(policy.critic.state_dict())


class InitFromCallback(BaseCallback):
    """Before a fresh run's first step, start the policy (and VecNormalize's statistics) from another
    agent's save, widened by ``layout`` (a name in :data:`LAYOUTS`) onto this env's inputs.

    A run that starts with steps already taken (a resumed checkpoint) is left as it is.
    """

    def __init__(
        self, model_path: str, vecnormalize_path: str | None = None, layout: str = "identity", verbose: int = 1
    ) -> None:
        super().__init__(verbose)
        if layout not in LAYOUTS:
            raise ValueError(f"unknown layout {layout!r}; known: {sorted(LAYOUTS)}")
        for path in (model_path, vecnormalize_path):
            if path is not None and not Path(path).exists():
                raise FileNotFoundError(f"InitFromCallback: {path} does not exist")
        self.model_path, self.vecnormalize_path, self.layout = model_path, vecnormalize_path, layout

    def _on_training_start(self) -> None:
        if self.model.num_timesteps > 0:
            return
        data, params, _ = load_from_zip_file(self.model_path, device=self.model.device)
        source_space, target_space = data["observation_space"], self.model.observation_space
        input_map = LAYOUTS[self.layout](source_space, target_space)
        columns = flat_input_map(input_map, source_space, target_space)
        n_inputs = sum(space.shape[0] for space in source_space.spaces.values())
        widen_policy(self.model.policy, params["policy"], columns, n_inputs)
        vec_normalize = self.model.get_vec_normalize_env()
        if self.vecnormalize_path is not None and vec_normalize is not None:
            with open(self.vecnormalize_path, "rb") as file:
                source_stats = pickle.load(file).obs_rms
            for key, rms in vec_normalize.obs_rms.items():
                rms.mean = source_stats[key].mean[input_map[key]].copy()
                rms.var = source_stats[key].var[input_map[key]].copy()
                rms.count = source_stats[key].count
        if self.verbose:
            print(f"InitFromCallback: started from {self.model_path} ({self.layout})")

    def _on_step(self) -> bool:
        return True


class CriticWarmupCallback(BaseCallback):
    """Train the critics alone for a run's first ``steps`` env steps: the actor's weights take no
    gradient until then (its target, averaged towards an actor that does not move, stays put).

    After :class:`InitFromCallback` the critic sees the new inputs only through weights that start
    at 0, so its gradients at first judge the new task as the source's; the actor, fine-tuned on
    them, can unlearn what it brought. With rl-zoo3, list it after InitFromCallback;
    ``benchmarks/run_grid.py --critic-warmup STEPS`` does. Counted in the run's env steps, so a run
    resumed past ``steps`` trains both at once.
    """

    def __init__(self, steps: int, verbose: int = 1) -> None:
        super().__init__(verbose)
        if steps < 0:
            raise ValueError(f"CriticWarmupCallback: steps must be >= 0, got {steps}")
        self.steps = steps
        self.frozen = False

    def _set_actor_trainable(self, trainable: bool) -> None:
        actor = getattr(self.model, "actor", None)
        if actor is None:
            raise TypeError(
                f"CriticWarmupCallback needs an actor-critic with an actor; {type(self.model).__name__} has none"
            )
        actor.requires_grad_(trainable)
        self.frozen = not trainable

    def _on_training_start(self) -> None:
        if self.model.num_timesteps < self.steps:
            self._set_actor_trainable(False)
            if self.verbose:
                print(f"CriticWarmupCallback: the actor takes no gradient until step {self.steps}")

    def _on_step(self) -> bool:
        if self.frozen and self.num_timesteps >= self.steps:
            self._set_actor_trainable(True)
            if self.verbose:
                print(f"CriticWarmupCallback: the actor trains from step {self.num_timesteps}")
        return True
