"""Rotated template matching, TM_CCOEFF_NORMED: the OpenCV reference loop and the batched torch matcher.

Both take binary ``uint8`` arrays (checked by the caller) and return, per template, the best weighted score
``max_{x, y, phi} Wt(x + w // 2, y + h // 2) * R(x, y)`` (paper Eqs. 12 and 14), its top-left position and angle.

The fast matcher is exact rather than approximate. For binary maps the correlation ``C = sum I * T`` is a count, so
it is computed exactly (an int8 convolution with int32 accumulation through oneDNN on CPU, or a float32 convolution,
whose 0/1 products and integer sums below 2**24 are exact, elsewhere). Window sums ``S_w`` come from one integral
image. Then, with ``N = h * w`` and ``S_t`` the template's count,

    R = (N C - S_w S_t) / sqrt(S_w (N - S_w) S_t (N - S_t)),

where the numerator is an exact integer in float32 (below 2**24 for templates up to 64 x 64; float64 beyond), so
the only rounding is in the final scaling: the result agrees with OpenCV to about 1e-7. OpenCV's degenerate rules
(``templmatch.cpp``): a constant template gives 1 everywhere, a zero-variance image window gives 0.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from functools import lru_cache

import cv2
import numpy as np
import torch
import torch.nn.functional as F
from tqdm.auto import tqdm

from metrics._rotation import rotate_reference, rotation_table

__all__ = ["Matches", "correlation_backends", "match_fast", "match_reference"]

# Output of one correlation call is kept near this size, so a chunk's scores stay in memory comfortably.
_CHUNK_BYTES = 32 * 2**20


@dataclass(frozen=True)
class Matches:
    """Per-template best matches: ``scores`` (K,), ``x`` and ``y`` (K,) top-left in the image, ``angle_index`` (K,)
    into the searched angles, ``constant`` (K,) whether any searched rotation of the template was constant,
    optionally ``column_scores`` (K, A): the best score of each (template, angle) pair, NaN where not searched."""

    scores: np.ndarray
    x: np.ndarray
    y: np.ndarray
    angle_index: np.ndarray
    constant: np.ndarray
    column_scores: np.ndarray | None = None


def _centre_weights(weights: np.ndarray | None, image_shape: tuple[int, int], h: int, w: int) -> np.ndarray:
    """Wt(x + w // 2, y + h // 2) for every top-left position (x, y): shape (H - h + 1, W - w + 1), float64."""
    ho, wo = image_shape[0] - h + 1, image_shape[1] - w + 1
    if weights is None:
        return np.ones((ho, wo), dtype=np.float64)
    return np.asarray(weights, dtype=np.float64)[h // 2 : h // 2 + ho, w // 2 : w // 2 + wo]


# ----------------------------------------------------------------------------------------------------------------
# Reference: a plain OpenCV loop, the oracle of the tests.


def match_reference(
    image: np.ndarray,
    templates: np.ndarray,
    angles: tuple[float, ...],
    weights: np.ndarray | None = None,
    columns: Callable[[int], np.ndarray] | None = None,
    column_scores: bool = False,
) -> Matches:
    """``cv2.warpAffine`` (nearest) + ``cv2.matchTemplate(TM_CCOEFF_NORMED)`` for every template and angle.

    Images are passed to OpenCV as float32, for which ``matchTemplate`` correlates in double precision (its 8-bit
    path correlates in float32 and drifts by up to ~1e-4 on sparse windows). ``columns(k)`` optionally restricts
    template ``k`` to a subset of angle indices. Ties keep the first angle and the first position in row-major order.
    """
    k_count, h, w = templates.shape
    image_f = image.astype(np.float32)
    wc = _centre_weights(weights, image.shape, h, w)
    out = Matches(
        scores=np.full(k_count, -np.inf),
        x=np.zeros(k_count, dtype=np.int64),
        y=np.zeros(k_count, dtype=np.int64),
        angle_index=np.zeros(k_count, dtype=np.int64),
        constant=np.zeros(k_count, dtype=bool),
        column_scores=np.full((k_count, len(angles)), np.nan) if column_scores else None,
    )
    for k in range(k_count):
        angle_ids = range(len(angles)) if columns is None else columns(k)
        for j in angle_ids:
            rotated = rotate_reference(templates[k], angles[j])
            out.constant[k] |= bool(rotated.min() == rotated.max())
            r = cv2.matchTemplate(image_f, rotated.astype(np.float32), cv2.TM_CCOEFF_NORMED)
            s = wc * r
            flat = int(np.argmax(s))
            if out.column_scores is not None:
                out.column_scores[k, j] = s.flat[flat]
            if s.flat[flat] > out.scores[k]:
                out.scores[k] = s.flat[flat]
                out.y[k], out.x[k] = divmod(flat, s.shape[1])
                out.angle_index[k] = j
    return out


# ----------------------------------------------------------------------------------------------------------------
# Correlation backends: exact counts C[b, y, x] = sum_{i, j} image[y + i, x + j] * templates[b, i, j].


def _correlate_conv2d(image: torch.Tensor, templates: torch.Tensor) -> torch.Tensor:
    out = F.conv2d(image.to(torch.float32)[None, None], templates.to(torch.float32)[:, None])[0]
    # Exact already (0/1 products, integer sums < 2**24, also under TF32); rounding guards odd BLAS modes.
    return out.round_()


def _correlate_onednn(image: torch.Tensor, templates: torch.Tensor) -> torch.Tensor:
    b = templates.shape[0]
    x = image.to(torch.uint8)[None, None]
    w = templates.to(torch.int8)[:, None]
    scales = torch.ones(b, dtype=torch.float32)
    zeros = torch.zeros(b, dtype=torch.int64)
    packed = torch.ops.onednn.qconv_prepack(w, scales, 1.0, 0, [1, 1], [0, 0], [1, 1], 1, list(x.shape))
    out = torch.ops.onednn.qconv2d_pointwise(
        x, 1.0, 0, packed, scales, zeros, None, [1, 1], [0, 0], [1, 1], 1, 1.0, 0, torch.float32, "none", [], ""
    )
    return out[0]


@lru_cache(maxsize=1)
def _onednn_works() -> bool:
    """Whether oneDNN's int8 convolution exists in this torch build and gives exact counts (checked once)."""
    try:
        gen = torch.Generator().manual_seed(0)
        image = (torch.rand(23, 31, generator=gen) < 0.5).to(torch.uint8)
        templates = (torch.rand(5, 7, 9, generator=gen) < 0.5).to(torch.uint8)
        return bool(torch.equal(_correlate_onednn(image, templates), _correlate_conv2d(image, templates)))
    except Exception:  # any failure (missing op, changed signature, unsupported CPU) means "use conv2d"
        return False


def correlation_backends(device: torch.device) -> tuple[str, ...]:
    """Exact correlation backends usable on ``device``, fastest first."""
    if device.type == "cpu" and _onednn_works():
        return ("onednn-int8", "conv2d")
    return ("conv2d",)


_BACKENDS = {"onednn-int8": _correlate_onednn, "conv2d": _correlate_conv2d}


# ----------------------------------------------------------------------------------------------------------------
# Fast matcher.


@lru_cache(maxsize=8)
def _device_table(h: int, w: int, angles: tuple[float, ...], device: torch.device) -> torch.Tensor:
    """The rotation gather table on ``device`` (cached: 360 angles of 60 x 60 are 10 MB)."""
    return torch.tensor(rotation_table(h, w, angles), device=device)


def match_fast(
    image: np.ndarray,
    templates: np.ndarray,
    angles: tuple[float, ...],
    weights: np.ndarray | None = None,
    device: str | torch.device = "cpu",
    columns: Callable[[int], np.ndarray] | None = None,
    progress: bool | None = None,
    backend: str | None = None,
    column_scores: bool = False,
) -> Matches:
    """Batched equivalent of :func:`match_reference` (same arguments; see the module docstring for the method).

    ``backend`` picks a correlation backend by name (tests use it); by default the fastest one that works.
    """
    dev = torch.device(device)
    backend = backend or correlation_backends(dev)[0]
    correlate = _BACKENDS[backend]
    k_count, h, w = templates.shape
    n = h * w
    big, wide = image.shape
    ho, wo = big - h + 1, wide - w + 1
    z_dtype = torch.float32 if n * n <= 2**24 else torch.float64

    # Image statistics, once: window sums (exact integers) and the per-position factor Wt / sqrt(S_w (N - S_w)).
    integral = cv2.integral(image.astype(np.float64))
    s_w = integral[h:, w:] - integral[:-h, w:] - integral[h:, :-w] + integral[:-h, :-w]
    flat = (s_w == 0) | (s_w == n)
    var_w = np.where(flat, 1.0, s_w * (n - s_w))
    wc = _centre_weights(weights, image.shape, h, w)
    u = np.where(flat, 0.0, wc / np.sqrt(var_w))
    w_best = int(np.argmax(wc))
    w_max = float(wc.flat[w_best])
    # A copy: callers may pass read-only arrays (loaded maps are), which torch cannot wrap.
    image_t = torch.from_numpy(np.array(image, order="C")).to(dev)
    s_w_t = torch.from_numpy(s_w.reshape(-1)).to(dev, z_dtype)
    u_t = torch.from_numpy(u.reshape(-1)).to(dev, z_dtype)

    # Columns = (template, angle index) pairs, in template-major order so chunks hold whole templates when possible.
    col_k: list[np.ndarray] = []
    col_j: list[np.ndarray] = []
    for k in range(k_count):
        ids = np.arange(len(angles)) if columns is None else np.asarray(columns(k), dtype=np.int64)
        col_k.append(np.full(len(ids), k, dtype=np.int64))
        col_j.append(ids)
    all_k = np.concatenate(col_k)
    all_j = np.concatenate(col_j)
    table = _device_table(h, w, angles, dev)
    flat_t = torch.zeros((k_count, n + 1), dtype=torch.uint8, device=dev)
    flat_t[:, 1:] = torch.from_numpy(templates.reshape(k_count, n)).to(dev)

    chunk = max(1, min(len(all_k), _CHUNK_BYTES // (ho * wo * 4)))
    best = np.full(k_count, -np.inf)
    best_pos = np.zeros(k_count, dtype=np.int64)
    best_j = np.zeros(k_count, dtype=np.int64)
    constant = np.zeros(k_count, dtype=bool)
    per_column = np.full((k_count, len(angles)), np.nan) if column_scores else None
    starts = range(0, len(all_k), chunk)
    bar = tqdm(starts, desc="template matching", unit="chunk", disable=(not progress) if progress is not None else None)
    for start in bar:
        ck = all_k[start : start + chunk]
        cj = all_j[start : start + chunk]
        ck_t = torch.from_numpy(ck).to(dev)
        cj_t = torch.from_numpy(cj).to(dev)
        rotated = torch.gather(flat_t[ck_t], 1, table[cj_t]).reshape(-1, h, w)
        if len(ck) < chunk:  # pad so every call has one shape (oneDNN builds one kernel per shape)
            rotated = torch.cat([rotated, rotated.new_zeros((chunk - len(ck), h, w))])
        s_t = rotated.reshape(rotated.shape[0], n).sum(1).to(z_dtype)[: len(ck)]
        z = correlate(image_t, rotated).reshape(rotated.shape[0], -1)[: len(ck)].to(z_dtype)
        # z = N C - S_t S_w: exact integers; then scaled by Wt / sqrt(S_w (N - S_w)).
        z.mul_(n).addcmul_(s_t[:, None], s_w_t[None, :], value=-1).mul_(u_t[None, :])
        vals_t = z.amax(1)
        inv_t = torch.rsqrt(s_t.double() * (n - s_t.double()))
        is_const = ((s_t == 0) | (s_t == n)).cpu().numpy()
        vals = (vals_t.double() * inv_t).cpu().numpy()
        vals = np.minimum(vals, w_max)  # |R| <= 1; rounding may overshoot by an ulp
        vals[is_const] = w_max  # OpenCV: constant template -> R = 1 everywhere
        np.logical_or.at(constant, ck, is_const)
        if per_column is not None:
            per_column[ck, cj] = vals
        # Best column of each template within this chunk: first maximum in angle order.
        chunk_best = np.full(k_count, -np.inf)
        np.maximum.at(chunk_best, ck, vals)
        hit = np.flatnonzero(vals == chunk_best[ck])
        uniq, first = np.unique(ck[hit], return_index=True)
        cols = hit[first]
        improve = chunk_best[uniq] > best[uniq]
        uniq, cols = uniq[improve], cols[improve]
        if len(uniq):
            pos = z[torch.from_numpy(cols).to(dev)].argmax(1).cpu().numpy()
            pos = np.where(is_const[cols], w_best, pos)
            best[uniq] = chunk_best[uniq]
            best_pos[uniq] = pos
            best_j[uniq] = cj[cols]
    y, x = np.divmod(best_pos, wo)
    return Matches(scores=best, x=x, y=y, angle_index=best_j, constant=constant, column_scores=per_column)
