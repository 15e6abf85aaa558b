"""``cellular-v0``: BARN's cellular-automaton obstacle fields (Perille et al., 2020).

Cells start filled with probability ``fill``; each smoothing pass fills a cell with >= 5 of its 8 neighbours
filled and clears one with <= 1 (cells beyond the grid count as empty), otherwise leaves it. Filled cells are
merged into as few axis-aligned boxes as possible so the URDF stays small.
"""

from __future__ import annotations

from dataclasses import dataclass

import cv2
import numpy as np

from metrics.frozen_config import bounded
from scenegen.families.base import FamilyConfig, Layout
from scenegen.families.registry import register_family
from scenegen.scene import Obstacle


@dataclass(frozen=True)
class CellularConfig(FamilyConfig):
    """Attributes (besides FamilyConfig's):
    cell_size: Side of an automaton cell, m.
    fill: Initial probability that a cell is filled.
    smoothing: Number of automaton passes.
    border: Width of the band inside the walls kept free, m.
    """

    cell_size: float = bounded(0.25, 0.05, 2.0)
    fill: float = bounded(0.3, 0.0, 0.6)
    smoothing: int = bounded(4, 0, 20)
    border: float = bounded(0.4, 0.0, 2.0)
    min_free_share: float = bounded(0.85, 0.01, 1.0)  # a re-declared field keeps its bounds only when restated


def automaton(shape: tuple[int, int], fill: float, passes: int, rng: np.random.Generator) -> np.ndarray:
    """BARN's cellular automaton; returns a (rows, cols) uint8 array, 1 = filled."""
    cells = (rng.random(shape) < fill).astype(np.uint8)
    ring = np.ones((3, 3), np.float32)
    ring[1, 1] = 0
    for _ in range(passes):
        neighbours = cv2.filter2D(cells.astype(np.float32), -1, ring, borderType=cv2.BORDER_CONSTANT)
        cells = np.where(neighbours >= 5, 1, np.where(neighbours <= 1, 0, cells)).astype(np.uint8)
    return cells


def merge_rectangles(cells: np.ndarray) -> list[tuple[int, int, int, int]]:
    """Covers the filled cells with disjoint rectangles (row0, col0, row1, col1), end-exclusive.

    Row runs are extended downward while the rows below hold the same run, a greedy cover that is exact and
    usually several times smaller than one box per cell.
    """
    todo = cells.astype(bool).copy()
    rects = []
    rows, cols = todo.shape
    for r in range(rows):
        c = 0
        while c < cols:
            if not todo[r, c]:
                c += 1
                continue
            c1 = c
            while c1 < cols and todo[r, c1]:
                c1 += 1
            r1 = r + 1
            while r1 < rows and todo[r1, c:c1].all():
                r1 += 1
            todo[r:r1, c:c1] = False
            rects.append((r, c, r1, c1))
            c = c1
    return rects


@register_family("cellular-v0", CellularConfig, "BARN-style cellular-automaton obstacle fields")
def build_cellular(cfg: CellularConfig, rng: np.random.Generator) -> list[Obstacle]:
    layout = Layout(cfg)
    xmin, ymin, xmax, ymax = cfg.inner
    x0, y1 = xmin + cfg.border, ymax - cfg.border
    shape = (int((ymax - ymin - 2 * cfg.border) / cfg.cell_size), int((xmax - xmin - 2 * cfg.border) / cfg.cell_size))
    s = cfg.cell_size
    for r0, c0, r1, c1 in merge_rectangles(automaton(shape, cfg.fill, cfg.smoothing, rng)):
        # Row 0 of the automaton is the top row, as in the occupancy grid.
        center = (x0 + (c0 + c1) * s / 2, y1 - (r0 + r1) * s / 2)
        layout.add(Obstacle.box(center, ((c1 - c0) * s, (r1 - r0) * s), 0.0, cfg.height))
    return layout.obstacles
