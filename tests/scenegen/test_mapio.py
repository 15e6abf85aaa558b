"""Tests of scenegen.mapio against independent references: hand-computed grids, cv2.imread and yaml.safe_load."""

from __future__ import annotations

import math
import shutil
from pathlib import Path

import cv2
import numpy as np
import pytest
import yaml

from metrics.errors import ScenebenchError
from scenegen.errors import MapFormatError
from scenegen.mapio import OccupancyMap, load_map, resample, same_resolution, save_map

MAPS = Path(__file__).resolve().parents[2] / "data" / "maps"  # real map_server maps (README there)

YAML_KEYS = ["image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh", "mode"]


def write_pgm(path: Path, pixels: np.ndarray, maxval: int = 255) -> Path:
    """Write a binary (P5) 8-bit PGM by hand, independent of OpenCV."""
    pixels = np.asarray(pixels, dtype=np.uint8)
    h, w = pixels.shape
    path.write_bytes(f"P5\n# hand-built\n{w} {h}\n{maxval}\n".encode() + pixels.tobytes())
    return path


def write_yaml(path: Path, image: str | Path, /, **overrides: object) -> Path:
    doc: dict[str, object] = {
        "image": str(image),
        "resolution": 0.05,
        "origin": [0.0, 0.0, 0.0],
        "negate": 0,
        "occupied_thresh": 0.65,
        "free_thresh": 0.196,
    }
    for key, value in overrides.items():
        if value is None:
            doc.pop(key, None)
        else:
            doc[key] = value
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    return path


def random_grid(shape: tuple[int, int], seed: int = 0) -> np.ndarray:
    rng = np.random.default_rng(seed)
    return (rng.random(shape) < 0.3).astype(np.uint8)


# ---------------------------------------------------------------------------------------------------- save/load


def test_save_then_load_round_trips_grid_resolution_origin(tmp_path: Path) -> None:
    grid = random_grid((37, 53))
    png, yml = save_map(grid, tmp_path, stem="scene_a", resolution=0.1, origin=(-1.25, 3.5, 0.3))
    assert (png.name, yml.name) == ("scene_a.png", "scene_a.yaml")
    m = load_map(yml)
    np.testing.assert_array_equal(m.grid, grid)
    assert m.grid.dtype == np.uint8 and m.grid.shape == (37, 53)
    assert m.resolution == 0.1
    assert m.origin == (-1.25, 3.5, 0.3)
    assert m.unknown is None


def test_saved_png_pixels_are_0_occupied_254_free_row0_on_top(tmp_path: Path) -> None:
    grid = np.zeros((4, 6), dtype=np.uint8)
    grid[0, 5] = 1  # top-right corner
    png, _ = save_map(grid, tmp_path)
    img = cv2.imread(str(png), cv2.IMREAD_UNCHANGED)
    assert img.dtype == np.uint8 and img.shape == (4, 6)
    expected = np.full((4, 6), 254, dtype=np.uint8)
    expected[0, 5] = 0
    np.testing.assert_array_equal(img, expected)


def test_saved_files_are_byte_identical_when_written_twice(tmp_path: Path) -> None:
    grid = random_grid((64, 48), seed=3)
    a = save_map(grid, tmp_path / "a", resolution=0.05, origin=(0.1, -0.2, 0.0))
    first = [p.read_bytes() for p in a]
    b = save_map(grid.astype(bool), tmp_path / "b", resolution=0.05, origin=(0.1, -0.2, 0.0))
    again = save_map(grid, tmp_path / "a", resolution=0.05, origin=(0.1, -0.2, 0.0))
    assert [p.read_bytes() for p in b] == first
    assert [p.read_bytes() for p in again] == first
    assert sorted(p.name for p in (tmp_path / "a").iterdir()) == ["map.png", "map.yaml"]  # no temp files left


