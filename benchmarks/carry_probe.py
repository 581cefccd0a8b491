"""How does a trial's agent carry one block onto another? Its path at each checkpoint.

    python benchmarks/carry_probe.py --trial runs/grid/sb3_plan_FetchStackMix2-v0/<variant>/kappa0/seed0 \\
        --checkpoints 500000 600000 final --episodes 40

Runs the agent (deterministic) on its evaluation env and follows every carry: the steps under one
``move_oA_on_oB`` subgoal (and the ``move_oA_over_oB`` before it, with the blocks domain's hover).
For each it records the carried block's height over the base block's top where the two first
overlap in x and y (their centres within a block's width: a negative clearance means oA meets oB
from the side), the highest oA rose over oB's top before that, and how far oB moved during the
carry (more than the 2.5 cm threshold: pushed off its place). Prints one row per checkpoint:
carries, the share that meet the base from the side, the share that push it, the medians of both
heights and the share of carries that end with ``(on oA oB)`` holding.
"""

from __future__ import annotations

import argparse
import re
from pathlib import Path

import numpy as np
from trace_episode import active_planner, load_trial_agent
from trial_logs import env_steps_at, saves

import sb3_plan  # noqa: F401  (registers the sb3_plan/ envs)
from sb3_plan.domains.blocks import BLOCK_SIZE, THRESHOLD

CARRY = re.compile(r"move_(o\d+)_(?:on|over)_(o\d+)$")  # with hover, one carry is two steps


def carry_record(path: list[tuple[np.ndarray, np.ndarray]], placed: bool) -> dict:
    """One carry from its (carried block, base block) positions at each of its steps."""
    carried, base = (np.array(p) for p in zip(*path))
    over = (carried[:, 2] - base[:, 2]) - BLOCK_SIZE  # the carried block's bottom over the base's top
    overlap = np.flatnonzero(np.linalg.norm(carried[:, :2] - base[:, :2], axis=1) < BLOCK_SIZE)
    first = overlap[0] if len(overlap) else None
    return {
        "clearance": None if first is None else float(over[first]),
        "highest": float(over[: len(over) if first is None else first + 1].max()),
        "pushed": float(np.linalg.norm(base[-1] - base[0])) > THRESHOLD,
        "placed": placed,
    }


def carries(model, venv, episodes: int) -> list[dict]:
    """Every carry of ``episodes`` evaluation episodes (seeds 0 ..), as :func:`carry_record`\\ s."""
    found = []
    for episode in range(episodes):
        venv.seed(episode)
        obs, done, path, current = venv.reset(), [False], [], None
        while not done[0]:
            planner = active_planner(venv)
            named = CARRY.match(planner.next_action or "")
            if current and named and named.groups() != current:  # one carry gave way to another
                found.append(carry_record(path, False))
            if named:
                achieved = venv.get_original_obs()["achieved_goal"][0]
                layout = planner.layout
                path = path if current == named.groups() else []
                path.append(tuple(achieved[layout.index(name)] for name in named.groups()))
            elif current:
                found.append(carry_record(path, f"(on {current[0]} {current[1]})" in planner.abstract_state))
            current = named.groups() if named else None
            action, _ = model.predict(obs, deterministic=True)
            obs, _, done, _ = venv.step(action)
        if current:
            found.append(carry_record(path, False))
    return found


def summary(rows: list[dict]) -> str:
    met = [r["clearance"] for r in rows if r["clearance"] is not None]
    side = np.mean([c < 0 for c in met]) if met else float("nan")
    return (
        f"{len(rows)} | {side:.0%} | {np.mean([r['pushed'] for r in rows]):.0%} | "
        f"{np.median(met) * 100 if met else float('nan'):.1f} | {np.median([r['highest'] for r in rows]) * 100:.1f} | "
        f"{np.mean([r['placed'] for r in rows]):.0%}"
    )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trial", type=Path, required=True, help="a run_grid.py trial")
    parser.add_argument("--checkpoints", nargs="+", default=["final"], help="env steps of checkpoints, or 'final'")
    parser.add_argument("--episodes", type=int, default=40)
    parser.add_argument("--algo", default="ddpg")
    args = parser.parse_args()
    print(f"{args.trial}, {args.episodes} evaluation episodes per checkpoint")
    print(
        "| checkpoint (env steps in all) | carries | meet the base from the side | push the base off "
        "| clearance where they meet (cm, median) | highest before (cm, median) | end placed |"
    )
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for checkpoint in args.checkpoints:
        _, _, model, venv = load_trial_agent(args.trial, checkpoint, args.algo)
        steps = (
            [c.step for c in saves(args.trial) if c.model.exists()][-1] if checkpoint == "final" else int(checkpoint)
        )
        rows = carries(model, venv, args.episodes)
        print(f"| {checkpoint} ({env_steps_at(args.trial, steps) // 1000}k) | {summary(rows)} |")


if __name__ == "__main__":
    main()
