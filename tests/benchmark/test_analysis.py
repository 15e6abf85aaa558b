"""Similarity and the fit report over a tiny real run (straight policy, scenes a and j of paper12-v0)."""

from __future__ import annotations

import argparse
import time

import numpy as np
import pandas as pd
import pytest

from benchmark.analysis import (
    AnalysisError,
    complexity_for_run,
    fit_runs,
    local_obstacle_maps,
    sample_steps,
    similarity_for_run,
)
from benchmark.analysis_cli import register_fit, register_similarity_run
from benchmark.env import NavEnv
from benchmark.log import read_episode
from benchmark.observations.base import SensorFrame
from benchmark.observations.local_map import LocalMap
from benchmark.runner import RunConfig, run
from metrics.errors import ScenebenchError
from metrics.similarity import CoarseSearch, global_obstacle_map, ss_score
from scenegen.cli import register_similarity
from scenegen.suites import load_suite

FAST = {"angles": tuple(range(30, 361, 30)), "max_maps": 6, "progress": False}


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
    maps = np.concatenate([local_obstacle_maps(p) for p in sorted((tiny_run / "mcap" / "j").glob("*.mcap"))])
    if len(maps) > 6:
        maps = maps[np.sort(np.random.default_rng(0).choice(len(maps), 6, replace=False))]
    ref = ss_score(image, maps, angles=FAST["angles"], progress=False)
    assert row.loc["j", "ss_test"] == pytest.approx(ref.score, abs=1e-9)
    t0 = time.perf_counter()
    again = similarity_for_run(tiny_run, "paper12-v0/a", **FAST)
    assert time.perf_counter() - t0 < max(first / 3, 1.0)
    pd.testing.assert_frame_equal(table, again)
    coarse = similarity_for_run(tiny_run, "paper12-v0/a", coarse=CoarseSearch(step=3, keep=1), **FAST)
    assert len(list((tiny_run / "cache" / "similarity").glob("*.json"))) > 3  # new parameters, new cache keys
    assert (coarse["ss_test"] <= table["ss_test"] + 1e-9).all()


def test_similarity_needs_the_training_scene_and_a_suite_scene(tiny_run) -> None:
    with pytest.raises(AnalysisError, match="training scene"):
        similarity_for_run(tiny_run, "paper12-v0/b", **FAST)
    with pytest.raises(AnalysisError, match="SUITE/SCENE"):
        similarity_for_run(tiny_run, "a", **FAST)


def test_fit_writes_the_report_and_the_cli_reports_errors_in_one_line(tiny_run, tmp_path, capsys) -> None:
    similarity_for_run(tiny_run, "paper12-v0/a", **FAST)
    cx = complexity_for_run(tiny_run)
    assert sorted(cx["scene"]) == ["a", "j"] and (cx["tortuosity"] >= 1).all()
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
