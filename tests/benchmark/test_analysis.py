"""Similarity and the fit report over a tiny real run (straight policy, scenes a and j of paper12-v0)."""

from __future__ import annotations

import argparse
import json
import shutil
import time

import numpy as np
import pandas as pd
import pytest

from benchmark.analysis import (
    AnalysisError,
    agent_ss_train,
    complexity_for_run,
    fit_runs,
    local_obstacle_maps,
    sample_steps,
    similarity_for_run,
)
from benchmark.cli import register_fit, register_similarity_run
from benchmark.env import NavEnv
from benchmark.log import read_episode
from benchmark.observations.base import SensorFrame
from benchmark.observations.local_map import LocalMap
from benchmark.runner import RunConfig, run
from metrics.complexity import barn_c_space, barn_measures, barn_path
from metrics.errors import ScenebenchError
from metrics.similarity import CoarseSearch, global_obstacle_map, ss_score, visit_weights
from scenegen.cli import register_similarity
from scenegen.suites import DATA_DIR, load_suite

AGENT = DATA_DIR / "agents" / "dqn-local-map-a"
FAST = {"angles": tuple(range(30, 361, 30)), "max_maps": 6, "progress": False, "workers": 1}


@pytest.fixture(scope="module")
def tiny_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("run") / "straight"
    run(RunConfig(suite="paper12-v0", scenes=("a", "j"), episodes=2, policy="straight", out=out, isolate=False),
        progress=False)  # fmt: skip
    return out


def test_sample_steps_take_one_map_every_spacing_metres() -> None:
    poses = np.array([[0.0, 0], [0.1, 0], [0.2, 0], [0.26, 0], [0.3, 0], [0.5, 0], [0.55, 0], [1.2, 0]])
    assert sample_steps(poses, 0.25).tolist() == [0, 3, 5, 7]
    with pytest.raises(AnalysisError):
        sample_steps(poses, 0.0)


def test_rebuilt_obstacle_maps_equal_the_logged_ones(tmp_path) -> None:
    env = NavEnv("paper12-v0", "a", observation="local_map", log_dir=tmp_path, log_map_every=2, seed=0)
    try:
        env.reset(seed=0, options={"episode": 0})
        for _ in range(30):
            _, _, terminated, truncated, _ = env.step(1)
            if terminated or truncated:
                break
        env.end_episode({"outcome": "timeout"})
    finally:
        env.close()
    path = next(tmp_path.glob("*.mcap"))
    log = read_episode(path)
    index = {int(k): j for j, k in enumerate(log.local_map_steps)}
    assert 0 < len(index) < log.steps  # some steps logged a map, some did not
    for k, j in index.items():  # the scan path gives exactly the logged M_o
        frame = SensorFrame(log.scans[k], log.angles, log.range_max, 0.0, 0.0, (0.0, 0.0), 0.15)
        np.testing.assert_array_equal(LocalMap().obstacle_map(frame), log.local_maps[j, 0])
    steps = sample_steps(log.poses, 0.05)
    maps = local_obstacle_maps(path, 0.05)
    assert len(maps) == len(steps) and maps.dtype == np.uint8
    for m, k in zip(maps, steps, strict=True):
        if int(k) in index:
            np.testing.assert_array_equal(m, log.local_maps[index[int(k)], 0])


