"""The corner-sum backend of the fast matcher: against OpenCV's own matchTemplate loop, bit-identical to the dense
backends (so the default choice never changes a result), independent of its thread count, and chosen for outline
maps only."""

from __future__ import annotations

import cv2
import numpy as np
import pytest
import torch

from metrics import _matching
from metrics._corner_correlation import CornerMatcher
from metrics._matching import corner_counts
from metrics._rotation import rotate_reference
from metrics.similarity import LOCAL_ANGLES, global_obstacle_map, visit_weights
from tests.metrics.test_matching_fft import TOL, assert_identical, box_map, opencv_loop

CPU = torch.device("cpu")
DENSE = _matching.correlation_backends(CPU)[0]


def test_corners_of_a_square_and_an_l_shape_by_hand():
    square = np.zeros((1, 6, 6), np.uint8)
    square[0, 1:4, 2:5] = 1  # a 3 x 3 square: four corners, D = +1 at two of them and -1 at the others
    l_shape = np.zeros((1, 6, 6), np.uint8)
    l_shape[0, 1:5, 1:3] = 1
    l_shape[0, 3:5, 3:5] = 1  # an L: six corners
    checker = np.array([[[1, 0], [0, 1]]], np.uint8)  # touching diagonally: six +-1 corners and a +2 between
    assert corner_counts(np.concatenate([square, l_shape])).tolist() == [4, 6]
    assert corner_counts(checker).tolist() == [8]


def test_local_map_scores_match_opencv_and_the_dense_backend_at_every_angle():
    rng = np.random.default_rng(3)
    image = global_obstacle_map(box_map(rng, (200, 200), 30))
    templates = np.stack([image[40:100, 60:120], global_obstacle_map(box_map(rng, (200, 200), 30))[70:130, 10:70]])
    angles = (*(float(a) for a in LOCAL_ANGLES[::7]), 360.0)  # 53 angles, most not multiples of 90
    corners = _matching.match_fast(image, templates, angles, backend="corners", column_scores=True)
    assert np.abs(corners.column_scores - opencv_loop(image, templates, angles)).max() <= TOL
    assert (corners.x[0], corners.y[0]) == (60, 40) and corners.scores[0] == pytest.approx(1.0)
    assert_identical(corners, _matching.match_fast(image, templates, angles, backend=DENSE, column_scores=True))


