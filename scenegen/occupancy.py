"""The occupancy map: a binary grid with its resolution and origin (:class:`OccupancyMap`), the one map type that
flows from scenegen through the world, env, runner, analysis, visit grids, similarity and complexity.

It owns the conversion between world points and cells (:meth:`OccupancyMap.world_to_cell`,
:meth:`OccupancyMap.cell_centers`); :data:`DEFAULT_RESOLUTION` is the project's one resolution; maps at different
resolutions are compared only after :func:`resample` (:func:`same_resolution` refuses otherwise). Reading and
writing map_server files is :mod:`scenegen.mapio`. Errors are :class:`scenegen.errors.MapFormatError`.
"""

from __future__ import annotations

import math
import reprlib
from dataclasses import dataclass
from typing import Any

import numpy as np

from scenegen.errors import MapFormatError

__all__ = [
    "DEFAULT_RESOLUTION",
    "OccupancyMap",
    "check_binary",
    "finite_float",
    "origin_tuple",
    "positive_float",
    "resample",
    "same_resolution",
    "shown_text",
    "shown_value",
]

DEFAULT_RESOLUTION = 0.05
"""The project's resolution, m/px: of rasterised scenes (a 10 m scene is 200 x 200), of a bare image, the default of
:func:`save_map`, and the local map's R (paper Sec. IV-C). Defined here only; other modules import it."""

_MESSAGE_VALUE_CHARS = 200
# reprlib stops early on nested or long values, so quoting one costs little however large it is
_MESSAGE_REPR = reprlib.Repr()
_MESSAGE_REPR.maxlevel = 3
_MESSAGE_REPR.maxtuple = _MESSAGE_REPR.maxlist = _MESSAGE_REPR.maxdict = _MESSAGE_REPR.maxset = 6
_MESSAGE_REPR.maxstring = _MESSAGE_REPR.maxlong = _MESSAGE_REPR.maxother = _MESSAGE_VALUE_CHARS


