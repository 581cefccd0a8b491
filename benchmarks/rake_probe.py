"""Does a FetchToolUse agent hold the rake where its plan moves the rake, and does its critic care?

    python benchmarks/rake_probe.py --trial runs/grid/sb3_plan_FetchToolUse-v0/<variant>/kappa0/seed0 \\
        --checkpoint 140000 --episodes 5 [--scripted-starts 60]

Runs the agent's deterministic episodes on the trial's evaluation task (``--scripted-starts N``: each
started after 1 to N steps of the scripted rake controller, as ``ScriptedStartWrapper`` does). At
each step whose subgoal moves the rake (:data:`RAKE_ACTIONS`) it
asks the first critic for the Q of the actor's action, of the same action with the fingers closing
(-1) and opening (+1), and of the scripted controller's action (which closes and drags). It prints,
per plan action: the steps, those Q values, the share of steps where the controller's Q is above the
actor's, the actor's mean finger command and the mean finger opening (m; the handle is 3.2 cm wide,
10 cm is open).

``--steps`` prints every step from the first grasp on instead: the plan action, the two finger joints
and their sum, the gripper's offset from the rake's grasp point, the rake tip's xy and its subgoal's,
and the action.

``--losses`` counts, over the episodes, every time the plan falls back from a rake step to the reach
or the grasp, by the atom that went: the fingers left the handle's width (``(holding rake)`` alone)
or the gripper left the grasp point (``(gripper_at rake)``, by the axis it left along most). Fingers
that opened are told apart by the last finger command: opened by it, or pushed open by the handle
while it closed them (behind a ``GripperLatchWrapper``, the switch's state).
``--noise STD`` adds DDPG's Gaussian exploration noise to the actor's actions (0.2 in training).
``--target-actor`` acts with DDPG's target actor instead of the saved one (``trace_episode.py``'s).

``--goal-sensitivity`` asks how the actor's arm command follows its subgoal: under the reach and the
rake steps, how much the action's x (y) changes when the subgoal's gripper, rake, or both move 20 cm
along x (y). A proportional controller of gain k toward the slots changes it by 0.2 k (the scripted
one's gain is 8, so up to the action's bound); one that ignores them, by 0.

``--commands`` needs no agent: after the scripted controller's grasp, it holds each of a few finger
commands for 8 steps (the arm's part the controller's) and prints the opening after each step.
``--sweeps N`` needs none either: on N starts, whether the rake's head meets the block when its tip
is dragged straight to the point behind the block, and along the two legs of the detour
(``tool_use.domain(detour=0.2)``). ``--press`` needs none: after the grasp, with the fingers
switched closed, it holds a drag sideways and forward, each with and without the arm pressing down,
and prints how far the rake moved and the finger joints.

``--buffer PKL`` reads a saved replay buffer instead (``checkpoints/rl_model_replay_buffer_*``): how
often the rake moved in a transition, and how often it moved with the fingers closed to the handle's width or less,
how long they stayed closed, and how many of those held moves went toward the subgoal's rake tip.
"""

from __future__ import annotations

import argparse
import pickle
from collections import Counter, defaultdict
from pathlib import Path

import gymnasium as gym
import numpy as np
import yaml
from critic_probe import q_values
from trace_episode import act_with_target_actor, active_planner, load_trial_agent

import sb3_plan  # noqa: F401  (registers the sb3_plan/ envs)
from sb3_plan.controllers import fetch_rake
from sb3_plan.domains import tool_use
from sb3_plan.envs.fetch_tool_use import GRASP_OFFSET, HEAD_HALF, OPENING_HOLD, OPENING_OBSERVED, behind
from sb3_plan.wrappers import GripperLatchWrapper, PlannerSubgoalWrapper

RAKE_ACTIONS = ("move_rake_past_obj", "move_rake_at_obj", "move_obj_to_target_by_rake")
"""The plan actions that move the held rake (the first only in the domain with ``detour``); with
``pull_step`` the legs of the pull (``move_obj_within_<cm>_by_rake``) too: :func:`moves_rake`."""
FINGERS = slice(12, 14)  # FetchToolUse's observation: the two finger joints
RAKE_XY = slice(3, 5)  # and the rake tip's x, y
CLOSED = 0.045  # a finger opening below this is closed to the 3.2 cm handle's width or less (m)


def moves_rake(step: str | None) -> bool:
    """Whether a plan action moves the held rake: one of :data:`RAKE_ACTIONS` or a leg of the pull."""
    return step in RAKE_ACTIONS or tool_use.leg_radius(step) is not None


