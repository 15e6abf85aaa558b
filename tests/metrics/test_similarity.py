"""Scene similarity (metrics.similarity) against the OpenCV reference loop and known answers."""

from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np
import pytest
import torch
from hypothesis import given, settings
from hypothesis import strategies as st

from metrics import _matching
from metrics._rotation import rotate_reference
from metrics.errors import MetricsError
from metrics.similarity import (
    CoarseSearch,
    global_obstacle_map,
    l1_norm,
    l2_norm,
    match,
    rotate_template,
    ss_global,
    ss_global_many,
    ss_local,
    ss_score,
    visit_weights,
)

TOL = 1e-5
MAPS = Path(__file__).resolve().parents[2] / "data" / "maps"  # real map_server maps (README there)
BACKENDS = _matching.correlation_backends(torch.device("cpu"))


def box_map(seed: int, size: int = 80, n_boxes: int = 8) -> np.ndarray:
    rng = np.random.default_rng(seed)
    grid = np.zeros((size, size), np.uint8)
    for _ in range(n_boxes):
        x, y = rng.integers(0, size, 2)
        w, h = rng.integers(2, max(3, size // 4), 2)
        grid[y : y + h, x : x + w] = 1
    grid[:2], grid[-2:], grid[:, :2], grid[:, -2:] = 1, 1, 1, 1
    return grid


def load_map(name: str) -> np.ndarray:
    image = cv2.imread(str(MAPS / f"{name}.pgm"), cv2.IMREAD_UNCHANGED)
    assert image is not None, f"cannot read {name}.pgm"
    return (image == 0).astype(np.uint8)


def assert_same(fast, ref) -> None:
    assert np.abs(fast.scores - ref.scores).max() <= TOL
    assert abs(fast.score - ref.score) <= TOL
    assert np.array_equal(fast.constant, ref.constant)


# ------------------------------------------------------------------------------------------------ rotation


@pytest.mark.parametrize("shape", [(60, 60), (61, 61), (7, 7)])
@pytest.mark.parametrize("k", [1, 2, 3])
def test_rotation_by_multiples_of_90_is_exact(shape, k):
    tpl = (np.random.default_rng(k).random(shape) < 0.5).astype(np.uint8)
    assert np.array_equal(rotate_template(tpl, 90 * k), np.rot90(tpl, k))


@pytest.mark.parametrize("shape", [(60, 60), (31, 45)])
def test_rotation_by_360_is_identity(shape):
    tpl = (np.random.default_rng(0).random(shape) < 0.5).astype(np.uint8)
    assert np.array_equal(rotate_template(tpl, 360), tpl)
    assert np.array_equal(rotate_template(tpl, 180), tpl[::-1, ::-1])


@pytest.mark.parametrize("shape", [(60, 60), (61, 61), (60, 50), (7, 9)])
def test_rotation_table_reproduces_opencv_uint8_warp_at_every_whole_angle(shape):
    tpl = (np.random.default_rng(1).random(shape) < 0.5).astype(np.uint8)
    for angle in [*range(361), 0.5, 37.25, -10]:
        assert np.array_equal(rotate_template(tpl, angle), rotate_reference(tpl, angle)), angle


# ------------------------------------------------------------------------------------------------ fast vs reference


@settings(max_examples=12, deadline=None)
@given(
    seed=st.integers(0, 2**32 - 1),
    size=st.integers(12, 30),
    tsize=st.integers(1, 12),
    density=st.sampled_from([0.05, 0.3, 0.7, 0.97]),
    weighted=st.booleans(),
)
def test_fast_matches_reference_on_random_binary_maps(seed, size, tsize, density, weighted):
    rng = np.random.default_rng(seed)
    image = (rng.random((size, size + 3)) < density).astype(np.uint8)
    maps = (rng.random((3, tsize, tsize + 1)) < density).astype(np.uint8)
    weights = visit_weights(rng.integers(0, 6, image.shape), 4) if weighted else None
    angles = tuple(rng.choice(np.arange(1, 361), 8, replace=False).tolist())
    ref = ss_score(image, maps, weights, angles, method="reference")
    for backend in BACKENDS:
        found = _matching.match_fast(image, maps, tuple(map(float, angles)), weights, backend=backend)
        assert np.abs(found.scores - ref.scores).max() <= TOL, backend
        assert np.array_equal(found.constant, ref.constant)
    assert_same(ss_score(image, maps, weights, angles), ref)


@pytest.mark.parametrize(
    "template",
    ["empty", "full", "image", "single pixel", "corners only"],
)
def test_fast_matches_reference_on_degenerate_templates(template):
    image = box_map(3, 40)
    tpl = {
        "empty": np.zeros((12, 12), np.uint8),
        "full": np.ones((12, 12), np.uint8),
        "image": image,
        "single pixel": np.pad(np.ones((1, 1), np.uint8), 5),
        "corners only": np.array(np.indices((12, 12)).sum(0) == 0, np.uint8),  # rotates out of the frame at 45
    }[template]
    angles = range(5, 361, 5)
    for weights in (None, visit_weights(np.arange(image.size).reshape(image.shape) % 7, 5)):
        fast = match(image, tpl, angles, weights)
        ref = match(image, tpl, angles, weights, method="reference")
        assert abs(fast.score - ref.score) <= TOL
        assert fast.constant == ref.constant
        if template in ("empty", "full"):
            assert fast.constant
            assert fast.score == pytest.approx(1.0 if weights is None else weights.max())


def test_flat_image_windows_score_zero_as_in_opencv():
    image = np.zeros((30, 30), np.uint8)
    image[20:, 20:] = 1
    tpl = box_map(4, 10)
    ref = cv2.matchTemplate(image.astype(np.float32), tpl.astype(np.float32), cv2.TM_CCOEFF_NORMED)
    assert ref[0, 0] == 0.0 and ref[-1, -1] == 0.0
    assert abs(match(image, tpl, [360]).score - float(ref.max())) <= TOL


def test_constant_template_scores_one_everywhere_in_opencv():
    image = box_map(5, 30)
    for value in (0, 1):
        out = cv2.matchTemplate(image.astype(np.float32), np.full((8, 8), value, np.float32), cv2.TM_CCOEFF_NORMED)
        assert np.all(out == 1.0)


@pytest.mark.parametrize("name", ["tb3_world", "tb3_sandbox", "depot"])
def test_fast_matches_reference_on_real_maps(name):
    grid = load_map(name)
    rows, cols = np.nonzero(grid)
    r0, c0 = int(np.median(rows)) - 50, int(np.median(cols)) - 50
    r0, c0 = max(0, min(r0, grid.shape[0] - 100)), max(0, min(c0, grid.shape[1] - 100))
    crop = grid[r0 : r0 + 100, c0 : c0 + 100]
    train = global_obstacle_map(crop)
    local = np.stack([train[10:40, 10:40], crop[50:80, 40:70], train[60:90, 5:35]])
    angles = range(1, 361, 15)
    assert_same(ss_score(train, local, angles=angles), ss_score(train, local, angles=angles, method="reference"))
    kw = {"window": 40, "stride": 30, "angles": range(30, 361, 30)}
    assert_same(ss_global(crop, train, **kw), ss_global(crop, train, method="reference", **kw))


# ------------------------------------------------------------------------------------------------ known answers


def test_window_cut_from_training_map_scores_one_at_its_position():
    train = box_map(7, 90)
    found = match(train, train[20:50, 35:65], range(10, 361, 10))
    assert found.score == pytest.approx(1.0, abs=1e-6)
    assert (found.x, found.y, found.angle) == (35, 20, 360.0)


def test_window_rotated_by_37_degrees_scores_about_one_at_323_degrees():
    train = box_map(8, 120)
    window = train[30:90, 30:90]
    rotated = rotate_template(window, 37)
    found = match(train, rotated, range(1, 361))
    # Two nearest-neighbour resamplings (37 then 323 degrees) move a few pixels; inside the inscribed disc the
    # round trip is close to the identity, so the best score stays above 0.85 and is found at 323 +- 1 degrees.
    assert found.score > 0.85
    assert abs(found.angle - 323) <= 1
    assert abs(found.x - 30) <= 1 and abs(found.y - 30) <= 1


def test_ss_local_of_training_scene_against_itself_is_zero():
    grid = box_map(9, 90)
    gmap = global_obstacle_map(grid)
    maps = np.stack([gmap[0:30, 0:30], gmap[40:70, 20:50], gmap[55:85, 50:80]])
    res = ss_local(gmap, maps, maps, angles=range(10, 361, 10))
    assert res.score == 0.0
    assert res.test.score == pytest.approx(1.0, abs=1e-6)


@pytest.mark.parametrize(
    ("n", "expected"), [(0, 0.5), (-3, 0.5), (1, 0.5), (5, 0.5), (6, 0.6), (7.5, 0.75), (10, 1.0), (11, 1.0), (99, 1.0)]
)
def test_visit_weights_eq13_clip_boundaries(n, expected):
    assert visit_weights(np.full((2, 2), n), 10)[0, 0] == pytest.approx(expected)


def test_weights_are_read_at_the_window_centre():
    image = box_map(10, 40)
    tpl = image[10:20, 12:22]
    weights = np.full(image.shape, 0.5)
    weights[10 + 5, 12 + 5] = 1.0
    for method in ("fast", "reference"):
        found = match(image, tpl, [360], weights, method=method)
        assert (found.x, found.y) == (12, 10) and found.score == pytest.approx(1.0, abs=1e-6)
        assert found.weighted


def test_ss_global_of_a_map_with_itself_is_one_and_reports_windows():
    grid = box_map(11, 100)
    res = ss_global(grid, grid, window=40, stride=30)
    assert res.score == pytest.approx(1.0, abs=1e-6)
    assert res.origins.tolist() == [[x, y] for y in (0, 30, 60) for x in (0, 30, 60)]
    for (ox, oy), (x, y), angle in zip(res.origins, res.positions, res.angles, strict=True):
        # R = 1 means the matched patch equals the rotated window (a repeated structure may match elsewhere).
        assert np.array_equal(grid[y : y + 40, x : x + 40], rotate_template(grid[oy : oy + 40, ox : ox + 40], angle))
    assert not res.weighted and res.params["window"] == (40, 40)
    with pytest.raises(ValueError):
        res.scores[0] = 0  # read-only


def test_skip_leaves_constant_templates_out_of_the_mean():
    image = box_map(12, 60)
    maps = np.stack([np.zeros((20, 20), np.uint8), image[5:25, 5:25]])
    opencv = ss_score(image, maps, angles=[90, 360])
    skip = ss_score(image, maps, angles=[90, 360], degenerate="skip")
    assert opencv.n_constant == skip.n_constant == 1
    assert opencv.score == pytest.approx(1.0, abs=1e-6)
    assert skip.score == pytest.approx(skip.scores[1])
    with pytest.raises(MetricsError, match="degenerate='opencv'"):
        ss_score(image, maps[:1], degenerate="skip")
    assert np.isnan(match(image, maps[0], [360], degenerate="skip").score)


def test_global_obstacle_map_outline_and_filled():
    grid = np.zeros((20, 20), np.uint8)
    grid[5:15, 5:15] = 1
    grid[:, 0] = 1  # an obstacle on the image edge: the edge itself erodes nothing
    outline = global_obstacle_map(grid, kernel=1)
    expected = grid - cv2.erode(grid, np.ones((3, 3), np.uint8))
    assert np.array_equal(outline, expected)
    assert outline[10, 10] == 0 and outline[5, 10] == 1 and outline[10, 0] == 1
    dilated = global_obstacle_map(grid)
    assert np.array_equal(dilated, cv2.dilate(expected, np.ones((5, 5), np.uint8)))
    assert np.array_equal(global_obstacle_map(grid, style="filled"), grid)


def test_l1_and_l2_norms():
    a = np.zeros((4, 4))
    b = a.copy()
    b[0, :3] = 1
    assert l1_norm(a, b) == 3.0
    assert l2_norm(a, b) == pytest.approx(np.sqrt(3))


def test_coarse_angle_search_is_close_to_exact_and_never_above_it():
    train = global_obstacle_map(box_map(13, 120))
    maps = np.stack([rotate_template(train[y : y + 40, x : x + 40], a) for y, x, a in [(10, 10, 33), (60, 50, 271)]])
    exact = ss_score(train, maps)
    approx = ss_score(train, maps, coarse=CoarseSearch(step=10, keep=3))
    assert np.all(approx.scores <= exact.scores + TOL)
    assert np.abs(approx.scores - exact.scores).max() <= 0.05


# ------------------------------------------------------------------------------------------------ errors


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda: ss_global(np.zeros((50, 50)), np.zeros((80, 80))), "larger than m_train"),
        (lambda: ss_global(np.full((70, 70), 2), np.zeros((70, 70))), "binary"),
        (lambda: ss_global(np.full((70, 70), np.nan), np.zeros((70, 70))), "NaN"),
        (lambda: ss_score(np.zeros((70, 70)), np.zeros((0, 60, 60))), "empty"),
        (lambda: ss_score(np.zeros((70, 70)), np.zeros((60, 60))), r"\(N, H, W\)"),
        (lambda: ss_score(np.zeros((70, 70)), np.zeros((1, 60, 60)), weights=np.ones((3, 3))), "shape"),
        (lambda: ss_score(np.zeros((70, 70)), np.zeros((1, 60, 60)), angles=[]), "angles"),
        (lambda: ss_score(np.zeros((70, 70)), np.zeros((1, 60, 60)), method="fft"), "method"),
        (lambda: ss_score(np.zeros((70, 70)), np.zeros((1, 80, 60))), "larger than the image"),
        (lambda: visit_weights(np.zeros((3, 3)), 0), "n_max"),
        (lambda: visit_weights(np.zeros((3, 3)), -2), "n_max"),
        (lambda: visit_weights(np.full((3, 3), np.nan), 5), "NaN"),
        (lambda: global_obstacle_map(np.zeros((3, 3)), style="hollow"), "style"),
        (lambda: l1_norm(np.zeros((3, 3)), np.zeros((3, 4))), "same-size"),
        (lambda: match(np.zeros((10, 10)), np.zeros((3, 3, 3))), r"\(H, W\)"),
        (lambda: ss_global(np.zeros((70, 70)), np.zeros((70, 70)), stride=0), "stride"),
    ],
)
def test_bad_input_raises_metrics_error_naming_the_problem(call, message):
    with pytest.raises(MetricsError, match=message):
        call()


def test_ss_global_many_is_ss_global_pair_by_pair_for_both_methods() -> None:
    rng = np.random.default_rng(21)
    train = (rng.random((70, 90)) < 0.1).astype(np.uint8)
    tests = [(rng.random(shape) < 0.1).astype(np.uint8) for shape in ((60, 60), (80, 64), (64, 100))]
    tests[1][:] = 0  # every window constant
    for method in ("fast", "reference"):
        many = ss_global_many(train, tests, window=30, stride=15, angles=(90, 200, 360), method=method)
        for test, result in zip(tests, many, strict=True):
            one = ss_global(train, test, window=30, stride=15, angles=(90, 200, 360), method=method)
            assert result.score == one.score and np.array_equal(result.scores, one.scores)
            assert np.array_equal(result.origins, one.origins) and result.n_constant == one.n_constant
    with pytest.raises(MetricsError, match="m_tests\\[1\\]"):
        ss_global_many(train, [tests[0], np.zeros((10, 10), np.uint8)], window=30)