@dataclass(frozen=True, eq=False)
class OccupancyMap:
    """A binary occupancy grid with its map_server metadata.

    The arrays are copied on construction and made read-only, so a map can be shared freely. Equality is identity
    (arrays have no single truth value); compare ``grid`` with ``np.array_equal`` instead.

    Attributes:
        grid: ``(H, W)`` ``uint8`` array, 1 = obstacle, 0 = free. Row 0 is the TOP row (largest y), column 0 the
            left column (smallest x). Read-only.
        resolution: Cell size in m/px (> 0).
        origin: ``(x, y, yaw)`` of the lower-left corner of the lower-left pixel, in metres and radians
            (map_server convention).
        unknown: ``(H, W)`` ``bool`` mask of the cells the file marked unknown (they hold 0 or 1 in ``grid``
            according to ``unknown_as`` at load time), or ``None`` when there are none. Read-only.
    """

    grid: np.ndarray
    resolution: float
    origin: tuple[float, float, float]
    unknown: np.ndarray | None = None

    def __post_init__(self) -> None:
        grid = np.asarray(self.grid)
        if grid.ndim != 2 or grid.size == 0:
            raise MapFormatError(
                f"OccupancyMap grid must be a non-empty 2-D (H, W) array, got shape {grid.shape}; pass one row per "
                "image row"
            )
        check_binary(grid, "OccupancyMap grid")
        grid = np.ascontiguousarray(grid != 0, dtype=np.uint8).copy()
        grid.flags.writeable = False
        object.__setattr__(self, "grid", grid)
        object.__setattr__(self, "resolution", positive_float(self.resolution, "resolution", "OccupancyMap"))
        object.__setattr__(self, "origin", origin_tuple(self.origin, "OccupancyMap"))
        if self.unknown is not None:
            unknown = np.asarray(self.unknown)
            if unknown.shape != grid.shape:
                raise MapFormatError(
                    f"OccupancyMap unknown mask has shape {unknown.shape} but grid has shape {grid.shape}; pass a "
                    "mask of the grid's shape or None"
                )
            check_binary(unknown, "OccupancyMap unknown mask")
            unknown = np.ascontiguousarray(unknown != 0, dtype=bool).copy()
            unknown.flags.writeable = False
            object.__setattr__(self, "unknown", unknown)

    @property
    def shape(self) -> tuple[int, int]:
        """``(H, W)`` of the grid in pixels."""
        return (int(self.grid.shape[0]), int(self.grid.shape[1]))

    @property
    def width_m(self) -> float:
        """Width of the map in metres (``W * resolution``)."""
        return self.grid.shape[1] * self.resolution

    @property
    def height_m(self) -> float:
        """Height of the map in metres (``H * resolution``)."""
        return self.grid.shape[0] * self.resolution

    def world_to_cell(self, x: float, y: float) -> tuple[int, int]:
        """``(row, col)`` of the cell holding world point ``(x, y)`` m, clamped to the grid.

        The inverse of :meth:`cell_centers`: cell ``(r, c)`` covers map-frame ``x`` in ``[c R, (c + 1) R)`` and ``y``
        in ``(H_m - (r + 1) R, H_m - r R]`` (R the resolution, H_m the height in metres), after undoing the origin's
        shift and yaw. Points outside the map read the nearest border cell, so a pose on the map's edge (or a
        fraction of a pixel past it) still has a cell.
        """
        ox, oy, yaw = self.origin
        mx, my = x - ox, y - oy
        if yaw != 0.0:
            cos_y, sin_y = math.cos(yaw), math.sin(yaw)
            mx, my = cos_y * mx + sin_y * my, -sin_y * mx + cos_y * my
        h, w = self.shape
        # (height_m - y) / R, not H - y / R: the same float expression as every caller used before this method.
        row = math.floor((h * self.resolution - my) / self.resolution)
        col = math.floor(mx / self.resolution)
        return min(max(row, 0), h - 1), min(max(col, 0), w - 1)

    def cell_centers(self) -> tuple[np.ndarray, np.ndarray]:
        """World coordinates of every cell centre.

        Cell ``(r, c)`` has map-frame centre ``((c + 0.5) * res, (H - r - 0.5) * res)``, which is then rotated by
        the origin's yaw and shifted by its ``(x, y)``; with origin ``(0, 0, 0)`` this is DESIGN.md's
        ``x = (c + 0.5) * res, y = height_m - (r + 0.5) * res``.

        Returns:
            ``(x, y)``: two ``(H, W)`` ``float64`` arrays in metres.
        """
        h, w = self.shape
        cols = (np.arange(w, dtype=np.float64) + 0.5) * self.resolution
        rows = (h - np.arange(h, dtype=np.float64) - 0.5) * self.resolution
        mx, my = np.meshgrid(cols, rows)
        ox, oy, yaw = self.origin
        if yaw == 0.0:
            return mx + ox, my + oy
        cos_y, sin_y = math.cos(yaw), math.sin(yaw)
        return ox + cos_y * mx - sin_y * my, oy + sin_y * mx + cos_y * my


def resample(occupancy: OccupancyMap, resolution: float) -> OccupancyMap:
    """The map at ``resolution`` m/px over the same area, anchored at the origin (the lower-left corner).

    The new grid has ``ceil(W R / resolution)`` columns and as many rows by the same rule, counted from the origin, so
    where the sizes do not divide evenly the last row and column reach past the old map's top and right edges (that
    part counts as free). The rule is conservative for navigation: a new cell is an obstacle when it overlaps an
    obstacle cell by any positive area, so a one-pixel wall stays a wall at a coarser resolution; at a finer one this
    is the old cell holding the new cell's centre. Unknown cells follow the same rule. The same resolution returns
    ``occupancy`` itself.

    Raises:
        MapFormatError: ``resolution`` is not a positive number of m/px.
    """
    res = positive_float(resolution, "resolution", "resample")
    if res == occupancy.resolution:
        return occupancy
    ratio = res / occupancy.resolution  # old cells per new cell
    h, w = occupancy.shape
    new_h, new_w = (max(1, math.ceil(n / ratio - 1e-9)) for n in (h, w))

    def spans(count: int, limit: int) -> tuple[np.ndarray, np.ndarray]:
        # new cell t covers old cells [lo, hi): those it overlaps by a positive length (1e-9 cell of slack)
        t = np.arange(count, dtype=np.float64)
        lo = np.clip(np.floor(t * ratio + 1e-9), 0, limit).astype(np.int64)
        hi = np.clip(np.ceil((t + 1) * ratio - 1e-9), 0, limit).astype(np.int64)
        return lo, np.maximum(hi, lo)

    (r0, r1), (c0, c1) = spans(new_h, h), spans(new_w, w)

    def layer(values: np.ndarray) -> np.ndarray:
        # rows from the bottom (the origin's side), then any obstacle per block from an integral image
        up = np.asarray(values, dtype=np.int64)[::-1]
        table = np.zeros((h + 1, w + 1), np.int64)
        table[1:, 1:] = up.cumsum(0).cumsum(1)
        count = table[r1][:, c1] - table[r0][:, c1] - table[r1][:, c0] + table[r0][:, c0]
        return np.ascontiguousarray((count > 0)[::-1], dtype=np.uint8)

    unknown = None if occupancy.unknown is None else layer(occupancy.unknown) != 0
    return OccupancyMap(layer(occupancy.grid), res, occupancy.origin, unknown)


