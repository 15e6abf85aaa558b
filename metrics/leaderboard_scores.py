"""Aggregate scores of the leaderboard, defined once: pure functions over per-episode outcomes.

Inputs are sequences of per-episode values (one entry per episode of a protocol), never tables, so that the
leaderboard, the report and the tests all call the same formulas:

* SR: share of episodes with outcome ``success``.
* SPL, BARN score: means of the per-episode values of :mod:`metrics.scores` (episodes whose value is NaN, i.e.
  an unknown optimal length, are left out of the mean).
* Collision rate: share of episodes with outcome ``collision``.
* Mean time: mean episode time in seconds over *successful* episodes (NaN when none succeeded), so that failing
  fast is never rewarded.
* SR per difficulty tier: SR over the episodes of each tier.
* Transferability score: the normalised area under the curve SR(scene) vs SS_global(reference, scene) over the
  protocol's scenes. Points are sorted by SS_global (scenes with equal SS_global are merged into one point with
  their mean SR), integrated with the trapezoid rule, and divided by the SS_global span (max - min), so the score
  is the span-average SR in [0, 1]; with one point or a zero span it is the mean SR of the points.
* SR interval: a 95 % percentile bootstrap over the protocol's *scenes* (each resample draws scenes with
  replacement and averages their SRs), so it carries the scene-to-scene variation that an interval over episodes
  would hide; episodes of one scene are not independent draws of the policy's skill.
* Ranking: the primary score is SR; ties (equal to 1e-12) are broken by SPL, then BARN score, then the lower
  collision rate, then the earlier submission. :func:`rank_key` returns the key that sorts best first.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence

import numpy as np

from metrics.errors import MetricsError
from metrics.scores import OUTCOMES, check_outcomes, success_rate

__all__ = [
    "OUTCOMES",
    "PRIMARY_SCORE",
    "TIE_BREAK",
    "aggregate",
    "collision_rate",
    "mean_time",
    "nanmean",
    "rank_key",
    "sr_interval",
    "sr_per_tier",
    "success_rate",
    "transferability_score",
]

PRIMARY_SCORE = "sr"
"""The score that ranks the leaderboard."""
TIE_BREAK = ("spl", "barn", "-collision_rate", "-submitted_at")
"""Tie-break order after the primary score; ``-`` means lower is better."""


def collision_rate(outcomes: Sequence[str]) -> float:
    """Share of ``collision`` outcomes in [0, 1]; NaN for no episodes."""
    out = check_outcomes(outcomes)
    return sum(o == "collision" for o in out) / len(out) if out else math.nan


def nanmean(values: Sequence[float]) -> float:
    """Mean of the finite values; NaN when there are none."""
    arr = np.asarray(list(values), dtype=np.float64)
    arr = arr[np.isfinite(arr)]
    return float(arr.mean()) if arr.size else math.nan


def mean_time(outcomes: Sequence[str], times_s: Sequence[float]) -> float:
    """Mean episode time, s, over successful episodes; NaN when none succeeded.

    Args:
        outcomes: (N,) episode outcomes.
        times_s: (N,) episode times in seconds of simulated time.
    """
    out = check_outcomes(outcomes)
    if len(out) != len(times_s):
        raise MetricsError(f"{len(out)} outcomes but {len(times_s)} times; pass one time per episode")
    return nanmean([t for o, t in zip(out, times_s, strict=True) if o == "success"])


def sr_per_tier(outcomes: Sequence[str], tiers: Sequence[str]) -> dict[str, float]:
    """SR of each difficulty tier, keyed by tier name in first-seen order.

    Args:
        outcomes: (N,) episode outcomes.
        tiers: (N,) the tier (``easy``, ``medium``, ``hard``, ...) of each episode's scene.
    """
    out = check_outcomes(outcomes)
    if len(out) != len(tiers):
        raise MetricsError(f"{len(out)} outcomes but {len(tiers)} tiers; pass one tier per episode")
    groups: dict[str, list[str]] = {}
    for o, t in zip(out, tiers, strict=True):
        groups.setdefault(str(t), []).append(o)
    return {t: success_rate(g) for t, g in groups.items()}


def transferability_score(ss: Sequence[float], sr: Sequence[float]) -> float:
    """Normalised area under SR vs SS_global (see the module docstring), in [0, 1].

    Args:
        ss: (S,) SS_global of each protocol scene against the reference training scene, in [0, 1].
        sr: (S,) success rate of each scene, in [0, 1].

    Returns:
        trapz(SR, SS) / (max SS - min SS) over points sorted by SS (equal SS merged by mean SR); the mean SR
        when there is a single distinct SS value; NaN for no scenes.

    Raises:
        MetricsError: lengths differ, or a value is not finite or outside [0, 1].
    """
    x = np.asarray(list(ss), dtype=np.float64)
    y = np.asarray(list(sr), dtype=np.float64)
    if x.shape != y.shape:
        raise MetricsError(f"ss has {x.size} values but sr has {y.size}; pass one of each per scene")
    if x.size == 0:
        return math.nan
    for name, arr in (("ss", x), ("sr", y)):
        if not np.all(np.isfinite(arr)) or arr.min() < 0 or arr.max() > 1:
            raise MetricsError(f"{name} values must be finite and in [0, 1], got {arr.tolist()}")
    xs, inverse = np.unique(x, return_inverse=True)
    ys = np.bincount(inverse, weights=y) / np.bincount(inverse)
    if xs.size == 1:
        return float(ys[0])
    area = float(np.sum((xs[1:] - xs[:-1]) * (ys[1:] + ys[:-1]) / 2.0))
    return area / float(xs[-1] - xs[0])


def aggregate(
    rows: Sequence[Mapping[str, object]],
    tiers: Mapping[str, str],
    ss_by_scene: Mapping[str, float],
) -> dict[str, object]:
    """Every leaderboard score of one evaluation.

    Args:
        rows: Per-episode rows with ``scene``, ``outcome``, ``spl``, ``barn_score`` and ``time_s``.
        tiers: Difficulty tier of each scene id.
        ss_by_scene: SS_global of each scene id against the reference training scene.

    Returns:
        ``sr``, ``spl``, ``barn``, ``collision_rate``, ``mean_time_s``, ``episodes``, ``sr_per_tier`` (dict),
        ``sr_per_scene`` (dict) and ``transferability``.
    """
    outcomes = [str(r["outcome"]) for r in rows]
    scenes = [str(r["scene"]) for r in rows]
    missing = sorted({s for s in scenes if s not in tiers or s not in ss_by_scene})
    if missing:
        raise MetricsError(f"scene(s) {missing} have no tier or SS_global; pass both for every scene")
    per_scene: dict[str, float] = {}
    for scene in dict.fromkeys(scenes):
        per_scene[scene] = success_rate([o for o, s in zip(outcomes, scenes, strict=True) if s == scene])
    order = list(per_scene)
    return {
        "sr": success_rate(outcomes),
        "spl": nanmean([float(r["spl"]) for r in rows]),  # type: ignore[arg-type]
        "barn": nanmean([float(r["barn_score"]) for r in rows]),  # type: ignore[arg-type]
        "collision_rate": collision_rate(outcomes),
        "mean_time_s": mean_time(outcomes, [float(r["time_s"]) for r in rows]),  # type: ignore[arg-type]
        "episodes": len(rows),
        "sr_per_tier": sr_per_tier(outcomes, [tiers[s] for s in scenes]),
        "sr_per_scene": per_scene,
        "transferability": transferability_score([ss_by_scene[s] for s in order], [per_scene[s] for s in order]),
    }


def sr_interval(scene_sr: Sequence[float], n_boot: int = 2000, seed: int = 0,
                level: float = 0.95) -> tuple[float, float]:  # fmt: skip
    """Scene-bootstrap interval of the protocol SR (see the module docstring).

    Args:
        scene_sr: (S,) SR of each protocol scene, in [0, 1] (NaN entries are left out). Every protocol scene runs
            the same number of episodes, so the protocol SR is their mean.
        n_boot: Bootstrap resamples.
        seed: Seed of the resampling (the same scenes give the same interval).
        level: Coverage.

    Returns:
        (low, high) percentiles of the resampled mean SR; (nan, nan) for no scene.
    """
    x = np.asarray([v for v in scene_sr if not math.isnan(v)], dtype=np.float64)
    if x.size == 0:
        return (math.nan, math.nan)
    rng = np.random.default_rng(seed)
    means = x[rng.integers(0, x.size, size=(n_boot, x.size))].mean(axis=1)
    tail = (1.0 - level) / 2.0 * 100.0
    low, high = np.percentile(means, [tail, 100.0 - tail])
    return (float(low), float(high))


def rank_key(scores: Mapping[str, float], submitted_at: float) -> tuple[float, ...]:
    """Sort key putting the best entry first: (-SR, -SPL, -BARN, collision rate, submitted_at); NaN counts as worst.

    Args:
        scores: ``sr``, ``spl``, ``barn`` and ``collision_rate`` of an evaluation.
        submitted_at: Submission time (any monotone clock, e.g. Unix seconds).
    """

    def val(name: str, worst: float) -> float:
        v = float(scores.get(name, math.nan))
        return worst if math.isnan(v) else round(v, 12)

    return (-val("sr", 0.0), -val("spl", 0.0), -val("barn", 0.0), val("collision_rate", 1.0), float(submitted_at))
