"""Shared helpers of the scenegen tests: the shipped suites' location, folder snapshots and independent references."""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np

REPO = Path(__file__).resolve().parents[2]
SHIPPED_SUITES = REPO / "data" / "suites"
"""The suites committed to the repository (not ``$SCENEBENCH_DATA``: the tests judge what is shipped)."""


def folder_bytes(folder: Path) -> dict[str, bytes]:
    """Every file under ``folder`` by its relative POSIX path, with its bytes."""
    return {p.relative_to(folder).as_posix(): p.read_bytes() for p in sorted(folder.rglob("*")) if p.is_file()}


def pixel_centres(shape: tuple[int, int], height_m: float, resolution: float) -> tuple[np.ndarray, np.ndarray]:
    """DESIGN.md section 2, written out here: pixel (r, c) has centre x = (c + 0.5) res, y = height - (r + 0.5) res."""
    rows, cols = np.indices(shape)
    return (cols + 0.5) * resolution, height_m - (rows + 0.5) * resolution


def reference_inflate(grid: np.ndarray, radius_px: float) -> np.ndarray:
    """Robot-inflated grid by shifting and OR-ing: a cell is blocked when an obstacle pixel centre (or a cell outside
    the scene) lies within ``radius_px`` pixels of its centre. Pure numpy, independent of OpenCV's dilate.

    ``radius_px`` is rounded to 1e-9 px first, so 0.15 m / 0.05 m/px (2.9999999999999996 in floating point) is the
    3 px radius it stands for.
    """
    radius_px = round(radius_px, 9)
    k = int(np.floor(radius_px))
    padded = np.pad(grid.astype(bool), k, constant_values=True)
    h, w = grid.shape
    out = np.zeros((h, w), bool)
    for dy in range(-k, k + 1):
        for dx in range(-k, k + 1):
            if dx * dx + dy * dy <= radius_px * radius_px + 1e-9:
                out |= padded[k + dy : k + dy + h, k + dx : k + dx + w]
    return out


def boundary_cells(grid: np.ndarray) -> np.ndarray:
    """Cells within one pixel of an obstacle boundary: where a 3 x 3 dilation and erosion of the grid differ."""
    kernel = np.ones((3, 3), np.uint8)
    dilated = cv2.dilate(grid, kernel, borderType=cv2.BORDER_REPLICATE)
    eroded = cv2.erode(grid, kernel, borderType=cv2.BORDER_REPLICATE)
    return dilated != eroded
