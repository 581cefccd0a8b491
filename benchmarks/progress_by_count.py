"""Plan steps done per training episode of a mixture trial, by object count, per window of env steps.

    python benchmarks/progress_by_count.py runs/grid/sb3_plan_FetchStackMix2-v0/ddpg-entities+TAG/kappa0/seed*

Reads each trial's subgoals.csv (one row per episode, all segments) and tells an episode's object
count from its length (``--steps-per-object`` env steps per object: 50 in FetchStack). Prints, per
window, the mean plan progress and the training success of the episodes of each count, and the
mean success of the trial's evaluations in the window (``eval``, rl-zoo3's evaluations.npz).
"""

from __future__ import annotations

import argparse
import collections
from pathlib import Path

from trial_logs import merged_evaluations, merged_subgoals


def by_count(rows: list[dict], window: int, steps_per_object: int) -> dict[int, dict[int, tuple[float, float, int]]]:
    """{window start: {count: (mean plan progress, mean success, episodes)}}."""
    cells: dict = collections.defaultdict(lambda: collections.defaultdict(list))
    previous = 0
    for row in rows:
        step = int(float(row["timesteps"]))
        count, previous = (step - previous) // steps_per_object, step
        cells[step // window * window][count].append((float(row["plan_progress"]), float(row["success"])))
    return {
        start: {
            n: (sum(p for p, _ in v) / len(v), sum(s for _, s in v) / len(v), len(v)) for n, v in sorted(counts.items())
        }
        for start, counts in sorted(cells.items())
    }


def evaluations_by_window(trial: Path, window: int) -> dict[int, float]:
    """{window start: mean evaluation success} of the evaluations at steps in (start, start + window]."""
    found = merged_evaluations(trial)
    if found is None:
        return {}
    cells = collections.defaultdict(list)
    for step, successes in zip(found["timesteps"], found["successes"]):
        cells[(int(step) - 1) // window * window].append(float(successes.mean()))
    return {start: sum(v) / len(v) for start, v in sorted(cells.items())}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("trials", type=Path, nargs="+", help="run_grid.py trial folders")
    parser.add_argument("--window", type=int, default=10000, help="env steps per window")
    parser.add_argument("--steps-per-object", type=int, default=50, help="episode length per object")
    args = parser.parse_args()
    for trial in args.trials:
        rows = merged_subgoals(trial)
        if not rows:
            print(f"{trial}: no subgoals.csv")
            continue
        table = by_count(rows, args.window, args.steps_per_object)
        evaluated = evaluations_by_window(trial, args.window)
        cells = (
            f"{start // 1000}k: "
            + " ".join(f"{n} obj {p:.2f} ({s:.0%}, {e} ep)" for n, (p, s, e) in counts.items())
            + (f" eval {evaluated[start]:.0%}" if start in evaluated else "")
            for start, counts in table.items()
        )
        print(f"{trial}\n  " + "\n  ".join(cells))


if __name__ == "__main__":
    main()
