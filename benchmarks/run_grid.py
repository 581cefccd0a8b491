"""Run a grid of (task, variant, kappa, seed) rl-zoo3 trainings as Ray tasks; finished trials are skipped.

    python benchmarks/run_grid.py --tasks sb3_plan/PointFourRooms-v0 --variants planned plain \\
        --kappas 0 --seeds 0 1 2 --steps 60000 --out runs/grid

On this machine Ray starts embedded (one trial per CPU); ``--address auto`` (or ray://...) runs the
same grid on an existing Ray cluster. Each trial writes, under OUT/<task>/<algo>-<variant>/
kappa<k>/seed<s>/: config.yml (the rl-zoo3 file it ran), train.log, the rl-zoo3 log folder
(evaluations.npz holds the evaluation success; the final model, replay buffer and VecNormalize
statistics), checkpoints/ every --checkpoint-freq steps (the replay buffers of the newest
--keep-replay-buffers only, none once the trial finishes; the models stay, to evaluate again),
subgoals.csv (SubgoalMetricsCallback), done.json. A killed trial resumes from its latest checkpoint,
a finished one asked for more --steps continues from its final save; each resume is a segment
from<k>/ (benchmarks/trial_logs.py).
--wrapper-kwargs and --hyperparams override PlannerSubgoalWrapper arguments and rl-zoo3 entries.
--fork-from TRIAL --fork-at STEP continues another trial's save, its replay buffer and step count
included, under this command's config (a one-change arm beside the trial it forks from).
--init-from TRIAL starts each fresh trial from another trial's furthest save (model and VecNormalize
statistics, an empty replay buffer): ``--init-from 'runs/grid/FetchPickAndPlace-v4/ddpg-planned/kappa0/seed{seed}'``
fine-tunes each seed's pick-and-place agent on the task; the trial's env_steps_total and curves count its steps.
The source needs no replay buffer: a folder that benchmarks/keep_agents.py wrote will do.
With --entities fetch_blocks the source may have another number of blocks: the same object-centric
weights start the trial (sb3_plan.curriculum.CarryAgentCallback, written into config.yml).
The source and its step go to init_from.json and done.json; a resume continues from the trial's own
checkpoint, with or without the flag.
A resumed segment draws fresh random streams (seed + k) and explores randomly for its first
learning_starts steps again, so it is not bit-identical to an uninterrupted run.
Variants: ``planned`` (sb3_plan.zoo's entries, as zoo_configs/<algo>.py), ``plain`` (the same
without the planner), ``entities`` and ``plain_entities`` (the same two with the object-centric
EntityExtractor in place of the MLP; a mixture's entry has it already). Each trial's trial.json
records what it runs.
--curriculum runs the --tasks as stages per seed: each fresh stage starts from the last one's
final save (sb3_plan.curriculum.CarryAgentCallback, --entities SPEC), and each stage but the last
ends once its last 3 evaluations average --advance-at.
"""

from __future__ import annotations

import argparse
import itertools
import json
import os
import shutil
import subprocess
import sys
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path

import yaml
from huggingface_sb3 import EnvironmentName
from trial_logs import Checkpoint, env_steps_at, latest_checkpoint, lay_out_save, saves, segments, wall_seconds

from sb3_plan import zoo

ROOT = Path(__file__).resolve().parents[1]
VARIANTS = {  # name: (through the planner, the policy's features)
    "planned": (True, "mlp"),
    "plain": (False, "mlp"),
    "entities": (True, "entities"),
    "plain_entities": (False, "entities"),
}


def trial_dir(out: Path, task: str, algo: str, variant: str, kappa: float, seed: int) -> Path:
    return out / task.replace("/", "_") / f"{algo}-{variant}" / f"kappa{kappa:g}" / f"seed{seed}"


def variant_label(variant: str, wrapper_kwargs: dict, tag: str = "") -> str:
    """The variant's name in folders and figures: ``planned+replan_patience=5`` for overridden
    kwargs, ``planned+TAG`` with ``--tag`` (to keep runs of changed code apart from earlier ones)."""
    kwargs = "".join(f"+{key}={value}" for key, value in sorted(wrapper_kwargs.items()))
    return variant + kwargs + (f"+{tag}" if tag else "")