def same_resolution(a: OccupancyMap, b: OccupancyMap, what: str) -> None:
    """Refuses to compare two maps pixel by pixel when their cells have different sizes.

    Raises:
        MapFormatError: naming both resolutions and the fix (:func:`resample` one map to the other's resolution).
    """
    if not math.isclose(a.resolution, b.resolution, rel_tol=1e-9, abs_tol=0.0):
        raise MapFormatError(
            f"{what}: the maps have different resolutions ({a.resolution!r} and {b.resolution!r} m/px), so their "
            f"pixels are not the same size; resample one to the other's resolution first "
            f"(scenegen.occupancy.resample, or --resample on the command line)"
        )


def shown_value(value: Any) -> str:
    """``repr`` of a value read from a file, cut to about 200 characters (a message stays one readable line)."""
    return shown_text(_MESSAGE_REPR.repr(value))


def shown_text(text: str) -> str:
    """``text`` cut to about 200 characters, saying how long it was."""
    if len(text) <= _MESSAGE_VALUE_CHARS:
        return text
    return f"{text[:_MESSAGE_VALUE_CHARS]}... ({len(text)} characters)"


def check_binary(arr: np.ndarray, what: str) -> None:
    """Raises MapFormatError unless ``arr`` holds only 0 and 1 (or is bool), naming the first bad cell."""
    if arr.dtype == np.bool_:
        return
    if not (np.issubdtype(arr.dtype, np.integer) or np.issubdtype(arr.dtype, np.floating)):
        raise MapFormatError(f"{what} has dtype {arr.dtype}; pass a numeric array of 0 (free) and 1 (obstacle)")
    bad = ~((arr == 0) | (arr == 1))
    if bad.any():
        r, c = (int(v) for v in np.argwhere(bad)[0])
        raise MapFormatError(
            f"{what} is not binary: cell ({r}, {c}) holds {arr[r, c].item()!r} ({int(bad.sum())} cells not 0/1); "
            "threshold it to 0 (free) / 1 (obstacle) first, e.g. (grid > 0.5).astype(np.uint8)"
        )


def finite_float(value: Any, key: str, ctx: str) -> float:
    """A YAML scalar as a finite float; strings are parsed as yaml-cpp would (``"5e-2"``)."""
    number: float | None = None
    if isinstance(value, bool):
        number = None
    elif isinstance(value, (int, float, np.integer, np.floating)):
        number = float(value)
    elif isinstance(value, str):
        try:
            number = float(value.strip())
        except ValueError:
            number = None
    if number is None or not math.isfinite(number):
        raise MapFormatError(
            f"{ctx}: '{key}' must be a finite number, got {shown_value(value)}; write e.g. {key}: 0.05"
        )
    return number


def positive_float(value: Any, key: str, ctx: str) -> float:
    """A YAML scalar as a float > 0 (a resolution in m/px)."""
    number = finite_float(value, key, ctx)
    if number <= 0.0:
        raise MapFormatError(
            f"{ctx}: '{key}' must be > 0 (metres per pixel), got {shown_value(value)}; the default is 0.05"
        )
    return number


def origin_tuple(value: Any, ctx: str) -> tuple[float, float, float]:
    """A map_server ``origin`` as ``(x, y, yaw)`` floats, m, m, rad."""
    if isinstance(value, (str, bytes)) or not hasattr(value, "__len__") or len(value) != 3:
        raise MapFormatError(
            f"{ctx}: 'origin' must be 3 numbers [x, y, yaw] (metres, metres, radians), got {shown_value(value)}; "
            "write e.g. origin: [0.0, 0.0, 0.0]"
        )
    x, y, yaw = (finite_float(v, "origin", ctx) for v in value)
    return (x, y, yaw)
