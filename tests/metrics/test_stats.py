"""Statistics against scipy / statsmodels on fixed data, and a GLM that recovers a known logistic relation."""

from __future__ import annotations

import math
import warnings

import numpy as np
import pandas as pd
import pytest
import scipy.stats
import statsmodels.api as sm
from statsmodels.stats.proportion import proportion_confint

from metrics.stats import (
    _rows_kendall,
    binned,
    compare_predictors,
    correlations,
    difficulty_ranking,
    glm_fit,
    quasi_glm_fit,
    spread_trend,
    success_rates,
    wilson_interval,
)

X = np.array([0.02, -0.01, -0.05, -0.07, -0.1, -0.12, -0.15, -0.2, -0.22, -0.26])
Y = np.array([0.95, 0.9, 0.92, 0.7, 0.75, 0.5, 0.65, 0.3, 0.45, 0.1])


@pytest.mark.parametrize(("k", "n"), [(0, 10), (3, 10), (10, 10), (57, 100), (1, 1)])
def test_wilson_interval_matches_statsmodels(k: int, n: int) -> None:
    np.testing.assert_allclose(wilson_interval(k, n), proportion_confint(k, n, alpha=0.05, method="wilson"),
                               atol=1e-12)  # fmt: skip


def test_success_rates_per_policy_and_scene_carry_wilson_intervals() -> None:
    ep = pd.DataFrame({"policy": ["a"] * 5 + ["b"] * 3, "scene": ["s"] * 8,
                       "outcome": ["success"] * 4 + ["collision"] + ["success", "timeout", "timeout"]})  # fmt: skip
    sr = success_rates(ep)
    assert sr[["policy", "n", "successes"]].values.tolist() == [["a", 5, 4], ["b", 3, 1]]
    assert sr["sr"].tolist() == pytest.approx([0.8, 1 / 3])
    assert (sr.loc[0, "sr_low"], sr.loc[0, "sr_high"]) == pytest.approx(wilson_interval(4, 5))


def test_correlations_match_scipy_and_bootstrap_is_seeded() -> None:
    c = correlations(X, Y, n_boot=300, seed=1)
    assert c["pearson"] == pytest.approx(scipy.stats.pearsonr(X, Y).statistic)
    assert c["spearman"] == pytest.approx(scipy.stats.spearmanr(X, Y).statistic)
    assert c["kendall"] == pytest.approx(scipy.stats.kendalltau(X, Y).statistic)
    assert c["kendall_p"] == pytest.approx(scipy.stats.kendalltau(X, Y).pvalue)
    assert c["spearman_low"] <= c["spearman"] <= c["spearman_high"]
    assert correlations(X, Y, n_boot=300, seed=1) == c
    assert correlations(X, Y, n_boot=300, seed=2)["spearman_low"] != c["spearman_low"]


def test_glm_recovers_a_known_logistic_relation_within_its_interval() -> None:
    rng = np.random.default_rng(7)
    b0, b1 = 1.5, 8.0
    x = rng.uniform(-0.3, 0.05, 4000)
    success = rng.random(4000) < 1 / (1 + np.exp(-(b0 + b1 * x)))
    fit = glm_fit(pd.DataFrame({"ss_local": x, "success": success.astype(int)}), ["ss_local"])
    assert fit.low[0] <= b0 <= fit.high[0] and fit.low[1] <= b1 <= fit.high[1]
    ref = sm.GLM(success.astype(float), sm.add_constant(x), family=sm.families.Binomial()).fit()
    np.testing.assert_allclose(fit.params, ref.params, rtol=1e-8)
    np.testing.assert_allclose(fit.bse, ref.bse, rtol=1e-8)
    assert fit.deviance == pytest.approx(ref.deviance)
    assert fit.null_deviance == pytest.approx(ref.null_deviance)
    assert 0 < fit.deviance_explained < 1


def test_binned_view_uses_equal_width_bins_with_mean_and_std() -> None:
    b = binned(X, Y, bins=4, limits=(-0.26, 0.02))
    np.testing.assert_allclose(b["low"], [-0.26, -0.19, -0.12, -0.05])
    first = Y[(X >= -0.26) & (X < -0.19)]
    assert b.loc[0, "n"] == len(first) == 3
    assert b.loc[0, "mean"] == pytest.approx(first.mean())
    assert b.loc[0, "std"] == pytest.approx(first.std(ddof=1))
    assert b["n"].sum() == len(X)  # the top edge belongs to the last bin
    assert len(binned(X, Y)) == 9


