"""Tool use (seed appendix B): rake a block from beyond reach to its target.

Atoms: ``(gripper_at rake)`` (the gripper at the rake's grasp point), ``(at rake obj)`` (the
rake's head behind the block, on the side away from the target), ``(at_target obj)``,
``(gripper_at_target)``. Actions: ``move_gripper_to_rake``, ``move_rake_at_obj`` (holding the
rake), ``move_obj_to_target_by_rake`` (holding the rake, its head behind the block),
``move_gripper_to_target``. The appendix's ``move_o_to_target`` for a block in the hand is left
out: the block is out of reach, and with it the shortest plan would grasp it directly.
``(gripper_at_target)`` is bound only when ``gripper_target=True``: in FetchToolUse the gripper's
goal is the rake's grasp point, so the atom would say the same as ``(gripper_at rake)``.

With ``grasp=True`` the goal vector gets a ``fingers`` slot (the fingers' opening, one value,
free in the env's goal) and the plan a grasp step: ``move_gripper_to_rake`` also opens the fingers
(``(fingers_open)``), ``grasp_rake`` closes them on the handle (``(holding rake)``: the fingers
at the handle's width while the gripper is at the grasp point), and both rake actions need the
hold, so their subgoals say what the fingers do. Without the slot, a goal that moves the rake is
the same whether the fingers held it or pushed it.

With ``detour`` the rake goes behind the block by way of a point past it: ``move_rake_past_obj``
(``(rake_past obj)``: the tip ``detour`` to the side of the block's row, beyond its far face) and
then ``move_rake_at_obj``, sideways onto the block. A straight drag from the rake's start to the
point behind the block runs the head (22.5 cm wide) into the block; each of the two legs is a
straight drag that clears it.

With ``pull_step`` the pull goes in legs: ``move_obj_within_<cm>_by_rake`` brings the block within
``<cm>`` of its target (``(obj_within_<cm> obj)``, the rake behind it, the gripper at its grasp point),
for the radii ``pull_step``, ``2 * pull_step``, ... below the longest pull (:data:`PULL_MAX`), and
``move_obj_to_target_by_rake`` goes the last ``pull_step``. Each leg ends ``pull_step`` nearer the
target; the plan skips the radii a block starts within.

With ``hold_radius`` the gripper may leave the grasp point by that much while ``(gripper_at rake)``
and ``(holding rake)`` stay true, and the gripper slot's reward keeps its threshold (the env's
2 cm): a rake the fingers hold while they ride up the handle's 3.6 cm height is not let go by the
plan, and each subgoal, the final goal among them, is still reached only within the env's
tolerance.
"""

from __future__ import annotations

import numpy as np

from sb3_plan.domain import PlanningDomain
from sb3_plan.envs.fetch_tool_use import (
    GRASP_OFFSET,
    HEAD_HALF,
    OPENING_HOLD,
    OPENING_OBSERVED,
    OPENING_WIDE,
    behind,
    on_rake_side,
)
from sb3_plan.planning import StripsAction, StripsDomain
from sb3_plan.predicates import Predicate
from sb3_plan.slots import Slot

THRESHOLDS = {"gripper": 0.02, "rake": 0.08, "block": 0.03}
FINGERS_THRESHOLD = 0.005
"""The fingers slot's tolerance (m) by default: open is an opening above 0.095, holding 0.026-0.036."""
FAR = 1.0
"""An opening out of reach: the hold's target where the gripper is not at the grasp point."""
BLOCK_HALF = 0.025
"""Half the block's side (m)."""
PULL_MAX = 0.45
"""FetchToolUse's longest pull (m): a block at x 1.86 to a target at x 1.42, 2 cm aside."""
PAST_X = 0.07
"""The detour point's tip beyond the block's centre in x: the head's near face 3 cm past the block."""


def past(block: np.ndarray, rake: np.ndarray, detour: float) -> np.ndarray:
    """The detour point: beyond the block, ``detour`` to its side on the side of y the rake is on."""
    return on_rake_side(block, rake, np.array([PAST_X, detour, 0.0]))


