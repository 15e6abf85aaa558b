"""BARN's five difficulty measures, configuration space and A* path, reimplemented to match BARN's own code.

BARN (Perille, Truong, Xiao and Stone 2020, "Benchmarking Metric Ground Navigation", SSRR) rates each of its 300
worlds by five measures averaged along one planned path. This module computes them the way BARN's released code
does, not the way the paper describes them. The code is ``dperille/jackal-map-creation``: ``difficulty_quant.py``
(class ``DifficultyMetrics``, commit 947fe6f, the version whose ``main`` runs over the 300 ``test_data`` worlds) and
``gen_world_ca.py`` (``JackalMap``, ``AStarSearch``, ``Node`` and ``main``, commit c0d3039). It is an independent
reimplementation in numpy; none of BARN's code is copied. BARN's quirks are kept on purpose and flagged *(BARN)*.

Conventions: grids are row-major ``(H, W)`` arrays, 1 = occupied. Cells are ``(row, col)`` and every length is in
cells (BARN's lattice is 0.15 m per cell, but no metres appear in its measures). A step to an orthogonal
neighbour is 1 cell long and a diagonal step is sqrt(2). Outside the grid is never treated as an obstacle: rays
and searches simply stop at the border, and BARN's worlds have obstacle rows along the top and bottom instead.

Configuration space (``JackalMap._jmap_from_obs_map`` / ``_open``), :func:`barn_c_space`. The c-space has the
grid's shape. A cell is occupied when any in-grid cell within the ``(2 rho + 1) x (2 rho + 1)`` square around it
(Chebyshev distance ``<= rho``) is occupied. Cells outside the grid count as free. BARN uses ``rho =
jackal_radius = 2`` cells, which gives a 5 x 5 footprint (0.75 m).

Measures of one c-space cell ``p``, as ``DifficultyMetrics`` computes them:

* distance to the closest obstacle (``_dist_closest_wall``), ``d(p) = min_o |p - o|``. This is the Euclidean
  distance between the centres of ``p`` and the nearest occupied cell ``o`` (BARN pops cells from a priority
  queue in order of their Euclidean distance to ``p``, which gives the exact centre-to-centre distance transform).
  It is 0 on an occupied cell. The border does not count. When the grid has no occupied cell at all it is
  ``(H - 1) / 2`` under Python 2 integer division, i.e. ``(H - 1) // 2`` *(BARN ran Python 2)*.
* average visibility (``_avg_vis_cell``), ``v(p) = (1/8) sum_u n_u(p) |u|`` over the 8 directions ``u`` in
  ``{-1, 0, 1}^2 \\ {0}``. ``n_u(p)`` is the number of consecutive free in-grid cells ``p, p + u, p + 2u, ...``,
  the origin itself included, before the first occupied cell or the border. There is no range cap. A ray that
  leaves the grid still counts with its free run *(BARN)*. For a cardinal ray, ``n_u`` is the distance from the
  origin cell's rear edge (the one facing away from the ray) to the obstacle's near edge. That is half a cell
  longer than the distance from the centre to that edge. An occupied ``p`` gives 0.
* dispersion (``_cell_dispersion``) with radius ``R`` (BARN's ``main`` and ``gen_world_ca.main`` use ``R = 3``).
  BARN uses 16 directions ``m_i`` in the order of :data:`BARN_DISPERSION_MOVES`: the 8 king moves plus 8 knight
  moves. A direction is *walled* when one of its first ``s_i`` lattice points ``p + k m_i`` (``k = 1..s_i``) lies in
  the grid and is occupied. Points outside the grid never count as walls. BARN steps ``count`` by 2 when
  ``m_i[0] == 2 or m_i[1] == 2`` and by 1 otherwise, while ``count < R``. So ``s_i = ceil(R / 2)`` for the knight
  moves with a **+2** component and ``s_i = R`` for all the others, *including the knight moves with a -2
  component* *(BARN: the test misses -2, so those rays reach 3 knight steps instead of 2 when R = 3)*.
  ``disp(p) = sum_i [w_i != w_{(i+1) mod 16}]`` is the number of walled/unwalled changes around the list, taken
  circularly. The list is circular except that (-2, -1) and (-1, -2) are swapped *(BARN)*. An occupied ``p``
  gives -1 *(BARN)*, which then enters the path average.
* characteristic dimension (``characteristic_dimension`` / ``_distance``),
  ``cd(p) = min(H + W, min_a (f_a(p) + b_a(p)) |a|)`` over the 4 axes ``a`` in (0, 1), (1, 1), (1, 0), (1, -1).
  ``f_a`` and ``b_a`` count the consecutive free in-grid cells beyond ``p``, excluding ``p``, in the directions
  ``+a`` and ``-a`` up to the first occupied cell or the border. That equals ``n_a - 1 + n_{-a} - 1`` in the
  notation of visibility, i.e. the free width along the axis minus the cell itself. An occupied ``p`` gives -1
  *(BARN: the ``cdr = 0`` branch is overwritten)*.

Path measures (``avg_all_metrics``). The first four are averaged over **all** ``N`` entries of the path,
``(1/N) sum_j x(path_j)``, so a repeated cell counts every time it appears. BARN's path files repeat the start
(see below). The fifth is tortuosity, ``T = (sum_j |path_j - path_{j-1}|) / |path_{N-1} - path_0|``: arc length
over chord, both in cells. Repeated cells add 0 to the arc. A zero chord makes BARN divide by zero, and here it
raises :class:`~metrics.errors.MetricsError`.

Path (``JackalMap.get_path`` + ``AStarSearch.__call__``), :func:`barn_path`:

* The search runs on the c-space and needs a map of distances to the closest obstacle on it, ``d``, computed as
  above. Node ``q``'s penalty is ``P / d(q)`` when ``d(q) <= r_i`` and 0 otherwise, with ``P = 5.0`` and
  ``r_i = round(0.3 m / 0.15 m) = 2.0`` cells.
* Moves: the start expands to all 8 neighbours in the order (0,1), (1,1), (1,0), (1,-1), (0,-1), (-1,-1), (-1,0),
  (-1,1). Every other node only goes straight or turns 45 degrees relative to its ``node - parent`` direction, in
  BARN's order (e.g. heading (0, 1) allows (-1, 1), (0, 1), (1, 1)). A child must lie in the grid and be free. A
  diagonal move is refused only when *both* orthogonal cells it passes are occupied.
* Costs: ``g(child) = g(node) + |move|``. A child already in the open list whose ``g`` drops gets a new parent
  and ``f = g + h + penalty``, with ``h`` the Euclidean distance to the goal. A new child gets
  ``f = g + 0 + penalty`` *(BARN: its code reads ``child.f = child.g + child.f + penalty`` where ``child.h`` was
  meant, so new nodes carry no heuristic until an update gives them one)*. The penalty only orders the open
  list: it never enters ``g``.
* Order: the next node is the **first** node of the open list (kept in insertion order) with the smallest ``f``.
  Once expanded, a *cell* is closed for good, whatever direction it was reached from. The search ends when the
  goal is popped. Ties are common, since many ``f`` are integers, so this order decides the path.
* ``get_path`` puts the start in front of the A* path, which itself begins at the start. The start therefore
  appears twice, as in every ``path_N.npy`` of BARN.

Differences from metrics.complexity's own variants. :mod:`metrics.complexity` keeps its own, continuous versions
of the five measures. The two sets give different numbers and cannot be swapped:

* Units and grid: complexity works in metres (``resolution``). Its caller inflates the obstacles by a *disc*
  (``scenegen.navigability.inflate``). Here lengths are in cells and the c-space uses BARN's square Chebyshev
  window, in which cells outside the grid are free.
* Map border: complexity counts the outside of the grid as blocked, both for its distance map (the grid is padded
  with blocked cells) and for its rays. BARN never treats the border as an obstacle. Its distance ignores the
  border, and its visibility and characteristic-dimension runs just stop there.
* Distance to the closest obstacle: complexity uses ``max(EDT - 1/2, 0) * resolution``, i.e. centre to the
  nearest blocked cell's *edge*. BARN uses centre to the nearest occupied cell's *centre*, with no half-cell
  offset, so BARN's value is about 0.5 cell larger.
* Visibility: complexity casts 72 rays at 5 degree steps, samples them every 0.25 cell from the cell centre, and
  measures to about the first blocked edge, capped at ``max_range = 3.5 m``. BARN casts 8 lattice rays
  (cardinal and diagonal), has no cap, and counts whole free cells including the origin. That makes it half a
  step longer than centre-to-edge, and a ray that reaches the border still counts.
* Dispersion: complexity counts circular changes between rays that are *open*, i.e. reach ``max_range``, and
  blocked rays, over its 72 rays. BARN counts changes between *walled* and unwalled directions among 16 lattice
  directions within radius 3, with the asymmetric knight reach and the swapped pair described above, and
  -1 on occupied cells.
* Characteristic dimension: complexity takes the smallest sum of two opposite ray lengths over 36 axes, measured
  centre to edge on both sides. That is the free width, capped and blocked by the border. BARN uses 4 lattice
  axes and counts free cells on both sides *excluding* the cell itself. That gives the free width minus one cell
  along the axis, with no cap and the border not blocking, and -1 on occupied cells.
* Tortuosity: the same arc/chord formula. Complexity applies it to a shortest 8-connected Dijkstra path (no corner
  cutting when *either* orthogonal cell is blocked), per episode, averaged over episodes, and gives NaN for a
  zero chord. BARN applies it to one path from its penalised, turn-limited A* (no corner cutting only when *both*
  orthogonal cells are occupied), with the start repeated, and a zero chord is an error.
* Averaging: complexity averages each path's cells and then averages over episodes. BARN averages once over the
  entries of its single path, with duplicates counted each time (its start appears twice).

Why one module of ~460 lines: it mirrors BARN's two source files function by function (measures, configuration
space, A*), so that a reader can check it against them side by side; split, that correspondence would be lost.
"""

