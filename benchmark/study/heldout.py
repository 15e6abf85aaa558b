"""Held-out transfer: every local-map agent on procedural-v0's ``test`` split, and which measure predicts where it
succeeds.

The paper tests on 12 hand-made scenes it also looked at while designing SS_local; procedural-v0's ``test`` split
(50 generated scenes, never used for training or for choosing anything) asks the same question where nothing was
tuned. Only the local-map agents run here (SS_local measures the local map's transferability, Sec. VI; the other
observations are compared on paper12-v0, :mod:`benchmark.study.observations`). Each runs the split's fixed
episodes with logging; per (agent, scene) the study measures SS_local
(against the agent's training scene, both degenerate rules), SS_global, l1, l2, the constant (empty) share of the
local maps, the project's complexity measures and BARN's five (:func:`benchmark.analysis.complexity_for_run`).

Verdict: SS_local "reproduces" as a transferability measure when SR rises with it (interval above 0) and no other
measure is clearly stronger, "partly" when one is (its |Spearman| interval wholly above SS_local's).

Two scores per predictor, both with 95 % scene-bootstrap intervals: the Spearman correlation of per-(agent, scene)
SR with the predictor, and the leave-one-scene-out score of a binomial GLM on it (:func:`metrics.stats.
compare_predictors`: held-out deviance explained and the Spearman of held-out predicted with observed SR).
"""

from __future__ import annotations

import math
from pathlib import Path

import pandas as pd

from benchmark.study.context import Study
from benchmark.study.paper12 import LOCAL_MAP, Finding, _count, _fmt, cite, trend
from benchmark.study.zoo import StudyError
from metrics.plots import plot_predictor_comparison
from metrics.report import build_tables
from metrics.stats import correlations
from scenegen.suites import load_suite

__all__ = ["HELDOUT_SPLIT", "HELDOUT_SUITE", "heldout", "suite_tables", "transfer_verdict",
           "write_transfer_tables"]

HELDOUT_SUITE = "procedural-v0"
HELDOUT_SPLIT = "test"


def heldout_tables(study: Study, split: str = HELDOUT_SPLIT) -> dict[str, pd.DataFrame]:
    """The report tables (:func:`metrics.report.build_tables`) of the zoo on a procedural-v0 split (its first
    ``heldout_scenes`` scenes, ``heldout_episodes`` each), plus ``episodes``: the episode rows; cached per study."""
    scenes = tuple(s.id for s in load_suite(HELDOUT_SUITE).split(split))
    if study.settings.heldout_scenes is not None:
        scenes = scenes[: study.settings.heldout_scenes]
    experiment = "heldout" if split == HELDOUT_SPLIT else f"split-{split}"
    return suite_tables(study, experiment, HELDOUT_SUITE, scenes, study.settings.heldout_episodes)


def suite_tables(study: Study, experiment: str, suite: str, scenes: tuple[str, ...], episodes: int, *,
                 suite_root: str | None = None, robot: str | None = None) -> dict[str, pd.DataFrame]:  # fmt: skip
    """The report tables of every local-map agent of the zoo on ``scenes`` of ``suite`` (first ``episodes`` each,
    run folders under ``OUT/runs/<experiment>``), SS_local against each agent's training scene, plus
    ``episodes``; cached."""
    key = ("suite_tables", experiment, suite, scenes, episodes, suite_root, robot)
    return study.memo(key, lambda: _tables(study, experiment, suite, scenes, episodes, suite_root, robot))


def _tables(study: Study, experiment: str, suite: str, scenes: tuple[str, ...], n_episodes: int,
            suite_root: str | None, robot: str | None) -> dict[str, pd.DataFrame]:  # fmt: skip
    episodes, similarity, run_dirs = [], [], []
    agents = [a for a in study.zoo if a.observation == LOCAL_MAP]
    if not agents:
        raise StudyError(f"the {experiment} experiment needs a local-map agent; the zoo holds only "
                         f"{', '.join(sorted({a.group for a in study.zoo}))}")  # fmt: skip
    for agent in agents:
        run_dir = study.run(agent, experiment, suite, scenes, n_episodes, suite_root=suite_root, robot=robot)
        episodes.append(study.episodes(agent, run_dir))
        similarity.append(study.similarity(agent, run_dir))
        run_dirs.append(run_dir)
    # A run folder may hold more than asked (a slice of a larger earlier run): only the asked scenes and episodes
    # enter the tables (a scene's similarity comes from the local maps of all its logged episodes there).
    wanted = set(scenes)
    sim = pd.concat(similarity, ignore_index=True)
    sim = sim[sim["scene"].isin(wanted)].assign(ss_local=lambda f: f["ss_local_skip"])
    # every agent ran the same scenes and fixed episodes, so one run's complexity (along those episodes) is all
    cx = study.complexity(run_dirs[0])
    cx = cx[cx["scene"].isin(wanted)]
    all_episodes = pd.concat(episodes, ignore_index=True)
    all_episodes = all_episodes[all_episodes["scene"].isin(wanted) & (all_episodes["episode"] < n_episodes)]
    all_episodes = all_episodes.reset_index(drop=True)
    tables = build_tables(all_episodes, sim, cx, seed=study.settings.seed, n_boot=study.settings.n_boot)
    tables["episodes"] = all_episodes
    # OpenCV's degenerate rule next to the default one: an empty local map is a perfect match under it
    points = tables["points"]
    extra = correlations(points["ss_local_opencv"], points["sr"], n_boot=study.settings.n_boot,
                         seed=study.settings.seed, groups=points["scene"])  # fmt: skip
    corr = pd.concat([tables["correlations"], pd.DataFrame([{"predictor": "ss_local_opencv", **extra}])],
                     ignore_index=True)  # fmt: skip
    tables["correlations"] = corr.sort_values("spearman", key=lambda s: -s.abs(), kind="stable",
                                              na_position="last").reset_index(drop=True)  # fmt: skip
    return tables


