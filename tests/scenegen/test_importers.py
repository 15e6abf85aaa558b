"""Importers (issue 21): SDF worlds against hand-computed poses, occupancy maps round-tripped through the rasteriser,
and all 300 BARN worlds built with ``scenebench suite build barn-v0`` and checked against their own files."""

from __future__ import annotations

import json
import math
import re
import tarfile
from pathlib import Path

import numpy as np
import pytest

import scenebench_cli
from scenegen.errors import ImportFormatError, MapFormatError
from scenegen.export import load_scene
from scenegen.importers import grid_rectangles, import_map, import_sdf, occupancy_scene
from scenegen.importers.barn import BARN_SPLITS, barn_path_length
from scenegen.mapio import load_map
from scenegen.occupancy import OccupancyMap
from scenegen.raster import rasterize
from scenegen.suites import load_suite

REPO = Path(__file__).resolve().parents[2]
BARN_ARCHIVE = REPO / "data" / "barn" / "barn300.tar.xz"
MAPS = REPO / "data" / "maps"


def world(models: str) -> str:
    return f"<?xml version='1.0'?>\n<sdf version='1.6'><world name='default'>{models}</world></sdf>\n"


GROUND = (
    "<model name='ground_plane'><static>1</static><link name='link'><collision name='c'><geometry><plane>"
    "<normal>0 0 1</normal><size>100 100</size></plane></geometry></collision></link></model>"
)


def box_model(name: str, pose: str, link_pose: str, size: str) -> str:
    return (
        f"<model name='{name}'><static>1</static><pose>{pose}</pose><link name='l'><pose>{link_pose}</pose>"
        f"<collision name='c'><geometry><box><size>{size}</size></box></geometry></collision>"
        "<visual name='v'><geometry><sphere><radius>9</radius></sphere></geometry></visual></link></model>"
    )


# ------------------------------------------------------------------------------------------------------- SDF
def test_sdf_poses_compose_model_then_link_and_shapes_keep_their_primitives(tmp_path: Path) -> None:
    # Model at (1, 2) turned +90 degrees; its link 0.5 m ahead along the model's x, i.e. +y in the world:
    # the box centre is (1, 2.5) with yaw pi/2 + 0.25. A nested model inherits its parent's pose.
    nested = (
        "<model name='outer'><static>1</static><pose>3 3 0 0 0 0</pose>"
        "<model name='inner'><static>1</static><pose>1 0 0 0 0 0</pose><link name='l'><collision name='c'>"
        "<pose>0 0 0.25 0 0 0</pose><geometry><cylinder><radius>0.2</radius><length>1</length></cylinder>"
        "</geometry></collision></link></model></model>"
    )
    path = tmp_path / "w.world"
    path.write_text(world(GROUND + box_model("b", "1 2 0 0 0 1.5707963267948966", "0.5 0 0.3 0 0 0.25", "2 1 0.6")
                          + nested))  # fmt: skip
    imported = import_sdf(path, bounds=(0.0, 0.0, 6.0, 5.0))
    box, cylinder = imported.scene.obstacles
    assert box.kind == "box" and box.center == pytest.approx((1.0, 2.5))
    assert box.size == (2.0, 1.0) and box.yaw == pytest.approx(math.pi / 2 + 0.25)
    assert box.height == pytest.approx(0.3 + 0.3)  # centre z 0.3 plus half the 0.6 m height
    assert cylinder.kind == "cylinder" and cylinder.center == pytest.approx((4.0, 3.0)) and cylinder.radius == 0.2
    assert cylinder.height == pytest.approx(0.75)
    assert imported.origin == (0.0, 0.0) and imported.scene.width_m == 6.0


def test_sdf_bounds_shift_the_world_into_the_scene_frame(tmp_path: Path) -> None:
    path = tmp_path / "w.world"
    path.write_text(world(box_model("b", "-3 -1 0 0 0 0", "0 0 0.5 0 0 0", "1 1 1")))
    imported = import_sdf(path)  # default bounds: the box itself, (-3.5, -1.5) .. (-2.5, -0.5)
    assert imported.origin == (-3.5, -1.5)
    assert imported.scene.obstacles[0].center == pytest.approx((0.5, 0.5))
    assert imported.to_scene(-3.0, -1.0) == pytest.approx((0.5, 0.5))
    assert (imported.scene.width_m, imported.scene.height_m) == (1.0, 1.0)


@pytest.mark.parametrize(
    ("models", "named"),
    [
        (box_model("tilted", "0 0 0 0.3 0 0", "0 0 0 0 0 0", "1 1 1"), "tilted"),
        (box_model("sunk", "0 0 -2 0 0 0", "0 0 0 0 0 0", "1 1 1"), "below the floor"),
        (box_model("framed", "0 0 0 0 0 0", "0 0 0 0 0 0", "1 1 1").replace("<pose>", "<pose frame='x'>", 1), "frame"),
        (box_model("bad", "0 0 zero 0 0 0", "0 0 0 0 0 0", "1 1 1"), "6 finite numbers"),
        ("<model name='ball'><static>1</static><link name='l'><collision name='c'><geometry><sphere><radius>1"
         "</radius></sphere></geometry></collision></link></model>", "<sphere>"),
        ("", "no obstacles"),
    ],
)  # fmt: skip
def test_sdf_refuses_what_a_scene_cannot_hold_in_one_line(tmp_path: Path, models: str, named: str) -> None:
    path = tmp_path / "w.world"
    path.write_text(world(models))
    with pytest.raises(ImportFormatError) as err:
        import_sdf(path)
    assert named in str(err.value) and "\n" not in str(err.value)