def table_steps(found, first: tuple[str, ...] = ()) -> list[str]:
    """The rows of a table by plan action: ``first``, then :data:`RAKE_ACTIONS` with the legs of the
    pull among ``found`` (the farthest first) before the last leg, the pull to the target."""
    legs = sorted({step for step in found if tool_use.leg_radius(step) is not None}, key=tool_use.leg_radius)[::-1]
    return [*first, *RAKE_ACTIONS[:-1], *legs, RAKE_ACTIONS[-1]]


def probe(model, venv, episodes: int) -> dict[str, np.ndarray]:
    """Per rake-moving plan action, one row per step: Q of the actor's action, of it closing, of it
    opening, of the controller's action; the actor's finger command; the finger opening."""
    rows = defaultdict(list)
    for _, _, obs, action, step in agent_steps(model, venv, episodes):
        if moves_rake(step):
            raw = {key: value[0] for key, value in venv.get_original_obs().items()}
            closing, opening = action.copy(), action.copy()
            closing[0, 3], opening[0, 3] = -1.0, 1.0
            candidates = np.concatenate([action, closing, opening, fetch_rake(raw)[None]])
            q = q_values(model, obs, candidates)
            rows[step].append([*q, action[0, 3], raw["observation"][FINGERS].sum()])
    return {step: np.array(found) for step, found in rows.items()}


def agent_steps(model, venv, episodes: int):
    """The agent's deterministic episodes (seeds 0..episodes-1), one step at a time: yields
    ``(episode, t, obs, action, plan action)`` before the action is taken."""
    for episode in range(episodes):
        venv.seed(episode)
        obs, done, t = venv.reset(), [False], 0
        while not done[0]:
            action, _ = model.predict(obs, deterministic=True)
            yield episode, t, obs, action, active_planner(venv).next_action
            obs, _, done, _ = venv.step(action)
            t += 1


def step_trace(model, venv, episodes: int) -> list[str]:
    """One line per step once the plan first grasps or moves the rake (:func:`moves_rake`)."""
    lines, held_in = [], set()
    for episode, t, _, action, step in agent_steps(model, venv, episodes):
        if step == "grasp_rake" or moves_rake(step):
            held_in.add(episode)
        if episode in held_in:
            raw = {key: value[0] for key, value in venv.get_original_obs().items()}
            fingers, achieved = raw["observation"][FINGERS], raw["achieved_goal"]
            offset = achieved[:3] - (achieved[3:6] + GRASP_OFFSET)
            lines.append(
                f"{episode} {t:3d} {step or 'final goal':26s} joints {fingers[0]:.4f} {fingers[1]:.4f} "
                f"sum {fingers.sum():.4f} | grip - grasp {np.round(offset, 3)} ({np.linalg.norm(offset):.3f}) "
                f"| rake xy {np.round(achieved[3:5], 3)} (subgoal {np.round(raw['desired_goal'][3:5], 3)}) "
                f"| action {np.round(action[0], 2)}"
            )
    return lines


def hold_losses(model, venv, episodes: int, noise: float = 0.0) -> tuple[Counter, int]:
    """Why the plan fell back from a rake step (:func:`moves_rake`), counted; and the steps spent in them.
    ``noise``: the std of Gaussian noise added to the actor's actions, as DDPG explores in training."""
    losses, rake_steps, rng = Counter(), 0, np.random.default_rng(0)
    for episode in range(episodes):
        venv.seed(episode)
        obs, done, before, closed = venv.reset(), [False], None, False
        while not done[0]:
            planner = active_planner(venv)
            if moves_rake(before) and planner.next_action in ("move_gripper_to_rake", "grasp_rake"):
                if "(gripper_at rake)" in planner.state:
                    opening = venv.get_original_obs()["observation"][0, OPENING_OBSERVED]
                    if opening < OPENING_HOLD:
                        losses["the fingers closed below the handle's width"] += 1
                    else:
                        how = "pushed open while commanded closed" if closed else "opened, commanded open"
                        losses[f"the fingers {how}, past the handle's width"] += 1
                else:
                    achieved = venv.get_original_obs()["achieved_goal"][0]
                    offset = achieved[:3] - (achieved[3:6] + GRASP_OFFSET)
                    losses[f"the gripper left the grasp point, most along {'xyz'[np.argmax(np.abs(offset))]}"] += 1
            before = planner.next_action
            rake_steps += moves_rake(before)
            action, _ = model.predict(obs, deterministic=True)
            if noise:
                action = np.clip(action + rng.normal(0.0, noise, action.shape), -1.0, 1.0)
            obs, _, done, _ = venv.step(action)
            closed = fingers_commanded_closed(venv, action[0])
    return losses, rake_steps


