"""Statistics over result tables: pure functions (rliable-style) with documented formulas and seeded intervals."""

from __future__ import annotations

import math
import warnings
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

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
    "spread_trend",
    "success_rates",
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

    def predict(self, frame: pd.DataFrame) -> np.ndarray:
        """P(success) for each row of ``frame`` (which holds the predictor columns)."""
        x = _design(frame, self.terms[1:], self.standardise)
        return scipy.special.expit(x @ self.params)

    def table(self) -> pd.DataFrame:
        """Coefficients as a table: term, estimate, se, low, high."""
        return pd.DataFrame({"term": self.terms, "estimate": self.params, "se": self.bse, "low": self.low,
                             "high": self.high})  # fmt: skip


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


def _bootstrap(stat, x: np.ndarray, y: np.ndarray, n_boot: int, seed: int, level: float) -> tuple[float, float]:
    rng = np.random.default_rng(seed)
    n = len(x)
    values = np.empty(n_boot)
    for i in range(n_boot):
        idx = rng.integers(0, n, n)
        values[i] = stat(x[idx], y[idx])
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
) -> dict[str, float]:
    """Pearson, Spearman and Kendall (tau-b) correlations of y with x; the rank ones with bootstrap intervals.

    The bootstrap resamples (x, y) pairs ``n_boot`` times with ``numpy.random.default_rng(seed)`` and reports the
    percentile interval at ``level``; resamples where a coefficient is undefined (a constant resample) are dropped.

    Args:
        x: (n,) predictor values, e.g. SS_local per (policy, scene).
        y: (n,) responses, e.g. success rates.
        n_boot: Bootstrap resamples.
        seed: Seed of the resampling generator.
        level: Interval coverage.

    Returns:
        ``pearson``, ``pearson_p``, ``spearman``, ``spearman_p``, ``spearman_low``, ``spearman_high``, ``kendall``,
        ``kendall_p``, ``kendall_low``, ``kendall_high``, ``n``.
    """
    xa, ya = np.asarray(x, dtype=np.float64), np.asarray(y, dtype=np.float64)
    if xa.shape != ya.shape or xa.ndim != 1:
        raise MetricsError(f"x and y must be 1-D of one length, got shapes {xa.shape} and {ya.shape}")
    keep = np.isfinite(xa) & np.isfinite(ya)
    xa, ya = xa[keep], ya[keep]
    out: dict[str, float] = {"n": float(len(xa))}
    if len(xa) < 3 or np.ptp(xa) == 0 or np.ptp(ya) == 0:
        for k in ("pearson", "spearman", "kendall"):
            out.update({k: math.nan, f"{k}_p": math.nan})
        out.update(spearman_low=math.nan, spearman_high=math.nan, kendall_low=math.nan, kendall_high=math.nan)
        return out
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        pr, sr_, kt = scipy.stats.pearsonr(xa, ya), scipy.stats.spearmanr(xa, ya), scipy.stats.kendalltau(xa, ya)

        def rho(a, b):
            return scipy.stats.spearmanr(a, b).statistic

        def tau(a, b):
            return scipy.stats.kendalltau(a, b).statistic

        s_lo, s_hi = _bootstrap(rho, xa, ya, n_boot, seed, level)
        k_lo, k_hi = _bootstrap(tau, xa, ya, n_boot, seed, level)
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
    defaults to (min x, max x). ``std`` is the sample standard deviation (ddof 1; NaN for a bin of one).

    Returns:
        One row per bin: ``bin``, ``low``, ``high``, ``centre``, ``n``, ``mean``, ``std`` (NaN mean for empty bins).
    """
    xa, ya = np.asarray(x, dtype=np.float64), np.asarray(y, dtype=np.float64)
    if bins < 1:
        raise MetricsError(f"bins must be >= 1, got {bins}")
    lo, hi = limits if limits is not None else (float(np.min(xa)), float(np.max(xa)))
    if not hi > lo:
        hi = lo + 1e-9
    edges = np.linspace(lo, hi, bins + 1)
    idx = np.clip(np.floor((xa - lo) / (hi - lo) * bins).astype(np.int64), 0, bins - 1)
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
    interval over points (:func:`correlations`).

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
        corr = correlations(pts["p"].to_numpy(), pts["y"].to_numpy(), n_boot=n_boot, seed=seed)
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


def difficulty_ranking(
    episodes: pd.DataFrame,
    fitted: pd.Series | None = None,
    tiers: Sequence[tuple[str, float]] = (("easy", 0.8), ("medium", 0.5), ("hard", 0.0)),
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
    ordered = sorted(tiers, key=lambda t: -t[1])

    def tier(v: float) -> str:
        for name, threshold in ordered:
            if v >= threshold:
                return name
        return ordered[-1][0]

    table["tier"] = [tier(v) for v in table["key"]]
    return table
