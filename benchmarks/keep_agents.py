"""Copy trials' furthest saves (model and VecNormalize statistics, no replay buffer) into folders
laid out as trials, small enough to commit, so that a later checkout can start from them:

    python benchmarks/keep_agents.py --trial 'runs/grid/sb3_plan_FetchStack1-v0/ddpg-entities/kappa0/seed{seed}' \\
        --seeds 0 1 2 --out 'docs/results/agents/FetchStack1-v0_relational/seed{seed}'
    python benchmarks/run_grid.py ... --init-from 'docs/results/agents/FetchStack1-v0_relational/seed{seed}'

Each kept folder holds config.yml (the segment's rl-zoo3 file), checkpoints/ with the save at its
absolute step, init_from.json (so a trial started from it counts every earlier stage's steps) and
kept_from.json (the trial and step it came from). A trial's replay buffer (0.5-1 GB) is not kept:
a trial started from a kept agent begins with an empty one, as every ``--init-from`` does.
``--step STEP`` keeps the save at that step of the trial instead of its furthest.
"""

from __future__ import annotations

import argparse
import json
import shutil
import sys
from pathlib import Path

from trial_logs import env_steps_at, latest_checkpoint, lay_out_save, saves, segments


def keep(trial: Path, dest: Path, step: int | None = None) -> int:
    """Copy ``trial``'s save at ``step`` (None: its furthest) into ``dest`` as a trial folder; the
    save's absolute step."""
    if step is None:
        save = latest_checkpoint(trial, replay_buffer=False)
    else:
        found = [c for c in saves(trial) if c.step == step and c.model.exists() and c.vecnormalize is not None]
        save = found[-1] if found else None
    if save is None:
        at = "" if step is None else f" at step {step} (its saves: {[c.step for c in saves(trial)]})"
        raise FileNotFoundError(f"{trial} has no save (model and VecNormalize statistics){at} to keep")
    config = next(folder / "config.yml" for start, folder in reversed(segments(trial)) if start < save.step)
    lay_out_save(save, dest, replay_buffer=False)
    shutil.copy(config, dest / "config.yml")
    origin = trial / "init_from.json"
    if origin.exists():
        shutil.copy(origin, dest / "init_from.json")
    record = {"trial": str(trial), "step": save.step, "env_steps": env_steps_at(trial, save.step)}
    (dest / "kept_from.json").write_text(json.dumps(record, indent=2))
    return save.step


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--trial", required=True, help="a trial folder, {seed} for the seed")
    parser.add_argument("--seeds", type=int, nargs="+", default=[0])
    parser.add_argument("--out", required=True, help="the kept folder, {seed} for the seed")
    parser.add_argument("--step", type=int, default=None, help="the trial's step to keep (default: its furthest)")
    args = parser.parse_args(argv)
    for seed in args.seeds:
        trial, dest = Path(args.trial.format(seed=seed)), Path(args.out.format(seed=seed))
        if not trial.is_dir():
            parser.error(f"no trial folder {trial}")
        try:
            step = keep(trial, dest, args.step)
        except FileNotFoundError as error:
            sys.exit(str(error))
        size = sum(path.stat().st_size for path in dest.rglob("*") if path.is_file())
        print(f"{trial} -> {dest}: its save at {step}, {size / 1e6:.1f} MB")


if __name__ == "__main__":
    main()
