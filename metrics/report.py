"""The fit report: tables (CSV + Parquet), PNG plots and one self-contained ``report.html``.

:func:`build_tables` turns three declared tables into every statistic of the report (pure, seeded);
:func:`write_report` writes them, draws the plots from them (:mod:`metrics.plots`) and renders the HTML, whose
tables are the same DataFrames with numbers rounded by :func:`format_number` and whose images are embedded as base64,
so the file opens anywhere on its own. The page opens with :func:`summary`, a paragraph saying in words what the fit
found, then :func:`findings`. Policies given as paths (``td3:data/agents/td3-local-map-a``) appear in the plots and
HTML tables under the short labels of :func:`metrics.plots.policy_labels` (``td3:td3-local-map-a``), with a key from
label to policy id; the CSV and Parquet tables keep the ids.

Input tables:

* episodes: one row per episode: ``policy``, ``scene``, ``outcome`` (``benchmark.results`` columns).
* similarity: one row per (policy, scene): ``ss_local`` and optionally ``ss_global``, ``l1``, ``l2``, ...
* complexity: one row per ``scene`` with the :data:`metrics.complexity.COMPLEXITY_MEASURES` columns (the project's
  variants) and/or the :data:`metrics.complexity.BARN_COLUMNS` (BARN's five exactly), optional.
"""

from __future__ import annotations

import base64
import html
import math
from collections.abc import Mapping
from pathlib import Path

import numpy as np
import pandas as pd

from metrics import plots
from metrics.complexity import BARN_COLUMNS, COMPLEXITY_MEASURES
from metrics.errors import MetricsError
from metrics.stats import (
    DEFAULT_TIERS,
    binned,
    compare_predictors,
    correlations,
    difficulty_ranking,
    glm_fit,
    quasi_glm_fit,
    spread_trend,
    success_rates,
    tier_of,
)

__all__ = [
    "PLOTS",
    "SIMILARITY_PREDICTORS",
    "TABLES",
    "TIERS",
    "build_tables",
    "findings",
    "format_number",
    "summary",
    "write_report",
]

SIMILARITY_PREDICTORS = ("ss_local", "ss_global", "l1", "l2", "constant_share")
"""Per (policy, scene) predictors of the similarity table (``constant_share``: the share of the policy's local maps
in the scene with no structure, a measure of openness as the agent saw it)."""
TABLES = (
    "points", "per_scene", "correlations", "glm", "binned", "spread", "comparison", "ranking", "complexity",
)  # fmt: skip
"""Tables of the report, in the order the HTML shows them."""
TIERS = DEFAULT_TIERS
"""Difficulty tiers by (fitted) SR, as :func:`metrics.stats.difficulty_ranking` defaults them."""
PLOTS = {
    "sr_vs_ss_local_by_policy": "SR vs SS_local, coloured by policy (paper Fig. simulation a)",
    "sr_vs_ss_local_by_scene": "SR vs SS_local, coloured by scene (Fig. simulation b)",
    "sr_binned": "mean and std of SR in equal-width bins of SS_local (Fig. simulation c)",
    "per_scene": "mean and std of SR and SS_local per scene (Fig. simulation d)",
    "sr_vs_metrics": "SR vs l1, l2 and SS_global (paper Fig. metrics)",
    "predictor_comparison": "predictors by leave-one-scene-out deviance explained and rank correlation",
    "ranking": "difficulty ranking with Wilson intervals",
}
"""PNG files of the report (stem: caption)."""


def _usable(frame: pd.DataFrame, column: str) -> bool:
    values = frame[column].to_numpy(dtype=np.float64) if column in frame else np.array([])
    values = values[np.isfinite(values)]
    return len(values) > 0 and np.ptp(values) > 0