def test_spread_trend_detects_a_spread_that_grows_as_the_predictor_falls() -> None:
    rng = np.random.default_rng(0)
    x = rng.uniform(-0.3, 0.0, 400)
    y = 0.9 + x + rng.normal(0, 1, 400) * (0.02 - x)  # noise sd grows as x falls
    t = spread_trend(x, y)
    assert t["high"] < 0 and t["low"] <= t["slope"] <= t["high"]
    assert t["mean_slope"] == pytest.approx(1.0, abs=0.3)
    flat = spread_trend(x, 0.9 + x + rng.normal(0, 0.05, 400))
    assert abs(flat["slope"]) < abs(t["slope"]) / 5  # constant noise: no trend to speak of


def _episodes(seed: int = 0) -> pd.DataFrame:
    rng = np.random.default_rng(seed)
    rows = []
    for s in range(8):
        for policy in ("p", "q"):
            ss = -0.03 * s + rng.normal(0, 0.005)
            noise = rng.normal()
            for _ in range(30):
                ok = rng.random() < 1 / (1 + math.exp(-(2 + 15 * ss)))
                rows.append({"scene": f"s{s}", "policy": policy, "ss_local": ss, "noise": noise, "success": int(ok)})
    return pd.DataFrame(rows)


def test_predictor_comparison_prefers_the_true_predictor_under_leave_one_scene_out() -> None:
    ep = _episodes()
    table = compare_predictors(ep, {"ss_local": ["ss_local"], "noise": ["noise"], "both": ["ss_local", "noise"]},
                               n_boot=50)  # fmt: skip
    best = table.set_index("predictor")
    assert table.loc[0, "predictor"] in ("ss_local", "both")
    assert best.loc["ss_local", "cv_deviance_explained"] > best.loc["noise", "cv_deviance_explained"]
    assert best.loc["ss_local", "cv_spearman"] > 0.5
    assert best.loc["ss_local", "deviance_explained"] == pytest.approx(glm_fit(ep, ["ss_local"]).deviance_explained)
    assert (best["n_groups"] == 8).all()


def test_difficulty_ranking_orders_scenes_by_pooled_success_with_tiers() -> None:
    ep = pd.DataFrame({"scene": ["x"] * 10 + ["y"] * 10 + ["z"] * 10,
                       "outcome": ["success"] * 9 + ["collision"] + ["success"] * 2 + ["timeout"] * 8
                       + ["success"] * 6 + ["collision"] * 4})  # fmt: skip
    r = difficulty_ranking(ep)
    assert r["scene"].tolist() == ["x", "z", "y"]
    assert r["tier"].tolist() == ["easy", "medium", "hard"]
    assert r["rank"].tolist() == [1, 2, 3]
    assert (r.loc[0, "sr_low"], r.loc[0, "sr_high"]) == pytest.approx(wilson_interval(9, 10))
    fitted = difficulty_ranking(ep, fitted=pd.Series({"x": 0.1, "y": 0.9, "z": 0.6}))
    assert fitted["scene"].tolist() == ["y", "z", "x"]


def _study(rng: np.random.Generator, scenes: int = 12, episodes: int = 20, sigma: float = 1.0) -> pd.DataFrame:
    """One synthetic study: per-scene SR from a scene random effect only; the predictor is unrelated noise."""
    x = rng.normal(size=scenes)
    p = 1 / (1 + np.exp(-(1.0 + rng.normal(0, sigma, scenes))))
    k = rng.binomial(episodes, p)
    rows = [{"policy": "agent", "scene": f"s{s}", "x": x[s], "success": int(e < k[s])}
            for s in range(scenes) for e in range(episodes)]  # fmt: skip
    return pd.DataFrame(rows)


def test_scene_level_intervals_hold_their_level_under_a_null_predictor_where_episode_level_ones_fail() -> None:
    # 200 studies of 12 scenes x 20 episodes whose SR varies between scenes (logit random effect, sd 1) but not with
    # the predictor: a 95 % interval should exclude 0 in about 5 % of them.
    rng = np.random.default_rng(2026)
    quasi = episode = spearman = 0
    for _ in range(200):
        study = _study(rng)
        q = quasi_glm_fit(study, ["x"])
        quasi += not (q.low[1] <= 0 <= q.high[1])
        e = glm_fit(study, ["x"])
        episode += not (e.low[1] <= 0 <= e.high[1])
        pts = success_rates(study).merge(study.groupby("scene", as_index=False)["x"].first(), on="scene")
        c = correlations(pts["x"], pts["sr"], n_boot=500, groups=pts["scene"])
        spearman += not (c["spearman_low"] <= 0 <= c["spearman_high"])
    assert quasi / 200 <= 0.08
    assert spearman / 200 <= 0.08
    assert episode / 200 > 0.2  # the episode-level Wald interval, which counts episodes as independent, fails


