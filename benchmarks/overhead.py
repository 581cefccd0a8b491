"""Step-time overhead of PlannerSubgoalWrapper over the raw env, and cold vs cached planning.

    python benchmarks/overhead.py --env FetchPickAndPlace-v4 --steps 3000

Prints JSON. Both envs replay the same seeded action sequence, in interleaved chunks of 250
steps; times are medians per step, the first chunk left out as warm-up.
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


class Stepper:
    """Steps one env through a fixed action sequence, chunk by chunk, timing each step."""

    def __init__(self, env: gym.Env, actions: np.ndarray, seed: int):
        self.env, self.actions, self.seed, self.i, self.times = env, actions, seed, 0, []
        env.reset(seed=seed)

    def run(self, n: int) -> None:
        for action in self.actions[self.i : self.i + n]:
            start = time.perf_counter()
            _, _, terminated, truncated, _ = self.env.step(action)
            self.times.append(time.perf_counter() - start)
            if terminated or truncated:
                self.env.reset(seed=self.seed + self.i)
            self.i += 1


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
    parser.add_argument("--subgoal-slots", choices=["held", "free"], default="held", help="PlannerSubgoalWrapper's")
    args = parser.parse_args()
    gym.register_envs(gymnasium_robotics)
    raw = gym.make(args.env)
    wrapped = PlannerSubgoalWrapper(
        gym.make(args.env), sb3_plan.domains.for_env(args.env), subgoal_slots=args.subgoal_slots
    )
    raw.action_space.seed(args.seed)
    actions = np.array([raw.action_space.sample() for _ in range(args.steps)])
    raw_run, wrapped_run = Stepper(raw, actions, args.seed), Stepper(wrapped, actions, args.seed)
    while raw_run.i < len(actions):  # interleaved chunks, so machine load hits both alike
        raw_run.run(250)
        wrapped_run.run(250)
    raw_t, wrapped_t = np.median(raw_run.times[250:]), np.median(wrapped_run.times[250:])
    result = {
        "env": args.env,
        "steps": args.steps,
        "subgoal_slots": args.subgoal_slots,
        "raw_step_s": float(raw_t),
        "wrapped_step_s": float(wrapped_t),
        "ratio": float(wrapped_t / raw_t),
        "cache_hit_rate": wrapped.planner.hit_rate,
        **planning_times(args.env, repeats=50),
    }
    print(json.dumps(result, indent=2))


if __name__ == "__main__":
    main()
