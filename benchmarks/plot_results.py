"""Collect the grid's small logs into docs/results/logs/ and draw the paper-style figures from them.

    python benchmarks/plot_results.py --runs runs/grid      # collect, then plot
    python benchmarks/plot_results.py                       # plot from the committed logs alone
    python benchmarks/plot_results.py --tasks FetchPickAndPlace-v4 --variants planned+clipq plain+clipq --suffix clipq
    python benchmarks/plot_results.py --figures docs/results/figures.yml  # every figure of the docs

Per task: evaluation success over env steps, median and 25-75 % band over seeds, one line per
(variant, kappa, budget); and, where SubgoalMetricsCallback logged them, the subgoals reached and
the plan steps done per training episode, likewise (for FetchStack3 the paper's Fig. 4).
Also writes docs/results/summary.json, the numbers behind docs/results.md's table.
"""

from __future__ import annotations

import argparse
import csv
import json
import shutil
from collections import defaultdict
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from run_grid import variant_label as run_grid_label  # noqa: E402
from trial_logs import merged_evaluations, wall_seconds, write_merged  # noqa: E402

LOGS = Path("docs/results/logs")
FULL_SOLUTION = {
    "sb3_plan/FetchStack1-v0": 3,
    "sb3_plan/FetchStack2-v0": 5,
    "sb3_plan/FetchStack3-v0": 7,
    "sb3_plan/FetchToolUse-v0": 3,
    "FetchPickAndPlace-v4": 2,
}
"""Planned subgoals of a full solution (the scripted controllers' count; four rooms varies by rooms)."""
FINAL_EPISODES = 50
"""The training episodes whose mean plan progress is a trial's final plan progress."""


def collect(runs: Path, logs: Path = LOGS, unfinished: bool = False) -> None:
    """Copy each finished trial's small files to logs/<task>/<algo-variant>/kappa<k>/seed<s>-<steps>k,
    its evaluations and subgoal rows merged over resumed segments.

    With ``unfinished``, trials still running (or killed) are collected too, their done.json
    written here from their logs with ``"stopped_early": true`` and the last evaluated step.
    """
    for config in runs.glob("*/*/*/*/config.yml"):
        trial = config.parent
        done = trial / "done.json"
        if done.exists():
            meta = json.loads(done.read_text())
        elif unfinished and (evaluations := merged_evaluations(trial)) is not None:
            meta = _unfinished_meta(trial, int(evaluations["timesteps"][-1]))
        else:
            continue
        target = logs / trial.parent.relative_to(runs) / f"{trial.name}-{meta['steps'] // 1000}k"
        for earlier in target.parent.glob(f"{trial.name}-*k"):  # this trial collected while it still ran
            if earlier != target and json.loads((earlier / "done.json").read_text()).get("stopped_early"):
                shutil.rmtree(earlier)
        target.mkdir(parents=True, exist_ok=True)
        shutil.copy(config, target / "config.yml")
        write_merged(trial, target)
        (target / "done.json").write_text(json.dumps(meta, indent=2))


def _unfinished_meta(trial: Path, steps: int) -> dict:
    """A done.json for a trial that has none, from its trial.json (run_grid writes it; older trials:
    from the folder's name and its config)."""
    record = trial / "trial.json"
    if record.exists():
        meta = json.loads(record.read_text())
        variant = meta.pop("variant")
        meta = {key: meta[key] for key in ("task", "algo", "kappa", "seed")} | {
            "variant": run_grid_label(variant, meta["wrapper_kwargs"], meta["tag"]),
            "budget": meta.get("steps", steps),  # the steps it runs to: its seeds, wherever they are, are one arm
        }
    else:
        import yaml

        algo, variant = trial.parent.parent.name.split("-", 1)
        meta = {
            "task": next(iter(yaml.safe_load((trial / "config.yml").read_text()))),
            "algo": algo,
            "variant": variant,
            "kappa": float(trial.parent.name[len("kappa") :]),
            "seed": int(trial.name[len("seed") :]),
        }
    origin = trial / "init_from.json"  # where a fine-tuned or curriculum trial started (its curves are offset by it)
    if origin.exists():
        meta.update(json.loads(origin.read_text()))
    total = meta.get("init_from_env_steps", 0) + steps  # as run_grid's done.json counts it
    return {**meta, "steps": steps, "env_steps_total": total, "wall_s": wall_seconds(trial), "stopped_early": True}


