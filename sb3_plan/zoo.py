"""rl-zoo3 hyper-parameters of sb3-plan's tasks, written once.

Each task needs two numbers, its episode length T and its observation size; the seed paper's
settings follow from them (../shared/seed/README.md): gamma = 1 - 1/T, 3 hidden layers of 12 x
the observation size, 15 gradient steps per 50 env steps, a buffer of 5000 episodes (capped at
1M), and, as in the HER authors' code, the target critic kept in the returns' range
[-1/(1 - gamma), 0] (``sb3_plan.policies``). A task may discount as a shorter one
(``discount_horizon``): the point's rooms discount as a 50-step task (gamma 0.98), not as their
700-step episode (why: docs/results.md). A task's training env may take other arguments than its
evaluation env (:data:`TRAINING_ENV_KWARGS`). The planner wrapper finds each env's domain from its id
(``sb3_plan.domains.ENV_DOMAINS``), and the domain says whether a reach needs its atoms. The
plain-HER twin is the same entry without the planner.

The block-count mixtures (:data:`MIXTURES`) are object-centric (:func:`object_centric`): the
relational ``EntityExtractor`` with 256 x 2 heads, discounted as a 50-step task, the HER authors'
``action_l2``, ``SubgoalHerReplayBuffer`` and ``SubgoalObjectMask``, one-block episodes on lifted
targets. That is the configuration whose two-block agents learn (docs/results.md, sessions 12-13;
they began as FetchStack1 agents, carried by ``benchmarks/run_grid.py --init-from --entities``).
Their planner lets each placement settle before it moves on (:data:`MIXTURE_PLANNING`).

``zoo_configs/ddpg.py``, ``ddpg_plain_her.py``, ``td3.py``, ``sac.py`` and ``tqc.py`` are rl-zoo3
config files built from :func:`hyperparams`::

    python -m rl_zoo3.train --algo ddpg --env FetchPickAndPlace-v4 --gym-packages gymnasium_robotics sb3_plan \\
        --conf-file zoo_configs/ddpg.py
"""

from __future__ import annotations

import copy
import re
from typing import NamedTuple

from sb3_plan.slots import OBS_KEYS


class Task(NamedTuple):
    horizon: int  # episode length T
    observation: int  # values in the observation
    steps: float  # rl-zoo3's n_timesteps
    discount_horizon: int | None = None  # gamma = 1 - 1/this (None: T)

    @property
    def discounted_steps(self) -> int:
        """The horizon the discount and the target clamp are set by: ``discount_horizon``, else T."""
        return self.discount_horizon or self.horizon

    @property
    def width(self) -> int:
        """The paper's hidden units per layer: 12 x the observation size."""
        return 12 * self.observation

    @property
    def gamma(self) -> float:
        return round(1 - 1 / self.discounted_steps, 5)


