"""BARN's measures and the scene measures on hand-built grids with hand-computed values (resolution 1 m/cell)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from metrics.complexity import (
    COMPLEXITY_MEASURES,
    characteristic_dimension,
    dispersion,
    distance_map,
    obstacle_count,
    ray_lengths,
    scene_complexity,
    shortest_path_cells,
    tortuosity,
    visibility,
)


def corridor() -> np.ndarray:
    """20 x 40 cells, blocked except rows 8..11: a 4-cell-wide corridor along the full width."""
    blocked = np.ones((20, 40), np.uint8)
    blocked[8:12] = 0
    return blocked


def test_distance_map_measures_to_the_nearest_blocked_edge_and_the_border() -> None:
    blocked = np.zeros((5, 5), np.uint8)
    blocked[2, 2] = 1
    d = distance_map(blocked, resolution=1.0)
    assert d[2, 2] == 0
    assert d[2, 1] == pytest.approx(0.5)  # one centre away, less half a cell
    assert d[1, 1] == pytest.approx(math.sqrt(2) - 0.5)
    assert d[0, 0] == pytest.approx(0.5)  # the outside of the grid counts as blocked
    assert distance_map(corridor(), 0.05)[9, 20] == pytest.approx(1.5 * 0.05)


def test_rays_in_a_corridor_have_the_hand_computed_lengths() -> None:
    # from the centre of (9, 20): right and left open (border 19.5 away, capped at 10), up 1.5 to row 7's edge,
    # down 2.5 to row 12's edge
    r = ray_lengths(corridor(), np.array([[9, 20]]), n_rays=4, max_range=10.0, resolution=1.0, step=0.25)
    np.testing.assert_allclose(r[0], [10.0, 1.5, 10.0, 2.5], atol=0.125)
    assert visibility(r)[0] == pytest.approx((10 + 10 + 1.5 + 2.5) / 4, abs=0.125)
    assert dispersion(r, 10.0)[0] == 4  # open, blocked, open, blocked
    assert characteristic_dimension(r)[0] == pytest.approx(4.0, abs=0.25)  # the corridor's width
    dead_end = ray_lengths(corridor(), np.array([[9, 2]]), n_rays=4, max_range=10.0, resolution=1.0)
    np.testing.assert_allclose(dead_end[0], [10.0, 1.5, 2.5, 2.5], atol=0.125)
    assert dispersion(dead_end, 10.0)[0] == 2  # one way out


def test_measures_follow_their_formulas_on_given_ray_lengths() -> None:
    r = np.array([[1.0, 2.0, 3.0, 4.0, 5.0, 6.0], [6.0, 6.0, 6.0, 6.0, 6.0, 6.0]])
    np.testing.assert_allclose(visibility(r), [3.5, 6.0])
    np.testing.assert_allclose(characteristic_dimension(r), [min(1 + 4, 2 + 5, 3 + 6), 12.0])
    np.testing.assert_array_equal(dispersion(r, 6.0), [2, 0])


def test_tortuosity_is_path_length_over_chord() -> None:
    assert tortuosity(np.array([[0, c] for c in range(4)])) == pytest.approx(1.0)
    l_path = [[0, 0], [0, 1], [0, 2], [0, 3], [1, 3], [2, 3], [3, 3], [4, 3]]
    assert tortuosity(np.array(l_path)) == pytest.approx(7 / 5)
    assert math.isnan(tortuosity(np.array([[1, 1]])))


def test_obstacle_count_uses_eight_connected_components_of_the_raw_grid() -> None:
    g = np.zeros((8, 8), np.uint8)
    g[0, 0] = g[1, 1] = 1  # diagonal neighbours: one obstacle
    g[5:7, 5:7] = 1
    g[0, 7] = 1
    assert obstacle_count(g) == 3
    assert obstacle_count(np.zeros((3, 3))) == 0


def test_shortest_path_cells_run_from_start_to_goal_around_a_wall() -> None:
    free = np.ones((5, 5), bool)
    free[0:4, 2] = False
    cells = shortest_path_cells(free, (0, 0), (0, 4))
    assert tuple(cells[0]) == (0, 0) and tuple(cells[-1]) == (0, 4)
    assert not any(not free[r, c] for r, c in cells)
    assert np.abs(np.diff(cells, axis=0)).max() == 1
    assert len(shortest_path_cells(free, (0, 0), (0, 2))) == 0  # blocked goal


def test_scene_complexity_of_a_straight_corridor() -> None:
    blocked = corridor()
    raw = np.zeros_like(blocked)
    raw[0:3, 0:3] = 1
    out = scene_complexity(raw, blocked, [(9, 2)], [(9, 37)], resolution=1.0, n_rays=8, max_range=10.0)
    assert set(out) == {*COMPLEXITY_MEASURES, "n_paths"}
    assert out["distance_to_obstacle_m"] == pytest.approx(1.5)  # row 9 is 2 centres below row 7
    assert out["tortuosity"] == pytest.approx(1.0)
    assert out["optimal_length_m"] == pytest.approx(35.0)
    assert out["characteristic_dimension_m"] == pytest.approx(4.0, abs=0.25)
    assert out["narrowest_passage_m"] == pytest.approx(4.0, abs=0.25)
    assert out["free_share"] == pytest.approx(4 * 40 / (20 * 40))
    assert out["obstacle_count"] == 1
    assert out["n_paths"] == 1
    walled = scene_complexity(raw, blocked, [(9, 2)], [(3, 3)], resolution=1.0)
    assert walled["n_paths"] == 0 and math.isnan(walled["tortuosity"])
