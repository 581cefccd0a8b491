"""What a trained agent does at its first subgoal and at goals next to its gripper.

    python benchmarks/goal_probe.py --trial runs/grid/sb3_plan_FetchToolUse-v0/VARIANT/kappa0/seed0 \\
        --checkpoint 60000 --episodes 3

At the first state of each episode of the trial's evaluation task (as ``trace_episode.py`` builds
it), prints the actor's action and the critic's value for the planner's subgoal and for that
state's achieved goal with its first slot (the gripper on the Fetch tasks) moved 10 cm along each axis: the
goals HER relabels with. An agent that has learnt to reach tells those goals apart (its action
heads for each), and values its subgoal above the clamp's floor where the subgoal is reachable.
"""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np
from critic_probe import q_values
from trace_episode import load_trial_agent

OFFSETS = {"+x": (0.1, 0, 0), "-x": (-0.1, 0, 0), "+y": (0, 0.1, 0), "-y": (0, -0.1, 0), "-z": (0, 0, -0.1)}


def probe(model, venv, obs: dict) -> list[tuple[str, np.ndarray, float]]:
    """(goal name, action, Q) for the subgoal, the achieved goal and the achieved goal moved by each offset."""
    achieved = obs["achieved_goal"][0]
    goals = {"subgoal": obs["desired_goal"][0], "achieved": achieved}
    goals.update({name: np.concatenate([achieved[:3] + offset, achieved[3:]]) for name, offset in OFFSETS.items()})
    rows = []
    for name, goal in goals.items():
        normalised = venv.normalize_obs({**obs, "desired_goal": goal[None].copy()})
        action, _ = model.predict(normalised, deterministic=True)
        rows.append((name, action[0], float(q_values(model, normalised, action.astype(np.float32))[0])))
    return rows


def rounded(values: np.ndarray, digits: int) -> list[float]:
    return [round(float(v), digits) for v in values]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--trial", type=Path, required=True)
    parser.add_argument("--checkpoint", default="final")
    parser.add_argument("--episodes", type=int, default=3)
    parser.add_argument("--algo", default="ddpg")
    args = parser.parse_args()
    task, _, model, venv = load_trial_agent(args.trial, args.checkpoint, args.algo)
    print(f"{task}, {args.trial}, save {args.checkpoint}")
    venv.seed(0)
    for episode in range(args.episodes):
        venv.reset()
        obs = venv.get_original_obs()  # reset returns the normalised observation
        print(f"episode {episode}: gripper {rounded(obs['achieved_goal'][0][:3], 3)}, subgoal's gripper "
              f"{rounded(obs['desired_goal'][0][:3], 3)}")  # fmt: skip
        for name, action, value in probe(model, venv, obs):
            print(f"  {name:>8}: action {rounded(action, 2)}, Q {value:.1f}")


if __name__ == "__main__":
    main()