TASKS = {
    "FetchPickAndPlace-v4": Task(50, 25, 2e5),
    "sb3_plan/FetchStack1-v0": Task(50, 25, 2e5),
    "sb3_plan/FetchStack2-v0": Task(100, 40, 2e5),
    "sb3_plan/FetchStack3-v0": Task(150, 55, 4e5),
    "sb3_plan/FetchStack4-v0": Task(200, 70, 4e5),
    "sb3_plan/PointFourRooms-v0": Task(700, 4, 4e5, discount_horizon=50),
    "sb3_plan/PointRooms2x3-v0": Task(700, 4, 4e5, discount_horizon=50),
    "sb3_plan/FetchToolUse-v0": Task(100, 29, 2e5),
    "sb3_plan/AntFourRooms-v0": Task(700, 27, 4e5),
}
MIXTURES = {
    "sb3_plan/FetchStackMix-v0": "sb3_plan/FetchStack3-v0",
    "sb3_plan/FetchStackMix2-v0": "sb3_plan/FetchStack2-v0",
}
"""Envs that plan inside (ObjectCountMixture): no planner wrapper, the settings of their largest count."""
TRAINING_ENV_KWARGS = {"sb3_plan/FetchStack1-v0": {"air_target_prob": 0.5, "target_min_distance": 0.0}}
"""Arguments of a task's training env (rl-zoo3's ``env_kwargs`` entry; its evaluation env keeps the
task's own): FetchStack1 trains on FetchPickAndPlace's targets, half of them lifted, none kept from
the block, which a one-block agent needs to learn the grasp (docs/results.md, session 10)."""
MIXTURE_PLANNING = {"settle_steps": 2, "settle_actions": "move_o", "domain_kwargs": {"lift": 0.1, "hover": 0.12}}
"""A mixture's planner moves on from a placement once the block has rested there 3 steps (the
gripper's reach moves on at once: settling every action costs a one-block episode's 50 steps),
the gripper rises 10 cm over a block it leaves before it moves on, and a block goes onto another
by way of the point 12 cm over it (docs/results.md, sessions 16-20)."""
MIXTURE_DISCOUNT_HORIZON = 50
"""A mixture discounts (and clamps its target critic) as a 50-step task: each plan step is one."""
EXTRACTOR = "__import__('sb3_plan.extractors', fromlist=['x']).EntityExtractor"
RELATIONAL = "dict(token_layers=(256,), embed_dim=128, robot_context=True)"
"""The EntityExtractor with a per-token network that relates each object to the robot."""
ENTITY_SPECS = {"sb3_plan/FetchToolUse-v0": "fetch_tool_use"}
"""The :data:`sb3_plan.entities.SPECS` name of a task whose entities are not the blocks' (the
extractor's default, ``"fetch_blocks"``)."""
SUBGOAL_HER = "__import__('sb3_plan.replay', fromlist=['x']).SubgoalHerReplayBuffer"
OBJECT_MASK = "sb3_plan.wrappers.SubgoalObjectMask"
LIFT_COLUMN = {"column": 0.12, "column_from": 0.085}
"""The mask's column over a block: a lift's 10 cm keeps the block it leaves in view, a carry's 7 cm
over the block below does not, nor the hover's 14 cm (docs/results.md, sessions 18 and 20)."""
MIXTURE_NORMALIZE = f"{{'norm_obs': True, 'norm_reward': False, 'norm_obs_keys': {list(OBS_KEYS)}}}"
"""A mixture's VecNormalize: its ``object_mask`` stays 0 or 1."""
AVERAGED_ACTOR = {"sb3_plan.callbacks.AveragedActorCallback": {"horizon": 10000}}
"""SAC acts and is evaluated with a moving average of its actor's weights over about 10k env steps."""
ALGOS = ("ddpg", "td3", "sac", "tqc")
PLANNER = "sb3_plan.wrappers.PlannerSubgoalWrapper"
NOISE = "sb3_plan.wrappers.ObservationNoiseWrapper"  # kappa 0 here; benchmarks/run_grid.py sets it
METRICS = "sb3_plan.callbacks.SubgoalMetricsCallback"  # a planned entry's; benchmarks/run_grid.py gives it a file


def _common(task: Task, planned: bool, plans_inside: bool = False) -> dict:
    """What every algorithm's entry shares: the wrappers, HER, the discount, the buffer."""
    wrappers: list = [{NOISE: {"kappa": 0.0}}] if not plans_inside else []
    entry: dict = {"env_wrapper": wrappers}
    if planned:
        if not plans_inside:
            wrappers.append({PLANNER: {}})
        entry["callback"] = [METRICS]
    return {
        **entry,
        "monitor_kwargs": "dict(info_keywords=('is_success',))",
        "replay_buffer_class": "HerReplayBuffer",
        "replay_buffer_kwargs": "dict(goal_selection_strategy='future', n_sampled_goal=4)",
        "gamma": task.gamma,
        "train_freq": [1, "episode"],
        "n_timesteps": task.steps,
        "learning_rate": 1e-3,
        "tau": 0.05,  # polyak 0.95 (SB3 applies it per gradient step, the authors' code per episode)
        "buffer_size": min(5000 * task.horizon, 1_000_000),
        "learning_starts": 1000,
        "normalize": "{'norm_obs': True, 'norm_reward': False}",
    }


def ddpg(task: Task, planned: bool = True, plans_inside: bool = False) -> dict:
    """The seed paper's DDPG: 12 x observation units in 3 layers, batch 256, Gaussian noise 0.2,
    15 gradient steps per 50 env steps, the target critic clamped to [-1/(1 - gamma), 0]."""
    width = task.width
    return {
        **_common(task, planned, plans_inside),
        "policy": "sb3_plan.policies.TargetBoundedMultiInputPolicy",
        "policy_kwargs": f"dict(net_arch=[{width}, {width}, {width}], target_q_bounds=(-{task.discounted_steps}, 0))",
        "batch_size": 256,
        "noise_type": "normal",
        "noise_std": 0.2,
        "gradient_steps": 15 * task.horizon // 50,
    }


def td3(task: Task, planned: bool = True, plans_inside: bool = False) -> dict:
    """TD3 with DDPG's entry: SB3's TD3 adds the twin critics, the delayed actor updates and the
    smoothed target actions to the same networks, noise, clamp and update ratio."""
    return ddpg(task, planned, plans_inside)


