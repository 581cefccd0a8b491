"""ObjectCountMixture: one goal env that draws its object count per episode, padded to the largest.

A curriculum can also train one agent on every count at once. HER's replay buffer takes one
observation space, so each count's (planner-wrapped) env is laid into the largest count's layout,
value by value as an :class:`sb3_plan.entities.EntitySpec` assigns them. An object an episode
lacks repeats the episode's last object in every value (observation and both goals), so running
statistics such as VecNormalize's keep each object's range, and the reward of the padded goals is
the episode's own: a repeated slot is reached exactly when the slot it repeats is. The observation's
``object_mask`` (:data:`sb3_plan.entities.OBJECT_MASK`) says which objects are real (1) or repeats
(0); :class:`sb3_plan.extractors.EntityExtractor` leaves the repeats out of its pooling, so a
one-object episode gives the same features as the one-object env. Normalise only the goal env's
three keys (VecNormalize's ``norm_obs_keys``; ``sb3_plan.zoo`` does) and leave the mask as it is.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from sb3_plan.entities import OBJECT_MASK, EntitySpec, check_spec, map_per_entity
from sb3_plan.slots import OBS_KEYS


class ObjectCountMixture(gym.Env):
    """Each episode one of ``envs`` (goal envs of one kind with 1..N objects), drawn with ``weights``,
    its observations laid into the layout of the env with the most objects, with an ``object_mask``.

    Example::

        >>> import gymnasium as gym, sb3_plan
        >>> from sb3_plan.wrappers import ObjectCountMixture, PlannerSubgoalWrapper
        >>> envs = [PlannerSubgoalWrapper(gym.make(f"sb3_plan/FetchStack{n}-v0"), "blocks",
        ...                               domain_kwargs={"n_blocks": n, "gripper_in_goal": True}) for n in (1, 2)]
        >>> mixture = ObjectCountMixture(envs, entities="fetch_blocks")
        >>> obs, info = mixture.reset(seed=0)
        >>> obs["observation"].shape, bool(obs["object_mask"].sum() == info["n_objects"])
        ((40,), True)

    Args:
        envs: the envs, one per object count; they share the action space. Their ``compute_reward``
            is the largest one's.
        entities: the spec that lays out every env's values (a name in ``sb3_plan.entities.SPECS``).
        weights: the chance of each env per episode (uniform by default).
    """

    def __init__(
        self,
        envs: Sequence[gym.Env],
        entities: EntitySpec | dict | str = "fetch_blocks",
        weights: Sequence[float] | None = None,
    ):
        if not envs:
            raise ValueError("ObjectCountMixture needs at least one env")
        spec = EntitySpec.from_kwargs(entities)
        layouts = [check_spec(spec, env.observation_space) for env in envs]
        self.largest = int(np.argmax([layout.n_objects for layout in layouts]))
        target = layouts[self.largest]
        if any(env.action_space != envs[0].action_space for env in envs):
            raise ValueError("the mixture's envs must share one action space")
        weights = np.full(len(envs), 1.0 / len(envs)) if weights is None else np.asarray(weights, dtype=np.float64)
        if weights.shape != (len(envs),) or (weights < 0).any() or not weights.sum() > 0:
            raise ValueError(f"weights must be {len(envs)} values >= 0, not all 0; got {weights}")
        largest_space = envs[self.largest].observation_space
        if OBJECT_MASK in largest_space.spaces:
            raise ValueError(f"the mixture's envs already have an {OBJECT_MASK!r} observation; the mixture writes it")
        self.envs, self.weights = list(envs), weights / weights.sum()
        self.n_objects = [layout.n_objects for layout in layouts]
        n_max = self.n_objects[self.largest]
        mask_space = spaces.Box(0.0, 1.0, (n_max,), dtype=np.float32)
        self.observation_space = spaces.Dict({**largest_space.spaces, OBJECT_MASK: mask_space})
        self.action_space = envs[0].action_space
        # per env and key: which of its values each value of the largest layout takes
        self._sources = [{key: map_per_entity(layout, target, key) for key in OBS_KEYS} for layout in layouts]
        self._masks = [(np.arange(n_max) < n).astype(np.float32) for n in self.n_objects]
        self.current = self.largest
        self._seeds: list[int | None] = [None] * len(self.envs)

    def _pad(self, obs: dict[str, np.ndarray]) -> dict[str, np.ndarray]:
        sources = self._sources[self.current]
        out = {key: obs[key][sources[key]] for key in OBS_KEYS}
        out[OBJECT_MASK] = self._masks[self.current].copy()
        return out

    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None):
        super().reset(seed=seed)
        if seed is not None:  # each env takes its seed (seed + its index) at its next episode
            self._seeds = [seed + i for i in range(len(self.envs))]
        self.current = int(self.np_random.choice(len(self.envs), p=self.weights))
        env_seed, self._seeds[self.current] = self._seeds[self.current], None
        obs, info = self.envs[self.current].reset(seed=env_seed, options=options)
        return self._pad(obs), {**info, "n_objects": self.n_objects[self.current]}

    def step(self, action):
        obs, reward, terminated, truncated, info = self.envs[self.current].step(action)
        return self._pad(obs), reward, terminated, truncated, {**info, "n_objects": self.n_objects[self.current]}

    def compute_reward(self, achieved_goal: np.ndarray, desired_goal: np.ndarray, info: Any = None) -> np.ndarray:
        """The largest env's reward, which on padded goals is the episode's own (module docstring)."""
        return self.envs[self.largest].compute_reward(achieved_goal, desired_goal, info)

    def render(self):
        return self.envs[self.current].render()

    def close(self):
        for env in self.envs:
            env.close()


def fetch_stack_mixture(
    counts: Sequence[int] = (1, 2, 3),
    weights: Sequence[float] | None = None,
    count_env_kwargs: Mapping[int, Mapping[str, Any]] | None = None,
    domain_kwargs: Mapping[str, Any] | None = None,
    kappa: float = 0.0,
    **wrapper_kwargs,
):
    """sb3_plan/FetchStackMix-v0 (and -Mix2-v0, one and two blocks): FetchStack with each count of
    ``counts`` through its planner; ``count_env_kwargs`` gives a count's env its constructor
    arguments (``{1: {"air_target_prob": 0.5}}``: one-block episodes with lifted targets), and
    ``domain_kwargs`` every count's blocks domain more arguments (``{"lift": 0.1}``). ``kappa`` > 0
    puts an :class:`ObservationNoiseWrapper` between each count's env and its planner, so the noise
    reaches the policy and the abstraction (the zoo's other tasks have it as their first wrapper)."""
    from sb3_plan.wrappers import ObservationNoiseWrapper, PlannerSubgoalWrapper

    def perceived(env: gym.Env) -> gym.Env:
        return ObservationNoiseWrapper(env, kappa) if kappa != 0 else env  # a negative kappa raises there

    count_env_kwargs = dict(count_env_kwargs or {})
    if unknown := sorted(set(count_env_kwargs) - set(counts)):
        raise ValueError(f"count_env_kwargs names counts {unknown} that are not among counts {tuple(counts)}")
    envs = [
        PlannerSubgoalWrapper(
            perceived(gym.make(f"sb3_plan/FetchStack{n}-v0", **count_env_kwargs.get(n, {}))), "blocks",
            domain_kwargs={**(domain_kwargs or {}), "n_blocks": n, "gripper_in_goal": True}, **wrapper_kwargs,
        )
        for n in counts
    ]  # fmt: skip
    return ObjectCountMixture(envs, entities="fetch_blocks", weights=weights)
