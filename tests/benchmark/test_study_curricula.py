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
from benchmark.study.curricula import arm_bootstrap, curricula_verdict
from benchmark.study.curricula_arms import (
    CURRICULA_DIR,
    arm_agents,
    arm_progress,
    build_arm_curricula,
    trained_scenes,
)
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


def _arm_agent(root: Path, arm: str, seed: int, stages_reached: int = 0) -> Path:
    """A copy of a shipped TD3 agent dressed as an arm agent: its config names the arm's curriculum and seed, and a
    curriculum.csv records the stages reached."""
    folder = root / "agents" / f"{arm}-s{seed}"
    folder.mkdir(parents=True)
    source = AGENTS / "td3-local-map-a-s2"
    for name in ("model.pt", "model_last.pt", "visits.npy", "curve.csv"):
        (folder / name).symlink_to(source / name)
    config = json.loads((source / "config.json").read_text())
    config["config"].update(seed=seed, curriculum=f"data/curricula/{arm}.json")
    (folder / "config.json").write_text(json.dumps(config))
    rows = ["episode,stage,suite,scene,success,advanced,slot"]
    rows += [f"{k},{min(k, stages_reached)},procedural-v0,x,1,{int(k <= stages_reached and k > 0)},0" for k in range(3)]
    (folder / "curriculum.csv").write_text("\n".join(rows) + "\n")
    return folder


def _random_arm(root: Path, scenes: list[str], seeds: int = 1) -> None:
    stage = {"stage": 0, "scenes": [{"id": s, "suite": "procedural-v0"} for s in scenes]}
    root.mkdir()
    (root / "random.json").write_text(json.dumps({"format": "scenebench-curriculum", "version": 1, "stages": [stage]}))
    for seed in range(seeds):
        _arm_agent(root, "random", seed)


def test_the_bootstrap_resamples_seeds_and_scenes_and_pairs_arms_by_scene():
    scenes = np.linspace(0.2, 0.9, 40)
    # seeds that agree: the paired gain of an arm 0.1 above single on every cell is 0.1 in every draw
    single = np.tile(scenes, (3, 1))
    boots = arm_bootstrap({"single": single, "random": single + 0.1}, 400, 0)
    assert np.allclose(boots["random"] - boots["single"], 0.1)
    assert boots["single"].std() > 0  # the scenes differ, so resampling them moves the mean
    # seeds that disagree (one never succeeds, one always): every scene's mean is 0.5, yet the arm is uncertain;
    # with 2 seeds a draw's mean is 0, 0.5 or 1 (1/4, 1/2, 1/4), so the 95 % interval is [0, 1]
    split = np.vstack([np.zeros(40), np.ones(40)])
    draws = arm_bootstrap({"cover": split}, 2000, 1)["cover"]
    assert set(np.round(draws, 6)) == {0.0, 0.5, 1.0}
    assert (np.quantile(draws, 0.025), np.quantile(draws, 0.975)) == (0.0, 1.0)


def test_the_verdict_names_the_best_arm_only_when_it_beats_single_and_every_other_arm():
    table = pd.DataFrame({"arm": ["single", "similarity", "cover"], "gain": [math.nan, 0.05, 0.12],
                          "gain_low": [math.nan, 0.01, 0.04]})  # fmt: skip
    beats = pd.DataFrame({"arm": ["similarity", "cover"], "other": ["cover", "similarity"], "low": [-0.2, 0.02]})
    assert curricula_verdict(table, beats) == "cover transfers best"
    ties = beats.assign(low=[-0.2, -0.01])  # cover is not shown above similarity
    assert curricula_verdict(table, ties) == "similarity, cover better than single"
    assert curricula_verdict(table.assign(gain_low=[math.nan, -0.1, -0.01]), ties) == "no arm shown better than single"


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
    assert "over 2 scenes" in text  # the test split's scenes, not paper12's 12
    # what is missing, and how to train it
    assert "random-s1, random-s2" in text and "cover-s2" in text and "random-s0," not in text
    assert "--curriculum data/curricula/ARM.json --seed SEED --steps 300000" in text
    tables = tmp_path / "doc" / "findings" / "tables"
    table = pd.read_csv(tables / "curricula.csv").set_index(["arm", "suite"])
    sr = {}
    for arm, agent in (("single", "td3-local-map-a-s1"), ("random", "random-s0")):
        run = out / "runs" / "curricula-procedural-v0" / f"{agent}-last"
        manifest = json.loads((run / "manifest.json").read_text())
        assert manifest["identity"]["policy_kwargs"] == {"checkpoint": "model_last.pt"}  # final weights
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
    corr = pd.read_csv(tables / "curricula_ss_global_corr.csv").set_index("arm")
    assert corr.loc["all", "n"] == 4
    if ss["sr"].nunique() > 1:
        assert corr.loc["all", "spearman"] == pytest.approx(
            scipy.stats.spearmanr(ss["ss_global"], ss["sr"]).statistic)


