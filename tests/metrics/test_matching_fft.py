"""The FFT correlation path of the fast matcher: against OpenCV's own matchTemplate loop, and bit-identical to the
direct path; the cost model's choice around its crossover."""

from __future__ import annotations

import cv2
import numpy as np
import pytest
import torch

from metrics import _matching
from metrics._rotation import rotate_reference
from metrics.similarity import global_obstacle_map, visit_weights

TOL = 1e-5  # DESIGN.md section 4: every fast path within 1e-5 of the OpenCV reference
CPU = torch.device("cpu")
DIRECT = _matching.correlation_backends(CPU)[0]
FIELDS = ("scores", "x", "y", "angle_index", "constant", "column_scores")


def box_map(rng: np.random.Generator, size: tuple[int, int], n_boxes: int) -> np.ndarray:
    """A walled binary map of ``size`` (rows, columns) px with ``n_boxes`` random rectangles (1 = obstacle)."""
    grid = np.zeros(size, np.uint8)
    for _ in range(n_boxes):
        y, x = rng.integers(0, size[0]), rng.integers(0, size[1])
        h, w = rng.integers(3, max(4, min(size) // 6), 2)
        grid[y : y + h, x : x + w] = 1
    grid[:3], grid[-3:], grid[:, :3], grid[:, -3:] = 1, 1, 1, 1
    return grid


def opencv_loop(
    image: np.ndarray, templates: np.ndarray, angles: tuple[float, ...], weights: np.ndarray | None = None
) -> np.ndarray:
    """(K, A) best weighted TM_CCOEFF_NORMED score of every template at every angle, straight from OpenCV."""
    k_count, h, w = templates.shape
    ho, wo = image.shape[0] - h + 1, image.shape[1] - w + 1
    wc = np.ones((ho, wo)) if weights is None else weights[h // 2 : h // 2 + ho, w // 2 : w // 2 + wo]
    out = np.empty((k_count, len(angles)))
    for k in range(k_count):
        for j, angle in enumerate(angles):
            rotated = rotate_reference(templates[k], angle).astype(np.float32)
            r = cv2.matchTemplate(image.astype(np.float32), rotated, cv2.TM_CCOEFF_NORMED)
            out[k, j] = float((wc * r).max())
    return out


def assert_identical(a: _matching.Matches, b: _matching.Matches) -> None:
    for field in FIELDS:
        assert np.array_equal(getattr(a, field), getattr(b, field), equal_nan=True), field


def test_fft_matches_opencv_and_direct_on_a_384_px_map_with_60_px_windows():
    rng = np.random.default_rng(20240611)
    image = global_obstacle_map(box_map(rng, (384, 384), 120))
    other = global_obstacle_map(box_map(rng, (384, 384), 120))
    # One window of the image itself (scores ~1 at a known place), one of another map.
    templates = np.stack([image[150:210, 40:100], other[100:160, 200:260]])
    angles = (0.0, 45.0, 90.0, 137.0, 300.0)
    ref = opencv_loop(image, templates, angles)
    fft = _matching.match_fast(image, templates, angles, backend="fft", column_scores=True)
    assert np.abs(fft.column_scores - ref).max() <= TOL
    assert np.abs(fft.scores - ref.max(1)).max() <= TOL
    assert (fft.x[0], fft.y[0], fft.angle_index[0]) == (40, 150, 0)
    assert_identical(fft, _matching.match_fast(image, templates, angles, backend=DIRECT, column_scores=True))


@pytest.mark.parametrize(
    ("image_shape", "template_shape", "density"),
    [
        ((97, 130), (20, 33), 0.3),  # non-square both ways: catches swapped axes
        ((211, 127), (31, 31), 0.5),  # prime sizes: the FFT pads to 216 x 128, the padding must not leak in
        ((64, 64), (64, 64), 0.5),  # template as large as the image: one position
        ((40, 53), (1, 1), 0.5),  # single pixel
        ((120, 120), (70, 70), 0.9),  # dense, large counts; 70 x 70 scores in float64 (N^2 > 2**24)
    ],
)
def test_fft_matches_opencv_and_direct_on_odd_shapes(image_shape, template_shape, density):
    rng = np.random.default_rng(sum(image_shape) * 1000 + sum(template_shape))
    image = (rng.random(image_shape) < density).astype(np.uint8)
    image[: image_shape[0] // 3, : image_shape[1] // 3] = 0  # flat windows: OpenCV scores them 0
    templates = (rng.random((3, *template_shape)) < density).astype(np.uint8)
    templates[2] = 0  # constant template: OpenCV scores it 1 everywhere
    weights = visit_weights(rng.integers(0, 8, image_shape), 6)  # position-dependent: catches shifted maps
    angles = (0.0, 30.0, 90.0, 211.0)
    ref = opencv_loop(image, templates, angles, weights)
    fft = _matching.match_fast(image, templates, angles, weights, backend="fft", column_scores=True)
    assert np.abs(fft.column_scores - ref).max() <= TOL
    constant = [any(np.ptp(rotate_reference(t, a)) == 0 for a in angles) for t in templates]
    assert fft.constant.tolist() == constant and constant[2]
    for direct in [b for b in _matching.correlation_backends(CPU) if b != "fft"]:  # the corner sums too
        assert_identical(
            fft, _matching.match_fast(image, templates, angles, weights, backend=direct, column_scores=True)
        )


def test_fft_counts_are_exact_integers_equal_to_the_direct_counts():
    rng = np.random.default_rng(7)
    image = (rng.random((384, 384)) < 0.95).astype(np.uint8)  # counts up to ~3600
    templates = (rng.random((6, 60, 60)) < 0.95).astype(np.uint8)
    image_t, templates_t = torch.from_numpy(image), torch.from_numpy(templates)
    counts = _matching._FFTCorrelation(image, 60, 60, torch.float64)(image_t, templates_t)
    assert counts.shape == (6, 325, 325)
    assert counts.max() > 3000
    assert torch.equal(counts, _matching._correlate_conv2d(image_t, templates_t).double())


def test_fft_respects_angle_subsets_like_the_direct_path():
    rng = np.random.default_rng(11)
    image = box_map(rng, (150, 150), 30)
    templates = np.stack([image[10:50, 20:60], image[90:130, 60:100]])
    angles = tuple(float(a) for a in range(10, 361, 10))
    subsets = {0: np.array([0, 5, 35]), 1: np.arange(10, 20)}
    runs = [
        _matching.match_fast(image, templates, angles, columns=subsets.__getitem__, backend=b, column_scores=True)
        for b in ("fft", DIRECT, "corners")
    ]
    assert_identical(runs[0], runs[2])
    assert_identical(runs[0], runs[1])
    assert np.isnan(runs[0].column_scores[0, 1]) and not np.isnan(runs[0].column_scores[0, 5])


def test_cost_model_reproduces_the_measured_crossovers():
    # The comment above _DIRECT_S_PER_MAC: conv2d loses to the FFT from ~30 px templates on 384 px images, and
    # from ~32 px on 128 px images; oneDNN int8 (AMX) keeps 60 px templates on 384 px images.
    assert not _matching._fft_is_cheaper("conv2d", (384, 384), 16, 16)
    assert _matching._fft_is_cheaper("conv2d", (384, 384), 40, 40)
    assert not _matching._fft_is_cheaper("conv2d", (128, 128), 20, 20)
    assert _matching._fft_is_cheaper("conv2d", (128, 128), 40, 40)
    assert not _matching._fft_is_cheaper("onednn-int8", (384, 384), 60, 60)
    assert _matching._fft_is_cheaper("onednn-int8", (384, 384), 200, 200)
    assert not _matching._fft_is_cheaper("onednn-int8", (200, 200), 100, 100)  # never on small images
    assert _matching.select_backend(torch.device("cuda"), (384, 384), 200, 200) == "conv2d"


def test_dense_choice_switches_to_fft_at_the_crossover_with_identical_results(monkeypatch):
    # Without corner counts (and on devices without the corner sums) the choice is between the dense backends.
    size = 384
    flips = [t for t in range(2, size) if _matching.select_backend(CPU, (size, size), t, t) == "fft"]
    assert flips, f"no crossover for {DIRECT} on {size} px images"
    crossover = flips[0]
    assert _matching.select_backend(CPU, (size, size), crossover - 1, crossover - 1) == DIRECT

    calls: list[int] = []

    class Spy(_matching._FFTCorrelation):
        def __call__(self, image: torch.Tensor, templates: torch.Tensor) -> torch.Tensor:
            calls.append(len(templates))
            return super().__call__(image, templates)

    monkeypatch.setattr(_matching, "_FFTCorrelation", Spy)
    rng = np.random.default_rng(size + crossover)
    image = global_obstacle_map(box_map(rng, (size, size), 100))
    angles = (0.0, 90.0, 233.0)
    for t, expect_fft in ((crossover - 1, False), (crossover, True)):
        calls.clear()
        templates = image[None, 50 : 50 + t, 70 : 70 + t].copy()
        chosen = _matching.select_backend(CPU, (size, size), t, t)
        auto = _matching.match_fast(image, templates, angles, column_scores=True, backend=chosen)
        assert bool(calls) == expect_fft, t
        assert np.abs(auto.column_scores - opencv_loop(image, templates, angles)).max() <= TOL
        other = "fft" if not expect_fft else DIRECT
        assert_identical(auto, _matching.match_fast(image, templates, angles, backend=other, column_scores=True))
