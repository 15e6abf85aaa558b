"""Rasterisation and navigability against hand-computed pixel extents and analytic shapes (DESIGN.md section 2)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from scenegen.navigability import clearance_m, inflate, navigability
from scenegen.raster import grid_shape, rasterize
from scenegen.scene import Obstacle, Scene
from tests.scenegen.conftest import pixel_centres, reference_inflate


def one(obstacle: Obstacle, width_m: float = 10.0, height_m: float = 10.0) -> Scene:
    return Scene(id="t", obstacles=(obstacle,), width_m=width_m, height_m=height_m)


def test_axis_aligned_box_covers_exactly_the_hand_computed_pixels() -> None:
    # x in [1.485, 2.515]: centres (c + 0.5) * 0.05 inside for c + 0.5 in [29.7, 50.3], i.e. c = 30..49.
    # y in [7.765, 8.235]: 10 - (r + 0.5) * 0.05 inside for r + 0.5 in [35.3, 44.7], i.e. r = 35..44.
    grid = rasterize(one(Obstacle.box((2.0, 8.0), (1.03, 0.47))))
    expected = np.zeros((200, 200), np.uint8)
    expected[35:45, 30:50] = 1
    assert grid.dtype == np.uint8 and grid.shape == (200, 200)
    np.testing.assert_array_equal(grid, expected)


def test_pixel_centres_on_a_box_edge_count_as_obstacle() -> None:
    # At 0.25 m/px every number here is exact in binary, and all four box edges pass through pixel centres:
    # x in [0.625, 1.375] holds the centres of c = 2..5 (0.625 and 1.375 on the edges);
    # y in [2.625, 3.375] holds 4 - (r + 0.5) * 0.25 for r = 2..5 (3.375 and 2.625 on the edges).
    grid = rasterize(one(Obstacle.box((1.0, 3.0), (0.75, 0.75)), 4.0, 4.0), resolution=0.25)
    expected = np.zeros((16, 16), np.uint8)
    expected[2:6, 2:6] = 1
    np.testing.assert_array_equal(grid, expected)


@pytest.mark.parametrize(("width_m", "height_m", "resolution"), [(10.0, 10.0, 0.05), (6.0, 4.0, 0.1), (3.0, 5.0, 0.02)])
def test_random_axis_aligned_boxes_match_the_pixel_centre_formula(width_m: float, height_m: float, resolution: float):
    rng = np.random.default_rng(7)
    shape = grid_shape(width_m, height_m, resolution)
    assert shape == (round(height_m / resolution), round(width_m / resolution))
    x, y = pixel_centres(shape, height_m, resolution)
    checked = 0
    while checked < 40:
        x0, x1 = np.sort(rng.uniform(0, width_m, 2))
        y0, y1 = np.sort(rng.uniform(0, height_m, 2))
        # Skip draws with an edge within 1e-6 m of a pixel centre, where float rounding decides.
        if any(abs(((v / resolution) - 0.5) - round((v / resolution) - 0.5)) < 1e-6 for v in (x0, x1, y0, y1)):
            continue
        box = Obstacle.box(((x0 + x1) / 2, (y0 + y1) / 2), (x1 - x0, y1 - y0))
        expected = ((x >= x0) & (x <= x1) & (y >= y0) & (y <= y1)).astype(np.uint8)
        np.testing.assert_array_equal(rasterize(one(box, width_m, height_m), resolution), expected)
        checked += 1


def test_row_zero_is_the_top_of_the_scene() -> None:
    top = rasterize(one(Obstacle.box((1.0, 9.85), (1.0, 0.1))))  # y in [9.8, 9.9] -> rows 2, 3
    bottom = rasterize(one(Obstacle.box((1.0, 0.15), (1.0, 0.1))))  # y in [0.1, 0.2] -> rows 196, 197
    assert sorted(set(np.nonzero(top)[0])) == [2, 3]
    assert sorted(set(np.nonzero(bottom)[0])) == [196, 197]
    assert sorted(set(np.nonzero(top)[1])) == list(range(10, 30))


def test_non_square_scene_has_rows_along_y_and_columns_along_x() -> None:
    # 6 m wide, 4 m high: 80 rows x 120 columns; a box in the top-right corner lands at small rows, large columns.
    grid = rasterize(one(Obstacle.box((5.5, 3.5), (0.9, 0.9)), 6.0, 4.0))
    assert grid.shape == (80, 120)
    rows, cols = np.nonzero(grid)
    assert (rows.min(), rows.max(), cols.min(), cols.max()) == (1, 18, 101, 118)


@pytest.mark.parametrize(("cx", "cy", "r"), [(5.0, 5.0, 0.73), (2.013, 7.31, 0.4), (8.5, 1.2, 0.025), (3.3, 3.3, 1.9)])
def test_circle_matches_the_analytic_disc(cx: float, cy: float, r: float) -> None:
    x, y = pixel_centres((200, 200), 10.0, 0.05)
    d2 = (x - cx) ** 2 + (y - cy) ** 2
    assert np.abs(np.sqrt(d2) - r).min() > 1e-9  # no centre on the rim, so the reference is unambiguous
    expected = (d2 <= r * r).astype(np.uint8)
    for kind in ("cylinder", "post"):
        np.testing.assert_array_equal(rasterize(one(Obstacle.cylinder((cx, cy), r, kind=kind))), expected)


def test_large_disc_pixel_count_approaches_its_area() -> None:
    grid = rasterize(one(Obstacle.cylinder((5.0, 5.0), 3.0)))
    assert grid.sum() * 0.05**2 == pytest.approx(math.pi * 9.0, rel=5e-3)


def half_plane_mask(vertices: list[tuple[float, float]], x: np.ndarray, y: np.ndarray) -> np.ndarray:
    """Point-in-convex-polygon (counter-clockwise vertices) by the sign of each edge's cross product."""
    inside = np.ones(x.shape, bool)
    for (x0, y0), (x1, y1) in zip(vertices, vertices[1:] + vertices[:1], strict=True):
        inside &= (x1 - x0) * (y - y0) - (y1 - y0) * (x - x0) >= 0
    return inside