def test_an_ordered_arm_agent_trained_only_in_the_stages_its_curriculum_reached(tmp_path):
    root = tmp_path / "curricula"
    root.mkdir()
    stages = [[("paper12-v0", "a")], [("procedural-v0", "train-000"), ("procedural-v0", "train-001")],
              [("procedural-v0", "train-002")]]  # fmt: skip
    (root / "similarity.json").write_text(json.dumps({"format": "scenebench-curriculum", "version": 1, "stages": [
        {"stage": k, "scenes": [{"suite": s, "id": i} for s, i in stage]} for k, stage in enumerate(stages)]}))
    for seed, reached in ((0, 0), (1, 1), (2, 2)):
        _arm_agent(root, "similarity", seed, reached)
    found = arm_agents(root, [])
    assert [len(trained_scenes(root, "similarity", a)) for a in found["similarity"]] == [1, 3, 4]
    progress = arm_progress(root, found).set_index("agent")  # what the findings say of each agent's curriculum
    assert progress["reached"].tolist() == [0, 1, 2] and progress["train_scenes"].tolist() == [1, 3, 4]
    assert (progress["stages"] == 3).all() and (progress["episodes"] == 3).all()
    assert progress["advanced_at"].fillna("").astype(str).tolist() == ["", "1", "1;2"]


def test_arm_agents_come_from_the_zoo_for_single_and_from_named_folders_for_the_rest(tmp_path):
    assert CURRICULA_DIR == ROOT / "data" / "curricula"  # where the findings and the training commands say
    zoo = load_zoo(AGENTS)
    root = tmp_path / "curricula"
    _random_arm(root, ["train-000"], seeds=2)
    found = arm_agents(root, zoo)
    assert [a.name for a in found["single"]] == ["td3-local-map-a", "td3-local-map-a-s1", "td3-local-map-a-s2"]
    assert [a.name for a in found["random"]] == ["random-s0", "random-s1"] and found["cover"] == []
    assert [a.name for a in arm_agents(root, zoo, per_arm=1)["random"]] == ["random-s0"]
    misnamed = _arm_agent(root, "cover", 1)
    misnamed.rename(root / "agents" / "cover-s4")  # its config says seed 1
    with pytest.raises(StudyError, match="not named ARM-sSEED"):
        arm_agents(root, zoo)
    (root / "agents" / "cover-s4").rename(root / "agents" / "cover-s1")
    config = json.loads((root / "agents" / "cover-s1" / "config.json").read_text())
    config["config"]["curriculum"] = "data/curricula/random.json"  # trained on another arm's scenes
    (root / "agents" / "cover-s1" / "config.json").write_text(json.dumps(config))
    with pytest.raises(StudyError, match="was not trained as the cover arm is"):
        arm_agents(root, zoo)
    config["config"]["curriculum"] = "data/curricula/cover.json"
    (root / "agents" / "cover-s1" / "config.json").write_text(json.dumps(config))
    assert [a.name for a in arm_agents(root, zoo)["cover"]] == ["cover-s1"]
    curve = root / "agents" / "cover-s1" / "curve.csv"
    rows = curve.read_text().splitlines()
    curve.unlink()  # a symlink to the shipped agent's curve, replaced by shorter ones:

    def ending(steps: int) -> None:
        curve.write_text("\n".join(r for r in rows if r.startswith("episode") or int(r.split(",")[2]) <= steps) + "\n")

    ending(294_000)  # 8 envs whose episodes all time out (T_max 1,000) end together up to 8,000 steps early
    assert [a.name for a in arm_agents(root, zoo)["cover"]] == ["cover-s1"]
    ending(200_000)  # a run stopped at 200 k of its 300 k steps
    with pytest.raises(StudyError, match=r"all 300000 steps in its curve\.csv"):
        arm_agents(root, zoo)
    ending(300_000)
    (root / "agents" / "cover-s1" / "curriculum.csv").unlink()  # no record of the stages it trained in
    with pytest.raises(StudyError, match=r"curriculum\.csv kept"):
        arm_agents(root, zoo)
