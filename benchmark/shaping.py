"""Geodesic distance to the goal, for the progress term of the training reward (potential-based shaping).

Eq. 8's r_nav only says "you moved away from the goal"; the ``fast`` training presets add a dense progress term
``r_prog = k * (D(p_{t-1}) - D(p_t))``, where D is the shortest-path distance, m, from the robot's position to the
goal on the robot-inflated grid. It is the difference of a potential Phi = -k * D (Ng, Harada & Russell 1999,
"Policy invariance under reward transformations"), so over an episode it sums to k * (D(start) - D(end)) whatever
path was taken: it cannot be farmed by circling, and unlike the straight-line distance it does not pull the robot
into the far side of a wall. The term is off (k = 0) in the paper's configuration (Table I).

The distance follows :mod:`metrics.paths` (8-connected, no corner cutting, the grid inflated by the robot's
radius, DESIGN.md section 5). Cells the inflated grid blocks (the robot's centre can touch them at a wall without
colliding, the inflation being a digital disc) take the distance of the nearest cell with a path to the goal, so
D is finite wherever the robot can stand.
"""

from __future__ import annotations

import numpy as np
from scipy import ndimage
from scipy.sparse.csgraph import dijkstra

from metrics.paths import grid_graph
from scenegen.navigability import inflate
from scenegen.occupancy import OccupancyMap

__all__ = ["GoalDistance"]


class GoalDistance:
    """Shortest-path distances, m, to one goal at a time on a fixed occupancy grid.

    Args:
        occupancy: The scene's map (grid, resolution and origin; its cells are :meth:`OccupancyMap.world_to_cell`'s).
        robot_radius: Robot radius, m; the grid is inflated by it.
    """

    def __init__(self, occupancy: OccupancyMap, robot_radius: float) -> None:
        self.map = occupancy
        self.resolution = float(occupancy.resolution)
        self.free = inflate(np.asarray(occupancy.grid, dtype=np.uint8), robot_radius, self.resolution) == 0
        self._graph = grid_graph(self.free)  # most of the cost; built once per grid
        # For every cell, the nearest inflated-free cell (itself when free): where a blocked cell reads its value.
        _, nearest = ndimage.distance_transform_edt(~self.free, return_indices=True)
        self._nearest = (nearest[0], nearest[1])
        self.field = np.full(self.free.shape, np.inf)

    def set_goal(self, goal: tuple[float, float]) -> None:
        """Computes the field D of distances to ``goal`` (x, y) m: :attr:`field`, (H, W) float64 metres."""
        h, w = self.free.shape
        r, c = self.map.world_to_cell(*goal)
        r, c = int(self._nearest[0][r, c]), int(self._nearest[1][r, c])
        dist = dijkstra(self._graph, indices=r * w + c).reshape(h, w) * self.resolution
        # Every other cell reads the nearest cell the goal can be reached from (a blocked cell at a wall, a pocket
        # the robot cannot reach): D stays finite wherever the robot stands.
        _, nearest = ndimage.distance_transform_edt(~np.isfinite(dist), return_indices=True)
        self.field = dist[nearest[0], nearest[1]]

    def __call__(self, x: float, y: float) -> float:
        """D at world point (x, y) m, for the goal of the last :meth:`set_goal` (``inf`` before the first)."""
        return float(self.field[self.map.world_to_cell(x, y)])
