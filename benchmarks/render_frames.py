"""Render one frame of each env through PlannerSubgoalWrapper (goal and subgoal markers) to docs/frames/,
or with --gif ENV one whole scripted episode of ENV as an animated GIF.

MUJOCO_GL=egl python benchmarks/render_frames.py --steps 25
MUJOCO_GL=egl python benchmarks/render_frames.py --gif sb3_plan/FetchStack3-v0 --every 3 --size 240
"""

from __future__ import annotations

import argparse
from pathlib import Path

import gymnasium as gym
import gymnasium_robotics
import numpy as np
from PIL import Image

import sb3_plan  # noqa: F401  (registers the sb3_plan/ envs)
import sb3_plan.domains
from sb3_plan.controllers import CONTROLLERS
from sb3_plan.envs import PAIRED_DOMAINS
from sb3_plan.wrappers import PlannerSubgoalWrapper

ENVS = list(PAIRED_DOMAINS)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=25, help="scripted steps before the frame is taken")
    parser.add_argument("--out", default="docs/frames")
    parser.add_argument("--gif", default=None, metavar="ENV", help="record one scripted episode of ENV instead")
    parser.add_argument("--every", type=int, default=2, help="--gif: keep every N-th frame")
    parser.add_argument("--size", type=int, default=240, help="--gif: frame width and height (pixels)")
    args = parser.parse_args()
    gym.register_envs(gymnasium_robotics)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    if args.gif:
        print(record_episode(args.gif, out, args.every, args.size))
        return
    for env_id in ENVS:
        env = PlannerSubgoalWrapper(gym.make(env_id, render_mode="rgb_array"), sb3_plan.domains.for_env(env_id))
        obs, _ = env.reset(seed=1)
        act = CONTROLLERS.get(env_id, lambda o: np.zeros(env.action_space.shape, dtype=np.float32))  # the ant: none
        for _ in range(args.steps):
            obs, *_ = env.step(act(obs))
        path = out / f"{env_id.split('/')[-1]}.png"
        Image.fromarray(env.render()).save(path)
        print(path, "next action:", env.next_action)
        env.close()


def record_episode(env_id: str, out: Path, every: int, size: int, seed: int = 1) -> Path:
    """One scripted episode (seed 1) through the wrapper, every ``every``-th frame, as a looping GIF."""
    env = PlannerSubgoalWrapper(gym.make(env_id, render_mode="rgb_array"), sb3_plan.domains.for_env(env_id))
    obs, _ = env.reset(seed=seed)
    frames, done, t = [], False, 0
    while not done:
        if t % every == 0:
            frames.append(Image.fromarray(env.render()).resize((size, size), Image.LANCZOS))
        obs, _, terminated, truncated, info = env.step(CONTROLLERS[env_id](obs))
        done, t = terminated or truncated, t + 1
    env.close()
    path = out / f"{env_id.split('/')[-1]}_scripted.gif"
    frames[0].save(path, save_all=True, append_images=frames[1:], duration=80 * every, loop=0, optimize=True)
    print(f"{t} steps, success {info['is_success']:.0f}, plan steps done {info['plan_progress']}")
    return path


if __name__ == "__main__":
    main()
