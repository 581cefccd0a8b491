"""The experiment runner end to end on a tiny budget, then the plots from its logs."""

import json
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).parents[1]


def test_grid_runs_resumes_and_plots(tmp_path):
    out, logs, figures = tmp_path / "grid", tmp_path / "logs", tmp_path / "figures"
    figures.mkdir()
    command = [
        sys.executable,
        str(ROOT / "benchmarks" / "run_grid.py"),
        "--tasks",
        "sb3_plan/FetchStack1-v0",
        "--variants",
        "planned",
        "plain",
        "--seeds",
        "0",
        "--steps",
        "1100",
        "--eval-freq",
        "1000",
        "--eval-episodes",
        "2",
        "--out",
        str(out),
    ]
    first = subprocess.run(command, cwd=ROOT, capture_output=True, text=True, timeout=600)
    assert first.returncode == 0, first.stdout[-2000:] + first.stderr[-2000:]
    trial = out / "sb3_plan_FetchStack1-v0" / "ddpg-planned" / "kappa0" / "seed0"
    done = json.loads((trial / "done.json").read_text())
    assert done["steps"] == 1100 and done["returncode"] == 0
    assert list(trial.rglob("evaluations.npz")) and (trial / "subgoals.csv").exists()
    assert "ObservationNoiseWrapper" in (trial / "config.yml").read_text()

    again = subprocess.run(command, cwd=ROOT, capture_output=True, text=True, timeout=600)
    assert again.returncode == 0
    assert json.loads((trial / "done.json").read_text())["wall_s"] == done["wall_s"]  # not rerun

    plot = subprocess.run(
        [
            sys.executable,
            str(ROOT / "benchmarks" / "plot_results.py"),
            "--runs",
            str(out),
            "--logs",
            str(logs),
            "--out",
            str(figures),
        ],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert plot.returncode == 0, plot.stderr[-2000:]
    assert (figures / "success_sb3_plan_FetchStack1-v0.png").exists()
    summary = json.loads((figures / "summary.json").read_text())
    assert {row["variant"] for row in summary} == {"planned", "plain"}