def test_similarity_for_run_matches_ss_score_and_is_cached(tiny_run) -> None:
    t0 = time.perf_counter()
    table = similarity_for_run(tiny_run, "paper12-v0/a", **FAST)
    first = time.perf_counter() - t0
    assert sorted(table["scene"]) == ["a", "j"]
    row = table.set_index("scene")
    assert row.loc["a", "ss_local"] == pytest.approx(0.0)  # the training scene against itself
    assert row.loc["a", "l1"] == 0 and row.loc["j", "l1"] > 0
    assert (tiny_run / "similarity.parquet").exists()
    suite = load_suite("paper12-v0")
    image = global_obstacle_map(np.asarray(suite.scene("a").map().grid))
    def sampled(scene: str) -> np.ndarray:  # the maps the run's group holds: all, then 6 drawn with seed 0
        maps = np.concatenate([local_obstacle_maps(p) for p in sorted((tiny_run / "mcap" / scene).glob("*.mcap"))])
        if len(maps) > 6:
            maps = maps[np.sort(np.random.default_rng(0).choice(len(maps), 6, replace=False))]
        return maps

    skip = ss_score(image, sampled("j"), angles=FAST["angles"], progress=False, degenerate="skip")
    assert row.loc["j", "ss_test"] == pytest.approx(skip.score, abs=1e-9)  # constant maps skipped by default
    assert row.loc["j", "constant_share"] == pytest.approx(skip.n_constant / skip.n_templates)
    opencv = {s: ss_score(image, sampled(s), angles=FAST["angles"], progress=False).score for s in "aj"}
    assert row.loc["j", "ss_local_opencv"] == pytest.approx(opencv["j"] - opencv["a"], abs=1e-9)
    assert (table["ss_train_source"] == "run").all() and (table["degenerate"] == "skip").all()
    t0 = time.perf_counter()
    again = similarity_for_run(tiny_run, "paper12-v0/a", **FAST)
    assert time.perf_counter() - t0 < max(first / 3, 1.0)
    pd.testing.assert_frame_equal(table, again)
    coarse = similarity_for_run(tiny_run, "paper12-v0/a", coarse=CoarseSearch(step=3, keep=1), **FAST)
    assert len(list((tiny_run / "cache" / "similarity").glob("*.json"))) > 3  # new parameters, new cache keys
    assert (coarse["ss_test"] <= table["ss_test"] + 1e-9).all()


def test_groups_matched_over_worker_processes_give_the_same_table(tiny_run, tmp_path) -> None:
    serial = similarity_for_run(tiny_run, "paper12-v0/a", **FAST)
    copy = tmp_path / "copy"
    shutil.copytree(tiny_run, copy, ignore=shutil.ignore_patterns("cache", "similarity.parquet"))
    parallel = similarity_for_run(copy, "paper12-v0/a", **{**FAST, "workers": 2})
    pd.testing.assert_frame_equal(serial, parallel)
    # the same cache files (same keys, same values) as the serial run wrote
    names = sorted(p.name for p in (copy / "cache" / "similarity").glob("*.json"))
    assert names and all((tiny_run / "cache" / "similarity" / n).read_text() == (copy / "cache" / "similarity" / n)
                         .read_text() for n in names)  # fmt: skip
    with pytest.raises(AnalysisError, match="--workers 0"):
        similarity_for_run(copy, "paper12-v0/a", **{**FAST, "workers": 0})


def test_similarity_needs_the_training_scene_and_a_suite_scene(tiny_run) -> None:
    with pytest.raises(AnalysisError, match="training scene"):
        similarity_for_run(tiny_run, "paper12-v0/b", **FAST)
    with pytest.raises(AnalysisError, match="SUITE/SCENE"):
        similarity_for_run(tiny_run, "a", **FAST)


@pytest.fixture(scope="module")
def heldout_run(tmp_path_factory):
    """The straight policy on two unseen procedural-v0 test scenes (another suite than the training scene's)."""
    out = tmp_path_factory.mktemp("heldout") / "straight"
    run(RunConfig(suite="procedural-v0", scenes=("test-000", "test-001"), episodes=2, policy="straight", out=out,
                  isolate=False), progress=False)  # fmt: skip
    return out


def test_a_run_of_another_suite_takes_ss_train_from_a_training_run(tiny_run, heldout_run) -> None:
    with pytest.raises(AnalysisError, match="--train-run") as err:
        similarity_for_run(heldout_run, "paper12-v0/a", **FAST)
    assert "\n" not in str(err.value)
    own = similarity_for_run(tiny_run, "paper12-v0/a", **FAST).set_index("scene")
    table = similarity_for_run(heldout_run, "paper12-v0/a", train_run=tiny_run, **FAST)
    assert sorted(table["scene"]) == ["test-000", "test-001"] and (table["suite"] == "procedural-v0").all()
    assert (table["ss_train_source"] == "train-run").all()
    # SS_train is the same group of the same run's maps as when that run is analysed on its own
    assert table["ss_train"].tolist() == pytest.approx([own.loc["a", "ss_test"]] * 2, abs=1e-12)
    np.testing.assert_allclose(table["ss_local"], table["ss_test"] - table["ss_train"])
    with pytest.raises(AnalysisError, match="ran suite procedural-v0"):
        similarity_for_run(tiny_run, "paper12-v0/a", train_run=heldout_run, **FAST)