def build_tables(
    episodes: pd.DataFrame,
    similarity: pd.DataFrame,
    complexity: pd.DataFrame | None = None,
    seed: int = 0,
    n_boot: int = 1000,
    bins: int = 9,
) -> dict[str, pd.DataFrame]:
    """Every table of the report.

    Predictors are the similarity columns of :data:`SIMILARITY_PREDICTORS` and the complexity measures present
    with some variation (a constant column explains nothing and would make the GLM singular); the joint sets are
    ``ss_local`` plus each complexity measure, and ``ss_local`` plus ``ss_global``. Intervals on predictors are
    scene-level: the GLM table is :func:`metrics.stats.quasi_glm_fit` (with the episode-level Wald interval beside it
    as ``episode_low``/``episode_high``), correlation intervals resample scenes. The ranking orders scenes by pooled
    SR (:func:`metrics.stats.difficulty_ranking`, Wilson intervals: a scene's own episodes are its sample) with
    ``tier_sure`` (the interval lies within the tier's band), and adds ``fitted_sr``: the mean fitted SR of the
    scene's episodes under the scene-level GLM of the best predictor set by CV deviance explained (``fitted_by``),
    with that fit's interval, ``fitted_tier`` and ``fitted_tier_sure``.

    Args:
        episodes: Episode table (``policy``, ``scene``, ``outcome``).
        similarity: Per (policy, scene) similarity table with at least ``ss_local``.
        complexity: Per scene complexity table, or None.
        seed: Seed of every bootstrap interval.
        n_boot: Bootstrap resamples.
        bins: Bins of the binned view.

    Returns:
        ``{name: DataFrame}`` for every name of :data:`TABLES`.
    """
    for col in ("policy", "scene", "ss_local"):
        if col not in similarity:
            raise MetricsError(f"similarity table lacks column {col!r}; it has {list(similarity.columns)}")
    sim = similarity.drop(columns=[c for c in ("n", "successes", "sr") if c in similarity])
    sr = success_rates(episodes)
    points = sr.merge(sim, on=["policy", "scene"], how="inner", suffixes=("", "_sim"))
    if points.empty:
        raise MetricsError("no (policy, scene) of the episodes has a similarity row; compute similarity for the run")
    cx = pd.DataFrame({"scene": sorted(points["scene"].unique())}) if complexity is None else complexity.copy()
    cx_cols = [c for c in (*COMPLEXITY_MEASURES, *BARN_COLUMNS) if c in cx]
    points = points.merge(cx[["scene", *cx_cols]], on="scene", how="left")
    outcome = [c for c in ("outcome", "success") if c in episodes]
    ep = episodes[["policy", "scene", *outcome]].merge(
        points.drop(columns=["n", "successes", "sr", "sr_low", "sr_high"]), on=["policy", "scene"]
    )

    sim_preds = [c for c in SIMILARITY_PREDICTORS if _usable(points, c)]
    cx_preds = [c for c in cx_cols if _usable(points, c)]
    corr_rows = []
    for c in sim_preds + cx_preds:
        corr_rows.append({"predictor": c, **correlations(points[c], points["sr"], n_boot=n_boot, seed=seed,
                                                         groups=points["scene"])})  # fmt: skip
    sets: dict[str, list[str]] = {c: [c] for c in sim_preds + cx_preds}
    if "ss_local" in sim_preds:
        for c in cx_preds:
            sets[f"ss_local+{c}"] = ["ss_local", c]
        if "ss_global" in sim_preds:
            sets["ss_local+ss_global"] = ["ss_local", "ss_global"]
    glm = _glm_table(ep.dropna(subset=["ss_local"]), ["ss_local"] if "ss_local" in sim_preds else [])
    per_scene = (
        points.groupby("scene")
        .agg(
            sr_mean=("sr", "mean"),
            sr_std=("sr", "std"),
            ss_local_mean=("ss_local", "mean"),
            ss_local_std=("ss_local", "std"),
            n_policies=("policy", "nunique"),
        )
        .reset_index()
    )
    spread = pd.DataFrame([{"predictor": "ss_local", **spread_trend(points["ss_local"], points["sr"])}])
    comparison = compare_predictors(ep, sets, n_boot=n_boot, seed=seed)
    ranking = difficulty_ranking(episodes[episodes["scene"].isin(points["scene"])], tiers=TIERS)
    ranking["tier_sure"] = _sure(ranking["sr_low"], ranking["sr_high"])  # the scene's own SR: episodes are its sample
    if not comparison.empty:  # the best predictor set's fitted SR next to the pooled one
        best = comparison.loc[0, "predictor"]
        ranking = _fitted_ranking(ranking, ep.dropna(subset=sets[best]), sets[best], best)
    return {
        "points": points,
        "per_scene": per_scene,
        "correlations": pd.DataFrame(corr_rows),
        "glm": glm,
        "binned": binned(points["ss_local"], points["sr"], bins=bins),
        "spread": spread,
        "comparison": comparison,
        "ranking": ranking,
        "complexity": cx,
    }


def _glm_table(ep: pd.DataFrame, predictors: list[str]) -> pd.DataFrame:
    """The scene-level fit (:func:`metrics.stats.quasi_glm_fit`) with the episode-level Wald interval beside it, which
    counts every episode as an independent observation of its scene's predictor (shown to say what it overstates)."""
    table = quasi_glm_fit(ep, predictors).table()
    naive = glm_fit(ep, predictors)
    table["episode_low"], table["episode_high"] = naive.low, naive.high
    return table