from __future__ import annotations

import heapq
import math

import numpy as np
from scipy import ndimage

from metrics.errors import MetricsError

__all__ = [
    "BARN_DISPERSION_MOVES",
    "BARN_MEASURES",
    "barn_c_space",
    "barn_measures",
    "barn_path",
]

BARN_MEASURES = (
    "distance_to_closest_obstacle",
    "average_visibility",
    "dispersion",
    "characteristic_dimension",
    "tortuosity",
)
"""Keys of :func:`barn_measures`, in the order of BARN's ``metrics_N.npy`` files."""

BARN_DISPERSION_MOVES: tuple[tuple[int, int], ...] = (
    (0, 1),
    (1, 2),
    (1, 1),
    (2, 1),
    (1, 0),
    (2, -1),
    (1, -1),
    (1, -2),
    (0, -1),
    (-2, -1),
    (-1, -1),
    (-1, -2),
    (-1, 0),
    (-2, 1),
    (-1, 1),
    (-1, 2),
)
"""BARN's 16 dispersion directions ``(d_row, d_col)`` in its order, the order in which changes are counted."""

# the 8 visibility directions in BARN's loop order (r_move, c_move in [-1, 0, 1] x [-1, 0, 1], (0, 0) skipped)
_VIS_DIRS = tuple((dr, dc) for dr in (-1, 0, 1) for dc in (-1, 0, 1) if (dr, dc) != (0, 0))
# characteristic dimension's 4 axes, in BARN's order
_CD_AXES = ((0, 1), (1, 1), (1, 0), (1, -1))
# the A* moves of the start node, and of later nodes by heading (straight or 45 degree turns), in BARN's order
_START_MOVES = ((0, 1), (1, 1), (1, 0), (1, -1), (0, -1), (-1, -1), (-1, 0), (-1, 1))
_TURN_MOVES = {
    (0, 1): ((-1, 1), (0, 1), (1, 1)),
    (1, 1): ((0, 1), (1, 1), (1, 0)),
    (1, 0): ((1, 1), (1, 0), (1, -1)),
    (1, -1): ((1, 0), (1, -1), (0, -1)),
    (0, -1): ((1, -1), (0, -1), (-1, -1)),
    (-1, -1): ((0, -1), (-1, -1), (-1, 0)),
    (-1, 0): ((-1, -1), (-1, 0), (-1, 1)),
    (-1, 1): ((-1, 0), (-1, 1), (0, 1)),
}


