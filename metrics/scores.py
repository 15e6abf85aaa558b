"""Episode scores, defined once (DESIGN.md section 5); the runner, the statistics and the leaderboard call these.

* SPL (Anderson et al. 2018): S * L_opt / max(L_path, L_opt) for one episode.
* BARN score as the BARN Challenge defines it (its ``run.py``; Xiao et al. 2022, "Autonomous ground navigation in
  highly constrained spaces: lessons learned from the BARN Challenge at ICRA 2022"): 1[success] * OT /
  clip(T, 4 OT, 8 OT), where OT = L_opt / v_max is the optimal time and T the episode time. DESIGN.md section 5
  wrote 2 OT as the lower bound; the issue on BARN asks for the challenge's definition, which is 4 OT. BARN's
  challenge takes L_opt from its own path and v_max = 2 m/s; the runner does that on ``barn-v0`` and uses the
  grid's shortest path and the robot's top speed elsewhere.
* The episode outcomes and the success rate over a set of episodes, which every table and score counts the same way.
"""

from __future__ import annotations

import math
from collections.abc import Iterable

from metrics.errors import MetricsError

__all__ = ["OUTCOMES", "barn_score", "check_outcomes", "spl", "success_rate"]

OUTCOMES = ("success", "collision", "timeout", "error")
"""Episode outcomes (DESIGN.md section 5)."""


def check_outcomes(outcomes: Iterable[object]) -> list[str]:
    """The outcomes as str, after checking each is one of :data:`OUTCOMES` (MetricsError naming the others)."""
    out = [str(o) for o in outcomes]
    bad = sorted({o for o in out if o not in OUTCOMES})
    if bad:
        raise MetricsError(f"unknown outcome(s) {bad}; outcomes are {list(OUTCOMES)}")
    return out


def success_rate(outcomes: Iterable[object]) -> float:
    """Share of ``success`` outcomes in [0, 1]; NaN for no episodes.

    Args:
        outcomes: (N,) episode outcomes (a sequence, a pandas Series, a numpy array), each one of :data:`OUTCOMES`.
    """
    out = check_outcomes(outcomes)
    return sum(o == "success" for o in out) / len(out) if out else math.nan


def spl(success: bool, optimal_length: float, path_length: float) -> float:
    """Success weighted by path length, in [0, 1]; NaN when the optimal length is unknown (inf or NaN)."""
    if not math.isfinite(optimal_length):
        return math.nan
    if optimal_length < 0 or path_length < 0:
        raise MetricsError(f"lengths must be >= 0 m, got optimal {optimal_length!r}, path {path_length!r}")
    if not success:
        return 0.0
    return optimal_length / max(path_length, optimal_length) if optimal_length > 0 else 1.0


def barn_score(success: bool, optimal_length: float, time_s: float, v_max: float) -> float:
    """BARN score in [0, 0.25]: 1[success] * OT / clip(T, 4 OT, 8 OT), OT = optimal_length / v_max.

    Args:
        success: Whether the episode reached the goal.
        optimal_length: Shortest-path length, m (NaN/inf when unknown: the score is NaN).
        time_s: Episode time, s.
        v_max: The robot's top speed, m/s (> 0).
    """
    if not v_max > 0:
        raise MetricsError(f"v_max {v_max!r} must be > 0 m/s")
    if not math.isfinite(optimal_length):
        return math.nan
    if not success:
        return 0.0
    ot = optimal_length / v_max
    if ot <= 0:
        return 0.0
    return ot / min(max(time_s, 4 * ot), 8 * ot)