def _sure(low: pd.Series, high: pd.Series) -> list[bool]:
    """Whether each interval lies within one tier's band (so the tier does not hang on sampling noise)."""
    return [
        bool(np.isfinite(a) and np.isfinite(b) and tier_of(a, TIERS) == tier_of(b, TIERS))
        for a, b in zip(low, high, strict=True)
    ]


def _fitted_ranking(ranking: pd.DataFrame, ep: pd.DataFrame, predictors: list[str], name: str) -> pd.DataFrame:
    """Adds the best set's fitted SR per scene (mean over its episodes) with the scene-level fit's interval (at the
    scene's mean linear predictor), its tier and whether that interval lies within one tier."""
    fit = quasi_glm_fit(ep, predictors, standardise=True)
    lo, hi = fit.predict_interval(ep.groupby("scene")[predictors].mean().reset_index())
    scenes = sorted(ep["scene"].unique())
    fitted = ep.assign(p=fit.predict(ep)).groupby("scene")["p"].mean()
    out = ranking.copy()
    out["fitted_sr"] = out["scene"].map(fitted).astype(np.float64)
    out["fitted_low"] = out["scene"].map(dict(zip(scenes, lo, strict=True))).astype(np.float64)
    out["fitted_high"] = out["scene"].map(dict(zip(scenes, hi, strict=True))).astype(np.float64)
    out["fitted_by"] = name
    out["fitted_tier"] = [tier_of(v, TIERS) if np.isfinite(v) else "" for v in out["fitted_sr"]]
    out["fitted_tier_sure"] = _sure(out["fitted_low"], out["fitted_high"])
    return out


def _interval_words(low: float, high: float) -> str:
    """Whether an interval excludes 0, in words (an interval with a NaN end is undefined, not "excludes 0")."""
    if not (math.isfinite(low) and math.isfinite(high)):
        return "no interval (too few points, or constant values)"
    return "includes 0" if low <= 0 <= high else "excludes 0"


def findings(tables: Mapping[str, pd.DataFrame]) -> list[str]:
    """Plain sentences of what the tables say about SS_local and the best predictor, with their uncertainty."""
    out = []
    glm = tables["glm"].set_index("term")
    if "ss_local" in glm.index:
        g = glm.loc["ss_local"]
        unit = "(policy, scene) points" if "+" in str(g["unit"]) else f"{g['unit']}s"
        trend = "rises" if g["estimate"] > 0 else "falls"
        verdict = (
            "the interval includes 0: these data do not show that success depends on SS_local"
            if g["includes_zero"]
            else f"the interval excludes 0: success {trend} with SS_local"
        )
        out.append(
            f"GLM slope of SS_local: {g['estimate']:.3g}, 95 % interval [{g['low']:.3g}, {g['high']:.3g}] "
            f"(quasi-binomial on {int(g['n_units'])} {unit} as units, {int(g['n_groups'])} scenes, dispersion "
            f"{g['dispersion']:.3g}, t with {g['df']:.0f} df); {verdict}. The episode-level interval, which "
            f"ignores scene-level variation, would be [{g['episode_low']:.3g}, {g['episode_high']:.3g}]."
        )
    corr = tables["correlations"]
    for _, r in corr[corr["predictor"] == "ss_local"].iterrows():
        out.append(f"Spearman of SR with SS_local: {r['spearman']:.3g} [{r['spearman_low']:.3g}, "
                   f"{r['spearman_high']:.3g}] over {int(r['n'])} points in {int(r['n_groups'])} scenes (scenes "
                   f"resampled); {_interval_words(r['spearman_low'], r['spearman_high'])}.")  # fmt: skip
    comp = tables["comparison"]
    if not comp.empty:
        b = comp.iloc[0]
        words = _interval_words(b["cv_spearman_low"], b["cv_spearman_high"])
        out.append(f"Best predictor set under leave-one-scene-out: {b['predictor']} (CV deviance explained "
                   f"{b['cv_deviance_explained']:.3g}, CV Spearman {b['cv_spearman']:.3g} [{b['cv_spearman_low']:.3g}, "
                   f"{b['cv_spearman_high']:.3g}], {words}).")  # fmt: skip
    return out


MAIN_PREDICTORS = ("ss_local", "ss_global")
"""The paper's predictors, which :func:`summary` always reports (when the fit had them)."""