def test_rotated_box_matches_a_half_plane_test() -> None:
    box = Obstacle.box((4.0, 6.0), (2.0, 0.6), yaw=math.radians(30))
    x, y = pixel_centres((200, 200), 10.0, 0.05)
    expected = half_plane_mask(list(box.corners()), x, y)
    np.testing.assert_array_equal(rasterize(one(box)).astype(bool), expected)
    assert expected.sum() * 0.05**2 == pytest.approx(1.2, rel=0.03)


def test_convex_polygon_matches_a_half_plane_test() -> None:
    vertices = [(2.0, 2.0), (4.1, 2.3), (4.6, 4.4), (3.0, 5.2), (1.7, 3.9)]
    x, y = pixel_centres((200, 200), 10.0, 0.05)
    np.testing.assert_array_equal(
        rasterize(one(Obstacle.polygon(vertices))).astype(bool), half_plane_mask(vertices, x, y)
    )


def test_non_convex_polygon_leaves_its_notch_free() -> None:
    # An L shape: the 1 x 1 notch at the upper right must stay free.
    ell = Obstacle.polygon([(1.0, 1.0), (3.0, 1.0), (3.0, 2.0), (2.0, 2.0), (2.0, 3.0), (1.0, 3.0)])
    grid = rasterize(one(ell))
    x, y = pixel_centres((200, 200), 10.0, 0.05)
    notch = (x > 2.0) & (x < 3.0) & (y > 2.0) & (y < 3.0)
    assert grid[notch].sum() == 0
    assert grid.sum() == 3 * 400  # 3 of the 4 unit squares, 400 px each


def test_overlapping_obstacles_stay_binary() -> None:
    scene = Scene(id="o", obstacles=(Obstacle.box((5, 5), (2, 2)), Obstacle.cylinder((5, 5), 0.5)))
    assert set(np.unique(rasterize(scene))) == {0, 1}


def divided_scene(door_m: float) -> Scene:
    """Boundary walls and a divider at x in [5.0, 5.1] with a door from y = 4.0 to 4.0 + door_m (pixel edges)."""
    walls = (
        Obstacle.box((5.0, 0.05), (10.0, 0.1), kind="wall"),
        Obstacle.box((5.0, 9.95), (10.0, 0.1), kind="wall"),
        Obstacle.box((0.05, 5.0), (0.1, 9.8), kind="wall"),
        Obstacle.box((9.95, 5.0), (0.1, 9.8), kind="wall"),
        Obstacle.box((5.05, 2.05), (0.1, 3.9), kind="wall"),
        Obstacle.box((5.05, (4.0 + door_m + 9.9) / 2), (0.1, 9.9 - 4.0 - door_m), kind="wall"),
    )
    return Scene(id="d", obstacles=walls)


def test_door_wider_than_the_robot_joins_the_two_halves() -> None:
    # 7 free pixels in the door; a 3 px robot radius leaves its middle pixel free: one region.
    nav = navigability(rasterize(divided_scene(0.35)), 0.15)
    assert nav.n_components == 1 and nav.share == 1.0 and nav.ok(0.99)


def test_door_as_wide_as_the_robot_splits_the_scene() -> None:
    # 6 free pixels: every door pixel has an obstacle pixel centre within 3 px, so the halves separate.
    nav = navigability(rasterize(divided_scene(0.30)), 0.15)
    assert nav.n_components == 2
    assert nav.share == pytest.approx(0.5, abs=0.02)
    assert not nav.ok(0.9)
    assert nav.region.sum() == round(nav.share * nav.free_cells)


def test_inflation_matches_a_shift_and_or_reference() -> None:
    rng = np.random.default_rng(3)
    grid = (rng.random((120, 90)) < 0.01).astype(np.uint8)
    for radius in (0.15, 0.17, 0.3):
        np.testing.assert_array_equal(inflate(grid, radius).astype(bool), reference_inflate(grid, radius / 0.05))


def test_empty_scene_without_walls_keeps_the_robot_three_pixels_from_the_edge() -> None:
    nav = navigability(np.zeros((200, 200), np.uint8), 0.15)
    assert nav.free_cells == 194 * 194 and nav.n_components == 1
    assert not nav.region[:3].any() and nav.region[3, 3:197].all()


def test_clearance_of_an_empty_scene_is_the_distance_to_the_edge() -> None:
    clearance = clearance_m(np.zeros((200, 200), np.uint8))
    x, y = pixel_centres((200, 200), 10.0, 0.05)
    exact = np.minimum.reduce([x, 10.0 - x, y, 10.0 - y])
    np.testing.assert_allclose(clearance, exact, atol=1e-6)


def test_clearance_next_to_a_box_is_the_gap_to_its_edge() -> None:
    grid = rasterize(one(Obstacle.box((5.0, 5.0), (2.0, 2.0))))  # covers x, y in [4, 6]: columns 80..119
    clearance = clearance_m(grid)
    assert clearance[100, 100] == 0.0
    # Row 100 (y = 4.975), column 130 (x = 6.525): 0.525 m right of the box edge.
    assert clearance[100, 130] == pytest.approx(0.525, abs=1e-6)
