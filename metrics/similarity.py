"""Scene similarity of Lian & Zhang (paper Sec. V): SS_global (Eqs. 16-17) and SS_local (Eqs. 13-15).

Both rest on rotated template matching with OpenCV's ``TM_CCOEFF_NORMED`` (Eqs. 10-12). Semantics follow
DESIGN.md section 4:

* Maps are binary ``uint8``-like arrays, 1 = obstacle, 0 = free, row 0 at the top; sizes in pixels.
* A rotation by ``phi`` degrees is counter-clockwise about ((w - 1) / 2, (h - 1) / 2), same size, nearest-neighbour,
  border 0, exactly as ``cv2.warpAffine`` does it on ``uint8`` (:func:`rotate_template`).
* Degenerate cases follow OpenCV: a constant (rotated) template scores 1 everywhere, a zero-variance image window
  scores 0. A template is counted as *constant* when any of its searched rotations is constant (its score then is
  that degenerate value); ``degenerate="skip"`` leaves those templates out of the mean.
* Positions are top-left corners ``(x, y)`` = (column, row) in the image, as ``cv2.minMaxLoc`` reports them.
* ``method="reference"`` runs a plain OpenCV loop (the tests' oracle); ``method="fast"`` (default) the batched torch
  matcher of :mod:`metrics._matching`, exact to about 1e-7 of the reference, on ``device="cpu"`` or ``"cuda"``.

Approximate angle search (:class:`CoarseSearch`, opt-in, never the default): match on every ``step``-th angle,
then on all angles within ``step`` grid points of each template's ``keep`` best coarse angles (about 100 of 360
angles with the defaults). Measured against the exact search over 1..360 degrees (20 randomly rotated 60 x 60
windows of the outline maps of 200 x 200 crops of each real map in ``shared/maps``, matched into that map and into
a random box map): ``step=10, keep=3`` gave a per-template error of at most 0.0085 and an SS error of at most
0.0008; ``keep=1`` at most 0.042 and 0.0038. The search can only under-estimate a score.

Why one module of ~640 lines: it holds the paper's definitions, Eqs. 10-17, in one place, each next to its
degenerate cases; the fast matchers that compute them live in ``metrics._matching`` and
``metrics._corner_correlation`` and are checked against the OpenCV loop here.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from types import MappingProxyType
from typing import Any, Literal

import cv2
import numpy as np
import torch

from metrics import _matching
from metrics._rotation import rotation_table
from metrics.errors import MetricsError

__all__ = [
    "CoarseSearch",
    "LocalSimilarityResult",
    "MatchResult",
    "SimilarityResult",
    "global_obstacle_map",
    "l1_norm",
    "l2_norm",
    "match",
    "rotate_template",
    "ss_global",
    "ss_global_many",
    "ss_local",
    "ss_score",
    "visit_weights",
]

Method = Literal["fast", "reference"]
Degenerate = Literal["opencv", "skip"]

GLOBAL_ANGLES = tuple(range(10, 361, 10))
"""Rotation angles of SS_global in degrees (paper: phi in {10, 20, ..., 360})."""
LOCAL_ANGLES = tuple(range(1, 361))
"""Rotation angles of SS (Eq. 14) in degrees (paper: phi in {1, 2, ..., 360})."""


# ----------------------------------------------------------------------------------------------------------------
# Results.


@dataclass(frozen=True)
class CoarseSearch:
    """Opt-in approximate angle search: coarse grid first, then refinement around the best coarse angles.

    Attributes:
        step: Coarse grid spacing in grid points of the angle list (10 with 1-degree angles = every 10 degrees).
        keep: How many of each template's best coarse angles are refined (within ``step`` grid points, circularly).
    """

    step: int = 10
    keep: int = 3


@dataclass(frozen=True, eq=False)
class MatchResult:
    """Best rotated match of one template (paper Eq. 12, weighted as in Eq. 14 when weights are given).

    Attributes:
        score: ``max_{x, y, phi} Wt(x + w // 2, y + h // 2) * R(x, y)``; NaN when skipped as constant.
        x: Column of the best match's top-left corner in the image, pixels (-1 when skipped).
        y: Row of the best match's top-left corner in the image, pixels (-1 when skipped).
        angle: Rotation of the template at the best match, degrees counter-clockwise (NaN when skipped).
        constant: Whether any searched rotation of the template was constant (OpenCV's degenerate rule applied).
        weighted: Whether a weight map was used.
    """

    score: float
    x: int
    y: int
    angle: float
    constant: bool
    weighted: bool


@dataclass(frozen=True, eq=False)
class SimilarityResult:
    """A similarity score averaged over templates (SS_global, Eq. 16, or SS, Eq. 14). Arrays are read-only.

    Attributes:
        score: Mean of ``scores`` over the templates used (all, or the non-constant ones with ``degenerate="skip"``).
        scores: (N,) best score of every template, OpenCV's value also for constant ones.
        positions: (N, 2) int64 ``(x, y)`` top-left corner of each best match in the image, pixels.
        angles: (N,) float64 rotation of each best match, degrees counter-clockwise.
        constant: (N,) bool, whether a searched rotation of the template was constant.
        n_constant: Number of constant templates.
        weighted: Whether visit weights (Eq. 13) were used; ``False`` means "unweighted" (Wt = 1).
        params: Read-only mapping of the parameters that produced the result.
        origins: (N, 2) int64 ``(x, y)`` top-left corner of each window in the test map (SS_global only).
    """

    score: float
    scores: np.ndarray
    positions: np.ndarray
    angles: np.ndarray
    constant: np.ndarray
    n_constant: int
    weighted: bool
    params: MappingProxyType
    origins: np.ndarray | None = None

    @property
    def n_templates(self) -> int:
        """Number of templates (windows of M_test, or local maps)."""
        return int(self.scores.shape[0])


@dataclass(frozen=True, eq=False)
class LocalSimilarityResult:
    """SS_local = SS_test - SS_train (paper Eq. 15).

    Attributes:
        score: ``test.score - train.score``.
        test: SS of the local maps collected in the test scene (Eq. 14).
        train: SS of the local maps collected in the training scene (Eq. 14).
    """

    score: float
    test: SimilarityResult
    train: SimilarityResult


# ----------------------------------------------------------------------------------------------------------------
# Input checks.


def _binary(array: Any, name: str, ndim: int) -> np.ndarray:
    """``array`` as a C-contiguous uint8 0/1 array of ``ndim`` dimensions, or a MetricsError naming the problem."""
    arr = np.asarray(array)
    if arr.ndim != ndim:
        shape = "(H, W)" if ndim == 2 else "(N, H, W)"
        raise MetricsError(f"{name} must have shape {shape}, got shape {arr.shape}; pass a {ndim}-D array")
    if arr.dtype == bool:
        return np.ascontiguousarray(arr, dtype=np.uint8)
    if not (np.issubdtype(arr.dtype, np.integer) or np.issubdtype(arr.dtype, np.floating)):
        raise MetricsError(f"{name} must be a numeric 0/1 array, got dtype {arr.dtype}; convert it to uint8")
    if arr.size and np.issubdtype(arr.dtype, np.floating) and np.isnan(arr).any():
        raise MetricsError(f"{name} contains NaN; replace unknown cells by 0 (free) or 1 (obstacle) first")
    bad = (arr != 0) & (arr != 1)
    if bad.any():
        value = arr[bad].flat[0]
        raise MetricsError(
            f"{name} must be binary (1 = obstacle, 0 = free), found value {value!r}; threshold it first, "
            f"e.g. (grid > 0).astype(np.uint8)"
        )
    return np.ascontiguousarray(arr, dtype=np.uint8)


def _nonempty(arr: np.ndarray, name: str) -> None:
    if 0 in arr.shape:
        raise MetricsError(f"{name} is empty (shape {arr.shape}); pass at least one pixel / one map")


def _angles(angles: Iterable[float]) -> tuple[float, ...]:
    try:
        out = tuple(float(a) for a in angles)
    except (TypeError, ValueError) as exc:
        raise MetricsError(f"angles must be an iterable of numbers in degrees, got {angles!r}") from exc
    if not out:
        raise MetricsError("angles is empty; pass at least one rotation angle in degrees, e.g. range(1, 361)")
    if not all(math.isfinite(a) for a in out):
        raise MetricsError(f"angles must be finite degrees, got {out}")
    return out


def _weights(weights: Any, shape: tuple[int, ...]) -> np.ndarray | None:
    if weights is None:
        return None
    wt = np.asarray(weights, dtype=np.float64)
    if wt.shape != shape:
        raise MetricsError(
            f"weights must have the image's shape {shape}, got {wt.shape}; build them with visit_weights(counts, "
            f"n_max) from visit counts of the training map"
        )
    if not np.isfinite(wt).all():
        raise MetricsError("weights contain NaN or inf; build them with visit_weights(counts, n_max)")
    return wt


def _choice(value: str, name: str, allowed: Sequence[str]) -> str:
    if value not in allowed:
        raise MetricsError(f"{name} must be one of {', '.join(map(repr, allowed))}, got {value!r}")
    return value


def _pair(value: int | Sequence[int], name: str) -> tuple[int, int]:
    """An int or (a, b) pair of positive ints."""
    pair = (value, value) if isinstance(value, int | np.integer) else tuple(value)
    if len(pair) != 2 or not all(isinstance(v, int | np.integer) and v > 0 for v in pair):
        raise MetricsError(f"{name} must be a positive int or a pair of positive ints, got {value!r}")
    return int(pair[0]), int(pair[1])


def _device(device: str | torch.device) -> torch.device:
    try:
        dev = torch.device(device)
    except (RuntimeError, TypeError) as exc:
        raise MetricsError(f"device {device!r} is not a torch device; use 'cpu' or 'cuda'") from exc
    if dev.type == "cuda" and not torch.cuda.is_available():
        raise MetricsError(f"device {device!r} asked for, but torch sees no CUDA device; use device='cpu'")
    return dev


# ----------------------------------------------------------------------------------------------------------------
# Matching core shared by match, ss_global and ss_score.


def _run_matcher(
    image: np.ndarray,
    templates: np.ndarray,
    angles: tuple[float, ...],
    weights: np.ndarray | None,
    method: str,
    device: torch.device,
    coarse: CoarseSearch | None,
    progress: bool | None,
) -> _matching.Matches:
    _, h, w = templates.shape
    if h > image.shape[0] or w > image.shape[1]:
        raise MetricsError(
            f"template of {h} x {w} px is larger than the image of {image.shape[0]} x {image.shape[1]} px; "
            f"use a smaller window or a larger training map"
        )
    rotation_table(h, w, angles)  # build (and cache) once, outside the timed loops

    def run(columns=None, column_scores=False):
        if method == "reference":
            return _matching.match_reference(image, templates, angles, weights, columns, column_scores)
        return _matching.match_fast(
            image, templates, angles, weights, device, columns, progress, column_scores=column_scores
        )

    if coarse is None:
        return run()
    if not (isinstance(coarse, CoarseSearch) and coarse.step >= 1 and coarse.keep >= 1):
        raise MetricsError(f"coarse must be a CoarseSearch with step >= 1 and keep >= 1, got {coarse!r}")
    n_angles = len(angles)
    grid = np.arange(0, n_angles, coarse.step)
    first = run(lambda k: grid, column_scores=True)
    coarse_scores = first.column_scores[:, grid]
    top = grid[np.argsort(-coarse_scores, axis=1, kind="stable")[:, : coarse.keep]]
    offsets = np.arange(-coarse.step, coarse.step + 1)
    refine = [np.unique((top[k][:, None] + offsets[None, :]) % n_angles) for k in range(len(templates))]
    second = run(lambda k: refine[k])
    return _matching.Matches(
        scores=second.scores,
        x=second.x,
        y=second.y,
        angle_index=second.angle_index,
        constant=first.constant | second.constant,
    )


def _summary(
    found: _matching.Matches,
    angles: tuple[float, ...],
    degenerate: str,
    weighted: bool,
    params: dict[str, Any],
    origins: np.ndarray | None = None,
) -> SimilarityResult:
    used = ~found.constant if degenerate == "skip" else np.ones_like(found.constant)
    if not used.any():
        raise MetricsError(
            f"all {len(used)} templates are constant (empty or full), so degenerate='skip' leaves nothing to "
            f"average; use degenerate='opencv' or maps with structure"
        )
    arrays = {
        "scores": found.scores.astype(np.float64),
        "positions": np.stack([found.x, found.y], axis=1).astype(np.int64),
        "angles": np.asarray(angles, dtype=np.float64)[found.angle_index],
        "constant": found.constant.copy(),
    }
    if origins is not None:
        arrays["origins"] = origins
    for arr in arrays.values():
        arr.setflags(write=False)
    return SimilarityResult(
        score=float(np.mean(arrays["scores"][used])),
        n_constant=int(found.constant.sum()),
        weighted=weighted,
        params=MappingProxyType(params),
        **arrays,
    )


# ----------------------------------------------------------------------------------------------------------------
# Public API.


def rotate_template(template: np.ndarray, angle_deg: float) -> np.ndarray:
    """Rotate a template counter-clockwise by ``angle_deg`` degrees (DESIGN.md section 4).

    About ((w - 1) / 2, (h - 1) / 2), same size, nearest-neighbour, border 0: the same pixels as
    ``cv2.warpAffine`` with ``cv2.getRotationMatrix2D(((w-1)/2, (h-1)/2), angle_deg, 1)``, ``INTER_NEAREST`` and
    ``BORDER_CONSTANT`` 0 gives on ``uint8``. Rotations by 90, 180 and 270 degrees equal ``np.rot90`` (square
    templates) and 360 is the identity.

    Args:
        template: (h, w) array of any numeric dtype.
        angle_deg: Rotation in degrees, counter-clockwise.

    Returns:
        (h, w) array of the template's dtype.
    """
    arr = np.asarray(template)
    if arr.ndim != 2 or 0 in arr.shape:
        raise MetricsError(f"template must be a non-empty (h, w) array, got shape {arr.shape}")
    (angle,) = _angles([angle_deg])
    h, w = arr.shape
    table = rotation_table(h, w, (angle,))[0]
    padded = np.concatenate([np.zeros(1, dtype=arr.dtype), arr.ravel()])
    return padded[table].reshape(h, w)


def match(
    image: np.ndarray,
    template: np.ndarray,
    angles: Iterable[float] = LOCAL_ANGLES,
    weights: np.ndarray | None = None,
    method: Method = "fast",
    device: str | torch.device = "cpu",
    degenerate: Degenerate = "opencv",
    coarse: CoarseSearch | None = None,
) -> MatchResult:
    """Best rotated match of a binary template in a binary image (paper Eqs. 10-12; Eq. 14 with weights).

    Args:
        image: (H, W) binary map, 1 = obstacle.
        template: (h, w) binary map with h <= H and w <= W.
        angles: Rotations to search, degrees counter-clockwise.
        weights: Optional (H, W) weight map Wt (Eq. 13); the score at top-left (x, y) is multiplied by
            ``Wt[y + h // 2, x + w // 2]``.
        method: ``"fast"`` (batched torch) or ``"reference"`` (OpenCV loop).
        device: Torch device of the fast method.
        degenerate: ``"opencv"`` keeps OpenCV's value for a constant template; ``"skip"`` returns NaN for it.
        coarse: Opt-in approximate angle search (module docstring); ``None`` searches every angle.

    Returns:
        The best score, its top-left position (x, y) in pixels and its angle in degrees.
    """
    img = _binary(image, "image", 2)
    tpl = _binary(template, "template", 2)
    _nonempty(img, "image")
    _nonempty(tpl, "template")
    ang = _angles(angles)
    wt = _weights(weights, img.shape)
    _choice(method, "method", ("fast", "reference"))
    _choice(degenerate, "degenerate", ("opencv", "skip"))
    found = _run_matcher(img, tpl[None], ang, wt, method, _device(device), coarse, progress=False)
    constant = bool(found.constant[0])
    if constant and degenerate == "skip":
        return MatchResult(score=math.nan, x=-1, y=-1, angle=math.nan, constant=True, weighted=wt is not None)
    return MatchResult(
        score=float(found.scores[0]),
        x=int(found.x[0]),
        y=int(found.y[0]),
        angle=ang[int(found.angle_index[0])],
        constant=constant,
        weighted=wt is not None,
    )


def ss_global(
    m_train: np.ndarray,
    m_test: np.ndarray,
    window: int | tuple[int, int] = 60,
    stride: int | tuple[int, int] = 20,
    angles: Iterable[float] = GLOBAL_ANGLES,
    *,
    degenerate: Degenerate = "opencv",
    method: Method = "fast",
    device: str | torch.device = "cpu",
    coarse: CoarseSearch | None = None,
    progress: bool | None = None,
) -> SimilarityResult:
    """Global scene similarity SS_global (paper Eqs. 16-17).

    Windows T_ij of ``m_test`` (``window`` px, top-left corners every ``stride`` px, fully inside) are matched
    in ``m_train`` over all ``angles``; SS_global is the mean of the best scores.

    Args:
        m_train: (H1, W1) binary global map of the training scene, 1 = obstacle.
        m_test: (H2, W2) binary global map of the test scene; sizes may differ from ``m_train``.
        window: Window size in pixels, ``w`` or ``(w, h)``; must fit in both maps.
        stride: Window stride in pixels, ``s`` or ``(s_x, s_y)``.
        angles: Rotations in degrees (paper: 10, 20, ..., 360).
        degenerate: ``"opencv"`` or ``"skip"`` (leave constant windows out of the mean).
        method: ``"fast"`` or ``"reference"``.
        device: Torch device of the fast method.
        coarse: Opt-in approximate angle search; ``None`` (default) is exact.
        progress: Show a progress bar (``None``: only on a terminal).

    Returns:
        The score, per-window scores, match positions in ``m_train`` and angles, and the window origins.
    """
    return ss_global_many(m_train, [m_test], window, stride, angles, degenerate=degenerate, method=method,
                          device=device, coarse=coarse, progress=progress)[0]  # fmt: skip


def _windows(test: np.ndarray, name: str, train_shape: tuple[int, int], win_w: int, win_h: int, s_x: int,
             s_y: int) -> tuple[np.ndarray, np.ndarray]:  # fmt: skip
    """Windows T_ij of one test map (Eq. 16), (n, win_h, win_w), and their top-left origins (x, y), (n, 2)."""
    if win_h > train_shape[0] or win_w > train_shape[1]:
        raise MetricsError(
            f"window {win_w} x {win_h} px is larger than m_train ({train_shape[1]} x {train_shape[0]} px); "
            f"use a window of at most {min(train_shape)} px"
        )
    if win_h > test.shape[0] or win_w > test.shape[1]:
        raise MetricsError(
            f"window {win_w} x {win_h} px is larger than {name} ({test.shape[1]} x {test.shape[0]} px); "
            f"use a window of at most {min(test.shape)} px"
        )
    ys = range(0, test.shape[0] - win_h + 1, s_y)
    xs = range(0, test.shape[1] - win_w + 1, s_x)
    origins = np.array([(x, y) for y in ys for x in xs], dtype=np.int64)
    return np.stack([test[y : y + win_h, x : x + win_w] for x, y in origins]), origins


def ss_global_many(
    m_train: np.ndarray,
    m_tests: Sequence[np.ndarray],
    window: int | tuple[int, int] = 60,
    stride: int | tuple[int, int] = 20,
    angles: Iterable[float] = GLOBAL_ANGLES,
    *,
    degenerate: Degenerate = "opencv",
    method: Method = "fast",
    device: str | torch.device = "cpu",
    coarse: CoarseSearch | None = None,
    progress: bool | None = None,
) -> list[SimilarityResult]:
    """SS_global(m_train, m_test) (Eqs. 16-17) for each of ``m_tests``, in one matching pass.

    The windows of all test maps are matched in ``m_train`` together: the image statistics, the matcher's set-up
    and its threads are shared, which is what a similarity matrix over a pool of scenes needs. Each result is the
    one :func:`ss_global` gives for that pair, to the bit (the matcher's result does not depend on what else is in
    the batch). Arguments as for :func:`ss_global`; test maps may differ in size.
    """
    train = _binary(m_train, "m_train", 2)
    _nonempty(train, "m_train")
    tests = [_binary(m, f"m_tests[{i}]" if len(m_tests) > 1 else "m_test", 2) for i, m in enumerate(m_tests)]
    if not tests:
        raise MetricsError("m_tests is empty; pass at least one test map")
    for i, test in enumerate(tests):
        _nonempty(test, f"m_tests[{i}]" if len(tests) > 1 else "m_test")
    win_w, win_h = _pair(window, "window")
    s_x, s_y = _pair(stride, "stride")
    parts = [_windows(t, f"m_tests[{i}]" if len(tests) > 1 else "m_test", train.shape, win_w, win_h, s_x, s_y)
             for i, t in enumerate(tests)]  # fmt: skip
    ang = _angles(angles)
    _choice(method, "method", ("fast", "reference"))
    _choice(degenerate, "degenerate", ("opencv", "skip"))
    found = _run_matcher(train, np.concatenate([w for w, _ in parts]), ang, None, method, _device(device), coarse,
                         progress)  # fmt: skip
    params = {
        "kind": "ss_global",
        "window": (win_w, win_h),
        "stride": (s_x, s_y),
        "angles": ang,
        "degenerate": degenerate,
        "method": method,
        "coarse": coarse,
    }
    results, start = [], 0
    for windows, origins in parts:
        part = slice(start, start + len(windows))
        start += len(windows)
        one = _matching.Matches(scores=found.scores[part], x=found.x[part], y=found.y[part],
                                angle_index=found.angle_index[part], constant=found.constant[part])  # fmt: skip
        results.append(_summary(one, ang, degenerate, False, params, origins))
    return results


def global_obstacle_map(
    grid: np.ndarray, style: Literal["outline", "filled"] = "outline", kernel: int = 5
) -> np.ndarray:
    """Global obstacle map M_o^global of a training scene (DESIGN.md section 4).

    Args:
        grid: (H, W) binary occupancy grid, 1 = obstacle.
        style: ``"outline"``: the obstacles' inner boundary ``grid - cv2.erode(grid, 3 x 3)`` (OpenCV's default
            border, so the image edge erodes nothing), dilated with a ``kernel x kernel`` square like M_o: what a
            LiDAR can see. ``"filled"``: the grid itself.
        kernel: Side of the square dilation kernel in pixels (outline only).

    Returns:
        (H, W) uint8 binary map.
    """
    g = _binary(grid, "grid", 2)
    _nonempty(g, "grid")
    _choice(style, "style", ("outline", "filled"))
    if not isinstance(kernel, int | np.integer) or kernel < 1:
        raise MetricsError(f"kernel must be a positive int (pixels), got {kernel!r}")
    if style == "filled":
        return g.copy()
    boundary = g - cv2.erode(g, np.ones((3, 3), np.uint8))
    return cv2.dilate(boundary, np.ones((int(kernel), int(kernel)), np.uint8))


def visit_weights(counts: np.ndarray, n_max: float) -> np.ndarray:
    """Weight map Wt = clip(clip(n, 0, N_max) / N_max, 0.5, 1) of paper Eq. 13.

    Args:
        counts: (H, W) number of times training trajectories reached each pixel of the training map.
        n_max: Count N_max at which a pixel gets the full weight 1; must be > 0.

    Returns:
        (H, W) float64 weights in [0.5, 1].
    """
    n = np.asarray(counts, dtype=np.float64)
    if n.ndim != 2:
        raise MetricsError(f"counts must have shape (H, W) of the training map, got shape {n.shape}")
    if np.isnan(n).any():
        raise MetricsError("counts contain NaN; pass visit counts (0 where never visited)")
    if not (isinstance(n_max, int | float | np.integer | np.floating) and math.isfinite(n_max) and n_max > 0):
        raise MetricsError(f"n_max must be a finite number > 0, got {n_max!r}")
    return np.clip(np.clip(n, 0.0, float(n_max)) / float(n_max), 0.5, 1.0)


def ss_score(
    global_map: np.ndarray,
    local_maps: np.ndarray | Sequence[np.ndarray],
    weights: np.ndarray | None = None,
    angles: Iterable[float] = LOCAL_ANGLES,
    *,
    degenerate: Degenerate = "opencv",
    method: Method = "fast",
    device: str | torch.device = "cpu",
    coarse: CoarseSearch | None = None,
    progress: bool | None = None,
) -> SimilarityResult:
    """Scene similarity SS of local obstacle maps against a global obstacle map (paper Eq. 14).

    ``SS = (1/N) sum_i max_{x, y, phi} Wt(x + W/2, y + H/2) * R(x, y)``, with ``W/2`` taken as ``W // 2``.

    Args:
        global_map: (H, W) binary global obstacle map of the training scene (:func:`global_obstacle_map`).
        local_maps: (N, h, w) binary local obstacle maps M_o (N >= 1), e.g. 60 x 60 at 0.05 m/px.
        weights: Optional (H, W) Wt from :func:`visit_weights`; ``None`` means unweighted (Wt = 1).
        angles: Rotations in degrees (paper: 1, 2, ..., 360).
        degenerate: ``"opencv"`` or ``"skip"`` (leave constant local maps out of the mean).
        method: ``"fast"`` or ``"reference"``.
        device: Torch device of the fast method.
        coarse: Opt-in approximate angle search; ``None`` (default) is exact.
        progress: Show a progress bar (``None``: only on a terminal).

    Returns:
        SS and, per local map, its best score, position in ``global_map`` and angle.
    """
    image = _binary(global_map, "global_map", 2)
    _nonempty(image, "global_map")
    maps = _binary(np.asarray(local_maps) if not isinstance(local_maps, np.ndarray) else local_maps, "local_maps", 3)
    if maps.shape[0] == 0:
        raise MetricsError("local_maps is empty; pass at least one local obstacle map of shape (h, w)")
    _nonempty(maps, "local_maps")
    wt = _weights(weights, image.shape)
    ang = _angles(angles)
    _choice(method, "method", ("fast", "reference"))
    _choice(degenerate, "degenerate", ("opencv", "skip"))
    found = _run_matcher(image, maps, ang, wt, method, _device(device), coarse, progress)
    params = {"kind": "ss", "angles": ang, "degenerate": degenerate, "method": method, "coarse": coarse}
    return _summary(found, ang, degenerate, wt is not None, params)


def ss_local(
    global_map: np.ndarray,
    test_maps: np.ndarray | Sequence[np.ndarray],
    train_maps: np.ndarray | Sequence[np.ndarray],
    weights: np.ndarray | None = None,
    angles: Iterable[float] = LOCAL_ANGLES,
    **kwargs: Any,
) -> LocalSimilarityResult:
    """Local scene similarity SS_local = SS_test - SS_train (paper Eq. 15).

    Args:
        global_map: (H, W) binary global obstacle map of the training scene.
        test_maps: (N, h, w) local obstacle maps collected along the agent's trajectories in the test scene.
        train_maps: (M, h, w) local obstacle maps collected the same way in the training scene.
        weights: Optional (H, W) Wt (Eq. 13), used for both terms.
        angles: Rotations in degrees.
        **kwargs: ``degenerate``, ``method``, ``device``, ``coarse``, ``progress`` of :func:`ss_score`.

    Returns:
        The difference and both SS results.
    """
    test = ss_score(global_map, test_maps, weights, angles, **kwargs)
    train = ss_score(global_map, train_maps, weights, angles, **kwargs)
    return LocalSimilarityResult(score=test.score - train.score, test=test, train=train)


def _same_size(a: np.ndarray, b: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    x = np.asarray(a, dtype=np.float64)
    y = np.asarray(b, dtype=np.float64)
    if x.shape != y.shape:
        raise MetricsError(
            f"l1/l2 norms compare same-size maps only, got shapes {x.shape} and {y.shape}; crop or resample first"
        )
    if np.isnan(x).any() or np.isnan(y).any():
        raise MetricsError("maps contain NaN; replace unknown cells by 0 (free) or 1 (obstacle) first")
    return x, y


def l1_norm(map_a: np.ndarray, map_b: np.ndarray) -> float:
    """L1 norm of the flattened difference of two same-size maps (the paper's Discussion baseline)."""
    x, y = _same_size(map_a, map_b)
    return float(np.abs(x - y).sum())


def l2_norm(map_a: np.ndarray, map_b: np.ndarray) -> float:
    """L2 norm of the flattened difference of two same-size maps (the paper's Discussion baseline)."""
    x, y = _same_size(map_a, map_b)
    return float(np.sqrt(((x - y) ** 2).sum()))
