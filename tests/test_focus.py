"""BlockFocusExtractor: the block a goal is about comes first; one block is SB3's flattening."""

import numpy as np
import pytest
import torch as th
from gymnasium import spaces
from stable_baselines3 import DDPG
from stable_baselines3.common.torch_layers import CombinedExtractor

from sb3_plan.envs.fetch_layout import block_index
from sb3_plan.focus import BlockFocusExtractor
from sb3_plan.transfer import InitFromCallback

from stub_envs import FetchShapedEnv


def fetch_space(n_blocks):
    return FetchShapedEnv(n_blocks).observation_space


def random_obs(space, batch, seed=0):
    rng = np.random.default_rng(seed)
    return {key: th.as_tensor(rng.normal(size=(batch, *s.shape)), dtype=th.float32) for key, s in space.spaces.items()}


def test_one_block_is_sb3s_flattening():
    space = fetch_space(1)
    obs = random_obs(space, 4)
    th.testing.assert_close(BlockFocusExtractor(space)(obs), CombinedExtractor(space)(obs))


def test_the_block_to_move_or_to_reach_comes_first():
    space = fetch_space(2)
    obs = random_obs(space, 2)
    achieved, desired = obs["achieved_goal"], obs["desired_goal"]
    desired[:, 3:] = achieved[:, 3:]  # both blocks where they should be ...
    desired[0, 6:9] = achieved[0, 6:9] + 1.0  # ... but sample 0 moves block 2
    desired[0, :3] = (achieved[0, 3:6] + achieved[0, 6:9]) / 2  # its gripper goal as near one block as the other
    desired[1, :3] = achieved[1, 6:9]  # sample 1 sends the gripper to block 2
    desired[1, 3:6] = achieved[1, 3:6]
    extractor = BlockFocusExtractor(space)
    assert extractor.focus(obs).tolist() == [1, 1]
    swapped = block_index(2, [1, 0])
    flat = CombinedExtractor(space)({k: v[:, swapped[k]] for k, v in obs.items()})
    th.testing.assert_close(extractor(obs), flat)
    desired[0, 6:9] = achieved[0, 6:9]
    desired[0, 3:6] = achieved[0, 3:6] + 1.0  # now block 1 is to be moved: order kept
    assert extractor.focus(obs).tolist()[0] == 0
    th.testing.assert_close(extractor(obs)[0], CombinedExtractor(space)(obs)[0])


def test_a_space_of_no_fetch_task_is_refused():
    with pytest.raises(ValueError, match="BlockFocusExtractor: the observation space .* not a Fetch block task"):
        BlockFocusExtractor(spaces.Dict({"observation": spaces.Box(-1, 1, (7,))}))


def test_a_widened_one_block_agent_with_focus_moves_whichever_block_the_goal_is_about(tmp_path):
    source = DDPG("MultiInputPolicy", FetchShapedEnv(1), policy_kwargs={"net_arch": [8, 8]}, seed=0)
    source.save(tmp_path / "one_block.zip")
    focused = {"net_arch": [16, 16], "features_extractor_class": BlockFocusExtractor}
    target = DDPG("MultiInputPolicy", FetchShapedEnv(2), policy_kwargs=focused, seed=1)
    start = InitFromCallback(str(tmp_path / "one_block.zip"), layout="fetch_blocks", verbose=0)
    start.init_callback(target)
    start.on_training_start({}, {})

    obs = random_obs(target.observation_space, 3)
    obs["desired_goal"][:, 3:6] = obs["achieved_goal"][:, 3:6]  # block 1 stays, block 2 is to be moved
    obs["desired_goal"][:, 6:9] = obs["achieved_goal"][:, 6:9] + 0.5
    obs["desired_goal"][:, :3] = obs["achieved_goal"][:, 6:9]
    block_two = block_index(2, [1])  # a one-block view of block 2
    with th.no_grad():
        th.testing.assert_close(
            target.policy.actor(obs), source.policy.actor({k: v[:, block_two[k]] for k, v in obs.items()})
        )
