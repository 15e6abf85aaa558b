"""Rasterisation of scenes into occupancy grids (DESIGN.md section 2).

A pixel is an obstacle when its centre lies in or on an obstacle's footprint. Pixel (r, c) has centre
x = (c + 0.5) * res, y = height_m - (r + 0.5) * res, so row 0 is the top row. Testing centres (rather than
filling polygons with a scan-line rule) makes axis-aligned boxes exact to the pixel and circles exact to the
analytic disc.
"""

from __future__ import annotations

import math

import numpy as np
import shapely

from scenegen.occupancy import DEFAULT_RESOLUTION
from scenegen.scene import CIRCLE_KINDS, Obstacle, Scene

__all__ = ["DEFAULT_RESOLUTION", "grid_shape", "pixel_centers", "rasterize"]



def grid_shape(width_m: float, height_m: float, resolution: float = DEFAULT_RESOLUTION) -> tuple[int, int]:
    """(rows, cols) of the grid covering ``width_m x height_m`` metres at ``resolution`` m/px."""
    return (round(height_m / resolution), round(width_m / resolution))


def pixel_centers(
    rows: np.ndarray, cols: np.ndarray, height_m: float, resolution: float = DEFAULT_RESOLUTION
) -> tuple[np.ndarray, np.ndarray]:
    """World (x, y) in metres of the centres of pixels (rows, cols) (arrays of equal shape)."""
    return (cols + 0.5) * resolution, height_m - (rows + 0.5) * resolution


def rasterize(scene: Scene, resolution: float = DEFAULT_RESOLUTION) -> np.ndarray:
    """Occupancy grid of a scene.

    Args:
        scene: The scene.
        resolution: m/px.

    Returns:
        (H, W) uint8 array, 1 = obstacle, 0 = free, row 0 at the top (largest y).
    """
    shape = grid_shape(scene.width_m, scene.height_m, resolution)
    grid = np.zeros(shape, dtype=np.uint8)
    for obstacle in scene.obstacles:
        _burn(grid, obstacle, scene.height_m, resolution)
    return grid


def _burn(grid: np.ndarray, obstacle: Obstacle, height_m: float, res: float) -> None:
    """Sets to 1 the pixels of ``grid`` whose centres the obstacle covers."""
    xmin, ymin, xmax, ymax = obstacle.geometry.bounds
    if obstacle.kind in CIRCLE_KINDS:
        cx, cy = obstacle.center
        xmin, xmax, ymin, ymax = cx - obstacle.radius, cx + obstacle.radius, cy - obstacle.radius, cy + obstacle.radius
    # Candidate pixels: those whose centres fall in the bounding box (one pixel of slack each side).
    c0 = max(math.floor(xmin / res - 0.5) - 1, 0)
    c1 = min(math.ceil(xmax / res - 0.5) + 1, grid.shape[1] - 1)
    r0 = max(math.floor((height_m - ymax) / res - 0.5) - 1, 0)
    r1 = min(math.ceil((height_m - ymin) / res - 0.5) + 1, grid.shape[0] - 1)
    if c1 < c0 or r1 < r0:
        return
    rows, cols = np.mgrid[r0 : r1 + 1, c0 : c1 + 1]
    x, y = pixel_centers(rows, cols, height_m, res)
    if obstacle.kind in CIRCLE_KINDS:
        inside = (x - obstacle.center[0]) ** 2 + (y - obstacle.center[1]) ** 2 <= obstacle.radius**2
    else:
        inside = shapely.intersects_xy(obstacle.geometry, x, y)
    grid[r0 : r1 + 1, c0 : c1 + 1] |= inside.astype(np.uint8)