def load_trials(logs: Path = LOGS) -> list[dict]:
    trials = []
    for done in sorted(logs.glob("*/*/*/*/done.json")):
        meta = json.loads(done.read_text())
        offset = meta.get("init_from_env_steps", 0)  # a curriculum stage's curve starts where the last one ended
        evals = done.parent / "evaluations.npz"
        if evals.exists():
            data = np.load(evals)
            meta["eval_steps"] = (data["timesteps"] + offset).tolist()
            meta["eval_success"] = data["successes"].mean(axis=1).tolist() if "successes" in data else []
        subgoals = done.parent / "subgoals.csv"
        if subgoals.exists():
            rows = list(csv.DictReader(subgoals.open()))
            meta["train_steps"] = [int(r["timesteps"]) + offset for r in rows]
            meta["train_subgoals"] = [float(r["subgoals_reached"]) for r in rows]
            logged = [r for r in rows if r.get("plan_progress")]  # logged since plan_progress existed
            if logged:
                meta["progress_steps"] = [int(r["timesteps"]) + offset for r in logged]
                meta["train_progress"] = [float(r["plan_progress"]) for r in logged]
        trials.append(meta)
    return trials


def budget(trial: dict) -> int:
    """The env steps a trial runs to: a finished trial's steps, an unfinished one's from its trial.json."""
    return trial.get("budget", trial["steps"])


def label(trial: dict) -> str:
    return f"{trial['algo']}-{trial['variant']}, kappa={trial['kappa']:g}, {budget(trial) // 1000}k steps"


def band(curves: list[tuple[list, list]]):
    """Median and quartiles of curves sampled at different env steps from seed to seed (episodes
    end where they end; a resumed or shorter run has fewer evaluations): each is interpolated onto
    the steps any of them was sampled at, over the range all of them cover."""
    start = max(s[0] for s, _ in curves)
    stop = min(s[-1] for s, _ in curves)
    grid = np.unique(np.concatenate([np.asarray(s, dtype=float) for s, _ in curves]))
    grid = grid[(grid >= start) & (grid <= stop)]
    values = np.array([np.interp(grid, s, v) for s, v in curves])
    return grid, np.median(values, 0), np.percentile(values, 25, 0), np.percentile(values, 75, 0)


def _draw_bands(ax, groups: dict[str, list]) -> None:
    for name, curves in sorted(groups.items()):
        steps, med, lo, hi = band(curves)
        ax.plot(steps, med, label=f"{name} ({len(curves)} seed{'s' if len(curves) > 1 else ''})")
        ax.fill_between(steps, lo, hi, alpha=0.2)


def plot_success(task: str, trials: list[dict], out: Path, suffix: str = "") -> Path:
    groups = defaultdict(list)
    for t in trials:
        if t.get("eval_success"):
            groups[label(t)].append((t["eval_steps"], t["eval_success"]))
    fig, ax = plt.subplots(figsize=(9, 3.6))
    _draw_bands(ax, groups)
    ax.set(title=task, xlabel="env steps", ylabel="evaluation success", ylim=(-0.02, 1.02))
    return _save(fig, ax, out / f"success_{task.replace('/', '_')}{suffix}.png")


def plot_subgoals(
    task: str, trials: list[dict], out: Path, minimum: int | None, key: str = "train_subgoals", suffix: str = ""
):
    """Per training episode, mean of 20: subgoals reached (``train_subgoals``, loops counted again)
    or plan steps done (``train_progress``, the paper's Fig. 4 measure; logged since plan_progress);
    median and 25-75 % band over seeds, one line per (variant, kappa, budget)."""
    measure = {
        "train_subgoals": ("subgoals", "subgoals reached", "train_steps"),
        "train_progress": ("progress", "plan steps done", "progress_steps"),
    }
    name, ylabel, steps = measure[key]
    window = 20
    groups = defaultdict(list)
    for t in trials:
        if len(t.get(key, [])) >= window:
            values = np.convolve(t[key], np.ones(window) / window, mode="valid")
            groups[label(t)].append((t[steps][window - 1 :], values))
    if not groups:
        return None
    fig, ax = plt.subplots(figsize=(9, 3.6))
    _draw_bands(ax, groups)
    if minimum:
        ax.axhline(minimum, color="k", ls="--", lw=0.8, label=f"steps of a full solution ({minimum})")
    ax.set(
        title=f"{task.split('/')[-1]}: {ylabel} per training episode",
        xlabel="env steps (mean of 20 episodes)",
        ylabel=ylabel,
    )
    return _save(fig, ax, out / f"{name}_{task.replace('/', '_')}{suffix}.png")


