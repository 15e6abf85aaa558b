"""Statistics over result tables: pure functions (rliable-style) with documented formulas and seeded intervals.

Why one module of ~570 lines: the intervals (Wilson, bootstrap over scenes, quasi-binomial GLM), correlations and
rankings here are short pure functions that the report quotes by name; they share the scene-level resampling and
are read together when checking a reported figure.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import pandas as pd
import scipy.special
import scipy.stats
import statsmodels.api as sm

from metrics.errors import MetricsError

__all__ = [
    "GlmFit",
    "binned",
    "compare_predictors",
    "correlations",
    "difficulty_ranking",
    "glm_fit",
    "quasi_glm_fit",
    "spread_trend",
    "success_rates",
    "tier_of",
    "wilson_interval",
]


def wilson_interval(successes: int, trials: int, z: float = 1.959963984540054) -> tuple[float, float]:
    """Wilson score interval for a binomial proportion (default 95%).

    centre = (p + z^2 / 2n) / (1 + z^2 / n), half-width = z sqrt(p (1 - p) / n + z^2 / 4n^2) / (1 + z^2 / n).

    Returns:
        (low, high) in [0, 1]; (0, 1) when there are no trials.
    """
    if trials < 0 or not 0 <= successes <= max(trials, 0):
        raise MetricsError(f"need 0 <= successes <= trials, got {successes} of {trials}")
    if trials == 0:
        return (0.0, 1.0)
    p = successes / trials
    denom = 1 + z * z / trials
    centre = (p + z * z / (2 * trials)) / denom
    half = z * math.sqrt(p * (1 - p) / trials + z * z / (4 * trials * trials)) / denom
    return (max(0.0, centre - half), min(1.0, centre + half))


# ----------------------------------------------------------------------------------------------------------------
# Success rates, fits and correlations over declared tables.
#
# Tables: an *episode table* has one row per episode with ``outcome`` (or a 0/1 ``success``) and the grouping
# columns (``policy``, ``scene``); a *point table* has one row per (policy, scene) with ``sr`` and the predictors.
# Every interval that resamples uses ``numpy.random.default_rng(seed)``: same seed, same numbers.

Z95 = 1.959963984540054
PROB_CLIP = 1e-4
"""Predicted success probabilities are clipped to [PROB_CLIP, 1 - PROB_CLIP] in out-of-sample deviances, so one
held-out scene that a fit calls certain cannot make the deviance infinite."""


def _success(frame: pd.DataFrame) -> np.ndarray:
    if "success" in frame:
        s = frame["success"].to_numpy()
    elif "outcome" in frame:
        s = (frame["outcome"] == "success").to_numpy()
    else:
        raise MetricsError(f"episode table needs an 'outcome' or 'success' column, has {list(frame.columns)}")
    return np.asarray(s, dtype=np.float64)


def _columns(frame: pd.DataFrame, columns: Sequence[str], what: str) -> None:
    missing = [c for c in columns if c not in frame]
    if missing:
        raise MetricsError(f"{what} lacks columns {missing}; it has {list(frame.columns)}")


def success_rates(episodes: pd.DataFrame, by: Sequence[str] = ("policy", "scene"), z: float = Z95) -> pd.DataFrame:
    """Success rate per group with Wilson intervals (:func:`wilson_interval`).

    Args:
        episodes: Episode table (``outcome`` == "success" or 0/1 ``success``), with the ``by`` columns.
        by: Grouping columns.
        z: Normal quantile of the interval (default 95 %).

    Returns:
        One row per group: the ``by`` columns, ``n``, ``successes``, ``sr`` = successes / n, ``sr_low``, ``sr_high``.
    """
    _columns(episodes, by, "episode table")
    frame = episodes[list(by)].copy()
    frame["success"] = _success(episodes)
    g = frame.groupby(list(by), sort=True)["success"].agg(["size", "sum"]).reset_index()
    g = g.rename(columns={"size": "n", "sum": "successes"})
    g["successes"] = g["successes"].astype(np.int64)
    g["sr"] = g["successes"] / g["n"]
    bounds = [wilson_interval(int(s), int(n), z) for s, n in zip(g["successes"], g["n"], strict=True)]
    g["sr_low"] = [b[0] for b in bounds]
    g["sr_high"] = [b[1] for b in bounds]
    return g


@dataclass(frozen=True)
class GlmFit:
    """A binomial GLM with logit link, ``logit P(success) = b0 + sum_j b_j x_j``, fit by IRLS (statsmodels).

    Attributes:
        terms: Names of the coefficients, ``("const", *predictors)``.
        params: (p,) coefficients b.
        bse: (p,) standard errors.
        low: (p,) lower ends of the Wald intervals ``b - z se``.
        high: (p,) upper ends ``b + z se``.
        deviance: Residual deviance ``-2 log L`` (0/1 outcomes: the saturated model's likelihood is 1).
        null_deviance: Deviance of the intercept-only model.
        deviance_explained: ``1 - deviance / null_deviance`` (NaN when the null deviance is 0).
        n: Number of episodes.
        standardise: (mean, std) per predictor when predictors were z-scored before fitting, else None.
        dispersion: The dispersion phi the standard errors are scaled by (1: binomial, :func:`glm_fit`).
        df: Degrees of freedom of the t quantile of the intervals (inf: the normal quantile, :func:`glm_fit`).
        unit: Columns of the units the fit counted as observations (``()``: episodes).
        n_units: Number of units (episodes for :func:`glm_fit`).
        n_groups: Number of independent groups (scenes) behind the units (0 when not known).
        cov: (p, p) covariance of ``params`` as the intervals use it (scaled by ``dispersion``), or None.
        quantile: The quantile q of the intervals ``params +- q bse``.
    """

    terms: tuple[str, ...]
    params: np.ndarray
    bse: np.ndarray
    low: np.ndarray
    high: np.ndarray
    deviance: float
    null_deviance: float
    deviance_explained: float
    n: int
    standardise: tuple[tuple[float, float], ...] | None = None
    dispersion: float = 1.0
    df: float = math.inf
    unit: tuple[str, ...] = ()
    n_units: int = 0
    n_groups: int = 0
    cov: np.ndarray | None = None
    quantile: float = Z95

    def predict(self, frame: pd.DataFrame) -> np.ndarray:
        """P(success) for each row of ``frame`` (which holds the predictor columns)."""
        x = _design(frame, self.terms[1:], self.standardise)
        return scipy.special.expit(x @ self.params)

    def predict_interval(self, frame: pd.DataFrame) -> tuple[np.ndarray, np.ndarray]:
        """(low, high) of P(success) per row: ``expit(x b +- q sqrt(x V x'))`` with V = ``cov`` (NaN without it)."""
        x = _design(frame, self.terms[1:], self.standardise)
        if self.cov is None:
            nan = np.full(len(x), np.nan)
            return nan, nan
        eta = x @ self.params
        se = np.sqrt(np.einsum("ij,jk,ik->i", x, self.cov, x))
        return scipy.special.expit(eta - self.quantile * se), scipy.special.expit(eta + self.quantile * se)

    def table(self) -> pd.DataFrame:
        """Coefficients as a table: term, estimate, se, low, high, includes_zero, dispersion, df, unit, n_units,
        n_groups."""
        return pd.DataFrame({"term": self.terms, "estimate": self.params, "se": self.bse, "low": self.low,
                             "high": self.high, "includes_zero": (self.low <= 0) & (self.high >= 0),
                             "dispersion": self.dispersion, "df": self.df, "unit": "+".join(self.unit) or "episode",
                             "n_units": self.n_units or self.n, "n_groups": self.n_groups})  # fmt: skip


def _design(frame: pd.DataFrame, predictors: Sequence[str], standardise=None) -> np.ndarray:
    _columns(frame, predictors, "table")
    x = frame[list(predictors)].to_numpy(dtype=np.float64)
    if standardise is not None:
        x = (x - np.array([m for m, _ in standardise])) / np.array([s for _, s in standardise])
    return np.column_stack([np.ones(len(frame)), x])


def _binomial_deviance(y: np.ndarray, p: np.ndarray) -> float:
    p = np.clip(p, PROB_CLIP, 1 - PROB_CLIP)
    return float(-2 * np.sum(y * np.log(p) + (1 - y) * np.log(1 - p)))


def glm_fit(episodes: pd.DataFrame, predictors: Sequence[str], z: float = Z95, standardise: bool = False) -> GlmFit:
    """Binomial GLM (logit link) of episode outcomes on predictors.

    Args:
        episodes: Episode table with ``outcome``/``success`` and the predictor columns (one row per episode; a
            (policy, scene) predictor is repeated on each of its episodes).
        predictors: Predictor columns (none: intercept only).
        z: Normal quantile of the Wald intervals (default 95 %).
        standardise: z-score the predictors first (coefficients then are per standard deviation).

    Returns:
        The fit; a perfectly separated sample gives the (large) estimates IRLS stops at (statsmodels' warnings
        about separation and rank deficiency are silenced: small benchmark tables hit them routinely).
    """
    y = _success(episodes)
    if len(y) == 0:
        raise MetricsError("episode table is empty; fit needs at least one episode")
    scale = None
    if standardise and predictors:
        x = episodes[list(predictors)].to_numpy(dtype=np.float64)
        sd = x.std(axis=0)
        scale = tuple((float(m), float(s) if s > 0 else 1.0) for m, s in zip(x.mean(axis=0), sd, strict=True))
    x = _design(episodes, predictors, scale)
    if not np.isfinite(x).all():
        raise MetricsError(f"predictors {list(predictors)} hold NaN or inf; drop those rows first")
    with warnings.catch_warnings():  # separation and rank deficiency are expected on small tables
        warnings.simplefilter("ignore")
        res = sm.GLM(y, x, family=sm.families.Binomial()).fit()
        params, bse, dev = np.asarray(res.params), np.asarray(res.bse), float(res.deviance)
    null = _binomial_deviance(y, np.full_like(y, y.mean()))
    return GlmFit(("const", *predictors), params, bse, params - z * bse, params + z * bse, dev, null,
                  1 - dev / null if null > 0 else math.nan, len(y), scale)  # fmt: skip


# ----------------------------------------------------------------------------------------------------------------
# Uncertainty at the level where a predictor lives. A per-scene predictor (SS_local of a (policy, scene), a
# complexity measure of a scene) is one value for all episodes of its unit, and scenes differ in more ways than the
# predictor captures: episodes of one scene are not independent observations of it. The episode-level GLM above
# then reports intervals that are far too narrow (the shipped agent's overdispersion is 4.8 at 20 episodes per scene
# and 22.8 at 100). The functions below fit on units, estimate the dispersion and resample scenes.


def _units(episodes: pd.DataFrame, predictors: Sequence[str], group: str, points_by: Sequence[str]) -> list[str]:
    """The unit a predictor set lives on: ``group`` when every predictor is constant within each group (a per-scene
    measure), else ``points_by`` (a per-(policy, scene) measure)."""
    if all(episodes.groupby(group)[c].nunique(dropna=False).max() <= 1 for c in predictors):
        return [group]
    return list(dict.fromkeys([*points_by, group]))


def quasi_glm_fit(
    episodes: pd.DataFrame,
    predictors: Sequence[str],
    group: str = "scene",
    points_by: Sequence[str] = ("policy", "scene"),
    level: float = 0.95,
    standardise: bool = False,
) -> GlmFit:
    """Quasi-binomial GLM (logit link) of success counts per unit, with the dispersion estimated.

    The episodes are summed into units (successes of trials): per ``group`` (scene) when every predictor is constant
    within a group, else per ``points_by`` point. The binomial GLM on the units has the episode-level GLM's
    estimates; its covariance is scaled by the dispersion ``phi = max(1, X^2 / (n_units - p))`` (Pearson's X^2 of
    the unit fit; never below 1, so the interval is never narrower than the binomial one), and the intervals use
    Student's t with ``n_groups - p`` degrees of freedom, because groups (scenes) are the independent units of the
    study: ``b +- t_{n_groups - p} sqrt(phi) se_binomial``. In simulated studies with a null per-scene predictor and
    scene-level random effects this holds the nominal level (tests/metrics/test_stats.py), where the episode-level
    Wald interval excludes 0 far too often.

    Args:
        episodes: Episode table with ``outcome``/``success``, ``group``, ``points_by`` and predictor columns.
        predictors: Predictor columns (none: intercept only).
        group: Column of the independent units (scenes).
        points_by: Columns of one point of a per-point predictor.
        level: Interval coverage.
        standardise: z-score the predictors (over episodes, as :func:`glm_fit`) first.

    Returns:
        The fit, with ``dispersion``, ``df`` (degrees of freedom of the t quantile), ``unit`` (the unit columns),
        ``n_units`` and ``n_groups`` set; ``deviance`` and ``null_deviance`` are the episode-level ones, comparable
        with :func:`glm_fit`'s. NaN intervals when there are no more groups than coefficients.
    """
    _columns(episodes, [group, *points_by, *predictors], "episode table")
    y = _success(episodes)
    if len(y) == 0:
        raise MetricsError("episode table is empty; fit needs at least one episode")
    if not np.isfinite(episodes[list(predictors)].to_numpy(dtype=np.float64)).all():
        raise MetricsError(f"predictors {list(predictors)} hold NaN or inf; drop those rows first")
    scale = None
    if standardise and predictors:
        x = episodes[list(predictors)].to_numpy(dtype=np.float64)
        sd = x.std(axis=0)
        scale = tuple((float(m), float(s) if s > 0 else 1.0) for m, s in zip(x.mean(axis=0), sd, strict=True))
    unit = _units(episodes, predictors, group, points_by)
    frame = episodes[[*unit, *predictors]].assign(_y=y)
    agg = frame.groupby(unit, sort=True).agg(
        successes=("_y", "sum"), trials=("_y", "size"), **{c: (c, "first") for c in predictors}
    ).reset_index()  # fmt: skip
    x = _design(agg, predictors, scale)
    counts = np.column_stack([agg["successes"], agg["trials"] - agg["successes"]]).astype(np.float64)
    with warnings.catch_warnings():  # separation and rank deficiency are expected on small tables
        warnings.simplefilter("ignore")
        res = sm.GLM(counts, x, family=sm.families.Binomial()).fit()
    params, p = np.asarray(res.params), x.shape[1]
    n_units, n_groups = len(agg), int(agg[group].nunique())
    df_units = n_units - p
    dispersion = max(1.0, float(res.pearson_chi2) / df_units) if df_units > 0 else math.nan
    bse = np.asarray(res.bse) * math.sqrt(dispersion)
    df = n_groups - p
    t = float(scipy.stats.t.ppf(0.5 + level / 2, df)) if df > 0 else math.nan
    prob = scipy.special.expit(_design(episodes, predictors, scale) @ params)
    dev = _binomial_deviance(y, prob)
    null = _binomial_deviance(y, np.full_like(y, y.mean()))
    return GlmFit(("const", *predictors), params, bse, params - t * bse, params + t * bse, dev, null,
                  1 - dev / null if null > 0 else math.nan, len(y), scale, dispersion, float(df), tuple(unit),
                  n_units, n_groups, np.asarray(res.cov_params()) * dispersion, t)  # fmt: skip


def _resamples(n: int, groups: np.ndarray | None, n_boot: int, seed: int) -> list[np.ndarray]:
    """Index arrays of ``n_boot`` bootstrap resamples of n points: of points, or of whole ``groups`` (every point of a
    drawn group, as often as it is drawn). Resamples of equal size come stacked as one (n_boot, m) array."""
    rng = np.random.default_rng(seed)
    if groups is None:
        return [rng.integers(0, n, (n_boot, n))]
    _, inverse = np.unique(np.asarray(groups), return_inverse=True)
    members = [np.flatnonzero(inverse == g) for g in range(inverse.max() + 1)]
    draws = rng.integers(0, len(members), (n_boot, len(members)))
    if len({len(m) for m in members}) == 1:
        return [np.stack(members)[draws].reshape(n_boot, -1)]
    return [np.concatenate([members[g] for g in row])[None, :] for row in draws]


def _rows_pearson(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    a = a - a.mean(axis=1, keepdims=True)
    b = b - b.mean(axis=1, keepdims=True)
    den = np.sqrt((a * a).sum(axis=1) * (b * b).sum(axis=1))
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(den > 0, (a * b).sum(axis=1) / np.where(den > 0, den, 1), np.nan)


def _rows_spearman(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Spearman's rho of each row pair (average ranks for ties, as scipy.stats.spearmanr)."""
    return _rows_pearson(scipy.stats.rankdata(a, axis=1), scipy.stats.rankdata(b, axis=1))


_KENDALL_PAIRS_MAX = 256
"""Rows longer than this go through scipy's O(n log n) tau-b one by one: the vectorised pair comparison below holds
n^2 signs per row (1,500 points: 2.2 M a row, ~1 GB for 64 rows), which made a bootstrap of 2,000 rows take hours."""


def _rows_kendall(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Kendall's tau-b of each row pair (as scipy.stats.kendalltau): (C - D) / sqrt((n0 - n1)(n0 - n2))."""
    if a.shape[1] > _KENDALL_PAIRS_MAX:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # a constant resample: nan, as below
            return np.array([scipy.stats.kendalltau(ra, rb).statistic for ra, rb in zip(a, b, strict=True)])
    out = np.empty(len(a))
    iu = np.triu_indices(a.shape[1], 1)
    n0 = len(iu[0])
    for i in range(0, len(a), 64):  # 64 rows of n^2 pairs at a time bound the memory
        sa = np.sign(a[i : i + 64, :, None] - a[i : i + 64, None, :])[:, iu[0], iu[1]]
        sb = np.sign(b[i : i + 64, :, None] - b[i : i + 64, None, :])[:, iu[0], iu[1]]
        den = np.sqrt((n0 - (sa == 0).sum(axis=1)) * (n0 - (sb == 0).sum(axis=1)).astype(np.float64))
        with np.errstate(invalid="ignore", divide="ignore"):
            out[i : i + 64] = np.where(den > 0, (sa * sb).sum(axis=1) / np.where(den > 0, den, 1), np.nan)
    return out


def _bootstrap(stat, x: np.ndarray, y: np.ndarray, n_boot: int, seed: int, level: float,
               groups: np.ndarray | None = None) -> tuple[float, float]:  # fmt: skip
    values = np.concatenate([stat(x[idx], y[idx]) for idx in _resamples(len(x), groups, n_boot, seed)])
    values = values[np.isfinite(values)]
    if len(values) == 0:
        return (math.nan, math.nan)
    a = (1 - level) / 2
    return (float(np.quantile(values, a)), float(np.quantile(values, 1 - a)))


def correlations(
    x: Sequence[float] | np.ndarray,
    y: Sequence[float] | np.ndarray,
    n_boot: int = 2000,
    seed: int = 0,
    level: float = 0.95,
    groups: Sequence[Any] | np.ndarray | None = None,
) -> dict[str, float]:
    """Pearson, Spearman and Kendall (tau-b) correlations of y with x; the rank ones with bootstrap intervals.

    The bootstrap resamples ``n_boot`` times with ``numpy.random.default_rng(seed)`` and reports the percentile
    interval at ``level``; resamples where a coefficient is undefined (a constant resample) are dropped. It resamples
    whole ``groups`` when given (scenes: the points of one scene share everything the scene does that the predictor
    does not capture, so they are not independent), else (x, y) pairs.

    Args:
        x: (n,) predictor values, e.g. SS_local per (policy, scene).
        y: (n,) responses, e.g. success rates.
        n_boot: Bootstrap resamples.
        seed: Seed of the resampling generator.
        level: Interval coverage.
        groups: (n,) group label of each point (e.g. its scene); None: points are independent.

    Returns:
        ``pearson``, ``pearson_p``, ``spearman``, ``spearman_p``, ``spearman_low``, ``spearman_high``, ``kendall``,
        ``kendall_p``, ``kendall_low``, ``kendall_high``, ``n``, ``n_groups``.
    """
    xa, ya = np.asarray(x, dtype=np.float64), np.asarray(y, dtype=np.float64)
    if xa.shape != ya.shape or xa.ndim != 1:
        raise MetricsError(f"x and y must be 1-D of one length, got shapes {xa.shape} and {ya.shape}")
    keep = np.isfinite(xa) & np.isfinite(ya)
    xa, ya = xa[keep], ya[keep]
    ga = None if groups is None else np.asarray(groups)[keep]
    if ga is not None and len(ga) != len(xa):
        raise MetricsError(f"groups must have one label per point, got {len(np.asarray(groups))} for {len(keep)}")
    out: dict[str, float] = {"n": float(len(xa)), "n_groups": float(len(xa) if ga is None else len(set(ga)))}
    if len(xa) < 3 or np.ptp(xa) == 0 or np.ptp(ya) == 0:
        for k in ("pearson", "spearman", "kendall"):
            out.update({k: math.nan, f"{k}_p": math.nan})
        out.update(spearman_low=math.nan, spearman_high=math.nan, kendall_low=math.nan, kendall_high=math.nan)
        return out
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        pr, sr_, kt = scipy.stats.pearsonr(xa, ya), scipy.stats.spearmanr(xa, ya), scipy.stats.kendalltau(xa, ya)

        s_lo, s_hi = _bootstrap(_rows_spearman, xa, ya, n_boot, seed, level, ga)
        k_lo, k_hi = _bootstrap(_rows_kendall, xa, ya, n_boot, seed, level, ga)
    out.update(pearson=float(pr.statistic), pearson_p=float(pr.pvalue), spearman=float(sr_.statistic),
               spearman_p=float(sr_.pvalue), spearman_low=s_lo, spearman_high=s_hi, kendall=float(kt.statistic),
               kendall_p=float(kt.pvalue), kendall_low=k_lo, kendall_high=k_hi)  # fmt: skip
    return out


def binned(
    x: Sequence[float] | np.ndarray,
    y: Sequence[float] | np.ndarray,
    bins: int = 9,
    limits: tuple[float, float] | None = None,
) -> pd.DataFrame:
    """The paper's binned view: y grouped into ``bins`` equal-width intervals of x, mean and std per bin.

    Bin ``i`` is ``[lo + i w, lo + (i + 1) w)`` with ``w = (hi - lo) / bins``, the last bin closed; ``limits``
    defaults to (min x, max x) over finite x; a NaN x has no bin. ``std`` is the sample standard deviation (ddof 1;
    NaN for a bin of one).

    Returns:
        One row per bin: ``bin``, ``low``, ``high``, ``centre``, ``n``, ``mean``, ``std`` (NaN mean for empty bins).
    """
    xa, ya = np.asarray(x, dtype=np.float64), np.asarray(y, dtype=np.float64)
    if bins < 1:
        raise MetricsError(f"bins must be >= 1, got {bins}")
    finite = xa[np.isfinite(xa)]  # a NaN x (e.g. SS_local of a group whose local maps were all empty) has no bin
    if limits is not None:
        lo, hi = limits
    else:
        lo, hi = (float(finite.min()), float(finite.max())) if finite.size else (0.0, 0.0)
    if not hi > lo:
        hi = lo + 1e-9
    edges = np.linspace(lo, hi, bins + 1)
    idx = np.clip(np.floor(np.nan_to_num((xa - lo) / (hi - lo) * bins, nan=-1.0)).astype(np.int64), 0, bins - 1)
    inside = (xa >= lo) & (xa <= hi)
    rows = []
    for i in range(bins):
        v = ya[inside & (idx == i)]
        rows.append({"bin": i, "low": edges[i], "high": edges[i + 1], "centre": (edges[i] + edges[i + 1]) / 2,
                     "n": len(v), "mean": float(v.mean()) if len(v) else math.nan,
                     "std": float(v.std(ddof=1)) if len(v) > 1 else math.nan})  # fmt: skip
    return pd.DataFrame(rows)


def spread_trend(
    x: Sequence[float] | np.ndarray, y: Sequence[float] | np.ndarray, level: float = 0.95
) -> dict[str, float]:
    """Does the spread of y grow as x falls? Slope of |residual| on x.

    Fit ``y = a + b x`` by least squares, take ``e = |y - a - b x|`` and fit ``e = c + s x``; ``s < 0`` means the
    spread grows as x falls (the paper's observation for SS_local). The interval is the OLS t interval of ``s``.

    Returns:
        ``slope`` (s), ``low``, ``high``, ``p`` (two-sided, s = 0), ``mean_slope`` (b), ``n``.
    """
    xa, ya = np.asarray(x, dtype=np.float64), np.asarray(y, dtype=np.float64)
    keep = np.isfinite(xa) & np.isfinite(ya)
    xa, ya = xa[keep], ya[keep]
    if len(xa) < 4 or np.ptp(xa) == 0:
        return {"slope": math.nan, "low": math.nan, "high": math.nan, "p": math.nan, "mean_slope": math.nan,
                "n": float(len(xa))}  # fmt: skip
    design = sm.add_constant(xa, has_constant="add")
    mean_fit = sm.OLS(ya, design).fit()
    spread = sm.OLS(np.abs(mean_fit.resid), design).fit()
    lo, hi = spread.conf_int(alpha=1 - level)[1]
    return {"slope": float(spread.params[1]), "low": float(lo), "high": float(hi), "p": float(spread.pvalues[1]),
            "mean_slope": float(mean_fit.params[1]), "n": float(len(xa))}  # fmt: skip


def compare_predictors(
    episodes: pd.DataFrame,
    predictor_sets: Mapping[str, Sequence[str]],
    group: str = "scene",
    points_by: Sequence[str] = ("policy", "scene"),
    n_boot: int = 1000,
    seed: int = 0,
) -> pd.DataFrame:
    """Predictors of success ranked by deviance explained and rank correlation, in sample and leave-one-out.

    For each predictor set: a binomial GLM (:func:`glm_fit`, z-scored predictors) on all episodes gives the
    in-sample ``deviance_explained``. Leave-one-``group``-out cross-validation then fits on all groups but one and
    predicts the held-out episodes; ``cv_deviance_explained = 1 - sum D_model / sum D_null`` with both deviances
    taken on the held-out episodes (the null model is the training folds' pooled SR; probabilities clipped by
    :data:`PROB_CLIP`), so it is negative when a predictor generalises worse than the pooled rate. ``cv_spearman`` is
    the Spearman correlation between held-out predicted and observed SR per ``points_by`` point, with a bootstrap
    interval that resamples whole ``group`` values (scenes) when ``group`` is one of ``points_by``
    (:func:`correlations`).

    Args:
        episodes: Episode table with ``outcome``/``success``, the ``group`` and ``points_by`` columns and every
            predictor column.
        predictor_sets: ``{name: [columns]}``, e.g. ``{"ss_local": ["ss_local"], "ss_local+tortuosity": [...]}``.
        group: Column whose values are left out one at a time.
        points_by: Columns that define one SR point.
        n_boot: Bootstrap resamples of the rank interval.
        seed: Bootstrap seed.

    Returns:
        One row per set, best ``cv_deviance_explained`` first: ``predictor``, ``terms``, ``k`` (number of
        predictors), ``deviance_explained``, ``cv_deviance_explained``, ``cv_spearman``, ``cv_spearman_low``,
        ``cv_spearman_high``, ``n_episodes``, ``n_groups``.
    """
    _columns(episodes, [group, *points_by], "episode table")
    levels = sorted(set(episodes[group]))
    rows = []
    for name, cols in predictor_sets.items():
        cols = list(cols)
        data = episodes.dropna(subset=cols) if cols else episodes
        y = _success(data)
        g = data[group].to_numpy()
        full = glm_fit(data, cols, standardise=True)
        pred = np.full(len(data), np.nan)
        null = np.full(len(data), np.nan)
        for level in levels:
            test = g == level
            if not test.any() or test.all():
                continue
            train = data[~test]
            fit = glm_fit(train, cols, standardise=True)
            pred[test] = fit.predict(data[test])
            null[test] = _success(train).mean()
        ok = np.isfinite(pred)
        d_model = _binomial_deviance(y[ok], pred[ok])
        d_null = _binomial_deviance(y[ok], null[ok])
        pts = data.loc[ok, list(points_by)].assign(y=y[ok], p=pred[ok]).groupby(list(points_by))[["y", "p"]].mean()
        corr = correlations(pts["p"].to_numpy(), pts["y"].to_numpy(), n_boot=n_boot, seed=seed,
                            groups=pts.index.get_level_values(group) if group in points_by else None)
        rows.append({"predictor": name, "terms": " + ".join(cols), "k": len(cols),
                     "deviance_explained": full.deviance_explained,
                     "cv_deviance_explained": 1 - d_model / d_null if d_null > 0 else math.nan,
                     "cv_spearman": corr["spearman"], "cv_spearman_low": corr["spearman_low"],
                     "cv_spearman_high": corr["spearman_high"], "n_episodes": len(data),
                     "n_groups": len(set(g))})  # fmt: skip
    out = pd.DataFrame(rows)
    if out.empty:
        return out
    return out.sort_values("cv_deviance_explained", ascending=False, kind="stable").reset_index(drop=True)


DEFAULT_TIERS = (("easy", 0.8), ("medium", 0.5), ("hard", 0.0))
"""Difficulty tiers by success rate: easy >= 0.8, medium >= 0.5, else hard."""


def tier_of(value: float, tiers: Sequence[tuple[str, float]] = DEFAULT_TIERS) -> str:
    """The first ``(name, threshold)`` of ``tiers``, highest threshold first, whose threshold ``value`` reaches; the
    lowest tier when it reaches none."""
    ordered = sorted(tiers, key=lambda t: -t[1])
    return next((name for name, threshold in ordered if value >= threshold), ordered[-1][0])


def difficulty_ranking(
    episodes: pd.DataFrame,
    fitted: pd.Series | None = None,
    tiers: Sequence[tuple[str, float]] = DEFAULT_TIERS,
    by: str = "scene",
) -> pd.DataFrame:
    """Scenes from easiest to hardest by pooled (or fitted) success rate, with Wilson intervals and tiers.

    The pooled SR of a scene is its successes over its episodes across all policies; ``fitted`` (a Series indexed by
    scene, e.g. a GLM's mean predicted SR) replaces it as the ranking key when given. A scene's tier is the first
    ``(name, threshold)`` whose threshold the key reaches (defaults: easy >= 0.8, medium >= 0.5, else hard).

    Returns:
        One row per scene, rank 1 = easiest: ``rank``, the ``by`` column, ``n``, ``successes``, ``sr``, ``sr_low``,
        ``sr_high``, ``key`` (the ranking value) and ``tier``.
    """
    table = success_rates(episodes, by=(by,))
    table["key"] = table["sr"] if fitted is None else table[by].map(fitted).astype(np.float64)
    table = table.sort_values(["key", "sr_low", by], ascending=[False, False, True], kind="stable")
    table = table.reset_index(drop=True)
    table.insert(0, "rank", np.arange(1, len(table) + 1))
    table["tier"] = [tier_of(v, tiers) for v in table["key"]]
    return table
