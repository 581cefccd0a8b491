"""Training throughput (env steps/s) of each policy, planned and plain, in one run.

    python benchmarks/throughput.py --env sb3_plan/FetchStack2-v0 --steps 6000

Each cell is an rl-zoo3 training of the task's sb3_plan.zoo entry, planned or plain (without the
planner), with the entry's own MLP ("mlp"), the object-centric EntityExtractor ("entities", a
deep set) or the same with a per-token network over each object and the robot ("relational"),
one thread, no evaluation; steps/s is the last ``fps`` SB3 logs (its gradient steps included; the
first learning_starts steps are random and cheap, so use a budget several times larger). Prints a
table and writes JSON with --out.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import subprocess
import sys
import tempfile
from pathlib import Path

import yaml

from sb3_plan import zoo

ROOT = Path(__file__).resolve().parents[1]


def measure(env_id: str, algo: str, planned: bool, steps: int, policy_kwargs: str | None) -> float:
    """Steps/s of one training of ``steps`` steps (the last fps SB3 logs)."""
    entry = zoo.hyperparams(algo, planned)[env_id]
    entry.pop("callback", None)
    if policy_kwargs is not None:
        entry["policy_kwargs"] = policy_kwargs
    with tempfile.TemporaryDirectory() as folder:
        conf = Path(folder) / "config.yml"
        conf.write_text(yaml.safe_dump({env_id: entry}))
        command = [
            *(sys.executable, "-m", "rl_zoo3.train", "--algo", algo, "--env", env_id, "--conf-file", str(conf)),
            *("--gym-packages", "gymnasium_robotics", "sb3_plan", "-n", str(steps), "--eval-freq", "-1"),
            *("--seed", "0", "-f", folder, "--log-interval", "1"),
        ]
        env = {**os.environ, "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}
        run = subprocess.run(command, cwd=ROOT, capture_output=True, text=True, env=env)
    if run.returncode != 0:
        raise RuntimeError(f"rl_zoo3.train failed for {env_id} (planned={planned}):\n{run.stderr[-2000:]}")
    fps = re.findall(r"\|\s+fps\s+\|\s+(\d+)", run.stdout)
    if not fps:
        raise RuntimeError(f"no fps in the training log of {env_id} (planned={planned}); raise --steps")
    return float(fps[-1])


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--env", default="sb3_plan/FetchStack2-v0")
    parser.add_argument("--algo", default="ddpg")
    parser.add_argument("--steps", type=int, default=6000)
    parser.add_argument("--out", default=None, help="write the rows as JSON here")
    args = parser.parse_args()
    rows = []
    for variant, planned in (("planned", True), ("plain", False)):
        mlp_kwargs = zoo.hyperparams(args.algo, planned)[args.env]["policy_kwargs"]
        policies = {
            "mlp": None,
            "entities": zoo.object_centric(mlp_kwargs, task=args.env),
            "relational": zoo.object_centric(mlp_kwargs, extractor_kwargs=zoo.RELATIONAL, task=args.env),
        }
        for policy, kwargs in policies.items():
            steps_per_s = measure(args.env, args.algo, planned, args.steps, kwargs)
            rows.append({"env": args.env, "variant": variant, "policy": policy, "steps_per_s": steps_per_s})
            print(f"{args.env:28s} {variant:8s} {policy:9s} {steps_per_s:6.0f} env steps/s", flush=True)
    if args.out:
        Path(args.out).write_text(json.dumps({"steps": args.steps, "rows": rows}, indent=2))


if __name__ == "__main__":
    main()