def transfer_verdict(ss: pd.Series, best: pd.Series, local_trend: str) -> str:
    """``reproduces`` when SR rises with SS_local (its interval above 0) and no measure is clearly stronger;
    ``partly`` when another measure's |Spearman| interval lies wholly above SS_local's interval; ``does not
    reproduce`` when SS_local's interval includes 0 or lies below it; ``not tested`` when it is undefined."""
    if not math.isfinite(ss["spearman"]):
        return "not tested"
    if local_trend != "holds":
        return "does not reproduce"
    low, high = abs(best["spearman_low"]), abs(best["spearman_high"])
    same_sign = best["spearman_low"] * best["spearman_high"] > 0
    stronger = best["predictor"] != "ss_local" and same_sign and min(low, high) > ss["spearman_high"]
    return "partly" if stronger else "reproduces"


def write_transfer_tables(study: Study, tables: dict[str, pd.DataFrame], prefix: str) -> Path:
    """Writes ``PREFIX_correlations``, ``PREFIX_comparison`` and ``PREFIX_points`` and the predictor figure
    (``PREFIX_comparison.png``, returned) of :func:`suite_tables`' tables."""
    keep = ["predictor", "spearman", "spearman_low", "spearman_high", "n", "n_groups"]
    study.write_table(tables["correlations"][keep], f"{prefix}_correlations")
    study.write_table(tables["comparison"], f"{prefix}_comparison")
    study.write_table(tables["points"], f"{prefix}_points")
    return plot_predictor_comparison(tables["comparison"], study.figure(f"{prefix}_comparison"))


def heldout(study: Study) -> Finding:
    """Every predictor's Spearman and leave-one-scene-out score on the held-out split."""
    tables = heldout_tables(study)
    corr, comparison, points = tables["correlations"], tables["comparison"], tables["points"]
    figure = write_transfer_tables(study, tables, "heldout")
    by = corr.set_index("predictor")
    ss = by.loc["ss_local"]
    best = corr.iloc[0]  # sorted by |Spearman|, undefined ones (a constant column) last
    best_cv = comparison.iloc[0] if not comparison.empty else pd.Series(
        {"predictor": "none", "cv_deviance_explained": float("nan"), "cv_spearman": float("nan"),
         "cv_spearman_low": float("nan"), "cv_spearman_high": float("nan")})  # fmt: skip
    local_trend = trend(ss["spearman_low"], ss["spearman_high"], +1)
    measured = (
        f"{int(ss['n'])} (agent, scene) points: {_count(points['policy'].nunique(), 'agent')} in {int(ss['n_groups'])} "
        f"procedural-v0 test scenes. Spearman of SR with SS_local (constant maps skipped) {_fmt(ss['spearman'])} "
        f"[{_fmt(ss['spearman_low'])}, {_fmt(ss['spearman_high'])}]: SR falling with SS_local {local_trend}. The "
        f"strongest single measure by |Spearman| is {best['predictor']}, {_fmt(best['spearman'])} "
        f"[{_fmt(best['spearman_low'])}, {_fmt(best['spearman_high'])}]. Leave-one-scene-out, the best predictor "
        f"set is {best_cv['predictor']} (held-out deviance explained {_fmt(best_cv['cv_deviance_explained'])}, "
        f"held-out Spearman {_fmt(best_cv['cv_spearman'])} [{_fmt(best_cv['cv_spearman_low'])}, "
        f"{_fmt(best_cv['cv_spearman_high'])}])."
    )
    numbers = {"heldout.ss_local.spearman": cite(corr, "heldout_correlations", {"predictor": "ss_local"}, "spearman"),
               "heldout.best.spearman": cite(corr, "heldout_correlations", {"predictor": best["predictor"]},
                                             "spearman")}  # fmt: skip
    if not comparison.empty:
        numbers["heldout.best_cv.cv_spearman"] = cite(comparison, "heldout_comparison",
                                                      {"predictor": best_cv["predictor"]}, "cv_spearman")  # fmt: skip
    return Finding(
        "heldout",
        "SS_local \"quantif[ies] the navigation transferability\" of a trained policy to a test scene (Sec. III); "
        "tested here on 50 generated scenes no part of the toolkit was tuned on",
        measured, transfer_verdict(ss, best, local_trend), numbers, [figure.name],
        ["heldout_correlations", "heldout_comparison", "heldout_points"],
    )
