"""Exact binary correlation driven by the template's corners: the ``corners`` backend of :mod:`metrics._matching`.

The correlation of a binary template T (h x w) with a binary image I at top-left (x, y) is
``C[y, x] = sum_{i, j} T[i, j] I[y + i, x + j]``. Summing by parts in both directions turns it into a sum over the
template's *corners*:

    C[y, x] = sum_{i, j} D[i, j] II[y + i, x + j],   D[i, j] = T[i, j] - T[i-1, j] - T[i, j-1] + T[i-1, j-1],

with ``II[a, b] = sum_{r < a, s < b} I[r, s]`` the integral image ((H + 1) x (W + 1)) and T zero outside its
h x w box, so D is (h + 1) x (w + 1) with values in {-2, ..., 2}, non-zero only where T's outline turns. Local maps
are outlines (a dilated scan, ~14 % of the pixels set): a 60 x 60 one has ~125 corners per rotation against its
~420 set pixels and the 3,600 products per position of a dense convolution.

Two layout choices make the sum fast:

* **One shift per corner.** With II stored flat (row stride W + 1) and the output at the same stride, corner
  (i, j) adds the contiguous run ``II_flat[p + i (W + 1) + j]`` for all output positions p at once: one long
  vectorised add per corner (the w columns per row that are not valid positions ride along and are never scored).
* **uint16 wrap-around.** Only C itself needs to be exact, and 0 <= C <= h w < 2**16; sums modulo 2**16 of the
  integral image's low 16 bits therefore give C exactly, in 16-bit lanes (16 per AVX2 instruction). A +-2
  corner counts as two +-1 corners; the +1s and -1s are equally many (D sums to 0), so they are added in pairs,
  four pairs per pass over a tile of the output that stays in L1.

Every count equals that of the other backends, and scoring follows :mod:`metrics._matching` to the bit:
``z = (N C - S_t S_w) u`` with ``u = Wt / sqrt(S_w (N - S_w))`` (0 on constant windows), the integer numerator
rounded once in the same float type; a column keeps its largest z and the first position (row-major) that has it.
So the choice of backend never changes a result.

The kernels are compiled by numba once per machine (cached next to this file, or in ``NUMBA_CACHE_DIR``) and
release the GIL; :class:`CornerMatcher` spreads columns over a few threads that take work as they become free, so
on a busy machine a thread that shares a core with another job simply does less of it.
"""

from __future__ import annotations

import os
from concurrent.futures import ThreadPoolExecutor

import numba
import numpy as np

__all__ = ["CornerMatcher", "free_cores"]

_TILE = 4096
"""Output positions per pass of the corner sums: 8 KB of uint16 accumulators, measured best of 1024-4096."""
_JUNK = -1e30
"""Added to z at the stride's non-positions: finite in float32 (the fastmath maximum assumes no inf), and below
any real z (|z| <= N^2 max Wt), so never a maximum."""
_COLUMNS_PER_TASK = 30
"""Columns a thread takes at a time: each task starts from corners (chaining does not cross tasks), so larger is
cheaper, while 12 tasks for one map's 360 angles still balance two threads on a busy machine."""


def free_cores() -> int:
    """Cores this process may use that no other task is running on right now, at least 1.

    Read from ``/proc/loadavg``'s count of runnable tasks (this one included), an instantaneous figure, unlike the
    load averages, which lag a new job by a minute; elsewhere from the 1-minute load average. A wrong guess costs
    little: :class:`CornerMatcher`'s threads take work as they become free, so one that shares a core simply does
    less of it.
    """
    usable = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)
    try:
        with open("/proc/loadavg", encoding="ascii") as f:
            busy = float(int(f.read().split()[3].split("/")[0]) - 1)
    except (OSError, ValueError, IndexError):
        try:
            busy = os.getloadavg()[0]
        except OSError:
            busy = 0.0
    return max(1, min(usable, round(usable - busy)))


@numba.njit(cache=True, nogil=True)
def _signed_corners(template: np.ndarray, stride: int, padded: np.ndarray, plus: np.ndarray,
                    minus: np.ndarray) -> tuple[int, int]:  # fmt: skip
    """Flat offsets ``i * stride + j`` of D's +1 and -1 entries (+-2 written twice); returns both counts.

    ``padded``: (h + 2, w + 2) int32 scratch whose border is 0 (the template is copied inside), so D needs no
    bounds tests.
    """
    h, w = template.shape
    for i in range(h):
        for j in range(w):
            padded[i + 1, j + 1] = template[i, j]
    n_plus = 0
    n_minus = 0
    for i in range(h + 1):
        for j in range(w + 1):
            v = padded[i + 1, j + 1] - padded[i, j + 1] - padded[i + 1, j] + padded[i, j]
            if v == 0:
                continue
            offset = i * stride + j
            while v > 0:
                plus[n_plus] = offset
                n_plus += 1
                v -= 1
            while v < 0:
                minus[n_minus] = offset
                n_minus += 1
                v += 1
    return n_plus, n_minus


