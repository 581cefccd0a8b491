import os
import warnings

os.environ.setdefault("MUJOCO_GL", "egl")  # headless rendering

import gymnasium as gym  # noqa: E402
import gymnasium_robotics  # noqa: E402
import pytest  # noqa: E402

from sb3_plan.domains import blocks  # noqa: E402
from sb3_plan.wrappers import PlannerSubgoalWrapper  # noqa: E402

warnings.filterwarnings("ignore", message=".*Adroit.*")
gym.register_envs(gymnasium_robotics)


def make_pick_and_place(**kwargs) -> PlannerSubgoalWrapper:
    return PlannerSubgoalWrapper(gym.make("FetchPickAndPlace-v4"), blocks.domain(n_blocks=1), **kwargs)


@pytest.fixture
def pick_and_place():
    env = make_pick_and_place()
    yield env
    env.close()
