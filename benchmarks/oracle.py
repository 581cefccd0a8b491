"""Run a scripted controller through PlannerSubgoalWrapper; print success, subgoals and the median
steps spent under each plan action (over the episodes that reach it) as JSON.

    python benchmarks/oracle.py --env FetchPickAndPlace-v4 --episodes 50
    python benchmarks/oracle.py --env sb3_plan/FetchStack2-v0 --kappa 0.04 --replan-patience 5

With --kappa the controller and the abstraction see the noisy observations an agent would
(ObservationNoiseWrapper inside the planner, as in zoo_configs/), and success is judged on the
noise-free state: how well the wrapper's subgoals hold up at that noise for a controller that
does not learn (its own hard thresholds suffer from the noise too).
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
from sb3_plan.controllers import CONTROLLERS
from sb3_plan.wrappers import ObservationNoiseWrapper, PlannerSubgoalWrapper

sys.path.insert(0, str(Path(__file__).parent))
from run_grid import parse_key_values  # noqa: E402


def run(
    env_id: str,
    episodes: int,
    seed: int,
    kappa: float = 0.0,
    reach_requires_atoms: bool | None = None,
    replan_patience: int = 0,
    subgoal_slots: str = "held",
    settle_steps: int = 0,
    domain_kwargs: dict | None = None,
    settle_actions: str | None = None,
) -> dict:
    """``reach_requires_atoms`` None: the domain's choice, as the wrapper's default."""
    gym.register_envs(gymnasium_robotics)
    inner = ObservationNoiseWrapper(gym.make(env_id), kappa, seed=seed)
    domain = sb3_plan.domains.for_env(env_id, **(domain_kwargs or {}))
    env = PlannerSubgoalWrapper(
        inner, domain, reach_requires_atoms=reach_requires_atoms, replan_patience=replan_patience,
        subgoal_slots=subgoal_slots, settle_steps=settle_steps, settle_actions=settle_actions,
    )  # fmt: skip
    controller = CONTROLLERS[env_id]
    successes, reached, sequences, spent = [], [], collections.Counter(), collections.defaultdict(list)
    for episode in range(episodes):
        obs, info = env.reset(seed=seed + episode)
        actions = [env.next_action]
        steps_under = collections.Counter()
        done = False
        while not done:
            steps_under[env.next_action or "<final goal>"] += 1
            obs, _, terminated, truncated, info = env.step(controller(obs))
            done = terminated or truncated
            if env.next_action != actions[-1]:
                actions.append(env.next_action)
        for action, steps in steps_under.items():
            spent[action].append(steps)
        successes.append(float(info["is_success"]))
        reached.append(info["subgoals_reached"])
        names = [a or "<final goal>" for a in actions]
        sequences[" -> ".join(names[:12]) + (f" -> ... ({len(names) - 12} more)" if len(names) > 12 else "")] += 1
    return {
        "env": env_id,
        "episodes": episodes,
        "seed": seed,
        "kappa": kappa,
        "reach_requires_atoms": env.reach_requires_atoms,
        "replan_patience": replan_patience,
        "subgoal_slots": subgoal_slots,
        "settle_steps": settle_steps,
        "settle_actions": settle_actions,
        "domain_kwargs": domain_kwargs or {},
        "success_rate": float(np.mean(successes)),
        "mean_subgoals_reached": float(np.mean(reached)),
        "min_subgoals_reached": int(np.min(reached)),
        "subgoal_sequences": dict(sequences.most_common(5)),
        "median_steps_per_action": {action: float(np.median(steps)) for action, steps in spent.items()},
        "planner_cache_hit_rate": env.planner.hit_rate,
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--env", required=True, choices=sorted(CONTROLLERS))
    parser.add_argument("--episodes", type=int, default=50)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--kappa", type=float, default=0.0, help="observation noise (ObservationNoiseWrapper)")
    parser.add_argument(
        "--reach-requires-atoms", action=argparse.BooleanOptionalAction, default=None, help="default: the domain's"
    )
    parser.add_argument("--replan-patience", type=int, default=0, help="PlannerSubgoalWrapper's replan_patience")
    parser.add_argument("--subgoal-slots", choices=["held", "free"], default="held", help="PlannerSubgoalWrapper's")
    parser.add_argument("--settle-steps", type=int, default=0, help="PlannerSubgoalWrapper's settle_steps")
    parser.add_argument("--settle-actions", help="PlannerSubgoalWrapper's settle_actions (default: every action)")
    parser.add_argument(
        "--domain-kwargs", nargs="*", default=[], metavar="KEY=VALUE", help="the env's domain's arguments (lift=0.1)"
    )
    args = parser.parse_args()
    try:
        domain_kwargs = parse_key_values(args.domain_kwargs, "--domain-kwargs")
    except ValueError as error:
        parser.error(str(error))
    result = run(
        args.env, args.episodes, args.seed, args.kappa, args.reach_requires_atoms, args.replan_patience,
        args.subgoal_slots, args.settle_steps, domain_kwargs, args.settle_actions,
    )  # fmt: skip
    print(json.dumps(result, indent=2))


if __name__ == "__main__":
    main()