@numba.njit(cache=True, nogil=True, fastmath=True)
def _tile_scores(acc: np.ndarray, s_w: np.ndarray, u: np.ndarray, junk: np.ndarray, s_t: int, n: int,
                 z: np.ndarray) -> float:  # fmt: skip
    """z = (N C - S_t S_w) u + junk over one tile, written to ``z`` (the dtype of ``u``); returns its maximum.

    The numerator is an exact integer; one rounding follows, in ``u``'s dtype: float32 for N^2 <= 2**24 exactly
    as the dense backends compute it (same bits), float64 beyond. No inf or NaN occurs, so fastmath may
    vectorise the maximum.
    """
    top = u.dtype.type(_JUNK)
    n_f = u.dtype.type(n)
    s_t_f = u.dtype.type(s_t)
    for t in range(acc.shape[0]):
        # Products and difference are integers below 2**24 (float32) or 2**53 (float64): exact in either order.
        value = (n_f * u.dtype.type(acc[t]) - s_t_f * s_w[t]) * u[t] + junk[t]
        z[t] = value
        top = max(top, value)
    return top


@numba.njit(cache=True, nogil=True)
def _delta_terms(previous: np.ndarray, template: np.ndarray, stride: int, plus: np.ndarray,
                 minus: np.ndarray) -> tuple[int, int]:  # fmt: skip
    """Flat offsets ``i * stride + j`` of the pixels ``template`` sets and ``previous`` does not (``plus``) and the
    other way round (``minus``); returns both counts."""
    h, w = template.shape
    n_plus = 0
    n_minus = 0
    for i in range(h):
        for j in range(w):
            d = np.int32(template[i, j]) - np.int32(previous[i, j])
            if d > 0:
                plus[n_plus] = i * stride + j
                n_plus += 1
            elif d < 0:
                minus[n_minus] = i * stride + j
                n_minus += 1
    return n_plus, n_minus


@numba.njit(cache=True, nogil=True)
def _add_terms(a: np.ndarray, source: np.ndarray, plus: np.ndarray, n_plus: int, minus: np.ndarray,
               n_minus: int, p0: int) -> None:  # fmt: skip
    """``a[t] += sum_k source[plus[k] + p0 + t] - sum_k source[minus[k] + p0 + t]`` (uint16, wrapping).

    Terms go four (or four pairs) to a pass, so each pass loads and stores the tile once for up to eight terms.
    """
    m = a.shape[0]
    k = 0
    pairs = min(n_plus, n_minus)
    while k + 4 <= pairs:
        s1 = source[plus[k] + p0 : plus[k] + p0 + m]
        s2 = source[plus[k + 1] + p0 : plus[k + 1] + p0 + m]
        s3 = source[plus[k + 2] + p0 : plus[k + 2] + p0 + m]
        s4 = source[plus[k + 3] + p0 : plus[k + 3] + p0 + m]
        q1 = source[minus[k] + p0 : minus[k] + p0 + m]
        q2 = source[minus[k + 1] + p0 : minus[k + 1] + p0 + m]
        q3 = source[minus[k + 2] + p0 : minus[k + 2] + p0 + m]
        q4 = source[minus[k + 3] + p0 : minus[k + 3] + p0 + m]
        for t in range(m):
            a[t] += (s1[t] - q1[t]) + (s2[t] - q2[t]) + (s3[t] - q3[t]) + (s4[t] - q4[t])
        k += 4
    while k < pairs:
        s1 = source[plus[k] + p0 : plus[k] + p0 + m]
        q1 = source[minus[k] + p0 : minus[k] + p0 + m]
        for t in range(m):
            a[t] += s1[t] - q1[t]
        k += 1
    kp = k
    while kp + 4 <= n_plus:
        s1 = source[plus[kp] + p0 : plus[kp] + p0 + m]
        s2 = source[plus[kp + 1] + p0 : plus[kp + 1] + p0 + m]
        s3 = source[plus[kp + 2] + p0 : plus[kp + 2] + p0 + m]
        s4 = source[plus[kp + 3] + p0 : plus[kp + 3] + p0 + m]
        for t in range(m):
            a[t] += (s1[t] + s2[t]) + (s3[t] + s4[t])
        kp += 4
    while kp < n_plus:
        s1 = source[plus[kp] + p0 : plus[kp] + p0 + m]
        for t in range(m):
            a[t] += s1[t]
        kp += 1
    km = k
    while km + 4 <= n_minus:
        q1 = source[minus[km] + p0 : minus[km] + p0 + m]
        q2 = source[minus[km + 1] + p0 : minus[km + 1] + p0 + m]
        q3 = source[minus[km + 2] + p0 : minus[km + 2] + p0 + m]
        q4 = source[minus[km + 3] + p0 : minus[km + 3] + p0 + m]
        for t in range(m):
            a[t] -= (q1[t] + q2[t]) + (q3[t] + q4[t])
        km += 4
    while km < n_minus:
        q1 = source[minus[km] + p0 : minus[km] + p0 + m]
        for t in range(m):
            a[t] -= q1[t]
        km += 1