def parse_key_values(items: list[str], option: str = "--wrapper-kwargs") -> dict:
    """``["replan_patience=5", "reach_requires_atoms=false"]`` -> kwargs, values parsed as YAML."""
    kwargs = {}
    for item in items:
        key, sep, value = item.partition("=")
        if not sep:
            raise ValueError(f"{option} takes KEY=VALUE pairs, got {item!r}")
        kwargs[key] = yaml.safe_load(value)
        if isinstance(kwargs[key], str):  # PyYAML reads 1e-4 (no dot) as a string; rl-zoo3 would take it for a schedule
            try:
                kwargs[key] = float(kwargs[key])
            except ValueError:
                pass
    return kwargs


def override_planner_kwargs(entry: dict, kwargs: dict, where: str) -> None:
    """Set PlannerSubgoalWrapper arguments in an rl-zoo3 entry (``where`` names it in the error
    raised when there are arguments and the entry has no such wrapper)."""
    for wrapper in entry.get("env_wrapper", []):
        if isinstance(wrapper, dict) and "sb3_plan.wrappers.PlannerSubgoalWrapper" in wrapper:
            wrapper["sb3_plan.wrappers.PlannerSubgoalWrapper"].update(kwargs)
            return
    if kwargs:
        raise ValueError(
            f"--wrapper-kwargs given, but {where} has no PlannerSubgoalWrapper to give them to "
            "(a mixture plans inside its env: give them as --env-kwargs)"
        )


def set_noise_kappa(entry: dict, kappa: float) -> bool:
    """Give every ObservationNoiseWrapper of an rl-zoo3 entry this kappa; whether it has one."""
    found = False
    for wrapper in entry.get("env_wrapper", []):
        if isinstance(wrapper, dict) and zoo.NOISE in wrapper:
            wrapper[zoo.NOISE]["kappa"] = float(kappa)
            found = True
    return found


def trial_config(
    task: str,
    algo: str,
    variant: str,
    kappa: float,
    segment: Path,
    checkpoint_freq: int,
    wrapper_kwargs: dict | None = None,
    hyperparams: dict | None = None,
    keep_replay_buffers: int = 2,
) -> dict:
    """The task's rl-zoo3 entry with this trial's noise level, PlannerSubgoalWrapper kwargs,
    hyper-parameters, metrics file, replay buffer and checkpoints."""
    planned, features = VARIANTS[variant]
    entry = zoo.hyperparams(algo, planned)[task]
    set_noise_kappa(entry, kappa)
    if task in zoo.MIXTURES and kappa:  # a mixture plans inside its env: the noise goes in before its planners
        entry.setdefault("env_kwargs", {})["kappa"] = float(kappa)
    override_planner_kwargs(entry, wrapper_kwargs or {}, f"the {variant} variant of {task}")
    callbacks = [
        {zoo.METRICS: {"log_path": str(segment / "subgoals.csv")}} if callback == zoo.METRICS else callback
        for callback in entry.get("callback", [])
    ]
    if checkpoint_freq > 0:
        callbacks.append(
            {
                "sb3_plan.callbacks.PrunedCheckpointCallback": {
                    "save_freq": checkpoint_freq,
                    "save_path": str(segment / "checkpoints"),
                    "keep_replay_buffers": keep_replay_buffers,
                    "save_replay_buffer": True,
                    "save_vecnormalize": True,
                }
            }
        )
    hyperparams = dict(hyperparams or {})
    extra = hyperparams.pop("callback", [])  # --hyperparams callbacks add to the trial's own
    callbacks += [extra] if isinstance(extra, (str, dict)) else list(extra)
    if callbacks:
        entry["callback"] = callbacks
    if features == "entities":
        entry["policy_kwargs"] = zoo.object_centric(entry["policy_kwargs"], task=task)
    entry.update(hyperparams)
    return {task: entry}


