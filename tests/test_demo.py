"""`scenebench demo --quick` end to end: every output exists and the numbers agree across them."""

from __future__ import annotations

import re
import sqlite3
from pathlib import Path

import pandas as pd
import pytest

from scenebench_cli import main
from scenebench_demo import agent_policy, find_agent


@pytest.fixture(scope="module")
def demo(tmp_path_factory: pytest.TempPathFactory) -> Path:
    out = tmp_path_factory.mktemp("demo")
    assert main(["demo", "--quick", "--out", str(out), "--db", str(out / "leaderboard.sqlite")]) == 0
    return out


def runs(out: Path) -> pd.DataFrame:
    return pd.concat([pd.read_parquet(p / "episodes.parquet") for p in sorted((out / "runs").iterdir())])


def test_the_demo_writes_every_output(demo: Path) -> None:
    for label in ("agent", "apf", "dwa"):
        run = demo / "runs" / label
        for name in ("episodes.parquet", "episodes.csv", "manifest.json", "similarity.parquet"):
            assert (run / name).stat().st_size > 0, (label, name)
        table = pd.read_parquet(run / "episodes.parquet")
        assert len(table) == 24 and set(table["scene"]) == set("abcdefghijkl")
        assert all((run / rel).exists() for rel in table["mcap"])
    report = demo / "report"
    assert (report / "report.html").stat().st_size > 10_000
    assert len(list(report.glob("*.png"))) >= 7


def test_the_ranking_equals_the_pooled_success_rates_of_the_runs(demo: Path) -> None:
    episodes = runs(demo)
    ranking = pd.read_csv(demo / "report" / "tables" / "ranking.csv")
    pooled = episodes.groupby("scene")["outcome"].apply(lambda o: (o == "success").mean())
    for row in ranking.itertuples():
        assert row.sr == pytest.approx(pooled[row.scene]), row.scene
    assert list(ranking["sr"]) == sorted(ranking["sr"], reverse=True)


def test_the_report_shows_the_numbers_of_its_tables(demo: Path) -> None:
    page = (demo / "report" / "report.html").read_text()
    for name in ("ranking", "per_scene", "comparison"):
        csv = pd.read_csv(demo / "report" / "tables" / f"{name}.csv", keep_default_na=False, na_values=["NaN", ""])
        block = re.search(rf'<table[^>]*id="table-{name}".*?</table>', page, re.S).group(0)
        cells = re.findall(r"<td>(.*?)</td>", block)
        assert len(cells) == csv.size
        for text, value in zip(cells, csv.to_numpy().ravel(), strict=True):
            if isinstance(value, float) and value == value:
                # the page rounds to 3 decimals (3 significant digits in e-notation below 0.001)
                tolerance = {"rel": 6e-3} if "e" in text else {"abs": 6e-4}
                assert float(text) == pytest.approx(value, **tolerance), (name, text, value)


def test_per_scene_success_rates_in_the_report_match_the_runs(demo: Path) -> None:
    episodes = runs(demo)
    per_scene = pd.read_csv(demo / "report" / "tables" / "per_scene.csv")
    points = pd.read_csv(demo / "report" / "tables" / "points.csv")
    for row in points.itertuples():
        mine = episodes[(episodes["policy"] == row.policy) & (episodes["scene"] == row.scene)]
        assert row.sr == pytest.approx((mine["outcome"] == "success").mean()), (row.policy, row.scene)
    assert set(per_scene["scene"]) == set("abcdefghijkl")


def test_the_agent_is_recorded_in_the_leaderboard(demo: Path) -> None:
    with sqlite3.connect(demo / "leaderboard.sqlite") as db:
        rows = db.execute("SELECT name, status FROM submissions").fetchall()
    assert any(name.startswith("scenebench-demo-") and status == "done" for name, status in rows), rows


def test_the_demo_runs_each_agent_with_its_own_algorithm() -> None:
    # the kind comes from the folder's config.json: a TD3 folder run as DQN would fail to load its weights
    root = Path(__file__).resolve().parents[1] / "data" / "agents"
    assert agent_policy(root / "td3-local-map-a") == f"td3:{root / 'td3-local-map-a'}"
    assert agent_policy(root / "dqn-local-map-a") == f"dqn:{root / 'dqn-local-map-a'}"
    assert find_agent().name == "dqn-local-map-a"