def test_saved_yaml_has_exactly_the_design_keys_and_values(tmp_path: Path) -> None:
    _, yml = save_map(np.zeros((3, 3), dtype=np.uint8), tmp_path)
    doc = yaml.safe_load(yml.read_text())
    assert list(doc) == YAML_KEYS
    assert doc == {
        "image": "map.png",
        "resolution": 0.05,
        "origin": [0.0, 0.0, 0.0],
        "negate": 0,
        "occupied_thresh": 0.65,
        "free_thresh": 0.196,
        "mode": "trinary",
    }
    assert all(isinstance(v, float) for v in doc["origin"])
    assert yml.read_text() == (
        "image: map.png\nresolution: 0.05\norigin: [0.0, 0.0, 0.0]\nnegate: 0\n"
        "occupied_thresh: 0.65\nfree_thresh: 0.196\nmode: trinary\n"
    )


def test_saved_yaml_floats_stay_floats_for_yaml_1_1(tmp_path: Path) -> None:
    _, yml = save_map(np.zeros((2, 2)), tmp_path, resolution=1e-5, origin=(1e20, -2.5e-7, 0.0))
    doc = yaml.safe_load(yml.read_text())
    assert doc["resolution"] == 1e-5 and isinstance(doc["resolution"], float)
    assert doc["origin"] == [1e20, -2.5e-7, 0.0]
    m = load_map(yml)
    assert m.resolution == 1e-5 and m.origin == (1e20, -2.5e-7, 0.0)


def test_scene_folder_with_map_yaml_loads(tmp_path: Path) -> None:
    grid = random_grid((10, 12), seed=1)
    save_map(grid, tmp_path / "scene_007")
    np.testing.assert_array_equal(load_map(tmp_path / "scene_007").grid, grid)
    np.testing.assert_array_equal(load_map(str(tmp_path / "scene_007")).grid, grid)


def test_bare_png_loads_with_map_server_defaults(tmp_path: Path) -> None:
    grid = random_grid((20, 30), seed=2)
    png, _ = save_map(grid, tmp_path, resolution=0.2, origin=(5.0, 5.0, 0.0))
    m = load_map(png)
    np.testing.assert_array_equal(m.grid, grid)
    assert m.resolution == 0.05 and m.origin == (0.0, 0.0, 0.0) and m.unknown is None


# ------------------------------------------------------------------------------------------------ real ROS maps


@pytest.mark.parametrize(
    ("name", "shape", "unknown_205"),
    [
        ("tb3_world", (384, 384), True),
        ("tb3_sandbox", (384, 384), True),
        # free_thresh 0.25 > p(205) = 50/255 = 0.196: map_server itself loads 205 as FREE in this map
        ("depot", (307, 604), False),
    ],
)
def test_real_maps_match_independent_reading(name: str, shape: tuple[int, int], unknown_205: bool) -> None:
    yml = MAPS / f"{name}.yaml"
    doc = yaml.safe_load(yml.read_text())
    img = cv2.imread(str(MAPS / doc["image"]), cv2.IMREAD_GRAYSCALE)
    assert set(np.unique(img).tolist()) == {0, 205, 254}

    m = load_map(yml)
    assert m.grid.shape == shape == m.shape == img.shape
    assert m.resolution == 0.05
    assert m.origin == tuple(float(v) for v in doc["origin"])
    assert m.width_m == pytest.approx(shape[1] * 0.05) and m.height_m == pytest.approx(shape[0] * 0.05)
    np.testing.assert_array_equal(m.grid, (img == 0).astype(np.uint8))  # 205 free by default
    assert not m.grid.flags.writeable
    with pytest.raises(ValueError):
        m.grid[0, 0] = 1

    occ = load_map(yml, unknown_as="occupied")
    if unknown_205:
        np.testing.assert_array_equal(m.unknown, img == 205)
        np.testing.assert_array_equal(occ.unknown, img == 205)
        np.testing.assert_array_equal(occ.grid, ((img == 0) | (img == 205)).astype(np.uint8))
    else:
        assert m.unknown is None
        np.testing.assert_array_equal(occ.grid, (img == 0).astype(np.uint8))


