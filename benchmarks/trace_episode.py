r"""Print what a trained agent does through the planner, step by step: action pursued, reward, switches.

    python benchmarks/trace_episode.py --trial runs/grid/FetchPickAndPlace-v4/ddpg-planned/kappa0/seed0 \\
        --checkpoint 150000 --episodes 3 [--wrapper-kwargs replan_patience=5]

Builds the env from the trial's config.yml (its env_wrapper list, as rl-zoo3 does) and loads a
checkpoint of run_grid.py (model and VecNormalize statistics; ``--checkpoint final`` takes the
trial's final save). Each step prints ``t:next_action|reward`` and ``*`` where the subgoal switched.
``--task-from OTHER_TRIAL`` runs the agent on that trial's task instead (same observation and goal
layout: FetchPickAndPlace-v4 and FetchStack1-v0); ``--task ENV_ID``
runs it on that task as sb3_plan.zoo configures it. ``--carry SPEC`` runs an object-centric agent
unchanged on a task of another object count (its VecNormalize statistics carried by the entity
spec, as a curriculum stage starts: a zero-shot test). ``--add-wrapper NAME`` wraps the env in one
more Gymnasium wrapper (``sb3_plan.wrappers.SubgoalObjectMask``, or with arguments as a YAML mapping:
``"{sb3_plan.wrappers.ScriptedStartWrapper: {controller: fetch_rake, max_steps: 60, prob: 1}}"``)
after the task's own. ``--summary`` prints only the success rate and the plan progress over the
episodes (and, for episodes that started along a scripted run, the plan progress they started
at); ``--positions N`` adds the slots, the subgoal and the action every N steps (where the agent is
stuck); ``--atoms`` prints the planner's abstract state S, its action and G_sub at each step where S
or the action changed (what the planner saw). ``--progress-skipping PATTERN`` also counts plan
progress over the plans' other actions only, those whose names the regular expression does not match
(``lift_from_``: the seed paper's plan steps in a blocks domain with ``lift``;
``lift_from_|move_o\d+_over_`` with ``hover`` too). ``--target-actor`` acts with DDPG's or TD3's target
actor, a polyak average of the live actor over the last few dozen gradient steps, instead of the
saved actor (in a run with ``AveragedActorCallback`` the saved actor is the long average, and the
target actor the nearest the save keeps to the live one). ``--zero-actions`` sends zero actions instead
of the agent's (the arm still; behind a ``GripperLatchWrapper`` the fingers keep their switch): the
floor for starts that end in success without the agent. ``--kappa K`` runs at observation noise K
(:class:`sb3_plan.wrappers.ObservationNoiseWrapper`'s; a mixture's ``kappa``) instead of the trial's.
``--final-gap`` also counts the episodes that end with the plan done (every atom of the planner's
goal true) and those of them the env judges a success, with each slot's median distance to the final
goal at the end of the others: where the domain's thresholds are looser than the env's success, the
planner's goal is reached and the env's is not. ``--split SLOT AXIS VALUE`` counts success and plan
progress apart for the episodes whose slot starts below VALUE on that axis of the slot and for the
others (``--split rake 1 0.75``: the rakes on the far side in y).
"""

from __future__ import annotations

import argparse
import json
import re
from pathlib import Path

import gymnasium as gym
import numpy as np
import yaml
from rl_zoo3 import ALGOS
from rl_zoo3.utils import get_wrapper_class
from run_grid import override_planner_kwargs, parse_key_values, set_noise_kappa
from stable_baselines3.common.vec_env import DummyVecEnv, VecNormalize
from trial_logs import saves

import sb3_plan  # noqa: F401  (registers the sb3_plan/ envs)
from sb3_plan import zoo
from sb3_plan.curriculum import carry_saved_normalization, load_agent
from sb3_plan.slots import OBS_KEYS
from sb3_plan.wrappers import ObjectCountMixture, PlannerSubgoalWrapper


def checkpoint_files(trial: Path, which: str) -> tuple[Path, Path]:
    """Model and VecNormalize statistics of the trial's save at env step ``which``, or its furthest
    (``final``)."""
    found = [c for c in saves(trial) if c.model.exists()]
    chosen = found[-1:] if which == "final" else [c for c in found if str(c.step) == which]
    if not chosen:
        steps = ", ".join(str(c.step) for c in found) or "none"
        raise SystemExit(f"{trial} has no save at step {which}; its saves: {steps} (or --checkpoint final)")
    if chosen[-1].vecnormalize is None:
        raise SystemExit(f"{chosen[-1].model} has no VecNormalize statistics beside it; traces need a normalised run")
    return chosen[-1].model, chosen[-1].vecnormalize


NO_BUFFER = {"replay_buffer_class": None, "replay_buffer_kwargs": {}, "buffer_size": 1}
"""custom_objects that load an agent without its replay buffer (not needed to act)."""


