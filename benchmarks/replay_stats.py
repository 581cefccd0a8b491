"""What a saved HER replay buffer holds over training: the share of steps spent at the episode's
last (sub)goal, and the mean and spread of each observation entry over the first N steps (what
VecNormalize's running statistics had seen by then).

    python benchmarks/replay_stats.py \\
        runs/grid/sb3_plan_PointFourRooms-v0/ddpg-planned+g98/kappa0/seed2/from100000/logs/ddpg/*/replay_buffer.pkl

A step is "at the last goal" when its desired goal is the one its episode ends with and its next
achieved goal lies within ``--threshold`` of it (the point's success distance by default): for a
planned agent, sitting at the final goal after the plan is done.
"""

from __future__ import annotations

import argparse
import pickle

import numpy as np


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("buffer", help="a replay_buffer.pkl of SB3's HerReplayBuffer (rl-zoo3 --save-replay-buffer)")
    parser.add_argument("--threshold", type=float, default=0.45)
    parser.add_argument("--block", type=int, default=10000, help="steps per row of the at-goal share")
    parser.add_argument("--at", type=int, nargs="+", default=[20000, 40000, 60000, 100000, 150000, 200000])
    args = parser.parse_args()
    with open(args.buffer, "rb") as f:
        buffer = pickle.load(f)
    n = buffer.buffer_size if buffer.full else buffer.pos
    desired = buffer.observations["desired_goal"][:n, 0]
    achieved = buffer.next_observations["achieved_goal"][:n, 0]
    ends = (buffer.ep_start[:n, 0] + buffer.ep_length[:n, 0] - 1) % buffer.buffer_size  # a circular buffer, as SB3's
    last = buffer.observations["desired_goal"][ends, 0]
    same_goal = np.abs(desired - last).max(axis=-1) < 1e-9
    at_goal = same_goal & (np.linalg.norm(achieved - last, axis=-1) <= args.threshold)
    shares = " ".join(f"{at_goal[i : i + args.block].mean():.2f}" for i in range(0, n, args.block))
    print(f"{n} steps; share at the episode's last goal per {args.block // 1000}k steps: {shares}")
    for key in ("observation", "desired_goal"):
        values = buffer.observations[key][:n, 0]
        for t in (t for t in args.at if t <= n):
            mean, std = values[:t].mean(0).round(2), values[:t].std(0).round(2)
            print(f"{key} over the first {t // 1000}k: mean {mean} std {std}")


if __name__ == "__main__":
    main()