@numba.njit(cache=True, nogil=True)
def _columns(
    integral: np.ndarray,
    pixels: np.ndarray,
    templates: np.ndarray,
    table: np.ndarray,
    col_k: np.ndarray,
    col_j: np.ndarray,
    h: int,
    w: int,
    stride: int,
    wo: int,
    s_w: np.ndarray,
    u: np.ndarray,
    junk: np.ndarray,
    best_z: np.ndarray,
    best_pos: np.ndarray,
    s_t: np.ndarray,
) -> None:
    """Best z, its first position ``y * wo + x`` and S_t of every column (see the module docstring).

    Column b is template ``col_k[b]`` (a row of ``templates``: (K, h w + 1) uint8, a 0 first, then the flat map)
    rotated by the gather table row ``table[col_j[b]]`` (:func:`metrics._rotation.rotation_table`). ``integral``
    (the integral image's low 16 bits), ``pixels`` (the image), ``s_w``, ``u`` and ``junk`` are flat at row stride
    ``stride``; ``junk`` is 0 at positions and _JUNK elsewhere. A column of the same template as the column before
    it starts from that column's counts and adds only the pixels in which the two rotations differ (1 degree apart,
    ~40 of a local map's ~420 pixels), whenever those are fewer than the corners of the last column whose corners
    were counted (consecutive rotations have about as many); the counts are exact either way.
    """
    count = col_k.shape[0]
    n = h * w
    span = s_w.shape[0]
    cap = 2 * (h + 1) * (w + 1)
    plus = np.empty((count, cap), dtype=np.int32)
    minus = np.empty((count, cap), dtype=np.int32)
    n_plus = np.empty(count, dtype=np.int64)
    n_minus = np.empty(count, dtype=np.int64)
    delta = np.zeros(count, dtype=np.bool_)
    padded = np.zeros((h + 2, w + 2), dtype=np.int32)
    previous = np.zeros((h, w), dtype=np.uint8)
    template = np.zeros((h, w), dtype=np.uint8)
    corner_terms = 0  # of the last column whose corners were counted: the estimate for the next ones
    for b in range(count):
        previous, template = template, previous
        source = templates[col_k[b]]
        gather = table[col_j[b]]
        for i in range(h):
            for j in range(w):
                template[i, j] = source[gather[i * w + j]]
        if b > 0 and col_k[b] == col_k[b - 1]:
            dp, dm = _delta_terms(previous, template, stride, plus[b], minus[b])
            if dp + dm < corner_terms:
                delta[b] = True
                n_plus[b], n_minus[b] = dp, dm
                s_t[b] = s_t[b - 1] + dp - dm
                continue
        total = 0
        for i in range(h):
            for j in range(w):
                total += template[i, j]
        s_t[b] = total
        n_plus[b], n_minus[b] = _signed_corners(template, stride, padded, plus[b], minus[b])
        corner_terms = n_plus[b] + n_minus[b]
    top = np.full(count, -np.inf)
    where = np.zeros(count, dtype=np.int64)
    acc = np.empty(_TILE, dtype=np.uint16)
    z = np.empty(_TILE, dtype=u.dtype)
    # Tiles outermost: a tile's stretch of the integral image and the image stays in cache for every column.
    for p0 in range(0, span, _TILE):
        p1 = min(p0 + _TILE, span)
        m = p1 - p0
        a = acc[:m]
        zt = z[:m]
        for b in range(count):
            if delta[b]:  # `a` holds column b - 1's counts of this tile
                _add_terms(a, pixels, plus[b], n_plus[b], minus[b], n_minus[b], p0)
            else:
                a[:] = 0
                _add_terms(a, integral, plus[b], n_plus[b], minus[b], n_minus[b], p0)
            tile_top = _tile_scores(a, s_w[p0:p1], u[p0:p1], junk[p0:p1], s_t[b], n, zt)
            if tile_top > top[b]:  # strictly: an earlier tile keeps a tie, as row-major order wants
                top[b] = tile_top
                for t in range(m):
                    if zt[t] == tile_top:
                        where[b] = p0 + t
                        break
    for b in range(count):
        best_z[b] = top[b]
        best_pos[b] = (where[b] // stride) * wo + where[b] % stride


class CornerMatcher:
    """Scores rotated templates of one size against one binary image with the corner sums.

    Args:
        image: (H, W) 0/1 image.
        h, w: Template size, px.
        s_w: (ho, wo) float64 window sums S_w (ho = H - h + 1, wo = W - w + 1).
        u: (ho, wo) float64 per-position factor ``Wt / sqrt(S_w (N - S_w))``, 0 where the window is constant.
        dtype: Float type z is rounded to: float32 (N^2 <= 2**24) or float64, as :func:`metrics._matching.match_fast`
            chooses it for every backend.
        threads: Threads of :meth:`__call__` (default :func:`free_cores`).
    """

    def __init__(self, image: np.ndarray, h: int, w: int, s_w: np.ndarray, u: np.ndarray,
                 dtype: type = np.float32, threads: int | None = None) -> None:  # fmt: skip
        big, wide = image.shape
        self.h, self.w = h, w
        self.ho, self.wo = big - h + 1, wide - w + 1
        self.stride = wide + 1
        integral = np.zeros((big + 1, wide + 1), dtype=np.int64)
        np.cumsum(np.cumsum(image, axis=0, dtype=np.int64), axis=1, out=integral[1:, 1:])
        self.integral = (integral & 0xFFFF).astype(np.uint16).reshape(-1)  # low 16 bits: C < 2**16 is exact
        pixels = np.zeros((big, self.stride), dtype=np.uint16)
        pixels[:, :wide] = image
        self.pixels = pixels.reshape(-1)
        span = (self.ho - 1) * self.stride + self.wo
        valid = np.zeros((self.ho, self.stride), dtype=bool)
        valid[:, : self.wo] = True
        valid = valid.reshape(-1)[:span]

        def flat(values: np.ndarray, fill: float) -> np.ndarray:
            out = np.full((self.ho, self.stride), fill)
            out[:, : self.wo] = values
            return np.ascontiguousarray(out.reshape(-1)[:span])

        # The stride's non-positions get u = 0 and z = _JUNK, so they never win a maximum.
        self.s_w = flat(s_w, 0.0).astype(dtype)  # exact: integers <= N
        self.u = flat(u, 0.0).astype(dtype)
        self.junk = np.where(valid, 0.0, _JUNK).astype(dtype)
        self.threads = max(1, int(threads)) if threads is not None else free_cores()
        self._pool: ThreadPoolExecutor | None = None

    def __call__(
        self, templates: np.ndarray, table: np.ndarray, col_k: np.ndarray, col_j: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Scores the columns (template ``col_k[b]`` at angle index ``col_j[b]``).

        Args:
            templates: (K, h w + 1) uint8, each row a 0 and then a flat 0/1 template.
            table: (A, h w) integer gather table of the angles (:func:`metrics._rotation.rotation_table`).
            col_k, col_j: (B,) int64 template and angle index of each column; columns of one template in a row are
                cheapest (each starts from the one before).

        Returns:
            Best z (B,) (float64 holding a value of ``dtype``), its position ``y * wo + x`` (B,) int64 and S_t (B,)
            int64.
        """
        count = len(col_k)
        best_z = np.empty(count, dtype=np.float64)
        best_pos = np.empty(count, dtype=np.int64)
        s_t = np.empty(count, dtype=np.int64)

        def run(start: int) -> None:
            part = slice(start, min(start + _COLUMNS_PER_TASK, count))
            _columns(self.integral, self.pixels, templates, table, col_k[part], col_j[part], self.h, self.w,
                     self.stride, self.wo, self.s_w, self.u, self.junk, best_z[part], best_pos[part],
                     s_t[part])  # fmt: skip

        starts = range(0, count, _COLUMNS_PER_TASK)
        if self.threads == 1 or count <= _COLUMNS_PER_TASK:
            for start in starts:
                run(start)
        else:
            if self._pool is None:
                self._pool = ThreadPoolExecutor(self.threads, thread_name_prefix="corners")
            list(self._pool.map(run, starts))
        return best_z, best_pos, s_t

    def close(self) -> None:
        """Stops the worker threads (also done when the matcher is garbage-collected)."""
        if self._pool is not None:
            self._pool.shutdown()
            self._pool = None

    def __del__(self) -> None:
        self.close()