def load_normalised(algo: str, model_path: Path, stats_path: Path, make) -> tuple:
    """A saved agent and its VecNormalize statistics on one env from ``make``, frozen for acting."""
    venv = VecNormalize.load(str(stats_path), DummyVecEnv([make]))
    venv.training, venv.norm_reward = False, False
    return ALGOS[algo].load(model_path, env=venv, custom_objects=NO_BUFFER), venv


def load_carried(algo: str, model_path: Path, stats_path: Path, make, entities: str) -> tuple:
    """A saved object-centric agent on one env from ``make`` with another object count (its weights
    unchanged, its VecNormalize statistics carried by the entity spec ``entities``), frozen for acting."""
    venv = VecNormalize(DummyVecEnv([make]), training=False, norm_reward=False, norm_obs_keys=list(OBS_KEYS))
    carry_saved_normalization(stats_path, venv, entities)
    return load_agent(ALGOS[algo], str(model_path), venv, custom_objects=NO_BUFFER), venv


def act_with_target_actor(model) -> None:
    """Load a DDPG or TD3 agent's target actor into its actor, which then acts."""
    if not hasattr(model, "actor_target"):
        name = type(model).__name__
        raise ValueError(f"--target-actor needs a learner with a target actor (DDPG, TD3); {name} has none")
    model.actor.load_state_dict(model.actor_target.state_dict())


def active_planner(venv) -> PlannerSubgoalWrapper:
    """The wrapper planning the current episode of a one-env VecEnv (a mixture's current count's)."""
    env = venv.venv.envs[0]
    while not isinstance(env, PlannerSubgoalWrapper):
        env = env.envs[env.current] if isinstance(env, ObjectCountMixture) else env.env
    return env


def load_trial_agent(
    trial: Path, checkpoint: str, algo: str, env_kwargs: dict | None = None, add_wrappers: list | None = None
) -> tuple:
    """(task, env arguments, agent, VecNormalize env) of a run_grid.py trial's save on the env it is
    evaluated on, its wrappers included (and ``add_wrappers``, rl-zoo3 ``env_wrapper`` entries, after
    them), ``env_kwargs`` over the trial's; frozen for acting."""
    task, entry = next(iter(yaml.safe_load((trial / "config.yml").read_text()).items()))
    env_kwargs = {**trial_env_kwargs(trial), **(env_kwargs or {})}
    if add_wrappers:
        entry["env_wrapper"] = [*entry.get("env_wrapper", []), *add_wrappers]
    wrap = get_wrapper_class(entry)
    model_path, stats_path = checkpoint_files(trial, checkpoint)
    model, venv = load_normalised(algo, model_path, stats_path, lambda: wrap(gym.make(task, **env_kwargs)))
    return task, env_kwargs, model, venv


def trial_record(folder: Path) -> dict:
    """The trial.json of a run_grid.py trial or of the trial a segment folder is in ({} if none)."""
    for candidate in (folder, folder.parent):
        if (candidate / "trial.json").exists():
            return json.loads((candidate / "trial.json").read_text())
    return {}


