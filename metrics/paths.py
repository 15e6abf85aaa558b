"""Shortest paths on occupancy grids: the optimal length of an episode (DESIGN.md section 5).

The graph is the free cells of a (robot-inflated) grid, 8-connected: a step to an orthogonal neighbour costs
one pixel, a diagonal step sqrt(2) pixels, and a diagonal step is allowed only when both orthogonal cells it
passes are free (no cutting corners of obstacles). Lengths are returned in metres.
"""

from __future__ import annotations

import math

import numpy as np
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import dijkstra

from metrics.errors import MetricsError

__all__ = ["grid_graph", "shortest_path_length", "shortest_path_lengths"]


def grid_graph(free: np.ndarray):
    """Sparse (H*W, H*W) adjacency of the free cells of ``free`` ((H, W) bool), edge weights in pixels."""
    free = np.asarray(free, dtype=bool)
    if free.ndim != 2:
        raise MetricsError(f"free must be a 2-D (H, W) mask, got shape {free.shape}")
    h, w = free.shape
    index = np.arange(h * w).reshape(h, w)
    rows, cols, weights = [], [], []
    for dr, dc in ((0, 1), (1, 0), (1, 1), (1, -1)):
        r0, r1 = 0, h - dr
        c0, c1 = max(0, -dc), w - max(0, dc)
        a = free[r0:r1, c0:c1] & free[r0 + dr : r1 + dr, c0 + dc : c1 + dc]
        if dr and dc:  # diagonal: both orthogonal cells it passes must be free too
            a &= free[r0 + dr : r1 + dr, c0:c1] & free[r0:r1, c0 + dc : c1 + dc]
        src = index[r0:r1, c0:c1][a]
        dst = index[r0 + dr : r1 + dr, c0 + dc : c1 + dc][a]
        rows += [src, dst]
        cols += [dst, src]
        weights += [np.full(2 * len(src), math.sqrt(2.0) if dr and dc else 1.0)]
    return coo_matrix(
        (np.concatenate(weights), (np.concatenate(rows), np.concatenate(cols))), shape=(h * w, h * w)
    ).tocsr()


def shortest_path_lengths(
    free: np.ndarray, start: tuple[int, int], goals: np.ndarray, resolution: float = 0.05, graph=None
) -> np.ndarray:
    """Shortest 8-connected path lengths, m, from cell ``start`` (row, col) to each goal cell ((K, 2) rows, cols).

    Unreachable goals (or a blocked start) give ``inf``. Pass ``graph=grid_graph(free)`` to reuse it across calls
    on one grid (building it is most of the cost).
    """
    free = np.asarray(free, dtype=bool)
    goals = np.atleast_2d(np.asarray(goals, dtype=np.int64))
    h, w = free.shape
    for r, c in [tuple(start), *map(tuple, goals)]:
        if not (0 <= r < h and 0 <= c < w):
            raise MetricsError(f"cell ({r}, {c}) lies outside the {h} x {w} grid")
    if not free[start]:
        return np.full(len(goals), np.inf)
    dist = dijkstra(graph if graph is not None else grid_graph(free), indices=start[0] * w + start[1])
    return dist[goals[:, 0] * w + goals[:, 1]] * resolution


def shortest_path_length(
    free: np.ndarray, start: tuple[int, int], goal: tuple[int, int], resolution: float = 0.05, graph=None
) -> float:
    """Shortest 8-connected path length, m, between two cells (row, col); ``inf`` when none exists."""
    return float(shortest_path_lengths(free, start, np.array([goal]), resolution, graph)[0])
