"""`scenebench similarity global|local` end to end, and the fast matcher against OpenCV on shipped scene maps."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from metrics.similarity import global_obstacle_map, ss_global, ss_score
from scenebench_cli import main
from scenegen.export import load_grid, load_occupancy
from scenegen.mapio import resample, save_map
from scenegen.suites import DATA_DIR

SCENES = DATA_DIR / "suites" / "paper12-v0" / "scenes"
SHARED_MAPS = Path(__file__).resolve().parents[2] / "data" / "maps"  # real map_server maps (README there)


def run_json(capsys: pytest.CaptureFixture[str], argv: list[str]) -> dict:
    assert main(argv) == 0
    return json.loads(capsys.readouterr().out.strip().splitlines()[-1])


@pytest.mark.parametrize(("train", "test"), [("a", "e"), ("a", "h"), ("k", "c")])
def test_fast_ss_global_equals_the_opencv_reference_on_shipped_scenes(train: str, test: str) -> None:
    m_train, m_test = load_grid(SCENES / train), load_grid(SCENES / test)
    fast = ss_global(m_train, m_test)
    reference = ss_global(m_train, m_test, method="reference")
    np.testing.assert_allclose(fast.scores, reference.scores, atol=1e-5, rtol=0)
    assert fast.score == pytest.approx(reference.score, abs=1e-5)


def test_fast_ss_score_equals_the_opencv_reference_on_local_maps_of_shipped_scenes() -> None:
    image = global_obstacle_map(load_grid(SCENES / "a"))
    rng = np.random.default_rng(5)
    grid_h = load_grid(SCENES / "h")
    corners = rng.integers(0, 140, size=(6, 2))
    local = np.stack([grid_h[r : r + 60, c : c + 60] for r, c in corners])
    fast = ss_score(image, local)
    reference = ss_score(image, local, method="reference")
    np.testing.assert_allclose(fast.scores, reference.scores, atol=1e-5, rtol=0)


def test_similarity_global_json_reports_the_library_result(capsys: pytest.CaptureFixture[str]) -> None:
    out = run_json(capsys, ["similarity", "global", str(SCENES / "a"), str(SCENES / "b" / "map.yaml"), "--json"])
    assert set(out) == {"ss_global", "resolution", "n_windows", "n_constant", "seconds"}
    assert out["resolution"] == 0.05
    expected = ss_global(load_grid(SCENES / "a"), load_grid(SCENES / "b"))
    assert out["ss_global"] == pytest.approx(expected.score, abs=1e-12)
    assert out["n_windows"] == 64  # ((200 - 60) / 20 + 1)^2 windows of a 200 x 200 map


def test_a_scene_is_fully_similar_to_itself(capsys: pytest.CaptureFixture[str]) -> None:
    out = run_json(capsys, ["similarity", "global", str(SCENES / "a"), str(SCENES / "a" / "scene.json"), "--json"])
    assert out["ss_global"] == pytest.approx(1.0, abs=1e-6)


def test_similarity_global_accepts_a_real_map_server_map(capsys: pytest.CaptureFixture[str]) -> None:
    out = run_json(
        capsys,
        ["similarity", "global", str(SHARED_MAPS / "tb3_world.yaml"), str(SCENES / "c" / "map.png"), "--json"],
    )
    assert 0.0 <= out["ss_global"] <= 1.0 and out["n_windows"] == 64


def test_similarity_global_refuses_maps_of_different_resolutions_unless_resampled(
    capsys: pytest.CaptureFixture[str], tmp_path: Path
) -> None:
    fine = load_occupancy(SCENES / "a")
    coarse = resample(load_occupancy(SCENES / "b"), 0.1)  # scene b at 0.1 m/px: 100 x 100 cells over the same 10 m
    assert coarse.shape == (100, 100)
    save_map(coarse.grid, tmp_path / "b_coarse.yaml", resolution=0.1)
    argv = ["similarity", "global", str(SCENES / "a"), str(tmp_path / "b_coarse.yaml"), "--json"]
    assert main(argv) != 0
    err = capsys.readouterr().err
    assert "0.05" in err and "0.1" in err and "--resample" in err
    out = run_json(capsys, [*argv, "--resample"])
    expected = ss_global(np.asarray(resample(fine, 0.1).grid), np.asarray(coarse.grid))
    assert out["resolution"] == 0.1 and out["ss_global"] == pytest.approx(expected.score, abs=1e-12)


def test_similarity_local_json_with_and_without_weights(capsys: pytest.CaptureFixture[str], tmp_path: Path) -> None:
    grid = load_grid(SCENES / "a")
    maps = np.stack([grid[r : r + 60, c : c + 60] for r, c in [(10, 10), (70, 100), (120, 40)]])
    np.savez(tmp_path / "local.npz", maps=maps)
    counts = np.zeros(grid.shape, np.int64)
    np.save(tmp_path / "counts.npy", counts)
    plain = run_json(capsys, ["similarity", "local", str(SCENES / "a"), str(tmp_path / "local.npz"), "--json"])
    assert set(plain) == {"ss", "degenerate", "n_maps", "n_constant", "constant_share", "weighted", "seconds"}
    assert plain["n_maps"] == 3 and plain["weighted"] is False and plain["degenerate"] == "skip"
    expected = ss_score(global_obstacle_map(grid), maps)
    assert plain["ss"] == pytest.approx(expected.score, abs=1e-12) and expected.n_constant == 0
    # an empty local map (nothing within range) is left out by default and scores 1 under OpenCV's rule
    np.savez(tmp_path / "with_empty.npz", maps=np.concatenate([maps, np.zeros((1, 60, 60), maps.dtype)]))
    args = ["similarity", "local", str(SCENES / "a"), str(tmp_path / "with_empty.npz"), "--json"]
    skip = run_json(capsys, args)
    assert skip["ss"] == pytest.approx(plain["ss"], abs=1e-12) and skip["constant_share"] == pytest.approx(0.25)
    opencv = run_json(capsys, [*args, "--degenerate", "opencv"])
    assert opencv["ss"] == pytest.approx((3 * plain["ss"] + 1) / 4, abs=1e-9)
    weighted = run_json(
        capsys,
        [
            "similarity",
            "local",
            str(SCENES / "a"),
            str(tmp_path / "local.npz"),
            "--weights",
            str(tmp_path / "counts.npy"),
            "--n-max",
            "10",
            "--json",
        ],
    )
    # Never-visited pixels weigh 0.5 (Eq. 13), so every score halves.
    assert weighted["weighted"] is True
    assert weighted["ss"] == pytest.approx(plain["ss"] / 2, abs=1e-6)


def _bad_inputs(tmp: Path) -> dict[str, list[str]]:
    a = str(SCENES / "a")
    np.savez(tmp / "empty.npz", maps=np.zeros((0, 60, 60), np.uint8))
    np.savez(tmp / "nan.npz", maps=np.full((2, 60, 60), np.nan))
    np.savez(tmp / "nonbinary.npz", maps=np.full((2, 60, 60), 3, np.uint8))
    np.savez(tmp / "flat.npz", maps=np.zeros((60, 60), np.uint8))
    np.savez(tmp / "ok.npz", maps=np.zeros((2, 60, 60), np.uint8))
    np.save(tmp / "counts_bad.npy", np.zeros((10, 10)))
    (tmp / "garbage.npz").write_bytes(b"not numpy")
    (tmp / "missing.yaml").write_text(
        "image: nowhere.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
        "occupied_thresh: 0.65\nfree_thresh: 0.196\n"
    )
    return {
        "window": ["similarity", "global", a, a, "--window", "300"],
        "empty": ["similarity", "local", a, str(tmp / "empty.npz")],
        "NaN": ["similarity", "local", a, str(tmp / "nan.npz")],
        "binary": ["similarity", "local", a, str(tmp / "nonbinary.npz")],
        "shape": ["similarity", "local", a, str(tmp / "flat.npz")],
        "weights": [
            "similarity",
            "local",
            a,
            str(tmp / "ok.npz"),
            "--weights",
            str(tmp / "counts_bad.npy"),
            "--n-max",
            "3",
        ],
        "n_max": [
            "similarity",
            "local",
            a,
            str(tmp / "ok.npz"),
            "--weights",
            str(tmp / "counts_bad.npy"),
            "--n-max",
            "0",
        ],
        "garbage": ["similarity", "local", a, str(tmp / "garbage.npz")],
        "unreadable": ["similarity", "global", str(tmp / "missing.yaml"), a],
    }


@pytest.mark.parametrize(
    "case", ["window", "empty", "NaN", "binary", "shape", "weights", "n_max", "garbage", "unreadable"]
)
def test_bad_similarity_input_is_one_line_and_exit_code_2(
    case: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    argv = _bad_inputs(tmp_path)[case]
    assert main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("scenebench: error:")
    assert "Traceback" not in err[0]
