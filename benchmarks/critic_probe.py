"""How a trained agent's critic ranks the actions along its own episodes, against a scripted controller.

    python benchmarks/critic_probe.py --trial runs/grid/sb3_plan_PointFourRooms-v0/ddpg-planned+g98/kappa0/seed1 \\
        --checkpoint 50000 --episodes 6

Runs the agent's deterministic episodes through the trial's evaluation task (as ``trace_episode.py``
builds it) and, every ``--every`` steps where the subgoal is not reached, evaluates the critic on a
grid of actions (``--levels`` per action dimension) at the visited state. It prints, over the
probed states: the best Q, the action gap (best minus worst Q over the grid), and where the task's
scripted controller (``sb3_plan.controllers``, which solves every task from the wrapper's subgoals)
ranks: the share of grid actions its action beats. A critic that ranks the controller's action low
while the agent fails has learnt the wrong action ordering; a gap that is small beside the Q values
is easily outweighed by the critic's error. ``--summary FILE...`` prints earlier results instead,
with the rank correlation (Spearman) of success and the controller's rank over them. ``--task TASK
--carry SPEC`` probes an object-centric agent on another object count's task (its planned zoo entry),
as ``trace_episode.py --carry`` runs it.
"""

from __future__ import annotations

import argparse
import itertools
import json
from pathlib import Path

import gymnasium as gym
import numpy as np
import torch as th
import yaml
from rl_zoo3.utils import get_wrapper_class
from stable_baselines3.common.vec_env import VecNormalize
from trace_episode import checkpoint_files, load_carried, load_normalised, trial_env_kwargs, trial_record

import sb3_plan  # noqa: F401  (registers the sb3_plan/ envs)
from sb3_plan import zoo
from sb3_plan.controllers import CONTROLLERS


def action_grid(dim: int, levels: int) -> np.ndarray:
    axis = np.linspace(-1.0, 1.0, levels, dtype=np.float32)
    return np.array(list(itertools.product(axis, repeat=dim)), dtype=np.float32)


def q_values(model, obs: dict[str, np.ndarray], actions: np.ndarray) -> np.ndarray:
    """The first critic's Q of each action at one normalised observation (a batch of one)."""
    tensors, _ = model.policy.obs_to_tensor({k: np.repeat(v, len(actions), axis=0) for k, v in obs.items()})
    with th.no_grad():
        return model.critic(tensors, th.as_tensor(actions))[0].cpu().numpy().ravel()


def probe(model, venv: VecNormalize, controller, episodes: int, every: int, levels: int) -> dict:
    grid = action_grid(venv.action_space.shape[0], levels)
    env = venv.venv.envs[0]
    best, gap, beats, successes = [], [], [], []
    for episode in range(episodes):
        venv.seed(episode)
        obs, done, t, info = venv.reset(), [False], 0, {}
        while not done[0]:
            action, _ = model.predict(obs, deterministic=True)
            raw = {k: v[0] for k, v in venv.get_original_obs().items()}
            if t % every == 0 and env.compute_reward(raw["achieved_goal"], raw["desired_goal"], None) < 0:
                q = q_values(model, obs, grid)
                scripted = q_values(model, obs, controller(raw)[None].astype(np.float32))[0]
                best.append(q.max())
                gap.append(q.max() - q.min())
                beats.append(float(np.mean(q < scripted)))
            obs, _, done, infos = venv.step(action)
            info, t = infos[0], t + 1
        successes.append(float(info.get("is_success", 0.0)))
    best, gap, beats = map(np.array, (best, gap, beats))
    return {
        "episodes": episodes,
        "states": len(best),
        "success": float(np.mean(successes)),
        "best_q_median": float(np.median(best)),
        "action_gap_median": float(np.median(gap)),
        "action_gap_p10_p90": [float(np.percentile(gap, 10)), float(np.percentile(gap, 90))],
        "gap_over_abs_q_median": float(np.median(gap / np.maximum(np.abs(best), 1e-6))),
        "controller_beats_median": float(np.median(beats)),
        "controller_in_worse_half": float(np.mean(beats < 0.5)),
    }