def with_mixture_noise(entry: dict, env_kwargs: dict, eval_env_kwargs: dict) -> tuple[dict, dict]:
    """A trial's ``--env-kwargs`` and ``--eval-env-kwargs`` with the ``kappa`` that :func:`trial_config`
    gave a mixture's entry, so that its training and its evaluation envs both get the noise."""
    env_kwargs, eval_env_kwargs = dict(env_kwargs), dict(eval_env_kwargs)
    if "kappa" in entry.get("env_kwargs", {}):
        noise = {"kappa": entry["env_kwargs"]["kappa"]}
        if env_kwargs:  # they replace the entry's
            env_kwargs.update(noise)
        if eval_env_kwargs or not env_kwargs:  # without them rl-zoo3 evaluates on --env-kwargs
            eval_env_kwargs.update(noise)
    return env_kwargs, eval_env_kwargs


def resume_input(checkpoint: Checkpoint, segment: Path, task: str, replay_buffer: bool = True) -> Path:
    """Lay the checkpoint out the way ``rl_zoo3.train -i`` looks for it; returns the model path."""
    folder = segment / "resume"
    (folder / EnvironmentName(task)).mkdir(parents=True)
    (folder / "model.zip").symlink_to(checkpoint.model.resolve())
    if replay_buffer:
        (folder / "replay_buffer.pkl").symlink_to(checkpoint.replay_buffer.resolve())
    if checkpoint.vecnormalize is not None:
        (folder / EnvironmentName(task) / "vecnormalize.pkl").symlink_to(checkpoint.vecnormalize.resolve())
    return folder / "model.zip"


@dataclass(frozen=True)
class Trial:
    """What one trial runs; written to its folder as trial.json, which the plots and traces read."""

    task: str
    algo: str = "ddpg"
    variant: str = "planned"
    kappa: float = 0.0
    seed: int = 0
    steps: int = 0
    wrapper_kwargs: dict = field(default_factory=dict)
    hyperparams: dict = field(default_factory=dict)
    env_kwargs: dict = field(default_factory=dict)  # the env's constructor arguments (rl-zoo3's --env-kwargs)
    eval_env_kwargs: dict = field(default_factory=dict)  # the evaluation env's instead (empty: env_kwargs)
    tag: str = ""
    init_from: str = ""  # a trial folder ({seed} for the seed) to start a fresh trial from
    entities: str = ""  # sb3_plan.entities spec that carries an object-centric source
    advance_at: float = 0.0  # end the trial once 3 evaluations average this success
    fork_from: str = ""  # a trial folder ({seed} for the seed) whose save at fork_at, replay buffer too, this continues
    fork_at: int = 0

    @property
    def label(self) -> str:
        return variant_label(self.variant, self.wrapper_kwargs, self.tag)

    def folder(self, out: Path) -> Path:
        return trial_dir(out, self.task, self.algo, self.label, self.kappa, self.seed)


@dataclass(frozen=True)
class Schedule:
    """How often a trial evaluates (episodes each) and checkpoints, in env steps, and how many of
    its checkpoints' replay buffers it keeps (0: all)."""

    eval_freq: int = 5000
    eval_episodes: int = 20
    checkpoint_freq: int = 50000
    keep_replay_buffers: int = 2


