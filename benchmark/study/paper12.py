"""The paper's experiments on its own 12 scenes (paper12-v0) with the local-map agents: SR against SS_local and
against the norms (the other observations: :mod:`benchmark.study.observations`).

Every experiment returns a :class:`Finding`: the paper's claim (quoted), what was measured, the numbers it rests on
(each also a cell of a table under ``OUT/tables``) and a verdict. Success rates come from the zoo's committed
episodes (100 fixed episodes per scene per agent); SS_local from the local maps of the first ``ss_episodes`` of
them, re-run with logging (the runner is deterministic, so they are the same episodes); SS_global, l1 and l2 are
properties of the scene pair and the same for every agent.

Verdicts follow one rule, written down so nobody can tune it after the fact: a trend "holds" when its 95 %
scene-bootstrap interval excludes 0 in the claimed direction, "is absent" when the interval includes 0, and
"is reversed" when it excludes 0 the other way; a claim reproduces when every trend it makes holds, partly when
some do, and does not when none does.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import pandas as pd

from benchmark.study.context import Study
from metrics.plots import plot_binned, plot_per_scene, plot_sr_vs_metrics, plot_sr_vs_ss_local
from metrics.stats import binned, correlations, spread_trend, success_rates

__all__ = ["Finding", "cite", "local_map_points", "norms", "paper12_points", "sslocal", "trend", "verdict"]

PAPER_BINS = (-0.26, 0.04)
"""The paper's 9 equal SS_local intervals "ranging from 0.04 to -0.26" (Sec. VI, Fig. "simulation" (c))."""
TRAIN_SUITE = "paper12-v0"
LOCAL_MAP = "local_map"


@dataclass
class Finding:
    """One experiment's outcome.

    Attributes:
        experiment: Its name.
        claim: The paper's words.
        measured: What was measured, in sentences with their n and intervals.
        verdict: ``reproduces``, ``partly``, ``does not reproduce`` or ``not tested``.
        numbers: ``{key: cite(...)}``: every number the text quotes, where it lies and how it is shown.
        figures: PNG paths (relative to the study folder).
        tables: Table names written under ``OUT/tables``.
    """

    experiment: str
    claim: str
    measured: str
    verdict: str
    numbers: dict[str, dict[str, Any]] = field(default_factory=dict)
    figures: list[str] = field(default_factory=list)
    tables: list[str] = field(default_factory=list)
    markdown: str = ""
    """An optional Markdown table shown under the measurement (Table II side by side with the paper's)."""


def trend(low: float, high: float, direction: int = 1) -> str:
    """``holds`` / ``is absent`` / ``is reversed`` for an interval [low, high] and the claimed sign ``direction``."""
    if not (math.isfinite(low) and math.isfinite(high)):
        return "is absent"
    if direction * low > 0 and direction * high > 0:
        return "holds"
    if direction * low < 0 and direction * high < 0:
        return "is reversed"
    return "is absent"


def verdict(trends: list[str]) -> str:
    """``reproduces`` when every trend holds, ``partly`` when some do, else ``does not reproduce``."""
    held = sum(t == "holds" for t in trends)
    return "reproduces" if held == len(trends) and trends else "partly" if held else "does not reproduce"


def _fmt(value: float) -> str:
    return "nan" if not math.isfinite(value) else f"{value:.3f}"


def cite(frame: pd.DataFrame, table: str, row: dict[str, Any], column: str, fmt: str = "{:.3f}",
         scale: float = 1.0) -> dict[str, Any]:  # fmt: skip
    """A number the findings quote and where it lies: the one row of ``frame`` whose columns equal ``row``, its
    ``column``, and how the text shows it (``fmt.format(scale * value)``)."""
    mask = np.ones(len(frame), dtype=bool)
    for k, v in row.items():
        mask &= (frame[k] == v).to_numpy()
    if mask.sum() != 1:
        raise ValueError(f"{table}: {mask.sum()} rows match {row}, expected one")
    value = float(frame.loc[mask, column].iloc[0])
    return {"table": table, "row": dict(row), "column": column, "value": value if math.isfinite(value) else None,
            "format": fmt, "scale": scale}  # fmt: skip


def _count(n: int, noun: str) -> str:
    return f"{n} {noun}" + ("" if n == 1 else "s")


