"""The paper's experiments on observations other than the local map, on its 12 scenes (paper12-v0):

- ``observations`` (Sec. VII-A, Fig. "comp"): SR and navigation time per observation and algorithm against
  SS_global in 8 scenes, and whether the local map beats the others where SS_global is low;
- ``generalization`` (Sec. VIII-B, Fig. "gener"): SR against SS_local for the Dense, Minpool and IPAPRec agents.

Both read :func:`benchmark.study.paper12.paper12_points` (committed episodes for SR, a logged re-run for SS_local)
and follow the verdict rule of :mod:`benchmark.study.paper12`.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pandas as pd
import scipy.stats

from benchmark.study.context import Study
from benchmark.study.paper12 import Finding, _count, _fmt, cite, paper12_points, trend, verdict
from benchmark.study.zoo import StudyError
from metrics.plots import plot_observations, plot_sr_vs_ss_local
from metrics.stats import correlations, spread_trend

__all__ = [
    "MIN_AGENTS", "OBSERVATION_GROUPS", "generalization", "observation_gap", "observation_scenes", "observations",
]  # fmt: skip

REFERENCE = "local_map"
OBSERVATION_GROUPS = (REFERENCE, "dense", "minpool", "ipaprec", "sparse")
"""The paper's observations (Sec. VII-A, Fig. "network3"), the local map first."""
COMPARED = ("dense", "minpool", "ipaprec")
"""The observations of Fig. "gener" ("3 independent agents ... for each observation including Dense, Minpool and
IPAPRec")."""


def observation_scenes(points: pd.DataFrame, k: int = 8) -> list[str]:
    """The ``k`` scenes of Fig. "comp": the paper picked 8 whose SS_global "differ considerably"; here, the scenes
    sorted by SS_global and ``k`` of them at evenly spaced ranks (both extremes included), a rule fixed in advance."""
    per_scene = points.groupby("scene")["ss_global"].first().sort_values(kind="stable")
    idx = np.unique(np.round(np.linspace(0, len(per_scene) - 1, min(k, len(per_scene)))).astype(int))
    return sorted(per_scene.index[idx])


MIN_AGENTS = 2
"""Agents per observation a gap's interval needs: the agents (training seeds) are the replicates it rests on."""


def observation_gap(reference: pd.DataFrame, other: pd.DataFrame, level: float = 0.95) -> dict[str, float]:
    """Mean SR of the ``reference`` agents minus that of the ``other`` agents over the same scenes, with Welch's t
    interval over the agents' mean SRs on those scenes.

    The scenes are held fixed (the paper's own scenes) and the agents, independent training seeds, are the
    replicates, as in the paper's "5 agents per observation": each agent is summarised by its mean SR over the
    scenes and the two groups' means are compared with Welch's unequal-variance t interval. A scene bootstrap over
    the 4 scenes of a half with 1-2 agents per group would be far too narrow (in simulations with no true gap its
    95 % interval excluded 0 in 25-40 % of draws), so fewer than :data:`MIN_AGENTS` agents in a group give no
    interval (``low``/``high`` NaN) rather than a misleading one.

    Args:
        reference: SR table, one row per agent, one column per scene (values in [0, 1], no gaps).
        other: Same columns, the compared observation's agents.
        level: Central interval level.

    Returns:
        ``gap`` (reference minus other, SR units), ``low``, ``high``, ``df`` (Welch-Satterthwaite), ``n_scenes``,
        ``n_reference``, ``n_other``.

    Raises:
        ValueError: the two tables hold different scenes, no agents, or gaps.
    """
    if list(reference.columns) != list(other.columns):
        raise ValueError(f"the two groups hold different scenes: {list(reference.columns)} vs {list(other.columns)}")
    ref, oth = reference.to_numpy(float), other.to_numpy(float)
    if ref.size == 0 or oth.size == 0 or np.isnan(ref).any() or np.isnan(oth).any():
        raise ValueError("each group needs at least one agent with an SR in every scene")
    a, b = ref.mean(axis=1), oth.mean(axis=1)
    gap = float(a.mean() - b.mean())
    low = high = df = math.nan
    if len(a) >= MIN_AGENTS and len(b) >= MIN_AGENTS:
        va, vb = a.var(ddof=1) / len(a), b.var(ddof=1) / len(b)
        se = math.sqrt(va + vb)
        if se == 0.0:  # every agent of both groups alike: the gap is exact
            low = high = gap
            df = math.inf
        else:
            df = (va + vb) ** 2 / (va**2 / (len(a) - 1) + vb**2 / (len(b) - 1))
            half = float(scipy.stats.t.ppf(0.5 + level / 2.0, df)) * se
            low, high = gap - half, gap + half
    return {"gap": gap, "low": low, "high": high, "df": df, "n_scenes": ref.shape[1], "n_reference": len(a),
            "n_other": len(b)}  # fmt: skip