def run_trial(trial: Trial, out: str, schedule: Schedule) -> dict:
    """Run (or resume, or extend to ``trial.steps``) one trial; its result, as done.json holds it."""
    task, algo, variant, kappa, seed, steps = (
        trial.task,
        trial.algo,
        trial.variant,
        trial.kappa,
        trial.seed,
        trial.steps,
    )
    init_from, entities = trial.init_from, trial.entities
    label, folder = trial.label, trial.folder(Path(out))
    done = folder / "done.json"
    finished = json.loads(done.read_text()) if done.exists() else None
    if finished and finished["steps"] >= steps:
        return finished
    result = {"task": task, "algo": algo, "variant": label, "kappa": kappa, "seed": seed, "steps": steps}
    if trial.fork_from and latest_checkpoint(folder) is None:
        source_trial = Path(trial.fork_from.format(seed=seed)).resolve()
        entry = trial_config(task, algo, variant, kappa, folder, 0, trial.wrapper_kwargs, trial.hyperparams)
        if error := fork(source_trial, trial.fork_at, folder, entry):
            return {**result, "returncode": 1, "error": error}
    checkpoint = latest_checkpoint(folder)
    start = checkpoint.step if checkpoint else 0
    if start >= steps or (finished and not checkpoint):
        problem = f"its furthest checkpoint is at step {start}" if checkpoint else "it has no checkpoint to extend"
        return {**result, "returncode": 1, "error": f"{folder} cannot run to {steps} steps: {problem}"}
    record = folder / "init_from.json"  # where a fine-tuned trial started, kept across its resumes
    source = None
    if init_from and not start:
        source_trial = Path(init_from.format(seed=seed)).resolve()
        source = latest_checkpoint(source_trial, replay_buffer=False)
        if source is None:
            return {**result, "returncode": 1, "error": f"--init-from {source_trial} has no save to start from"}
    segment = folder / f"from{start}" if start else folder
    for first, old in segments(folder):
        if first >= start and first > 0:
            shutil.rmtree(old)
    if not start:  # a fresh trial: nothing of an earlier attempt without checkpoints is kept
        for name in ("logs", "checkpoints"):
            shutil.rmtree(folder / name, ignore_errors=True)
        for name in ("subgoals.csv", "segment.yml", record.name):
            (folder / name).unlink(missing_ok=True)
    done.unlink(missing_ok=True)
    segment.mkdir(parents=True, exist_ok=True)
    (folder / "trial.json").write_text(json.dumps(asdict(trial), indent=2))
    if source:
        origin = {"init_from": str(source_trial), "init_from_step": source.step}
        if entities:
            origin["entities"] = entities
        origin["init_from_env_steps"] = env_steps_at(source_trial, source.step)
        record.write_text(json.dumps(origin))
    if record.exists():
        result.update(json.loads(record.read_text()))
    entry = trial_config(
        task,
        algo,
        variant,
        kappa,
        segment,
        schedule.checkpoint_freq,
        trial.wrapper_kwargs,
        trial.hyperparams,
        schedule.keep_replay_buffers,
    )
    env_kwargs, eval_env_kwargs = with_mixture_noise(entry[task], trial.env_kwargs, trial.eval_env_kwargs)
    if env_kwargs:  # rl-zoo3 trains on --env-kwargs over the entry's: the segment's config.yml says so too
        entry[task]["env_kwargs"] = env_kwargs
    if source and entities:  # the same object-centric weights on another object count: rl-zoo3's -i cannot load it
        carry = {**_saved_files(source), "entities": entities}
        entry[task].setdefault("callback", []).append({"sb3_plan.curriculum.CarryAgentCallback": carry})
    stopped = segment / "stopped.json"
    if trial.advance_at:
        stop = {"threshold": trial.advance_at, "record_path": str(stopped)}
        entry[task].setdefault("callback", []).append({"sb3_plan.curriculum.StopOnSuccessCallback": stop})
    config = segment / "config.yml"
    config.write_text(yaml.safe_dump(entry))
    command = [
        *(sys.executable, "-m", "rl_zoo3.train", "--algo", algo, "--env", task),
        *("--gym-packages", "gymnasium_robotics", "sb3_plan", "--conf-file", str(config)),
        *("-n", str(steps - start), "--seed", str(seed + start)),
        *("--eval-freq", str(schedule.eval_freq), "--eval-episodes", str(schedule.eval_episodes)),
        *("--n-eval-envs", "1"),
        *("-f", str(segment / "logs"), "--log-interval", "10", "--save-replay-buffer"),
    ]
    for option, kwargs in (("--env-kwargs", env_kwargs), ("--eval-env-kwargs", eval_env_kwargs)):
        if kwargs:  # rl-zoo3 evaluates each value as Python; without --eval-env-kwargs it evaluates on env_kwargs
            command += [option, *(f"{key}:{value!r}" for key, value in kwargs.items())]
    if checkpoint:
        command += ["-i", str(resume_input(checkpoint, segment, task))]
    elif source and not entities:
        command += ["-i", str(resume_input(source, segment, task, replay_buffer=False))]
    env = {
        **os.environ,
        "OMP_NUM_THREADS": "1",
        "MKL_NUM_THREADS": "1",
        "MUJOCO_GL": os.environ.get("MUJOCO_GL", "egl"),
    }
    commit = (  # the code this segment starts with
        subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT, capture_output=True, text=True).stdout.strip()
    )
    with open(segment / "train.log", "w") as log:
        code = subprocess.call(command, cwd=ROOT, stdout=log, stderr=subprocess.STDOUT, env=env)
    result.update(returncode=code, commit=commit)
    if code == 0:
        trained = json.loads(stopped.read_text())["stopped_at"] if stopped.exists() else steps - start
        (segment / "segment.yml").write_text(yaml.safe_dump({"start": start, "steps": trained}))
        if stopped.exists():
            result["stopped_at"] = start + trained
        result["env_steps_total"] = result.get("init_from_env_steps", 0) + start + trained
        result.update(wall_s=wall_seconds(folder), segments=[first for first, _ in segments(folder)])
        for _, old in segments(folder):  # the final save supersedes the earlier buffers; the models stay
            buffers = [*(old / "checkpoints").glob("rl_model_replay_buffer_*_steps.pkl")]
            if old != segment:
                buffers += (old / "logs").glob("*/*/replay_buffer.pkl")
            for buffer in buffers:
                buffer.unlink()
        done.write_text(json.dumps(result, indent=2))
    return result


