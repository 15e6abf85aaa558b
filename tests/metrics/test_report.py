"""The report: every plot embedded, every table written, and the HTML's numbers equal to the tables."""

from __future__ import annotations

import html
import math
import re

import numpy as np
import pandas as pd
import pytest

from metrics.plots import policy_labels
from metrics.report import PLOTS, TABLES, build_tables, format_number, summary, write_report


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
                    # rounded to 3 decimals (3 significant digits in e-notation below 0.001), whole numbers as ints
                    assert abs(float(text) - value) <= 5e-4 + 5e-3 * abs(value), (name, text, value)
                    assert not re.search(r"\.\d{4}", text), (name, text)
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


@pytest.mark.parametrize(
    ("policies", "expected"),
    [
        (["td3:data/agents/td3-local-map-a"], ["td3:td3-local-map-a"]),
        (["/abs/path/to/agent"], ["agent"]),
        (["dqn:data/agents/dqn-local-map-a/"], ["dqn:dqn-local-map-a"]),  # a trailing slash names the same folder
        (["apf", "pkg.module:make_policy"], ["apf", "pkg.module:make_policy"]),  # ids, not paths: as they are
        (["tests/benchmark/policies_for_tests.py"], ["policies_for_tests.py"]),
        (["path/to/file.py:make"], ["file.py:make"]),
        (["td3:data/agents/a", "dqn:data/agents/a"], ["td3:a", "dqn:a"]),  # the kinds tell them apart
        (["td3:runs/a/final", "td3:runs/b/final", "td3:runs/c/other"], ["td3:a/final", "td3:b/final", "td3:other"]),
        (["td3:/one/seed1/agent", "td3:/two/seed1/agent"], ["td3:one/seed1/agent", "td3:two/seed1/agent"]),
        (["td3:x/a", "td3:a"], ["td3:x/a", "td3:a"]),  # a shortened label may not take an id's own name
        (["td3:./a", "td3:a"], ["td3:./a", "td3:a"]),  # no folder tells them apart: whole ids
    ],
)
def test_policy_labels_keep_the_kind_and_the_folder_name_and_stay_distinct(policies, expected) -> None:
    labels = policy_labels([*policies, *policies])  # repeats are fine
    assert [labels[p] for p in policies] == expected
    assert len(set(labels.values())) == len(set(policies))


@pytest.mark.parametrize(
    ("value", "integral", "text"),
    [(0.4810271816464765, False, "0.481"), (1234.56789, False, "1234.568"), (1.6523e-06, False, "1.65e-06"),
     (0.0, False, "0.000"), (-0.0004, False, "-4.00e-04"), (20.0, True, "20"), (np.int64(7), False, "7"),
     (math.nan, False, "NaN"), (True, False, "True"), ("ss_local", False, "ss_local")],
)  # fmt: skip
def test_format_number_rounds_to_three_decimals_and_prints_whole_numbers_as_ints(value, integral, text) -> None:
    assert format_number(value, integral) == text


PATH_POLICIES = {"p1": "td3:data/agents/td3-local-map-a", "p2": "dqn:/abs/path/to/dqn-local-map-a",
                 "p3": "td3:runs/b/td3-local-map-a"}  # fmt: skip
PATH_LABELS = {"p1": "td3:agents/td3-local-map-a", "p2": "dqn:dqn-local-map-a", "p3": "td3:b/td3-local-map-a"}


def _html_cells(page: str, table_id: str) -> tuple[list[str], list[list[str]]]:
    block = re.search(rf'<table[^>]*id="{table_id}".*?</table>', page, re.S).group(0)
    head = re.findall(r"<th>(.*?)</th>", block)
    rows = [re.findall(r"<td>(.*?)</td>", row) for row in re.findall(r"<tr>(.*?)</tr>", block, re.S)]
    return head, [r for r in rows if r]


