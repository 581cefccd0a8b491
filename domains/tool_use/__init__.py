"""Tool use (seed appendix B): rake a block from beyond reach to its target.

Atoms: ``(gripper_at rake)`` (the gripper at the rake's grasp point), ``(at rake obj)`` (the
rake's head behind the block, on the side away from the target), ``(at_target obj)``,
``(gripper_at_target)``. Actions: ``move_gripper_to_rake``, ``move_rake_at_obj`` (holding the
rake), ``move_obj_to_target_by_rake`` (holding the rake, its head behind the block),
``move_gripper_to_target``. The appendix's ``move_o_to_target`` for a block in the hand is left
out: the block is out of reach, and with it the shortest plan would grasp it directly.
``(gripper_at_target)`` is bound only when ``gripper_target=True``: in FetchToolUse the gripper's
goal is the rake's grasp point, so the atom would say the same as ``(gripper_at rake)``.
"""

from __future__ import annotations

import numpy as np

from sb3_plan.domain import PlanningDomain
from sb3_plan.envs.fetch_tool_use import GRASP_OFFSET, behind
from sb3_plan.planning import StripsAction, StripsDomain
from sb3_plan.predicates import Predicate
from sb3_plan.slots import Slot

THRESHOLDS = {"gripper": 0.02, "rake": 0.08, "block": 0.03}


def strips_domain() -> StripsDomain:
    return StripsDomain(
        "tool_use",
        [
            StripsAction("move_gripper_to_rake", add=("(gripper_at rake)",), delete=("(gripper_at_target)",)),
            StripsAction("move_rake_at_obj", pre=("(gripper_at rake)",), add=("(at rake obj)",)),
            StripsAction(
                "move_obj_to_target_by_rake",
                pre=("(at rake obj)", "(gripper_at rake)"),
                add=("(at_target obj)", "(at rake obj)"),
            ),
            StripsAction("move_gripper_to_target", add=("(gripper_at_target)",), delete=("(gripper_at rake)",)),
        ],
    )


def domain(
    gripper_target: bool = False, thresholds: dict[str, float] | None = None, grasp_offset: np.ndarray = GRASP_OFFSET
) -> PlanningDomain:
    """The tool-use domain bound to FetchToolUse's goal vector (gripper, rake tip, block).

    Args:
        gripper_target: bind ``(gripper_at_target)`` (see the module docstring).
        thresholds: per slot (``gripper``, ``rake``, ``block``), in place of the seed's :data:`THRESHOLDS`.
        grasp_offset: the rake's grasp point relative to its tip (xyz, m; FetchToolUse's by default).
    """
    thresholds = {**THRESHOLDS, **(thresholds or {})}
    if set(thresholds) != set(THRESHOLDS):
        raise ValueError(f"thresholds names unknown slots {sorted(set(thresholds) - set(THRESHOLDS))}")
    grasp_offset = np.asarray(grasp_offset, dtype=np.float64)
    if grasp_offset.shape != (3,):
        raise ValueError(f"grasp_offset must be an xyz vector, got shape {grasp_offset.shape}")
    slots = [
        Slot(name, ("achieved_goal", 3 * i), ("desired_goal", 3 * i), thresholds[name])
        for i, name in enumerate(("gripper", "rake", "block"))
    ]
    predicates = [
        Predicate("(gripper_at rake)", "gripper", lambda s, g: s["rake"] + grasp_offset),
        Predicate("(at rake obj)", "rake", lambda s, g: behind(s["block"], s["rake"])),
        Predicate("(at_target obj)", "block", lambda s, g: g["block"]),
    ]
    if gripper_target:
        predicates.append(Predicate("(gripper_at_target)", "gripper", lambda s, g: g["gripper"]))
    return PlanningDomain.from_strips(strips_domain(), slots, predicates, reach_requires_atoms=True)
