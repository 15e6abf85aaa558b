"""Pictures of scenes: occupancy maps tiled into one labelled image (for docs and ``suite show --png``), optionally
with the episodes' starts and goals marked on each map."""

from __future__ import annotations

import os
from collections.abc import Mapping, Sequence

import cv2
import numpy as np

from scenegen.errors import ScenegenError

__all__ = ["MARKER_COLOURS", "montage", "write_montage"]

MARKER_COLOURS: Mapping[str, tuple[int, int, int]] = {"start": (0, 170, 0), "goal": (0, 0, 230)}
"""BGR colour of each marker kind of :func:`montage`: starts green, goals red (drawn in this order)."""
_LABEL_H, _PAD_W, _KEY_H = 24, 8, 22


def _marker_radius(scale: int) -> int:
    """Radius, px, of a marker disc on a tile drawn at ``scale`` px per cell."""
    return max(2, scale + 1)


def _check_markers(markers: Sequence[Mapping[str, np.ndarray]], grids: Sequence[np.ndarray]) -> None:
    if len(markers) != len(grids):
        raise ScenegenError(f"montage got {len(markers)} marker sets for {len(grids)} grids; give one per grid")
    for i, (marks, grid) in enumerate(zip(markers, grids, strict=True)):
        for kind, cells in marks.items():
            if kind not in MARKER_COLOURS:
                raise ScenegenError(f"marker kind {kind!r} of grid {i} is unknown; use one of {sorted(MARKER_COLOURS)}")
            cells = np.asarray(cells)
            if cells.size == 0:
                continue
            inside = cells.ndim == 2 and cells.shape[1] == 2 and (cells >= 0).all()
            if not inside or (cells[:, 0] >= grid.shape[0]).any() or (cells[:, 1] >= grid.shape[1]).any():
                raise ScenegenError(
                    f"{kind} markers of grid {i} must be (K, 2) (row, col) cells inside its {grid.shape} grid, got "
                    f"{cells.tolist()[:4]}; convert world points with OccupancyMap.world_to_cell"
                )


def montage(
    grids: Sequence[np.ndarray],
    labels: Sequence[str],
    columns: int = 6,
    scale: int = 1,
    markers: Sequence[Mapping[str, np.ndarray]] | None = None,
) -> np.ndarray:
    """Tiles (H, W) occupancy grids (1 = obstacle) into one 8-bit image with a label above each tile.

    Args:
        grids: (H, W) grids, row 0 at the top (largest y).
        labels: One label per grid.
        columns: Tiles per row.
        scale: Pixels per grid cell (nearest-neighbour upscaling).
        markers: Optional, one mapping per grid from a marker kind of :data:`MARKER_COLOURS` (``"start"``,
            ``"goal"``) to a (K, 2) int array of (row, col) cells of that grid (``OccupancyMap.world_to_cell`` of
            the world points). Each cell gets a filled disc of radius ``max(2, scale + 1)`` px centred on the cell's
            centre, starts first, goals over them.

    Returns:
        Without markers: a (rows * (H*scale + 24), columns * (W*scale + 8)) uint8 grey image, obstacles black, free
        space white. With markers: the same tiles as a BGR (rows * (H*scale + 24) + 22, columns * (W*scale + 8), 3)
        uint8 image, with a key of the marker colours in the 22 px strip at the bottom.
    """
    if not grids:
        raise ScenegenError("montage needs at least one grid")
    if markers is not None:
        _check_markers(markers, grids)
    h, w = (max(g.shape[i] for g in grids) * scale for i in (0, 1))
    cell_h, cell_w = h + _LABEL_H, w + _PAD_W
    rows = -(-len(grids) // columns)
    shape: tuple[int, ...] = (rows * cell_h, min(columns, len(grids)) * cell_w)
    if markers is not None:
        shape = (shape[0] + _KEY_H, shape[1], 3)
    canvas = np.full(shape, 255, np.uint8)
    black = 0 if markers is None else (0, 0, 0)
    for i, (grid, label) in enumerate(zip(grids, labels, strict=True)):
        r, c = divmod(i, columns)
        tile = np.where(grid > 0, 0, 255).astype(np.uint8)
        tile = cv2.resize(tile, (grid.shape[1] * scale, grid.shape[0] * scale), interpolation=cv2.INTER_NEAREST)
        y, x = r * cell_h + 20, c * cell_w + 4
        canvas[y : y + tile.shape[0], x : x + tile.shape[1]] = tile if markers is None else tile[:, :, None]
        cv2.putText(canvas, label, (x, y - 5), cv2.FONT_HERSHEY_SIMPLEX, 0.5, black, 1, cv2.LINE_AA)
        if markers is not None:
            for kind, colour in MARKER_COLOURS.items():
                for row, col in np.asarray(markers[i].get(kind, np.zeros((0, 2))), dtype=np.int64).reshape(-1, 2):
                    centre = (int(x + col * scale + scale // 2), int(y + row * scale + scale // 2))
                    cv2.circle(canvas, centre, _marker_radius(scale), colour, -1, cv2.LINE_AA)
    if markers is not None:
        base, x = shape[0] - _KEY_H // 2, 10
        for kind, colour in MARKER_COLOURS.items():
            cv2.circle(canvas, (x, base), 5, colour, -1, cv2.LINE_AA)
            cv2.putText(canvas, kind, (x + 10, base + 5), cv2.FONT_HERSHEY_SIMPLEX, 0.45, black, 1, cv2.LINE_AA)
            x += 70
    return canvas


def write_montage(path: str | os.PathLike[str], grids: Sequence[np.ndarray], labels: Sequence[str], **kw) -> None:
    """Writes :func:`montage` as a PNG (keyword arguments as :func:`montage`'s)."""
    if not cv2.imwrite(str(path), montage(grids, labels, **kw)):
        raise ScenegenError(f"cannot write image {str(path)!r}; check the folder exists and is writable")
