"""Where each block's values lie in a Fetch block task's observation and goals (FetchPickAndPlace,
FetchStack1-3): the index tables that reorder, repeat or drop blocks."""

from __future__ import annotations

import numpy as np
from gymnasium import spaces

# The observation, group by group: (values, whether the group repeats per block): gripper position,
# block positions, positions relative to the gripper, fingers, rotations, velocities, angular
# velocities, gripper velocity, finger velocities. The goals: gripper xyz, then each block's xyz.
OBSERVATION_GROUPS = (
    (3, False), (3, True), (3, True), (2, False), (3, True), (3, True), (3, True), (3, False), (2, False)
)  # fmt: skip


def n_blocks_of(space: spaces.Dict, which: str = "the") -> int:
    """The number of blocks n of a Fetch block task's Dict space (observation 10 + 15n, goals 3 + 3n)."""
    shapes = {key: sub.shape for key, sub in space.spaces.items()} if isinstance(space, spaces.Dict) else {}
    obs = shapes.get("observation", (0,))[0]
    n = (obs - 10) // 15
    if n < 1 or obs != 10 + 15 * n or not shapes.get("achieved_goal") == shapes.get("desired_goal") == (3 + 3 * n,):
        raise ValueError(
            f"{which} observation space {shapes or space} is not a Fetch block task's "
            "(a Dict of observation 10 + 15n values and goals of 3 + 3n, n >= 1 blocks)"
        )
    return n


def block_index(n_source: int, blocks: list[int]) -> dict[str, np.ndarray]:
    """Per key, the source index of each value of a layout whose block j is the source's block
    ``blocks[j]`` (a reorder, a repeat or a drop of blocks; the gripper's values stay)."""
    observation, at = [], 0
    for width, per_block in OBSERVATION_GROUPS:
        if per_block:
            observation += [at + width * b + k for b in blocks for k in range(width)]
        else:
            observation += list(range(at, at + width))
        at += width * (n_source if per_block else 1)
    goal = np.array([0, 1, 2] + [3 + 3 * b + k for b in blocks for k in range(3)])
    return {"observation": np.array(observation), "achieved_goal": goal, "desired_goal": goal.copy()}