def test_import_sdf_cli_writes_a_scene_folder(tmp_path: Path, capsys) -> None:
    path = tmp_path / "w.world"
    path.write_text(world(GROUND + box_model("b", "2 2 0 0 0 0", "0 0 0.5 0 0 0", "1 2 1")))
    out = tmp_path / "scene"
    assert scenebench_cli.main(["import", "sdf", str(path), "--out", str(out), "--bounds", "0,0,4,4"]) == 0
    scene = load_scene(out)
    grid = load_map(out / "map.yaml").grid
    assert scene.id == "w" and grid.shape == (80, 80)
    # The 1 x 2 m box centred at (2, 2) covers columns 30..49 and rows 20..59 exactly (pixel centres inside).
    expected = np.zeros((80, 80), np.uint8)
    expected[20:60, 30:50] = 1
    np.testing.assert_array_equal(grid, expected)


# ------------------------------------------------------------------------------------------------------- maps
@pytest.mark.parametrize("seed", range(5))
def test_grid_rectangles_are_disjoint_and_cover_exactly_the_occupied_cells(seed: int) -> None:
    grid = (np.random.default_rng(seed).random((37, 53)) < 0.3).astype(np.uint8)
    count = np.zeros(grid.shape, int)
    for r0, c0, r1, c1 in grid_rectangles(grid):
        assert r1 > r0 and c1 > c0
        count[r0:r1, c0:c1] += 1
    np.testing.assert_array_equal(count, grid)


@pytest.mark.parametrize("name", ["tb3_world", "tb3_sandbox", "depot"])
def test_a_real_map_becomes_boxes_that_rasterise_back_to_its_grid(name: str) -> None:
    occupancy = load_map(MAPS / f"{name}.yaml")
    imported = import_map(MAPS / f"{name}.yaml")
    scene = imported.scene
    unknown = occupancy.unknown if occupancy.unknown is not None else np.zeros(occupancy.shape, bool)
    expected = occupancy.grid.astype(bool) | unknown  # unknown cells become obstacles by default
    np.testing.assert_array_equal(rasterize(scene, occupancy.resolution).astype(bool), expected)
    assert imported.origin == occupancy.origin[:2]
    # Straight walls merge into long boxes: far fewer boxes than cells, even for depot's thin, ragged walls.
    assert len(scene.obstacles) < expected.sum() / 4
    free = import_map(MAPS / f"{name}.yaml", unknown_as="free").scene
    np.testing.assert_array_equal(rasterize(free, occupancy.resolution), occupancy.grid)


def test_a_map_at_another_resolution_keeps_it() -> None:
    grid = np.zeros((30, 40), np.uint8)
    grid[10:20, 5:8] = 1
    scene = occupancy_scene(OccupancyMap(grid, 0.1, (1.0, 2.0, 0.0)), "coarse").scene
    assert (scene.width_m, scene.height_m) == pytest.approx((4.0, 3.0)) and scene.params["resolution"] == 0.1
    np.testing.assert_array_equal(rasterize(scene, 0.1), grid)


def test_map_importer_refuses_rotated_and_fully_occupied_maps() -> None:
    with pytest.raises(ImportFormatError, match="yaw"):
        occupancy_scene(OccupancyMap(np.zeros((4, 4), np.uint8), 0.05, (0.0, 0.0, 0.3)), "r")
    with pytest.raises(ImportFormatError, match="no free cell"):
        occupancy_scene(OccupancyMap(np.ones((4, 4), np.uint8), 0.05, (0.0, 0.0, 0.0)), "full")


def test_non_square_pixels_are_refused_naming_the_resolution(tmp_path: Path) -> None:
    (tmp_path / "m.yaml").write_text("image: m.pgm\nresolution: [0.05, 0.1]\norigin: [0, 0, 0]\nnegate: 0\n"
                                     "occupied_thresh: 0.65\nfree_thresh: 0.196\n")  # fmt: skip
    with pytest.raises(MapFormatError, match=re.escape("[0.05, 0.1]")):
        import_map(tmp_path / "m.yaml")


def test_real_maps_suite_runs_at_the_maps_own_resolution(tmp_path: Path) -> None:
    assert scenebench_cli.main(["suite", "build", "real-maps-v0", "--root", str(tmp_path)]) == 0
    suite = load_suite(tmp_path / "real-maps-v0")
    assert [s.id for s in suite.scenes] == ["tb3_world", "tb3_sandbox", "depot"]
    for entry in suite.scenes:
        source = load_map(MAPS / f"{entry.id}.yaml")
        occupancy = entry.map()
        assert occupancy.resolution == source.resolution and occupancy.shape == source.shape
        assert len(entry.episodes()) == 20


