"""Episode scores, grid shortest paths and the Wilson interval against analytic answers."""

from __future__ import annotations

import math

import numpy as np
import pytest

from metrics.errors import MetricsError
from metrics.paths import shortest_path_length, shortest_path_lengths
from metrics.scores import barn_score, spl
from metrics.stats import wilson_interval


def test_spl_is_optimal_over_actual_length_for_successes_only() -> None:
    assert spl(True, 4.0, 5.0) == pytest.approx(0.8)
    assert spl(True, 4.0, 3.0) == 1.0  # shorter than the grid optimum: capped at 1
    assert spl(False, 4.0, 4.0) == 0.0
    assert math.isnan(spl(True, math.inf, 3.0))


def test_barn_score_clips_time_between_four_and_eight_optimal_times() -> None:
    # OT = 5 m / 0.25 m/s = 20 s; the BARN Challenge's run.py: OT / clip(T, 4 OT, 8 OT).
    assert barn_score(True, 5.0, 10.0, 0.25) == pytest.approx(20 / 80)  # faster than 4 OT counts as 4 OT
    assert barn_score(True, 5.0, 100.0, 0.25) == pytest.approx(20 / 100)
    assert barn_score(True, 5.0, 500.0, 0.25) == pytest.approx(20 / 160)  # slower than 8 OT counts as 8 OT
    assert barn_score(False, 5.0, 30.0, 0.25) == 0.0
    with pytest.raises(MetricsError):
        barn_score(True, 5.0, 30.0, 0.0)


def test_shortest_path_in_an_empty_grid_is_the_octile_distance() -> None:
    free = np.ones((30, 40), bool)
    goals = np.array([[0, 39], [29, 0], [29, 39], [10, 25]])
    expected = [39, 29, 29 * math.sqrt(2) + 10, 10 * math.sqrt(2) + 15]
    np.testing.assert_allclose(shortest_path_lengths(free, (0, 0), goals, resolution=1.0), expected)
    assert shortest_path_length(free, (0, 0), (29, 39), resolution=0.05) == pytest.approx(0.05 * expected[2])


def test_shortest_path_goes_through_the_door_and_never_cuts_corners() -> None:
    free = np.ones((21, 21), bool)
    free[:, 10] = False
    free[15, 10] = True  # a one-cell door in a wall at column 10
    # From (15, 0) to (15, 20) straight through the door: 20 cells.
    assert shortest_path_length(free, (15, 0), (15, 20), 1.0) == pytest.approx(20.0)
    # Two diagonal-only neighbours separated by blocked orthogonals are not connected.
    pinch = np.array([[True, False], [False, True]])
    assert shortest_path_length(pinch, (0, 0), (1, 1), 1.0) == math.inf
    free[15, 10] = False
    assert shortest_path_length(free, (15, 0), (15, 20), 1.0) == math.inf


@pytest.mark.parametrize(
    ("k", "n", "low", "high"),
    # Reference values from the closed form (Wilson 1927), z = 1.96.
    [(5, 10, 0.2366, 0.7634), (0, 10, 0.0, 0.2775), (10, 10, 0.7225, 1.0), (50, 100, 0.4038, 0.5962)],
)
def test_wilson_interval_matches_the_closed_form(k: int, n: int, low: float, high: float) -> None:
    lo, hi = wilson_interval(k, n)
    assert lo == pytest.approx(low, abs=1e-4) and hi == pytest.approx(high, abs=1e-4)


def test_wilson_interval_rejects_impossible_counts() -> None:
    with pytest.raises(MetricsError):
        wilson_interval(11, 10)
    assert wilson_interval(0, 0) == (0.0, 1.0)
