"""Leaderboard aggregate scores against hand-computed values."""

from __future__ import annotations

import math

import pytest

from metrics.errors import MetricsError
from metrics.leaderboard_scores import (
    aggregate,
    collision_rate,
    mean_time,
    rank_key,
    sr_per_tier,
    success_rate,
    transferability_score,
)


def test_rates_and_mean_time_by_hand():
    out = ["success", "collision", "timeout", "success"]
    assert success_rate(out) == 0.5 and collision_rate(out) == 0.25
    assert mean_time(out, [10.0, 1.0, 200.0, 20.0]) == 15.0
    assert math.isnan(mean_time(["timeout"], [5.0])) and math.isnan(success_rate([]))
    assert sr_per_tier(out, ["easy", "easy", "hard", "hard"]) == {"easy": 0.5, "hard": 0.5}
    with pytest.raises(MetricsError, match="unknown outcome"):
        success_rate(["win"])


def test_transferability_is_the_span_normalised_trapezoid():
    # points (0.2, 1), (0.6, 0.5), (1.0, 0): area = 0.4 * 0.75 + 0.4 * 0.25 = 0.4, span 0.8
    assert transferability_score([0.6, 0.2, 1.0], [0.5, 1.0, 0.0]) == pytest.approx(0.5)
    # equal SS values merge into their mean SR
    assert transferability_score([0.5, 0.5, 1.0], [1.0, 0.0, 0.5]) == pytest.approx(0.5)
    assert transferability_score([0.3], [0.7]) == pytest.approx(0.7)
    assert transferability_score([0.0, 1.0], [1.0, 1.0]) == pytest.approx(1.0)
    with pytest.raises(MetricsError, match=r"\[0, 1\]"):
        transferability_score([0.2, 1.5], [0.1, 0.2])


def test_aggregate_and_ranking():
    rows = [
        {"scene": "a", "outcome": "success", "spl": 0.8, "barn_score": 0.3, "time_s": 10.0},
        {"scene": "a", "outcome": "collision", "spl": 0.0, "barn_score": 0.0, "time_s": 2.0},
        {"scene": "b", "outcome": "success", "spl": math.nan, "barn_score": 0.1, "time_s": 30.0},
    ]
    s = aggregate(rows, {"a": "easy", "b": "hard"}, {"a": 0.9, "b": 0.5})
    assert s["sr"] == pytest.approx(2 / 3) and s["spl"] == pytest.approx(0.4) and s["mean_time_s"] == 20.0
    assert s["sr_per_scene"] == {"a": 0.5, "b": 1.0} and s["transferability"] == pytest.approx(0.75)
    better = rank_key({"sr": 0.5, "spl": 0.4, "barn": 0.1, "collision_rate": 0.1}, 100.0)
    tie_later = rank_key({"sr": 0.5, "spl": 0.4, "barn": 0.1, "collision_rate": 0.1}, 200.0)
    worse = rank_key({"sr": 0.5, "spl": 0.3, "barn": 0.9, "collision_rate": 0.0}, 0.0)
    assert sorted([worse, tie_later, better]) == [better, tie_later, worse]