def toward(block: np.ndarray, target: np.ndarray, radius: float) -> np.ndarray:
    """The point ``radius`` from the target on the line to the block; the block itself within it."""
    offset = block - target
    distance = np.linalg.norm(offset, axis=-1, keepdims=True)
    return np.where(distance > radius, target + offset * radius / np.maximum(distance, 1e-12), block)


def pull_radii(pull_step: float) -> list[float]:
    """The legs' radii, farthest first: the multiples of ``pull_step`` below :data:`PULL_MAX`."""
    count = int(np.ceil(PULL_MAX / pull_step - 1e-9)) - 1
    return [round(pull_step * k, 6) for k in range(count, 0, -1)]


def within_atom(radius: float) -> str:
    """The atom of the block within ``radius`` (m) of its target."""
    return f"(obj_within_{round(radius * 100)} obj)"


LEG_PREFIX = "move_obj_within_"
"""How the name of every leg of the pull begins."""


def leg_action(radius: float) -> str:
    """The plan action of the pull's leg that ends ``radius`` (m) from the target."""
    return f"{LEG_PREFIX}{round(radius * 100)}_by_rake"


def leg_radius(action: str | None) -> float | None:
    """The radius (m) a leg of the pull ends at, read off its name (:func:`leg_action`); None for
    any other action."""
    if not (action or "").startswith(LEG_PREFIX):
        return None
    return int(action[len(LEG_PREFIX) :].split("_")[0]) / 100


def strips_domain(grasp: bool = False, detour: bool = False, radii: tuple[float, ...] = ()) -> StripsDomain:
    """The actions; with ``grasp``, the grasp step and the hold the rake actions need; with
    ``detour``, the point past the block on the way behind it; with ``radii``, the pull's legs."""
    hold = ("(holding rake)",) if grasp else ()
    opened = ("(fingers_open)",) if grasp else ()
    passed = ("(rake_past obj)",) if detour else ()
    grasping = [StripsAction("grasp_rake", pre=("(gripper_at rake)", *opened), add=hold, delete=opened)]
    detouring = [StripsAction("move_rake_past_obj", pre=("(gripper_at rake)", *hold), add=passed)]
    pulling = ("(at rake obj)", "(gripper_at rake)", *hold)
    legs, before = [], ()
    for radius in radii:
        atom = within_atom(radius)
        legs.append(StripsAction(leg_action(radius), pre=(*pulling, *before), add=(atom, "(at rake obj)")))
        before = (atom,)
    name = "tool_use" + ("_grasp" if grasp else "") + ("_detour" if detour else "") + ("_legs" if radii else "")
    return StripsDomain(
        name,
        [
            StripsAction("move_gripper_to_rake", add=("(gripper_at rake)", *opened), delete=("(gripper_at_target)",)),
            *(grasping if grasp else []),
            *(detouring if detour else []),
            StripsAction(
                "move_rake_at_obj", pre=("(gripper_at rake)", *hold, *passed), add=("(at rake obj)",), delete=passed
            ),
            *legs,
            StripsAction(
                "move_obj_to_target_by_rake",
                pre=(*pulling, *before),
                add=("(at_target obj)", "(at rake obj)"),
            ),
            StripsAction("move_gripper_to_target", add=("(gripper_at_target)",), delete=("(gripper_at rake)", *hold)),
        ],
    )


