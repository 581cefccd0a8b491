"""What the maze-based four-rooms envs share: start and goal rooms, the subgoal marker."""

from __future__ import annotations

import mujoco
import numpy as np

from sb3_plan.envs.four_rooms_layout import ROOMS


class FourRoomsCells:
    """Mixin for a gymnasium-robotics MazeEnv: draws the reset and goal cells from different rooms.

    The host class has ``maze`` (a gymnasium-robotics Maze), ``maze_map``, ``layout`` and
    ``np_random``. Doorway cells are never drawn.
    """

    def _index_room_cells(self, clear_of_walls: bool = False) -> None:
        """``clear_of_walls``: only cells whose eight neighbours are free (a body wider than a wall gap)."""
        scale = self.maze.maze_size_scaling
        grid = np.array(self.maze_map) == 1
        self._cells: dict[str, list[np.ndarray]] = {room: [] for room in ROOMS}
        for r, row in enumerate(self.maze_map):
            for c, wall in enumerate(row):
                xy = self.maze.cell_rowcol_to_xy(np.array([r, c]))
                if wall or abs(xy[0]) <= scale / 2 or abs(xy[1]) <= scale / 2:
                    continue  # walls and doorway cells
                if clear_of_walls and grid[r - 1 : r + 2, c - 1 : c + 2].any():
                    continue
                self._cells[str(self.layout.room_of(xy))].append(np.array([r, c]))

    def _draw_cells(self, options: dict | None) -> dict:
        start, goal = self.np_random.choice(len(ROOMS), size=2, replace=False)
        pick = lambda room: self._cells[room][self.np_random.integers(len(self._cells[room]))]  # noqa: E731
        return {"reset_cell": pick(ROOMS[start]), "goal_cell": pick(ROOMS[goal]), **(options or {})}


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
