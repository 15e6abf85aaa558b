"""Pictures of scenes: occupancy maps tiled into one labelled image (for docs and ``suite show --png``)."""

from __future__ import annotations

import os
from collections.abc import Sequence

import cv2
import numpy as np

from scenegen.errors import ScenegenError

__all__ = ["montage", "write_montage"]


def montage(grids: Sequence[np.ndarray], labels: Sequence[str], columns: int = 6, scale: int = 1) -> np.ndarray:
    """Tiles (H, W) occupancy grids (1 = obstacle) into one 8-bit grey image with a label above each tile.

    Returns:
        (rows * (H*scale + 24), columns * (W*scale + 8)) uint8 image: obstacles black, free space white.
    """
    if not grids:
        raise ScenegenError("montage needs at least one grid")
    h, w = (max(g.shape[i] for g in grids) * scale for i in (0, 1))
    cell_h, cell_w = h + 24, w + 8
    rows = -(-len(grids) // columns)
    canvas = np.full((rows * cell_h, min(columns, len(grids)) * cell_w), 255, np.uint8)
    for i, (grid, label) in enumerate(zip(grids, labels, strict=True)):
        r, c = divmod(i, columns)
        tile = np.where(grid > 0, 0, 255).astype(np.uint8)
        tile = cv2.resize(tile, (grid.shape[1] * scale, grid.shape[0] * scale), interpolation=cv2.INTER_NEAREST)
        y, x = r * cell_h + 20, c * cell_w + 4
        canvas[y : y + tile.shape[0], x : x + tile.shape[1]] = tile
        cv2.putText(canvas, label, (x, y - 5), cv2.FONT_HERSHEY_SIMPLEX, 0.5, 0, 1, cv2.LINE_AA)
    return canvas


def write_montage(path: str | os.PathLike[str], grids: Sequence[np.ndarray], labels: Sequence[str], **kw) -> None:
    """Writes :func:`montage` as a PNG."""
    if not cv2.imwrite(str(path), montage(grids, labels, **kw)):
        raise ScenegenError(f"cannot write image {str(path)!r}; check the folder exists and is writable")