def _spearman_sentence(r: pd.Series) -> str:
    """One predictor's Spearman correlation with SR, its CI and what the CI says, in words."""
    name = {"ss_local": "SS_local", "ss_global": "SS_global"}.get(str(r["predictor"]), str(r["predictor"]))
    where = f"{int(r['n'])} points in {int(r['n_groups'])} scenes"
    if not math.isfinite(r["spearman"]):
        return f"The rank correlation of success rate with {name} is undefined ({where})."
    head = f"{name}: Spearman correlation with success rate {r['spearman']:.3f}"
    words = _interval_words(r["spearman_low"], r["spearman_high"])
    if words == "excludes 0":
        meaning = f"success {'rises' if r['spearman'] > 0 else 'falls'} with {name} in these data"
    elif words == "includes 0":
        meaning = f"these data do not show that success depends on {name}"
    else:
        return f"{head} ({where}); it has {words}."
    ci = f"[{r['spearman_low']:.3f}, {r['spearman_high']:.3f}]"
    return f"{head}, 95 % CI {ci} ({where}, scenes resampled): the interval {words}, so {meaning}."


def summary(tables: Mapping[str, pd.DataFrame]) -> str:
    """One paragraph in plain words of what the fit found: how much data, the Spearman correlation of success rate
    with each of :data:`MAIN_PREDICTORS` with its 95 % CI, whether the CI excludes 0 and over how many scenes, and
    the best predictor set under leave-one-scene-out cross-validation (with its own Spearman when it is one
    predictor).

    Args:
        tables: Output of :func:`build_tables`.
    """
    points = tables["points"]
    n_scenes, n_policies = points["scene"].nunique(), points["policy"].nunique()
    episodes = int(points["n"].sum()) if "n" in points else 0
    parts = [f"The fit pools {episodes} episodes of {n_policies} {'policy' if n_policies == 1 else 'policies'} in "
             f"{n_scenes} scenes, {len(points)} (policy, scene) points."]  # fmt: skip
    corr = tables["correlations"]
    by_name = {str(r["predictor"]): r for _, r in corr.iterrows()}
    for name in MAIN_PREDICTORS:
        if name in by_name:
            parts.append(_spearman_sentence(by_name[name]))
    if "ss_local" not in by_name:
        parts.append("SS_local does not vary across the points, so no correlation with it can be measured.")
    comp = tables["comparison"]
    if not comp.empty:
        b = comp.iloc[0]
        words = _interval_words(b["cv_spearman_low"], b["cv_spearman_high"])
        explained = b["cv_deviance_explained"]
        worse = " (below 0: it predicts held-out scenes worse than the pooled success rate)" if explained < 0 else ""
        ci = "" if "interval" in words else f", 95 % CI [{b['cv_spearman_low']:.3f}, {b['cv_spearman_high']:.3f}]"
        parts.append(f"The best predictor under leave-one-scene-out cross-validation is {b['predictor']}: it explains "
                     f"{100 * explained:.1f} % of the held-out deviance{worse}, and its held-out predictions rank the "
                     f"points with Spearman {b['cv_spearman']:.3f}{ci} ({words}).")  # fmt: skip
        best = str(b["predictor"])
        if best in by_name and best not in MAIN_PREDICTORS:
            parts.append(_spearman_sentence(by_name[best]))
    return " ".join(parts)


def format_number(value: object, integral: bool = False) -> str:
    """How the HTML tables print a value: integers as integers, other numbers to 3 decimals (3 significant digits in
    e-notation below 0.001, so a small p-value does not read 0.000), NaN as ``NaN``, text as it is.

    Args:
        value: A table cell.
        integral: Print a float as an integer (its column holds only whole numbers: counts, ranks, df).
    """
    if isinstance(value, bool | np.bool_) or not isinstance(value, int | float | np.integer | np.floating):
        return str(value)
    if isinstance(value, int | np.integer):
        return str(int(value))
    v = float(value)
    if math.isnan(v):
        return "NaN"
    if math.isinf(v):
        return "inf" if v > 0 else "-inf"
    if integral:
        return str(int(v))
    if v != 0 and abs(v) < 1e-3:
        return f"{v:.2e}"
    return f"{v:.3f}"


