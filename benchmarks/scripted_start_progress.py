"""Where a scripted start leaves a trial's task: the plan progress after k steps of its scripted controller.

    python benchmarks/scripted_start_progress.py --trial runs/grid/sb3_plan_FetchToolUse-v0/<variant>/kappa0/seed0 \\
        --steps 24 36 48 60 [--starts 12] [--controller fetch_rake]

Builds the trial's task from its config.yml (its wrappers, without its ``ScriptedStartWrapper``) with the
env arguments it was evaluated with and, for each k, starts ``--starts`` episodes after exactly k
scripted steps (``min_steps = max_steps = k``).
It prints k and how many starts begin at plan progress 0, 1, ...: the range of k to give
``ScriptedStartWrapper(min_steps=..., max_steps=...)`` for a stage that starts at a given plan step.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import gymnasium as gym
import numpy as np
import yaml
from rl_zoo3.utils import get_wrapper_class
from trace_episode import trial_env_kwargs

import sb3_plan  # noqa: F401  (registers the sb3_plan/ envs)
from sb3_plan.wrappers import ScriptedStartWrapper


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trial", type=Path, required=True, help="a run_grid.py trial folder (its config.yml)")
    parser.add_argument("--steps", type=int, nargs="+", required=True, help="scripted steps before each start")
    parser.add_argument("--starts", type=int, default=12, help="starts per number of steps")
    parser.add_argument("--controller", default="fetch_rake", help="a controller of sb3_plan.controllers")
    args = parser.parse_args()
    task, entry = next(iter(yaml.safe_load((args.trial / "config.yml").read_text()).items()))
    entry["env_wrapper"] = [w for w in entry.get("env_wrapper", []) if "ScriptedStartWrapper" not in str(w)]
    env = get_wrapper_class(entry)(gym.make(task, **trial_env_kwargs(args.trial)))
    print(f"{task}: starts by plan progress 0, 1, ... after k scripted steps ({args.starts} starts each)")
    for k in args.steps:
        starts = ScriptedStartWrapper(env, args.controller, max_steps=k, min_steps=k, prob=1.0)
        starts.reset(seed=0)
        progress = [starts.reset()[1]["plan_progress"] for _ in range(args.starts)]
        print(k, np.bincount(np.array(progress, dtype=int)).tolist())


if __name__ == "__main__":
    main()
