"""``maze-v0``: a perfect maze on a square cell grid (randomised depth-first search), optionally with loops."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from metrics.frozen_config import bounded
from scenegen.families.base import FamilyConfig, Layout, check_range
from scenegen.families.registry import register_family
from scenegen.scene import Obstacle


@dataclass(frozen=True)
class MazeConfig(FamilyConfig):
    """Attributes (besides FamilyConfig's):
    cells: Maze cells along each axis (cell size = (scene width - wall thickness) / cells).
    loop_share: Share of the remaining interior walls removed after carving, making loops.
    """

    cells: int = 6
    loop_share: float = bounded(0.1, 0.0, 1.0)

    def validate(self) -> None:
        check_range(
            self,
            "cells",
            low=2,
            high=int(
                (min(self.width_m, self.height_m) - self.wall_thickness) / (self.min_passage + self.wall_thickness)
            ),
        )


def carve(n: int, rng: np.random.Generator, loop_share: float) -> tuple[np.ndarray, np.ndarray]:
    """Walls of an n x n maze.

    Returns:
        (east, north): bool arrays (n, n); ``east[r, c]`` is the wall between cell (r, c) and (r, c + 1),
        ``north[r, c]`` the wall between (r, c) and (r + 1, c) (rows counted upward in y). The last column of
        ``east`` and last row of ``north`` are the outer walls and stay True.
    """
    east = np.ones((n, n), bool)
    north = np.ones((n, n), bool)
    seen = np.zeros((n, n), bool)
    stack = [(int(rng.integers(n)), int(rng.integers(n)))]
    seen[stack[0]] = True
    while stack:
        r, c = stack[-1]
        options = [
            (r + dr, c + dc)
            for dr, dc in ((1, 0), (-1, 0), (0, 1), (0, -1))
            if 0 <= r + dr < n and 0 <= c + dc < n and not seen[r + dr, c + dc]
        ]
        if not options:
            stack.pop()
            continue
        nr, nc = options[int(rng.integers(len(options)))]
        if nr != r:
            north[min(r, nr), c] = False
        else:
            east[r, min(c, nc)] = False
        seen[nr, nc] = True
        stack.append((nr, nc))
    interior = [("e", r, c) for r in range(n) for c in range(n - 1) if east[r, c]]
    interior += [("n", r, c) for r in range(n - 1) for c in range(n) if north[r, c]]
    for i in rng.permutation(len(interior))[: round(loop_share * len(interior))]:
        kind, r, c = interior[i]
        (east if kind == "e" else north)[r, c] = False
    return east, north


def _runs(flags: np.ndarray) -> list[tuple[int, int]]:
    """Maximal runs [start, end) of True in a 1-D bool array, so collinear wall pieces merge into one box."""
    runs, start = [], None
    for i, flag in enumerate([*flags.tolist(), False]):
        if flag and start is None:
            start = i
        elif not flag and start is not None:
            runs.append((start, i))
            start = None
    return runs


@register_family("maze-v0", MazeConfig, "a perfect maze (depth-first search) with optional loops")
def build_maze(cfg: MazeConfig, rng: np.random.Generator) -> list[Obstacle]:
    layout = Layout(cfg)
    n, t = cfg.cells, cfg.wall_thickness
    # Wall centre lines at t/2 + k * cell, so the outer lines coincide with the boundary walls.
    sx, sy = (cfg.width_m - t) / n, (cfg.height_m - t) / n
    east, north = carve(n, rng, cfg.loop_share)
    for c in range(n - 1):
        x = t / 2 + (c + 1) * sx
        for a, b in _runs(east[:, c]):
            y0, y1 = t / 2 + a * sy - t / 2, t / 2 + b * sy + t / 2
            layout.add(Obstacle.box((x, (y0 + y1) / 2), (t, y1 - y0), 0.0, cfg.height, "wall"))
    for r in range(n - 1):
        y = t / 2 + (r + 1) * sy
        for a, b in _runs(north[r, :]):
            x0, x1 = t / 2 + a * sx - t / 2, t / 2 + b * sx + t / 2
            layout.add(Obstacle.box(((x0 + x1) / 2, y), (x1 - x0, t), 0.0, cfg.height, "wall"))
    return layout.obstacles
