"""A transferability predictor beyond the paper, chosen on the training side and scored once on the held-out split.

Protocol (never tuned on the test split): every agent also runs procedural-v0's ``dev`` split (the same sizes as
the held-out one). On the dev split alone, each single predictor (SS_local under both rules, SS_global, l1, l2, the
constant share, the project's complexity measures, BARN's five) and every pair of the five best singles is scored
by leave-one-scene-out deviance explained (:func:`metrics.stats.compare_predictors`); the best set is refit on all
dev episodes (binomial GLM, z-scored predictors) and then, unchanged, predicts every (agent, test scene).

Two scores, each with a 95 % scene-bootstrap interval. The goal the issue set is a *per-scene* Spearman >= 0.9:
per test scene, the mean predicted SR of its agents against their mean observed SR (every agent runs the same
episodes, so that is the scene's pooled SR). The stricter per-(agent, scene) Spearman is reported beside it: no
scene-level predictor can explain how agents differ within a scene, nor the binomial noise of a few episodes per
agent, so it sits below the per-scene score. (The first published findings gave only the per-point score, 0.700,
against the goal; the goal was always per scene.)

How high a per-scene Spearman the measurement allows: the per-scene SR is itself a noisy count, so even the true
SR would not reach 1. :func:`split_half_ceiling` estimates it from the test episodes (split-half reliability,
Spearman-Brown), and the findings quote it beside the score.
"""

from __future__ import annotations

import itertools
import math

import numpy as np
import pandas as pd
import scipy.stats

from benchmark.study.context import Study
from benchmark.study.heldout import HELDOUT_SPLIT, heldout_tables
from benchmark.study.paper12 import Finding, _fmt, cite
from metrics.complexity import BARN_COLUMNS, COMPLEXITY_MEASURES
from metrics.stats import compare_predictors, correlations, glm_fit

__all__ = ["DEV_SPLIT", "GOAL", "split_half_ceiling", "transfer"]

DEV_SPLIT = "dev"
GOAL = 0.9
"""Held-out per-scene Spearman the issue asks a predictor to reach."""
_SIMILARITY = ("ss_local_skip", "ss_local_opencv", "ss_global", "l1", "l2", "constant_share")


