"""Block stacking (seed appendix A) for any number of blocks, generated as grounded STRIPS.

Atoms: ``(gripper_at oX)``, ``(gripper_at_target)``, ``(at_target oX)``, ``(on oA oB)``; with ``lift``,
``(gripper_over oX)`` and, where the table's height is known, ``(rests oX)``; with ``hover``,
``(above oA oB)``.
Targets and thresholds follow the authors' implementation: ``gripper_at oX`` = block + 2 cm z,
``on oA oB`` = B + 5 cm z, ``at_target oX`` = the goal's x, y at table-top height,
``gripper_at_target`` = the gripper goal; eps = 0.025 m everywhere.

Three changes go beyond the paper's listing, all so that every plan state can be grounded:
placing a block on another or at the target deletes the block's other location atoms (a block
is in one place; else a state may hold ``(at_target o1)`` and ``(on o1 o2)``), and a block may
only go to the target, or onto another block, while no other block is there (negative
preconditions, compiled to STRIPS; else two blocks are grounded into one spot), and only a block
with nothing on it moves (else a plan can pass through a cycle of ``on`` atoms: the gripper reads
as at ``o1`` while ``o2`` sits on it, ``o1`` goes onto ``o3`` on top of ``o2``).

``(rests oX)``: the block lies on what is under it, the table or a block at least half a block lower
whose centre is within half a block of its own in x and y. It holds beside ``at_target`` and ``on``,
whose targets it agrees with. Carrying a block deletes it; ``lift_from_oX`` adds it: the gripper
lets the block go, so the lift's subgoal puts the block where it comes to rest. Without it a block
still held in the air after a failed carry keeps its place in the lift's subgoal, where nothing
holds it once the gripper rises.

``hover``: a block goes onto another in two steps, ``move_oA_over_oB`` (straight over oB, ``hover``
above its centre: ``(above oA oB)``) and then ``move_oA_on_oB`` (down onto it). The agent carries a
block with oB out of its view (``SubgoalObjectMask``), so a carry straight to oB's top passes
through oB's side wherever it runs low; the point over oB puts the margin into the subgoal.
"""

from __future__ import annotations

import numpy as np

from sb3_plan.domain import PlanningDomain
from sb3_plan.planning import StripsAction, StripsDomain
from sb3_plan.predicates import Predicate
from sb3_plan.slots import Slot

THRESHOLD = 0.025
BLOCK_SIZE = 0.05
GRASP_OFFSET = 0.02
GRIP_OFFSET = np.array([0.0, 0.0, GRASP_OFFSET])  # the defaults as vectors, for controllers and tests
BLOCK_HEIGHT = np.array([0.0, 0.0, BLOCK_SIZE])
FETCH_TABLE_Z = 0.42469975
"""z of a 5 cm block's centre resting on the Fetch table (gymnasium-robotics ``height_offset``)."""


def block_names(n_blocks: int) -> list[str]:
    return [f"o{i}" for i in range(1, n_blocks + 1)]