def _occupancy(grid: np.ndarray, name: str) -> np.ndarray:
    g = np.asarray(grid)
    if g.ndim != 2 or g.size == 0:
        raise MetricsError(f"{name} must be a non-empty (H, W) grid with 1 = occupied, got shape {g.shape}")
    if g.dtype != bool and not np.isin(g, (0, 1)).all():
        bad = np.unique(g[~np.isin(g, (0, 1))])[:5].tolist()
        raise MetricsError(f"{name} must hold only 0 (free) and 1 (occupied), got values {bad}; binarise it first")
    return g.astype(bool)


def _cell(cell, shape: tuple[int, int], name: str) -> tuple[int, int]:
    c = np.asarray(cell)
    if c.shape != (2,) or not np.issubdtype(c.dtype, np.integer):
        raise MetricsError(f"{name} must be one (row, col) pair of ints, got {cell!r}")
    r, col = int(c[0]), int(c[1])
    if not (0 <= r < shape[0] and 0 <= col < shape[1]):
        raise MetricsError(f"{name} ({r}, {col}) lies outside the {shape[0]} x {shape[1]} grid; pass a cell inside it")
    return r, col


def _repeated_sum(step: float, n: np.ndarray) -> np.ndarray:
    """``0 + step + step + ...`` (n terms) accumulated left to right, as BARN's loops add (bit-identical floats)."""
    n = np.asarray(n, dtype=np.int64)
    table = np.concatenate([[0.0], np.cumsum(np.full(max(int(n.max(initial=0)), 0), step))])
    return table[n]