def _display_frame(frame: pd.DataFrame, labels: Mapping[str, str]) -> pd.DataFrame:
    """The table as the HTML shows it: rounded numbers (:func:`format_number`), policies under their labels."""
    out = pd.DataFrame(index=frame.index)
    for col in frame.columns:
        values = frame[col]
        if col == "policy":
            out[col] = [labels.get(str(v), str(v)) for v in values]
            continue
        integral = False
        if pd.api.types.is_float_dtype(values):
            finite = values.to_numpy(dtype=np.float64)
            finite = finite[np.isfinite(finite)]
            whole = bool(np.all(finite == np.round(finite))) and bool(np.all(np.abs(finite) < 2**53))
            integral = len(finite) > 0 and whole
        out[col] = [format_number(v, integral) for v in values]
    return out


def _draw(tables: Mapping[str, pd.DataFrame], out: Path, labels: Mapping[str, str]) -> dict[str, Path]:
    p = tables["points"].assign(policy=lambda f: [labels.get(str(v), str(v)) for v in f["policy"]])
    files = {
        "sr_vs_ss_local_by_policy": plots.plot_sr_vs_ss_local(p, "policy", out / "sr_vs_ss_local_by_policy.png"),
        "sr_vs_ss_local_by_scene": plots.plot_sr_vs_ss_local(p, "scene", out / "sr_vs_ss_local_by_scene.png"),
        "sr_binned": plots.plot_binned(tables["binned"], out / "sr_binned.png"),
        "per_scene": plots.plot_per_scene(tables["per_scene"], out / "per_scene.png"),
        "sr_vs_metrics": plots.plot_sr_vs_metrics(p, out / "sr_vs_metrics.png"),
        "predictor_comparison": plots.plot_predictor_comparison(tables["comparison"], out / "predictor_comparison.png"),
        "ranking": plots.plot_ranking(tables["ranking"], out / "ranking.png"),
    }
    return files


def _html_table(frame: pd.DataFrame, name: str, labels: Mapping[str, str]) -> str:
    return _display_frame(frame, labels).to_html(index=False, border=0, classes="tbl", table_id=f"table-{name}")


def write_report(tables: Mapping[str, pd.DataFrame], out: str | Path, title: str = "scenebench fit") -> Path:
    """Writes ``out/tables/<name>.csv|.parquet``, ``out/<plot>.png`` and ``out/report.html``; returns the HTML path.

    The page: the :func:`summary` paragraph, the :func:`findings`, the plots, a key from policy label to policy id
    (when a label differs from its id), then every table with numbers rounded by :func:`format_number`.

    Args:
        tables: Output of :func:`build_tables`.
        out: Report folder (created).
        title: Heading of the HTML page.
    """
    out = Path(out)
    (out / "tables").mkdir(parents=True, exist_ok=True)
    for name in TABLES:
        frame = tables[name]
        frame.to_csv(out / "tables" / f"{name}.csv", index=False)
        frame.to_parquet(out / "tables" / f"{name}.parquet", index=False)
    labels = plots.policy_labels(p for name in TABLES if "policy" in tables[name] for p in tables[name]["policy"])
    files = _draw(tables, out, labels)
    parts = [
        "<!doctype html><html><head><meta charset='utf-8'>",
        f"<title>{html.escape(title)}</title>",
        "<style>body{font-family:sans-serif;margin:2em;max-width:1200px}"
        ".tbl{border-collapse:collapse;font-size:12px}.tbl td,.tbl th{padding:2px 6px;border-bottom:1px solid #ddd}"
        "#summary{font-size:15px;line-height:1.45;background:#f4f6f8;padding:0.8em 1em;border-radius:4px}"
        "img{max-width:100%}</style></head><body>",
        f"<h1>{html.escape(title)}</h1>",
        f"<p id='summary'>{html.escape(summary(tables))}</p>",
        "<h2>findings</h2><ul id='findings'>",
        *[f"<li>{html.escape(line)}</li>" for line in findings(tables)],
        "</ul>",
    ]
    for stem, caption in PLOTS.items():
        data = base64.b64encode(files[stem].read_bytes()).decode()
        parts.append(f"<figure id='plot-{stem}'><img alt='{stem}' src='data:image/png;base64,{data}'>"
                     f"<figcaption>{html.escape(caption)}</figcaption></figure>")  # fmt: skip
    if any(label != spec for spec, label in labels.items()):
        key = pd.DataFrame({"label": list(labels.values()), "policy": list(labels)})
        parts.append("<h2>policies</h2>")
        parts.append(key.to_html(index=False, border=0, classes="tbl", table_id="policy-labels"))
    for name in TABLES:
        parts.append(f"<h2>{name}</h2>")
        parts.append(_html_table(tables[name], name, labels))
    parts.append("</body></html>")
    path = out / "report.html"
    path.write_text("\n".join(parts), encoding="utf-8")
    return path