def strips_domain(n_blocks: int, lift: bool = False, rests: bool = False, hover: bool = False) -> StripsDomain:
    """The appendix domain with its ``forall`` effects unrolled over ``n_blocks`` blocks; with
    ``lift``, the gripper leaves a block it is at only by ``lift_from_oX``, with ``rests`` too the
    block it leaves comes to rest, and with ``hover`` a block goes onto another by way of the point
    over it (module docstring)."""
    if rests and not lift:
        raise ValueError("rests is an effect of lift_from_oX: it needs lift=True")
    if hover and not lift:
        raise ValueError("hover needs lift=True: the gripper leaves a block only by lifting off it")
    objs = block_names(n_blocks)
    actions = []
    over = tuple(f"(gripper_over {x})" for x in objs) if lift else ()

    def above(o: str, *but: str) -> tuple[str, ...]:  # o's (above o x) atoms, but for x in ``but``
        return tuple(f"(above {o} {x})" for x in objs if x != o and x not in but) if hover else ()

    for o in objs:
        others = [x for x in objs if x != o]
        carried = tuple(f"(on {x} {o})" for x in others)  # a block with another on it stays put
        rest = (f"(rests {o})",) if rests else ()
        actions.append(
            StripsAction(
                f"move_gripper_to_{o}",
                neg_pre=tuple(f"(gripper_at {x})" for x in others) if lift else (),
                add=(f"(gripper_at {o})",),
                delete=tuple(f"(gripper_at {x})" for x in others)
                + tuple(f"(on {x} {o})" for x in others)
                + ("(gripper_at_target)",)
                + over
                + sum((above(x) for x in others), ()),
            )
        )
        if lift:
            actions.append(
                StripsAction(
                    f"lift_from_{o}",
                    pre=(f"(gripper_at {o})",),
                    add=(f"(gripper_over {o})",) + rest,
                    delete=(f"(gripper_at {o})", "(gripper_at_target)") + above(o),
                )
            )
        actions.append(
            StripsAction(
                f"move_{o}_to_target",
                pre=(f"(gripper_at {o})",),
                neg_pre=tuple(f"(at_target {x})" for x in others) + carried,
                add=(f"(at_target {o})",),
                delete=tuple(f"(on {o} {x})" for x in others) + rest + above(o),
            )
        )
        for under in others:
            clear = tuple(f"(on {x} {under})" for x in others if x != under) + carried
            if hover:
                actions.append(
                    StripsAction(
                        f"move_{o}_over_{under}",
                        pre=(f"(gripper_at {o})",),
                        neg_pre=clear,
                        add=(f"(above {o} {under})",),
                        delete=(f"(on {under} {o})", f"(at_target {o})")
                        + tuple(f"(on {o} {x})" for x in others)
                        + rest
                        + above(o, under),
                    )
                )
            actions.append(
                StripsAction(
                    f"move_{o}_on_{under}",
                    pre=(f"(gripper_at {o})",) + ((f"(above {o} {under})",) if hover else ()),
                    neg_pre=clear,
                    add=(f"(on {o} {under})",),
                    delete=(f"(on {under} {o})", f"(at_target {o})")
                    + tuple(f"(on {o} {x})" for x in others if x != under)
                    + rest
                    + above(o),
                )
            )
    actions.append(
        StripsAction(
            "move_gripper_to_target",
            neg_pre=tuple(f"(gripper_at {o})" for o in objs) if lift else (),
            add=("(gripper_at_target)",),
            delete=tuple(f"(gripper_at {o})" for o in objs) + over,
        )
    )
    suffix = ("_lift" if lift else "") + ("_rests" if rests else "") + ("_hover" if hover else "")
    return StripsDomain(f"blocks{n_blocks}{suffix}", actions)


