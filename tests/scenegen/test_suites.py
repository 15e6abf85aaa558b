"""The shipped suites against their seeds (byte-identical rebuilds) and against DESIGN.md section 5, measured
independently of the sampler: shapely distances, a numpy inflation and the declared seed ranges."""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

import cv2
import numpy as np
import pytest
import shapely

from scenegen.episodes import episodes_from_json
from scenegen.errors import SuiteError
from scenegen.export import load_scene
from scenegen.families import family_ids
from scenegen.mapio import load_map
from scenegen.raster import rasterize
from scenegen.suites import build_suite, get_suite_spec, load_suite
from tests.scenegen.conftest import SHIPPED_SUITES, folder_bytes, reference_inflate

PAPER12 = SHIPPED_SUITES / "paper12-v0"
PROCEDURAL = SHIPPED_SUITES / "procedural-v0"
SHIPPED_SCENES = sorted(SHIPPED_SUITES.glob("*/scenes/*"))
ROBOT_RADIUS = 0.15
HALF_PIXEL = 0.025


def test_rebuilding_paper12_gives_byte_identical_files(tmp_path: Path) -> None:
    rebuilt = build_suite("paper12-v0", tmp_path, progress=False)
    shipped = folder_bytes(PAPER12)
    assert "suite.json" in shipped and len([n for n in shipped if n.endswith("/episodes.json")]) == 12
    assert set(folder_bytes(rebuilt)) == set(shipped)
    for name, data in folder_bytes(rebuilt).items():
        assert data == shipped[name], name


def procedural_sample() -> list[str]:
    """16 scenes spread over the splits; a stride of 19 (prime to the 8-family cycle) reaches every family."""
    return [s.id for s in get_suite_spec("procedural-v0").scenes][::19][:16]


def test_rebuilding_a_sample_of_procedural_gives_byte_identical_files(tmp_path: Path) -> None:
    sample = procedural_sample()
    families = {s.family for s in get_suite_spec("procedural-v0").scenes if s.id in sample}
    assert len(sample) == 16 and families == set(family_ids())
    rebuilt = build_suite("procedural-v0", tmp_path, only=sample, progress=False)
    assert not (rebuilt / "suite.json").exists()
    assert sorted(p.name for p in (rebuilt / "scenes").iterdir()) == sorted(sample)
    for scene_id in sample:
        got = folder_bytes(rebuilt / "scenes" / scene_id)
        want = folder_bytes(PROCEDURAL / "scenes" / scene_id)
        assert set(got) == set(want), scene_id
        for name, data in got.items():
            assert data == want[name], f"{scene_id}/{name}"


def test_build_of_unknown_scene_or_suite_is_rejected(tmp_path: Path) -> None:
    with pytest.raises(SuiteError, match=r"no scene\(s\) \['zz'\]"):
        build_suite("paper12-v0", tmp_path, only=["a", "zz"], progress=False)
    with pytest.raises(SuiteError, match=r"did you mean 'paper12-v0'"):
        build_suite("paper21-v0", tmp_path, progress=False)


def test_suite_json_hashes_match_the_scene_files() -> None:
    for folder in (PAPER12, PROCEDURAL):
        info = json.loads((folder / "suite.json").read_text())
        scene_ids = [s["id"] for s in info["scenes"]]
        assert sorted(info["hashes"]) == sorted(scene_ids) == sorted(p.name for p in (folder / "scenes").iterdir())
        for scene_id, hashes in info["hashes"].items():
            scene_folder = folder / "scenes" / scene_id
            assert hashes["scene"] == load_scene(scene_folder).content_hash
            episodes = (scene_folder / "episodes.json").read_bytes()
            assert hashes["episodes"] == hashlib.sha256(episodes).hexdigest()[:16]
        suite_hash = hashlib.sha256(json.dumps(info["hashes"], sort_keys=True).encode()).hexdigest()[:16]
        assert info["suite_hash"] == suite_hash == load_suite(folder).suite_hash


@pytest.mark.parametrize("folder", SHIPPED_SCENES, ids=[f"{p.parents[1].name}/{p.name}" for p in SHIPPED_SCENES])
def test_shipped_map_is_the_rasterised_scene(folder: Path) -> None:
    scene = load_scene(folder)
    occupancy = load_map(folder / "map.yaml")
    assert occupancy.resolution == 0.05 and occupancy.origin == (0.0, 0.0, 0.0)
    np.testing.assert_array_equal(occupancy.grid, rasterize(scene))
    # The PNG read on its own: occupied 0, free 254 (DESIGN.md section 2).
    image = cv2.imread(str(folder / "map.png"), cv2.IMREAD_UNCHANGED)
    np.testing.assert_array_equal(image, np.where(rasterize(scene) == 1, 0, 254))


