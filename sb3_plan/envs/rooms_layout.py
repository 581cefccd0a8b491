"""Rooms and doors read off a gymnasium-robotics maze map, for the room envs and their planning domain.

A map is a list of rows of cells, ``1`` a wall and anything else free (``0``, or gymnasium-robotics'
``"r"``, ``"g"``, ``"c"``). A door is a one-cell gap in a wall: a free cell with walls on two
opposite sides and free cells on the other two. The rooms are the connected groups of the other
free cells. A room is named ``<col><row>`` by its place among the rooms' centres (``00``: the
lowest x and y), a door by the two rooms it joins (``0001`` joins ``00`` and ``01``), as in the seed
paper's appendix. Positions are those of gymnasium-robotics' ``Maze`` for the same map and scaling.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

WALL = 1


class RoomsLayout:
    """The rooms and doors of one maze map at one scaling (metres per cell); see the module docstring.

    ``rooms`` are sorted by name; ``doors`` maps each door to the two rooms it joins;
    ``room_cells[room]`` are the room's ``(row, col)`` cells in map order (doorways are in no room).
    """

    def __init__(self, maze_map: Sequence[Sequence], scaling: float = 1.0):
        grid = np.array([[cell == WALL or cell == str(WALL) for cell in row] for row in maze_map], dtype=bool)
        if grid.ndim != 2 or grid.size == 0:
            raise ValueError("a maze map is a non-empty list of rows of equal length (1: wall, 0: free)")
        if not scaling > 0:
            raise ValueError(f"scaling (metres per cell) must be > 0, got {scaling!r}")
        self.walls, self.scaling = grid, float(scaling)
        self.x_center, self.y_center = grid.shape[1] / 2 * scaling, grid.shape[0] / 2 * scaling
        door_cells = [
            (r, c) for r, c in zip(*np.nonzero(~grid)) if self._is_doorway(r, c)
        ]  # fmt: skip
        labels = self._label_rooms(set(door_cells))
        if not labels:
            raise ValueError("the maze map has no free cell outside its doorways: no room to plan over")
        centres = {label: np.mean([self.cell_xy(rc) for rc in cells], axis=0) for label, cells in labels.items()}
        xs = sorted({round(float(c[0]), 6) for c in centres.values()})
        ys = sorted({round(float(c[1]), 6) for c in centres.values()})
        if len(xs) > 10 or len(ys) > 10:
            raise ValueError("rooms are named by one digit per column and row: at most 10 of each")
        name = {
            label: f"{xs.index(round(float(c[0]), 6))}{ys.index(round(float(c[1]), 6))}" for label, c in centres.items()
        }
        if len(set(name.values())) < len(name):
            raise ValueError("two rooms share a column and a row of the rooms' grid; split the map's rooms apart")
        self.rooms = tuple(sorted(name.values()))
        self.room_cells = {name[label]: tuple(cells) for label, cells in labels.items()}
        self._centres = {name[label]: centre for label, centre in centres.items()}
        room_at = {rc: name[label] for label, cells in labels.items() for rc in cells}
        found: dict[str, tuple[tuple[str, str], tuple[int, int]]] = {}  # door -> (its rooms, its cell)
        for r, c in door_cells:
            sides = [(r - 1, c), (r + 1, c)] if grid[r, c - 1] else [(r, c - 1), (r, c + 1)]
            joined = tuple(sorted({room_at.get(rc) for rc in sides} - {None}))
            if len(joined) != 2:
                raise ValueError(
                    f"the doorway cell (row {r}, col {c}) does not join two rooms (it joins {list(joined)}); "
                    "a door is a one-cell gap in a wall between two rooms"
                )
            door, k = "".join(joined), 1
            while door in found:  # a second door between the same rooms
                k += 1
                door = "".join(joined) + f"_{k}"
            found[door] = (joined, (r, c))
        self.doors = {door: found[door][0] for door in sorted(found)}
        self._door_cells = {door: found[door][1] for door in sorted(found)}
        # membership[row, col, room]: a room's cells, its doorways, and walls next to it (noisy positions)
        self._membership = np.zeros((*grid.shape, len(self.rooms)), dtype=bool)
        for room, cells in self.room_cells.items():
            for rc in cells:
                self._membership[rc][self.rooms.index(room)] = True
        for door, (r, c) in self._door_cells.items():
            for room in self.doors[door]:
                self._membership[r, c, self.rooms.index(room)] = True
        free = self._membership.copy()
        for r, c in zip(*np.nonzero(grid)):
            for dr, dc in ((-1, 0), (1, 0), (0, -1), (0, 1)):
                if 0 <= r + dr < grid.shape[0] and 0 <= c + dc < grid.shape[1]:
                    self._membership[r, c] |= free[r + dr, c + dc]

    @classmethod
    def from_maze(cls, maze) -> RoomsLayout:
        """The layout of a gymnasium-robotics ``Maze`` (``env.unwrapped.maze``)."""
        return cls(maze.maze_map, maze.maze_size_scaling)

    def _is_doorway(self, r: int, c: int) -> bool:
        rows, cols = self.walls.shape
        if not (0 < r < rows - 1 and 0 < c < cols - 1):
            return False
        up, down, left, right = self.walls[r - 1, c], self.walls[r + 1, c], self.walls[r, c - 1], self.walls[r, c + 1]
        return (up and down and not left and not right) or (left and right and not up and not down)

    def _label_rooms(self, doorways: set) -> dict[int, list[tuple[int, int]]]:
        """Connected groups (4-neighbours) of the free cells that are no doorway, each in map order."""
        label = -np.ones(self.walls.shape, dtype=int)
        count = 0
        for start in zip(*np.nonzero(~self.walls)):
            if start in doorways or label[start] >= 0:
                continue
            label[start], stack = count, [start]
            while stack:
                r, c = stack.pop()
                for rc in ((r - 1, c), (r + 1, c), (r, c - 1), (r, c + 1)):
                    inside = 0 <= rc[0] < self.walls.shape[0] and 0 <= rc[1] < self.walls.shape[1]
                    if inside and not self.walls[rc] and rc not in doorways and label[rc] < 0:
                        label[rc] = count
                        stack.append(rc)
            count += 1
        return {k: [(int(r), int(c)) for r, c in zip(*np.nonzero(label == k))] for k in range(count)}

    def cell_xy(self, rowcol) -> np.ndarray:
        """The centre of cell ``(row, col)`` (gymnasium-robotics' ``Maze.cell_rowcol_to_xy``)."""
        row, col = rowcol
        return np.array([(col + 0.5) * self.scaling - self.x_center, self.y_center - (row + 0.5) * self.scaling])

    def cells_of(self, xy: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Rows and columns of ``(..., 2+)`` positions, clipped to the map."""
        xy = np.asarray(xy, dtype=np.float64)
        rows = np.floor((self.y_center - xy[..., 1]) / self.scaling).astype(int).clip(0, self.walls.shape[0] - 1)
        cols = np.floor((xy[..., 0] + self.x_center) / self.scaling).astype(int).clip(0, self.walls.shape[1] - 1)
        return rows, cols

    def in_room(self, xy: np.ndarray, room: str) -> np.ndarray:
        """Whether positions lie in the room: in one of its cells, its doorways or a wall cell next to them."""
        rows, cols = self.cells_of(xy)
        return self._membership[rows, cols, self.rooms.index(room)]

    def room_of(self, xy: np.ndarray) -> np.ndarray:
        """The name of the (first) room each position is in; "" for none."""
        rows, cols = self.cells_of(xy)
        member = self._membership[rows, cols]
        names = np.array(self.rooms)[member.argmax(axis=-1)]
        return np.where(member.any(axis=-1), names, "")

    def room_center(self, room: str) -> np.ndarray:
        """The mean of the room's cell centres."""
        return self._centres[room].copy()

    def door(self, door: str) -> np.ndarray:
        """The centre of the door's cell."""
        return self.cell_xy(self._door_cells[door])

    def doors_of(self, room: str) -> list[str]:
        return [d for d, rooms in self.doors.items() if room in rooms]


def four_rooms_map() -> list[list[int]]:
    """The seed paper's four rooms: 11 x 11 cells, a 9 x 9 cell interior, cross walls on the middle
    row and column, one-cell doorways 3 cells from the centre."""
    n = 11
    grid = [[1] * n] + [[1] + [0] * (n - 2) + [1] for _ in range(n - 2)] + [[1] * n]
    for i in range(1, n - 1):
        grid[5][i] = 1  # horizontal wall (y = 0)
        grid[i][5] = 1  # vertical wall (x = 0)
    for row, col in ((5, 2), (5, 8), (2, 5), (8, 5)):  # doorways at x = -3, x = 3, y = 3, y = -3
        grid[row][col] = 0
    return grid


def grid_rooms_map(cols: int, rows: int, room_size: int = 4) -> list[list[int]]:
    """``cols`` x ``rows`` square rooms of ``room_size`` cells, one-cell walls between them, and a
    doorway in each wall between two neighbouring rooms, ``room_size // 2`` cells along it."""
    if min(cols, rows) < 1 or room_size < 2 or cols * rows < 2:
        raise ValueError(f"need at least two rooms of at least 2 cells, got {cols} x {rows} of {room_size}")
    step = room_size + 1
    grid = [[1] * (cols * step + 1) for _ in range(rows * step + 1)]
    for i in range(rows):
        for j in range(cols):
            for r in range(room_size):
                for c in range(room_size):
                    grid[i * step + 1 + r][j * step + 1 + c] = 0
            if j + 1 < cols:  # the wall to the right
                grid[i * step + 1 + room_size // 2][(j + 1) * step] = 0
            if i + 1 < rows:  # the wall below
                grid[(i + 1) * step][j * step + 1 + room_size // 2] = 0
    return grid


POINT_LAYOUT = RoomsLayout(four_rooms_map(), scaling=1.0)
"""The point mass's four rooms: 1 m cells."""
ANT_LAYOUT = RoomsLayout(four_rooms_map(), scaling=2.0)
"""The ant's four rooms: 2 m cells, an 18 x 18 m interior, 2 m doorways 6 m from the centre."""
