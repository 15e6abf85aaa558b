"""A scene whose map is at 0.1 m/px instead of 0.05 goes through run -> SPL -> complexity with the same physical
answers within the coarser grid's discretisation, and the pixel comparisons (SS_local) refuse maps of another
resolution instead of comparing unlike pixels (DESIGN.md section 2; architecture issue, point 1)."""

from __future__ import annotations

import math
import shutil

import numpy as np
import pandas as pd
import pytest

from benchmark.analysis import AnalysisError, complexity_for_run, similarity_for_run
from benchmark.runner import RunConfig, run
from scenegen.export import export_scene, load_scene
from scenegen.mapio import load_map
from scenegen.suites import DATA_DIR

SCENE = DATA_DIR / "suites" / "paper12-v0" / "scenes" / "a"
EPISODES = 4


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    """The same suite twice (scene a of paper12-v0, its fixed episodes), its map rasterised at 0.05 and at 0.1 m/px.

    Only the map files differ: the physics comes from the scene's geometry and the episodes are the suite's, so
    every difference in the results is the map's resolution.
    """
    root = tmp_path_factory.mktemp("resolution")
    out = {}
    for res in (0.05, 0.1):
        suite = root / f"suite-{res}"
        shutil.copytree(DATA_DIR / "suites" / "paper12-v0", suite, ignore=shutil.ignore_patterns("[b-l]"))
        export_scene(load_scene(suite / "scenes" / "a"), suite / "scenes" / "a", res)
        assert load_map(suite / "scenes" / "a" / "map.yaml").resolution == res
        out[res] = run(RunConfig(suite=str(suite), scenes=("a",), episodes=EPISODES, policy="apf",
                                 out=root / f"run-{res}", isolate=False), progress=False)  # fmt: skip
    return out


def test_a_coarser_map_changes_optimal_lengths_and_spl_only_within_its_cells(runs) -> None:
    fine, coarse = (pd.read_parquet(runs[r] / "episodes.parquet").set_index("episode") for r in (0.05, 0.1))
    # the simulation does not read the map: the same trajectories
    pd.testing.assert_series_equal(fine["outcome"], coarse["outcome"])
    np.testing.assert_array_equal(fine["path_length_m"], coarse["path_length_m"])
    assert (fine["outcome"] == "success").any()
    # Shortest paths on the inflated grids: start and goal move by up to half a coarse cell's diagonal each and the
    # 8-connected detour grows with the cell, so allow 2 coarse diagonals plus 3 % (measured: well within).
    bound = 2 * math.sqrt(2) * 0.1 + 0.03 * fine["optimal_length_m"]
    diff = (coarse["optimal_length_m"] - fine["optimal_length_m"]).abs()
    assert (diff <= bound).all(), diff.tolist()
    # at 0.05 m/px a 0.1 m cell would have given lengths off by whole metres (the bug this guards: res = 0.05 fixed)
    assert (coarse["optimal_length_m"] > 0.5 * fine["optimal_length_m"]).all()
    ok = fine["outcome"] == "success"
    np.testing.assert_allclose(coarse.loc[ok, "spl"], fine.loc[ok, "spl"], atol=0.05)


def test_complexity_of_a_coarser_map_measures_the_same_metres(runs) -> None:
    fine, coarse = (complexity_for_run(runs[r]).iloc[0] for r in (0.05, 0.1))
    metres = [k for k in fine.index if k.endswith("_m") and isinstance(fine[k], float) and math.isfinite(fine[k])]
    assert metres
    for key in metres:
        # clearances and path lengths in metres: within a coarse cell and 15 % of each other
        assert coarse[key] == pytest.approx(fine[key], rel=0.15, abs=0.1), key


def test_ss_local_refuses_local_maps_of_another_resolution_than_the_training_map(runs) -> None:
    with pytest.raises(AnalysisError, match=r"0\.05 m/px, the training map at 0\.1 m/px"):
        similarity_for_run(runs[0.1], f"{runs[0.1].parent / 'suite-0.1'}/a", progress=False, workers=1,
                           angles=(90, 180, 270, 360), max_maps=4)  # fmt: skip