def fingers_commanded_closed(venv, action: np.ndarray) -> bool:
    """Whether the last step's finger command closed the fingers: the switch's state behind a
    :class:`GripperLatchWrapper`, else the sign of the action's finger entry."""
    env = venv.venv.envs[0]
    while isinstance(env, gym.Wrapper):
        if isinstance(env, GripperLatchWrapper):
            return env.closed
        env = env.env
    return bool(action[-1] < 0)


GOAL_SLOTS = {"gripper": (0, 1), "rake": (3, 4), "gripper and rake": (0, 1, 3, 4)}
"""The subgoal's x, y entries that ``--goal-sensitivity`` moves (the grasp domain's goal vector)."""


def goal_sensitivity(model, venv, episodes: int, shift: float = 0.1) -> dict:
    """How the actor's arm command follows its subgoal: at each step under the reach or a rake step
    (:func:`moves_rake`), the change of the action's x (y) when the subgoal's slots of
    :data:`GOAL_SLOTS` move ``shift`` along x (y) less when they move ``-shift``; mean per
    (plan action, slots, axis). A controller that steers toward the slots answers with a positive
    change (``2 * shift`` times its gain, short of the action's bound), one that ignores them with 0."""
    found = defaultdict(list)
    for *_, step in agent_steps(model, venv, episodes):
        if step == "move_gripper_to_rake" or moves_rake(step):
            raw = venv.get_original_obs()
            for slots, entries in GOAL_SLOTS.items():
                for axis in (0, 1):
                    moved = []
                    for sign in (1.0, -1.0):
                        shifted = {key: value.copy() for key, value in raw.items()}
                        for entry in entries:
                            if entry % 3 == axis:
                                shifted["desired_goal"][0, entry] += sign * shift
                        moved.append(model.predict(venv.normalize_obs(shifted), deterministic=True)[0][0, axis])
                    found[(step, slots, "xy"[axis])].append(moved[0] - moved[1])
    return {key: float(np.mean(values)) for key, values in found.items()}


COMMANDS = (-1.0, -0.5, -0.1, -0.03, 0.0, 0.03, 0.1, 0.26)


def scripted_grasp(latch: bool = False) -> tuple[PlannerSubgoalWrapper, dict]:
    """FetchToolUse (grasp domain; ``latch``: behind a ``GripperLatchWrapper``) with the rake just
    grasped by the scripted controller, and its observation."""
    env = gym.make("sb3_plan/FetchToolUse-v0")
    env = PlannerSubgoalWrapper(GripperLatchWrapper(env) if latch else env, domain_kwargs={"grasp": True})
    obs, _ = env.reset(seed=0)
    while env.next_action in ("move_gripper_to_rake", "grasp_rake"):
        obs, *_ = env.step(fetch_rake(obs))
    return env, obs


def finger_commands(steps: int = 8) -> list[str]:
    """The fingers' opening (m) after each of ``steps`` steps of one command, from the scripted grasp."""
    lines = []
    for command in COMMANDS:
        env, obs = scripted_grasp()
        openings = []
        for _ in range(steps):
            action = fetch_rake(obs)
            action[3] = command
            obs, *_ = env.step(action)
            openings.append(obs["observation"][OPENING_OBSERVED])
        lines.append(f"command {command:+.2f}: opening " + " ".join(f"{o:.4f}" for o in openings))
    return lines


DRAGS = {"sideways": (0.05, 0.2, 0.0), "sideways, pressing down": (0.05, 0.2, -0.55), "forward": (0.2, 0.0, 0.0),
         "forward, pressing down": (0.2, 0.0, -0.55)}  # fmt: skip
"""Arm commands held by ``--press`` (xyz; -0.55 down is what the session-26 agents did at 40k)."""


def pressed_drags(steps: int = 10) -> list[str]:
    """After the scripted grasp, each of :data:`DRAGS` held for ``steps`` steps with the fingers
    switched closed: how far the rake moved, and the finger joints after each step."""
    lines = []
    for name, arm in DRAGS.items():
        env, obs = scripted_grasp(latch=True)
        start, joints = obs["achieved_goal"][3:5].copy(), []
        for _ in range(steps):
            obs, *_ = env.step(np.array([*arm, 0.0]))  # 0 keeps the switch closed
            joints.append("{:.3f}/{:.3f}".format(*obs["observation"][FINGERS]))
        moved = np.linalg.norm(obs["achieved_goal"][3:5] - start)
        lines.append(f"{name:24s} arm {arm}: rake moved {moved:.3f} m; joints " + " ".join(joints))
    return lines


