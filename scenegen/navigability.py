"""Navigability on the robot-inflated grid: which free cells a disc robot can occupy, and whether they connect.

Inflation marks a cell blocked when an obstacle pixel centre lies within the robot radius of its centre (a disc
kernel of radius ``robot_radius / resolution`` pixels). Cells outside the scene count as obstacles, so a scene
without boundary walls still keeps the robot inside it. Connectivity is 8-connected, the same neighbourhood the
shortest-path length of the runner uses.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from scenegen.raster import DEFAULT_RESOLUTION

ROBOT_RADIUS = 0.15
"""m. The default robot's radius (DESIGN.md section 3: a 0.15 m disc), the one default every module that inflates a
map, draws episodes or sizes a robot falls back to."""

__all__ = ["ROBOT_RADIUS", "Navigability", "clearance_m", "disc_kernel", "inflate", "navigability"]


def disc_kernel(radius_px: float) -> np.ndarray:
    """Square uint8 kernel with ones where (dx^2 + dy^2) <= radius_px^2 (a digital disc)."""
    # 0.15 m / 0.05 m/px is 2.9999999999999996 in floating point: round before flooring so it is 3 px.
    radius_px = round(radius_px, 9)
    k = int(np.floor(radius_px))
    dy, dx = np.mgrid[-k : k + 1, -k : k + 1]
    return ((dx * dx + dy * dy) <= radius_px * radius_px + 1e-9).astype(np.uint8)


def inflate(grid: np.ndarray, radius_m: float, resolution: float = DEFAULT_RESOLUTION) -> np.ndarray:
    """Grid inflated by a disc of ``radius_m`` metres; (H, W) uint8, 1 = blocked for the robot's centre."""
    kernel = disc_kernel(radius_m / resolution)
    return cv2.dilate(grid, kernel, borderType=cv2.BORDER_CONSTANT, borderValue=1)


def clearance_m(grid: np.ndarray, resolution: float = DEFAULT_RESOLUTION) -> np.ndarray:
    """Distance in metres from each free cell centre to the nearest obstacle edge (or scene border); 0 on obstacles.

    Euclidean distance transform between pixel centres, minus half a pixel for the obstacle pixel's extent.
    """
    padded = cv2.copyMakeBorder(1 - grid, 1, 1, 1, 1, cv2.BORDER_CONSTANT, value=0)
    dist = cv2.distanceTransform(padded, cv2.DIST_L2, cv2.DIST_MASK_PRECISE)[1:-1, 1:-1]
    return np.where(grid == 0, np.maximum(dist - 0.5, 0.0) * resolution, 0.0)


@dataclass(frozen=True)
class Navigability:
    """Result of :func:`navigability`.

    Attributes:
        region: (H, W) bool, the largest 8-connected component of free cells on the inflated grid.
        share: Fraction of all inflated-free cells that ``region`` holds, in [0, 1].
        n_components: Number of 8-connected free components on the inflated grid.
        free_cells: Number of inflated-free cells.
    """

    region: np.ndarray
    share: float
    n_components: int
    free_cells: int

    def ok(self, min_share: float) -> bool:
        """True when the main region exists and holds at least ``min_share`` of the free cells."""
        return self.free_cells > 0 and self.share >= min_share


def navigability(grid: np.ndarray, robot_radius: float, resolution: float = DEFAULT_RESOLUTION) -> Navigability:
    """Connected free space for a disc robot of ``robot_radius`` m on a (H, W) occupancy grid."""
    free = (inflate(grid, robot_radius, resolution) == 0).astype(np.uint8)
    n, labels, stats, _ = cv2.connectedComponentsWithStats(free, connectivity=8)
    total = int(free.sum())
    if n <= 1:
        return Navigability(np.zeros(grid.shape, bool), 0.0, 0, total)
    areas = stats[1:, cv2.CC_STAT_AREA]
    main = 1 + int(np.argmax(areas))
    return Navigability(labels == main, float(areas.max()) / total, n - 1, total)