def sac(task: Task, planned: bool = True, plans_inside: bool = False) -> dict:
    """SAC with DDPG's networks, batch, learning rate and update ratio: a stochastic actor whose
    entropy bonus is tuned (``ent_coef`` auto) instead of DDPG's action noise, SB3's twin critics,
    no target clamp (SB3's SAC policy has none); it acts and is evaluated with a
    :data:`AVERAGED_ACTOR` average of its actor's weights."""
    entry = {k: v for k, v in ddpg(task, planned, plans_inside).items() if k not in ("noise_type", "noise_std")}
    width = task.width
    return {**entry, "policy": "MultiInputPolicy", "policy_kwargs": f"dict(net_arch=[{width}, {width}, {width}])",
            "ent_coef": "auto", "callback": [*entry.get("callback", []), copy.deepcopy(AVERAGED_ACTOR)]}  # fmt: skip


def tqc(task: Task, planned: bool = True, plans_inside: bool = False) -> dict:
    """TQC, an alternative with fewer gradient steps (1 per 5 env steps) chosen for the 2-core
    machine; reasoned, not tuned (on FetchPickAndPlace it has reached 15 %, docs/notebook.md)."""
    return {
        **_common(task, planned, plans_inside),
        "policy": "MultiInputPolicy",
        "policy_kwargs": "dict(net_arch=[256, 256, 256], n_critics=2)",
        "batch_size": 512,
        "ent_coef": "auto",
        "gradient_steps": task.horizon // 5,
    }


def object_centric(policy_kwargs: str, net_arch: str = "[256, 256]", extractor_kwargs: str = "", task: str = "") -> str:
    """An entry's ``policy_kwargs`` with the EntityExtractor (``extractor_kwargs``, a ``dict(...)`` of
    its arguments, with ``task``'s entity spec where :data:`ENTITY_SPECS` names one) and a smaller
    head in place of the entry's MLP; the rest (the target clamp) kept. Already object-centric:
    returned as it is."""
    if "features_extractor_class" in policy_kwargs:
        return policy_kwargs
    if task in ENTITY_SPECS:
        spec = f"entities={ENTITY_SPECS[task]!r}"
        extractor_kwargs = extractor_kwargs[:-1] + f", {spec})" if extractor_kwargs else f"dict({spec})"
    kwargs = re.sub(r"net_arch=\[[^\]]*\]", f"net_arch={net_arch}", policy_kwargs)
    extractor = f", features_extractor_kwargs={extractor_kwargs}" if extractor_kwargs else ""
    return kwargs[:-1] + f", features_extractor_class={EXTRACTOR}{extractor})"


def mixture(algo_entry, largest: Task) -> dict:
    """A mixture's entry, from its algorithm's entry function and its largest count's task."""
    task = largest._replace(discount_horizon=MIXTURE_DISCOUNT_HORIZON)
    entry = algo_entry(task, True, plans_inside=True)
    policy_kwargs = object_centric(entry["policy_kwargs"], extractor_kwargs=RELATIONAL)
    if "target_q_bounds" in policy_kwargs:  # DDPG/TD3's policy: the HER authors' actor penalty too
        policy_kwargs = policy_kwargs[:-1] + ", action_l2=1.0)"
    return {
        **entry,
        "env_wrapper": [{OBJECT_MASK: dict(LIFT_COLUMN)}],
        "env_kwargs": {
            "count_env_kwargs": {1: dict(TRAINING_ENV_KWARGS["sb3_plan/FetchStack1-v0"])},
            **copy.deepcopy(MIXTURE_PLANNING),
        },
        "policy_kwargs": policy_kwargs,
        "replay_buffer_class": SUBGOAL_HER,
        "train_freq": [50, "step"],  # a mixture's episodes vary in length: train every 50 steps
        "gradient_steps": entry["gradient_steps"] * 50 // largest.horizon,
        "normalize": MIXTURE_NORMALIZE,
    }


def hyperparams(algo: str = "ddpg", planned: bool = True) -> dict[str, dict]:
    """rl-zoo3's ``hyperparams``: one entry per task of :data:`TASKS`."""
    entries = {"ddpg": ddpg, "td3": td3, "sac": sac, "tqc": tqc}
    if algo not in entries:
        raise ValueError(f"no zoo entries for {algo!r}; written for {sorted(entries)}")
    found = {env_id: entries[algo](task, planned) for env_id, task in TASKS.items()}
    for env_id, env_kwargs in TRAINING_ENV_KWARGS.items():
        found[env_id]["env_kwargs"] = dict(env_kwargs)
    if planned:  # a mixture plans inside: it has no plain twin
        for env_id, largest in MIXTURES.items():
            found[env_id] = mixture(entries[algo], TASKS[largest])
    return found