def _save(fig, ax, path: Path) -> Path:
    ax.grid(alpha=0.3)
    entries = len(ax.get_legend_handles_labels()[0])
    fig.set_size_inches(9, 3.4 + 0.17 * entries)  # the legend goes below: variant names are long
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(0, -0.17))
    fig.savefig(path, dpi=120, bbox_inches="tight")
    plt.close(fig)
    return path


def first_reaching(trial: dict, level: float) -> int | None:
    """The env step of the trial's first evaluation at or above ``level``; None if none was."""
    return next((int(x) for x, y in zip(trial["eval_steps"], trial["eval_success"]) if y >= level - 1e-6), None)


def dips_after_reaching(trial: dict, level: float = 0.9, floor: float = 0.7) -> list[int] | None:
    """[evaluations below ``floor``, evaluations] after the trial's first at or above ``level``
    (the issue's "held" test: none below 70 % after the first 90 %); None if it never got there."""
    reached = first_reaching(trial, level)
    if reached is None:
        return None
    after = [y for x, y in zip(trial["eval_steps"], trial["eval_success"]) if x > reached]
    return [sum(y < floor - 1e-6 for y in after), len(after)]


def summarise(trials: list[dict]) -> list[dict]:
    groups = defaultdict(list)
    for t in trials:
        groups[(t["task"], t["algo"], t["variant"], t["kappa"], budget(t))].append(t)
    rows = []
    for (task, algo, variant, kappa, _), ts in sorted(groups.items()):
        ts = sorted(ts, key=lambda t: t["seed"])
        evaluated = [t for t in ts if t.get("eval_success")]
        finals = [t["eval_success"][-1] for t in evaluated]
        best = [max(t["eval_success"]) for t in evaluated]
        progress = [np.mean(t["train_progress"][-FINAL_EPISODES:]) for t in ts if t.get("train_progress")]
        rows.append(
            {
                "task": task,
                "algo": algo,
                "variant": variant,
                "kappa": kappa,
                "seeds": len(ts),
                "seed_ids": [t["seed"] for t in ts],
                "env_steps": max(t["steps"] for t in ts),  # the furthest seed's; each seed's in the totals
                # every curriculum stage's steps up to this one's end (early stops counted as run)
                "env_steps_total_per_seed": [t.get("env_steps_total", t["steps"]) for t in ts],
                "wall_s_per_seed": float(np.mean([t["wall_s"] for t in ts])) if all(t["wall_s"] for t in ts) else None,
                "stopped_early": any(t.get("stopped_early") for t in ts),
                "final_success_median": float(np.median(finals)) if finals else None,
                "final_success_iqr": [float(np.percentile(finals, 25)), float(np.percentile(finals, 75))]
                if finals
                else None,
                "best_eval_success_median": float(np.median(best)) if best else None,
                "final_progress_median": float(np.median(progress)) if progress else None,
                "steps_to_90_per_seed": [first_reaching(t, 0.9) for t in evaluated],
                "below_70_after_90_per_seed": [dips_after_reaching(t) for t in evaluated],
                "last_5_mean_per_seed": [round(float(np.mean(t["eval_success"][-5:])), 3) for t in evaluated],
            }
        )
    return rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=Path, nargs="*", default=[], help="run_grid.py output folders to collect first")
    parser.add_argument("--out", type=Path, default=Path("docs/results"))
    parser.add_argument("--logs", type=Path, default=LOGS, help="where the collected logs live")
    parser.add_argument("--unfinished", action="store_true", help="also collect trials without done.json")
    parser.add_argument("--tasks", nargs="+", default=None, help="draw only these tasks (the table keeps all)")
    parser.add_argument("--variants", nargs="+", default=None, help="draw only these variants (the table keeps all)")
    parser.add_argument("--kappas", nargs="+", type=float, default=None, help="draw only these noise levels")
    parser.add_argument("--suffix", default="", help="appended to the figures' names: success_<task>_SUFFIX.png")
    parser.add_argument(
        "--figures", type=Path, default=None, help="a YAML list of figures (suffix, tasks, variants, kappas)"
    )
    args = parser.parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    for runs in args.runs:
        collect(runs, args.logs, args.unfinished)
    trials = load_trials(args.logs)
    if args.figures:
        import yaml

        figures = yaml.safe_load(args.figures.read_text())
    else:
        figures = [{"suffix": args.suffix, "tasks": args.tasks, "variants": args.variants, "kappas": args.kappas}]
    for figure in figures:
        draw(
            trials,
            args.out,
            figure.get("suffix", ""),
            figure.get("tasks"),
            figure.get("variants"),
            figure.get("kappas"),
            figure.get("plan_steps"),
        )
    summary = summarise(trials)
    (args.out / "summary.json").write_text(json.dumps(summary, indent=2))
    print(markdown_table(summary))


