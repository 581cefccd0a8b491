"""Run a grid of (task, variant, kappa, seed) rl-zoo3 trainings as Ray tasks; finished trials are skipped.

    python benchmarks/run_grid.py --tasks sb3_plan/PointFourRooms-v0 --variants planned plain \\
        --kappas 0 --seeds 0 1 2 --steps 60000 --out runs/grid

On this machine Ray starts embedded (one trial per CPU); ``--address auto`` (or ray://...) runs the
same grid on an existing Ray cluster. Each trial writes, under OUT/<task>/<algo>-<variant>/
kappa<k>/seed<s>/: config.yml (the rl-zoo3 file it ran), train.log, the rl-zoo3 log folder
(evaluations.npz holds the evaluation success), subgoals.csv (SubgoalMetricsCallback), done.json.
Variants: ``planned`` (zoo_configs/<algo>.yml), ``plain`` (zoo_configs/<algo>_plain_her.yml),
``single_subgoal`` (planned with sb3_plan.her.SingleSubgoalHerReplayBuffer).
"""

from __future__ import annotations

import argparse
import itertools
import json
import os
import subprocess
import sys
import time
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
VARIANT_FILES = {"planned": "{algo}.yml", "single_subgoal": "{algo}.yml", "plain": "{algo}_plain_her.yml"}
SINGLE_SUBGOAL_BUFFER = "__import__('sb3_plan.her', fromlist=['x']).SingleSubgoalHerReplayBuffer"


def trial_dir(out: Path, task: str, algo: str, variant: str, kappa: float, seed: int) -> Path:
    return out / task.replace("/", "_") / f"{algo}-{variant}" / f"kappa{kappa:g}" / f"seed{seed}"


def trial_config(task: str, algo: str, variant: str, kappa: float, folder: Path) -> dict:
    """The task's rl-zoo3 entry with this trial's noise level, metrics file and replay buffer."""
    source = ROOT / "zoo_configs" / VARIANT_FILES[variant].format(algo=algo)
    entry = yaml.safe_load(source.read_text())[task]
    for wrapper in entry.get("env_wrapper", []):
        if isinstance(wrapper, dict) and "sb3_plan.wrappers.ObservationNoiseWrapper" in wrapper:
            wrapper["sb3_plan.wrappers.ObservationNoiseWrapper"]["kappa"] = float(kappa)
    if "callback" in entry:
        entry["callback"] = [{"sb3_plan.callbacks.SubgoalMetricsCallback": {"log_path": str(folder / "subgoals.csv")}}]
    if variant == "single_subgoal":
        entry["replay_buffer_class"] = SINGLE_SUBGOAL_BUFFER
    return {task: entry}


def run_trial(
    task: str,
    algo: str,
    variant: str,
    kappa: float,
    seed: int,
    steps: int,
    out: str,
    eval_freq: int,
    eval_episodes: int,
) -> dict:
    folder = trial_dir(Path(out), task, algo, variant, kappa, seed)
    done = folder / "done.json"
    if done.exists():
        return json.loads(done.read_text())
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "subgoals.csv").unlink(missing_ok=True)
    config = folder / "config.yml"
    config.write_text(yaml.safe_dump(trial_config(task, algo, variant, kappa, folder)))
    command = [
        sys.executable,
        "-m",
        "rl_zoo3.train",
        "--algo",
        algo,
        "--env",
        task,
        "--gym-packages",
        "gymnasium_robotics",
        "sb3_plan",
        "--conf-file",
        str(config),
        "-n",
        str(steps),
        "--seed",
        str(seed),
        "--eval-freq",
        str(eval_freq),
        "--eval-episodes",
        str(eval_episodes),
        "--n-eval-envs",
        "1",
        "-f",
        str(folder / "logs"),
        "--log-interval",
        "10",
    ]
    env = {
        **os.environ,
        "OMP_NUM_THREADS": "1",
        "MKL_NUM_THREADS": "1",
        "MUJOCO_GL": os.environ.get("MUJOCO_GL", "egl"),
    }
    commit = subprocess.run(
        ["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, capture_output=True, text=True
    ).stdout.strip()
    start = time.time()
    with open(folder / "train.log", "w") as log:
        code = subprocess.call(command, cwd=ROOT, stdout=log, stderr=subprocess.STDOUT, env=env)
    result = {
        "task": task,
        "algo": algo,
        "variant": variant,
        "kappa": kappa,
        "seed": seed,
        "steps": steps,
        "wall_s": round(time.time() - start, 1),
        "returncode": code,
        "commit": commit,
    }
    if code == 0:
        done.write_text(json.dumps(result, indent=2))
    return result


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tasks", nargs="+", required=True)
    parser.add_argument("--algo", default="ddpg")
    parser.add_argument("--variants", nargs="+", default=["planned"], choices=sorted(VARIANT_FILES))
    parser.add_argument("--kappas", nargs="+", type=float, default=[0.0])
    parser.add_argument("--seeds", nargs="+", type=int, default=[0])
    parser.add_argument("--steps", type=int, required=True)
    parser.add_argument("--eval-freq", type=int, default=5000)
    parser.add_argument("--eval-episodes", type=int, default=20)
    parser.add_argument("--out", default="runs/grid")
    parser.add_argument("--address", default=None, help="an existing Ray cluster (auto, ray://host:port)")
    parser.add_argument("--cpus-per-trial", type=float, default=1.0)
    args = parser.parse_args()

    import ray

    ray.init(
        address=args.address or "local",
        include_dashboard=False,
        log_to_driver=False,
        runtime_env=None if args.address is None else {"working_dir": str(ROOT)},
    )
    remote = ray.remote(num_cpus=args.cpus_per_trial)(run_trial)
    grid = list(itertools.product(args.tasks, args.variants, args.kappas, args.seeds))
    pending = {
        remote.remote(
            t, args.algo, v, k, s, args.steps, str(Path(args.out).resolve()), args.eval_freq, args.eval_episodes
        ): (t, v, k, s)
        for t, v, k, s in grid
    }
    print(f"{len(grid)} trials; results in {args.out}", flush=True)
    failed = 0
    while pending:
        ready, _ = ray.wait(list(pending), num_returns=1)
        result = ray.get(ready[0])
        pending.pop(ready[0])
        failed += result["returncode"] != 0
        print(json.dumps(result), f"({len(grid) - len(pending)}/{len(grid)} done)", flush=True)
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
