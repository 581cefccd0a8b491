"""Which goal values VecNormalize clips once HER relabels them, per task, without and with shared goal statistics.

    python benchmarks/goal_statistics.py --episodes 10 > docs/results/goal_statistics/random_actions.md

Rolls random actions through each task's planned zoo entry (its wrappers, its training env's
arguments) and takes the mean and standard deviation of every achieved and desired goal value,
as VecNormalize would. HER relabels a desired goal with an achieved one: the table gives, per goal
value, the share of the achieved values that fall ``clip_obs`` (10) standard deviations or more from
the desired goals' mean, where VecNormalize clips them, with the desired goals' own statistics and
with the statistics shared by both keys (:mod:`sb3_plan.goal_normalization`). A subgoal slot that
barely varies (a height at the table) clips nearly every relabelled goal of that value.
``--saved FILE...`` prints the same for the statistics a training saved (VecNormalize pickles)
instead: which values a trained agent's normaliser clips.
"""

from __future__ import annotations

import argparse
import pickle

import gymnasium as gym
import gymnasium_robotics
import numpy as np
from rl_zoo3.utils import get_wrapper_class

import sb3_plan  # noqa: F401  (registers the sb3_plan/ envs)
from sb3_plan import zoo

gym.register_envs(gymnasium_robotics)

TASKS = [
    "FetchPickAndPlace-v4",
    "sb3_plan/FetchStack1-v0",
    "sb3_plan/FetchStack2-v0",
    "sb3_plan/FetchToolUse-v0",
    "sb3_plan/PointFourRooms-v0",
    "sb3_plan/AntFourRooms-v0",
]
CLIP, EPSILON = 10.0, 1e-8  # VecNormalize's clip_obs and epsilon


def goal_values(task: str, episodes: int, seed: int) -> tuple[np.ndarray, np.ndarray, list[str]]:
    """Achieved and desired goals of every step of ``episodes`` random episodes, and each value's name."""
    entry = zoo.hyperparams("ddpg", planned=True)[task]
    env = get_wrapper_class(entry)(gym.make(task, **entry.get("env_kwargs", {})))
    layout = env.get_wrapper_attr("layout")  # the planner wrapper's slots
    names = [f"{slot.name}.{axis}" for slot in layout.slots for axis in "xyz"[: slot.dim]]
    env.action_space.seed(seed)
    achieved, desired = [], []
    for episode in range(episodes):
        env.reset(seed=seed + episode)
        done = False
        while not done:
            obs, _, terminated, truncated, _ = env.step(env.action_space.sample())
            achieved.append(obs["achieved_goal"])
            desired.append(obs["desired_goal"])
            done = terminated or truncated
    return np.array(achieved), np.array(desired), names


def clipped_share(values: np.ndarray, mean: np.ndarray, var: np.ndarray) -> np.ndarray:
    """Per value, the share of ``values`` that VecNormalize with these statistics clips."""
    return (np.abs((values - mean) / np.sqrt(var + EPSILON)) >= CLIP).mean(axis=0)


def print_saved(paths: list[str]) -> None:
    """Per saved VecNormalize, the standard deviations of its goal values and, over all values, the
    share of the two points one achieved standard deviation either side of the achieved mean that
    it clips when they come as desired goals."""
    print("| saved statistics | achieved std | desired std | shared | clipped at achieved mean +- 1 std |")
    print("| --- | --- | --- | --- | --- |")
    for path in paths:
        with open(path, "rb") as file:
            rms = pickle.load(file).obs_rms
        achieved, desired = rms["achieved_goal"], rms["desired_goal"]
        near = np.stack([achieved.mean - np.sqrt(achieved.var), achieved.mean + np.sqrt(achieved.var)])
        clipped = clipped_share(near, desired.mean, desired.var)
        print(
            f"| {path} | {np.round(np.sqrt(achieved.var), 3).tolist()} | {np.round(np.sqrt(desired.var), 3).tolist()} "
            f"| {'yes' if achieved is desired else 'no'} | {100 * clipped.mean():.0f} % of values |"
        )


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--tasks", nargs="+", default=TASKS)
    parser.add_argument("--episodes", type=int, default=10)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--saved", nargs="+", metavar="FILE", help="VecNormalize pickles to read instead")
    args = parser.parse_args()
    if args.saved:
        print_saved(args.saved)
        return
    print(f"Random actions, {args.episodes} episodes per task, seed {args.seed}. Share of relabelled goal values")
    print("that VecNormalize clips, with the desired goals' statistics / with statistics shared by both goal keys;")
    print("std of the achieved / desired values (m). Values clipped in neither are left out.\n")
    print("| task | goal value | achieved std | desired std | clipped, own statistics | clipped, shared |")
    print("| --- | --- | --- | --- | --- | --- |")
    for task in args.tasks:
        achieved, desired, names = goal_values(task, args.episodes, args.seed)
        own = clipped_share(achieved, desired.mean(axis=0), desired.var(axis=0))
        both = np.concatenate([achieved, desired])
        shared = clipped_share(achieved, both.mean(axis=0), both.var(axis=0))
        shown = [i for i in range(len(names)) if own[i] > 0 or shared[i] > 0]
        for i in shown:
            print(
                f"| {task} | {names[i]} | {achieved[:, i].std():.3f} | {desired[:, i].std():.4f} "
                f"| {100 * own[i]:.0f} % | {100 * shared[i]:.0f} % |"
            )
        if not shown:
            print(f"| {task} | (none) | | | 0 % | 0 % |")


if __name__ == "__main__":
    main()
