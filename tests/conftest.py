import warnings

import gymnasium as gym
import gymnasium_robotics
import pytest

from sb3_plan.domains import blocks
from sb3_plan.wrappers import PlannerSubgoalWrapper

warnings.filterwarnings("ignore", message=".*Adroit.*")
gym.register_envs(gymnasium_robotics)


def make_pick_and_place(**kwargs) -> PlannerSubgoalWrapper:
    return PlannerSubgoalWrapper(gym.make("FetchPickAndPlace-v4"), blocks.domain(n_blocks=1), **kwargs)


@pytest.fixture
def pick_and_place():
    env = make_pick_and_place()
    yield env
    env.close()
