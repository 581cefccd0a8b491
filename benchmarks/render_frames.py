"""Render one frame of each env through PlannerSubgoalWrapper (goal and subgoal markers) to docs/frames/.

MUJOCO_GL=egl python benchmarks/render_frames.py --steps 25
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import gymnasium as gym
import gymnasium_robotics
import numpy as np
from PIL import Image

import sb3_plan  # noqa: F401  (registers the sb3_plan/ envs)
import sb3_plan.domains
from sb3_plan.envs import PAIRED_DOMAINS
from sb3_plan.wrappers import PlannerSubgoalWrapper

sys.path.insert(0, str(Path(__file__).parent))
from controllers import CONTROLLERS  # noqa: E402

ENVS = list(PAIRED_DOMAINS)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=25, help="scripted steps before the frame is taken")
    parser.add_argument("--out", default="docs/frames")
    args = parser.parse_args()
    gym.register_envs(gymnasium_robotics)
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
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


if __name__ == "__main__":
    main()