def test_real_bare_pgm_equals_its_yaml(tmp_path: Path) -> None:
    a = load_map(MAPS / "tb3_world.yaml")
    b = load_map(MAPS / "tb3_world.pgm")
    np.testing.assert_array_equal(a.grid, b.grid)
    np.testing.assert_array_equal(a.unknown, b.unknown)
    assert b.origin == (0.0, 0.0, 0.0) and b.resolution == 0.05


def test_mode_absent_equals_trinary(tmp_path: Path) -> None:
    shutil.copy(MAPS / "tb3_world.pgm", tmp_path / "w.pgm")
    absent = load_map(write_yaml(tmp_path / "absent.yaml", "w.pgm", origin=[-10.0, -10.0, 0.0]))
    for spelling in ("trinary", "Trinary", "TRINARY"):
        explicit = load_map(write_yaml(tmp_path / f"{spelling}.yaml", "w.pgm", mode=spelling))
        np.testing.assert_array_equal(absent.grid, explicit.grid)
        np.testing.assert_array_equal(absent.unknown, explicit.unknown)
    reference = load_map(MAPS / "tb3_world.yaml")  # that file has no mode key
    np.testing.assert_array_equal(absent.grid, reference.grid)
    assert absent.origin == reference.origin


def test_absolute_and_relative_image_paths(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    reference = load_map(MAPS / "depot.yaml")
    (tmp_path / "images").mkdir()
    (tmp_path / "cfg").mkdir()
    image = tmp_path / "images" / "depot_copy.pgm"
    shutil.copy(MAPS / "depot.pgm", image)
    absolute = write_yaml(tmp_path / "cfg" / "abs.yaml", image.resolve(), mode="trinary", free_thresh=0.25)
    relative = write_yaml(tmp_path / "cfg" / "rel.yaml", "../images/depot_copy.pgm", mode="trinary", free_thresh=0.25)
    monkeypatch.chdir(tmp_path / "images")  # relative paths resolve against the YAML, not the cwd
    for yml in (absolute, relative):
        m = load_map(yml)
        np.testing.assert_array_equal(m.grid, reference.grid)
        assert m.shape == (307, 604)


# -------------------------------------------------------------------------------------------- hand-built images


def test_hand_built_3x3_pgm_gives_known_grid(tmp_path: Path) -> None:
    # p = (255 - v) / 255; occupied_thresh 0.6 -> v <= 101 occupied; free_thresh 0.3 -> v >= 179 free
    values = np.array([[0, 101, 103], [150, 178, 179], [205, 254, 255]])
    # p:                1.0 .604 .596    .412 .302 .298    .196 .004 0.0
    write_pgm(tmp_path / "m.pgm", values)
    yml = write_yaml(tmp_path / "m.yaml", "m.pgm", occupied_thresh=0.6, free_thresh=0.3, resolution=0.25)
    expected_unknown = np.array([[0, 0, 1], [1, 1, 0], [0, 0, 0]], dtype=bool)
    m = load_map(yml)
    np.testing.assert_array_equal(m.grid, [[1, 1, 0], [0, 0, 0], [0, 0, 0]])
    np.testing.assert_array_equal(m.unknown, expected_unknown)
    assert m.resolution == 0.25
    np.testing.assert_array_equal(load_map(yml, unknown_as="occupied").grid, [[1, 1, 1], [1, 1, 0], [0, 0, 0]])


def test_negate_inverts(tmp_path: Path) -> None:
    values = np.array([[0, 255, 0, 255], [255, 255, 0, 0]])
    write_pgm(tmp_path / "m.pgm", values)
    plain = load_map(write_yaml(tmp_path / "plain.yaml", "m.pgm", negate=0))
    negated = load_map(write_yaml(tmp_path / "neg.yaml", "m.pgm", negate=1))
    as_bool = load_map(write_yaml(tmp_path / "negb.yaml", "m.pgm", negate=True))
    np.testing.assert_array_equal(plain.grid, (values == 0).astype(np.uint8))
    np.testing.assert_array_equal(negated.grid, 1 - plain.grid)
    np.testing.assert_array_equal(as_bool.grid, negated.grid)
    # with negate, p = v / 255: 205 -> 0.804 (occupied), 40 -> 0.157 (free), 100 -> 0.392 (unknown)
    write_pgm(tmp_path / "g.pgm", np.array([[205, 40, 100]]))
    g = load_map(write_yaml(tmp_path / "g.yaml", "g.pgm", negate=1))
    np.testing.assert_array_equal(g.grid, [[1, 0, 0]])
    np.testing.assert_array_equal(g.unknown, [[False, False, True]])


def test_pgm_maxval_scales_like_map_server(tmp_path: Path) -> None:
    # maxval 100: v = 50 -> shade 0.5 -> p 0.5 (unknown); v = 100 -> free; v = 10 -> p 0.9 (occupied)
    write_pgm(tmp_path / "m.pgm", np.array([[50, 100, 10]]), maxval=100)
    m = load_map(tmp_path / "m.pgm")
    np.testing.assert_array_equal(m.grid, [[0, 0, 1]])
    np.testing.assert_array_equal(m.unknown, [[True, False, False]])


def test_sixteen_bit_png_is_scaled(tmp_path: Path) -> None:
    img = np.array([[0, 65535, 32768]], dtype=np.uint16)
    cv2.imwrite(str(tmp_path / "m.png"), img)
    m = load_map(tmp_path / "m.png")
    np.testing.assert_array_equal(m.grid, [[1, 0, 0]])
    np.testing.assert_array_equal(m.unknown, [[False, False, True]])


def test_color_channels_are_averaged(tmp_path: Path) -> None:
    # BGR pixels; mean 85 -> p 0.667 (occupied), mean 170 -> p 0.333 (unknown), mean 255 -> free
    img = np.array([[[255, 0, 0], [0, 255, 255], [255, 255, 255]]], dtype=np.uint8)
    cv2.imwrite(str(tmp_path / "c.png"), img)
    m = load_map(write_yaml(tmp_path / "c.yaml", "c.png"))
    np.testing.assert_array_equal(m.grid, [[1, 0, 0]])
    np.testing.assert_array_equal(m.unknown, [[False, True, False]])


def test_alpha_trinary_averages_scale_marks_unknown(tmp_path: Path) -> None:
    # BGRA: white transparent, white opaque, black opaque, black transparent, mid grey 128 opaque
    img = np.array(
        [[[255, 255, 255, 0], [255, 255, 255, 255], [0, 0, 0, 255], [0, 0, 0, 0], [128, 128, 128, 255]]],
        dtype=np.uint8,
    )
    cv2.imwrite(str(tmp_path / "a.png"), img)
    # trinary: mean of R, G, B, A: 191.25 -> p .25 unknown; 255 free; 63.75 -> p .75 occupied; 0 occupied;
    # 159.75 -> p .373 unknown
    tri = load_map(write_yaml(tmp_path / "t.yaml", "a.png", mode="trinary"))
    np.testing.assert_array_equal(tri.grid, [[0, 0, 1, 1, 0]])
    np.testing.assert_array_equal(tri.unknown, [[True, False, False, False, True]])
    # scale: colour only; not fully opaque -> unknown; the graded band (p .498) is unknown too
    sc = load_map(write_yaml(tmp_path / "s.yaml", "a.png", mode="scale"))
    np.testing.assert_array_equal(sc.grid, [[0, 0, 1, 0, 0]])
    np.testing.assert_array_equal(sc.unknown, [[True, False, False, True, True]])


def test_scale_without_alpha_thresholds_like_trinary(tmp_path: Path) -> None:
    write_pgm(tmp_path / "m.pgm", np.array([[0, 128, 254, 205]]))
    tri = load_map(write_yaml(tmp_path / "t.yaml", "m.pgm"))
    sc = load_map(write_yaml(tmp_path / "s.yaml", "m.pgm", mode="scale"))
    np.testing.assert_array_equal(sc.grid, tri.grid)
    np.testing.assert_array_equal(sc.unknown, tri.unknown)
    np.testing.assert_array_equal(sc.unknown, [[False, True, False, True]])


def test_raw_mode_reads_values_as_percent(tmp_path: Path) -> None:
    # nav2 raw: value = occupancy percent, > 100 unknown; negate ignored. p = v / 100 vs thresholds 0.65 / 0.196
    values = np.array([[0, 19, 20, 50, 65, 66, 100, 101, 255]])
    write_pgm(tmp_path / "r.pgm", values)
    expected_grid = [[0, 0, 0, 0, 0, 1, 1, 0, 0]]
    expected_unknown = [[False, False, True, True, True, False, False, True, True]]
    for negate in (0, 1):
        m = load_map(write_yaml(tmp_path / f"r{negate}.yaml", "r.pgm", mode="raw", negate=negate))
        np.testing.assert_array_equal(m.grid, expected_grid)
        np.testing.assert_array_equal(m.unknown, expected_unknown)


def test_numbers_written_as_strings_are_accepted(tmp_path: Path) -> None:
    write_pgm(tmp_path / "m.pgm", np.array([[0, 254]]))
    yml = tmp_path / "m.yaml"
    yml.write_text(
        "image: m.pgm\nresolution: 5e-2\norigin: [-1, 2, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: '0.196'\n"
        "elevation_image: ignored.pgm\n"
    )
    m = load_map(yml)
    assert m.resolution == 0.05 and m.origin == (-1.0, 2.0, 0.0)
    np.testing.assert_array_equal(m.grid, [[1, 0]])


# ------------------------------------------------------------------------------------------------ OccupancyMap


def test_occupancy_map_is_read_only_copy_with_geometry() -> None:
    src = np.zeros((200, 100), dtype=np.int64)
    src[0, 0] = 1
    m = OccupancyMap(grid=src, resolution=0.05, origin=(0, 0, 0))
    src[0, 0] = 0
    assert m.grid[0, 0] == 1 and m.grid.dtype == np.uint8 and not m.grid.flags.writeable
    assert m.shape == (200, 100)
    assert m.width_m == pytest.approx(5.0) and m.height_m == pytest.approx(10.0)
    assert m.origin == (0.0, 0.0, 0.0) and all(isinstance(v, float) for v in m.origin)
    x, y = m.cell_centers()
    assert x.shape == y.shape == (200, 100)
    # DESIGN.md: x = (c + 0.5) * res, y = height_m - (r + 0.5) * res
    for r, c in [(0, 0), (199, 99), (17, 42)]:
        assert x[r, c] == pytest.approx((c + 0.5) * 0.05)
        assert y[r, c] == pytest.approx(10.0 - (r + 0.5) * 0.05)
    with pytest.raises(AttributeError):
        m.resolution = 1.0  # type: ignore[misc]


def test_cell_centers_apply_origin_offset_and_yaw() -> None:
    m = OccupancyMap(grid=np.zeros((2, 4), dtype=np.uint8), resolution=1.0, origin=(10.0, 20.0, 0.0))
    x, y = m.cell_centers()
    assert (x[1, 0], y[1, 0]) == (10.5, 20.5)  # lower-left cell
    rot = OccupancyMap(grid=np.zeros((2, 4), dtype=np.uint8), resolution=1.0, origin=(10.0, 20.0, math.pi / 2))
    xr, yr = rot.cell_centers()
    assert xr[1, 3] == pytest.approx(10.0 - 0.5) and yr[1, 3] == pytest.approx(20.0 + 3.5)


@pytest.mark.parametrize("origin", [(0.0, 0.0, 0.0), (-3.2, 1.7, 0.0), (10.0, 20.0, math.pi / 2), (0.4, -2.0, -0.7)])
@pytest.mark.parametrize("resolution", [0.05, 0.1, 0.15])
def test_world_to_cell_inverts_cell_centers_and_clamps_outside_points(origin, resolution) -> None:
    m = OccupancyMap(grid=np.zeros((23, 31), dtype=np.uint8), resolution=resolution, origin=origin)
    x, y = m.cell_centers()
    rng = np.random.default_rng(1)
    cells = [(0, 0), (22, 30), (0, 30), (22, 0), *zip(rng.integers(0, 23, 20), rng.integers(0, 31, 20), strict=True)]
    for r, c in cells:
        assert m.world_to_cell(x[r, c], y[r, c]) == (r, c)
        # a point a third of a cell from the centre, in the cell's own frame, stays in the cell
        yaw = origin[2]
        dx, dy = 0.33 * resolution, -0.33 * resolution
        assert m.world_to_cell(x[r, c] + math.cos(yaw) * dx - math.sin(yaw) * dy,
                               y[r, c] + math.sin(yaw) * dx + math.cos(yaw) * dy) == (r, c)  # fmt: skip
    far = 100.0
    corners = {m.world_to_cell(x[0, 0] + sx * far, y[0, 0] + sy * far) for sx in (-1, 1) for sy in (-1, 1)}
    assert corners <= {(0, 0), (0, 30), (22, 0), (22, 30)}


def test_resample_keeps_thin_walls_when_coarser_and_copies_cells_when_finer() -> None:
    grid = np.zeros((30, 30), dtype=np.uint8)
    grid[:, 14] = 1  # a one-pixel wall at 0.05 m/px, x in [0.70, 0.75) m
    grid[3, 3] = 1  # a single obstacle pixel
    m = OccupancyMap(grid, 0.05, (1.0, 2.0, 0.0))
    coarse = resample(m, 0.15)
    assert coarse.shape == (10, 10) and coarse.resolution == 0.15 and coarse.origin == m.origin
    # the wall lies in coarse column 4 ([0.60, 0.75) m) and the pixel in cell (1, 1): both survive, nothing else
    expected = np.zeros((10, 10), np.uint8)
    expected[:, 4] = 1
    expected[1, 1] = 1
    np.testing.assert_array_equal(coarse.grid, expected)
    # back to 0.05: every coarse cell becomes its 3 x 3 block (the centre of each fine cell lies in it)
    fine = resample(coarse, 0.05)
    np.testing.assert_array_equal(fine.grid, np.kron(expected, np.ones((3, 3), np.uint8)))
    assert resample(m, 0.05) is m
    # a non-integer ratio: 0.05 -> 0.07 m/px, each coarse cell is an obstacle iff it overlaps an obstacle pixel
    # (22 cells reach 1.54 m from the origin, past the 1.5 m map; rows are counted from the bottom, like y)
    odd = resample(m, 0.07)
    assert odd.shape == (22, 22)
    for r in range(22):
        for c in range(22):
            x0, x1, y0, y1 = c * 0.07, (c + 1) * 0.07, (21 - r) * 0.07, (22 - r) * 0.07  # from the origin, m
            cols = [k for k in range(30) if k * 0.05 < x1 - 1e-9 and (k + 1) * 0.05 > x0 + 1e-9]
            rows = [29 - k for k in range(30) if k * 0.05 < y1 - 1e-9 and (k + 1) * 0.05 > y0 + 1e-9]
            assert odd.grid[r, c] == int(grid[np.ix_(rows, cols)].any()), (r, c)
    # a world point keeps its obstacle: the wall pixel's centre is in an obstacle cell at every resolution
    wall_x, wall_y = m.cell_centers()[0][5, 14], m.cell_centers()[1][5, 14]
    assert all(resample(m, r).grid[resample(m, r).world_to_cell(wall_x, wall_y)] == 1 for r in (0.03, 0.07, 0.1, 0.2))
    with pytest.raises(MapFormatError, match="resolution"):
        resample(m, 0.0)
    with pytest.raises(MapFormatError, match=r"0\.05 and 0\.15 m/px"):
        same_resolution(m, coarse, "test")


def test_occupancy_map_rejects_bad_fields() -> None:
    with pytest.raises(MapFormatError, match="not binary"):
        OccupancyMap(grid=np.full((2, 2), 3), resolution=0.05, origin=(0, 0, 0))
    with pytest.raises(MapFormatError, match="resolution"):
        OccupancyMap(grid=np.zeros((2, 2)), resolution=0.0, origin=(0, 0, 0))
    with pytest.raises(MapFormatError, match="unknown mask"):
        OccupancyMap(grid=np.zeros((2, 2)), resolution=0.05, origin=(0, 0, 0), unknown=np.zeros((3, 3), bool))


# ------------------------------------------------------------------------------------------------------ errors


def test_error_is_value_error_and_scenebench_error() -> None:
    assert issubclass(MapFormatError, ValueError) and issubclass(MapFormatError, ScenebenchError)


def test_missing_yaml_names_path(tmp_path: Path) -> None:
    path = tmp_path / "nope.yaml"
    with pytest.raises(MapFormatError, match=r"nope\.yaml"):
        load_map(path)


def test_scene_folder_without_map_yaml(tmp_path: Path) -> None:
    with pytest.raises(MapFormatError, match=r"map\.yaml") as info:
        load_map(tmp_path)
    assert str(tmp_path) in str(info.value)


@pytest.mark.parametrize("text", ["image: [unclosed\nresolution: 0.05\n", "image: a.pgm\n  bad: : indent\n\t- x"])
def test_unparseable_yaml(tmp_path: Path, text: str) -> None:
    yml = tmp_path / "broken.yaml"
    yml.write_text(text)
    with pytest.raises(MapFormatError, match=r"broken\.yaml") as info:
        load_map(yml)
    assert "\n" not in str(info.value)


@pytest.mark.parametrize("text", ["", "- a\n- b\n", "just a string\n"])
def test_yaml_that_is_not_a_mapping(tmp_path: Path, text: str) -> None:
    yml = tmp_path / "odd.yaml"
    yml.write_text(text)
    with pytest.raises(MapFormatError, match=r"odd\.yaml"):
        load_map(yml)


@pytest.mark.parametrize("key", ["image", "resolution", "origin", "negate", "occupied_thresh", "free_thresh"])
def test_missing_required_key_is_named(tmp_path: Path, key: str) -> None:
    write_pgm(tmp_path / "m.pgm", np.zeros((2, 2)))
    yml = write_yaml(tmp_path / "m.yaml", "m.pgm", **{key: None})
    with pytest.raises(MapFormatError, match=f"missing required key '{key}'"):
        load_map(yml)


def test_missing_image_names_both_paths(tmp_path: Path) -> None:
    yml = write_yaml(tmp_path / "m.yaml", "gone.pgm")
    with pytest.raises(MapFormatError) as info:
        load_map(yml)
    message = str(info.value)
    assert str(yml) in message and str(tmp_path / "gone.pgm") in message


@pytest.mark.parametrize("content", [b"", b"this is not an image", b"P5\n10 10\n255\n\x00\x01", b"\x89PNG\r\n\x1a\n"])
def test_corrupt_image(tmp_path: Path, content: bytes) -> None:
    (tmp_path / "bad.pgm").write_bytes(content)
    yml = write_yaml(tmp_path / "m.yaml", "bad.pgm")
    with pytest.raises(MapFormatError, match=r"bad\.pgm"):
        load_map(yml)
    with pytest.raises(MapFormatError, match=r"bad\.pgm"):
        load_map(tmp_path / "bad.pgm")


@pytest.mark.parametrize("value", [0, -0.05, "abc", True, [0.05], ".nan"])
def test_bad_resolution(tmp_path: Path, value: object) -> None:
    write_pgm(tmp_path / "m.pgm", np.zeros((2, 2)))
    yml = write_yaml(tmp_path / "m.yaml", "m.pgm", resolution=value)
    if value == ".nan":
        yml.write_text(yml.read_text().replace("'.nan'", ".nan"))
    with pytest.raises(MapFormatError, match="resolution"):
        load_map(yml)


@pytest.mark.parametrize(
    ("occupied", "free"), [(0.65, 0.7), (0.5, 0.5), (1.2, 0.196), (0.65, -0.1), ("high", 0.196), (0.65, [0.1])]
)
def test_bad_thresholds(tmp_path: Path, occupied: object, free: object) -> None:
    write_pgm(tmp_path / "m.pgm", np.zeros((2, 2)))
    yml = write_yaml(tmp_path / "m.yaml", "m.pgm", occupied_thresh=occupied, free_thresh=free)
    with pytest.raises(MapFormatError, match="thresh"):
        load_map(yml)


@pytest.mark.parametrize("mode", ["probabilistic", 3, ""])
def test_unknown_mode(tmp_path: Path, mode: object) -> None:
    write_pgm(tmp_path / "m.pgm", np.zeros((2, 2)))
    yml = write_yaml(tmp_path / "m.yaml", "m.pgm", mode=mode)
    with pytest.raises(MapFormatError, match=f"unknown mode {mode!r}"):
        load_map(yml)


@pytest.mark.parametrize(("key", "value"), [("origin", [0.0, 0.0]), ("origin", "0 0 0"), ("negate", 2)])
def test_bad_origin_or_negate(tmp_path: Path, key: str, value: object) -> None:
    write_pgm(tmp_path / "m.pgm", np.zeros((2, 2)))
    yml = write_yaml(tmp_path / "m.yaml", "m.pgm", **{key: value})
    with pytest.raises(MapFormatError, match=key):
        load_map(yml)


def test_bad_unknown_as(tmp_path: Path) -> None:
    png, _ = save_map(np.zeros((2, 2)), tmp_path)
    with pytest.raises(MapFormatError, match="unknown_as"):
        load_map(png, unknown_as="maybe")  # type: ignore[arg-type]


@pytest.mark.parametrize(
    ("grid", "fragment"),
    [
        (np.array([[0, 1], [2, 0]]), "holds 2"),
        (np.array([[0.0, 0.5]]), "holds 0.5"),
        (np.array([[0.0, np.nan]]), "not binary"),
        (np.array([["a", "b"]]), "dtype"),
        (np.zeros((2, 2, 2)), "2-D"),
        (np.zeros((0, 3)), "2-D"),
    ],
)
def test_save_rejects_non_binary_grid(tmp_path: Path, grid: np.ndarray, fragment: str) -> None:
    with pytest.raises(MapFormatError, match=fragment):
        save_map(grid, tmp_path / "out")
    assert not (tmp_path / "out").exists()


def test_save_rejects_bad_stem_resolution_origin(tmp_path: Path) -> None:
    grid = np.zeros((2, 2), dtype=np.uint8)
    with pytest.raises(MapFormatError, match="stem"):
        save_map(grid, tmp_path, stem="a/b")
    with pytest.raises(MapFormatError, match="resolution"):
        save_map(grid, tmp_path, resolution=-1.0)
    with pytest.raises(MapFormatError, match="origin"):
        save_map(grid, tmp_path, origin=(0.0, 0.0))


def test_save_to_unwritable_folder_names_it(tmp_path: Path) -> None:
    blocker = tmp_path / "a_file"
    blocker.write_text("not a folder")
    with pytest.raises(MapFormatError, match="a_file"):
        save_map(np.zeros((2, 2)), blocker / "sub")
    with pytest.raises(MapFormatError, match="a_file"):
        save_map(np.zeros((2, 2)), blocker)