def trial_env_kwargs(folder: Path) -> dict:
    """The env arguments a run_grid.py trial (or one of its segments) was evaluated with (a mixture's
    noise among them: it plans inside its env, where run_grid.py gives it ``kappa``)."""
    trial = trial_record(folder)
    kwargs = dict(trial.get("eval_env_kwargs") or trial.get("env_kwargs", {}))
    if trial.get("kappa") and trial.get("task") in zoo.MIXTURES:
        kwargs["kappa"] = trial["kappa"]
    return kwargs


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trial", type=Path, required=True, help="a run_grid.py trial (or segment) folder")
    parser.add_argument("--checkpoint", default="final", help="env step of a checkpoint, or 'final'")
    parser.add_argument("--episodes", type=int, default=3)
    parser.add_argument("--algo", default="ddpg")
    parser.add_argument("--wrapper-kwargs", nargs="*", default=[], metavar="KEY=VALUE")
    parser.add_argument(
        "--env-kwargs", nargs="*", default=[], metavar="KEY=VALUE", help="env constructor arguments (over the trial's)"
    )
    parser.add_argument("--actions", action="store_true", help="also print the share of saturated actions")
    parser.add_argument("--task-from", type=Path, default=None, help="a trial whose task (env and wrappers) to run on")
    parser.add_argument("--summary", action="store_true", help="print only success and plan progress over episodes")
    parser.add_argument("--task", default=None, help="an sb3_plan.zoo task to run on (its planned entry)")
    parser.add_argument(
        "--carry", default="", metavar="SPEC", help="the entity spec to carry the agent by (fetch_blocks)"
    )
    parser.add_argument(
        "--add-wrapper",
        action="append",
        default=[],
        metavar="NAME",
        help="one more env wrapper, after the task's (a name, or a YAML mapping of a name to its arguments)",
    )
    parser.add_argument(
        "--positions", type=int, default=0, metavar="N", help="also print the slots, subgoal and action every N steps"
    )
    parser.add_argument(
        "--atoms", action="store_true", help="also print S, the action and G_sub wherever S or the action changed"
    )
    parser.add_argument(
        "--progress-skipping", default="", metavar="PATTERN",
        help="also count plan progress without the actions whose names PATTERN matches (re.match: lift_from_)",
    )  # fmt: skip
    parser.add_argument(
        "--target-actor", action="store_true", help="act with the target actor (DDPG, TD3) instead of the saved actor"
    )
    parser.add_argument("--zero-actions", action="store_true", help="send zero actions instead of the agent's")
    parser.add_argument(
        "--kappa", type=float, default=None, help="run at this observation noise instead of the trial's (0.04: 4 %%)"
    )
    parser.add_argument(
        "--final-gap", action="store_true", help="also count the episodes that end with the plan done but no success"
    )
    parser.add_argument(
        "--split", nargs=3, metavar=("SLOT", "AXIS", "VALUE"),
        help="also count success and plan progress apart for the episodes whose SLOT starts below VALUE on AXIS "
        "(0, 1, ... of the slot) and for the rest: where in the workspace the agent fails",
    )  # fmt: skip
    args = parser.parse_args()
    if args.task and args.task_from:
        parser.error("--task and --task-from name the same thing; give one")

    if args.task:
        task, entry = args.task, zoo.hyperparams(args.algo)[args.task]
    else:
        task_trial = args.task_from or args.trial
        task, entry = next(iter(yaml.safe_load((task_trial / "config.yml").read_text()).items()))
    try:
        override_planner_kwargs(entry, parse_key_values(args.wrapper_kwargs), f"{task}'s config")
    except ValueError as error:
        parser.error(str(error))
    added = [yaml.safe_load(wrapper) for wrapper in args.add_wrapper]  # a name, or a mapping of it to its arguments
    entry["env_wrapper"] = [*entry.get("env_wrapper", []), *added]
    env_kwargs = {} if args.task else trial_env_kwargs(args.task_from or args.trial)
    env_kwargs.update(parse_key_values(args.env_kwargs, "--env-kwargs"))
    if args.kappa is not None:
        if task in zoo.MIXTURES:
            env_kwargs["kappa"] = args.kappa
        elif not set_noise_kappa(entry, args.kappa):
            parser.error(f"--kappa: {task}'s config has no {zoo.NOISE} to give it to")
    wrap = get_wrapper_class(entry)
    gym.register_envs(__import__("gymnasium_robotics"))
    model_path, stats_path = checkpoint_files(args.trial, args.checkpoint)

    def make():
        return wrap(gym.make(task, **env_kwargs))

    if args.carry:
        model, venv = load_carried(args.algo, model_path, stats_path, make, args.carry)
    else:
        model, venv = load_normalised(args.algo, model_path, stats_path, make)
    if args.target_actor:
        try:
            act_with_target_actor(model)
        except ValueError as error:
            parser.error(str(error))

    if args.split:
        split_slot, split_value = args.split[0], float(args.split[2])
        layout = active_planner(venv).layout
        try:
            split_at = np.arange(layout.dim)[layout.index(split_slot)][int(args.split[1])]
        except (KeyError, ValueError, IndexError) as error:
            parser.error(f"--split {' '.join(args.split)}: {error}")
    successes, progress, progress_without, started_at, gaps = [], [], [], [], []
    below = []  # per episode with --split: whether its SLOT started below VALUE on AXIS
    plan_done = []  # per episode: whether its last step left no plan step (the planner's goal reached)
    for episode in range(args.episodes):
        venv.seed(episode)
        obs, steps, actions, done = venv.reset(), [], [], [False]
        reset_info = venv.venv.reset_infos[0]  # the DummyVecEnv's (VecNormalize keeps none)
        if args.split:
            below.append(venv.get_original_obs()["achieved_goal"][0][split_at] < split_value)
        if reset_info.get("scripted_steps"):  # a ScriptedStartWrapper's start: where the script left it
            started_at.append((episode, reset_info["plan_progress"]))
        lengths = []  # plan lengths without the skipped actions, from each state the episode was in
        atoms, seen = [], None
        while not done[0]:
            action, _ = model.predict(obs, deterministic=True)
            if args.zero_actions:
                action = np.zeros_like(action)
            actions.append(action[0])
            if args.final_gap:  # the final goal is gone with the reset after the last step
                final_goal = active_planner(venv).final_goal.copy()
            if args.progress_skipping:  # the state the agent acts in (the reset's, then each step's)
                lengths.append(plan_length_without(active_planner(venv), args.progress_skipping))
            obs, reward, done, infos = venv.step(action)
            info = infos[0]
            switched = "*" if info["subgoal_switched"] else ""
            planner = active_planner(venv)
            if args.atoms and (planner.abstract_state, planner.plan.action) != seen:
                seen = planner.abstract_state, planner.plan.action
                atoms.append(
                    f"  {len(steps)} S: {sorted(seen[0])} | action: {seen[1] or 'final goal'} "
                    f"| G_sub: {sorted(planner.plan.sub_state)}"
                )
            steps.append(f"{len(steps)}:{planner.next_action or 'final goal'}|{int(reward[0])}{switched}")
            if args.positions and (len(steps) - 1) % args.positions == 0:
                raw = {key: np.round(value[0], 2).tolist() for key, value in venv.get_original_obs().items()}
                steps[-1] += (
                    f"[at {raw['achieved_goal']} sub {raw['desired_goal']} a {np.round(action[0], 2).tolist()}]"
                )
        successes.append(info["is_success"])
        progress.append(info["plan_progress"])
        plan_done.append(info["plan_length"] == 0)
        if args.final_gap and plan_done[-1] and not info["is_success"]:
            layout = active_planner(venv).layout
            end = venv.unnormalize_obs(info["terminal_observation"])["achieved_goal"][: layout.dim]
            gaps.append(layout.slot_distances(end, final_goal))
        if lengths:  # the last step's state is gone with the reset: at the goal, no step is left
            found = [n for n in lengths if n >= 0] + ([0] if info["is_success"] else [])
            progress_without.append(max(found[0] - min(found), 0) if found else 0)
        if args.summary:
            continue
        print(
            f"episode {episode}: success {info['is_success']:.0f}, subgoals reached {info['subgoals_reached']}, "
            f"plan progress {info['plan_progress']}"
        )
        if args.actions:  # a saturated actor (|a| at the bounds) is stuck, whatever the subgoal
            saturated = np.mean(np.abs(np.array(actions)) > 0.99, axis=0)
            print("  saturated share per action dimension: " + " ".join(f"{x:.2f}" for x in saturated))
        print("  " + " ".join(steps))
        for line in atoms:
            print(line)
    episodes_by_progress = np.bincount(np.array(progress, dtype=int))
    print(
        f"{task}: success {np.mean(successes):.0%} over {args.episodes} episodes (seeds 0-{args.episodes - 1}); "
        f"episodes by plan progress 0, 1, ...: {episodes_by_progress.tolist()}"
    )
    if started_at:
        begun = np.array([start for _, start in started_at], dtype=int)
        advanced = sum(progress[episode] > start for episode, start in started_at)  # plan progress never falls
        solved = np.bincount(begun, weights=[successes[episode] for episode, _ in started_at]).astype(int)
        print(
            f"{len(started_at)} episodes started along a scripted run; by the plan progress they started at "
            f"0, 1, ...: {np.bincount(begun).tolist()}; {advanced} of them went further; "
            f"successes by the progress they started at: {solved.tolist()}"
        )
    if args.final_gap:
        done_count, solved = sum(plan_done), sum(s for s, d in zip(successes, plan_done) if d)
        names = active_planner(venv).layout.names
        medians = ", ".join(f"{n} {d:.3f}" for n, d in zip(names, np.median(gaps, axis=0))) if gaps else "none"
        print(
            f"{done_count} episodes ended with the plan done, {solved:.0f} of them the env's success; where it was "
            f"missed ({len(gaps)}), each slot's median distance to the final goal at the end (m): {medians}"
        )
    if args.split:
        for name, side in (("below", True), ("at or above", False)):
            chosen = [i for i, b in enumerate(below) if b == side]
            line = f"{split_slot} starting {name} {split_value:g} on axis {args.split[1]}: {len(chosen)} episodes"
            if chosen:
                counts = np.bincount(np.array([progress[i] for i in chosen], dtype=int)).tolist()
                line += f", success {np.mean([successes[i] for i in chosen]):.0%}; by plan progress 0, 1, ...: {counts}"
            print(line)
    if progress_without:
        by_progress = np.bincount(np.array(progress_without, dtype=int)).tolist()
        print(
            f"plan progress without the {args.progress_skipping} actions: mean {np.mean(progress_without):.2f}; "
            f"episodes by it 0, 1, ...: {by_progress}"
        )


def plan_length_without(planner: PlannerSubgoalWrapper, pattern: str) -> int:
    """How many actions of a plan from the planner's latest state to its goal ``pattern`` does not
    match (``re.match``; -1 without a plan)."""
    plan = planner.planner.plan(planner.abstract_state, planner.goal_atoms)
    return -1 if plan is None else sum(not re.match(pattern, name) for name in plan.actions)


if __name__ == "__main__":
    main()
