"""Where PlanStepCurriculum's frontier moved: the env step at which each trial's frontier reached each
number of plan steps left, read from SB3's log tables in every segment's ``train.log``.

    python benchmarks/curriculum_frontier.py runs/grid/<task>/<variant>/kappa0/seed0 [...]

A segment's ``total_timesteps`` counts from its own start (a fork's or a resume's first step), so the
step printed is that start plus the first logged ``total_timesteps`` at the new frontier: the frontier
moved at most one log interval before it.
"""

from __future__ import annotations

import argparse
import re
from pathlib import Path

from trial_logs import segments

ROW = re.compile(r"\|\s+(steps_left|total_timesteps)\s+\|\s+(\d+)")


def frontier_moves(trial: Path) -> list[tuple[int, int]]:
    """(steps left, env step) each time a segment's frontier changed, over the trial's segments."""
    moves = []
    for start, folder in segments(trial):
        log = folder / "train.log"
        if not log.exists():
            continue
        steps_left = last = None
        for name, value in ROW.findall(log.read_text()):
            if name == "steps_left":
                steps_left = int(value)
            elif steps_left is not None and steps_left != last:
                moves.append((steps_left, start + int(value)))
                last = steps_left
    return moves


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("trials", nargs="+", type=Path, help="trial folders (runs/grid/<task>/<variant>/kappa0/seedN)")
    for trial in parser.parse_args().trials:
        moves = frontier_moves(trial)
        if not moves:
            print(f"{trial}: no curriculum/steps_left in its train.log")
            continue
        print(f"{trial}: " + ", ".join(f"{left} at {step // 1000}k" for left, step in moves))


if __name__ == "__main__":
    main()