def domain(
    n_blocks: int = 1,
    gripper_in_goal: bool = False,
    table_z: float | None = None,
    block_size: float = BLOCK_SIZE,
    grasp_offset: float = GRASP_OFFSET,
    threshold: float = THRESHOLD,
    thresholds: dict[str, float] | None = None,
    lift: float | None = None,
    hover: float | None = None,
) -> PlanningDomain:
    """The block-stacking domain bound to a Fetch env's observation.

    Args:
        n_blocks: number of blocks, named ``o1 .. on``.
        gripper_in_goal: False for gymnasium-robotics FetchPickAndPlace (gripper read from
            ``observation[0:3]``, no gripper goal, blocks in ``achieved_goal``); True for the
            ``sb3_plan/FetchStack*`` envs (goal = gripper xyz, then each block's xyz).
        table_z: height of ``at_target``'s target. None keeps the goal's own z, right for one block
            (FetchPickAndPlace puts half its targets in the air); with two or more blocks it
            defaults to the Fetch table, so only the tower's base block is ``at_target``.
        block_size: the blocks' edge (m): ``on oA oB``'s target is B raised by it.
        grasp_offset: how far above a block's centre the gripper holds it (m): ``gripper_at oX``'s target.
        threshold: every slot's reach threshold and so every predicate's (m); ``thresholds`` sets
            single slots (``{"gripper": 0.02}``) or atoms (``{"(on o1 o2)": 0.03}``) apart.
        lift: None for the paper's actions; else how far above a block's centre (m) the gripper
            rises straight up from a block it is at (``lift_from_oX``, atom ``(gripper_over oX)``)
            before it moves to another block or to its goal; with a ``table_z`` (two or more blocks)
            the lift's subgoal also puts that block at rest (``(rests oX)``, module docstring).
        hover: None to put a block straight onto another; else how far above the lower block's
            centre (m) it first goes (``move_oA_over_oB``, atom ``(above oA oB)``); needs ``lift``.
    """
    for name, value in (("block_size", block_size), ("grasp_offset", grasp_offset)):
        if not value >= 0:
            raise ValueError(f"{name} must be >= 0 m, got {value!r}")
    thresholds = dict(thresholds or {})
    grip_offset, block_height = np.array([0.0, 0.0, grasp_offset]), np.array([0.0, 0.0, block_size])
    if isinstance(n_blocks, bool) or not isinstance(n_blocks, int) or n_blocks < 1:
        raise ValueError(f"n_blocks must be an int >= 1, got {n_blocks!r}")
    if lift is not None and not lift > block_size / 2 + grasp_offset:
        raise ValueError(
            f"lift must be more than the grasp point's height above a block's centre (block_size / 2 + "
            f"grasp_offset = {block_size / 2 + grasp_offset:g} m) or None, got {lift!r}"
        )
    if hover is not None and lift is None:
        raise ValueError("hover needs lift: the gripper leaves a block only by lifting off it (lift=0.1)")
    if hover is not None and not hover > block_size + threshold:
        raise ValueError(
            f"hover must be more than a block on another's height (block_size + threshold = "
            f"{block_size + threshold:g} m) or None, got {hover!r}"
        )
    if table_z is None and n_blocks > 1:
        table_z = FETCH_TABLE_Z
    objs = block_names(n_blocks)
    first_block = 3 if gripper_in_goal else 0
    slots = [
        Slot(
            "gripper",
            ("achieved_goal", 0) if gripper_in_goal else ("observation", 0),
            ("desired_goal", 0) if gripper_in_goal else None,
            thresholds.pop("gripper", threshold),
        )
    ]
    for i, o in enumerate(objs):
        start = first_block + 3 * i
        slots.append(Slot(o, ("achieved_goal", start), ("desired_goal", start), thresholds.pop(o, threshold)))

    # Without a gripper goal, (gripper_at_target) stays unbound: always false, never in G.
    targets = [("(gripper_at_target)", "gripper", lambda s, g: g["gripper"])] if gripper_in_goal else []
    for o in objs:
        targets.append((f"(gripper_at {o})", "gripper", lambda s, g, o=o: s[o] + grip_offset))
        if lift is not None:
            raised = np.array([0.0, 0.0, lift])
            targets.append((f"(gripper_over {o})", "gripper", lambda s, g, o=o, raised=raised: s[o] + raised))
        if lift is not None and table_z is not None:
            targets.append((f"(rests {o})", o, _rests(o, objs, table_z, block_size)))
        targets.append((f"(at_target {o})", o, _at_target(o, table_z)))
        for under in objs:
            if under != o:
                targets.append((f"(on {o} {under})", o, lambda s, g, under=under: s[under] + block_height))
                if hover is not None:
                    raised_by = np.array([0.0, 0.0, hover])
                    targets.append((f"(above {o} {under})", o, lambda s, g, under=under, h=raised_by: s[under] + h))
    # The gripper over a block gives way to its being at one (it carries that one over the other); a
    # block held over another gives way to any place it lies in (on a block on that one, it is at rest).
    predicates = [
        Predicate(
            atom,
            slot,
            target,
            thresholds.pop(atom, None),
            yields=atom.startswith(("(gripper_over", "(above")),
            shares_slot=atom.startswith("(rests"),
        )
        for atom, slot, target in targets
    ]
    if thresholds:
        raise ValueError(f"thresholds names no slot or atom of this domain: {sorted(thresholds)}")
    strips = strips_domain(
        n_blocks, lift=lift is not None, rests=lift is not None and table_z is not None, hover=hover is not None
    )
    return PlanningDomain.from_strips(strips, slots, predicates, reach_requires_atoms=True)


def _at_target(o: str, table_z: float | None):
    if table_z is None:
        return lambda s, g: g[o]

    def target(s, g):
        xy = g[o][..., :2]
        return np.concatenate([xy, np.full(xy.shape[:-1] + (1,), table_z)], axis=-1)

    return target


def _rests(o: str, objs: list[str], table_z: float, block_size: float):
    """Block ``o`` where it is in x and y, at the top of what lies under it: the table, or the
    highest block at least half a block lower whose centre is within half a block of its own."""
    others = [x for x in objs if x != o]

    def target(s, g):
        pos = s[o]
        support = np.full(pos.shape[:-1], table_z, dtype=np.float64)
        for x in others:
            below = s[x]
            under = (np.linalg.norm(below[..., :2] - pos[..., :2], axis=-1) < block_size / 2) & (
                below[..., 2] < pos[..., 2] - block_size / 2
            )
            support = np.where(under, np.maximum(support, below[..., 2] + block_size), support)
        return np.concatenate([pos[..., :2], support[..., None]], axis=-1)

    return target