def head_meets_block(start: np.ndarray, end: np.ndarray, block: np.ndarray, points: int = 200) -> bool:
    """Whether the rake's head, its tip dragged straight from ``start`` to ``end`` (xy), overlaps the block."""
    reach = HEAD_HALF[:2] + tool_use.BLOCK_HALF
    tips = np.linspace(start[:2], end[:2], points)
    return bool(np.any(np.all(np.abs(tips - block[:2]) < reach, axis=1)))


def straight_sweeps(starts: int, detour: float = 0.2) -> list[str]:
    """Over ``starts`` resets, how often a straight drag from the rake's start meets the block: to the
    point behind it, and along the two legs of ``tool_use.domain(detour=...)``'s route."""
    env = gym.make("sb3_plan/FetchToolUse-v0")
    met = defaultdict(int)
    for seed in range(starts):
        obs, _ = env.reset(seed=seed)
        rake, block = obs["achieved_goal"][3:6], obs["achieved_goal"][6:9]
        point_past, point_behind = tool_use.past(block, rake, detour), behind(block, rake)
        met["straight to the point behind the block"] += head_meets_block(rake, point_behind, block)
        met[f"to the point past it (detour {detour:g})"] += head_meets_block(rake, point_past, block)
        met["from there to the point behind it"] += head_meets_block(point_past, point_behind, block)
    return [f"{name}: the head meets the block on {count} of {starts} starts" for name, count in met.items()]


def buffer_moves(path: Path) -> str:
    """How often the rake moved (> 5 mm, > 1 cm) in a saved buffer's transitions, and with the fingers closed."""
    with open(path, "rb") as f:
        buffer = pickle.load(f)
    n = buffer.buffer_size if buffer.full else buffer.pos
    before, after = buffer.observations["observation"][:n, 0], buffer.next_observations["observation"][:n, 0]
    moved = np.linalg.norm(after[:, RAKE_XY] - before[:, RAKE_XY], axis=1)
    closed = before[:, FINGERS].sum(axis=1) < CLOSED
    runs = closed_runs(closed)
    return (
        f"{path}: {n} transitions; the rake moved > 5 mm in {np.mean(moved > 0.005):.1%}, > 1 cm in "
        f"{np.mean(moved > 0.01):.1%}; the fingers closed (< 4.5 cm) in {np.mean(closed):.1%}; the rake moved > 5 mm "
        f"with them closed in {np.mean((moved > 0.005) & closed):.1%}; closed {runs.mean():.1f} steps in a row on "
        f"average, and {runs[runs >= 20].sum() / max(runs.sum(), 1):.1%} of the closed steps in runs of 20 or more"
        + held_moves_toward_subgoal(buffer, n, (moved > 0.005) & closed)
    )


def held_moves_toward_subgoal(buffer, n: int, held_moves: np.ndarray) -> str:
    """Of the moves with the fingers closed whose subgoal's rake tip (the stored desired goal, before
    relabelling) lay beyond the rake's 8 cm tolerance: how many went toward it (cosine > 0.5)."""
    if "desired_goal" not in buffer.observations:
        return ""
    rake, target = buffer.observations["achieved_goal"][:n, 0, 3:5], buffer.observations["desired_goal"][:n, 0, 3:5]
    step = buffer.next_observations["achieved_goal"][:n, 0, 3:5] - rake
    wanted = target - rake
    far = held_moves & (np.linalg.norm(wanted, axis=1) > 0.08)
    cosine = (step * wanted).sum(axis=1) / (np.linalg.norm(step, axis=1) * np.linalg.norm(wanted, axis=1) + 1e-9)
    return (
        f"; of the {far.sum()} of those moves whose subgoal's rake lay more than 8 cm away, "
        f"{np.mean(cosine[far] > 0.5):.1%} went toward it, {np.mean(cosine[far] < -0.5):.1%} away from it"
    )


