"""Occupancy maps (map_server YAML, PNG/PGM, any resolution) -> a Scene of few axis-aligned boxes, exact on the grid.

The occupied cells are cut into rectangles by merging each row's runs of occupied cells and extending a run
downwards while the next row has the very same run (a run that changes ends a rectangle and starts another). Each
rectangle becomes a box covering exactly its cells, so rasterising the scene at the map's resolution
(:func:`scenegen.raster.rasterize`, which tests pixel centres) gives the grid back bit for bit. Runs stay
rectangles of whole cells, which is what PyBullet needs (one box shape each) and what keeps real maps to a few
hundred shapes: a wall of a real map is one long run repeated over its thickness.

Unknown cells become obstacles by default (``unknown_as="occupied"``): a robot should not drive into the part of
a building the map never saw, and the scene's edge is then closed wherever the map's is.
"""

from __future__ import annotations

import math
import os
from pathlib import Path
from typing import Literal

import numpy as np

from scenegen.errors import ImportFormatError
from scenegen.importers.sdf import ImportedWorld
from scenegen.mapio import load_map
from scenegen.occupancy import OccupancyMap
from scenegen.scene import Obstacle, Scene

__all__ = ["MAX_RECTANGLES", "grid_rectangles", "import_map", "occupancy_scene"]

MAX_RECTANGLES = 50_000
"""Most boxes a map may become (a map of noise would otherwise make a scene PyBullet cannot step quickly)."""


def grid_rectangles(grid: np.ndarray) -> list[tuple[int, int, int, int]]:
    """Rectangles ``(row0, col0, row1, col1)`` (half-open: rows row0..row1-1) whose union is the occupied cells.

    Args:
        grid: (H, W) array, non-zero = occupied.

    Returns:
        Disjoint rectangles, sorted by (row0, col0).
    """
    occ = np.asarray(grid) != 0
    padded = np.zeros((occ.shape[0], occ.shape[1] + 2), np.int8)
    padded[:, 1:-1] = occ
    edges = np.diff(padded, axis=1)
    open_runs: dict[tuple[int, int], int] = {}  # (col0, col1) -> row0
    done: list[tuple[int, int, int, int]] = []
    for r in range(occ.shape[0] + 1):
        if r < occ.shape[0]:
            starts = np.flatnonzero(edges[r] == 1)
            stops = np.flatnonzero(edges[r] == -1)
            runs = set(zip(starts.tolist(), stops.tolist(), strict=True))
        else:
            runs = set()
        for run in [k for k in open_runs if k not in runs]:
            done.append((open_runs.pop(run), run[0], r, run[1]))
        for run in runs:
            open_runs.setdefault(run, r)
    return sorted(done)


def occupancy_scene(
    occupancy: OccupancyMap,
    scene_id: str,
    *,
    unknown_as: Literal["free", "occupied"] = "occupied",
    height: float = 0.5,
    source: str = "map",
) -> ImportedWorld:
    """A map as a scene of boxes (module docstring); the scene spans the whole map.

    Args:
        occupancy: The map (its ``unknown`` mask decides unknown cells, with ``unknown_as``).
        scene_id: Scene id.
        unknown_as: ``occupied`` (default) or ``free``.
        height: Obstacle height, m.
        source: Name of the map in the scene's params and in errors.

    Returns:
        The scene and the map's origin (world frame of the scene's lower-left corner).

    Raises:
        ImportFormatError: a rotated map origin, a map with no free cell, or more than :data:`MAX_RECTANGLES` boxes.
    """
    if unknown_as not in ("free", "occupied"):
        raise ImportFormatError(f"unknown_as {unknown_as!r} must be 'free' or 'occupied'")
    ox, oy, yaw = occupancy.origin
    if abs(yaw) > 1e-12:
        raise ImportFormatError(
            f"{source}: origin yaw {yaw} rad is not 0; a rotated map_server map cannot be cut into axis-aligned boxes:"
            " rotate the image and set the yaw to 0"
        )
    grid = np.asarray(occupancy.grid).astype(bool)
    if occupancy.unknown is not None:
        grid = grid & ~occupancy.unknown if unknown_as == "free" else grid | occupancy.unknown
    if grid.all():
        raise ImportFormatError(f"{source} has no free cell (unknown_as={unknown_as!r}); nothing to navigate")
    rects = grid_rectangles(grid)
    if len(rects) > MAX_RECTANGLES:
        raise ImportFormatError(
            f"{source} becomes {len(rects)} boxes, over {MAX_RECTANGLES}; clean the map (remove speckle with a"
            " morphological opening) or downsample it"
        )
    res = float(occupancy.resolution)
    rows, cols = grid.shape
    height_m = round(rows * res, 9)  # 307 x 0.05 is 15.350000000000001 in floating point
    obstacles = tuple(
        Obstacle.box(
            ((c0 + c1) * res / 2, height_m - (r0 + r1) * res / 2),
            ((c1 - c0) * res, (r1 - r0) * res),
            height=height,
        )
        for r0, c0, r1, c1 in rects
    )
    params = {"source": source, "world_origin": [ox, oy], "resolution": res, "unknown_as": unknown_as}
    scene = Scene(scene_id, obstacles, width_m=round(cols * res, 9), height_m=height_m, family="imported",
                  params=params)  # fmt: skip
    return ImportedWorld(scene, (ox, oy), source)


def import_map(
    path: str | os.PathLike[str],
    *,
    scene_id: str | None = None,
    unknown_as: Literal["free", "occupied"] = "occupied",
    resolution: float | None = None,
) -> ImportedWorld:
    """Reads a map_server YAML or a bare PNG/PGM image as a scene of boxes (module docstring).

    Args:
        path: The YAML (its own resolution and origin), or an image.
        scene_id: Scene id (default: the file's stem).
        unknown_as: What unknown cells become, ``occupied`` (default) or ``free``.
        resolution: m/px of a bare image (default 0.05, map_server's); refused for a YAML, which has its own.

    Raises:
        MapFormatError: an unreadable map (scenegen.mapio's checks: missing keys, huge images, bad values).
        ImportFormatError: see :func:`occupancy_scene`.
    """
    p = Path(path)
    occupancy = load_map(p, unknown_as="free")
    if resolution is not None:
        if p.suffix.lower() in (".yaml", ".yml"):
            raise ImportFormatError(f"--resolution is for bare images; {p.name} sets its own resolution")
        if not (isinstance(resolution, (int, float)) and math.isfinite(resolution) and resolution > 0):
            raise ImportFormatError(f"resolution {resolution!r} must be a positive number of m/px")
        occupancy = OccupancyMap(occupancy.grid, float(resolution), occupancy.origin, occupancy.unknown)
    return occupancy_scene(occupancy, scene_id or p.stem, unknown_as=unknown_as, source=p.name)
