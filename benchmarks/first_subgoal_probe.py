"""How fast DDPG + HER learns a one-block task's first plan steps, on variants of its goal distribution.

    python benchmarks/first_subgoal_probe.py --variants pnp pnp_table stack1 stack1_near --seeds 0 --steps 14000

The one-block tasks start alike (FetchPickAndPlace and FetchStack1 give the same observations and
the same first subgoal for the same seed and actions) and differ in their final goals:
``pnp`` FetchPickAndPlace-v4 (half the targets in the air), ``pnp_table`` the same with every
target on the table, ``stack1`` sb3_plan/FetchStack1-v0 (the block's target at least 0.1 m from
its start, a gripper goal above it), ``stack1_near`` FetchStack1 with ``target_min_distance=0``.
Each is trained through the planner with sb3_plan.zoo's FetchPickAndPlace DDPG settings (target
clamp, reach_requires_atoms) and a policy of --policies (the MLP 300x3, the entity extractor as a
deep set, or with one attention layer) and prints the mean plan steps done per episode in
each 2k steps; with --out, JSON.
"""

from __future__ import annotations

import argparse
import itertools
import json
from pathlib import Path

import gymnasium as gym
import gymnasium_robotics
import numpy as np
import torch as th
from gymnasium.wrappers import TimeLimit
from gymnasium_robotics.envs.fetch.pick_and_place import MujocoFetchPickAndPlaceEnv
from stable_baselines3 import DDPG, HerReplayBuffer
from stable_baselines3.common.callbacks import BaseCallback
from stable_baselines3.common.monitor import Monitor
from stable_baselines3.common.noise import NormalActionNoise
from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize

import sb3_plan  # noqa: F401  (registers the envs)
from sb3_plan import zoo
from sb3_plan.domains import blocks
from sb3_plan.extractors import EntityExtractor
from sb3_plan.policies import TargetBoundedMultiInputPolicy
from sb3_plan.wrappers import PlannerSubgoalWrapper

gym.register_envs(gymnasium_robotics)


def pick_and_place_on_the_table() -> gym.Env:
    env = MujocoFetchPickAndPlaceEnv()
    env.target_in_the_air = False
    return TimeLimit(env, 50)


VARIANTS = {
    "pnp": lambda: (gym.make("FetchPickAndPlace-v4"), blocks.domain(n_blocks=1)),
    "pnp_table": lambda: (pick_and_place_on_the_table(), blocks.domain(n_blocks=1)),
    "stack1": lambda: (gym.make("sb3_plan/FetchStack1-v0"), blocks.domain(n_blocks=1, gripper_in_goal=True)),
    "stack1_near": lambda: (
        gym.make("sb3_plan/FetchStack1-v0", target_min_distance=0.0),
        blocks.domain(n_blocks=1, gripper_in_goal=True),
    ),
}


class EpisodeLog(BaseCallback):
    def __init__(self) -> None:
        super().__init__()
        self.episodes: list[tuple[int, float, float]] = []

    def _on_step(self) -> bool:
        for info, done in zip(self.locals["infos"], self.locals["dones"]):
            if done:
                self.episodes.append((self.num_timesteps, info["plan_progress"], info["is_success"]))
        return True


POLICIES = {
    "mlp": {"net_arch": [300, 300, 300]},
    "entities": {"net_arch": [256, 256], "features_extractor_class": EntityExtractor},  # a deep set
    "attention": {"net_arch": [256, 256], "features_extractor_class": EntityExtractor,
                  "features_extractor_kwargs": {"attention_layers": 1}},
}  # fmt: skip


def run(variant: str, seed: int, steps: int, policy: str = "mlp", window: int = 2000) -> list[dict]:
    def make() -> gym.Env:
        env, domain = VARIANTS[variant]()
        return Monitor(PlannerSubgoalWrapper(env, domain, reach_requires_atoms=True))

    venv = VecNormalize(DummyVecEnv([make]), norm_reward=False)
    entry = zoo.hyperparams("ddpg")["FetchPickAndPlace-v4"]  # the zoo's settings, its policy's net replaced
    model = DDPG(
        TargetBoundedMultiInputPolicy, venv, replay_buffer_class=HerReplayBuffer,
        replay_buffer_kwargs=eval(entry["replay_buffer_kwargs"]),
        policy_kwargs={**eval(entry["policy_kwargs"]), **POLICIES[policy]},
        action_noise=NormalActionNoise(np.zeros(4), entry["noise_std"] * np.ones(4)), seed=seed,
        train_freq=tuple(entry["train_freq"]),
        **{key: entry[key] for key in ("gamma", "gradient_steps", "learning_rate", "batch_size", "tau",
                                       "buffer_size", "learning_starts")},
    )  # fmt: skip
    log = EpisodeLog()
    model.learn(steps, callback=log)
    episodes = np.array(log.episodes)
    rows = []
    for start in range(0, steps, window):
        part = episodes[(episodes[:, 0] > start) & (episodes[:, 0] <= start + window)]
        progress, success = (round(float(part[:, column].mean()), 3) for column in (1, 2))
        rows.append(
            {
                "variant": variant,
                "policy": policy,
                "seed": seed,
                "steps": start + window,
                "plan_progress": progress,
                "success": success,
            }
        )
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--variants", nargs="+", default=list(VARIANTS), choices=list(VARIANTS))
    parser.add_argument("--seeds", nargs="+", type=int, default=[0])
    parser.add_argument("--policies", nargs="+", default=["mlp"], choices=list(POLICIES))
    parser.add_argument("--steps", type=int, default=14000)
    parser.add_argument("--out", default=None)
    args = parser.parse_args()
    th.set_num_threads(1)
    rows = []
    for variant, policy, seed in itertools.product(args.variants, args.policies, args.seeds):
        for row in run(variant, seed, args.steps, policy):
            rows.append(row)
            print(json.dumps(row), flush=True)
    if args.out:
        Path(args.out).write_text(json.dumps(rows, indent=1))


if __name__ == "__main__":
    main()
