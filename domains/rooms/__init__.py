"""Navigation through rooms (seed appendix C, the four rooms), generated from any maze map.

The rooms and doors come from a :class:`~sb3_plan.envs.rooms_layout.RoomsLayout`, read off a
gymnasium-robotics maze map (``sb3_plan.envs.rooms_layout``). Atoms: ``(at_door D)``,
``(at_room_center R)``, ``(at_target)`` (groundable: the torso at a door, a room centre, the goal)
and the region atoms ``(in_room R)`` (in one of R's cells or doorways: a doorway belongs to both
its rooms) and ``(target_in_room R)``. Actions, for every room R and each door D of R:

- ``move_to_room_center_R``: in R and at none of R's doors (negative preconditions, compiled to
  STRIPS) -> at R's centre;
- ``move_to_door_D_from_R``: at R's centre -> at D;
- ``move_to_room_center_R_from_door_D``: at D -> at R's centre, in R, no longer in D's other room;
- ``move_to_target_in_room_R``: at R's centre and the target in R -> at the target.

Every action that puts the torso somewhere deletes the torso's other place atoms, so a plan
state always grounds to one place.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from sb3_plan.domain import PlanningDomain
from sb3_plan.envs.rooms_layout import ANT_LAYOUT, POINT_LAYOUT, RoomsLayout
from sb3_plan.planning import StripsAction, StripsDomain
from sb3_plan.predicates import Predicate, RegionPredicate
from sb3_plan.slots import Slot

LAYOUTS = {"point": POINT_LAYOUT, "ant": ANT_LAYOUT}
"""The four rooms of sb3_plan/PointFourRooms-v0 (1 m cells) and sb3_plan/AntFourRooms-v0 (2 m)."""


def strips_domain(layout: RoomsLayout) -> StripsDomain:
    places = (
        ["(at_target)"] + [f"(at_room_center r{r})" for r in layout.rooms] + [f"(at_door d{d})" for d in layout.doors]
    )

    def elsewhere(*keep: str) -> tuple[str, ...]:
        return tuple(p for p in places if p not in keep)

    actions = []
    for room in layout.rooms:
        center = f"(at_room_center r{room})"
        doors = layout.doors_of(room)
        actions.append(
            StripsAction(
                f"move_to_room_center_{room}",
                pre=(f"(in_room r{room})",),
                neg_pre=tuple(f"(at_door d{d})" for d in doors),
                add=(center,),
                delete=elsewhere(center),
            )
        )
        for door in doors:
            at_door = f"(at_door d{door})"
            other = next(r for r in layout.doors[door] if r != room)
            actions.append(
                StripsAction(
                    f"move_to_door_{door}_from_{room}", pre=(center,), add=(at_door,), delete=elsewhere(at_door)
                )
            )
            actions.append(
                StripsAction(
                    f"move_to_room_center_{room}_from_door_{door}",
                    pre=(at_door,),
                    add=(center, f"(in_room r{room})"),
                    delete=elsewhere(center) + (f"(in_room r{other})",),
                )
            )
        actions.append(
            StripsAction(
                f"move_to_target_in_room_{room}",
                pre=(center, f"(target_in_room r{room})"),
                add=("(at_target)", f"(in_room r{room})"),
                delete=elsewhere("(at_target)"),
            )
        )
    return StripsDomain(f"rooms{len(layout.rooms)}", actions)


def domain(
    layout: str | RoomsLayout | None = None,
    dim: int = 2,
    threshold: float = 0.45,
    torso_z: float | None = None,
    maze_map: Sequence[Sequence] | None = None,
    scaling: float = 1.0,
) -> PlanningDomain:
    """The rooms domain bound to an env whose goal is the torso position (gymnasium-robotics' mazes).

    Args:
        layout: the rooms, by name (``"point"``, the default, or ``"ant"``: the four rooms of
            sb3-plan's envs) or as a :class:`RoomsLayout`.
        maze_map, scaling: instead of ``layout``, a gymnasium-robotics maze map and its metres per
            cell (PointMaze 1, AntMaze 4): the layout is read off them.
        dim: 2 when the goal is the torso's xy, 3 when it is xyz (then ``torso_z`` is the height
            the door and room-centre subgoals ask for).
        threshold: reach tolerance (m) of every place atom and of the reward.
    """
    if maze_map is not None and layout is not None:
        raise ValueError("give the rooms once: layout= or maze_map=, not both")
    if maze_map is not None:
        geometry = RoomsLayout(maze_map, scaling)
    elif layout is None or isinstance(layout, str):
        layout = "point" if layout is None else layout
        if layout not in LAYOUTS:
            raise ValueError(f"unknown rooms layout {layout!r}; known: {sorted(LAYOUTS)}, or pass maze_map=")
        geometry = LAYOUTS[layout]
    else:
        geometry = layout
    if dim not in (2, 3):
        raise ValueError(f"dim must be 2 (xy) or 3 (xyz), got {dim}")
    if dim == 3 and torso_z is None:
        raise ValueError("an xyz goal needs torso_z, the torso height of the door and room-centre subgoals")
    slots = [Slot("torso", ("achieved_goal", 0), ("desired_goal", 0), threshold, dim=dim)]

    def fixed(xy: np.ndarray):
        point = np.append(xy, torso_z) if dim == 3 else xy
        return lambda s, g: np.broadcast_to(point, s["torso"].shape).copy()

    predicates = [Predicate("(at_target)", "torso", lambda s, g: g["torso"])]
    for room in geometry.rooms:
        predicates.append(Predicate(f"(at_room_center r{room})", "torso", fixed(geometry.room_center(room))))
        in_room = RegionPredicate(f"(in_room r{room})", lambda s, g, r=room: geometry.in_room(s["torso"], r), False)
        predicates.append(in_room)  # not in G: (at_target) and (target_in_room R) say where the goal is
        predicates.append(
            RegionPredicate(f"(target_in_room r{room})", lambda s, g, r=room: geometry.in_room(g["torso"], r))
        )
    for door in geometry.doors:
        predicates.append(Predicate(f"(at_door d{door})", "torso", fixed(geometry.door(door))))
    return PlanningDomain.from_strips(strips_domain(geometry), slots, predicates)
