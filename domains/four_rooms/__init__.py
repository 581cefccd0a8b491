"""Four-rooms navigation (seed appendix C), generated from the room and door layout.

Atoms: ``(at_door D)``, ``(at_room_center R)``, ``(at_target)`` (groundable: the torso at a door,
a room centre, the goal) and the region atoms ``(in_room R)`` (in R's quadrant or in one of its
doorways: a doorway belongs to both its rooms) and ``(target_in_room R)``. Actions,
for every room R and each door D of R:

- ``move_to_room_center_R``: in R and at none of R's doors (negative preconditions, compiled to
  STRIPS) -> at R's centre;
- ``move_to_door_D_from_R``: at R's centre -> at D;
- ``move_to_room_center_R_from_door_D``: at D -> at R's centre, in R, no longer in D's other room;
- ``move_to_target_in_room_R``: at R's centre and the target in R -> at the target.

Every action that puts the torso somewhere deletes the torso's other place atoms, so a plan
state always grounds to one place.
"""

from __future__ import annotations

import numpy as np

from sb3_plan.domain import PlanningDomain
from sb3_plan.envs.four_rooms_layout import ANT_LAYOUT, DOORS, POINT_LAYOUT, ROOMS, FourRoomsLayout
from sb3_plan.planning import StripsAction, StripsDomain
from sb3_plan.predicates import Predicate, RegionPredicate
from sb3_plan.slots import Slot

LAYOUTS = {"point": POINT_LAYOUT, "ant": ANT_LAYOUT}


def strips_domain() -> StripsDomain:
    places = ["(at_target)"] + [f"(at_room_center r{r})" for r in ROOMS] + [f"(at_door d{d})" for d in DOORS]

    def elsewhere(*keep: str) -> tuple[str, ...]:
        return tuple(p for p in places if p not in keep)

    actions = []
    for room in ROOMS:
        center = f"(at_room_center r{room})"
        doors = [d for d, rooms in DOORS.items() if room in rooms]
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
            other = next(r for r in DOORS[door] if r != room)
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
    return StripsDomain("four_rooms", actions)


def domain(
    layout: str | FourRoomsLayout = "point",
    dim: int = 2,
    threshold: float = 0.45,
    torso_z: float | None = None,
) -> PlanningDomain:
    """The four-rooms domain bound to an env whose goal is the torso position.

    Args:
        layout: the room geometry, by name (``"point"``, ``"ant"``) or as a :class:`FourRoomsLayout`.
        dim: 2 when the goal is the torso's xy, 3 when it is xyz (then ``torso_z`` is the height
            the door and room-centre subgoals ask for).
        threshold: reach tolerance (m) of every place atom and of the reward.
    """
    geometry = LAYOUTS[layout] if isinstance(layout, str) else layout
    if dim not in (2, 3):
        raise ValueError(f"dim must be 2 (xy) or 3 (xyz), got {dim}")
    if dim == 3 and torso_z is None:
        raise ValueError("an xyz goal needs torso_z, the torso height of the door and room-centre subgoals")
    slots = [Slot("torso", ("achieved_goal", 0), ("desired_goal", 0), threshold, dim=dim)]

    def fixed(xy: np.ndarray):
        point = np.append(xy, torso_z) if dim == 3 else xy
        return lambda s, g: np.broadcast_to(point, s["torso"].shape).copy()

    predicates = [Predicate("(at_target)", "torso", lambda s, g: g["torso"])]
    for room in ROOMS:
        predicates.append(Predicate(f"(at_room_center r{room})", "torso", fixed(geometry.room_center(room))))
        predicates.append(RegionPredicate(f"(in_room r{room})", _in_room(geometry, room, threshold)))
        predicates.append(
            RegionPredicate(f"(target_in_room r{room})", lambda s, g, r=room: geometry.in_room(g["torso"], r))
        )
    for door in DOORS:
        predicates.append(Predicate(f"(at_door d{door})", "torso", fixed(geometry.door(door))))
    return PlanningDomain.from_strips(strips_domain(), slots, predicates)


def _in_room(geometry: FourRoomsLayout, room: str, threshold: float):
    """In the room's quadrant, or in one of its doorways (a doorway belongs to both its rooms)."""
    doors = [geometry.door(d) for d in geometry.doors_of(room)]

    def holds(s, g):
        xy = s["torso"][..., :2]
        near_door = np.any([np.linalg.norm(xy - d, axis=-1) < threshold for d in doors], axis=0)
        return geometry.in_room(xy, room) | near_door

    return holds
