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

For large templates ``C`` can instead come from real FFTs in float64 (:class:`_FFTCorrelation`), rounded to the
nearest integer: the FFT's error is far below 0.5, so the counts, and with them every score, are bit-identical to the
direct path. Which one runs is a cost model (:func:`select_backend`); only ``C`` changes, ``S_w``, ``S_t`` and the
score formula are shared.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from functools import lru_cache

import cv2
import numpy as np
import scipy.fft as sp_fft
import torch
import torch.nn.functional as F
from tqdm.auto import tqdm

from metrics._rotation import rotate_reference, rotation_table

__all__ = [
    "Matches", "corner_counts", "correlation_backends", "match_fast", "match_reference", "select_backend",
]  # fmt: skip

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
    """Exact correlation backends usable on ``device``: the dense direct ones fastest first, then on CPU ``"fft"``
    and ``"corners"`` (the corner sums of :mod:`metrics._corner_correlation`, for templates below 2**16 pixels).

    :func:`select_backend` picks among the first one, ``"fft"`` and ``"corners"``. The FFT and the corner sums run
    on the host, so they are not offered for other devices.
    """
    direct = ("onednn-int8", "conv2d") if device.type == "cpu" and _onednn_works() else ("conv2d",)
    return (*direct, "fft", "corners") if device.type == "cpu" else direct


_BACKENDS = {"onednn-int8": _correlate_onednn, "conv2d": _correlate_conv2d}


def _fft_shape(image_shape: tuple[int, int]) -> tuple[int, int]:
    """FFT size (rows, columns) for correlating an (H, W) image: the next lengths >= (H, W) pocketfft is fast on.

    No zero padding beyond (H, W) is needed: the circular correlation of size (H, W) wraps only at positions past
    (H - h, W - w), which are not valid positions and are cut off.
    """
    return sp_fft.next_fast_len(image_shape[0]), sp_fft.next_fast_len(image_shape[1], real=True)


