#!/usr/bin/env bash
# The learning runs behind docs/results.md, in the order they were run on the 2-core machine.
# Each line is resumable: finished trials (done.json) are skipped. Then: python benchmarks/plot_results.py
set -euo pipefail
cd "$(dirname "$0")/.."
PY=.venv/bin/python
G="$PY benchmarks/run_grid.py --out runs/grid"

$G --tasks sb3_plan/PointFourRooms-v0 --variants planned plain --seeds 0 1 2 --steps 60000 --eval-freq 10000 --eval-episodes 10
$G --tasks sb3_plan/FetchStack1-v0 --variants planned plain --seeds 0 --steps 150000 --eval-freq 10000 --eval-episodes 20
$G --tasks sb3_plan/FetchStack2-v0 sb3_plan/FetchStack3-v0 --variants planned --kappas 0 --seeds 0 --steps 100000 --eval-freq 20000 --eval-episodes 10
$G --tasks sb3_plan/FetchStack2-v0 --variants single_subgoal --kappas 0 --seeds 0 --steps 100000 --eval-freq 20000 --eval-episodes 10 &
$G --tasks sb3_plan/FetchStack2-v0 --variants planned --kappas 0.04 --seeds 0 --steps 100000 --eval-freq 20000 --eval-episodes 10 &
wait
# Not run yet (no time left in the session that made docs/results.md): the rest of the noise sweep
# $G --tasks sb3_plan/FetchStack2-v0 --variants planned plain --kappas 0 0.01 0.04 0.06 --seeds 0 1 2 --steps 400000
# Run alongside the above, at low priority:
# nice -n 19 $G --out runs/grid_long --tasks sb3_plan/PointFourRooms-v0 --variants planned plain --seeds 0 --steps 200000 --eval-freq 20000 --eval-episodes 10
