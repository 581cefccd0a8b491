"""Scripted controllers that read nothing but the wrapper's observation (the subgoal).

They prove a domain, its abstraction and its grounding right before any learning is involved
(``benchmarks/oracle.py``), and :class:`~sb3_plan.wrappers.ScriptedStartWrapper` starts training
episodes part of the way along their runs. :data:`CONTROLLERS` names each task's controller.
"""

from __future__ import annotations

import numpy as np

from sb3_plan.envs.fetch_tool_use import BEHIND, GRASP_OFFSET, HANDLE_HALF, on_rake_side

REACHED = 0.025
"""The blocks domain's threshold: a block within it of its subgoal needs no moving."""
CLOSED_WIDTH = 0.055
"""Finger opening (m) below which the fingers hold a 5 cm block."""


def goal_parts(
    obs: dict[str, np.ndarray], n_slots: int, dim: int = 3, size: int | None = None
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Achieved values, desired values and the slot mask of a wrapper observation, held slots
    (no mask: every slot tested) or free ones (the mask after the values); ``size``: the number of
    values where the slots' widths differ (``n_slots * dim`` by default)."""
    achieved, desired = obs["achieved_goal"], obs["desired_goal"]
    size = n_slots * dim if size is None else size
    mask = desired[size:] > 0.5 if len(desired) > size else np.ones(n_slots, dtype=bool)
    return achieved[:size], desired[:size], mask


def fetch_blocks(obs: dict[str, np.ndarray]) -> np.ndarray:
    """Fetch + blocks: goal vector = gripper xyz, then each block's xyz.

    If the subgoal moves a block, that block is being carried: close the fingers, then follow the
    subgoal's gripper slot. If a block is held and the subgoal's gripper slot is elsewhere, open
    the fingers first. Otherwise approach the subgoal's gripper slot from above, fingers open.
    """
    n_blocks = (len(obs["observation"]) - 10) // 15  # gripper 10 values, 15 per block
    achieved, desired, mask = goal_parts(obs, 1 + n_blocks)
    grip, grip_goal = achieved[:3], desired[:3]
    blocks = achieved[3:].reshape(-1, 3)
    block_goals = desired[3:].reshape(-1, 3)
    fingers = 3 + 6 * n_blocks  # observation layout: gripper, block positions, relative positions, fingers
    width = float(obs["observation"][fingers] + obs["observation"][fingers + 1])
    moved = (np.linalg.norm(block_goals - blocks, axis=1) > REACHED) & mask[1:]  # the subgoal wants it moved
    near = np.linalg.norm(blocks - grip, axis=1) < 0.03
    if moved.any():
        held = blocks[np.argmax(moved)]
        if width > CLOSED_WIDTH and np.linalg.norm(held - grip) < 0.06:
            return _action(held - grip, close=True)  # settle onto the block while the fingers close
        others = blocks[~moved] if (~moved).any() else blocks[:0]
        return _action(_via_above(grip, grip_goal, others), close=True)
    if near.any() and width < CLOSED_WIDTH:
        held = blocks[np.argmax(near)]
        if np.linalg.norm(grip_goal - held) < 0.05:
            return _action(grip_goal - grip, close=True)  # the subgoal keeps the gripper at the held block
        return _action(np.zeros(3), close=False)  # the gripper is to leave: release the block first
    if near.any() and np.linalg.norm(grip_goal - blocks[np.argmax(near)]) >= 0.05:
        return _action(np.array([0.0, 0.0, 0.05]), close=False)  # leaving a released block: straight up
    return _action(_via_above(grip, grip_goal, blocks), close=False)


def _via_above(grip: np.ndarray, target: np.ndarray, blocks: np.ndarray) -> np.ndarray:
    """Step toward target; far from it in xy, first rise to a travel height that clears every
    block not carried (7 cm above the highest one or the target), then travel at that height."""
    delta = target - grip
    hover = max([target[2], *blocks[:, 2]]) + 0.07
    if np.linalg.norm(delta[:2]) > 0.015:
        if grip[2] < hover - 0.01:
            return np.array([0.0, 0.0, hover - grip[2]])
        delta[2] = hover - grip[2]
    return delta


def _action(delta: np.ndarray, close: bool, gain: float = 12.0) -> np.ndarray:
    return np.append(np.clip(delta * gain, -1.0, 1.0), -1.0 if close else 1.0).astype(np.float32)


GRASP_DOMAIN_SIZES = (10, 14)
"""The goal sizes of the tool-use domain with its fingers slot (``grasp=True``), without and with the mask."""


def fetch_rake(obs: dict[str, np.ndarray]) -> np.ndarray:
    """Fetch + rake: goal vector = gripper, rake tip, block (and the fingers, which it does not read).

    Not holding the rake: go to the subgoal's gripper slot (the grasp point) from above and close.
    Holding it: bring the head into contact behind the block (beside the block's row while
    passing it, then sideways; straight to the subgoal's rake where the subgoal is a point on the
    way), and once the subgoal moves the block, follow the subgoal's gripper slot, pulling.
    """
    fingers_slot = len(obs["achieved_goal"]) in GRASP_DOMAIN_SIZES
    achieved, desired, mask = goal_parts(obs, 4, size=10) if fingers_slot else goal_parts(obs, 3)
    grip, tip, block = achieved[:3], achieved[3:6], achieved[6:9]
    grip_goal, block_goal = desired[:3], desired[6:9]
    width = float(obs["observation"][12] + obs["observation"][13])
    grasp = tip + GRASP_OFFSET
    holding = np.linalg.norm(grip - grasp) < 0.03 and width < 2 * HANDLE_HALF[1] + 0.01
    if not holding:
        if np.linalg.norm(grip - grasp) < 0.012:
            return _action(np.zeros(3), close=True)
        return _action(_via_above(grip, grasp, tip[None]), close=False)
    contact = on_rake_side(block, tip, BEHIND)  # the tip where it drags the block, on the rake's side
    side = np.sign(contact[1] - block[1])
    lateral = tip[1] - block[1]
    clear_x = contact[0] + 0.02  # far enough past the block to move sideways without touching it
    past = tip[0] > block[0] + 0.045  # the head's near face is beyond the block's far face
    pulling = mask[2] and np.linalg.norm(block_goal - block) > 0.03
    if not pulling and mask[1] and np.linalg.norm((desired[3:6] - contact)[:2]) > 0.06:
        step = desired[3:6] - tip  # a point on the way behind the block (the domain's detour)
    elif np.linalg.norm((tip - contact)[:2]) > 0.012 and not (
        tip[0] < contact[0] + 0.005 and abs(tip[1] - contact[1]) < 0.012
    ):
        if not past and abs(lateral) < 0.15:  # the head (11 cm half-width) would touch the block
            step = np.array([0.0, side * (0.155 - abs(lateral)), 0.0])
        elif tip[0] < clear_x - 0.005:
            step = np.array([clear_x - tip[0], 0.0, 0.0])  # past the block, beside its row
        elif abs(tip[1] - contact[1]) > 0.01:
            step = np.array([clear_x - tip[0], contact[1] - tip[1], 0.0])  # sideways, behind it
        else:
            step = contact - tip  # onto the block
    elif pulling:  # in contact: pull, keeping the block under the head
        step = grip_goal - grip
        step[1] += contact[1] - tip[1]
    else:
        step = desired[3:6] - tip
    step[2] = 0.0  # the rake slides on the table: neither lift it nor press it down
    return _action(step, close=True, gain=8.0)


def point_mass(obs: dict[str, np.ndarray]) -> np.ndarray:
    """Point mass on a plane: a PD step toward the subgoal's xy (observation = x, y, vx, vy)."""
    position, velocity = obs["observation"][:2], obs["observation"][2:4]
    return np.clip(4.0 * (obs["desired_goal"][:2] - position) - 1.0 * velocity, -1.0, 1.0).astype(np.float32)


CONTROLLERS = {
    "sb3_plan/FetchToolUse-v0": fetch_rake,
    "sb3_plan/PointFourRooms-v0": point_mass,
    "sb3_plan/PointRooms2x3-v0": point_mass,
    "FetchPickAndPlace-v4": fetch_blocks,
    **{f"sb3_plan/FetchStack{n}-v0": fetch_blocks for n in (1, 2, 3, 4)},
}