def _sr_table(points: pd.DataFrame, kind: str, observation: str, scenes: list[str]) -> pd.DataFrame:
    part = points[(points["kind"] == kind) & (points["observation"] == observation) & points["scene"].isin(scenes)]
    table = part.pivot(index="agent", columns="scene", values="sr").reindex(columns=scenes)
    missing = table.columns[table.isna().any()].tolist()
    if missing:
        raise StudyError(f"{kind}/{observation} agents {', '.join(table.index[table.isna().any(axis=1)])} have no "
                         f"SR in scene(s) {', '.join(missing)} of paper12-v0; evaluate them on all 12 scenes "
                         "(`scenebench run --suite paper12-v0 --policy KIND:AGENT_DIR`)")  # fmt: skip
    return table


def observations(study: Study) -> Finding:
    """Fig. "comp": SR and navigation time per observation and algorithm against SS_global in 8 scenes; the local
    map's SR gap over every other observation of the same algorithm in the lower-SS_global half of them."""
    points = paper12_points(study)
    scenes = observation_scenes(points)
    part = points[points["scene"].isin(scenes)]
    table = (part.groupby(["kind", "observation", "scene"])
             .agg(ss_global=("ss_global", "first"), sr_mean=("sr", "mean"), sr_std=("sr", "std"),
                  time_mean=("mean_time_s", "mean"), agents=("agent", "nunique")).reset_index())  # fmt: skip
    study.write_table(table, "observations")
    rows = []
    for (kind, obs), g in table.groupby(["kind", "observation"]):
        c = correlations(g["ss_global"], g["sr_mean"], n_boot=study.settings.n_boot, seed=study.settings.seed)
        rows.append({"kind": kind, "observation": obs, "agents": int(g["agents"].max()), "spearman": c["spearman"],
                     "spearman_low": c["spearman_low"], "spearman_high": c["spearman_high"],
                     "sr_mean": float(g["sr_mean"].mean())})  # fmt: skip
    trends = pd.DataFrame(rows)
    study.write_table(trends, "observations_trend")
    # "much higher navigation success rates in test scenes with lower SS_global": the lower half of the scenes by
    # SS_global (ties at the boundary go by scene name: the stable sort of the name-sorted groupby)
    by_ss = part.groupby("scene")["ss_global"].first().sort_values(kind="stable")
    halves = {"low": sorted(by_ss.index[: len(by_ss) // 2]), "high": sorted(by_ss.index[len(by_ss) // 2:]),
              "all": scenes}  # fmt: skip
    gap_rows = []
    for kind in sorted(set(part["kind"])):
        kind_observations = set(part.loc[part["kind"] == kind, "observation"])
        if REFERENCE not in kind_observations:
            continue
        for obs in [o for o in OBSERVATION_GROUPS[1:] if o in kind_observations]:
            for half, half_scenes in halves.items():
                gap = observation_gap(_sr_table(part, kind, REFERENCE, half_scenes),
                                      _sr_table(part, kind, obs, half_scenes))  # fmt: skip
                gap_rows.append({"kind": kind, "observation": obs, "scenes": half, **gap})
    gaps = pd.DataFrame(gap_rows, columns=["kind", "observation", "scenes", "gap", "low", "high", "df", "n_scenes",
                                           "n_reference", "n_other"])  # fmt: skip
    study.write_table(gaps, "observations_gap")
    figure = plot_observations(table, study.figure("observations"))
    missing = [o for o in OBSERVATION_GROUPS if o not in set(points["observation"])]
    words = [f"{r.kind}/{r.observation} ({_count(r.agents, 'agent')}): mean SR {_fmt(r.sr_mean)}, Spearman of "
             f"per-scene SR with SS_global {_fmt(r.spearman)} [{_fmt(r.spearman_low)}, {_fmt(r.spearman_high)}]"
             for r in trends.itertuples()]  # fmt: skip
    trends_words, gap_words, untested = [], [], []
    for r in gaps[gaps["scenes"] == "low"].itertuples():
        every = gaps[(gaps["kind"] == r.kind) & (gaps["observation"] == r.observation)].set_index("scenes")
        tested = min(r.n_reference, r.n_other) >= MIN_AGENTS
        word = trend(r.low, r.high, +1) if tested else "is not tested"
        if tested:
            trends_words.append(word)
        else:
            untested.append(f"{r.kind}/{r.observation}")
        interval = f" [{_fmt(r.low)}, {_fmt(r.high)}]" if tested else ""
        gap_words.append(
            f"{r.kind}/local_map ({_count(r.n_reference, 'agent')}) minus {r.kind}/{r.observation} "
            f"({_count(r.n_other, 'agent')}): {_fmt(r.gap)}{interval} in the {r.n_scenes} lower-SS_global scenes "
            f"({', '.join(halves['low'])}), {_fmt(every.loc['high', 'gap'])} in the higher ones, "
            f"{_fmt(every.loc['all', 'gap'])} over all {len(scenes)}: the local map's advantage {word}")  # fmt: skip
    parts = [f"Scenes {', '.join(scenes)} ({len(scenes)} spread over SS_global). " + "; ".join(words) + "."]
    if gap_words:
        parts.append("SR gaps, local map minus the other observation of the same algorithm (mean over the agents' "
                     "mean SRs on the scenes; 95 % Welch t interval over agents, the scenes held fixed; an interval "
                     f"needs {MIN_AGENTS} agents a group): " + "; ".join(gap_words) + ".")  # fmt: skip
    if untested:
        parts.append(f"Too few agents for a verdict on {', '.join(untested)}.")
    if missing:
        parts.append(f"The zoo holds no agent observing {', '.join(missing)}.")
    if not trends_words:
        parts.append("So the comparison between observations cannot be judged yet.")
    measured = " ".join(parts)
    numbers = {f"observations.{r.kind}.{r.observation}.sr_mean": cite(
        trends, "observations_trend", {"kind": r.kind, "observation": r.observation}, "sr_mean")
        for r in trends.itertuples()}
    for r in gaps.itertuples():
        tested = min(r.n_reference, r.n_other) >= MIN_AGENTS
        for column in ("gap", "low", "high") if r.scenes == "low" and tested else ("gap",):
            numbers[f"observations.gap.{r.kind}.{r.observation}.{r.scenes}.{column}"] = cite(
                gaps, "observations_gap", {"kind": r.kind, "observation": r.observation, "scenes": r.scenes}, column)
    return Finding(
        "observations",
        "\"compared to other observations, using the local map achieves significantly better navigation performance "
        "with much higher navigation success rates in test scenes with lower SS_global\" (Sec. VII-A, Fig. \"comp\")",
        measured, verdict(trends_words) if trends_words else "not tested", numbers, [figure.name],
        ["observations", "observations_trend", "observations_gap"],
    )


def generalization(study: Study) -> Finding:
    """Fig. "gener": SR against SS_local (constant maps skipped) for each of the DQN Dense, Minpool and IPAPRec
    agents over the 12 scenes: the falling mean (Spearman, scene-bootstrap interval) and the growing spread (slope of
    |residual|, OLS t interval, as in ``sslocal``)."""
    points = paper12_points(study)
    points = points[points["kind"] == "dqn"]  # the figure's agents are DQN ("3 independent agents ... using DQN")
    rows, words, trends_words = [], [], []
    for obs in COMPARED:
        part = points[points["observation"] == obs]
        if part.empty:
            continue
        c = correlations(part["ss_local_skip"], part["sr"], n_boot=study.settings.n_boot, seed=study.settings.seed,
                         groups=part["scene"])  # fmt: skip
        s = spread_trend(part["ss_local_skip"], part["sr"])
        rows.append({"observation": obs, "agents": part["agent"].nunique(), "spearman": c["spearman"],
                     "spearman_low": c["spearman_low"], "spearman_high": c["spearman_high"], "n": c["n"],
                     "n_scenes": c["n_groups"], "spread_slope": s["slope"], "spread_low": s["low"],
                     "spread_high": s["high"]})  # fmt: skip
        mean_word, spread_word = trend(c["spearman_low"], c["spearman_high"], +1), trend(s["low"], s["high"], -1)
        trends_words += [mean_word, spread_word]
        words.append(f"{obs} ({_count(part['agent'].nunique(), 'agent')}, {int(c['n'])} points in "
                     f"{int(c['n_groups'])} scenes): Spearman {_fmt(c['spearman'])} [{_fmt(c['spearman_low'])}, "
                     f"{_fmt(c['spearman_high'])}], the falling mean {mean_word}; spread slope {_fmt(s['slope'])} "
                     f"[{_fmt(s['low'])}, {_fmt(s['high'])}], the growing spread {spread_word}")  # fmt: skip
    table = pd.DataFrame(rows, columns=["observation", "agents", "spearman", "spearman_low", "spearman_high", "n",
                                        "n_scenes", "spread_slope", "spread_low", "spread_high"])  # fmt: skip
    study.write_table(table, "generalization")
    figures: list[str] = []
    others = points[points["observation"].isin(COMPARED)]
    if not others.empty:
        plot_pts = others.assign(policy=others["observation"] + "/" + others["agent"],
                                 ss_local=others["ss_local_skip"])  # fmt: skip
        figures.append(plot_sr_vs_ss_local(plot_pts, "policy", study.figure("generalization")).name)
    numbers: dict[str, Any] = {}
    for r in table.itertuples():
        for column in ("spearman", "spearman_low", "spearman_high", "spread_slope", "spread_low", "spread_high"):
            numbers[f"generalization.{r.observation}.{column}"] = cite(table, "generalization",
                                                                       {"observation": r.observation}, column)
        numbers[f"generalization.{r.observation}.n"] = cite(table, "generalization", {"observation": r.observation},
                                                            "n", "{:.0f}")  # fmt: skip
    absent = [o for o in COMPARED if o not in set(table["observation"])]
    measured = ("SR against SS_local (constant local maps skipped) over (agent, scene) points of the DQN agents in "
                "the 12 scenes; Spearman with its 95 % scene-bootstrap interval, the slope of |residual| on SS_local "
                "with its OLS 95 % interval (a negative slope is a spread that grows as SS_local falls): " +
                "; ".join(words) + "."
                if words else "The zoo holds no DQN Dense, Minpool or IPAPRec agent.")  # fmt: skip
    if words and absent:
        measured += f" The zoo holds no DQN agent observing {', '.join(absent)}, so that part is not tested."
    return Finding(
        "generalization",
        "\"With decreasing SS_local, the success rates of three observations show a decreasing trend with a wider "
        "distribution\" (Sec. VIII-B, Fig. \"gener\", 3 DQN agents each of Dense, Minpool and IPAPRec)",
        measured, verdict(trends_words) if trends_words else "not tested", numbers, figures, ["generalization"],
    )
