"""Does an object-centric agent grasp the block it is to move and carry it to its subgoal, and does
another block change that? The actor's commands where the gripper is at the block the plan moves
next, on a mixture trial's own env.

    python benchmarks/grasp_probe.py --trial runs/grid/sb3_plan_FetchStackMix2-v0/<variant>/kappa0/seed0 \\
        --checkpoint 225000 --episodes 20 [--env-kwargs "counts=[1]" "count_env_kwargs={1: {air_target_prob: 1}}"]

Each episode runs the agent's deterministic policy. At each step where the subgoal's action moves a
block ``oX`` (``move_oX_...``) and ``(gripper_at oX)`` holds, it asks the actor twice: for the
observation as it is, and with every other block masked out of ``object_mask`` (the features of a
one-block episode with the same gripper, block and subgoal). Fetch's fourth action opens (> 0) or
closes (< 0) the fingers. Prints, per kind of action (``on`` another block, ``to_target``) and by the
height of the block's subgoal above the table: the steps, the mean finger command and the share
that close, each way. A second table takes the steps where the block is lifted (carried): the
cosine between the gripper's commanded motion and the direction from the block to its subgoal,
each way, by the block's distance to its subgoal.
"""

from __future__ import annotations

import argparse
import re
from collections import defaultdict
from pathlib import Path

import numpy as np
from run_grid import parse_key_values
from trace_episode import active_planner, load_trial_agent

import sb3_plan  # noqa: F401  (registers the sb3_plan/ envs)
from sb3_plan.entities import OBJECT_MASK

TABLE_Z = 0.42  # a block's centre resting on the Fetch table
MOVE = re.compile(r"move_o(\d+)_(on|to)_")
HEIGHTS = (0.0, 0.03, 0.08, 0.2, 1.0)  # bins of the subgoal's height above the table (m)
DISTANCES = (0.0, 0.025, 0.05, 0.1, 0.2, 1.0)  # bins of a carried block's distance to its subgoal (m)
LIFTED = 0.015  # a block this far above the table, within HELD of the gripper, is carried (m)
HELD = 0.03


def value_bin(value: float, edges: tuple[float, ...]) -> str:
    for low, high in zip(edges, edges[1:]):
        if value < high:
            return f"{low:.3g}-{high:.3g}"
    return f">={edges[-1]:.3g}"


def cosine(motion: np.ndarray, direction: np.ndarray) -> float:
    return float(motion @ direction / (np.linalg.norm(motion) * np.linalg.norm(direction) + 1e-9))


def probe(model, venv, episodes: int) -> tuple[dict, dict]:
    """Per (kind of action, height bin): (finger command as observed, with the others masked) at each
    step at the block; per (kind, distance bin): the two cosines at each carrying step."""
    fingers: dict[tuple[str, str], list[tuple[float, float]]] = defaultdict(list)
    heading: dict[tuple[str, str], list[tuple[float, float]]] = defaultdict(list)
    for episode in range(episodes):
        venv.seed(episode)
        obs, done = venv.reset(), [False]
        while not done[0]:
            action, _ = model.predict(obs, deterministic=True)
            planner = active_planner(venv)
            moved = MOVE.match(planner.next_action or "")
            if moved and f"(gripper_at o{moved[1]})" in planner.abstract_state:
                block = int(moved[1]) - 1
                alone = {key: value.copy() for key, value in obs.items()}
                real = alone[OBJECT_MASK][0] > 0
                alone[OBJECT_MASK][0] = 0.0
                alone[OBJECT_MASK][0, block] = 1.0
                alone_action, _ = model.predict(alone, deterministic=True)
                raw = venv.get_original_obs()
                gripper, at = raw["achieved_goal"][0, :3], raw["achieved_goal"][0, 3 * (1 + block) : 3 * (2 + block)]
                target = raw["desired_goal"][0, 3 * (1 + block) : 3 * (2 + block)]
                kind = "on another block" if moved[2] == "on" else "to its target"
                kind = f"{kind}, {int(real.sum()) - 1} other block(s)"
                pair = (float(action[0, 3]), float(alone_action[0, 3]))
                fingers[(kind, value_bin(target[2] - TABLE_Z, HEIGHTS))].append(pair)
                if at[2] - TABLE_Z > LIFTED and np.linalg.norm(gripper - at) < HELD:
                    direction = target - at
                    pair = (cosine(action[0, :3], direction), cosine(alone_action[0, :3], direction))
                    heading[(kind, value_bin(float(np.linalg.norm(direction)), DISTANCES))].append(pair)
            obs, _, done, _ = venv.step(action)
    return fingers, heading


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trial", type=Path, required=True, help="a run_grid.py trial of an ObjectCountMixture task")
    parser.add_argument("--checkpoint", default="final")
    parser.add_argument("--episodes", type=int, default=20)
    parser.add_argument("--algo", default="ddpg")
    parser.add_argument("--env-kwargs", nargs="*", default=[], metavar="KEY=VALUE", help="over the trial's eval env's")
    args = parser.parse_args()

    overrides = parse_key_values(args.env_kwargs, "--env-kwargs")
    task, env_kwargs, model, venv = load_trial_agent(args.trial, args.checkpoint, args.algo, overrides)
    if OBJECT_MASK not in venv.observation_space.spaces:
        raise SystemExit(f"{task} has no {OBJECT_MASK!r} observation: the probe masks blocks through it")
    fingers, heading = probe(model, venv, args.episodes)
    print(f"{args.trial} at {args.checkpoint}, {args.episodes} episodes of {task} {env_kwargs}")
    print(
        "| the plan moves the block | its subgoal's height above the table (m) | steps at the block | finger "
        "command, as observed | share closing | others masked: finger command | share closing |"
    )
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for (kind, heights), values in sorted(fingers.items()):
        seen, alone = np.array(values).T
        print(
            f"| {kind} | {heights} | {len(values)} | {seen.mean():+.2f} | {np.mean(seen < 0):.0%} "
            f"| {alone.mean():+.2f} | {np.mean(alone < 0):.0%} |"
        )
    print()
    print(
        "| the plan moves the block | carried, its distance to its subgoal (m) | steps "
        "| cosine of the motion to the subgoal's direction, as observed | others masked |"
    )
    print("| --- | --- | --- | --- | --- |")
    for (kind, distances), values in sorted(heading.items()):
        seen, alone = np.array(values).T
        print(f"| {kind} | {distances} | {len(values)} | {seen.mean():+.2f} | {alone.mean():+.2f} |")


if __name__ == "__main__":
    main()
