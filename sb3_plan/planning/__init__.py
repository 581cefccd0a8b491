"""Planning: the planner interface, the pyperplan back end, the plan cache, STRIPS generation."""

from sb3_plan.planning.base import NoPlanError, PDDLError, Plan, Planner, SearchLimitReached
from sb3_plan.planning.cache import CachedPlanner
from sb3_plan.planning.pyperplan_planner import PyperplanPlanner
from sb3_plan.planning.strips import StripsAction, StripsDomain

__all__ = [
    "CachedPlanner",
    "NoPlanError",
    "PDDLError",
    "Plan",
    "Planner",
    "PyperplanPlanner",
    "SearchLimitReached",
    "StripsAction",
    "StripsDomain",
]