def test_quasi_glm_equals_the_binomial_fit_on_unit_counts_scaled_by_pearsons_chi2() -> None:
    study = _study(np.random.default_rng(3), scenes=15, episodes=30, sigma=1.5)
    fit = quasi_glm_fit(study, ["x"])
    agg = study.groupby("scene").agg(k=("success", "sum"), n=("success", "size"), x=("x", "first"))
    k, n = agg["k"].to_numpy(), agg["n"].to_numpy()
    ref = sm.GLM(np.column_stack([k, n - k]), sm.add_constant(agg["x"].to_numpy()),
                 family=sm.families.Binomial()).fit()  # fmt: skip
    p = ref.predict()
    phi = np.sum((k - n * p) ** 2 / (n * p * (1 - p))) / (15 - 2)  # Pearson's X^2 over its degrees of freedom
    assert phi > 1  # overdispersed, so the floor at 1 does not apply
    assert fit.dispersion == pytest.approx(phi)
    np.testing.assert_allclose(fit.params, ref.params, rtol=1e-8)
    np.testing.assert_allclose(fit.bse, ref.bse * np.sqrt(phi), rtol=1e-8)
    t = scipy.stats.t.ppf(0.975, 15 - 2)
    np.testing.assert_allclose(fit.high - fit.params, t * ref.bse * np.sqrt(phi), rtol=1e-8)
    assert (fit.unit, fit.n_units, fit.n_groups) == (("scene",), 15, 15)
    # the episode-level estimates are the same; only their uncertainty differs
    np.testing.assert_allclose(glm_fit(study, ["x"]).params, fit.params, rtol=1e-6)


def test_quasi_glm_counts_per_point_units_for_a_per_policy_predictor() -> None:
    study = _study(np.random.default_rng(4))
    two = pd.concat([study, study.assign(policy="other", x=study["x"] * 2 + 1)], ignore_index=True)
    per_point = quasi_glm_fit(two, ["x"])
    assert (per_point.unit, per_point.n_units, per_point.n_groups, per_point.df) == (("policy", "scene"), 24, 12, 10)
    per_scene = quasi_glm_fit(two.assign(x=two.groupby("scene")["x"].transform("first")), ["x"])
    assert (per_scene.unit, per_scene.n_units) == (("scene",), 12)


def test_scene_bootstrap_keeps_a_scene_together() -> None:
    # one label per point is the pair bootstrap itself
    assert correlations(X, Y, n_boot=300, seed=5, groups=np.arange(len(X))) == {
        **correlations(X, Y, n_boot=300, seed=5), "n_groups": float(len(X))}  # fmt: skip
    # a scene seen three times (three identical points) is drawn as one: Spearman's rho is the same on the tripled
    # data, so the interval is the same as on one point per scene
    tripled = correlations(np.repeat(X, 3), np.repeat(Y, 3), n_boot=300, seed=5, groups=np.repeat(np.arange(10), 3))
    once = correlations(X, Y, n_boot=300, seed=5)
    assert (tripled["spearman_low"], tripled["spearman_high"]) == pytest.approx(
        (once["spearman_low"], once["spearman_high"]))  # fmt: skip
    assert tripled["n_groups"] == 10


@pytest.mark.parametrize("n", [40, 600])
def test_bootstrap_kendall_rows_equal_scipys_tau_b_on_both_paths(n: int) -> None:
    # Ties on both sides (integers), a constant row: scipy's tau-b row by row is the reference for either path.
    rng = np.random.default_rng(n)
    a = rng.integers(0, 6, size=(5, n)).astype(float)
    b = (a + rng.integers(0, 3, size=(5, n))).astype(float)
    b[2] = 1.0
    got = _rows_kendall(a, b)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        want = np.array([scipy.stats.kendalltau(x, y).statistic for x, y in zip(a, b, strict=True)])
    assert np.isnan(got[2]) and np.isnan(want[2])
    assert got[[0, 1, 3, 4]] == pytest.approx(want[[0, 1, 3, 4]], abs=1e-12)