def domain(
    gripper_target: bool = False,
    thresholds: dict[str, float] | None = None,
    grasp_offset: np.ndarray = GRASP_OFFSET,
    grasp: bool = False,
    detour: float | None = None,
    pull_step: float | None = None,
    hold_radius: float | None = None,
) -> PlanningDomain:
    """The tool-use domain bound to FetchToolUse's goal vector (gripper, rake tip, block).

    Args:
        gripper_target: bind ``(gripper_at_target)`` (see the module docstring).
        grasp: add the ``fingers`` slot (the observation's finger opening, after the block's
            slot) and the grasp step (see the module docstring).
        thresholds: per slot (``gripper``, ``rake``, ``block``, and with ``grasp`` ``fingers``), in
            place of the seed's :data:`THRESHOLDS` and :data:`FINGERS_THRESHOLD`.
        grasp_offset: the rake's grasp point relative to its tip (xyz, m; FetchToolUse's by default).
        detour: None to drag the rake straight behind the block; else how far (m) to the side of the
            block's row the tip passes it (see the module docstring; 0.2 clears the head's 11.25 cm
            half-width and the block's 2.5 cm by 6 cm).
        pull_step: None for one pull to the target; else the most (m) the block moves in one leg of
            the pull (see the module docstring; more than the block's threshold, less than
            :data:`PULL_MAX`).
        hold_radius: None for the gripper slot's threshold; else how far (m) the gripper may be from
            the grasp point while ``(gripper_at rake)`` (and the hold) are true, at least the gripper
            slot's threshold (see the module docstring).
    """
    defaults = {**THRESHOLDS, "fingers": FINGERS_THRESHOLD} if grasp else THRESHOLDS
    thresholds = {**defaults, **(thresholds or {})}
    if set(thresholds) != set(defaults):
        unknown = sorted(set(thresholds) - set(defaults))
        fix = " (the fingers slot exists only with grasp=True)" if "fingers" in unknown else ""
        raise ValueError(f"thresholds names unknown slots {unknown}{fix}")
    if detour is not None and not HEAD_HALF[1] + BLOCK_HALF < detour < FAR:
        raise ValueError(
            f"detour must clear the rake's head and the block: more than {HEAD_HALF[1] + BLOCK_HALF:g} m "
            f"(the head's half-width and the block's) and less than {FAR:g} m, or None; got {detour!r}"
        )
    if pull_step is not None and not thresholds["block"] < pull_step < PULL_MAX:
        raise ValueError(
            f"pull_step must be more than the block's threshold ({thresholds['block']:g} m) and less than the "
            f"longest pull ({PULL_MAX:g} m), or None; got {pull_step!r}"
        )
    if hold_radius is not None and not thresholds["gripper"] <= hold_radius < FAR:
        raise ValueError(
            f"hold_radius must be at least the gripper slot's threshold ({thresholds['gripper']:g} m), which "
            f"reaches the grasp point, and less than {FAR:g} m, or None; got {hold_radius!r}"
        )
    hold_radius = thresholds["gripper"] if hold_radius is None else float(hold_radius)
    radii = pull_radii(pull_step) if pull_step is not None else []
    grasp_offset = np.asarray(grasp_offset, dtype=np.float64)
    if grasp_offset.shape != (3,):
        raise ValueError(f"grasp_offset must be an xyz vector, got shape {grasp_offset.shape}")
    slots = [
        Slot(name, ("achieved_goal", 3 * i), ("desired_goal", 3 * i), thresholds[name])
        for i, name in enumerate(("gripper", "rake", "block"))
    ]
    predicates = [
        Predicate("(gripper_at rake)", "gripper", lambda s, g: s["rake"] + grasp_offset, threshold=hold_radius),
        Predicate("(at rake obj)", "rake", lambda s, g: behind(s["block"], s["rake"])),
        Predicate("(at_target obj)", "block", lambda s, g: g["block"]),
    ]
    predicates += [
        Predicate(within_atom(r), "block", lambda s, g, r=r: toward(s["block"], g["block"], r), shares_slot=True)
        for r in radii
    ]
    if detour is not None:
        predicates.append(Predicate("(rake_past obj)", "rake", lambda s, g: past(s["block"], s["rake"], detour)))
    if gripper_target:
        predicates.append(Predicate("(gripper_at_target)", "gripper", lambda s, g: g["gripper"]))
    if grasp:
        slots.append(Slot("fingers", ("observation", OPENING_OBSERVED), None, thresholds["fingers"], dim=1))

        def hold(s, g):
            at_grasp = np.linalg.norm(s["gripper"] - (s["rake"] + grasp_offset), axis=-1) < hold_radius
            return np.where(at_grasp, OPENING_HOLD, FAR)[..., None]

        predicates += [
            Predicate("(fingers_open)", "fingers", lambda s, g: np.full_like(s["fingers"], OPENING_WIDE)),
            Predicate("(holding rake)", "fingers", hold),
        ]
    return PlanningDomain.from_strips(
        strips_domain(grasp, detour is not None, tuple(radii)), slots, predicates, reach_requires_atoms=True
    )
