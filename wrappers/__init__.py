"""Gymnasium wrappers of sb3-plan."""

from sb3_plan.wrappers.gripper_latch import GripperLatchWrapper
from sb3_plan.wrappers.object_count_mixture import ObjectCountMixture
from sb3_plan.wrappers.observation_noise import ObservationNoiseWrapper
from sb3_plan.wrappers.planner_subgoal import PlannerSubgoalWrapper
from sb3_plan.wrappers.scripted_starts import ScriptedStartWrapper
from sb3_plan.wrappers.subgoal_object_mask import SubgoalObjectMask

__all__ = [
    "GripperLatchWrapper",
    "ObjectCountMixture",
    "ObservationNoiseWrapper",
    "PlannerSubgoalWrapper",
    "ScriptedStartWrapper",
    "SubgoalObjectMask",
]