def _check_summary(text: str, tables: dict[str, pd.DataFrame]) -> None:
    """The summary states, for SS_local and SS_global, the Spearman with its CI, the scenes and whether the CI
    excludes 0 (read off the correlation table), and names the best set of the comparison table."""
    corr = tables["correlations"].set_index("predictor")
    for name, shown_as in (("ss_local", "SS_local"), ("ss_global", "SS_global")):
        r = corr.loc[name]
        sentence = next(s for s in text.split(". ") if s.startswith(f"{shown_as}: Spearman"))
        assert f"{r['spearman']:.3f}" in sentence and f"[{r['spearman_low']:.3f}, {r['spearman_high']:.3f}]" in sentence
        assert "6 scenes" in sentence
        excludes = not (r["spearman_low"] <= 0 <= r["spearman_high"])
        assert ("excludes 0" in sentence) == excludes and ("do not show" in sentence) == (not excludes), sentence
    best = tables["comparison"].loc[0, "predictor"]
    assert f"The best predictor under leave-one-scene-out cross-validation is {best}:" in text
    assert "360 episodes of 3 policies in 6 scenes" in text


def test_report_page_summarises_the_fit_with_rounded_tables_and_short_policy_labels(tmp_path) -> None:
    episodes, sim, cx = synthetic_tables()
    episodes["policy"] = episodes["policy"].map(PATH_POLICIES)
    sim["policy"] = sim["policy"].map(PATH_POLICIES)
    tables = build_tables(episodes, sim, cx, n_boot=40)
    page = write_report(tables, tmp_path).read_text()

    # tables: policies under their labels (the CSV keeps the ids), every number with at most 3 decimals
    head, rows = _html_cells(page, "table-points")
    shown = [r[head.index("policy")] for r in rows]
    assert shown == [{v: PATH_LABELS[k] for k, v in PATH_POLICIES.items()}[p] for p in tables["points"]["policy"]]
    assert set(pd.read_csv(tmp_path / "tables" / "points.csv")["policy"]) == set(PATH_POLICIES.values())
    assert [r[head.index("n")] for r in rows] == [str(int(n)) for n in tables["points"]["n"]]
    key = dict(_html_cells(page, "policy-labels")[1])
    assert key == {PATH_LABELS[k]: v for k, v in PATH_POLICIES.items()}
    for name in TABLES:
        for row in _html_cells(page, f"table-{name}")[1]:
            for text in row:
                assert not re.fullmatch(r"-?\d+\.\d{4,}(e[-+]\d+)?", text), (name, text)

    # the summary paragraph comes first and says what the fit found; here the planted relation with SS_local
    text = html.unescape(re.search(r"<p id='summary'>(.*?)</p>", page, re.S).group(1))
    assert page.index("id='summary'") < page.index("id='findings'") < page.index("<figure")
    _check_summary(text, tables)
    assert "excludes 0, so success rises with SS_local" in text


def test_summary_says_when_the_interval_includes_0() -> None:
    episodes, sim, cx = synthetic_tables()
    sim = sim.assign(ss_local=np.random.default_rng(1).permutation(sim["ss_local"]))  # no relation left
    tables = build_tables(episodes, sim, cx, n_boot=40)
    text = summary(tables)
    _check_summary(text, tables)
    assert "do not show that success depends on SS_local" in text


def test_sr_vs_ss_local_legend_sits_outside_the_axes_and_hides_no_point(tmp_path, monkeypatch) -> None:
    from metrics import plots

    drawn = []
    save = plots._save
    monkeypatch.setattr(plots, "_save", lambda fig, path: (drawn.append(fig), fig.canvas.draw(), save(fig, path))[2])
    episodes, sim, cx = synthetic_tables()
    points = build_tables(episodes, sim, cx, n_boot=10)["points"]
    for colour_by in ("policy", "scene"):
        plots.plot_sr_vs_ss_local(points, colour_by, tmp_path / f"{colour_by}.png")
    for fig in drawn:
        ax = fig.axes[0]
        legend = ax.get_legend().get_window_extent()
        frame = ax.get_window_extent()
        assert legend.x0 >= frame.x1 - 1, "the legend overlaps the axes"
        xy = ax.transData.transform(points[["ss_local", "sr"]].to_numpy())
        assert not legend.count_contains(xy), "the legend covers a data point"