def ranks(values: list[float]) -> np.ndarray:
    """Ranks from 1, ties given their mean rank (as Spearman's coefficient takes them)."""
    values = np.asarray(values, dtype=float)
    order = values.argsort(kind="stable")
    ranked = np.empty(len(values))
    ranked[order] = np.arange(1, len(values) + 1)
    for value in np.unique(values):
        ranked[values == value] = ranked[values == value].mean()
    return ranked


def summary(files: list[Path]) -> str:
    results = [json.loads(f.read_text()) for f in files]
    lines = [
        f"{Path(r['trial']).parts[-3]} {Path(r['trial']).name} {r['checkpoint']}"
        f"{' on ' + r['task'] if 'task' in r else ''}: success {r['success']:.2f}, "
        f"controller beats {r['controller_beats_median']:.2f} of the grid, gap/|Q| {r['gap_over_abs_q_median']:.3f}"
        for r in results
    ]
    success, beats = ranks([r["success"] for r in results]), ranks([r["controller_beats_median"] for r in results])
    if success.std() > 0 and beats.std() > 0:  # else the correlation is undefined
        rho = np.corrcoef(success, beats)[0, 1]
        lines.append(f"Spearman's rank correlation of success and the controller's rank over {len(results)}: {rho:.2f}")
    return "\n".join(lines)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trial", type=Path, help="a run_grid.py trial (or segment) folder")
    parser.add_argument("--summary", type=Path, nargs="+", metavar="FILE", help="print these results (--out files)")
    parser.add_argument("--checkpoint", default="final", help="env step of a checkpoint, or 'final'")
    parser.add_argument("--episodes", type=int, default=6)
    parser.add_argument("--every", type=int, default=10, help="probe every N-th step")
    parser.add_argument("--levels", type=int, default=11, help="grid values per action dimension")
    parser.add_argument("--out", type=Path, default=None, help="also write the result here as JSON")
    parser.add_argument("--task", default=None, help="an sb3_plan.zoo task to probe on (with --carry)")
    parser.add_argument("--carry", default="", metavar="SPEC", help="the entity spec to carry the agent by")
    args = parser.parse_args()
    if args.summary:
        print(summary(args.summary))
        return
    if args.trial is None:
        parser.error("give --trial (or --summary FILE...)")
    if bool(args.task) != bool(args.carry):
        parser.error("--task and --carry go together: the task of another object count, and how to carry the agent")
    algo = trial_record(args.trial).get("algo", "ddpg")
    if args.task:
        task, entry, env_kwargs = args.task, zoo.hyperparams(algo)[args.task], {}
    else:
        task, entry = next(iter(yaml.safe_load((args.trial / "config.yml").read_text()).items()))
        env_kwargs = trial_env_kwargs(args.trial)
    if task not in CONTROLLERS:
        parser.error(f"no scripted controller for {task}; known: {sorted(CONTROLLERS)}")
    gym.register_envs(__import__("gymnasium_robotics"))
    wrap = get_wrapper_class(entry)
    model_path, stats_path = checkpoint_files(args.trial, args.checkpoint)
    make = lambda: wrap(gym.make(task, **env_kwargs))  # noqa: E731
    if args.carry:
        model, venv = load_carried(algo, model_path, stats_path, make, args.carry)
    else:
        model, venv = load_normalised(algo, model_path, stats_path, make)
    result = {"trial": str(args.trial), "checkpoint": args.checkpoint, "task": task}
    result |= probe(model, venv, CONTROLLERS[task], args.episodes, args.every, args.levels)
    print(json.dumps(result, indent=1))
    if args.out:
        args.out.parent.mkdir(parents=True, exist_ok=True)
        args.out.write_text(json.dumps(result, indent=1) + "\n")


if __name__ == "__main__":
    main()
