"""What the maze-based room envs share: start and goal rooms, the subgoal marker."""

from __future__ import annotations

import mujoco
import numpy as np


class RoomCells:
    """Mixin for a gymnasium-robotics MazeEnv: draws the reset and goal cells from different rooms.

    The host class has ``layout`` (a :class:`~sb3_plan.envs.rooms_layout.RoomsLayout` of its map) and
    ``np_random``. Doorway cells are never drawn.
    """

    def _index_room_cells(self, clear_of_walls: bool = False) -> None:
        """``clear_of_walls``: only cells whose eight neighbours are free (a body wider than a wall gap)."""
        walls = self.layout.walls
        self._cells = {
            room: [np.array(rc) for rc in cells if not (clear_of_walls and walls[rc[0] - 1 : rc[0] + 2, rc[1] - 1 : rc[1] + 2].any())]
            for room, cells in self.layout.room_cells.items()
        }  # fmt: skip
        empty = sorted(room for room, cells in self._cells.items() if not cells)
        if empty:
            raise ValueError(f"rooms {empty} have no cell to start or end in; make them larger")

    def _draw_cells(self, options: dict | None) -> dict:
        rooms = self.layout.rooms
        start, goal = self.np_random.choice(len(rooms), size=2, replace=False)
        pick = lambda room: self._cells[room][self.np_random.integers(len(self._cells[room]))]  # noqa: E731
        return {"reset_cell": pick(rooms[start]), "goal_cell": pick(rooms[goal]), **(options or {})}


class TorsoSubgoalMarker:
    """Mixin: draws the wrapper's ``{"torso": ...}`` subgoal as a translucent sphere in renders."""

    _subgoal_marker: np.ndarray | None = None

    def set_subgoal_marker(self, subgoal: dict[str, np.ndarray] | None) -> None:
        """Show a subgoal, ``{"torso": xy or xyz}``; None hides it."""
        self._subgoal_marker = None if subgoal is None or "torso" not in subgoal else np.asarray(subgoal["torso"])

    def _add_subgoal_marker(self, mujoco_env, size: float, alpha: float, height: float | None = None) -> None:
        """Queue the marker on ``mujoco_env``'s viewer; ``height`` is the z of a 2-d subgoal."""
        if self._subgoal_marker is None or self.render_mode is None:
            return
        pos = self._subgoal_marker if height is None else np.append(self._subgoal_marker[:2], height)
        mujoco_env.mujoco_renderer._get_viewer(self.render_mode).add_marker(
            pos=pos,
            size=np.full(3, size),
            rgba=np.array([1.0, 0.6, 0.0, alpha]),
            type=mujoco.mjtGeom.mjGEOM_SPHERE,
            label="",
        )