def draw(
    trials: list[dict], out: Path, suffix: str, tasks=None, variants=None, kappas=None, plan_steps: int | None = None
) -> None:
    """The success, subgoal and plan-progress figures of the trials of these tasks, variants (a
    variant's name, or ``algo-variant`` for one algorithm's) and noise levels (None: all), per task,
    named ``<kind>_<task>_<suffix>.png``. ``plan_steps``: the full solution's dashed line where the
    variants' domain plans more steps than the task's default (:data:`FULL_SOLUTION`)."""
    by_task = defaultdict(list)
    for t in trials:
        if (
            (variants is None or t["variant"] in variants or f"{t['algo']}-{t['variant']}" in variants)
            and (tasks is None or t["task"] in tasks)
            and (kappas is None or t["kappa"] in kappas)
        ):
            by_task[t["task"]].append(t)
    suffix = f"_{suffix}" if suffix else ""
    for task, ts in sorted(by_task.items()):
        print(plot_success(task, ts, out, suffix))
        for key in ("train_subgoals", "train_progress"):
            figure = plot_subgoals(task, ts, out, plan_steps or FULL_SOLUTION.get(task), key, suffix)
            if figure:
                print(figure)


def markdown_table(summary: list[dict]) -> str:
    """The rows of docs/results.md's learning table, from summary.json."""

    def pct(x):
        return "-" if x is None else f"{100 * x:.0f} %"

    lines = [
        "| task | algo-variant | kappa | seeds | env steps | wall per seed | final eval success (median, IQR) "
        "| best eval | first >= 90 % (by seed) | final plan steps done (median) "
        "| evaluations < 70 % after the first >= 90 % | mean of the last 5 evaluations |",
        "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |",
    ]
    for r in summary:
        steps = f"{r['env_steps'] // 1000}k" + (" *stopped*" if r["stopped_early"] else "")
        totals = r.get("env_steps_total_per_seed") or []
        if any(total != r["env_steps"] for total in totals):  # a curriculum stage, or one that stopped early
            steps += " (all stages: " + ", ".join(f"{total // 1000}k" for total in totals) + ")"
        wall = "-" if r["wall_s_per_seed"] is None else f"{r['wall_s_per_seed'] / 60:.0f} min"
        iqr = r["final_success_iqr"]
        final = pct(r["final_success_median"]) + (f" ({pct(iqr[0])}-{pct(iqr[1])})" if r["seeds"] > 1 and iqr else "")
        task = r["task"].split("/")[-1]
        reached = ", ".join("-" if x is None else f"{x // 1000}k" for x in r["steps_to_90_per_seed"]) or "-"
        seeds = ", ".join(map(str, r["seed_ids"]))
        progress = "-" if r.get("final_progress_median") is None else f"{r['final_progress_median']:.2f}"
        dips = ", ".join("-" if d is None else f"{d[0]} of {d[1]}" for d in r.get("below_70_after_90_per_seed", []))
        last = ", ".join(f"{x:.2f}" for x in r.get("last_5_mean_per_seed", []))
        lines.append(
            f"| {task} | {r['algo']}-{r['variant']} | {r['kappa']:g} | {seeds} | {steps} | {wall} | {final} | "
            f"{pct(r['best_eval_success_median'])} | {reached} | {progress} | {dips or '-'} | {last or '-'} |"
        )
    return "\n".join(lines)


if __name__ == "__main__":
    main()