def _free_runs(occ: np.ndarray, cells: np.ndarray, direction: tuple[int, int]) -> np.ndarray:
    """Free in-grid cells ``p, p + u, p + 2u, ...`` (origin included) before the first occupied cell or the border.

    Args:
        occ: (H, W) bool, True = occupied.
        cells: (K, 2) int64 origins (row, col), inside the grid.
        direction: ``u`` = (d_row, d_col), a king move.

    Returns:
        (K,) int64 run lengths (0 when the origin is occupied).
    """
    h, w = occ.shape
    t = np.arange(max(h, w) + 1)
    rows = cells[:, :1] + direction[0] * t[None, :]
    cols = cells[:, 1:] + direction[1] * t[None, :]
    inside = (rows >= 0) & (rows < h) & (cols >= 0) & (cols < w)
    free = inside & ~occ[np.clip(rows, 0, h - 1), np.clip(cols, 0, w - 1)]
    return np.cumprod(free, axis=1).sum(axis=1)


def _closest_obstacle(occ: np.ndarray) -> np.ndarray:
    """Centre-to-centre Euclidean distance, cells, from every cell to the nearest occupied cell (0 on occupied).

    The border does not count. Without any occupied cell every cell gets ``(H - 1) // 2`` (BARN's Python 2
    fallback ``(rows - 1) / 2``).
    """
    if not occ.any():
        return np.full(occ.shape, float((occ.shape[0] - 1) // 2))
    # exact EDT: sqrt of the integer squared offset to the nearest background (occupied) cell
    return ndimage.distance_transform_edt(~occ)


def _visibility(occ: np.ndarray, cells: np.ndarray) -> np.ndarray:
    total = np.zeros(len(cells))
    for dr, dc in _VIS_DIRS:
        total = total + _repeated_sum(math.sqrt(dr * dr + dc * dc), _free_runs(occ, cells, (dr, dc)))
    return total / len(_VIS_DIRS)


def _dispersion(occ: np.ndarray, cells: np.ndarray, radius: int) -> np.ndarray:
    h, w = occ.shape
    walled = np.zeros((len(cells), len(BARN_DISPERSION_MOVES)), bool)
    for i, (dr, dc) in enumerate(BARN_DISPERSION_MOVES):
        inc = 2 if (dr == 2 or dc == 2) else 1  # BARN tests +2 only: (1, -2), (-2, -1), ... advance by 1
        steps = -(-radius // inc)  # iterations of "while count < radius: count += inc"
        k = np.arange(1, steps + 1)
        rows = cells[:, :1] + dr * k[None, :]
        cols = cells[:, 1:] + dc * k[None, :]
        inside = (rows >= 0) & (rows < h) & (cols >= 0) & (cols < w)
        hit = inside & occ[np.clip(rows, 0, h - 1), np.clip(cols, 0, w - 1)]
        walled[:, i] = hit.any(axis=1)  # rays are straight: once outside the grid they stay outside
    changes = (walled != np.roll(walled, -1, axis=1)).sum(axis=1).astype(np.float64)
    return np.where(occ[cells[:, 0], cells[:, 1]], -1.0, changes)


def _characteristic_dimension(occ: np.ndarray, cells: np.ndarray) -> np.ndarray:
    h, w = occ.shape
    cd = np.full(len(cells), float(h + w))
    for dr, dc in _CD_AXES:
        beyond = (_free_runs(occ, cells, (dr, dc)) - 1) + (_free_runs(occ, cells, (-dr, -dc)) - 1)
        cd = np.minimum(cd, _repeated_sum(math.sqrt(dr * dr + dc * dc), np.maximum(beyond, 0)))
    return np.where(occ[cells[:, 0], cells[:, 1]], -1.0, cd)


def _path_mean(values: np.ndarray) -> float:
    total = 0.0
    for v in values.tolist():  # BARN's running sum, in path order
        total += v
    return total / len(values)


def barn_c_space(grid: np.ndarray, robot_radius_cells: int = 2) -> np.ndarray:
    """BARN's configuration space (``JackalMap._jmap_from_obs_map``): obstacles grown by a square of the robot's size.

    A cell is occupied when any cell of the grid within Chebyshev distance ``robot_radius_cells`` is occupied.
    Cells outside the grid count as free. The result has the grid's shape.

    Args:
        grid: (H, W) occupancy grid, 1 = occupied (BARN's ``grid_N.npy``, 0.15 m per cell).
        robot_radius_cells: ``rho``, cells the robot reaches beyond its centre cell on each side; BARN's
            ``jackal_radius = 2`` (a 5 x 5-cell footprint, 0.75 m on BARN's lattice).

    Returns:
        (H, W) int64 c-space, 1 = occupied (as BARN's ``cspace_N.npy``).
    """
    occ = _occupancy(grid, "grid")
    if isinstance(robot_radius_cells, bool) or not isinstance(robot_radius_cells, int | np.integer):
        raise MetricsError(f"robot_radius_cells must be an int number of cells (BARN: 2), got {robot_radius_cells!r}")
    if robot_radius_cells < 0:
        raise MetricsError(f"robot_radius_cells must be >= 0 cells (BARN: 2), got {robot_radius_cells}")
    size = 2 * int(robot_radius_cells) + 1
    grown = ndimage.maximum_filter(occ.astype(np.uint8), size=size, mode="constant", cval=0)
    return grown.astype(np.int64)


def barn_path(
    c_space: np.ndarray,
    start: tuple[int, int] | np.ndarray,
    goal: tuple[int, int] | np.ndarray,
    *,
    inflation_radius_cells: float = 2.0,
    penalty_factor: float = 5.0,
    repeat_start: bool = True,
) -> np.ndarray:
    """The path BARN plans on a c-space: its A* (``AStarSearch``) behind ``JackalMap.get_path``.

    The module docstring gives every rule: turns limited to 45 degrees, the near-obstacle penalty, the missing
    heuristic of new nodes and the first-minimum order of the open list. The result matches BARN's path cell
    for cell.

    Args:
        c_space: (H, W) c-space, 1 = occupied (e.g. :func:`barn_c_space`).
        start: (row, col) start cell (BARN: a free cell of column 0).
        goal: (row, col) goal cell (BARN: a free cell of the last column).
        inflation_radius_cells: ``r_i``, cells; nodes with a distance to the closest obstacle ``<= r_i`` are
            penalised (BARN: ``round(infl_rad / pgm_res) = round(0.3 / 0.15) = 2.0``).
        penalty_factor: ``P``; the penalty of such a node is ``P / d`` (BARN: 5.0).
        repeat_start: Put the start in front of the A* path, which itself starts there, as ``get_path`` does, so
            the start appears twice as in BARN's ``path_N.npy``. False gives the bare A* path.

    Returns:
        (N, 2) int64 ``(row, col)`` cells from start to goal, consecutive cells 8-adjacent (apart from the repeated
        start); (0, 2) when the goal cannot be reached (BARN then drops the world).

    Raises:
        MetricsError: If ``start`` or ``goal`` lies outside the grid or on an occupied cell (BARN raises too).
    """
    occ = _occupancy(c_space, "c_space")
    h, w = occ.shape
    s = _cell(start, occ.shape, "start")
    e = _cell(goal, occ.shape, "goal")
    for name, (r, c) in (("start", s), ("goal", e)):
        if occ[r, c]:
            raise MetricsError(f"{name} ({r}, {c}) is an occupied c-space cell; pick a free one")
    if not (math.isfinite(inflation_radius_cells) and math.isfinite(penalty_factor)):
        raise MetricsError(
            f"inflation_radius_cells and penalty_factor must be finite (BARN: 2.0 and 5.0), "
            f"got {inflation_radius_cells} and {penalty_factor}"
        )
    dist = _closest_obstacle(occ).tolist()
    g: dict[tuple[int, int], float] = {s: 0.0}
    f: dict[tuple[int, int], float] = {s: 0.0}
    parent: dict[tuple[int, int], tuple[int, int]] = {}
    # BARN scans its open list for the first node with the smallest f. The list keeps insertion order (an update
    # changes a node in place), so that node is the smallest (f, insertion index): a heap of those with stale entries
    # skipped gives the same order in O(log n) instead of O(n) per pop.
    heap: list[tuple[float, int, tuple[int, int]]] = [(0.0, 0, s)]
    order: dict[tuple[int, int], int] = {s: 0}
    in_open = {s}
    closed: set[tuple[int, int]] = set()
    while heap:
        f_cur, _, cur = heapq.heappop(heap)
        if cur not in in_open or f_cur != f[cur]:
            continue  # an entry an update superseded
        in_open.discard(cur)
        closed.add(cur)
        if cur == e:
            cells = [cur]
            while cells[-1] != s:
                cells.append(parent[cells[-1]])
            if repeat_start:
                cells.append(s)
            return np.array(cells[::-1], dtype=np.int64).reshape(-1, 2)
        if cur == s:
            moves = _START_MOVES
        else:
            p = parent[cur]
            moves = _TURN_MOVES[(cur[0] - p[0], cur[1] - p[1])]
        for dr, dc in moves:
            child = (cur[0] + dr, cur[1] + dc)
            if not (0 <= child[0] < h and 0 <= child[1] < w) or occ[child]:
                continue
            if dr and dc and occ[cur[0] + dr, cur[1]] and occ[cur[0], cur[1] + dc]:
                continue  # BARN refuses a diagonal only between two occupied cells
            if child in closed:
                continue
            child_g = g[cur] + math.sqrt(dr * dr + dc * dc)
            d = dist[child[0]][child[1]]
            if d == 0:  # only BARN's no-obstacle fallback (H - 1) // 2 with H <= 2 gets here; BARN divides by zero
                raise MetricsError(
                    f"c_space has no occupied cell and only {h} row(s), so BARN's fallback distance (H - 1) // 2 is 0 "
                    "and its A* penalty P / d divides by zero; pass a c-space with an obstacle or >= 3 rows"
                )
            penalty = penalty_factor / d if d <= inflation_radius_cells else 0
            if child in in_open:
                if child_g < g[child]:
                    parent[child] = cur
                    g[child] = child_g
                    heur = math.sqrt((child[0] - e[0]) ** 2 + (child[1] - e[1]) ** 2)
                    f[child] = child_g + heur + penalty
                    heapq.heappush(heap, (f[child], order[child], child))
            else:
                parent[child] = cur
                g[child] = child_g
                f[child] = child_g + 0 + penalty  # (BARN) "child.g + child.f + penalty" with child.f == 0: no h
                order[child] = len(order)
                heapq.heappush(heap, (f[child], order[child], child))
                in_open.add(child)
    return np.zeros((0, 2), np.int64)


def barn_measures(c_space: np.ndarray, path: np.ndarray, dispersion_radius: int = 3) -> dict[str, float]:
    """BARN's five difficulty measures of a path on a c-space (``DifficultyMetrics.avg_all_metrics``), in cells.

    Each of the first four is the mean over all path entries, a repeated cell counting every time it appears.
    Tortuosity is the arc over the chord. The module docstring gives each definition and BARN's quirks.

    Args:
        c_space: (H, W) c-space, 1 = occupied (BARN's ``cspace_N.npy``, or :func:`barn_c_space`).
        path: (N, 2) int ``(row, col)`` cells in order, N >= 2 (BARN's ``path_N.npy``, or :func:`barn_path`).
        dispersion_radius: ``R``, cells; BARN's ``main`` and its world generator pass 3.

    Returns:
        ``{name: value}`` for the names of :data:`BARN_MEASURES`, i.e. ``distance_to_closest_obstacle``,
        ``average_visibility``, ``dispersion``, ``characteristic_dimension`` (cells, dispersion a count) and
        ``tortuosity`` (ratio).

    Raises:
        MetricsError: On a non-binary or non-2-D c-space, a path that is not (N >= 2, 2) ints inside the grid,
            a path whose ends coincide (zero chord), or a radius that is not a positive int.
    """
    occ = _occupancy(c_space, "c_space")
    h, w = occ.shape
    cells = np.asarray(path)
    if cells.ndim != 2 or cells.shape[1] != 2 or len(cells) < 2 or not np.issubdtype(cells.dtype, np.integer):
        raise MetricsError(
            f"path must be an (N >= 2, 2) int array of (row, col) cells, got {cells.dtype} {cells.shape}"
        )
    cells = cells.astype(np.int64)
    outside = (cells[:, 0] < 0) | (cells[:, 0] >= h) | (cells[:, 1] < 0) | (cells[:, 1] >= w)
    if outside.any():
        r, c = cells[np.argmax(outside)].tolist()
        raise MetricsError(f"path cell ({r}, {c}) lies outside the {h} x {w} c-space; pass cells inside it")
    if isinstance(dispersion_radius, bool) or not isinstance(dispersion_radius, int | np.integer):
        raise MetricsError(f"dispersion_radius must be an int number of cells (BARN: 3), got {dispersion_radius!r}")
    if dispersion_radius < 1:
        raise MetricsError(f"dispersion_radius must be >= 1 cell (BARN: 3), got {dispersion_radius}")
    steps = np.diff(cells, axis=0).astype(np.float64)
    arc = 0.0
    for step in np.sqrt(steps[:, 0] ** 2 + steps[:, 1] ** 2).tolist():
        arc += step
    chord = math.sqrt(float((cells[-1, 0] - cells[0, 0]) ** 2 + (cells[-1, 1] - cells[0, 1]) ** 2))
    if chord == 0:
        raise MetricsError(
            f"path starts and ends at the same cell {tuple(cells[0].tolist())}: tortuosity (arc / chord) is undefined; "
            "pass a path between two different cells"
        )
    unique, inverse = np.unique(cells, axis=0, return_inverse=True)
    inverse = inverse.reshape(-1)
    per_cell = {
        "distance_to_closest_obstacle": _closest_obstacle(occ)[unique[:, 0], unique[:, 1]],
        "average_visibility": _visibility(occ, unique),
        "dispersion": _dispersion(occ, unique, int(dispersion_radius)),
        "characteristic_dimension": _characteristic_dimension(occ, unique),
    }
    out = {name: _path_mean(values[inverse]) for name, values in per_cell.items()}
    out["tortuosity"] = arc / chord
    return out
