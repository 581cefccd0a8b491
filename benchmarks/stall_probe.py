"""Where do a trial's failed episodes end? The plan step each one stalls in and what its reward lacks.

    python benchmarks/stall_probe.py --trial runs/grid/sb3_plan_FetchStackMix2-v0/<variant>/kappa0/seed0 \\
        --checkpoint 300000 --episodes 20

Runs a trial's agent (deterministic) on its evaluation env. For each episode that does not succeed
it records, at its last step, the plan step (the subgoal's action), how many steps the episode
has spent in it, the plan steps of its last 10 steps (two alternating: a loop between a step and
the one before it), whether every slot is within its threshold of the subgoal, which of the
subgoal's atoms do not hold in the achieved state (the reward requires them), the object mask the
agent saw, how far the blocks moved over the last 10 steps, and how many of the final goal's atoms
held at the episode's best step and at its end, with those it had and lost (a tower built, then
knocked over, loses ``(on o1 o2)``) and the plan step under which the first of them went.
``atoms missing`` lists what the reward requires beyond the slots (``(on o1 o2)`` is read where
o2 is) and, as atoms, slots not reached (an atom whose target is the goal's own slot). Each failure gets one kind:

- ``loop``: more than one plan step in the last 10 steps;
- ``reached, atom missing``: every slot within its threshold, an atom of the subgoal not held;
- ``reached, replanned alike``: every slot and atom held, and the plan step stays (the new plan
  starts with the same step);
- ``not reached``: a slot of the subgoal stays outside its threshold.

Prints one row per failed episode and the counts by plan step and kind.
"""

from __future__ import annotations

import argparse
import re
from collections import Counter
from pathlib import Path

import numpy as np
from run_grid import parse_key_values
from trace_episode import active_planner, load_trial_agent

import sb3_plan  # noqa: F401  (registers the sb3_plan/ envs)

STILL = 10  # steps over which the blocks' movement is measured


def kind(row: dict) -> str:
    """The failure's kind (module docstring)."""
    if len(row["last_steps"]) > 1:
        return "loop"
    if row["slots_reached"]:
        return "reached, atom missing" if row["missing"] else "reached, replanned alike"
    return "not reached"


def goal_atoms_lost(held: list[frozenset[str]]) -> tuple[int, int, list[str], int | None]:
    """From the final goal's atoms held at each step: how many at the first step with the most, how
    many at the end, those of that step the end lacks, and the first step after it that lacks one
    of them (None if none is lost)."""
    first = max(range(len(held)), key=lambda i: len(held[i]))
    lost = held[first] - held[-1]
    when = next((i for i in range(first + 1, len(held)) if lost - held[i]), None)
    return len(held[first]), len(held[-1]), sorted(lost), when


def stalls(model, venv, episodes: int) -> tuple[list[dict], int]:
    """One record per failed episode (see the module docstring), and the number of successes."""
    found, successes = [], 0
    for episode in range(episodes):
        venv.seed(episode)
        obs, done, actions, achieved, held = venv.reset(), [False], [], [], []
        while not done[0]:
            action, _ = model.predict(obs, deterministic=True)
            before = venv.get_original_obs()
            planner = active_planner(venv)  # the step's subgoal is the one the agent acted on
            actions.append(planner.next_action or "final goal")
            held.append(planner.abstract_state & planner.goal_atoms)
            mask = before.get("object_mask")
            achieved.append(before["achieved_goal"][0].copy())
            desired = before["desired_goal"][0].copy()
            obs, _, done, infos = venv.step(action)
        if infos[0]["is_success"]:
            successes += 1
            continue
        last = actions[-1]
        in_step = next((i for i, a in enumerate(reversed(actions)) if a != last), len(actions))
        layout = planner.layout
        state = achieved[-1]
        moved = np.linalg.norm((achieved[-1] - achieved[-STILL]).reshape(-1, 3)[1:], axis=1).max()
        found.append(
            {
                "episode": episode,
                "step": last,
                "steps_in_it": in_step,
                "last_steps": list(dict.fromkeys(actions[-STILL:])),
                "slots_reached": bool(layout.reached(state, desired, None)),
                "missing": planner.domain.abstraction.atoms_missing(state, desired),
                "mask": None if mask is None else mask[0].astype(int).tolist(),
                "blocks_moved": float(moved),
            }
        )
        best, end, lost, when = goal_atoms_lost(held)
        under = None if when is None else actions[when - 1]  # the plan step whose action lost it
        found[-1].update(goal_best=best, goal_end=end, goal_lost=lost, lost_under=under)
        found[-1]["kind"] = kind(found[-1])
    return found, successes


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trial", type=Path, required=True, help="a run_grid.py trial")
    parser.add_argument("--checkpoint", default="final", help="env step of a checkpoint, or 'final'")
    parser.add_argument("--episodes", type=int, default=20)
    parser.add_argument("--algo", default="ddpg")
    parser.add_argument(
        "--env-kwargs", nargs="*", default=[], metavar="KEY=VALUE",
        help="env constructor arguments over the trial's (a mixture's planner arguments too: settle_steps=2)",
    )  # fmt: skip
    args = parser.parse_args()
    try:
        overrides = parse_key_values(args.env_kwargs, "--env-kwargs")
    except ValueError as error:
        parser.error(str(error))
    task, env_kwargs, model, venv = load_trial_agent(args.trial, args.checkpoint, args.algo, overrides)
    found, successes = stalls(model, venv, args.episodes)
    print(f"{args.trial} at {args.checkpoint}, {args.episodes} episodes of {task} {env_kwargs}")
    print(
        "| episode | plan step at the end | steps in it | plan steps, last 10 steps | slots reached | atoms missing "
        "| mask | blocks moved, last 10 steps (m) | goal atoms held, most / at the end (lost) | lost under | kind |"
    )
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for row in found:
        lost = f" ({' '.join(row['goal_lost'])})" if row["goal_lost"] else ""
        print(
            f"| {row['episode']} | {row['step']} | {row['steps_in_it']} | {' / '.join(row['last_steps'])} | "
            f"{row['slots_reached']} | "
            f"{' '.join(row['missing']) or '-'} | {row['mask']} | {row['blocks_moved']:.3f} | "
            f"{row['goal_best']} / {row['goal_end']}{lost} | {row['lost_under'] or '-'} | "
            f"{row['kind']} |"
        )
    by_step = Counter(re.sub(r"o\d+", "oX", row["step"]) for row in found)  # the step, whichever blocks
    by_kind = Counter(row["kind"] for row in found)
    lost_atoms = Counter(atom for row in found for atom in row["goal_lost"])
    lost_under = Counter(re.sub(r"o\d+", "oX", row["lost_under"]) for row in found if row["lost_under"])
    print(
        f"\n{successes} of {args.episodes} succeed; {len(found)} fail, by plan step: {dict(sorted(by_step.items()))}, "
        f"by kind: {dict(sorted(by_kind.items()))}; {sum(bool(row['goal_lost']) for row in found)} lost a goal atom "
        f"they had held: {dict(sorted(lost_atoms.items()))}, lost under: {dict(sorted(lost_under.items()))}"
    )


if __name__ == "__main__":
    main()
