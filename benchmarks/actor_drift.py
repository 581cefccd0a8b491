"""How far an actor's weights move: between a save's actor and its target actor, and between saves.

    python benchmarks/actor_drift.py --trial runs/grid/<task>/<variant>/kappa0/seed0 --checkpoints 40000 80000 120000

For each save, the relative distance |a - b| / |b| (all the actor's weights as one vector) between the
saved actor and DDPG's or TD3's target actor (in a run with ``AveragedActorCallback`` the saved actor is
the average and the target actor follows the live one), and between this save's actor and the previous
listed save's. Reads the saves' ``policy.pth`` only.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import torch
from stable_baselines3.common.save_util import load_from_zip_file
from trace_episode import checkpoint_files


def actor_weights(trial: Path, checkpoint: str, prefix: str = "actor.") -> torch.Tensor:
    """The weights of a save's network whose parameter names start with ``prefix``, as one vector."""
    model_path, _ = checkpoint_files(trial, checkpoint)
    _, params, _ = load_from_zip_file(model_path, load_data=False, device="cpu")
    state = params["policy"]
    weights = [value.flatten().float() for name, value in sorted(state.items()) if name.startswith(prefix)]
    if not weights:
        raise SystemExit(f"{model_path} has no {prefix}* weights (a learner with a target actor: DDPG, TD3)")
    return torch.cat(weights)


def relative_distance(a: torch.Tensor, b: torch.Tensor) -> float:
    return float((a - b).norm() / b.norm())


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trial", type=Path, required=True, help="a run_grid.py trial folder")
    parser.add_argument("--checkpoints", nargs="+", required=True, help="env steps of its saves")
    args = parser.parse_args()
    print("| save | saved actor to target actor | saved actor to the previous save's |")
    print("| --- | --- | --- |")
    previous = None
    for checkpoint in args.checkpoints:
        actor = actor_weights(args.trial, checkpoint)
        target = relative_distance(actor, actor_weights(args.trial, checkpoint, "actor_target."))
        moved = "-" if previous is None else f"{relative_distance(actor, previous):.3f}"
        print(f"| {checkpoint} | {target:.3f} | {moved} |")
        previous = actor


if __name__ == "__main__":
    main()
