"""The report: every plot embedded, every table written, and the HTML's numbers equal to the tables."""

from __future__ import annotations

import math
import re

import numpy as np
import pandas as pd

from metrics.report import PLOTS, TABLES, build_tables, write_report


def synthetic_tables(seed: int = 0) -> tuple[pd.DataFrame, pd.DataFrame, pd.DataFrame]:
    rng = np.random.default_rng(seed)
    scenes, policies = list("abcdef"), ["p1", "p2", "p3"]
    sim_rows, ep_rows = [], []
    for s_i, scene in enumerate(scenes):
        for policy in policies:
            ss = -0.04 * s_i + rng.normal(0, 0.01)
            p = 1 / (1 + math.exp(-(1.0 + 12 * ss)))
            sim_rows.append({"policy": policy, "scene": scene, "ss_local": ss, "ss_global": 0.6 - 0.03 * s_i,
                             "l1": 100.0 + 10 * s_i + rng.normal(), "l2": 10.0 + s_i})  # fmt: skip
            for e in range(20):
                ep_rows.append({"policy": policy, "scene": scene, "episode": e,
                                "outcome": "success" if rng.random() < p else "collision"})  # fmt: skip
    cx = pd.DataFrame({"scene": scenes, "tortuosity": 1 + 0.1 * np.arange(6), "visibility_m": rng.random(6)})
    return pd.DataFrame(ep_rows), pd.DataFrame(sim_rows), cx


def test_report_embeds_every_plot_and_its_numbers_equal_the_tables(tmp_path) -> None:
    episodes, sim, cx = synthetic_tables()
    tables = build_tables(episodes, sim, cx, n_boot=50)
    page = write_report(tables, tmp_path).read_text()
    for stem in PLOTS:
        assert (tmp_path / f"{stem}.png").stat().st_size > 1000
        assert re.search(rf"id='plot-{stem}'><img alt='{stem}' src='data:image/png;base64,[A-Za-z0-9+/=]{{100}}", page)
    for name in TABLES:
        csv = pd.read_csv(tmp_path / "tables" / f"{name}.csv", keep_default_na=False, na_values=["NaN", ""])
        pd.testing.assert_frame_equal(pd.read_parquet(tmp_path / "tables" / f"{name}.parquet"), tables[name])
        block = re.search(rf'<table[^>]*id="table-{name}".*?</table>', page, re.S).group(0)
        cells = re.findall(r"<td>(.*?)</td>", block)
        assert len(cells) == csv.size, name
        for text, value in zip(cells, csv.to_numpy().ravel(), strict=True):
            if isinstance(value, float | int | np.number) and not isinstance(value, bool):
                if math.isnan(float(value)):
                    assert text == "NaN"
                else:
                    assert float(text) == float(f"{float(value):.6g}") or float(text) == value, (name, text, value)
            else:
                assert text == str(value), (name, text, value)


def test_report_tables_are_reproducible_for_a_seed() -> None:
    episodes, sim, cx = synthetic_tables()
    a = build_tables(episodes, sim, cx, n_boot=30, seed=3)
    b = build_tables(episodes, sim, cx, n_boot=30, seed=3)
    for name in TABLES:
        pd.testing.assert_frame_equal(a[name], b[name])
    assert set(a["comparison"]["predictor"]) >= {"ss_local", "ss_global", "l1", "l2", "tortuosity",
                                                 "ss_local+tortuosity"}  # fmt: skip
    assert a["ranking"]["rank"].tolist() == list(range(1, 7))
    # tier_sure: both ends of the scene's interval fall in its tier's band (easy >= 0.8 > medium >= 0.5 > hard)
    band = lambda v: "easy" if v >= 0.8 else "medium" if v >= 0.5 else "hard"  # noqa: E731
    r = a["ranking"]
    assert r["tier_sure"].tolist() == [band(lo) == band(hi) for lo, hi in zip(r["sr_low"], r["sr_high"], strict=True)]
    assert r["fitted_tier"].tolist() == [band(v) for v in r["fitted_sr"]]
    assert ((r["fitted_low"] <= r["fitted_sr"] + 1e-9) & (r["fitted_sr"] <= r["fitted_high"] + 1e-9)).all()


def test_interval_bounds_a_rounding_error_past_their_estimate_still_plot(tmp_path) -> None:
    from metrics import plots

    points = pd.DataFrame({"policy": ["p", "p"], "scene": ["a", "b"], "ss_local": [0.0, -0.1], "sr": [1.0, 0.0],
                           "sr_low": [0.7, 0.0], "sr_high": [1.0 - 1e-16, 0.3]})  # fmt: skip
    path = plots.plot_sr_vs_ss_local(points, "policy", tmp_path / "p.png")
    assert path.stat().st_size > 1000
    assert (plots._interval_err(points) >= 0).all()


def test_glm_table_is_the_scene_level_fit_and_the_findings_say_whether_it_includes_0() -> None:
    from metrics.report import findings
    from metrics.stats import glm_fit, quasi_glm_fit

    episodes, sim, cx = synthetic_tables()
    for shuffle in (False, True):  # a real relation, then SS_local shuffled across points (no relation)
        s = sim.assign(ss_local=np.random.default_rng(1).permutation(sim["ss_local"])) if shuffle else sim
        tables = build_tables(episodes, s, cx, n_boot=50)
        row = tables["glm"].set_index("term").loc["ss_local"]
        ep = episodes.merge(s[["policy", "scene", "ss_local"]], on=["policy", "scene"])
        ref = quasi_glm_fit(ep, ["ss_local"])
        assert (row["low"], row["high"], row["dispersion"]) == (ref.low[1], ref.high[1], ref.dispersion)
        assert (row["episode_low"], row["episode_high"]) == tuple(glm_fit(ep, ["ss_local"]).low[1:2]) + tuple(
            glm_fit(ep, ["ss_local"]).high[1:2])  # fmt: skip
        assert row["n_groups"] == 6 and row["unit"] == "policy+scene"
        first = findings(tables)[0]
        assert ("do not show" in first) == bool(row["low"] <= 0 <= row["high"]), first
        assert f"{row['dispersion']:.3g}" in first and "6 scenes" in first
    assert not build_tables(episodes, sim, cx, n_boot=50)["glm"].set_index("term").loc["ss_local", "includes_zero"]


def test_barn_columns_enter_the_predictor_comparison() -> None:
    episodes, sim, cx = synthetic_tables()
    cx = cx.assign(barn_average_visibility=np.arange(6.0), barn_dispersion=[3.0, 1, 4, 1, 5, 9])
    comparison = build_tables(episodes, sim, cx, n_boot=20)["comparison"]
    assert {"barn_average_visibility", "barn_dispersion", "ss_local+barn_dispersion"} <= set(comparison["predictor"])
