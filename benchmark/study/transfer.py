"""A transferability predictor beyond the paper, chosen on the training side and scored once on the held-out split.

Protocol (never tuned on the test split): every agent also runs procedural-v0's ``dev`` split (the same sizes as
the held-out one). On the dev split alone, each single predictor (SS_local under both rules, SS_global, l1, l2, the
constant share, the project's complexity measures, BARN's five) and every pair of the five best singles is scored
by leave-one-scene-out deviance explained (:func:`metrics.stats.compare_predictors`); the best set is refit on all
dev episodes (binomial GLM, z-scored predictors) and then, unchanged, predicts every (agent, test scene). The score
is the Spearman correlation of predicted with observed SR over those points, with a 95 % scene-bootstrap interval;
the goal the project set itself is 0.9.
"""

from __future__ import annotations

import itertools
import math

import pandas as pd

from benchmark.study.context import Study
from benchmark.study.heldout import HELDOUT_SPLIT, heldout_tables
from benchmark.study.paper12 import Finding, _fmt, cite
from metrics.complexity import BARN_COLUMNS, COMPLEXITY_MEASURES
from metrics.stats import compare_predictors, correlations, glm_fit

__all__ = ["DEV_SPLIT", "GOAL", "transfer"]

DEV_SPLIT = "dev"
GOAL = 0.9
"""Held-out per-(agent, scene) Spearman the issue asks a predictor to reach."""
_SIMILARITY = ("ss_local_skip", "ss_local_opencv", "ss_global", "l1", "l2", "constant_share")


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
    score = pd.DataFrame([{
        "predictor": best["predictor"], "dev_cv_deviance_explained": best["cv_deviance_explained"],
        "test_spearman": c["spearman"], "test_spearman_low": c["spearman_low"],
        "test_spearman_high": c["spearman_high"], "n": c["n"], "n_scenes": c["n_groups"]}])  # fmt: skip
    study.write_table(score, "transfer_score")
    row = score.iloc[0]
    reached = math.isfinite(row["test_spearman"]) and row["test_spearman"] >= GOAL
    measured = (
        f"Chosen on the dev split ({int(dev['points']['scene'].nunique())} scenes, {len(dev_ep)} episodes) out of "
        f"{len(sets)} predictor sets: {best['predictor']} (dev leave-one-scene-out deviance explained "
        f"{_fmt(best['cv_deviance_explained'])}). On the held-out test split, {int(row['n'])} (agent, scene) points "
        f"in {int(row['n_scenes'])} scenes: Spearman of predicted with observed SR {_fmt(row['test_spearman'])} "
        f"[{_fmt(row['test_spearman_low'])}, {_fmt(row['test_spearman_high'])}], "
        f"{'at or above' if reached else 'below'} the goal of {GOAL}."
    )
    numbers = {key: cite(score, "transfer_score", {"predictor": best["predictor"]}, key)
               for key in ("test_spearman", "test_spearman_low", "test_spearman_high")}  # fmt: skip
    return Finding(
        "transfer",
        "beyond the paper: a predictor fitted on the training side only (procedural-v0 dev), scored once on the "
        f"held-out test split; the project's goal is a per-scene Spearman >= {GOAL}",
        measured, "goal met" if reached else "goal not met", {f"transfer.{k}": v for k, v in numbers.items()}, [],
        ["transfer_dev_selection", "transfer_test_points", "transfer_score"],
    )