def test_a_td3_agent_gets_its_ss_train_too(tmp_path) -> None:
    # (ss-train read the DQN-only `curriculum` field and failed on every TD3 agent)
    agent = tmp_path / "td3"
    shutil.copytree(DATA_DIR / "agents" / "td3-local-map-a", agent,
                    ignore=shutil.ignore_patterns("validation", "*.csv", "model_last.pt"))  # fmt: skip
    record = agent_ss_train(agent, episodes=2, seed=5, work_dir=tmp_path / "work", progress=False,
                            angles=FAST["angles"], max_maps=FAST["max_maps"])  # fmt: skip
    assert record["episodes"] == 2 and record["n_maps"] >= 1 and 0.0 <= record["validation_sr"] <= 1.0
    policies = set(pd.read_parquet(tmp_path / "work" / "run" / "episodes.parquet")["policy"])
    assert policies == {f"td3:{agent}"}


def test_an_agent_ships_its_ss_train_and_a_held_out_run_uses_it(tmp_path) -> None:
    agent = tmp_path / "agent"
    shutil.copytree(AGENT, agent, ignore=shutil.ignore_patterns("validation", "*.csv", "model_last.pt", "ss_train*"))
    settings = {"angles": FAST["angles"], "max_maps": FAST["max_maps"]}
    record = agent_ss_train(agent, episodes=2, seed=5, work_dir=tmp_path / "work", progress=False, **settings)
    assert json.loads((agent / "ss_train.json").read_text()) == record
    assert record["definition"]["train_scene"] == "paper12-v0/a" and record["episodes"] == 2
    # recomputed from scratch: the validation run's maps (6 drawn with seed 0), Eq. 13 weights at N_max = the 95th
    # percentile of the positive visit counts, SS (Eq. 14) under both rules
    files = sorted((tmp_path / "work" / "run" / "mcap").rglob("*.mcap"))
    maps = np.concatenate([local_obstacle_maps(f) for f in files])
    maps = maps[np.sort(np.random.default_rng(0).choice(len(maps), 6, replace=False))] if len(maps) > 6 else maps
    counts = np.load(agent / "visits.npy")
    weights = visit_weights(counts, float(np.percentile(counts[counts > 0], 95)))
    image = global_obstacle_map(np.asarray(load_suite("paper12-v0").scene("a").map().grid))
    ref = ss_score(image, maps, weights, FAST["angles"], progress=False)
    assert record["score"]["opencv"] == pytest.approx(ref.score, abs=1e-9)
    assert record["n_maps"] == len(maps) and record["n_constant"] == ref.n_constant

    heldout = tmp_path / "heldout"
    run(RunConfig(suite="procedural-v0", scenes=("test-002",), episodes=1, policy=f"dqn:{agent}", out=heldout),
        progress=False)  # fmt: skip
    table = similarity_for_run(heldout, "paper12-v0/a", agent, progress=False, **settings)
    assert table["ss_train_source"].tolist() == ["agent-file"]
    assert table["ss_train"].iloc[0] == pytest.approx(record["score"]["skip"])
    assert table["ss_local"].iloc[0] == pytest.approx(table["ss_test"].iloc[0] - record["score"]["skip"])
    with pytest.raises(AnalysisError, match=r"other settings .*spacing") as err:
        similarity_for_run(heldout, "paper12-v0/a", agent, 0.5, progress=False, **settings)
    assert "scenebench similarity ss-train" in str(err.value)
    shutil.copyfile(AGENT / "model_last.pt", agent / "model.pt")  # other weights: the file no longer describes them
    with pytest.raises(AnalysisError, match="other weights"):
        similarity_for_run(heldout, "paper12-v0/a", agent, progress=False, **settings)
    shutil.copyfile(AGENT / "model.pt", agent / "model.pt")
    # without a work folder the validation run goes to a temporary one: the agent folder (what is shipped and
    # submitted) gains ss_train.json only
    before = sorted(p.name for p in agent.iterdir())
    agent_ss_train(agent, episodes=1, seed=6, progress=False, **settings)
    assert sorted(p.name for p in agent.iterdir()) == before
    (agent / "ss_train.json").unlink()
    with pytest.raises(AnalysisError, match=r"ss_train\.json is missing"):
        similarity_for_run(heldout, "paper12-v0/a", agent, progress=False, **settings)