def paper12_points(study: Study) -> pd.DataFrame:
    """One row per (agent, paper12-v0 scene): SR with its Wilson interval (committed episodes), mean navigation time
    of the successes, and the similarity columns of the agent's logged re-run (cached)."""
    return study.memo("paper12_points", lambda: _points(study))


def _points(study: Study) -> pd.DataFrame:
    rows = []
    for agent in study.zoo:
        episodes = agent.paper12_episodes()
        sr = success_rates(episodes)
        time = episodes[episodes["outcome"] == "success"].groupby("scene")["time_s"].mean().rename("mean_time_s")
        run_dir = study.run(agent, "paper12", TRAIN_SUITE, None, study.settings.ss_episodes)
        sim = study.similarity(agent, run_dir)
        keep = ["scene", "ss_local_skip", "ss_local_opencv", "constant_share", "ss_global", "l1", "l2", "n_maps"]
        part = sr.merge(sim[keep], on="scene").merge(time.reset_index(), on="scene", how="left")
        rows.append(part.assign(agent=agent.name, group=agent.group, kind=agent.kind,
                                observation=agent.observation))  # fmt: skip
    points = pd.concat(rows, ignore_index=True)
    study.write_table(points, "paper12_points")
    return points


def _corr_row(points: pd.DataFrame, x: str, study: Study, **extra: Any) -> dict[str, Any]:
    c = correlations(points[x], points["sr"], n_boot=study.settings.n_boot, seed=study.settings.seed,
                     groups=points["scene"])  # fmt: skip
    return {"predictor": x, **extra, "spearman": c["spearman"], "spearman_low": c["spearman_low"],
            "spearman_high": c["spearman_high"], "n": c["n"], "n_scenes": c["n_groups"]}  # fmt: skip


def local_map_points(study: Study) -> pd.DataFrame:
    """The rows of :func:`paper12_points` of the local-map agents: the data of Fig. "simulation" and Fig.
    "metrics" (the other observations have their own experiments, :mod:`benchmark.study.observations`)."""
    points = paper12_points(study)
    return points[points["observation"] == LOCAL_MAP].reset_index(drop=True)


def sslocal(study: Study) -> Finding:
    """Fig. "simulation": SR against SS_local over every local-map agent and scene, the 9 bins from 0.04 to -0.26,
    per scene."""
    points = local_map_points(study)
    corr_rows, spread_rows = [], []
    for rule in ("skip", "opencv"):
        x = f"ss_local_{rule}"
        corr_rows.append(_corr_row(points, x, study, rule=rule))
        spread_rows.append({"rule": rule, **spread_trend(points[x], points["sr"])})
    corr, spread = pd.DataFrame(corr_rows), pd.DataFrame(spread_rows)
    bins = binned(points["ss_local_skip"], points["sr"], bins=9, limits=PAPER_BINS)
    per_scene = (points.groupby("scene").agg(sr_mean=("sr", "mean"), sr_std=("sr", "std"),
                                             ss_local_mean=("ss_local_skip", "mean"),
                                             ss_local_std=("ss_local_skip", "std")).reset_index())  # fmt: skip
    for frame, name in ((corr, "sslocal_correlations"), (spread, "sslocal_spread"), (bins, "sslocal_bins"),
                        (per_scene, "sslocal_per_scene")):  # fmt: skip
        study.write_table(frame, name)
    plot_pts = points.assign(policy=points["agent"], ss_local=points["ss_local_skip"])
    figures = [plot_sr_vs_ss_local(plot_pts, "policy", study.figure("sslocal_by_agent")),
               plot_sr_vs_ss_local(plot_pts, "scene", study.figure("sslocal_by_scene")),
               plot_binned(bins, study.figure("sslocal_bins")),
               plot_per_scene(per_scene, study.figure("sslocal_per_scene"))]  # fmt: skip
    skip = corr.iloc[0]
    opencv = corr.iloc[1]
    spread_skip = spread.iloc[0]
    mean_trend = trend(skip["spearman_low"], skip["spearman_high"], +1)
    spread_word = trend(spread_skip["low"], spread_skip["high"], -1)
    occupied = bins[bins["n"] > 0]
    agents = _count(points["agent"].nunique(), "agent")
    rho = f"{_fmt(skip['spearman'])}, 95 % scene-bootstrap CI [{_fmt(skip['spearman_low'])}, " \
          f"{_fmt(skip['spearman_high'])}]"
    rho_cv = f"{_fmt(opencv['spearman'])} [{_fmt(opencv['spearman_low'])}, {_fmt(opencv['spearman_high'])}]"
    slope = f"{_fmt(spread_skip['slope'])} [{_fmt(spread_skip['low'])}, {_fmt(spread_skip['high'])}]"
    measured = (
        f"{int(skip['n'])} (agent, scene) points of {agents} in {int(skip['n_scenes'])} scenes. Spearman of SR "
        f"with SS_local (constant local maps skipped) {rho}: the falling mean {mean_trend}. With OpenCV's rule (an "
        f"empty map scores 1): {rho_cv}. Spread: the slope of |residual| on SS_local is {slope} (a negative slope "
        f"is a spread that grows as SS_local falls): the growing spread {spread_word}. {len(occupied)} of the "
        f"paper's 9 bins from 0.04 to -0.26 hold points; {int(bins['n'].sum())} of {int(skip['n'])} points fall "
        "inside that range."
    )
    numbers: dict[str, Any] = {}
    for key, rule, column in (("spearman", "skip", "spearman"), ("spearman_low", "skip", "spearman_low"),
                              ("spearman_high", "skip", "spearman_high"), ("opencv_spearman", "opencv", "spearman")):
        numbers[f"sslocal.{key}"] = cite(corr, "sslocal_correlations", {"rule": rule}, column)
    numbers["sslocal.n"] = cite(corr, "sslocal_correlations", {"rule": "skip"}, "n", "{:.0f}")
    numbers["sslocal.spread_slope"] = cite(spread, "sslocal_spread", {"rule": "skip"}, "slope")
    return Finding(
        "sslocal",
        "\"with a decreased local scene similarity score SS_local, the navigation success rate in general has a wider "
        "distribution or a larger variation along with a decreased mean value\" (Sec. VI, Fig. \"simulation\", 17 "
        "DQN agents)",
        measured, verdict([mean_trend, spread_word]), numbers, [f.name for f in figures],
        ["paper12_points", "sslocal_correlations", "sslocal_spread", "sslocal_bins", "sslocal_per_scene"],
    )


