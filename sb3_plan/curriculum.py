"""A curriculum over object counts for object-centric agents: carry an agent to more objects, and
move on once it evaluates well.

An agent whose features come from :class:`sb3_plan.extractors.EntityExtractor` has the
same weights for any number of objects, but SB3 loads a save only into an env of the same
observation space, and VecNormalize keeps statistics per input value. :class:`CarryAgentCallback`
starts a fresh run from another count's save: the weights unchanged, each VecNormalize statistic
from the value it stands for (:func:`sb3_plan.entities.map_per_entity`). :func:`load_agent` does
the same outside training (a zero-shot evaluation). :class:`StopOnSuccessCallback` ends a stage
once the mean of its last evaluations reaches a threshold.

With rl-zoo3: ``callback: [{sb3_plan.curriculum.CarryAgentCallback: {model_path: ...,
vecnormalize_path: ..., entities: fetch_blocks}}, {sb3_plan.curriculum.StopOnSuccessCallback:
{threshold: 0.9}}]``; ``benchmarks/run_grid.py --curriculum`` writes them.
"""

from __future__ import annotations

import json
import pickle
from pathlib import Path
from typing import Any

from stable_baselines3.common.base_class import BaseAlgorithm
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.logger import KVWriter
from stable_baselines3.common.save_util import load_from_zip_file
from stable_baselines3.common.vec_env import VecEnv, VecNormalize

from sb3_plan.entities import OBJECT_MASK, EntitySpec, check_spec, map_per_entity
from sb3_plan.slots import OBS_KEYS


def carry_normalization(source: VecNormalize, target: VecNormalize, entities: EntitySpec | dict | str) -> None:
    """Set ``target``'s observation statistics from ``source``'s, value by value as the entity layouts
    map them (an object the source lacks takes the source's last object's)."""
    spec = EntitySpec.from_kwargs(entities)
    source_layout = check_spec(spec, source.observation_space)
    target_layout = check_spec(spec, target.observation_space)
    if OBJECT_MASK in target.obs_rms:
        raise ValueError(
            f"the target VecNormalize normalises {OBJECT_MASK!r}, which must stay 0 or 1: "
            f"give it norm_obs_keys={list(OBS_KEYS)}"
        )
    for key, rms in target.obs_rms.items():
        index = map_per_entity(source_layout, target_layout, key)
        rms.mean = source.obs_rms[key].mean[index].copy()
        rms.var = source.obs_rms[key].var[index].copy()
        rms.count = source.obs_rms[key].count


def carry_saved_normalization(path: str | Path, target: VecNormalize, entities: EntitySpec | dict | str) -> None:
    """:func:`carry_normalization` from a VecNormalize saved at ``path`` (``VecNormalize.save``)."""
    with open(path, "rb") as file:
        carry_normalization(pickle.load(file), target, entities)


def _load_params(model: BaseAlgorithm, model_path: str) -> None:
    _, params, _ = load_from_zip_file(model_path, device=model.device)
    try:
        model.set_parameters(params, exact_match=True, device=model.device)
    except RuntimeError as error:  # a shape mismatch: not an object-centric policy, or another size of it
        raise ValueError(
            f"{model_path} does not load into this policy unchanged ({error}). Both must use the same "
            "EntityExtractor settings and net_arch; a flat MLP agent loads only into its own observation space"
        ) from error


class CarryAgentCallback(BaseCallback):
    """Before a fresh run's first step, load another agent's weights unchanged (a save of the same
    object-centric policy on another number of objects) and carry its VecNormalize statistics over.

    A run that starts with steps already taken (a resumed checkpoint) is left as it is.
    """

    def __init__(
        self,
        model_path: str,
        vecnormalize_path: str | None = None,
        entities: EntitySpec | dict | str = "fetch_blocks",
        verbose: int = 1,
    ):
        super().__init__(verbose)
        for path in (model_path, vecnormalize_path):
            if path is not None and not Path(path).exists():
                raise FileNotFoundError(f"CarryAgentCallback: {path} does not exist")
        self.model_path, self.vecnormalize_path = model_path, vecnormalize_path
        self.entities = EntitySpec.from_kwargs(entities)

    def _on_training_start(self) -> None:
        if self.model.num_timesteps > 0:
            return
        _load_params(self.model, self.model_path)
        target = self.model.get_vec_normalize_env()
        if self.vecnormalize_path is not None and target is not None:
            carry_saved_normalization(self.vecnormalize_path, target, self.entities)
        if self.verbose:
            print(f"CarryAgentCallback: started from {self.model_path}")

    def _on_step(self) -> bool:
        return True


def load_agent(algo: type[BaseAlgorithm], model_path: str, env: VecEnv, **kwargs: Any) -> BaseAlgorithm:
    """``algo.load`` into an env of another object count: the save's weights unchanged on ``env``'s
    observation space (normalise ``env`` with :func:`carry_normalization` first)."""
    custom_objects = {**kwargs.pop("custom_objects", {}), "observation_space": env.observation_space}
    return algo.load(model_path, env=env, custom_objects=custom_objects, **kwargs)


class _EvaluationLog(KVWriter):
    """Keeps every ``eval/success_rate`` the logger writes (EvalCallback records it before each dump)."""

    def __init__(self) -> None:
        self.success: list[float] = []

    def write(self, key_values: dict[str, Any], key_excluded: dict[str, Any], step: int = 0) -> None:
        if "eval/success_rate" in key_values:
            self.success.append(float(key_values["eval/success_rate"]))

    def close(self) -> None:  # SB3's Logger.close closes every output format
        pass


class StopOnSuccessCallback(BaseCallback):
    """End training once the mean success of the last ``evaluations`` evaluations is at least
    ``threshold`` (the evaluations of rl-zoo3's or any EvalCallback that logs ``eval/success_rate``);
    with ``record_path``, write the step and the evaluations there as JSON."""

    def __init__(self, threshold: float = 0.9, evaluations: int = 3, record_path: str | None = None, verbose: int = 1):
        super().__init__(verbose)
        if not 0.0 < threshold <= 1.0 or evaluations < 1:
            raise ValueError(f"threshold must be in (0, 1] and evaluations >= 1, got {threshold}, {evaluations}")
        self.threshold, self.evaluations, self.record_path = threshold, evaluations, record_path
        self.log = _EvaluationLog()
        self.stopped_at: int | None = None

    def _init_callback(self) -> None:
        self.model.logger.output_formats.append(self.log)

    def _on_step(self) -> bool:
        recent = self.log.success[-self.evaluations :]
        if len(recent) == self.evaluations and sum(recent) / self.evaluations >= self.threshold:
            self.stopped_at = self.num_timesteps
            if self.record_path is not None:
                Path(self.record_path).write_text(json.dumps({"stopped_at": self.stopped_at, "evaluations": recent}))
            if self.verbose:
                mean = sum(recent) / len(recent)
                print(f"StopOnSuccessCallback: mean success {mean:.2f} at step {self.num_timesteps}")
            return False
        return True
