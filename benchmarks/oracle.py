"""Run a scripted controller through PlannerSubgoalWrapper; print success and subgoals as JSON.

python benchmarks/oracle.py --env FetchPickAndPlace-v4 --episodes 50 [--replan on_change]
"""

from __future__ import annotations

import argparse
import collections
import json
import sys
from pathlib import Path

import gymnasium as gym
import gymnasium_robotics
import numpy as np

import sb3_plan  # noqa: F401  (registers the sb3_plan/ envs)
import sb3_plan.domains
from sb3_plan.wrappers import PlannerSubgoalWrapper

sys.path.insert(0, str(Path(__file__).parent))
from controllers import CONTROLLERS  # noqa: E402


def run(env_id: str, episodes: int, seed: int, replan: str = "monitor") -> dict:
    gym.register_envs(gymnasium_robotics)
    env = PlannerSubgoalWrapper(gym.make(env_id), sb3_plan.domains.for_env(env_id), replan=replan)
    controller = CONTROLLERS[env_id]
    successes, reached, sequences = [], [], collections.Counter()
    for episode in range(episodes):
        obs, info = env.reset(seed=seed + episode)
        actions = [env.next_action]
        done = False
        while not done:
            obs, _, terminated, truncated, info = env.step(controller(obs))
            done = terminated or truncated
            if env.next_action != actions[-1]:
                actions.append(env.next_action)
        successes.append(float(info["is_success"]))
        reached.append(info["subgoals_reached"])
        names = [a or "<final goal>" for a in actions]
        sequences[" -> ".join(names[:12]) + (f" -> ... ({len(names) - 12} more)" if len(names) > 12 else "")] += 1
    return {
        "env": env_id,
        "episodes": episodes,
        "seed": seed,
        "replan": replan,
        "success_rate": float(np.mean(successes)),
        "mean_subgoals_reached": float(np.mean(reached)),
        "min_subgoals_reached": int(np.min(reached)),
        "subgoal_sequences": dict(sequences.most_common(5)),
        "planner_cache_hit_rate": env.planner.hit_rate,
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--env", required=True, choices=sorted(CONTROLLERS))
    parser.add_argument("--episodes", type=int, default=50)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--replan", default="monitor", choices=["monitor", "on_change"])
    args = parser.parse_args()
    print(json.dumps(run(args.env, args.episodes, args.seed, args.replan), indent=2))


if __name__ == "__main__":
    main()