def norms(study: Study) -> Finding:
    """Fig. "metrics": SR against l1, l2, SS_global (and SS_local) on the same data as Fig. "simulation"."""
    points = local_map_points(study)
    table = pd.DataFrame([_corr_row(points, x, study) for x in ("l1", "l2", "ss_global", "ss_local_skip")])
    study.write_table(table, "norms_correlations")
    figure = plot_sr_vs_metrics(points.assign(policy=points["agent"]), study.figure("norms"))
    by = table.set_index("predictor")

    def interval(name: str) -> tuple[float, float]:
        return by.loc[name, "spearman_low"], by.loc[name, "spearman_high"]

    # "no clear correlation" with a norm holds when the norm's interval includes 0 (no trend either way)
    no_l1 = "holds" if trend(*interval("l1")) == "is absent" else "is absent"
    no_l2 = "holds" if trend(*interval("l2")) == "is absent" else "is absent"
    glob, local = trend(*interval("ss_global"), +1), trend(*interval("ss_local_skip"), +1)
    parts = [f"{name} {_fmt(by.loc[name, 'spearman'])} [{_fmt(by.loc[name, 'spearman_low'])}, "
             f"{_fmt(by.loc[name, 'spearman_high'])}]" for name in by.index]  # fmt: skip
    no_words = {"holds": "its interval includes 0, as the paper says", "is absent": "its interval excludes 0"}
    measured = (f"Spearman of SR with each measure over {int(by.loc['l1', 'n'])} (agent, scene) points in "
                f"{int(by.loc['l1', 'n_scenes'])} scenes, 95 % scene-bootstrap CIs: " + "; ".join(parts) +
                f". l1: {no_words[no_l1]}; l2: {no_words[no_l2]} (on 0/1 maps l2 = sqrt(l1), so the two rank "
                f"alike); SR falling with SS_global {glob}; with SS_local {local}.")  # fmt: skip
    numbers = {f"norms.{p}": cite(table, "norms_correlations", {"predictor": p}, "spearman") for p in by.index}
    return Finding(
        "norms",
        "\"There exists no clear correlation between the navigation success rate and the l1 and l2 norms ... as "
        "SS_global and SS_local decrease, the success rate decreases with a larger deviation\" (Sec. VIII-A, Fig. "
        "\"metrics\")",
        measured, verdict([no_l1, no_l2, glob, local]), numbers, [figure.name], ["norms_correlations"],
    )