def fork(source_trial: Path, step: int, folder: Path, entry: dict) -> str:
    """Lay ``source_trial``'s save at ``step`` (model, replay buffer, statistics) out as ``folder``'s
    own checkpoint, so the trial resumes from it with its own config; "" or what is missing."""
    at_step = [c for c in saves(source_trial) if c.step == step]  # a finished segment's end has two: its
    # last checkpoint, whose buffer was pruned, and its final save
    save = next((c for c in at_step if c.replay_buffer.exists() and c.vecnormalize is not None), None)
    if save is None:
        found = ", ".join(str(c.step) for c in saves(source_trial) if c.replay_buffer.exists()) or "none"
        return f"--fork-from {source_trial} has no complete save at {step} (with its replay buffer: {found})"
    lay_out_save(save, folder)
    (folder / "config.yml").write_text(yaml.safe_dump(entry))
    origin = source_trial / "init_from.json"
    record = json.loads(origin.read_text()) if origin.exists() else {}
    (folder / "init_from.json").write_text(json.dumps({**record, "forked_from": str(source_trial), "forked_at": step}))
    return ""


def _saved_files(source: Checkpoint) -> dict[str, str]:
    """A save's model (and VecNormalize statistics) as the start callbacks take them."""
    files = {"model_path": str(source.model.resolve())}
    if source.vecnormalize is not None:
        files["vecnormalize_path"] = str(source.vecnormalize.resolve())
    return files


