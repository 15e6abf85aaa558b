"""The curricula experiment: the arms' files against SS_global computed pair by pair, and a two-arm slice of the
experiment whose numbers are recounted from its run folders."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import scipy.stats

from benchmark.study import StudySettings, run_study
from benchmark.study.curricula import arm_agents, build_arm_curricula
from benchmark.study.zoo import StudyError, load_zoo
from metrics.similarity import ss_global
from scenegen.curriculum import SimilarityCache, blocked_share, resolve_pool, resolve_scene

ROOT = Path(__file__).resolve().parents[2]
AGENTS = ROOT / "data" / "agents"
ANGLES = range(10, 361, 10)  # the curricula's SS_global angles (10-degree steps, Eq. 16)


def _ss(train, test) -> float:
    return ss_global(train.grid, test.grid, angles=ANGLES).score


def test_the_arm_files_follow_ss_global_blocked_share_the_seeded_draw_and_the_greedy_cover(tmp_path):
    pool = resolve_pool("procedural-v0:train")[:4]
    dev = resolve_pool("procedural-v0:dev")[:2]
    tests = resolve_pool("procedural-v0:test")[:2]
    a = resolve_scene("paper12-v0/a")
    build_arm_curricula(tmp_path, pool, dev, tests, k=2, stages=2, cache=SimilarityCache(tmp_path / "ss.jsonl"))
    similarity = json.loads((tmp_path / "similarity.json").read_text())
    assert [s["id"] for s in similarity["stages"][0]["scenes"]] == ["a"]  # scene a alone first
    ordered = [s["id"] for stage in similarity["stages"][1:] for s in stage["scenes"]]
    direct = {p.id: _ss(a, p) for p in pool}
    assert ordered == sorted(direct, key=lambda i: -direct[i])  # most similar to a first
    complexity = json.loads((tmp_path / "complexity.json").read_text())
    by_blocked = [s["id"] for stage in complexity["stages"][1:] for s in stage["scenes"]]
    assert by_blocked == sorted((p.id for p in pool), key=lambda i: blocked_share(next(p for p in pool if p.id == i)))
    random_ids = [s["id"] for s in json.loads((tmp_path / "random.json").read_text())["stages"][0]["scenes"]]
    assert random_ids == [pool[i].id for i in sorted(np.random.default_rng(0).choice(4, 2, replace=False))]
    # greedy facility location, by hand: the scene with the best mean cover of dev, then the best addition
    m = np.array([[_ss(p, d) for d in dev] for p in pool])
    first = int(np.argmax(m.mean(1)))
    second = max((i for i in range(4) if i != first), key=lambda i: np.maximum(m[first], m[i]).mean())
    cover_ids = [s["id"] for s in json.loads((tmp_path / "cover.json").read_text())["stages"][0]["scenes"]]
    assert cover_ids == [pool[first].id, pool[second].id]
    for name in ("similarity", "complexity", "random", "cover"):  # no checkout's absolute paths in committed files
        assert all("path" not in s for st in json.loads((tmp_path / f"{name}.json").read_text())["stages"]
                   for s in st["scenes"])  # fmt: skip
    table = pd.read_csv(tmp_path / "ss_global_test.csv")
    assert len(table) == 5 * 2
    row = table[(table["train_scene"] == pool[1].id) & (table["test_scene"] == tests[0].id)].iloc[0]
    assert row["ss_global"] == pytest.approx(_ss(pool[1], tests[0]), abs=1e-9)


def _random_arm(root: Path, scenes: list[str], seeds: int = 1) -> None:
    stage = {"stage": 0, "scenes": [{"id": s, "suite": "procedural-v0"} for s in scenes]}
    root.mkdir()
    (root / "random.json").write_text(json.dumps({"format": "scenebench-curriculum", "version": 1, "stages": [stage]}))
    (root / "agents").mkdir()
    for seed in range(seeds):
        (root / "agents" / f"random-s{seed}").symlink_to(AGENTS / "td3-local-map-a-s2")


def test_a_slice_of_the_curricula_experiment_recounts_from_its_runs(tmp_path):
    zoo = tmp_path / "zoo"
    zoo.mkdir()
    (zoo / "td3-local-map-a-s1").symlink_to(AGENTS / "td3-local-map-a-s1")
    root = tmp_path / "curricula"
    train = [p.id for p in resolve_pool("procedural-v0:train")[:2]]
    _random_arm(root, train)
    tests = [p.id for p in resolve_pool("procedural-v0:test")[:2]]
    # hand-made SS_global: the best over an arm's scenes is what the experiment must pick
    matrix = pd.DataFrame([
        {"train_suite": "paper12-v0", "train_scene": "a", "test_scene": tests[0], "ss_global": 0.30},
        {"train_suite": "paper12-v0", "train_scene": "a", "test_scene": tests[1], "ss_global": 0.60},
        {"train_suite": "procedural-v0", "train_scene": train[0], "test_scene": tests[0], "ss_global": 0.50},
        {"train_suite": "procedural-v0", "train_scene": train[1], "test_scene": tests[0], "ss_global": 0.70},
        {"train_suite": "procedural-v0", "train_scene": train[0], "test_scene": tests[1], "ss_global": 0.20},
        {"train_suite": "procedural-v0", "train_scene": train[1], "test_scene": tests[1], "ss_global": 0.10}])
    matrix.to_csv(root / "ss_global_test.csv", index=False)
    settings = StudySettings(ss_episodes=1, heldout_scenes=2, heldout_episodes=1, n_boot=50, workers=1, label="test")
    out = tmp_path / "out"
    path = run_study(["curricula"], settings, out, zoo=zoo, findings=tmp_path / "doc" / "findings.md",
                     progress=False, curricula=root)  # fmt: skip
    text = path.read_text()
    assert "### curricula" in text and "not tested" in text  # one seed each: no verdict
    assert "--curriculum data/curricula/cover.json --seed 2" in text  # the command that trains what is missing
    tables = tmp_path / "doc" / "findings" / "tables"
    table = pd.read_csv(tables / "curricula.csv").set_index(["arm", "suite"])
    sr = {}
    for arm, agent in (("single", "td3-local-map-a-s1"), ("random", "random-s0")):
        run = out / "runs" / "curricula-procedural-v0" / f"{agent}-last"
        manifest = json.loads((run / "manifest.json").read_text())
        assert manifest["config"]["policy_kwargs"] == {"checkpoint": "model_last.pt"}  # final weights
        episodes = pd.read_csv(run / "episodes.csv")
        sr[arm] = episodes.assign(s=episodes["outcome"] == "success").groupby("scene")["s"].mean()
        assert table.loc[(arm, "procedural-v0"), "sr"] == pytest.approx(sr[arm].mean())
        assert table.loc[(arm, "paper12-v0"), "scenes"] == 12
    assert table.loc[("random", "procedural-v0"), "gain"] == pytest.approx((sr["random"] - sr["single"]).mean())
    assert math.isnan(table.loc[("single", "procedural-v0"), "gain"])
    ss = pd.read_csv(tables / "curricula_ss_global.csv").set_index(["arm", "scene"])
    assert ss.loc[("single", tests[0]), "ss_global"] == 0.30  # a only
    assert ss.loc[("random", tests[0]), "ss_global"] == 0.70  # the best of the arm's two scenes
    assert ss.loc[("random", tests[1]), "ss_global"] == 0.20
    corr = pd.read_csv(tables / "curricula_ss_global_corr.csv").iloc[0]
    if ss["sr"].nunique() > 1:
        assert corr["spearman"] == pytest.approx(scipy.stats.spearmanr(ss["ss_global"], ss["sr"]).statistic)


def test_arm_agents_come_from_the_zoo_for_single_and_from_named_folders_for_the_rest(tmp_path):
    zoo = load_zoo(AGENTS)
    root = tmp_path / "curricula"
    _random_arm(root, ["train-000"], seeds=2)
    found = arm_agents(root, zoo)
    assert [a.name for a in found["single"]] == ["td3-local-map-a", "td3-local-map-a-s1", "td3-local-map-a-s2"]
    assert [a.name for a in found["random"]] == ["random-s0", "random-s1"] and found["cover"] == []
    (root / "agents" / "td3-local-map-a").symlink_to(AGENTS / "td3-local-map-a")
    with pytest.raises(StudyError, match="not named ARM-sSEED"):
        arm_agents(root, zoo)
