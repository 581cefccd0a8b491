"""Scripted controllers that read nothing but the wrapper's observation (the subgoal).

They prove a domain, its abstraction and its grounding right before any learning is involved.
"""

from __future__ import annotations

import numpy as np

CLOSED_WIDTH = 0.055
"""Finger opening (m) below which the fingers hold a 5 cm block."""


def fetch_blocks(obs: dict[str, np.ndarray]) -> np.ndarray:
    """Fetch + blocks: goal vector = gripper xyz, then each block's xyz.

    If the subgoal moves a block, that block is being carried: close the fingers, then follow the
    subgoal's gripper slot. Otherwise approach the subgoal's gripper slot from above, fingers open
    (or closed, when a block is already held where it should stay).
    """
    achieved, desired = obs["achieved_goal"], obs["desired_goal"]
    grip, grip_goal = achieved[:3], desired[:3]
    blocks = achieved[3:].reshape(-1, 3)
    block_goals = desired[3:].reshape(-1, 3)
    width = float(obs["observation"][9] + obs["observation"][10])
    moved = np.linalg.norm(block_goals - blocks, axis=1) > 0.01
    near = np.linalg.norm(blocks - grip, axis=1) < 0.03
    if moved.any():
        held = blocks[np.argmax(moved)]
        if width > CLOSED_WIDTH and np.linalg.norm(held - grip) < 0.06:
            return _action(held - grip, close=True)  # settle onto the block while the fingers close
        return _action(_via_above(grip, grip_goal, lift=not near.any()), close=True)
    if near.any() and width < CLOSED_WIDTH:
        return _action(grip_goal - grip, close=True)  # holding a block in place
    return _action(_via_above(grip, grip_goal, lift=True), close=False)


def _via_above(grip: np.ndarray, target: np.ndarray, lift: bool) -> np.ndarray:
    """Step toward target; far from it in xy, travel 5 cm above it so nothing is knocked."""
    delta = target - grip
    if lift and np.linalg.norm(delta[:2]) > 0.015:
        delta[2] = max(target[2] + 0.05, grip[2]) - grip[2]
    return delta


def _action(delta: np.ndarray, close: bool) -> np.ndarray:
    return np.append(np.clip(delta * 12.0, -1.0, 1.0), -1.0 if close else 1.0).astype(np.float32)


CONTROLLERS = {"FetchPickAndPlace-v4": fetch_blocks}