@pytest.mark.parametrize(
    ("image_shape", "template_shape", "density"),
    [
        ((97, 130), (20, 33), 0.3),  # non-square both ways: catches a swapped stride
        ((64, 64), (64, 64), 0.5),  # template as large as the image: one position, span 1
        ((40, 53), (1, 1), 0.5),  # single pixel
        ((120, 120), (70, 70), 0.9),  # dense, counts > 2**12; z in float64 (N^2 > 2**24)
        ((300, 90), (8, 80), 0.2),  # more positions than one tile, a tie-rich flat region
    ],
)
def test_odd_shapes_weights_and_constant_templates_match_opencv_and_the_dense_backend(image_shape, template_shape,
                                                                                       density):  # fmt: skip
    rng = np.random.default_rng(sum(image_shape) * 7 + sum(template_shape))
    image = (rng.random(image_shape) < density).astype(np.uint8)
    image[: image_shape[0] // 3, : image_shape[1] // 3] = 0  # flat windows: OpenCV scores them 0
    templates = (rng.random((3, *template_shape)) < density).astype(np.uint8)
    templates[2] = 0  # constant template: OpenCV scores it 1 everywhere
    weights = visit_weights(rng.integers(0, 8, image_shape), 6)
    angles = (0.0, 30.0, 90.0, 211.0)
    corners = _matching.match_fast(image, templates, angles, weights, backend="corners", column_scores=True)
    assert np.abs(corners.column_scores - opencv_loop(image, templates, angles, weights)).max() <= TOL
    constant = [any(np.ptp(rotate_reference(t, a)) == 0 for a in angles) for t in templates]
    assert corners.constant.tolist() == constant
    assert_identical(corners, _matching.match_fast(image, templates, angles, weights, backend=DENSE,
                                                   column_scores=True))  # fmt: skip


def test_the_result_does_not_depend_on_the_thread_count():
    rng = np.random.default_rng(5)
    image = global_obstacle_map(box_map(rng, (200, 200), 30))
    maps = np.stack([image[y : y + 60, x : x + 60] for y, x in rng.integers(0, 140, (6, 2))])
    runs = [_matching.match_fast(image, maps, (5.0, 45.0, 123.0, 260.0), backend="corners", threads=t,
                                 column_scores=True) for t in (1, 2, 3)]  # fmt: skip
    assert_identical(runs[0], runs[1])
    assert_identical(runs[0], runs[2])


def test_the_matcher_alone_scores_every_column_like_a_python_loop():
    # CornerMatcher on its own: per-column best z equals N C - S_t S_w at OpenCV's best position.
    rng = np.random.default_rng(9)
    image = global_obstacle_map(box_map(rng, (90, 110), 12))
    h = w = 30
    ho, wo = 61, 81
    integral = np.pad(image.cumsum(0).cumsum(1), ((1, 0), (1, 0))).astype(np.float64)
    s_w = integral[h:, w:] - integral[:-h, w:] - integral[h:, :-w] + integral[:-h, :-w]
    n = h * w
    flat = (s_w == 0) | (s_w == n)
    u = np.where(flat, 0.0, 1.0 / np.sqrt(np.where(flat, 1.0, s_w * (n - s_w))))
    columns = np.stack([image[5:35, 20:50], image[50:80, 70:100], np.zeros((h, w), np.uint8)])
    flat = np.pad(columns.reshape(3, -1), ((0, 0), (1, 0)))  # a 0 first: the gather's border value
    identity = np.arange(1, h * w + 1)[None]  # the gather table of the angle 0
    matcher = CornerMatcher(image, h, w, s_w, u, np.float64, threads=1)
    z, pos, s_t = matcher(flat, identity, np.arange(3), np.zeros(3, np.int64))
    assert s_t.tolist() == columns.reshape(3, -1).sum(1).tolist()
    for b in range(2):
        counts = np.array([[(image[y : y + h, x : x + w] * columns[b]).sum() for x in range(wo)] for y in range(ho)])
        expect = (n * counts - s_t[b] * s_w) * u
        assert z[b] == pytest.approx(expect.max(), rel=1e-12)
        assert pos[b] == int(np.argmax(expect))
    assert z[2] == 0.0  # a constant column: z is 0 everywhere, the caller scores it 1


def test_the_default_picks_the_corner_sums_for_outline_maps_and_a_dense_backend_for_noise():
    rng = np.random.default_rng(1)
    outline = global_obstacle_map(box_map(rng, (200, 200), 30))
    noise = (rng.random((200, 200)) < 0.5).astype(np.uint8)
    for image, expected in ((outline, "corners"), (noise, DENSE)):
        templates = image[None, 20:80, 30:90]
        assert _matching.select_backend(CPU, image.shape, 60, 60, float(corner_counts(templates).mean())) == expected
    assert "corners" not in _matching.correlation_backends(torch.device("meta"))
    assert _matching.select_backend(CPU, (400, 400), 256, 256, 10.0) != "corners"  # counts could pass 2**16
    with pytest.raises(ValueError, match="'corners' is not offered"):
        _matching.match_fast(outline, outline[None, :60, :60], (0.0,), device="meta", backend="corners")


def scan_like_map(rng: np.random.Generator) -> np.ndarray:
    """A 60 x 60 map like M_o: 50 beam endpoints within 0.8 m of the centre, dilated 5 x 5 (DESIGN.md section 3)."""
    grid = np.zeros((60, 60), np.uint8)
    angle, radius = rng.uniform(0.0, 2.0 * np.pi, 50), rng.uniform(3.0, 16.0, 50)
    grid[(30 - radius * np.sin(angle)).astype(int), (30 + radius * np.cos(angle)).astype(int)] = 1
    return cv2.dilate(grid, np.ones((5, 5), np.uint8))


def test_consecutive_angles_chain_from_the_previous_column_and_stay_exact():
    # One-degree steps: neighbouring rotations differ in far fewer pixels than they have corners, so each column
    # after the first of a task starts from the one before (the counts must still be exact at every angle).
    rng = np.random.default_rng(12)
    image = global_obstacle_map(box_map(rng, (200, 200), 30))
    templates = np.stack([scan_like_map(rng) for _ in range(2)])
    angles = tuple(float(a) for a in range(1, 76))
    first, second = (rotate_reference(templates[0], a) for a in angles[:2])
    changed = int((first != second).sum())
    assert changed < corner_counts(second[None])[0] / 2  # the premise of the chain
    corners = _matching.match_fast(image, templates, angles, backend="corners", column_scores=True, threads=2)
    assert_identical(corners, _matching.match_fast(image, templates, angles, backend=DENSE, column_scores=True))
    spot = opencv_loop(image, templates, angles[::15])
    assert np.abs(corners.column_scores[:, ::15] - spot).max() <= TOL
