"""BARN's worlds: every agent on the field's own benchmark, and which measure predicts where it succeeds.

BARN (Perille et al. 2020) is 300 worlds of 0.075 m cylinders that neither the paper nor this toolkit was tuned on
(``barn-v0``: imported from the archive under ``data/barn``, built on first use). Each agent runs BARN's one fixed
episode per world (start, goal 10 m ahead, 100 s, 1 m goal region), driving **its own robot** (the paper's
0.15 m disc it was trained as): on BARN's Jackal-sized disc the zoo's agents collide almost everywhere (issue 21
measured SR 0.08 for the first DQN agent), which would measure robot mismatch, not similarity.

Per (agent, world) the study measures what ``heldout`` measures (SS_local against the agent's training scene under
both degenerate rules, SS_global, l1, l2, the constant share of the local maps, the project's complexity measures
and BARN's five on BARN's own grid and path), with the same two scores per predictor and the same verdict rule
(:func:`benchmark.study.heldout.transfer_verdict`). With one episode per world each point's SR is 0 or 1, so the
Spearman correlations are rank-biserial in effect; the intervals resample worlds.
"""

from __future__ import annotations

import pandas as pd

from benchmark.study.context import Study
from benchmark.study.heldout import suite_tables, transfer_verdict, write_transfer_tables
from benchmark.study.paper12 import Finding, _count, _fmt, cite, trend
from scenegen.errors import SuiteError
from scenegen.suites import build_suite, load_suite

__all__ = ["BARN_ROBOT", "BARN_SUITE", "barn", "barn_suite_root", "barn_worlds"]

BARN_SUITE = "barn-v0"
BARN_ROBOT = "paper"
"""The robot the zoo's agents drive on BARN: their own (the paper's 0.15 m disc), not BARN's Jackal."""


def barn_suite_root(study: Study) -> str | None:
    """Where ``barn-v0`` is built: ``None`` when the shipped location has it (``scenebench suite build barn-v0``),
    else ``OUT/suites``, built there from the shipped archive on first use (~50 s)."""
    try:
        load_suite(BARN_SUITE)
        return None
    except SuiteError:
        root = study.out / "suites"
        try:
            load_suite(BARN_SUITE, root)
        except SuiteError:
            build_suite(BARN_SUITE, root, progress=study.progress)
        return str(root)


def barn_worlds(ids: tuple[str, ...], k: int | None) -> tuple[str, ...]:
    """All of ``ids``, or ``k`` of them at evenly spaced places, so that a slice spans the whole numbering rather
    than its first worlds."""
    if k is None or k >= len(ids):
        return ids
    return tuple(ids[round(i * (len(ids) - 1) / max(k - 1, 1))] for i in range(k))


def barn_tables(study: Study) -> dict[str, pd.DataFrame]:
    """The report tables of the zoo on BARN's worlds (``barn_worlds`` of them, all 300 by default)."""
    root = barn_suite_root(study)
    worlds = barn_worlds(tuple(s.id for s in load_suite(BARN_SUITE, root).scenes), study.settings.barn_worlds)
    return suite_tables(study, "barn", BARN_SUITE, worlds, 1, suite_root=root, robot=BARN_ROBOT)


def barn(study: Study) -> Finding:
    """Every predictor's Spearman and leave-one-world-out score on BARN's worlds."""
    tables = barn_tables(study)
    corr, comparison, points = tables["correlations"], tables["comparison"], tables["points"]
    figure = write_transfer_tables(study, tables, "barn")
    sr = tables["episodes"].assign(ok=lambda e: e["outcome"] == "success").groupby("policy")["ok"].mean()
    study.write_table(sr.rename("sr").reset_index(), "barn_sr")
    ss = corr.set_index("predictor").loc["ss_local"]
    best = corr.iloc[0]
    local_trend = trend(ss["spearman_low"], ss["spearman_high"], +1)
    sr_frame = sr.rename("sr").reset_index()
    numbers = {
        "barn.ss_local.spearman": cite(corr, "barn_correlations", {"predictor": "ss_local"}, "spearman"),
        "barn.best.spearman": cite(corr, "barn_correlations", {"predictor": best["predictor"]}, "spearman"),
        "barn.sr.min": cite(sr_frame, "barn_sr", {"policy": sr.idxmin()}, "sr", "{:.2f}"),
        "barn.sr.max": cite(sr_frame, "barn_sr", {"policy": sr.idxmax()}, "sr", "{:.2f}"),
    }
    measured = (
        f"{int(ss['n'])} (agent, world) points: {_count(points['policy'].nunique(), 'agent')} in "
        f"{int(ss['n_groups'])} BARN worlds, one episode each, every agent driving its own robot. SR per agent "
        f"{sr.min():.2f} to {sr.max():.2f}. Spearman of SR with SS_local (constant maps skipped) "
        f"{_fmt(ss['spearman'])} [{_fmt(ss['spearman_low'])}, {_fmt(ss['spearman_high'])}]: SR rising with SS_local "
        f"{local_trend}. The strongest single measure by |Spearman| is {best['predictor']}, "
        f"{_fmt(best['spearman'])} [{_fmt(best['spearman_low'])}, {_fmt(best['spearman_high'])}]."
    )
    if not comparison.empty:
        best_cv = comparison.iloc[0]
        numbers["barn.best_cv.cv_spearman"] = cite(comparison, "barn_comparison",
                                                   {"predictor": best_cv["predictor"]}, "cv_spearman")  # fmt: skip
        measured += (
            f" Leave-one-world-out, the best predictor set is {best_cv['predictor']} (held-out deviance explained "
            f"{_fmt(best_cv['cv_deviance_explained'])}, held-out Spearman {_fmt(best_cv['cv_spearman'])} "
            f"[{_fmt(best_cv['cv_spearman_low'])}, {_fmt(best_cv['cv_spearman_high'])}])."
        )
    return Finding(
        "barn",
        "SS_local \"quantif[ies] the navigation transferability\" of a trained policy to a test scene (Sec. III); "
        "tested here on BARN's worlds (Perille et al. 2020), another benchmark's, which nothing was tuned on",
        measured, transfer_verdict(ss, best, local_trend), numbers, [figure.name],
        ["barn_correlations", "barn_comparison", "barn_points", "barn_sr"],
    )
