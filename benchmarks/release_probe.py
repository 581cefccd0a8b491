"""Does a two-block tower stand once the agent lets go? What the agent does at its first release.

    python benchmarks/release_probe.py --trial runs/grid/sb3_plan_FetchStackMix2-v0/<variant>/kappa0/seed0 \\
        --checkpoint 175000 --episodes 20

Runs a trial's agent (deterministic) on its evaluation env, two blocks. The first time in an
episode that the subgoal switches to ``move_gripper_to_target`` (the tower is built), it records
four things: the top block's xy offset from the block under it, its height above that block, and
whether the fingers open (command > 0) within the next two steps. It also records whether the
top block is more than 2.5 cm lower six steps later, that is, whether it fell. Prints one row per
release and the counts.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
from trace_episode import active_planner, load_trial_agent

import sb3_plan  # noqa: F401  (registers the sb3_plan/ envs)

FINAL_STEP = "move_gripper_to_target"
FELL = 0.025  # the top block this much lower after WATCH steps has fallen
WATCH = 6


def releases(model, venv, episodes: int) -> list[dict]:
    """One record per episode that built the tower: offset, height, fingers, speed, fell."""
    found = []
    for episode in range(episodes):
        venv.seed(episode)
        obs, done, record, actions, tops = venv.reset(), [False], None, [], []
        while not done[0]:
            action, _ = model.predict(obs, deterministic=True)
            if record is not None:
                actions.append(action[0])
            obs, _, done, _ = venv.step(action)
            blocks = venv.get_original_obs()["achieved_goal"][0, 3:9].reshape(2, 3)
            if record is None and active_planner(venv).next_action == FINAL_STEP:
                top, below = (0, 1) if blocks[0, 2] > blocks[1, 2] else (1, 0)
                offset = float(np.linalg.norm(blocks[top, :2] - blocks[below, :2]))
                record = {"offset": offset, "height": float(blocks[top, 2] - blocks[below, 2]), "top": top}
            if record is not None:
                tops.append(blocks[record["top"], 2])
                if len(tops) > WATCH:
                    break
        if record is None or len(actions) < 3:
            continue
        record["opens"] = bool(any(a[3] > 0 for a in actions[:2]))
        record["speed"] = float(np.mean([np.linalg.norm(a[:3]) for a in actions[:3]]))
        record["fell"] = bool(tops[-1] < tops[0] - FELL)
        found.append(record)
    return found


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trial", type=Path, required=True, help="a run_grid.py trial of a two-block task")
    parser.add_argument("--checkpoint", default="final")
    parser.add_argument("--episodes", type=int, default=20)
    parser.add_argument("--algo", default="ddpg")
    args = parser.parse_args()

    task, env_kwargs, model, venv = load_trial_agent(args.trial, args.checkpoint, args.algo)
    found = releases(model, venv, args.episodes)
    print(f"{args.trial} at {args.checkpoint}, {args.episodes} episodes of {task} {env_kwargs}")
    print("| tower | top block's xy offset (m) | its height above the lower (m) | fingers open within 2 steps "
          "| mean abs(action xyz), next 3 steps |")  # fmt: skip
    print("| --- | --- | --- | --- | --- |")
    for r in sorted(found, key=lambda r: (r["fell"], r["offset"])):
        tower = "fell" if r["fell"] else "stood"
        print(f"| {tower} | {r['offset']:.3f} | {r['height']:.3f} | {r['opens']} | {r['speed']:.2f} |")
    fell = sum(r["fell"] for r in found)
    opened = sum(r["opens"] for r in found)
    print(f"\n{len(found)} towers built; {fell} fell within {WATCH} steps of the release; fingers opened in {opened}")


if __name__ == "__main__":
    main()
