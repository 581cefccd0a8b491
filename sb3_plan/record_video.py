"""``python -m sb3_plan.record_video``: rl-zoo3's ``record_video`` with gymnasium-robotics' and
sb3-plan's envs registered (rl-zoo3's own has no ``--gym-packages``); the arguments are its own.

    MUJOCO_GL=egl python -m sb3_plan.record_video --algo ddpg --env FetchPickAndPlace-v4 -f logs/ -n 500
"""

import runpy

import gymnasium as gym
import gymnasium_robotics

import sb3_plan  # noqa: F401  (registers the sb3_plan/ envs)

gym.register_envs(gymnasium_robotics)

if __name__ == "__main__":
    runpy.run_module("rl_zoo3.record_video", run_name="__main__")
