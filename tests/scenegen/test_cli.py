"""The ``scenebench`` scenegen commands, run in-process through ``scenebench_cli.main`` and once as the installed
console script: outputs checked against the library and the shipped files, errors as one line with exit code 2."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import cv2
import numpy as np
import pytest

import scenebench_cli
from scenegen.export import export_scene, load_scene
from scenegen.families import generate_scene
from scenegen.scene import Obstacle, Scene, scene_to_json
from tests.scenegen.conftest import SHIPPED_SUITES, folder_bytes

PAPER12 = SHIPPED_SUITES / "paper12-v0"


def run(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str, str]:
    code = scenebench_cli.main(list(argv))
    out, err = capsys.readouterr()
    return code, out, err


def assert_one_line_error(code: int, err: str, *fragments: str) -> None:
    assert code == 2
    lines = err.splitlines()
    assert len(lines) == 1, err
    assert lines[0].startswith("scenebench: error: ") and "Traceback" not in err
    for fragment in fragments:
        assert fragment in lines[0]


def outside_scene_json(tmp_path: Path) -> Path:
    """A hand-written scene.json (no content_hash) whose cylinder pokes out of the 10 x 10 m scene."""
    data = json.loads(scene_to_json(Scene(id="hand", obstacles=(Obstacle.cylinder((5.0, 5.0), 0.3),))))
    del data["content_hash"]
    data["obstacles"][0]["center"] = [9.9, 5.0]
    path = tmp_path / "outside" / "scene.json"
    path.parent.mkdir()
    path.write_text(json.dumps(data, indent=2))
    return path


def corrupt_scene_json(tmp_path: Path) -> Path:
    path = tmp_path / "corrupt" / "scene.json"
    path.parent.mkdir()
    path.write_text('{"format_version": 1, "id": "x", "obstacles": [')
    return path


def yaml_naming_missing_image(tmp_path: Path) -> Path:
    path = tmp_path / "map.yaml"
    path.write_text(
        "image: nowhere.png\nresolution: 0.05\norigin: [0.0, 0.0, 0.0]\nnegate: 0\n"
        "occupied_thresh: 0.65\nfree_thresh: 0.196\nmode: trinary\n"
    )
    return path


def under_a_regular_file(tmp_path: Path) -> Path:
    blocker = tmp_path / "blocker"
    blocker.write_text("a file, not a folder")
    return blocker / "out"


@pytest.mark.parametrize(
    ("make_argv", "fragments"),
    [
        (lambda t: ["generate", "--family", "clutr", "--out", str(t / "o")], ["'clutr'", "did you mean 'clutter"]),
        (lambda t: ["generate", "--family", "clutter", "--set", "densty=0.2", "--out", str(t / "o")], ["'densty'"]),
        (lambda t: ["generate", "--family", "clutter", "--set", "density=abc", "--out", str(t / "o")], ["'density'"]),
        (lambda t: ["generate", "--family", "maze", "--set", "cells=2.5", "--out", str(t / "o")], ["'cells'"]),
        (lambda t: ["generate", "--family", "clutter", "--set", "width_m=-5", "--out", str(t / "o")], ["width_m"]),
        (lambda t: ["generate", "--family", "clutter", "--set", "density", "--out", str(t / "o")], ["key=value"]),
        (lambda t: ["scene", "show", str(outside_scene_json(t))], ["outside", "obstacle 0"]),
        (lambda t: ["scene", "show", str(corrupt_scene_json(t))], ["not valid JSON"]),
        (lambda t: ["scene", "show", str(yaml_naming_missing_image(t))], ["nowhere.png"]),
        (lambda t: ["scene", "show", str(t / "absent")], ["absent"]),
        (lambda t: ["generate", "--family", "open", "--out", str(under_a_regular_file(t))], ["blocker"]),
        (
            lambda t: ["suite", "build", "paper12-v0", "--scenes", "a", "--root", str(under_a_regular_file(t))],
            ["blocker"],
        ),
        (lambda t: ["suite", "show", "paper21-v0"], ["did you mean 'paper12-v0'"]),
        (lambda t: ["suite", "show", "paper12-v0", "--root", str(t)], ["scenebench suite build paper12-v0"]),
    ],
    ids=[
        "unknown-family",
        "unknown-key",
        "ill-typed-float",
        "ill-typed-int",
        "negative-size",
        "set-without-value",
        "obstacle-outside-scene",
        "corrupt-json",
        "yaml-missing-image",
        "missing-scene",
        "unwritable-generate-out",
        "unwritable-suite-root",
        "unknown-suite",
        "unbuilt-suite",
    ],
)
def test_error_is_one_line_on_stderr_with_exit_code_2(
    make_argv, fragments: list[str], tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    code, out, err = run(capsys, *make_argv(tmp_path))
    assert_one_line_error(code, err, *fragments)
    assert out == ""


def test_installed_console_script_exits_2_with_one_line(tmp_path: Path) -> None:
    script = Path(sys.executable).parent / "scenebench"
    assert script.exists(), f"console script missing at {script}; reinstall with pip install -e ."
    bad = subprocess.run(
        [str(script), "generate", "--family", "clutr", "--out", str(tmp_path / "o")],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert bad.returncode == 2 and bad.stdout == ""
    assert_one_line_error(bad.returncode, bad.stderr, "did you mean 'clutter")
    good = subprocess.run(
        [str(script), "scene", "show", str(PAPER12 / "scenes" / "a"), "--json"],
        capture_output=True,
        text=True,
        timeout=60,
    )
    assert good.returncode == 0 and json.loads(good.stdout)["id"] == "a"


def test_generate_count_3_writes_3_identical_to_library_folders(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    code, out, _ = run(
        capsys, "generate", "--family", "open", "--set", "n_obstacles=5", "--count", "3", "--seed", "5",
        "--out", str(tmp_path / "cli"),
    )  # fmt: skip
    assert code == 0 and "3 scene(s)" in out
    folders = sorted((tmp_path / "cli").iterdir())
    assert [f.name for f in folders] == ["open-v0-s5", "open-v0-s6", "open-v0-s7"]
    for seed, folder in zip((5, 6, 7), folders, strict=True):
        scene = load_scene(folder)
        assert scene.seed == seed and scene.params["n_obstacles"] == 5
        reference = export_scene(generate_scene("open-v0", {"n_obstacles": 5}, seed=seed), tmp_path / "lib" / f"{seed}")
        assert folder_bytes(folder) == folder_bytes(reference)


def test_generate_count_0_is_rejected(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code, _, err = run(capsys, "generate", "--family", "open", "--count", "0", "--out", str(tmp_path))
    assert_one_line_error(code, err, "--count")


def test_suite_list_names_every_suite_with_its_size(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(capsys, "suite", "list")
    assert code == 0
    lines = {line.split()[0]: line for line in out.splitlines()}
    assert set(lines) == {"paper12-v0", "procedural-v0", "barn-v0", "real-maps-v0"}
    assert "imported" in lines["barn-v0"] and "imported" in lines["real-maps-v0"]
    assert "12 scenes x 100 episodes" in " ".join(lines["paper12-v0"].split()) and lines["paper12-v0"].endswith("built")
    procedural = " ".join(lines["procedural-v0"].split())
    assert "20 episodes" in procedural and int(procedural.split()[1]) >= 300


def test_suite_list_with_an_empty_root_says_not_built(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(capsys, "suite", "list", "--root", str(tmp_path))
    assert code == 0 and all(line.endswith("not built") for line in out.splitlines()) and out


def test_suite_show_lists_every_paper12_scene_with_its_hash(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(capsys, "suite", "show", "paper12-v0")
    assert code == 0
    info = json.loads((PAPER12 / "suite.json").read_text())
    assert info["suite_hash"] in out.splitlines()[0]
    rows = {line.split()[0]: line.split() for line in out.splitlines()[3:]}
    assert sorted(rows) == list("abcdefghijkl")
    for scene_id, fields in rows.items():
        scene = load_scene(PAPER12 / "scenes" / scene_id)
        assert fields[1] == scene.family and int(fields[2]) == scene.seed
        assert int(fields[4]) == len(scene.obstacles) and fields[5] == "100" and fields[6] == scene.content_hash


def test_scene_show_summarises_family_seed_free_share_and_hash(capsys: pytest.CaptureFixture[str]) -> None:
    folder = PAPER12 / "scenes" / "h"
    code, out, _ = run(capsys, "scene", "show", str(folder), "--json")
    assert code == 0
    info = json.loads(out)
    scene = load_scene(folder)
    image = cv2.imread(str(folder / "map.png"), cv2.IMREAD_GRAYSCALE)
    assert (info["family"], info["seed"], info["hash"]) == (scene.family, scene.seed, scene.content_hash)
    assert info["free_share"] == pytest.approx(float(np.mean(image == 254)), abs=1e-4)
    assert info["obstacles"]["post"] == sum(o.kind == "post" for o in scene.obstacles)
    code, text, _ = run(capsys, "scene", "show", str(folder / "scene.json"))
    assert code == 0
    assert {line.split()[0] for line in text.splitlines()} >= {"family", "seed", "free_share", "hash"}
    assert scene.content_hash in text and "small-obstacles-v0" in text


def test_scene_show_of_a_map_yaml_reports_shape_and_resolution(capsys: pytest.CaptureFixture[str]) -> None:
    code, out, _ = run(capsys, "scene", "show", str(PAPER12 / "scenes" / "a" / "map.yaml"), "--json")
    info = json.loads(out)
    assert code == 0 and info["shape"] == [200, 200] and info["resolution"] == 0.05 and info["origin"] == [0, 0, 0]


def test_suite_build_of_chosen_scenes_matches_the_shipped_bytes(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    code, out, _ = run(capsys, "suite", "build", "paper12-v0", "--root", str(tmp_path), "--scenes", "a,j")
    assert code == 0 and "built paper12-v0" in out
    for scene_id in "aj":
        assert folder_bytes(tmp_path / "paper12-v0" / "scenes" / scene_id) == folder_bytes(
            PAPER12 / "scenes" / scene_id
        )
