"""metrics.barn against hand derivations from BARN's definitions (dperille/jackal-map-creation).

Each expected value below is worked out by hand in the test's comment from the rules in metrics.barn's module
docstring. Those rules are BARN's ``difficulty_quant.py`` and ``gen_world_ca.py``. No expected value is taken from
the function under test. Grids are drawn row by row with ``#`` for an occupied cell and ``.`` for a free one.
Cells are (row, col).
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from metrics.barn import BARN_DISPERSION_MOVES, BARN_MEASURES, barn_c_space, barn_measures, barn_path
from metrics.errors import MetricsError

S2 = math.sqrt(2.0)


def grid(*rows: str) -> np.ndarray:
    """(H, W) int grid from strings, '#' = 1 (occupied), '.' = 0."""
    return np.array([[1 if ch == "#" else 0 for ch in row] for row in rows], dtype=np.int64)


def path(*cells: tuple[int, int]) -> np.ndarray:
    return np.array(cells, dtype=np.int64)


# --- configuration space ---------------------------------------------------------------------------------------


def test_c_space_grows_each_obstacle_by_a_square_clipped_at_the_border() -> None:
    # Radius 1 marks every cell within Chebyshev distance 1 of an obstacle; cells outside the grid count as free.
    # The obstacle at (0, 0) covers rows 0..1 x cols 0..1 (its window is clipped by the border).
    # The obstacle at (2, 3) covers rows 1..3 x cols 2..4. Row 4 and col 5 stay free.
    g = grid(
        "#.....",
        "......",
        "...#..",
        "......",
        "......",
    )
    expected = grid(
        "##....",
        "#####.",
        "..###.",
        "..###.",
        "......",
    )
    np.testing.assert_array_equal(barn_c_space(g, 1), expected)
    np.testing.assert_array_equal(barn_c_space(g, 0), g)  # radius 0: the grid itself


def test_c_space_default_is_barns_five_by_five_jackal() -> None:
    # BARN's jackal_radius = 2: a 5 x 5 window. The lone obstacle at (4, 5) covers rows 2..4 x cols 3..5. The
    # window is clipped by the bottom and right borders, and the cells beyond them do not count as obstacles.
    g = np.zeros((5, 6), np.int64)
    g[4, 5] = 1
    expected = grid(
        "......",
        "......",
        "...###",
        "...###",
        "...###",
    )
    out = barn_c_space(g)
    np.testing.assert_array_equal(out, expected)
    assert out.dtype == np.int64


# --- the five measures -------------------------------------------------------------------------------------------


def test_distance_is_centre_to_centre_counts_repeated_cells_and_ignores_the_border() -> None:
    # The only obstacle is (0, 4). The border is no obstacle, so border cells measure to (0, 4):
    #   d(3, 0) = sqrt(3^2 + 4^2) = 5 (listed twice: counted twice)
    #   d(0, 0) = 4 (centre to centre, no half-cell offset)
    #   d(1, 3) = sqrt(1 + 1) = sqrt(2)
    # mean over the 4 entries = (5 + 5 + 4 + sqrt 2) / 4 (the mean of the distinct cells would be (5 + 4 + sqrt 2) / 3)
    cs = grid(
        "....#",
        ".....",
        ".....",
        ".....",
    )
    m = barn_measures(cs, path((3, 0), (3, 0), (0, 0), (1, 3)))
    assert m["distance_to_closest_obstacle"] == pytest.approx((5 + 5 + 4 + S2) / 4, abs=1e-6)


def test_distance_without_any_obstacle_is_barns_python2_fallback() -> None:
    # With no occupied cell BARN returns (rows - 1) / 2 under Python 2 integer division: (6 - 1) / 2 = 2, not 2.5.
    cs = np.zeros((6, 4), np.int64)
    m = barn_measures(cs, path((0, 0), (5, 3)))
    assert m["distance_to_closest_obstacle"] == pytest.approx(2.0, abs=1e-6)


def test_visibility_counts_free_cells_from_the_origin_on_eight_rays_without_cap() -> None:
    # Each ray counts the free cells p, p+u, p+2u, ... (origin included) before an occupied cell or the border.
    # The count is weighted by |u| (1 or sqrt 2), and the 8 rays are averaged. Only (0, 4) is occupied.
    # From (1, 1):
    #   (-1,-1): (1,1),(0,0) -> 2 cells -> 2 sqrt2.  (-1,0): (1,1),(0,1) -> 2.  (-1,1): (1,1),(0,2) -> 2 sqrt2
    #   (0,-1): (1,1),(1,0) -> 2.  (0,1): (1,1),(1,2),(1,3),(1,4) -> 4 (a ray that leaves the grid still counts)
    #   (1,-1): (1,1),(2,0) -> 2 sqrt2.  (1,0): (1,1),(2,1) -> 2.  (1,1): (1,1),(2,2) -> 2 sqrt2
    #   v(1,1) = (2 + 2 + 2 + 4 + 8 sqrt2) / 8 = (10 + 8 sqrt2) / 8
    # From (2, 2):
    #   (-1,-1): (2,2),(1,1),(0,0) -> 3 sqrt2.  (-1,0): (2,2),(1,2),(0,2) -> 3.  (-1,1): (2,2),(1,3), then (0,4) is
    #   occupied -> 2 sqrt2.  (0,-1): (2,2),(2,1),(2,0) -> 3.  (0,1): (2,2),(2,3),(2,4) -> 3.
    #   (1,-1), (1,0), (1,1): only (2,2) -> sqrt2, 1, sqrt2
    #   v(2,2) = (3 + 3 + 3 + 1 + (3 + 2 + 1 + 1) sqrt2) / 8 = (10 + 7 sqrt2) / 8
    # The path visits (2, 2) twice: mean = (v(1,1) + 2 v(2,2)) / 3 = (30 + 22 sqrt2) / 24.
    cs = grid(
        "....#",
        ".....",
        ".....",
    )
    m = barn_measures(cs, path((1, 1), (2, 2), (2, 2)))
    assert m["average_visibility"] == pytest.approx((30 + 22 * S2) / 24, abs=1e-6)


def test_dispersion_reaches_three_steps_on_minus_two_knight_moves_but_two_on_plus_two() -> None:
    # Radius 3. BARN steps "count" by 2 only when a move component equals +2. So from (0, 6) the move (1, -2) takes
    # 3 steps, to (1,4), (2,2), (3,0). It finds the obstacle at (3, 0), and that is its only walled direction: every
    # other ray from (0, 6) leaves the grid or runs over free cells (e.g. (1,0): (1,6), (2,6), (3,6); (1,-1): (1,5),
    # (2,4), (3,3)). One walled direction among 16 gives 2 changes around the circle.
    # The mirror image is (0, 1) with the move (1, 2). It takes only 2 steps, (1,3) and (2,5), so it never reaches
    # the obstacle at (3, 7). Its other rays are free or leave the grid, so it has 0 walled directions and 0 changes.
    # Path (0,6), (0,6), (0,1): mean = (2 + 2 + 0) / 3.
    cs = grid(
        "........",
        "........",
        "........",
        "#......#",
    )
    m = barn_measures(cs, path((0, 6), (0, 6), (0, 1)), dispersion_radius=3)
    assert m["dispersion"] == pytest.approx(4 / 3, abs=1e-6)


def test_dispersion_counts_changes_in_barns_list_order() -> None:
    # From (1, 2) in this 3 x 4 grid with radius 3, only two directions are walled: (0, -1) hits (1, 1), and
    # (-1, -2) hits (0, 0). Every other ray leaves the grid after at most two free cells (checked one by one: (0,1)
    # -> (1,3) then out; (1,1) -> (2,3) then out; (1,0) -> (2,2) then out; (1,-1) -> (2,1) then out; (-1,-1) ->
    # (0,1) then out; (-1,0) -> (0,2) then out; (-1,1) -> (0,3) then out; the knight moves go straight out or, like
    # (1,-2) -> (2,0), out next). In BARN's list, (0,-1) is index 8 and (-1,-2) is index 11, with (-2,-1) and
    # (-1,-1) between them. That gives F..F T F F T F..F: 4 changes. In the true angular order the two walled rays
    # are neighbours and would give 2.
    assert BARN_DISPERSION_MOVES[8] == (0, -1) and BARN_DISPERSION_MOVES[11] == (-1, -2)
    cs = grid(
        "#...",
        ".#..",
        "....",
    )
    m = barn_measures(cs, path((1, 2), (2, 3)))
    # (2, 3), from the bottom-right corner: (-1,-2) hits (1, 1) at once, so it is walled. (0,-1) passes (2,2),
    # (2,1), (2,0), all free. (-1,-1) passes (1,2) and (0,1), free, then leaves the grid. (-1,0) passes (1,3) and
    # (0,3). (-2,-1) passes (0,2), then leaves. Every other ray leaves the grid at once. One walled direction gives
    # 2 changes. Mean over the 2 entries = (4 + 2) / 2.
    assert m["dispersion"] == pytest.approx((4 + 2) / 2, abs=1e-6)


def test_characteristic_dimension_is_the_narrowest_of_four_axes_excluding_the_cell() -> None:
    # Along each axis, count the free cells beyond the cell on both sides until an occupied cell or the border, and
    # weight by |axis|. Take the minimum over (0,1), (1,1), (1,0), (1,-1).
    # (2, 1):
    #   (0,1): right (2,2..5) -> 4, left (2,0) -> 1: 5
    #   (1,1): down-right (3,2) occupied -> 0, up-left (1,0) then out -> 1: 1 * sqrt2
    #   (1,0): down (3,1) -> 1, up (1,1) -> 1: 2
    #   (1,-1): down-left (3,0) then out -> 1, up-right (1,2) then (0,3) occupied -> 1: 2 sqrt2
    #   cd = sqrt2
    # (2, 4):
    #   (0,1): right (2,5) -> 1, left (2,3..0) -> 4: 5
    #   (1,1): (3,5) then out -> 1, (1,3) then (0,2) occupied -> 1: 2 sqrt2
    #   (1,0): (3,4) -> 1, (1,4) -> 1: 2
    #   (1,-1): (3,3) then (4,2) occupied -> 1, (1,5) then out -> 1: 2 sqrt2
    #   cd = 2
    # (1, 5), on the border: (1,1) has (2,6) outside and (0,4) occupied, so 0 cells: cd = 0
    # mean = (sqrt2 + 2 + 0) / 3
    cs = grid(
        "######",
        "......",
        "......",
        "..#...",
        "######",
    )
    m = barn_measures(cs, path((2, 1), (2, 4), (1, 5)))
    assert m["characteristic_dimension"] == pytest.approx((S2 + 2 + 0) / 3, abs=1e-6)


def test_tortuosity_is_arc_over_chord_with_the_repeated_start_adding_nothing() -> None:
    # arc = |(0,0)-(0,0)| + |(0,0)-(0,1)| + |(0,1)-(1,2)| + |(1,2)-(2,2)| = 0 + 1 + sqrt2 + 1
    # chord = |(2,2) - (0,0)| = 2 sqrt2;  T = (2 + sqrt2) / (2 sqrt2)
    cs = np.zeros((3, 3), np.int64)
    m = barn_measures(cs, path((0, 0), (0, 0), (0, 1), (1, 2), (2, 2)))
    assert m["tortuosity"] == pytest.approx((2 + S2) / (2 * S2), abs=1e-6)


def test_an_occupied_path_cell_gets_barns_sentinels() -> None:
    # Occupied (1, 1): distance 0, visibility 0 (every ray starts on the obstacle), dispersion -1 and
    # characteristic dimension -1 (BARN's sentinels, averaged in like any value).
    # Free (0, 0):
    #   distance = |(0,0) - (1,1)| = sqrt2
    #   visibility: the 5 rays that leave the grid at once count only the origin (1, sqrt2, 1, sqrt2, sqrt2 for (-1,0),
    #     (-1,1), (0,-1), (1,-1), (-1,-1)). (0,1) and (1,0) count 3 cells each. (1,1) stops at (1,1): sqrt2.
    #     v = (1 + 1 + 3 + 3 + 4 sqrt2) / 8 = 1 + sqrt2 / 2
    #   dispersion: only (1,1) is walled (the others are free within the grid or leave it): 2 changes
    #   characteristic dimension: the (1,1) axis has (1,1) occupied on one side and the border on the other: 0
    # means over [(1,1), (0,0)]; tortuosity = sqrt2 / sqrt2 = 1
    cs = grid(
        "...",
        ".#.",
        "...",
    )
    m = barn_measures(cs, path((1, 1), (0, 0)))
    expected = {
        "distance_to_closest_obstacle": (0 + S2) / 2,
        "average_visibility": (0 + 1 + S2 / 2) / 2,
        "dispersion": (-1 + 2) / 2,
        "characteristic_dimension": (-1 + 0) / 2,
        "tortuosity": 1.0,
    }
    assert tuple(m) == BARN_MEASURES
    for key, value in expected.items():
        assert m[key] == pytest.approx(value, abs=1e-6), key


# --- the path ---------------------------------------------------------------------------------------------------


def test_path_is_the_known_shortest_route_with_the_start_repeated() -> None:
    # Free cells: (1,0), (1,1), (1,2), (2,2), (3,2), (3,3), (3,4), (3,5).
    # From the start (1,0), the only free neighbour is (1,1) (the diagonals (0,1) and (2,1) are occupied).
    # Heading (0,1), (1,1) may go (-1,1) (occupied), (0,1) to (1,2), or (1,1) to (2,2). The diagonal is allowed
    # because only one of the cells it passes, (2,1), is occupied.
    # (1,2) heading (0,1) is a dead end: a 90-degree turn down is not allowed. (2,2) heading (1,1) may go (1,1) to
    # (3,3) or (1,0) to (3,2). (3,2) heading (1,0) is a dead end. (3,3) heading (1,1) goes (0,1) to (3,4), then
    # straight on to (3,5).
    # The only route is the 8-connected shortest path, 3 + 2 sqrt2 long. get_path puts the start in front of it.
    cs = grid(
        "######",
        "...###",
        "##.###",
        "##....",
        "######",
    )
    route = [(1, 0), (1, 1), (2, 2), (3, 3), (3, 4), (3, 5)]
    np.testing.assert_array_equal(barn_path(cs, (1, 0), (3, 5)), path(route[0], *route))
    np.testing.assert_array_equal(barn_path(cs, (1, 0), (3, 5), repeat_start=False), path(*route))


def test_path_cuts_a_corner_past_one_occupied_cell() -> None:
    # BARN refuses a diagonal only when both cells it passes are occupied. From (1,0), the diagonal to (2,1) passes
    # (2,0) (occupied) and (1,1) (free), so it is allowed. (1,1) is a dead end heading (0,1). (2,1) heading (1,1)
    # goes (1,1) to (3,2), which passes (3,1) (free) and (2,2) (occupied), and then (0,1) to the goal (3,3).
    # Length 2 sqrt2 + 1. A no-corner-cutting planner would need (1,1), (2,1), (3,1), (3,2) instead, 5 steps long.
    cs = grid(
        "####",
        "..##",
        "#.##",
        "#...",
        "####",
    )
    np.testing.assert_array_equal(barn_path(cs, (1, 0), (3, 3)), path((1, 0), (1, 0), (2, 1), (3, 2), (3, 3)))


def test_path_cannot_take_a_hairpin_turn() -> None:
    # The corridor runs east along row 1 and back west along row 3. An 8-connected path exists. BARN's A* turns
    # at most 45 degrees per step:
    # - (1,2) heading (0,1) reaches (1,3), a dead end, and (2,3) diagonally (passing (2,2) occupied and (1,3) free).
    # - (2,3) heading (1,1) can only go (1,0) to (3,3).
    # - (3,3) heading (1,0) may only go down into the wall.
    # Cells are closed whatever direction reached them, so the search runs out: there is no path.
    cs = grid(
        "#####",
        "....#",
        "###.#",
        "....#",
        "#####",
    )
    out = barn_path(cs, (1, 0), (3, 0))
    assert out.shape == (0, 2)


def test_path_follows_barns_costs_new_nodes_without_heuristic() -> None:
    # The only obstacle is (2, 0), so d = sqrt((r - 2)^2 + c^2). The penalty 5 / d applies where d <= 2:
    #   (0,1): d = sqrt5 > 2, so 0.  (0,2), (1,2): 0.  (1,0), (2,1): d = 1, so 5.  (1,1): 5 / sqrt2.
    #   (2,2): d = 2, so 2.5
    # New nodes get f = g + penalty (BARN's child.f = child.g + child.f + penalty, with child.f still 0). Updated
    # nodes get f = g + h + penalty. The first smallest f of the open list is popped:
    #   pop (0,0): add (0,1) f = 1, (1,1) f = sqrt2 + 5/sqrt2 = 4.950, (1,0) f = 1 + 5 = 6
    #   pop (0,1) (f 1), heading (0,1): add (0,2) f = 2, (1,2) f = 1 + sqrt2 = 2.414
    #   pop (0,2) (f 2): its three moves leave the grid
    #   pop (1,2) (f 2.414), heading (1,1): add (2,2), g = 2 + sqrt2, f = 3.414 + 2.5 = 5.914
    #   pop (1,1) (f 4.950), heading (1,1): (2,2) in the open list with a lower g = 2 sqrt2 < 3.414, so re-parent it,
    #     f = 2.828 + 0 + 2.5 = 5.328. Add (2,1), f = 1 + sqrt2 + 5 = 7.414
    #   pop (2,2) (f 5.328): the goal, reached through (1,1)
    # Had new nodes carried h, (0,1) would be at 1 + sqrt5 and (1,1) at 6.364. The goal (f 5.914 through (1,2))
    # would then be popped before (1,1), giving the longer (0,0), (0,1), (1,2), (2,2).
    cs = grid(
        "...",
        "...",
        "#..",
    )
    np.testing.assert_array_equal(barn_path(cs, (0, 0), (2, 2)), path((0, 0), (0, 0), (1, 1), (2, 2)))


def test_path_breaks_ties_by_the_first_node_of_the_open_list() -> None:
    # The only obstacle is (1, 1), so d = sqrt((r - 1)^2 + (c - 1)^2). The penalty 5 / d applies where d <= 2:
    #   (0,0), (0,2), (2,0), (2,2): 5 / sqrt2.  (1,0), (1,2), (2,1): 5.  (3,1): 2.5.  (3,0), (3,2): 0
    # pop (0,1). The start's moves in BARN's order add (0,2) f = 1 + 5/sqrt2, then (1,2) f = sqrt2 + 5, then (1,0)
    #   f = sqrt2 + 5, then (0,0) f = 1 + 5/sqrt2. Both diagonals pass (1,1), but the other cell they pass is free.
    # pop (0,2), then (0,0) (the first of two equal f). Each one's three moves leave the grid.
    # pop (1,2): it ties exactly with (1,0) at sqrt2 + 5 and comes first in the list. Heading (1,1), it adds
    #   (2,2), g = 1 + sqrt2, f = 2.414 + 5/sqrt2 = 5.950
    # pop (2,2), heading (1,0): add (3,2) f = 3.414 + 0, then (3,1) g = 1 + 2 sqrt2, f = 3.828 + 2.5 = 6.328
    # pop (3,2) (f 3.414): its moves leave the grid
    # pop (3,1) (f 6.328 < 6.414), heading (1,-1): add (3,0) with f = 4.828 + 0, the goal, which is popped next
    # BARN thus takes the right-hand detour, 2 + 2 sqrt2 long. Popping (1,0) at the tie would have given the
    # left-hand route (0,1), (1,0), (2,0), (3,0), 2 + sqrt2 long.
    cs = grid(
        "...",
        ".#.",
        "...",
        "...",
    )
    expected = path((0, 1), (0, 1), (1, 2), (2, 2), (3, 1), (3, 0))
    np.testing.assert_array_equal(barn_path(cs, (0, 1), (3, 0)), expected)


def test_planned_path_feeds_the_measures() -> None:
    # Straight corridor: row 1 of a 3-row grid whose rows 0 and 2 are occupied. The start (1,0) can only go east,
    # and every later node only straight, so the path is (1,0), (1,0), (1,1), (1,2), (1,3).
    # Distance 1 everywhere. Tortuosity = 3 / 3 = 1.
    # Visibility, (1,c), in a 4-wide corridor: east 4 - c, west c + 1, and the 6 rays up or down count only the
    # origin (1 for the 2 vertical rays, sqrt2 for the 4 diagonal ones).
    #   v = (4 - c + c + 1 + 2 + 4 sqrt2) / 8 = (7 + 4 sqrt2) / 8 for every c
    # Characteristic dimension: the vertical axis has 0 free cells beyond the cell, so 0.
    cs = grid(
        "####",
        "....",
        "####",
    )
    p = barn_path(cs, (1, 0), (1, 3))
    np.testing.assert_array_equal(p, path((1, 0), (1, 0), (1, 1), (1, 2), (1, 3)))
    m = barn_measures(cs, p)
    assert m["distance_to_closest_obstacle"] == pytest.approx(1.0, abs=1e-6)
    assert m["average_visibility"] == pytest.approx((7 + 4 * S2) / 8, abs=1e-6)
    assert m["characteristic_dimension"] == pytest.approx(0.0, abs=1e-6)
    assert m["tortuosity"] == pytest.approx(1.0, abs=1e-6)


# --- errors --------------------------------------------------------------------------------------------------------


def test_bad_inputs_raise_metrics_errors_that_name_the_value() -> None:
    cs = np.zeros((4, 4), np.int64)
    cs[0, 0] = 1
    with pytest.raises(MetricsError, match="same cell"):
        barn_measures(cs, path((1, 1), (2, 2), (1, 1)))
    with pytest.raises(MetricsError, match=r"\(4, 0\) lies outside"):
        barn_measures(cs, path((1, 1), (4, 0)))
    with pytest.raises(MetricsError, match=r"values \[2\]"):
        barn_measures(cs * 2, path((1, 1), (2, 2)))
    with pytest.raises(MetricsError, match="dispersion_radius"):
        barn_measures(cs, path((1, 1), (2, 2)), dispersion_radius=0)
    with pytest.raises(MetricsError, match=r"\(N >= 2, 2\)"):
        barn_measures(cs, path((1, 1)))
    with pytest.raises(MetricsError, match=r"start \(0, 0\) is an occupied"):
        barn_path(cs, (0, 0), (3, 3))
    with pytest.raises(MetricsError, match="outside"):
        barn_path(cs, (1, 1), (3, 4))
    with pytest.raises(MetricsError, match="robot_radius_cells"):
        barn_c_space(cs, -1)
    with pytest.raises(MetricsError, match="divides by zero"):
        barn_path(np.zeros((2, 3), np.int64), (0, 0), (1, 2))
