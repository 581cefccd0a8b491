"""The geometry of the four-rooms task, shared by its envs and its planning domain.

Rooms are named ``<col><row>`` on the 2 x 2 grid (``00`` lower left, ``11`` upper right) and doors
by the two rooms they join (``0001`` joins ``00`` and ``01``), as in the seed paper's appendix.
The interior is centred on (0, 0); the cross walls lie on the axes.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

ROOMS = ("00", "01", "10", "11")
DOORS = {"0001": ("00", "01"), "0010": ("00", "10"), "0111": ("01", "11"), "1011": ("10", "11")}


def room_signs(room: str) -> tuple[int, int]:
    """(x sign, y sign) of a room: column 0 is x < 0, row 0 is y < 0."""
    return (1 if room[0] == "1" else -1, 1 if room[1] == "1" else -1)


@dataclass(frozen=True)
class FourRoomsLayout:
    """``half_size``: half the interior's width; ``door_offset``: a door's distance from the centre."""

    half_size: float
    door_offset: float

    def room_of(self, xy: np.ndarray) -> np.ndarray:
        """Room names of ``(..., 2+)`` positions (a position on a wall belongs to the +x / +y side)."""
        xy = np.asarray(xy)
        col = (xy[..., 0] >= 0).astype(int)
        row = (xy[..., 1] >= 0).astype(int)
        return np.char.add(col.astype(str), row.astype(str))

    def in_room(self, xy: np.ndarray, room: str) -> np.ndarray:
        sx, sy = room_signs(room)
        xy = np.asarray(xy)
        return ((xy[..., 0] >= 0) == (sx > 0)) & ((xy[..., 1] >= 0) == (sy > 0))

    def room_center(self, room: str) -> np.ndarray:
        sx, sy = room_signs(room)
        return np.array([sx, sy]) * self.half_size / 2

    def door(self, door: str) -> np.ndarray:
        """Centre of a doorway: on the wall between its two rooms, ``door_offset`` from the centre."""
        (ax, ay), (bx, by) = (room_signs(r) for r in DOORS[door])
        if ax == bx:  # rooms one above the other: the door is in the horizontal wall
            return np.array([ax * self.door_offset, 0.0])
        return np.array([0.0, ay * self.door_offset])

    def doors_of(self, room: str) -> list[str]:
        return [d for d, rooms in DOORS.items() if room in rooms]


def four_rooms_map() -> list[list[int]]:
    """A gymnasium-robotics maze map (1 = wall) of the four rooms: 11 x 11 cells, a 9 x 9 cell
    interior, cross walls on the middle row and column, one-cell doorways 3 cells from the centre."""
    n = 11
    grid = [[1] * n] + [[1] + [0] * (n - 2) + [1] for _ in range(n - 2)] + [[1] * n]
    for i in range(1, n - 1):
        grid[5][i] = 1  # horizontal wall (y = 0)
        grid[i][5] = 1  # vertical wall (x = 0)
    for row, col in ((5, 2), (5, 8), (2, 5), (8, 5)):  # doorways at x = -3, x = 3, y = 3, y = -3
        grid[row][col] = 0
    return grid


POINT_LAYOUT = FourRoomsLayout(half_size=4.5, door_offset=3.0)
"""The point mass's maze: 1 m cells."""
ANT_LAYOUT = FourRoomsLayout(half_size=9.0, door_offset=6.0)
"""The ant's maze: 2 m cells, an 18 x 18 m interior, 2 m doorways 6 m from the centre."""