class _FFTCorrelation:
    """Exact counts ``C[b, y, x] = sum_{i, j} image[y + i, x + j] * templates[b, i, j]`` by real FFTs in float64.

    With ``G = conj(F(image))`` (computed once per image) and ``P = G F(T)``, ``C = Re F(P) / (Hf Wf)``: a forward
    transform of ``P`` replaces the inverse of ``conj(P)``, which saves a conjugation pass. The template transform
    is pruned (its rows beyond ``h`` are zero, so the row pass runs on ``h`` rows), as is the output (only the
    ``ho`` valid rows go through the last pass). The rounding error of a float64 FFT correlation is of the order of
    ``eps log2(Hf Wf) ||image||_2 ||template||_2`` (``1e-16 * 20 * 1000 * 100 = 2e-10`` for a 1000 x 1000 image and a
    100 x 100 template; ~6e-14 is measured at 384 x 384 and 60 x 60), so rounding to the nearest integer is exact.
    """

    # Columns per transform call. Measured (one core, 384 x 384 image, 60 x 60 templates): ~1.05 ms a column in
    # batches of 4-16 columns, 1.3 ms at 27 and 1.75 ms at 79, where the spectra (1.2 MB a column) spill the caches.
    # So a batch holds about 10 MB of spectra.
    _BATCH_BYTES = 10 * 2**20

    def __init__(self, image: np.ndarray, h: int, w: int, dtype: torch.dtype) -> None:
        """``image``: (H, W) binary; ``h, w``: template size; ``dtype``: dtype of the returned counts."""
        self.ho, self.wo = image.shape[0] - h + 1, image.shape[1] - w + 1
        self.hf, self.wf = _fft_shape(image.shape)
        self.dtype = dtype
        self.workers = torch.get_num_threads()  # follow torch's thread setting, as the direct backends do
        self.spectrum = np.conj(sp_fft.rfft2(image.astype(np.float64), s=(self.hf, self.wf), workers=self.workers))
        self.batch = max(1, self._BATCH_BYTES // self.spectrum.nbytes)

    def __call__(self, image: torch.Tensor, templates: torch.Tensor) -> torch.Tensor:
        """``templates``: (B, h, w) binary; returns (B, ho, wo) counts on ``templates.device`` (``image`` unused)."""
        host = templates.cpu().numpy()
        out = np.empty((len(host), self.ho, self.wo), dtype=np.float32 if self.dtype == torch.float32 else np.float64)
        for start in range(0, len(host), self.batch):
            part = host[start : start + self.batch].astype(np.float64)
            rows = sp_fft.rfft(part, n=self.wf, axis=-1, workers=self.workers)
            spec = sp_fft.fft(rows, n=self.hf, axis=-2, overwrite_x=True, workers=self.workers)
            spec *= self.spectrum
            cols = sp_fft.fft(spec, axis=-2, overwrite_x=True, norm="forward", workers=self.workers)[:, : self.ho]
            corr = sp_fft.hfft(cols, n=self.wf, axis=-1, norm="forward", workers=self.workers)[:, :, : self.wo]
            np.rint(corr, out=out[start : start + len(part)])
        return torch.from_numpy(out).to(templates.device)


# Cost model of one correlation column (one template at one angle), in seconds on one core. Measured on the
# development machine (2-core Xeon with AVX-512 VNNI and AMX-INT8, torch 2.13, scipy 1.17, one thread; 16 columns
# a call; square images of 64..512 px, templates of 8..130 px; medians): the direct backends cost per
# multiply-accumulate, ``k * h w ho wo``, with k = 1.27 ps for oneDNN int8 (templates >= 45 px; AMX) and 13.1 ps for
# float32 conv2d (templates >= 16 px; smaller ones cost more per MAC, which only favours the direct path further);
# the FFT costs ``k_fft * Hf Wf log2(Hf Wf)`` with k_fft = 0.54 ns (0.5-0.7 ns over all sizes, the most at 512 px).
# The crossover is where the two are equal: h w ho wo / (Hf Wf log2(Hf Wf)) = 425 (oneDNN) or 41 (conv2d).
# Correlation alone, ms a column:
#   384 px image,  16 px template: conv2d 0.53, FFT 1.31 (ratio 13: direct);  30 px: 1.49 vs 1.25 (44: FFT)
#   128 px image,  30 px template: conv2d 0.133, FFT 0.127 (ratio 38.5: direct, at the crossover)
#   384 px image,  60 px template: oneDNN 0.47, FFT 1.46 (ratio 150: direct);  130 px: 1.17 vs 1.30 (434: FFT, 10%
#   slower there)
#   512 px image, 130 px template: oneDNN 2.57, FFT 3.15 (ratio 525: FFT, 20% slower than direct there)
# Whole match_fast calls, 36 angles, ms (the model's choice first): oneDNN on 384 px with 100 px templates 47 vs
# FFT 73, 160 px FFT 63 vs 80, 200 px FFT 63 vs 87; conv2d on 128 px with 20 px 4.3 vs FFT 5.6, 40 px FFT 5.3 vs 9.0.
# Near the crossover the two sides are within ~20%, so the exact constants matter little. On a CPU without AMX,
# oneDNN int8 is several times slower per MAC, so there the real crossover comes earlier than modelled (the choice
# is then slower than it could be, never different in result). Only the correlation is modelled: window sums and
# the scoring passes cost the same on both paths.
_DIRECT_S_PER_MAC = {"onednn-int8": 1.27e-12, "conv2d": 13.1e-12}
_FFT_S_PER_POINT = 0.54e-9


def _fft_is_cheaper(direct: str, image_shape: tuple[int, int], h: int, w: int) -> bool:
    """Whether the cost model above predicts the FFT to beat the ``direct`` backend for (h, w) in an (H, W) image."""
    ho, wo = image_shape[0] - h + 1, image_shape[1] - w + 1
    hf, wf = _fft_shape(image_shape)
    direct_s = _DIRECT_S_PER_MAC[direct] * h * w * ho * wo
    fft_s = _FFT_S_PER_POINT * hf * wf * max(1.0, float(np.log2(hf * wf)))
    return fft_s < direct_s


# The corner sums (metrics._corner_correlation) cost per (corner, output position) pair, where the positions
# include the w columns per row that ride along: k * corners * ((ho - 1) (W + 1) + wo). Measured on this project's
# CI machine (2-core AMD EPYC, AVX2, one thread, 60 x 60 local maps x 360 angles in 200 x 200 box maps, ~125
# corners a rotation): 45 ms of sums for 360 columns, k = 3.5 ps, plus ~0.25 ns a position for the scoring.
# On the same machine one oneDNN int8 column costs ~12 ps a multiply-accumulate (perf/similarity.py); so for
# outline maps, whose corners are a small share of h * w, the corners win by a wide margin.
_CORNER_S_PER_POINT = 3.5e-12
_CORNER_SCORE_S_PER_POSITION = 0.25e-9


def corner_counts(templates: np.ndarray) -> np.ndarray:
    """Corner count of each (K, h, w) 0/1 template: the sum of |D| (a +-2 corner counts twice), (K,) int64.

    Rotation changes it a little (a rotated straight edge turns into a staircase), so it is an estimate of the
    work per column, for :func:`select_backend`.
    """
    t = np.pad(np.asarray(templates, dtype=np.int8), ((0, 0), (1, 1), (1, 1)))
    d = t[:, 1:, 1:] - t[:, :-1, 1:] - t[:, 1:, :-1] + t[:, :-1, :-1]
    return np.abs(d).sum(axis=(1, 2), dtype=np.int64)


def _corners_are_cheaper(direct: str, image_shape: tuple[int, int], h: int, w: int, corners: float) -> bool:
    """Whether the corner sums, at ``corners`` corners a column, beat ``direct`` (or the FFT) by the cost models."""
    ho, wo = image_shape[0] - h + 1, image_shape[1] - w + 1
    span = (ho - 1) * (image_shape[1] + 1) + wo
    corner_s = _CORNER_S_PER_POINT * corners * span + _CORNER_SCORE_S_PER_POSITION * span
    direct_s = _DIRECT_S_PER_MAC[direct] * h * w * ho * wo
    hf, wf = _fft_shape(image_shape)
    fft_s = _FFT_S_PER_POINT * hf * wf * max(1.0, float(np.log2(hf * wf)))
    return corner_s < min(direct_s, fft_s)


def select_backend(
    device: torch.device, image_shape: tuple[int, int], h: int, w: int, corners: float | None = None
) -> str:
    """The correlation backend :func:`match_fast` uses by default for (h, w) templates in an (H, W) image.

    With ``corners`` (the mean corner count of the templates, :func:`corner_counts`)
    and where ``"corners"`` is offered, the corner sums when their cost model predicts them to be faster; else the
    fastest direct backend on ``device``, or ``"fft"`` where it is offered and predicted to be faster.
    """
    backends = correlation_backends(device)
    dense = [b for b in backends if b != "corners"]
    if corners is not None and "corners" in backends and h * w < 2**16:
        if _corners_are_cheaper(dense[0], image_shape, h, w, corners):
            return "corners"
    if "fft" in dense and _fft_is_cheaper(dense[0], image_shape, h, w):
        return "fft"
    return dense[0]


# ----------------------------------------------------------------------------------------------------------------
# Fast matcher.


@lru_cache(maxsize=8)
def _device_table(h: int, w: int, angles: tuple[float, ...], device: torch.device) -> torch.Tensor:
    """The rotation gather table on ``device`` (cached: 360 angles of 60 x 60 are 10 MB)."""
    return torch.tensor(rotation_table(h, w, angles), device=device)


@lru_cache(maxsize=8)
def _int32_table(h: int, w: int, angles: tuple[float, ...]) -> np.ndarray:
    """The rotation gather table as int32 for the corner sums (half the memory traffic of int64)."""
    return rotation_table(h, w, angles).astype(np.int32)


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
    threads: int | None = None,
) -> Matches:
    """Batched equivalent of :func:`match_reference` (same arguments; see the module docstring for the method).

    ``backend`` picks a correlation backend by name (tests use it); by default :func:`select_backend` chooses,
    given the templates' corner counts. Every backend gives the same counts, so the result does not depend on the
    choice. ``threads``: threads of the corner sums (default: the free cores, ``free_cores``); the dense backends
    follow torch's thread setting.
    """
    dev = torch.device(device)
    k_count, h, w = templates.shape
    n = h * w
    big, wide = image.shape
    ho, wo = big - h + 1, wide - w + 1
    z_dtype = torch.float32 if n * n <= 2**24 else torch.float64
    if backend is None:
        corners = float(corner_counts(templates).mean()) if dev.type == "cpu" else None
        backend = select_backend(dev, image.shape, h, w, corners)
    if backend not in correlation_backends(dev):
        raise ValueError(f"correlation backend {backend!r} is not offered on {dev}; use one of "
                         f"{', '.join(correlation_backends(dev))}")  # fmt: skip
    correlate = None
    if backend == "fft":
        correlate = _FFTCorrelation(image, h, w, z_dtype)
    elif backend != "corners":
        correlate = _BACKENDS[backend]

    # Image statistics, once: window sums (exact integers) and the per-position factor Wt / sqrt(S_w (N - S_w)).
    integral = cv2.integral(image.astype(np.float64))
    s_w = integral[h:, w:] - integral[:-h, w:] - integral[h:, :-w] + integral[:-h, :-w]
    flat = (s_w == 0) | (s_w == n)
    var_w = np.where(flat, 1.0, s_w * (n - s_w))
    wc = _centre_weights(weights, image.shape, h, w)
    u = np.where(flat, 0.0, wc / np.sqrt(var_w))
    w_best = int(np.argmax(wc))
    w_max = float(wc.flat[w_best])
    corner_matcher = None
    if backend == "corners":
        from metrics._corner_correlation import CornerMatcher  # numba loads (~0.6 s) only when it is used

        z_np = np.float32 if z_dtype == torch.float32 else np.float64
        corner_matcher = CornerMatcher(image, h, w, s_w, u, z_np, threads)
    else:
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
    if corner_matcher is not None:
        table_np = _int32_table(h, w, angles)
        flat_np = np.zeros((k_count, n + 1), dtype=np.uint8)
        flat_np[:, 1:] = templates.reshape(k_count, n)
    else:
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
        if corner_matcher is not None:
            # The corner sums rotate and score every column (best z and its first position) in one pass, with no
            # torch op on the way (its idle thread pool would spin and look like a busy core to free_cores).
            z_best, z_pos, s_t_np = corner_matcher(flat_np, table_np, ck, cj)
            is_const = (s_t_np == 0) | (s_t_np == n)
            # The scaling as the dense path does it (torch's rsqrt), so that every backend gives the same bits.
            s_t = torch.from_numpy(s_t_np).double()
            vals = (torch.from_numpy(z_best) * torch.rsqrt(s_t * (n - s_t))).numpy()
        else:
            ck_t = torch.from_numpy(ck).to(dev)
            cj_t = torch.from_numpy(cj).to(dev)
            rotated = torch.gather(flat_t[ck_t], 1, table[cj_t]).reshape(-1, h, w)
            if len(ck) < chunk and backend != "fft":  # pad so every call has one shape (oneDNN: one kernel per shape)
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
            if corner_matcher is not None:
                pos = z_pos[cols]
            else:
                pos = z[torch.from_numpy(cols).to(dev)].argmax(1).cpu().numpy()
            pos = np.where(is_const[cols], w_best, pos)
            best[uniq] = chunk_best[uniq]
            best_pos[uniq] = pos
            best_j[uniq] = cj[cols]
    if corner_matcher is not None:
        corner_matcher.close()
    y, x = np.divmod(best_pos, wo)
    return Matches(scores=best, x=x, y=y, angle_index=best_j, constant=constant, column_scores=per_column)