def check_episodes(folder: Path, expected_count: int) -> None:
    """DESIGN.md section 5, measured against the scene's shapely footprint and a numpy-inflated grid."""
    scene = load_scene(folder)
    header, episodes = episodes_from_json((folder / "episodes.json").read_text())
    assert header["scene"] == scene.id and header["scene_hash"] == scene.content_hash
    assert len(episodes) == expected_count and [e.index for e in episodes] == list(range(expected_count))
    starts = np.array([e.start[:2] for e in episodes])
    goals = np.array([e.goal for e in episodes])
    assert np.all(np.abs([e.start[2] for e in episodes]) <= np.pi)
    assert np.all(np.hypot(*(goals - starts).T) >= 1.0)
    points = np.vstack([starts, goals])
    # Clearance to obstacles and to the scene's edge, with half a pixel of tolerance (poses are pixel centres).
    to_edge = np.minimum.reduce(
        [points[:, 0], scene.width_m - points[:, 0], points[:, 1], scene.height_m - points[:, 1]]
    )
    clearance = np.minimum(shapely.distance(scene.footprint, shapely.points(points)), to_edge)
    worst = int(np.argmin(clearance))
    assert clearance[worst] >= ROBOT_RADIUS + 0.05 - HALF_PIXEL, f"point {points[worst]} clearance {clearance[worst]}"
    # One connected region: label the free cells of the robot-inflated grid and look every pose up.
    grid = rasterize(scene)
    free = (~reference_inflate(grid, ROBOT_RADIUS / 0.05)).astype(np.uint8)
    _, labels = cv2.connectedComponents(free, connectivity=8)
    rows = np.floor((scene.height_m - points[:, 1]) / 0.05).astype(int)
    cols = np.floor(points[:, 0] / 0.05).astype(int)
    found = labels[rows, cols]
    assert (found > 0).all(), "a start or goal lies on the inflated obstacles"
    assert len(set(found.tolist())) == 1, f"poses spread over regions {sorted(set(found.tolist()))}"


@pytest.mark.parametrize("scene_id", list("abcdefghijkl"))
def test_paper12_episodes_satisfy_design_section_5(scene_id: str) -> None:
    check_episodes(PAPER12 / "scenes" / scene_id, 100)


PROCEDURAL_SCENES = sorted((PROCEDURAL / "scenes").glob("*"))


def test_procedural_has_at_least_300_scenes() -> None:
    assert len(PROCEDURAL_SCENES) >= 300


@pytest.mark.parametrize("folder", PROCEDURAL_SCENES, ids=[p.name for p in PROCEDURAL_SCENES])
def test_procedural_episodes_satisfy_design_section_5(folder: Path) -> None:
    check_episodes(folder, 20)


def test_procedural_splits_are_the_declared_seed_ranges() -> None:
    suite = load_suite(PROCEDURAL)
    declared = {"train": [0, 200], "dev": [10_000, 10_050], "test": [20_000, 20_050]}
    assert suite.info["splits"] == declared and suite.info["episodes_per_scene"] == 20
    assert len(suite.scenes) >= 300
    for name, (start, stop) in declared.items():
        split = suite.split(name)
        assert sorted(s.spec.seed for s in split) == list(range(start, stop))
        assert {s.spec.family for s in split} == set(family_ids())
        for entry in split:
            scene = entry.scene()
            assert scene.seed == entry.spec.seed and scene.family == entry.spec.family and scene.id == entry.id
    assert sum(len(suite.split(n)) for n in declared) == len(suite.scenes)
    with pytest.raises(SuiteError, match="no split 'val'"):
        suite.split("val")


def test_procedural_spans_difficulty_levels_of_every_family() -> None:
    spec = get_suite_spec("procedural-v0")
    for family in family_ids():
        levels = {json.dumps(dict(s.overrides), sort_keys=True) for s in spec.scenes if s.family == family}
        assert len(levels) >= 3, family


def kinds(scene_id: str) -> set[str]:
    return {o.kind for o in load_scene(PAPER12 / "scenes" / scene_id).obstacles}


def test_paper12_scenes_have_the_character_of_the_paper() -> None:
    suite = load_suite(PAPER12)
    assert [s.id for s in suite.scenes] == list("abcdefghijkl")
    assert suite.info["episodes_per_scene"] == 100
    family = {s.id: s.scene().family for s in suite.scenes}
    # a: the training scene, medium boxes only.
    assert family["a"] == "clutter-v0" and kinds("a") == {"wall", "box"}
    boxes = [o for o in load_scene(PAPER12 / "scenes" / "a").obstacles if o.kind == "box"]
    assert len(boxes) >= 5 and all(0.3 <= min(o.size) and max(o.size) <= 1.2 for o in boxes)
    for scene_id in "hkl":
        assert "post" in kinds(scene_id), scene_id
    assert family["e"] == "corridors-v0"
    assert family["j"] == "open-v0"
    j = load_scene(PAPER12 / "scenes" / "j")
    covered = shapely.union_all([o.geometry for o in j.obstacles if o.kind != "wall"]).area
    assert covered / (j.width_m * j.height_m) < 0.05
    assert len(set(family.values())) >= 6


def test_loading_an_unbuilt_or_unknown_suite_says_how_to_build_it(tmp_path: Path) -> None:
    with pytest.raises(SuiteError, match="scenebench suite build paper12-v0"):
        load_suite("paper12-v0", root=tmp_path)
    with pytest.raises(SuiteError, match="did you mean 'procedural-v0'"):
        load_suite("procedurl-v0")
