import gymnasium as gym
import numpy as np
import pytest

import sb3_plan  # noqa: F401
from sb3_plan.wrappers import GripperLatchWrapper


class RecordingEnv(gym.Env):
    """Records the actions it is given."""

    action_space = gym.spaces.Box(-1.0, 1.0, (4,), np.float32)
    observation_space = gym.spaces.Box(-1.0, 1.0, (1,), np.float32)

    def __init__(self):
        self.actions = []

    def reset(self, *, seed=None, options=None):
        return np.zeros(1, np.float32), {}

    def step(self, action):
        self.actions.append(np.array(action))
        return np.zeros(1, np.float32), 0.0, False, False, {}


def test_the_fingers_switch_only_past_the_threshold_and_keep_the_last_switch():
    env = GripperLatchWrapper(RecordingEnv(), threshold=0.5)
    env.reset()
    for command in (0.3, -0.4, -0.6, 0.2, -0.1, 0.45, 0.7, -0.2):
        env.step(np.array([0.1, -0.2, 0.3, command], np.float32))
    assert [a[3] for a in env.unwrapped.actions] == [1, 1, -1, -1, -1, -1, 1, 1]
    np.testing.assert_allclose(env.unwrapped.actions[0][:3], [0.1, -0.2, 0.3])  # the arm's entries untouched
    env.reset()  # open again
    env.step(np.zeros(4, np.float32))
    assert env.unwrapped.actions[-1][3] == 1.0


@pytest.mark.parametrize("latched", [True, False])
def test_a_noisy_hold_stays_closed_behind_the_latch_on_fetch_tool_use(latched):
    env = gym.make("sb3_plan/FetchToolUse-v0")
    env = GripperLatchWrapper(env) if latched else env
    obs, _ = env.reset(seed=0)
    rng = np.random.default_rng(0)
    for _ in range(10):  # close the fingers in the air
        obs, *_ = env.step(np.array([0.0, 0.0, 0.0, -1.0], np.float32))
    closed = obs["observation"][-1]
    for _ in range(20):  # the actor near 0 on the fingers, with DDPG's exploration noise
        obs, *_ = env.step(np.clip(rng.normal(0.0, 0.2, 4), -1, 1).astype(np.float32))
    assert closed < 0.01  # the opening (m)
    assert (obs["observation"][-1] < 0.01) == latched  # without the latch the noise opens the fingers


@pytest.mark.parametrize(
    "kwargs, message",
    [({"threshold": 1.0}, "threshold is how far from 0"), ({"index": 4}, "index 4 is not an entry")],
)
def test_bad_settings_are_named(kwargs, message):
    with pytest.raises(ValueError, match=message):
        GripperLatchWrapper(RecordingEnv(), **kwargs)
