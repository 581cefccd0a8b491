"""Step-time overhead of PlannerSubgoalWrapper over the raw env, and cold vs cached planning.

    python benchmarks/overhead.py --env FetchPickAndPlace-v4 --steps 3000

Prints JSON. Both envs replay the same seeded action sequence; times are medians per step.
"""

from __future__ import annotations

import argparse
import json
import time

import gymnasium as gym
import gymnasium_robotics
import numpy as np

import sb3_plan.domains
from sb3_plan.wrappers import PlannerSubgoalWrapper


def step_times(env: gym.Env, actions: np.ndarray, seed: int) -> np.ndarray:
    env.reset(seed=seed)
    times = np.empty(len(actions))
    for i, action in enumerate(actions):
        start = time.perf_counter()
        _, _, terminated, truncated, _ = env.step(action)
        times[i] = time.perf_counter() - start
        if terminated or truncated:
            env.reset(seed=seed + i)
    return times


def planning_times(env_id: str, repeats: int) -> dict:
    domain = sb3_plan.domains.for_env(env_id)
    env = PlannerSubgoalWrapper(gym.make(env_id), domain)
    env.reset(seed=0)
    state, goal = env.abstract_state, env.goal_atoms
    cold = []
    for _ in range(repeats):
        planner = domain.make_planner()
        start = time.perf_counter()
        planner.plan(state, goal)
        cold.append(time.perf_counter() - start)
    cached = []
    for _ in range(repeats):
        start = time.perf_counter()
        env.planner.plan(state, goal)
        cached.append(time.perf_counter() - start)
    return {"cold_plan_s": float(np.median(cold)), "cached_plan_s": float(np.median(cached))}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--env", default="FetchPickAndPlace-v4")
    parser.add_argument("--steps", type=int, default=3000)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args()
    gym.register_envs(gymnasium_robotics)
    raw = gym.make(args.env)
    wrapped = PlannerSubgoalWrapper(gym.make(args.env), sb3_plan.domains.for_env(args.env))
    raw.action_space.seed(args.seed)
    actions = np.array([raw.action_space.sample() for _ in range(args.steps)])
    step_times(raw, actions[:200], args.seed)  # warm-up
    step_times(wrapped, actions[:200], args.seed)
    raw_t = np.median(step_times(raw, actions, args.seed))
    wrapped_t = np.median(step_times(wrapped, actions, args.seed))
    result = {
        "env": args.env,
        "steps": args.steps,
        "raw_step_s": float(raw_t),
        "wrapped_step_s": float(wrapped_t),
        "ratio": float(wrapped_t / raw_t),
        "cache_hit_rate": wrapped.planner.hit_rate,
        **planning_times(args.env, repeats=50),
    }
    print(json.dumps(result, indent=2))


if __name__ == "__main__":
    main()
