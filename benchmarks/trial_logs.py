"""A trial's segments on disk: its checkpoints to resume from and its logs merged over resumes.

A trial folder (``run_grid.trial_dir``) holds its first segment at the top: config.yml,
train.log, logs/ (rl-zoo3's folder: evaluations.npz, the final model, replay buffer and
VecNormalize statistics), checkpoints/ (SB3 CheckpointCallback files) and subgoals.csv. A trial
resumed at env step k adds a segment ``from<k>/`` with the same files, whose step counters
restart at 0 (rl-zoo3 continues a run with ``-i`` but resets ``num_timesteps``): absolute
step = k + the segment's own step.
"""

from __future__ import annotations

import csv
import json
import os
import re
import shutil
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import yaml


@dataclass(frozen=True)
class Checkpoint:
    """A saved model with the replay buffer and VecNormalize statistics that go with it."""

    step: int
    model: Path
    replay_buffer: Path
    vecnormalize: Path | None


def segments(trial: Path) -> list[tuple[int, Path]]:
    """(first env step, folder) of each segment, in order."""
    resumed = [(int(p.name[len("from") :]), p) for p in trial.glob("from*") if p.name[len("from") :].isdigit()]
    return [(0, trial), *sorted(resumed)]


def _segment_bounds(trial: Path):
    """(first step, the next segment's first step or inf, folder) of each segment."""
    bounds = segments(trial)
    for i, (start, folder) in enumerate(bounds):
        yield start, bounds[i + 1][0] if i + 1 < len(bounds) else np.inf, folder


def wall_seconds(trial: Path) -> float:
    """Wall time over all segments that trained (a fork's top folder holds only the save it continues);
    an interrupted one ran from writing its config to its log's last line."""
    ran = [f for _, f in segments(trial) if (f / "train.log").exists()]
    return round(sum((f / "train.log").stat().st_mtime - (f / "config.yml").stat().st_mtime for f in ran), 1)


def saves(trial: Path) -> list[Checkpoint]:
    """Every save over all segments (CheckpointCallback's and each finished segment's), by env step;
    a finished trial has deleted the replay buffers its final save supersedes."""
    return sorted((c for start, folder in segments(trial) for c in _checkpoints(start, folder)), key=lambda c: c.step)


def latest_checkpoint(trial: Path, replay_buffer: bool = True) -> Checkpoint | None:
    """The furthest complete checkpoint over all segments: CheckpointCallback's or a finished segment's.
    With ``replay_buffer=False`` a save without its buffer counts (enough to start another trial from)."""
    complete = []
    for start, folder in segments(trial):
        config = folder / "config.yml"
        if config.exists():
            normalized = bool(next(iter(yaml.safe_load(config.read_text()).values())).get("normalize"))
            complete += [
                c
                for c in _checkpoints(start, folder)
                if c.model.exists()
                and (c.replay_buffer.exists() or not replay_buffer)
                and (c.vecnormalize is not None or not normalized)
            ]
    return max(complete, key=lambda c: c.step, default=None)


def _checkpoints(start: int, folder: Path) -> list[Checkpoint]:
    found = []
    for model in (folder / "checkpoints").glob("rl_model_*_steps.zip"):
        n = int(re.fullmatch(r"rl_model_(\d+)_steps\.zip", model.name).group(1))
        stats = model.with_name(f"rl_model_vecnormalize_{n}_steps.pkl")
        found.append(
            Checkpoint(
                start + n,
                model,
                model.with_name(f"rl_model_replay_buffer_{n}_steps.pkl"),
                stats if stats.exists() else None,
            )
        )
    finished = folder / "segment.yml"  # run_grid writes it when a segment's rl-zoo3 run ends well
    if finished.exists():
        steps = yaml.safe_load(finished.read_text())["steps"]
        for run in (folder / "logs").glob("*/*_[0-9]*"):  # rl-zoo3's run folder <env name>_<id>
            env_name = run.name.rsplit("_", 1)[0]
            stats = run / env_name / "vecnormalize.pkl"
            found.append(
                Checkpoint(
                    start + steps, run / f"{env_name}.zip", run / "replay_buffer.pkl", stats if stats.exists() else None
                )
            )
    return found


def lay_out_save(save: Checkpoint, folder: Path, replay_buffer: bool = True) -> None:
    """Put ``save``'s files (its replay buffer only with ``replay_buffer``) into ``folder``'s
    checkpoints/ under the names :func:`latest_checkpoint` reads, at the save's absolute step."""
    (folder / "checkpoints").mkdir(parents=True, exist_ok=True)
    files = [(save.model, "rl_model"), (save.vecnormalize, "rl_model_vecnormalize")]
    if replay_buffer:
        files.append((save.replay_buffer, "rl_model_replay_buffer"))
    for path, name in files:
        if path is None:
            continue
        target = folder / "checkpoints" / f"{name}_{save.step}_steps{path.suffix}"
        try:
            os.link(path, target)  # the source's file may be pruned later; a hard link keeps it
        except OSError:
            shutil.copy(path, target)


def env_steps_at(trial: Path, step: int) -> int:
    """The env steps a trial's save at ``step`` took in all, its own source's (every stage) counted."""
    origin = trial / "init_from.json"
    return step + (json.loads(origin.read_text()).get("init_from_env_steps", 0) if origin.exists() else 0)


def merged_evaluations(trial: Path) -> dict[str, np.ndarray] | None:
    """EvalCallback's arrays over all segments, on absolute steps; a segment's evaluations past
    the step the next one resumed from are dropped (the next segment redid those steps)."""
    parts = []
    for start, end, folder in _segment_bounds(trial):
        for path in sorted((folder / "logs").glob("*/*/evaluations.npz")):
            data = dict(np.load(path))
            data["timesteps"] = data["timesteps"] + start
            keep = data["timesteps"] <= end
            parts.append({key: value[keep] for key, value in data.items()})
    if not parts:
        return None
    return {key: np.concatenate([p[key] for p in parts]) for key in parts[0]}


def merged_subgoals(trial: Path) -> list[dict]:
    """SubgoalMetricsCallback rows over all segments, ``timesteps`` made absolute."""
    rows = []
    for start, end, folder in _segment_bounds(trial):
        path = folder / "subgoals.csv"
        if not path.exists():
            continue
        for row in csv.DictReader(path.open()):
            row["timesteps"] = str(int(row["timesteps"]) + start)
            if int(row["timesteps"]) <= end:
                rows.append(row)
    return rows


def write_merged(trial: Path, target: Path) -> None:
    """evaluations.npz and subgoals.csv of the whole trial into ``target``."""
    evaluations = merged_evaluations(trial)
    if evaluations is not None:
        np.savez(target / "evaluations.npz", **evaluations)
    rows = merged_subgoals(trial)
    if rows:
        with (target / "subgoals.csv").open("w", newline="") as out:
            columns = list(dict.fromkeys(key for row in rows for key in row))  # segments may log more
            writer = csv.DictWriter(out, fieldnames=columns, restval="")
            writer.writeheader()
            writer.writerows(rows)