def split_half_ceiling(episodes: pd.DataFrame, n_splits: int = 200, seed: int = 0) -> dict[str, float]:
    """The highest per-scene Spearman with observed SR that a perfect predictor could be expected to reach.

    Each split halves the episode indices at random (the same halves for every agent and scene); the Spearman of
    the scenes' SR in one half against the other is the split-half reliability r, averaged over ``n_splits``
    seeded splits. Spearman-Brown gives the reliability of the full count, R = 2 r / (1 + r), and a predictor equal
    to the true SR correlates with the measured one by about sqrt(R) (classical test theory; ranks instead of
    values make it approximate).

    Args:
        episodes: Episode rows with ``scene``, ``episode`` (the fixed episode index) and ``outcome``.
        n_splits: Random halvings to average over.
        seed: Seed of ``numpy.random.default_rng``.

    Returns:
        ``split_half`` (mean r), ``reliability`` (R) and ``ceiling`` (sqrt(R), NaN when R <= 0).
    """
    frame = episodes.assign(success=(episodes["outcome"] == "success").astype(float))
    ids = np.sort(frame["episode"].unique())
    if len(ids) < 2 or frame["scene"].nunique() < 3:
        return {"split_half": math.nan, "reliability": math.nan, "ceiling": math.nan}
    rng = np.random.default_rng(seed)
    rs = []
    for _ in range(n_splits):
        half = set(rng.permutation(ids)[: len(ids) // 2].tolist())
        first = frame["episode"].isin(half)
        a = frame[first].groupby("scene")["success"].mean()
        b = frame[~first].groupby("scene")["success"].mean().reindex(a.index)
        with np.errstate(all="ignore"):
            r = scipy.stats.spearmanr(a, b).statistic
        if math.isfinite(r):
            rs.append(float(r))
    r = float(np.mean(rs)) if rs else math.nan
    reliability = 2 * r / (1 + r) if math.isfinite(r) and r > -1 else math.nan
    ceiling = math.sqrt(reliability) if math.isfinite(reliability) and reliability > 0 else math.nan
    return {"split_half": r, "reliability": reliability, "ceiling": ceiling}


def _candidates(points: pd.DataFrame) -> list[str]:
    """Predictor columns present on the points with some variation (a constant one makes the GLM singular)."""
    cols = [*_SIMILARITY, *COMPLEXITY_MEASURES, *BARN_COLUMNS]
    return [c for c in cols if c in points and points[c].notna().any() and points[c].nunique(dropna=True) > 1]


def _episode_frame(tables: dict[str, pd.DataFrame], predictors: list[str]) -> pd.DataFrame:
    """Episode rows with their (policy, scene) point's predictor values."""
    cols = ["policy", "scene", *predictors]
    return tables["episodes"][["policy", "scene", "outcome"]].merge(tables["points"][cols], on=["policy", "scene"])


def transfer(study: Study) -> Finding:
    """Choose a predictor set on the dev split, score it once on the test split."""
    dev, test = heldout_tables(study, DEV_SPLIT), heldout_tables(study, HELDOUT_SPLIT)
    singles = [c for c in _candidates(dev["points"]) if c in _candidates(test["points"])]
    dev_ep = _episode_frame(dev, singles)
    n_boot, seed = study.settings.n_boot, study.settings.seed
    single_scores = compare_predictors(dev_ep, {c: [c] for c in singles}, n_boot=n_boot, seed=seed)
    top = list(single_scores["predictor"][:5])
    sets = {c: [c] for c in singles} | {f"{a}+{b}": [a, b] for a, b in itertools.combinations(top, 2)}
    chosen_scores = compare_predictors(dev_ep, sets, n_boot=n_boot, seed=seed)
    study.write_table(chosen_scores, "transfer_dev_selection")
    best = chosen_scores.iloc[0]
    terms = sets[best["predictor"]]
    fit = glm_fit(dev_ep.dropna(subset=terms), terms, standardise=True)
    points = test["points"].dropna(subset=terms).copy()
    points["predicted_sr"] = fit.predict(points)
    study.write_table(points[["policy", "scene", "sr", "predicted_sr", *terms]], "transfer_test_points")
    c = correlations(points["predicted_sr"], points["sr"], n_boot=n_boot, seed=seed, groups=points["scene"])
    # Per scene: the agents' mean prediction against their mean SR (the same episodes each: the pooled SR).
    scenes = points.groupby("scene", sort=True)[["predicted_sr", "sr"]].mean()
    sc = correlations(scenes["predicted_sr"], scenes["sr"], n_boot=n_boot, seed=seed)
    study.write_table(scenes.reset_index(), "transfer_test_scenes")
    ceiling = split_half_ceiling(test["episodes"][test["episodes"]["scene"].isin(scenes.index)], seed=seed)
    score = pd.DataFrame([{
        "predictor": best["predictor"], "dev_cv_deviance_explained": best["cv_deviance_explained"],
        "test_scene_spearman": sc["spearman"], "test_scene_spearman_low": sc["spearman_low"],
        "test_scene_spearman_high": sc["spearman_high"],
        "test_spearman": c["spearman"], "test_spearman_low": c["spearman_low"],
        "test_spearman_high": c["spearman_high"], "n": c["n"], "n_scenes": c["n_groups"],
        "split_half": ceiling["split_half"], "reliability": ceiling["reliability"],
        "ceiling": ceiling["ceiling"]}])  # fmt: skip
    study.write_table(score, "transfer_score")
    row = score.iloc[0]
    reached = math.isfinite(row["test_scene_spearman"]) and row["test_scene_spearman"] >= GOAL
    if not math.isfinite(row["ceiling"]):
        room = "the halves do not agree at all (or are too few to compare), so the count is too noisy to say"
    elif row["ceiling"] < GOAL:
        room = "the goal lies above that ceiling: more episodes or agents per scene must come first"
    else:
        room = "the goal lies within it"
    measured = (
        f"Chosen on the dev split ({int(dev['points']['scene'].nunique())} scenes, {len(dev_ep)} episodes) out of "
        f"{len(sets)} predictor sets: {best['predictor']} (dev leave-one-scene-out deviance explained "
        f"{_fmt(best['cv_deviance_explained'])}). On the held-out test split, {int(row['n_scenes'])} scenes: "
        f"per-scene Spearman of the agents' mean predicted with their mean observed SR "
        f"{_fmt(row['test_scene_spearman'])} [{_fmt(row['test_scene_spearman_low'])}, "
        f"{_fmt(row['test_scene_spearman_high'])}], {'at or above' if reached else 'below'} the goal of {GOAL}; "
        f"over the {int(row['n'])} (agent, scene) points {_fmt(row['test_spearman'])} "
        f"[{_fmt(row['test_spearman_low'])}, {_fmt(row['test_spearman_high'])}] (agents' differences within a "
        f"scene and a few episodes per agent are noise no scene-level predictor can explain). How far the count "
        f"itself allows: the test scenes' SR in random halves of the episodes agree by Spearman "
        f"{_fmt(row['split_half'])}, so the full count's reliability is {_fmt(row['reliability'])} "
        f"(Spearman-Brown) and even the true SR would reach about {_fmt(row['ceiling'])} against it; {room}."
    )
    numbers = {key: cite(score, "transfer_score", {"predictor": best["predictor"]}, key)
               for key in ("test_scene_spearman", "test_scene_spearman_low", "test_scene_spearman_high",
                           "test_spearman", "test_spearman_low", "test_spearman_high", "split_half",
                           "reliability", "ceiling")}  # fmt: skip
    return Finding(
        "transfer",
        "beyond the paper: a predictor fitted on the training side only (procedural-v0 dev), scored once on the "
        f"held-out test split; the project's goal is a per-scene Spearman >= {GOAL}",
        measured, "goal met" if reached else "goal not met", {f"transfer.{k}": v for k, v in numbers.items()}, [],
        ["transfer_dev_selection", "transfer_test_points", "transfer_test_scenes", "transfer_score"],
    )