def closed_runs(closed: np.ndarray) -> np.ndarray:
    """The lengths of the runs of consecutive True in ``closed`` (the buffer's order: one env's steps)."""
    edges = np.diff(np.concatenate([[0], closed.astype(int), [0]]))
    return np.flatnonzero(edges == -1) - np.flatnonzero(edges == 1)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--trial", type=Path, help="a run_grid.py trial of FetchToolUse")
    parser.add_argument("--buffer", type=Path, nargs="+", metavar="PKL", help="read these saved replay buffers instead")
    parser.add_argument("--checkpoint", default="final")
    parser.add_argument("--episodes", type=int, default=5)
    parser.add_argument("--algo", default="ddpg")
    parser.add_argument("--scripted-starts", type=int, default=0, metavar="N", help="start after 1-N scripted steps")
    parser.add_argument("--steps", action="store_true", help="print every step from the first grasp on")
    parser.add_argument("--losses", action="store_true", help="count why the plan fell back from a rake step")
    parser.add_argument("--commands", action="store_true", help="the opening under each finger command (no agent)")
    parser.add_argument("--press", action="store_true", help="drags held with and without pressing down (no agent)")
    parser.add_argument(
        "--sweeps", type=int, metavar="N", help="on N starts, whether straight drags meet the block (no agent)"
    )
    parser.add_argument(
        "--goal-sensitivity", action="store_true", help="how the actor's arm command follows its subgoal's slots"
    )
    parser.add_argument("--noise", type=float, default=0.0, help="with --losses: Gaussian action noise (std)")
    parser.add_argument(
        "--add-wrapper", action="append", default=[], metavar="NAME",
        help="one more env wrapper, after the task's (a name, or a YAML mapping of a name to its arguments)",
    )  # fmt: skip
    parser.add_argument("--target-actor", action="store_true", help="act with the target actor (DDPG, TD3)")
    args = parser.parse_args()
    if args.sweeps:
        print("\n".join(straight_sweeps(args.sweeps)))
        return
    if args.commands or args.press:
        print("\n".join(finger_commands() if args.commands else pressed_drags()))
        return
    if args.buffer:
        for path in args.buffer:
            print(buffer_moves(path))
        return
    if args.trial is None:
        parser.error("give --trial (or --buffer)")
    scripted = {"controller": "fetch_rake", "max_steps": args.scripted_starts, "prob": 1.0}
    added = [{"sb3_plan.wrappers.ScriptedStartWrapper": scripted}] if args.scripted_starts else []
    added += [yaml.safe_load(wrapper) for wrapper in args.add_wrapper]
    task, _, model, venv = load_trial_agent(args.trial, args.checkpoint, args.algo, add_wrappers=added)
    if args.target_actor:
        try:
            act_with_target_actor(model)
        except ValueError as error:
            parser.error(str(error))
    starts = f", started after 1-{args.scripted_starts} scripted steps" if args.scripted_starts else ""
    print(f"{task}, {args.trial} at {args.checkpoint}: {args.episodes} episodes{starts}")
    if args.steps:
        print("\n".join(step_trace(model, venv, args.episodes)))
        return
    if args.losses:
        losses, rake_steps = hold_losses(model, venv, args.episodes, args.noise)
        fallbacks = sum(losses.values())
        print(f"{rake_steps} steps under a rake step (action noise {args.noise}); {fallbacks} fallbacks from one:")
        for reason, count in losses.most_common():
            print(f"  {count:4d}  {reason}")
        return
    if args.goal_sensitivity:
        found = goal_sensitivity(model, venv, args.episodes)
        print("| plan action | subgoal slots moved 20 cm | action x change (along x) | action y change (along y) |")
        print("| --- | --- | --- | --- |")
        for step in table_steps({key[0] for key in found}, first=("move_gripper_to_rake",)):
            for slots in GOAL_SLOTS:
                x, y = found.get((step, slots, "x")), found.get((step, slots, "y"))
                cells = " | ".join("-" if v is None else f"{v:+.3f}" for v in (x, y))
                print(f"| {step} | {slots} | {cells} |")
        return
    found = probe(model, venv, args.episodes)
    columns = "steps | Q actor | Q closing | Q opening | Q controller | controller above | finger command | opening"
    print(f"| plan action | {columns} |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    for step in table_steps(found):
        if step not in found:
            print(f"| {step} | 0 | - | - | - | - | - | - | - |")
            continue
        rows = found[step]
        means = rows.mean(axis=0)
        above = np.mean(rows[:, 3] > rows[:, 0])  # the steps where the critic prefers the controller's action
        q_means = " | ".join(f"{x:.2f}" for x in means[:4])
        print(f"| {step} | {len(rows)} | {q_means} | {above:.0%} | {means[4]:.2f} | {means[5]:.3f} |")


if __name__ == "__main__":
    main()
