"""Scene complexity: the project's own continuous variants of BARN's five measures, scene measures, and BARN's own.

The five measures of BARN (Perille et al. 2020, "Benchmarking Metric Ground Navigation") exist here twice:

* :func:`barn_measures` (with :func:`barn_c_space` and :func:`barn_path`, from :mod:`metrics.barn`): exactly as
  BARN's released code computes them, in cells, on BARN's square-inflated configuration space along the path
  BARN's A* plans; equal to BARN's code on its 300 worlds. Reported as ``barn_<name>`` (:data:`BARN_COLUMNS`).
* :func:`scene_complexity` below: the project's own variants (names ending in ``_m`` are in metres), continuous in
  angle and range, defined next. They differ from BARN's in ray count, range cap, map border, cell-edge vs
  cell-centre distances and path planner; :mod:`metrics.barn`'s docstring lists every difference.

All measures are taken on the robot-*inflated* grid (the configuration space of the robot's centre: a cell is
blocked when the robot's disc centred there would touch an obstacle; the caller inflates, e.g. with
``scenegen.navigability.inflate``), along the shortest path of each episode on that grid, and averaged first along
the path, then over the episodes of the scene. Distances are in metres; cells outside the grid count as blocked.

Per path cell ``p`` (centre ``c_p``), with ``n`` rays at angles ``theta_k = 2 pi k / n`` and ``r_k(p)`` the length of
ray ``k`` from ``c_p`` to the first blocked sample, capped at ``max_range`` (:func:`ray_lengths`):

* distance to closest obstacle: ``d(p) = EDT(p) - R / 2``: the Euclidean distance between ``c_p`` and the nearest
  blocked cell centre, less half a cell (``R`` = resolution), i.e. to that cell's near edge (:func:`distance_map`);
  on the inflated grid it is the clearance the robot has beyond touching.
* average visibility: ``v(p) = (1 / n) sum_k r_k(p)``.
* dispersion: the number of circular alternations between *open* rays (``r_k = max_range``: nothing within range)
  and blocked rays, ``sum_k 1[open_k != open_{k+1 mod n}]``: how many ways lead out of the cell.
* characteristic dimension: ``cd(p) = min_{k < n/2} (r_k(p) + r_{k + n/2}(p))``: the width of the narrowest line
  through ``c_p`` (the free width across the narrowest axis).
* tortuosity of the path: ``L / |g - s|``: the path length over the straight-line distance between its ends
  (1 for a straight path; per episode, not per cell).

Per scene, besides the averages of the five: ``free_share`` (share of cells free on the inflated grid, where the
centre can be), ``obstacle_count`` (8-connected components of obstacle cells of the *raw* grid),
``narrowest_passage_m`` (``min_p cd(p)`` along each path, averaged over episodes: the free width for the centre at
the path's tightest point; the physical gap is that plus the robot's diameter) and ``optimal_length_m`` (mean
shortest-path length). Paths follow :mod:`metrics.paths` (8-connected, no corner cutting).
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence

import numpy as np
from scipy import ndimage
from scipy.sparse.csgraph import dijkstra

from metrics.barn import BARN_MEASURES, barn_c_space, barn_measures, barn_path
from metrics.errors import MetricsError
from metrics.paths import grid_graph

__all__ = [
    "BARN_COLUMNS",
    "COMPLEXITY_MEASURES",
    "barn_c_space",
    "barn_measures",
    "barn_path",
    "characteristic_dimension",
    "dispersion",
    "distance_map",
    "obstacle_count",
    "ray_lengths",
    "scene_barn_measures",
    "scene_complexity",
    "shortest_path_cells",
    "tortuosity",
    "visibility",
]

COMPLEXITY_MEASURES = (
    "distance_to_obstacle_m",
    "visibility_m",
    "dispersion",
    "characteristic_dimension_m",
    "tortuosity",
    "free_share",
    "obstacle_count",
    "narrowest_passage_m",
    "optimal_length_m",
)
"""Names of the per-scene measures :func:`scene_complexity` returns (the variants of BARN's five first)."""
BARN_COLUMNS = tuple(f"barn_{name}" for name in BARN_MEASURES)
"""Names of the per-scene averages :func:`scene_barn_measures` returns: BARN's five, exactly, in cells."""


def _grid(grid: np.ndarray, name: str) -> np.ndarray:
    g = np.asarray(grid)
    if g.ndim != 2 or g.size == 0:
        raise MetricsError(f"{name} must be a non-empty (H, W) grid, 1 = obstacle, got shape {g.shape}")
    return g.astype(bool)


def distance_map(blocked: np.ndarray, resolution: float = 0.05) -> np.ndarray:
    """Distance, m, from each free cell centre to the nearest blocked cell's edge (or the grid border); 0 on blocked.

    ``d = max(EDT - 1/2, 0) * R`` with EDT the exact Euclidean distance transform in cells between centres, the
    outside of the grid counting as blocked.

    Args:
        blocked: (H, W) grid, nonzero = blocked.
        resolution: R, m per cell.

    Returns:
        (H, W) float64 distances, m.
    """
    b = _grid(blocked, "blocked")
    free = np.pad(~b, 1, constant_values=False)
    edt = ndimage.distance_transform_edt(free)[1:-1, 1:-1]
    return np.where(b, 0.0, np.maximum(edt - 0.5, 0.0) * resolution)


def shortest_path_cells(free: np.ndarray, start: tuple[int, int], goal: tuple[int, int], graph=None) -> np.ndarray:
    """Cells of one shortest 8-connected path (:mod:`metrics.paths` graph) from ``start`` to ``goal``.

    Args:
        free: (H, W) bool, True = free for the robot's centre.
        start: (row, col) cell.
        goal: (row, col) cell.
        graph: ``metrics.paths.grid_graph(free)`` to reuse across calls.

    Returns:
        (K, 2) int64 (row, col) from start to goal; (0, 2) when the goal is unreachable or an end is blocked.
    """
    free = np.asarray(free, dtype=bool)
    h, w = free.shape
    for r, c in (start, goal):
        if not (0 <= r < h and 0 <= c < w):
            raise MetricsError(f"cell ({r}, {c}) lies outside the {h} x {w} grid")
    if not (free[start] and free[goal]):
        return np.zeros((0, 2), np.int64)
    s, g = start[0] * w + start[1], goal[0] * w + goal[1]
    dist, pred = dijkstra(graph if graph is not None else grid_graph(free), indices=s, return_predecessors=True)
    if not math.isfinite(dist[g]):
        return np.zeros((0, 2), np.int64)
    nodes = [g]
    while nodes[-1] != s:
        nodes.append(int(pred[nodes[-1]]))
    idx = np.array(nodes[::-1], dtype=np.int64)
    return np.stack([idx // w, idx % w], axis=1)


def ray_lengths(
    blocked: np.ndarray,
    cells: np.ndarray,
    n_rays: int = 72,
    max_range: float = 3.5,
    resolution: float = 0.05,
    step: float = 0.25,
) -> np.ndarray:
    """Length of rays cast from cell centres to the first blocked cell, m, capped at ``max_range``.

    Ray ``k`` leaves the centre of cell (r, c) at angle ``theta_k = 2 pi k / n`` (counter-clockwise from +x, x right,
    y up, row 0 on top) and is sampled every ``step`` cells; its length is the midpoint between the last free sample
    and the first sample that falls in a blocked cell or outside the grid (so it is within ``step * R / 2`` of the
    exact distance to the blocked cell's edge), or ``max_range`` when no sample within range is blocked.

    Args:
        blocked: (H, W) grid, nonzero = blocked.
        cells: (K, 2) int (row, col) of the origins.
        n_rays: Number of rays n (even, so that opposite rays pair up).
        max_range: Cap, m (default: the LiDAR range of DESIGN.md section 3).
        resolution: R, m per cell.
        step: Sampling step along a ray, cells.

    Returns:
        (K, n) float64 lengths, m.
    """
    b = _grid(blocked, "blocked")
    cells = np.asarray(cells, dtype=np.int64).reshape(-1, 2)
    if n_rays < 2 or n_rays % 2:
        raise MetricsError(f"n_rays must be an even number >= 2, got {n_rays}")
    if not (max_range > 0 and resolution > 0 and step > 0):
        raise MetricsError(f"max_range, resolution and step must be > 0, got {max_range}, {resolution}, {step}")
    h, w = b.shape
    theta = 2 * np.pi * np.arange(n_rays) / n_rays
    t = np.arange(1, math.ceil(max_range / resolution / step) + 1) * step  # cells along the ray
    out = np.empty((len(cells), n_rays))
    for i in range(0, len(cells), 256):
        chunk = cells[i : i + 256]
        x = chunk[:, 1, None, None] + 0.5 + np.cos(theta)[None, :, None] * t[None, None, :]
        y = chunk[:, 0, None, None] + 0.5 - np.sin(theta)[None, :, None] * t[None, None, :]
        cols, rows = np.floor(x).astype(np.int64), np.floor(y).astype(np.int64)
        inside = (rows >= 0) & (rows < h) & (cols >= 0) & (cols < w)
        hit = ~inside
        hit[inside] = b[rows[inside], cols[inside]]
        first = np.where(hit.any(axis=2), hit.argmax(axis=2), -1)
        out[i : i + 256] = np.where(first >= 0, (t[np.maximum(first, 0)] - step / 2) * resolution, max_range)
    return np.minimum(out, max_range)


def visibility(lengths: np.ndarray) -> np.ndarray:
    """Average visibility ``(1 / n) sum_k r_k``, m, per origin; ``lengths`` (K, n) from :func:`ray_lengths`."""
    return np.asarray(lengths, dtype=np.float64).mean(axis=1)


def dispersion(lengths: np.ndarray, max_range: float = 3.5) -> np.ndarray:
    """Circular open/blocked alternations ``sum_k 1[open_k != open_{k+1}]``, open = ray reaches ``max_range``.

    Args:
        lengths: (K, n) ray lengths, m.
        max_range: The cap used for ``lengths``, m.

    Returns:
        (K,) int64 counts (always even).
    """
    is_open = np.asarray(lengths) >= max_range - 1e-9
    return (is_open != np.roll(is_open, -1, axis=1)).sum(axis=1).astype(np.int64)


def characteristic_dimension(lengths: np.ndarray) -> np.ndarray:
    """Narrowest width through each origin ``min_{k < n/2} (r_k + r_{k+n/2})``, m; ``lengths`` (K, n), n even."""
    r = np.asarray(lengths, dtype=np.float64)
    half = r.shape[1] // 2
    return (r[:, :half] + r[:, half : 2 * half]).min(axis=1)


def tortuosity(cells: np.ndarray) -> float:
    """Path length over the straight distance between the path's end cells (>= 1); NaN for fewer than 2 cells.

    Args:
        cells: (K, 2) (row, col) of consecutive 8-connected path cells.
    """
    c = np.asarray(cells, dtype=np.float64).reshape(-1, 2)
    if len(c) < 2:
        return math.nan
    chord = float(np.hypot(*(c[-1] - c[0])))
    if chord == 0:
        return math.nan
    return float(np.hypot(*np.diff(c, axis=0).T).sum()) / chord


def obstacle_count(grid: np.ndarray) -> int:
    """Number of 8-connected components of obstacle cells of a raw (H, W) grid."""
    _, n = ndimage.label(_grid(grid, "grid"), structure=np.ones((3, 3), bool))
    return int(n)


def scene_complexity(
    grid: np.ndarray,
    inflated: np.ndarray,
    starts: Sequence[tuple[int, int]] | np.ndarray,
    goals: Sequence[tuple[int, int]] | np.ndarray,
    resolution: float = 0.05,
    n_rays: int = 72,
    max_range: float = 3.5,
) -> dict[str, float]:
    """Complexity measures of one scene over its episodes (module docstring gives every formula).

    Args:
        grid: (H, W) raw occupancy grid, 1 = obstacle (only ``obstacle_count`` uses it).
        inflated: (H, W) robot-inflated grid, 1 = blocked for the robot's centre.
        starts: (E, 2) start cells (row, col) of the episodes.
        goals: (E, 2) goal cells (row, col).
        resolution: m per cell.
        n_rays: Rays per cell (even).
        max_range: Ray cap, m.

    Returns:
        ``{name: value}`` for every name of :data:`COMPLEXITY_MEASURES` (metres where the name ends in ``_m``);
        episodes without a path are left out (NaN measures when none has one), ``n_paths`` says how many counted.
    """
    raw = _grid(grid, "grid")
    blocked = _grid(inflated, "inflated")
    if raw.shape != blocked.shape:
        raise MetricsError(f"grid {raw.shape} and inflated {blocked.shape} must have one shape")
    starts = np.asarray(starts, dtype=np.int64).reshape(-1, 2)
    goals = np.asarray(goals, dtype=np.int64).reshape(-1, 2)
    if len(starts) != len(goals) or len(starts) == 0:
        raise MetricsError(f"need as many starts as goals (>= 1), got {len(starts)} and {len(goals)}")
    free = ~blocked
    graph = grid_graph(free)
    dist = distance_map(blocked, resolution)
    paths = [shortest_path_cells(free, tuple(s), tuple(g), graph) for s, g in zip(starts, goals, strict=True)]
    paths = [p for p in paths if len(p) >= 2]
    out: dict[str, float] = {
        "free_share": float(free.mean()),
        "obstacle_count": float(obstacle_count(raw)),
        "n_paths": float(len(paths)),
    }
    if not paths:
        out.update({k: math.nan for k in COMPLEXITY_MEASURES if k not in out})
        return out
    unique, inverse = np.unique(np.concatenate(paths), axis=0, return_inverse=True)
    lengths = ray_lengths(blocked, unique, n_rays, max_range, resolution)
    per_cell = {
        "distance_to_obstacle_m": dist[unique[:, 0], unique[:, 1]],
        "visibility_m": visibility(lengths),
        "dispersion": dispersion(lengths, max_range).astype(np.float64),
        "characteristic_dimension_m": characteristic_dimension(lengths),
    }
    bounds = np.cumsum([0] + [len(p) for p in paths])
    inverse = inverse.reshape(-1)
    for name, values in per_cell.items():
        out[name] = float(np.mean([values[inverse[a:b]].mean() for a, b in itertools.pairwise(bounds)]))
    cd = per_cell["characteristic_dimension_m"]
    out["narrowest_passage_m"] = float(np.mean([cd[inverse[a:b]].min() for a, b in itertools.pairwise(bounds)]))
    out["tortuosity"] = float(np.nanmean([tortuosity(p) for p in paths]))
    steps = [np.hypot(*np.diff(p, axis=0).T).sum() * resolution for p in paths]
    out["optimal_length_m"] = float(np.mean(steps))
    return {k: out[k] for k in (*COMPLEXITY_MEASURES, "n_paths")}


def scene_barn_measures(
    grid: np.ndarray,
    starts: Sequence[tuple[int, int]] | np.ndarray,
    goals: Sequence[tuple[int, int]] | np.ndarray,
    robot_radius_cells: int,
    dispersion_radius: int = 3,
) -> dict[str, float]:
    """BARN's five measures (:func:`barn_measures`) of one scene, averaged over its episodes' BARN paths.

    Per episode: the path BARN's A* plans (:func:`barn_path`) on BARN's configuration space of ``grid``
    (:func:`barn_c_space`) from the start cell to the goal cell, then BARN's path averages. BARN rates a world by one
    path; a scene with several episodes gets the mean over the episodes whose ends are free in BARN's (square)
    configuration space and joined by a BARN path (``barn_n_paths`` says how many).

    Args:
        grid: (H, W) raw occupancy grid, 1 = obstacle.
        starts: (E, 2) start cells (row, col).
        goals: (E, 2) goal cells (row, col).
        robot_radius_cells: BARN's ``rho``, cells (BARN: 2 cells of 0.15 m; a 0.15 m robot on a 0.05 m grid: 3).
        dispersion_radius: BARN's dispersion radius, cells (3, as BARN's own run).

    Returns:
        ``{name: value}`` for every name of :data:`BARN_COLUMNS` (NaN when no episode has a BARN path) and
        ``barn_n_paths``.
    """
    c_space = barn_c_space(_grid(grid, "grid").astype(np.uint8), robot_radius_cells)
    starts = np.asarray(starts, dtype=np.int64).reshape(-1, 2)
    goals = np.asarray(goals, dtype=np.int64).reshape(-1, 2)
    rows = []
    for s, g in zip(starts, goals, strict=True):
        if c_space[tuple(s)] or c_space[tuple(g)] or tuple(s) == tuple(g):
            continue  # BARN's square footprint is larger than the disc the episode's ends were drawn for
        path = barn_path(c_space, tuple(s), tuple(g))
        if len(path) >= 2:
            rows.append(barn_measures(c_space, path, dispersion_radius))
    out = {f"barn_{k}": float(np.mean([r[k] for r in rows])) if rows else math.nan for k in BARN_MEASURES}
    out["barn_n_paths"] = float(len(rows))
    return out