def run_curriculum(stages: list[Trial], out: str, schedule: Schedule) -> dict:
    """Run the stages (trials of one seed) in order, each fresh stage started from the last one's
    final save with the same object-centric weights; every stage but the last ends at its ``advance_at``."""
    result: dict = {}
    for previous, stage in zip([None, *stages], stages):
        if previous is not None:
            stage = replace(stage, init_from=str(previous.folder(Path(out))))
        result = run_trial(stage, out, schedule)
        if result["returncode"] != 0:
            break
    return result


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tasks", nargs="+", required=True)
    parser.add_argument("--algo", default="ddpg")
    parser.add_argument("--variants", nargs="+", default=["planned"], choices=sorted(VARIANTS))
    parser.add_argument("--kappas", nargs="+", type=float, default=[0.0])
    parser.add_argument("--seeds", nargs="+", type=int, default=[0])
    parser.add_argument("--steps", type=int, nargs="+", required=True, help="one; with --curriculum, one per task")
    parser.add_argument("--eval-freq", type=int, default=5000)
    parser.add_argument("--eval-episodes", type=int, default=20)
    parser.add_argument("--out", default="runs/grid")
    parser.add_argument("--address", default=None, help="an existing Ray cluster (auto, ray://host:port)")
    parser.add_argument("--cpus-per-trial", type=float, default=1.0)
    parser.add_argument(
        "--num-cpus", type=int, default=None, help="CPUs of the embedded Ray (default: all); ignored with --address"
    )
    parser.add_argument(
        "--checkpoint-freq",
        type=int,
        default=50000,
        help="env steps between checkpoints (model, replay buffer, VecNormalize), rounded to a multiple of "
        "--eval-freq so resumed evaluations stay on one grid; 0: none",
    )
    parser.add_argument(
        "--keep-replay-buffers",
        type=int,
        default=2,
        help="replay buffers kept per checkpoints folder, the newest (each is the whole buffer, 0.5 GB for "
        "FetchStack2); a --fork-from needs one at its --fork-at; 0: all",
    )
    parser.add_argument(
        "--wrapper-kwargs",
        nargs="*",
        default=[],
        metavar="KEY=VALUE",
        help="PlannerSubgoalWrapper arguments to override (values parsed as YAML), e.g. replan_patience=5",
    )
    parser.add_argument(
        "--hyperparams",
        nargs="*",
        default=[],
        metavar="KEY=VALUE",
        help="rl-zoo3 entries to override (values parsed as YAML, then by rl-zoo3), e.g. "
        "policy=sb3_plan.policies.TargetBoundedMultiInputPolicy (a callback entry adds to the trial's own "
        "callbacks); needs --tag to name the variant",
    )
    parser.add_argument(
        "--env-kwargs",
        nargs="*",
        default=[],
        metavar="KEY=VALUE",
        help="the env's constructor arguments (values parsed as YAML), e.g. continuing_task=false; needs --tag",
    )
    parser.add_argument(
        "--eval-env-kwargs",
        nargs="*",
        default=[],
        metavar="KEY=VALUE",
        help="the evaluation env's constructor arguments instead of --env-kwargs' (train on a wider task, "
        "evaluate on the task), e.g. air_target_prob=0; needs --tag",
    )
    parser.add_argument("--tag", default="", help="appended to the variant's name: planned+TAG")
    parser.add_argument(
        "--init-from",
        default="",
        metavar="TRIAL",
        help="start fresh trials from this trial's furthest save ({seed} is the trial's seed); needs --tag",
    )
    parser.add_argument(
        "--curriculum",
        action="store_true",
        help="the tasks are stages, run in order per seed: each starts from the last one's save with the "
        "same object-centric weights (--entities), moving on at --advance-at",
    )
    parser.add_argument(
        "--fork-from",
        default="",
        metavar="TRIAL",
        help="continue this trial's save at --fork-at ({seed} is the trial's seed), replay buffer and step count "
        "included, with this command's config; needs --tag",
    )
    parser.add_argument("--fork-at", type=int, default=0, metavar="STEP", help="with --fork-from: the save's env step")
    parser.add_argument("--entities", default="", metavar="SPEC", help="an sb3_plan.entities spec name (fetch_blocks)")
    parser.add_argument("--advance-at", type=float, default=0.9, help="--curriculum: the success to move on at")
    args = parser.parse_args()
    if args.curriculum:
        if not args.entities or not args.tag:
            parser.error("--curriculum needs --entities (how a save carries to more objects) and --tag")
        if len(args.steps) not in (1, len(args.tasks)):
            parser.error("--curriculum takes one --steps value, or one per task")
    elif len(args.steps) != 1:
        parser.error("--steps takes one value (one per task only with --curriculum)")
    if args.entities and not (args.init_from or args.curriculum):
        parser.error("--entities needs --init-from or --curriculum: it says how a save carries to this task")
    try:
        wrapper_kwargs = parse_key_values(args.wrapper_kwargs)
        hyperparams = parse_key_values(args.hyperparams, "--hyperparams")
        env_kwargs = parse_key_values(args.env_kwargs, "--env-kwargs")
        eval_env_kwargs = parse_key_values(args.eval_env_kwargs, "--eval-env-kwargs")
    except ValueError as error:
        parser.error(str(error))
    if bool(args.fork_from) != bool(args.fork_at) or (args.fork_from and (args.init_from or args.curriculum)):
        parser.error("--fork-from and --fork-at go together, without --init-from or --curriculum")
    if args.keep_replay_buffers < 0:
        parser.error(f"--keep-replay-buffers must be >= 0 (0 keeps all), got {args.keep_replay_buffers}")
    tagged = (
        (hyperparams, "--hyperparams"),
        (env_kwargs, "--env-kwargs"),
        (eval_env_kwargs, "--eval-env-kwargs"),
        (args.init_from, "--init-from"),
        (args.fork_from, "--fork-from"),
    )
    for given, option in tagged:
        if given and not args.tag:
            parser.error(f"{option} needs --tag: the variant's folder is named by it, so its runs stay apart")
    checkpoint_freq = (
        max(round(args.checkpoint_freq / args.eval_freq), 1) * args.eval_freq if args.checkpoint_freq else 0
    )

    import ray

    ray.init(
        address=args.address or "local",
        num_cpus=None if args.address else args.num_cpus,
        include_dashboard=False,
        log_to_driver=False,
        # A cluster's workers run in a copy of the repository; this folder's modules (trial_logs) are
        # imported from there, relative to the copy (the driver runs this file as a script).
        runtime_env=None
        if args.address is None
        else {
            "working_dir": str(ROOT),
            "excludes": [".venv", "runs", ".git"],
            "env_vars": {"PYTHONPATH": "benchmarks"},
        },
    )
    out = str(Path(args.out).resolve())
    schedule = Schedule(args.eval_freq, args.eval_episodes, checkpoint_freq, args.keep_replay_buffers)
    common = {"algo": args.algo, "wrapper_kwargs": wrapper_kwargs, "hyperparams": hyperparams, "env_kwargs": env_kwargs,
              "eval_env_kwargs": eval_env_kwargs, "tag": args.tag}  # fmt: skip
    if args.curriculum:
        budgets = args.steps * len(args.tasks) if len(args.steps) == 1 else args.steps
        remote = ray.remote(num_cpus=args.cpus_per_trial)(run_curriculum)
        grid = list(itertools.product(["->".join(args.tasks)], args.variants, args.kappas, args.seeds))
        pending = {}
        for t, v, k, s in grid:
            stages = [
                Trial(task, variant=v, kappa=k, seed=s, steps=n, **common,
                      entities=args.entities if i else "", advance_at=args.advance_at if i < len(budgets) - 1 else 0.0)
                for i, (task, n) in enumerate(zip(args.tasks, budgets))
            ]  # fmt: skip
            pending[remote.remote(stages, out, schedule)] = (t, v, k, s)
    else:
        remote = ray.remote(num_cpus=args.cpus_per_trial)(run_trial)
        grid = list(itertools.product(args.tasks, args.variants, args.kappas, args.seeds))
        extra = {"init_from": args.init_from, "entities": args.entities, "fork_from": args.fork_from,
                 "fork_at": args.fork_at}  # fmt: skip
        trials = {(t, v, k, s): Trial(t, variant=v, kappa=k, seed=s, steps=args.steps[0], **common, **extra)
                  for t, v, k, s in grid}  # fmt: skip
        pending = {remote.remote(trial, out, schedule): key for key, trial in trials.items()}
    print(f"{len(grid)} trials; results in {args.out}", flush=True)
    failed = 0
    while pending:
        ready, _ = ray.wait(list(pending), num_returns=1)
        task, variant, kappa, seed = pending.pop(ready[0])
        try:
            result = ray.get(ready[0])
        except ray.exceptions.RayError as error:  # a worker that failed: report it, go on with the grid
            result = {"task": task, "variant": variant, "kappa": kappa, "seed": seed, "returncode": 1,
                      "error": f"{type(error).__name__}: {str(error)[-2000:]}"}  # fmt: skip
        failed += result["returncode"] != 0
        print(json.dumps(result), f"({len(grid) - len(pending)}/{len(grid)} done)", flush=True)
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