def test_fit_writes_the_report_and_the_cli_reports_errors_in_one_line(tiny_run, tmp_path, capsys) -> None:
    similarity_for_run(tiny_run, "paper12-v0/a", **FAST)
    cx = complexity_for_run(tiny_run)
    assert sorted(cx["scene"]) == ["a", "j"] and (cx["tortuosity"] >= 1).all()
    # BARN's five: BARN's path on BARN's c-space (radius 0.15 m = 3 cells of 0.05 m) per episode, then the mean
    scene = load_suite("paper12-v0").scene("a")
    c_space = barn_c_space(np.asarray(scene.map().grid), 3)
    per_episode = []
    for e in scene.episodes()[:2]:
        start = (int((10 - e.start[1]) / 0.05), int(e.start[0] / 0.05))
        goal = (int((10 - e.goal[1]) / 0.05), int(e.goal[0] / 0.05))
        if not (c_space[start] or c_space[goal]):
            per_episode.append(barn_measures(c_space, barn_path(c_space, start, goal)))
    row = cx.set_index("scene").loc["a"]
    assert row["barn_n_paths"] == len(per_episode) > 0
    for name in per_episode[0]:
        assert row[f"barn_{name}"] == pytest.approx(np.mean([m[name] for m in per_episode]), abs=1e-9)
    page = fit_runs([tiny_run], out=tmp_path / "report", n_boot=20)
    assert page.exists() and (tmp_path / "report" / "tables" / "comparison.csv").exists()
    parser = _parser()
    args = parser.parse_args(["fit", str(tiny_run), "--out", str(tmp_path / "r2"), "--n-boot", "10"])
    assert args.func(args) == 0 and (tmp_path / "r2" / "report.html").exists()
    args = parser.parse_args(["fit", str(tmp_path / "nothing"), "--out", str(tmp_path / "r3")])
    with pytest.raises(ScenebenchError) as err:
        args.func(args)
    assert "\n" not in str(err.value)
    args = parser.parse_args(["similarity", "run", str(tiny_run), "--train-scene", "paper12-v0/a", "--angle-step",
                              "90", "--max-maps", "3"])  # fmt: skip
    assert args.func(args) == 0
    assert "ss_local" in capsys.readouterr().out


def _parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="scenebench")
    sub = parser.add_subparsers(dest="command", required=True)
    register_similarity_run(register_similarity(sub))
    register_fit(sub)
    return parser


def test_similarity_maps_exports_what_similarity_local_reads(tiny_run, tmp_path, capsys) -> None:
    from scenebench_cli import main

    out = tmp_path / "maps.npz"
    assert main(["similarity", "maps", str(tiny_run / "mcap"), "--out", str(out)]) == 0
    saved = np.load(out)
    files = sorted((tiny_run / "mcap").rglob("*.mcap"))
    assert list(saved["files"]) == [str(f) for f in files]
    for i, f in enumerate(files):  # every episode's M_o at the steps one every 0.25 m, as similarity run takes them
        mine = saved["maps"][saved["episode"] == i]
        assert len(mine) == len(sample_steps(read_episode(f).poses, 0.25))
        np.testing.assert_array_equal(mine, local_obstacle_maps(f, spacing=0.25))
    capsys.readouterr()
    a = DATA_DIR / "suites" / "paper12-v0" / "scenes" / "a"
    assert main(["similarity", "local", str(a), str(out), "--json"]) == 0
    got = json.loads(capsys.readouterr().out)
    expected = ss_score(global_obstacle_map(np.asarray(load_suite("paper12-v0").scene("a").map().grid)), saved["maps"],
                        degenerate="skip")  # fmt: skip
    assert got["n_maps"] == len(saved["maps"]) and got["ss"] == pytest.approx(expected.score, abs=1e-12)
    (tmp_path / "empty").mkdir()
    assert main(["similarity", "maps", str(tmp_path / "empty"), "--out", str(out)]) == 2
    assert "holds no .mcap episode log" in capsys.readouterr().err
    assert main(["similarity", "maps", str(tmp_path / "missing.mcap"), "--out", str(out)]) == 2
    assert "missing.mcap: cannot open the episode log" in capsys.readouterr().err
