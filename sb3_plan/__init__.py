"""sb3-plan: PDDL planning on top of goal-conditioned reinforcement learning for Stable-Baselines3."""

from sb3_plan import envs  # noqa: F401  (registers the sb3_plan/ envs)
from sb3_plan.domain import PlanningDomain
from sb3_plan.grounding import GroundingError
from sb3_plan.planning import NoPlanError, PDDLError, SearchLimitReached
from sb3_plan.predicates import Predicate, RegionPredicate
from sb3_plan.slots import Slot, SlotLayout

__version__ = "0.1.0"

__all__ = [
    "GroundingError",
    "NoPlanError",
    "PDDLError",
    "PlanningDomain",
    "Predicate",
    "RegionPredicate",
    "SearchLimitReached",
    "Slot",
    "SlotLayout",
]