# ------------------------------------------------------------------------------------------------------- BARN
def _barn_files() -> dict[int, tuple[str, np.ndarray]]:
    """World text and path of every BARN world, read straight from the archive (the reference)."""
    import io

    texts: dict[int, str] = {}
    paths: dict[int, np.ndarray] = {}
    with tarfile.open(BARN_ARCHIVE) as tar:
        for member in tar:
            if m := re.search(r"world_(\d+)\.world$", member.name):
                texts[int(m.group(1))] = tar.extractfile(member).read().decode()
            elif m := re.search(r"path_(\d+)\.npy$", member.name):
                paths[int(m.group(1))] = np.load(io.BytesIO(tar.extractfile(member).read()))
    return {i: (texts[i], paths[i]) for i in texts}


@pytest.fixture(scope="module")
def barn_suite(tmp_path_factory: pytest.TempPathFactory) -> Path:
    root = tmp_path_factory.mktemp("suites")
    unpacked = tmp_path_factory.mktemp("barn")
    with tarfile.open(BARN_ARCHIVE) as tar:
        tar.extractall(unpacked, filter="data")
    assert scenebench_cli.main(["suite", "build", "barn-v0", "--root", str(root), "--from", str(unpacked)]) == 0
    return root / "barn-v0"


def test_barn_suite_holds_every_world_with_its_own_cylinders_and_free_path(barn_suite: Path) -> None:
    suite = load_suite(barn_suite)
    files = _barn_files()
    assert len(suite.scenes) == len(files) == 300
    assert suite.protocol.success_radius_m == 1.0 and suite.protocol.time_limit_s == 100.0
    for index, (text, path) in sorted(files.items()):
        entry = suite.scene(f"world_{index:03d}")
        scene = entry.scene()
        ox, oy = scene.params["world_origin"]
        # Reference: the file's cylinders by regular expression, from the model definitions (not the <state> copy).
        defined = text.split("<state")[0]
        poses = re.findall(r"<model name='unit_cylinder_\d+'>\s*<static>1</static>\s*<pose frame=''>([^<]*)</pose>",
                           defined)  # fmt: skip
        radii = re.findall(r"<collision name='collision'>\s*<geometry>\s*<cylinder>\s*<radius>([^<]*)</radius>",
                           defined)  # fmt: skip
        expected = sorted((round(float(p.split()[0]) - ox, 9), round(float(p.split()[1]) - oy, 9)) for p in poses)
        got = sorted((round(o.center[0], 9), round(o.center[1], 9)) for o in scene.obstacles)
        assert got == expected, index
        assert {o.radius for o in scene.obstacles} == {float(r) for r in radii} == {0.075}
        # BARN's path cells are free in the imported scene's grid (cell (r, c) sits at lattice point (r, c + 34)).
        grid, res = entry.map().grid, entry.map().resolution
        xs = -4.425 + 0.15 * path[:, 0] - ox
        ys = 0.075 + 0.15 * (path[:, 1] + 34) - oy
        rows = np.floor((scene.height_m - ys) / res).astype(int)
        cols = np.floor(xs / res).astype(int)
        assert not grid[rows, cols].any(), index
        barn = json.loads((entry.path / "barn.json").read_text())
        assert barn["path"] == path.tolist() and barn["split"] == entry.spec.split
        # BARN's 30 x 30 grid: every cylinder of the field is an occupied cell, and the path avoids the grid.
        barn_grid = np.array([[int(v) for v in row] for row in barn["grid"]])
        assert not barn_grid[path[:, 0], path[:, 1]].any(), index
        (episode,) = entry.episodes()
        assert episode.start == pytest.approx((-2.0 - ox, 3.0 - oy, 1.57)) and episode.goal == pytest.approx(
            (-2.0 - ox, 13.0 - oy)
        )


def test_barn_splits_are_the_challenges_and_partition_the_300_worlds(barn_suite: Path) -> None:
    suite = load_suite(barn_suite)
    sizes = {name: len(suite.split(name)) for name in ("train", "validation", "test")}
    assert sizes == {"train": 250, "validation": 10, "test": 40}
    assert sorted(int(s.id[6:]) for s in suite.split("test")) == sorted(BARN_SPLITS["test"])
    assert 250 in BARN_SPLITS["test"] and 227 in BARN_SPLITS["validation"]


def test_barn_path_length_follows_the_challenges_coordinates() -> None:
    # run.py: start (-2, 3), cells at (0.15 r - 4.575, 0.15 c + 5.075), goal (-2, 13).
    path = np.array([[15, 0], [15, 29]])
    a, b = (15 * 0.15 - 4.575, 5.075), (15 * 0.15 - 4.575, 29 * 0.15 + 5.075)
    expected = math.dist((-2, 3), a) + math.dist(a, b) + math.dist(b, (-2, 13))
    assert barn_path_length(path) == pytest.approx(expected)
