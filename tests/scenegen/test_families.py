"""Generator families and their registry: determinism, navigability, bounded rejection and typed configs."""

from __future__ import annotations

import dataclasses
import itertools
import re
from pathlib import Path

import numpy as np
import pytest
import shapely

from metrics.errors import ScenebenchError
from scenegen.episodes import sample_episodes
from scenegen.errors import ConfigError, SceneGenerationError
from scenegen.export import export_scene
from scenegen.families import GENERATOR_VERSION, Family, family_ids, generate_scene, get_family, make_config
from scenegen.families.base import FamilyConfig
from scenegen.families.cellular import automaton, merge_rectangles
from scenegen.families.maze import carve
from scenegen.navigability import navigability
from scenegen.raster import rasterize
from scenegen.scene import RECT_KINDS
from tests.scenegen.conftest import folder_bytes

FAMILIES = family_ids()
REQUIRED = ["open", "clutter", "small-obstacles", "rooms", "corridors", "maze", "cellular", "mixed"]


def test_every_required_family_is_registered_with_a_versioned_id() -> None:
    assert {f.rsplit("-v", 1)[0] for f in FAMILIES} >= set(REQUIRED)
    for family in FAMILIES:
        assert re.fullmatch(r"[a-z]+(-[a-z]+)*-v\d+", family)


@pytest.mark.parametrize("family", FAMILIES)
def test_family_config_is_a_frozen_dataclass_with_defaults(family: str) -> None:
    cfg = make_config(family)
    assert isinstance(cfg, FamilyConfig) and type(cfg) is get_family(family).config_type
    with pytest.raises(dataclasses.FrozenInstanceError):
        cfg.max_tries = 5  # type: ignore[misc]


@pytest.mark.parametrize("family", FAMILIES)
def test_same_seed_gives_byte_identical_folder(family: str, tmp_path: Path) -> None:
    first = export_scene(generate_scene(family, seed=11), tmp_path / "one")
    second = export_scene(generate_scene(family, seed=11), tmp_path / "two")
    files = folder_bytes(first)
    assert {"scene.json", "map.png", "map.yaml", "scene.urdf"} <= set(files)
    assert files == folder_bytes(second)
    if any(o.kind == "polygon" for o in generate_scene(family, seed=11).obstacles):
        assert any(name.startswith("meshes/") for name in files)


@pytest.mark.parametrize("family", FAMILIES)
def test_different_seeds_give_different_scenes(family: str, tmp_path: Path) -> None:
    a, b = generate_scene(family, seed=11), generate_scene(family, seed=12)
    assert a.obstacles != b.obstacles and a.content_hash != b.content_hash
    files_a = folder_bytes(export_scene(a, tmp_path / "a"))
    files_b = folder_bytes(export_scene(b, tmp_path / "b"))
    assert files_a["map.png"] != files_b["map.png"]
    assert files_a["scene.urdf"] != files_b["scene.urdf"]


@pytest.mark.parametrize("family", FAMILIES)
def test_generated_scene_carries_seed_parameters_version_and_hash(family: str) -> None:
    cfg = make_config(family)
    scene = generate_scene(family, cfg, seed=5)
    assert (scene.family, scene.seed, scene.id) == (family, 5, f"{family}-s5")
    assert scene.generator_version == GENERATOR_VERSION
    assert dict(scene.params) == dataclasses.asdict(cfg)  # read-only: tuples stay tuples
    assert re.fullmatch(r"[0-9a-f]{16}", scene.content_hash)
    assert generate_scene(family, {}, seed=5) == scene == generate_scene(family.rsplit("-v", 1)[0], None, seed=5)


@pytest.mark.parametrize("block", range(4))
@pytest.mark.parametrize("family", FAMILIES)
def test_navigability_holds_for_200_seeds(family: str, block: int) -> None:
    """Seeds 0..199 of every family, in four blocks of 50 so that the two test workers share the load."""
    cfg = make_config(family)
    for seed in range(50 * block, 50 * block + 50):
        scene = generate_scene(family, cfg, seed=seed)
        nav = navigability(rasterize(scene), cfg.robot_radius)
        assert nav.free_cells > 0 and nav.share >= cfg.min_free_share, f"seed {seed}: share {nav.share:.3f}"


@pytest.mark.parametrize("family", FAMILIES)
def test_episodes_can_be_sampled_in_generated_scenes(family: str) -> None:
    cfg = make_config(family)
    for seed in range(0, 200, 40):
        scene = generate_scene(family, cfg, seed=seed)
        episodes = sample_episodes(rasterize(scene), 20, np.random.default_rng([seed, 1]), robot_radius=0.15)
        assert [e.index for e in episodes] == list(range(20))
        starts = shapely.points([e.start[:2] for e in episodes])
        goals = shapely.points([e.goal for e in episodes])
        assert (shapely.distance(starts, goals) >= 1.0).all()
        # Half a pixel of slack: starts and goals are pixel centres.
        assert (shapely.distance(scene.footprint, starts) >= 0.2 - 0.025).all()
        assert (shapely.distance(scene.footprint, goals) >= 0.2 - 0.025).all()


@pytest.mark.parametrize("family", FAMILIES)
def test_obstacles_lie_inside_the_scene_with_walls_on_its_edges(family: str) -> None:
    scene = generate_scene(family, seed=2)
    bounds = shapely.box(0, 0, scene.width_m, scene.height_m)
    assert all(bounds.buffer(1e-9).covers(o.geometry) for o in scene.obstacles)
    edge_walls = [o for o in scene.obstacles[:4] if o.kind == "wall"]
    assert len(edge_walls) == 4
    ring = bounds.difference(shapely.box(0.1, 0.1, scene.width_m - 0.1, scene.height_m - 0.1))
    assert shapely.union_all([o.geometry for o in edge_walls]).symmetric_difference(ring).area < 1e-9


@pytest.mark.parametrize("family", FAMILIES)
def test_walls_false_leaves_the_scene_edges_open(family: str) -> None:
    scene = generate_scene(family, {"walls": "false"}, seed=2)
    assert scene.params["walls"] is False
    edge = shapely.box(0, 0, scene.width_m, scene.height_m).exterior.buffer(0.02)
    assert not any(o.kind == "wall" and o.geometry.intersection(edge).area > 0.05 for o in scene.obstacles)


@pytest.mark.parametrize("seed", range(5))
def test_impossible_config_raises_scene_generation_error_naming_family_parameters_and_tries(seed: int) -> None:
    # A 60 % cellular fill with no smoothing always leaves pockets, so no draw puts all free space in one region.
    overrides = {"fill": "0.6", "smoothing": "0", "min_free_share": "1.0", "max_tries": "2"}
    with pytest.raises(SceneGenerationError) as info:
        generate_scene("cellular", overrides, seed=seed)
    message = str(info.value)
    assert "cellular-v0" in message
    assert "'fill': 0.6" in message and "'smoothing': 0" in message and "'min_free_share': 1.0" in message
    assert "2 tries" in message and f"seed {seed}" in message
    assert isinstance(info.value, ScenebenchError)


def test_unknown_family_suggests_the_nearest() -> None:
    with pytest.raises(ConfigError, match=r"unknown scene family 'clutr'.*did you mean 'clutter") as info:
        get_family("clutr")
    for family in FAMILIES:
        assert family in str(info.value)
    with pytest.raises(ConfigError, match=r"did you mean 'maze"):
        generate_scene("maize-v0")


def test_bare_name_resolves_to_the_newest_version(monkeypatch: pytest.MonkeyPatch) -> None:
    from metrics.registry import RegistryEntry
    from scenegen.families import FAMILIES

    assert get_family("clutter").id == "clutter-v0"
    base = get_family("clutter-v0")
    # Versions compare as numbers: v10 is newer than v2.
    for version in ("clutter-v2", "clutter-v10"):
        family = Family(version, base.config_type, base.build, "test")
        monkeypatch.setitem(FAMILIES._entries, version, RegistryEntry(version, family))  # removed after the test
    assert get_family("clutter").id == "clutter-v10"
    assert get_family("clutter-v2").id == "clutter-v2"


def test_unknown_config_key_is_named_with_the_valid_keys() -> None:
    with pytest.raises(ConfigError, match=r"'densty'.*clutter-v0.*'density'"):
        make_config("clutter", {"densty": 0.2})
    with pytest.raises(ConfigError, match="'densty'"):
        generate_scene("clutter-v0", {"densty": "0.2"})


def test_string_overrides_are_parsed_by_the_field_type() -> None:
    cfg = make_config(
        "clutter", {"box_size": "0.3,1.0", "walls": "false", "density": "0.2", "max_tries": "7", "min_gap": "1"}
    )
    assert cfg.box_size == (0.3, 1.0) and all(type(v) is float for v in cfg.box_size)
    assert cfg.walls is False and cfg.density == 0.2 and cfg.max_tries == 7 and type(cfg.max_tries) is int
    assert type(cfg.min_gap) is float
    assert make_config("clutter", {"walls": "True"}).walls is True
    assert make_config("maze", {"cells": 4.0}).cells == 4


@pytest.mark.parametrize(
    ("key", "value"),
    [
        ("density", "abc"),
        ("density", True),
        ("max_tries", "2.5"),
        ("max_tries", 2.5),
        ("walls", "maybe"),
        ("walls", 1.5),
        ("box_size", "0.3"),
        ("box_size", "0.3,1.0,2.0"),
        ("box_size", "a,b"),
    ],
)
def test_ill_typed_override_is_rejected_naming_the_key(key: str, value: object) -> None:
    with pytest.raises(ConfigError, match=f"'{key}'"):
        make_config("clutter", {key: value})


@pytest.mark.parametrize(
    ("family", "key", "value"),
    [
        ("clutter", "width_m", "-5"),
        ("open", "height_m", "-10"),
        ("clutter", "box_size", "-0.3,1.0"),
        ("clutter", "box_size", "1.0,0.3"),
        ("clutter", "density", "-0.1"),
        ("small-obstacles", "n_posts", "-1"),
        ("corridors", "width", "0.2"),
        ("rooms", "door_width", "0.3"),
        ("clutter", "max_tries", "0"),
        ("cellular", "fill", "nan"),
        ("maze", "cells", "100"),
    ],
)
def test_out_of_range_override_is_rejected_naming_the_field(family: str, key: str, value: str) -> None:
    with pytest.raises(ConfigError, match=key):
        make_config(family, {key: value})


def test_config_of_another_family_and_bad_seed_are_rejected() -> None:
    with pytest.raises(ConfigError, match="MazeConfig"):
        generate_scene("clutter-v0", make_config("maze-v0"))
    for seed in (-1, 1.5, True):
        with pytest.raises(ConfigError, match="seed"):
            generate_scene("open-v0", seed=seed)  # type: ignore[arg-type]


def naive_automaton_pass(cells: np.ndarray) -> np.ndarray:
    """One BARN pass written out cell by cell: fill with >= 5 of 8 filled neighbours, clear with <= 1."""
    rows, cols = cells.shape
    out = cells.copy()
    for r, c in itertools.product(range(rows), range(cols)):
        n = sum(
            int(cells[r + dr, c + dc])
            for dr, dc in itertools.product((-1, 0, 1), repeat=2)
            if (dr, dc) != (0, 0) and 0 <= r + dr < rows and 0 <= c + dc < cols
        )
        out[r, c] = 1 if n >= 5 else 0 if n <= 1 else cells[r, c]
    return out


@pytest.mark.parametrize("passes", [0, 1, 3])
def test_cellular_automaton_follows_the_barn_rule(passes: int) -> None:
    start = (np.random.default_rng(9).random((23, 31)) < 0.4).astype(np.uint8)
    expected = start
    for _ in range(passes):
        expected = naive_automaton_pass(expected)
    np.testing.assert_array_equal(automaton((23, 31), 0.4, passes, np.random.default_rng(9)), expected)


def test_merged_rectangles_cover_the_filled_cells_exactly_once() -> None:
    cells = automaton((30, 30), 0.35, 2, np.random.default_rng(4))
    cover = np.zeros(cells.shape, int)
    for r0, c0, r1, c1 in merge_rectangles(cells):
        cover[r0:r1, c0:c1] += 1
    np.testing.assert_array_equal(cover, cells.astype(int))


@pytest.mark.parametrize("n", [2, 5, 8])
def test_maze_without_loops_is_a_spanning_tree(n: int) -> None:
    east, north = carve(n, np.random.default_rng(n), loop_share=0.0)
    openings = [((r, c), (r, c + 1)) for r in range(n) for c in range(n - 1) if not east[r, c]]
    openings += [((r, c), (r + 1, c)) for r in range(n - 1) for c in range(n) if not north[r, c]]
    assert len(openings) == n * n - 1
    reached, frontier = {(0, 0)}, [(0, 0)]
    while frontier:
        cell = frontier.pop()
        for a, b in openings:
            for x, y in ((a, b), (b, a)):
                if x == cell and y not in reached:
                    reached.add(y)
                    frontier.append(y)
    assert len(reached) == n * n
    assert east[:, -1].all() and north[-1, :].all()


def non_structural(scene):
    return [o for o in scene.obstacles if o.kind != "wall"]


def test_clutter_keeps_min_gap_between_obstacles() -> None:
    cfg = make_config("clutter", {"density": "0.1", "min_gap": "0.6"})
    scene = generate_scene("clutter", cfg, seed=1)
    items = non_structural(scene)
    assert {o.kind for o in items} <= {"box", "cylinder"} and len(items) > 10
    for a, b in itertools.combinations(items, 2):
        assert a.geometry.distance(b.geometry) >= 0.6 - 1e-9


@pytest.mark.parametrize(("density", "min_gap"), [(0.06, 0.5), (0.1, 0.5), (0.12, 0.4)])
def test_clutter_reaches_its_target_density(density: float, min_gap: float) -> None:
    """``density`` is the share of the inner area covered; it must take effect (within 10 %); 0.12 at a 0.4 m gap
    is what paper12 ``g`` and procedural's hard level ask for."""
    for seed in range(3):
        scene = generate_scene("clutter", {"density": density, "min_gap": min_gap}, seed=seed)
        covered = shapely.union_all([o.geometry for o in non_structural(scene)]).area / (9.8 * 9.8)
        assert covered >= 0.9 * density, f"seed {seed}: covered {covered:.3f} of the inner area"


def test_unreachable_clutter_density_fails_loudly() -> None:
    with pytest.raises(SceneGenerationError, match=r"clutter-v0 .* 5 tries .*density 0\.25 was not reached"):
        generate_scene("clutter", {"density": 0.25, "max_tries": 5}, seed=0)


def test_small_obstacles_posts_are_5_to_15_cm_wide() -> None:
    scene = generate_scene("small-obstacles", seed=4)
    posts = [o for o in scene.obstacles if o.kind == "post"]
    assert len(posts) == make_config("small-obstacles").n_posts
    assert all(0.05 <= 2 * p.radius <= 0.15 for p in posts)


def test_corridor_passages_are_at_least_the_configured_width() -> None:
    cfg = make_config("corridors", {"width": "0.45", "width_jitter": "0.0"})
    scene = generate_scene("corridors", cfg, seed=6)
    blocks = non_structural(scene)
    walls = shapely.union_all([o.geometry for o in scene.obstacles if o.kind == "wall"])
    assert blocks and all(o.kind in RECT_KINDS and o.yaw == 0.0 for o in blocks)
    for a, b in itertools.combinations(blocks, 2):
        assert a.geometry.distance(b.geometry) >= 0.45 - 1e-9
    assert all(o.geometry.distance(walls) >= 0.45 - 1e-9 for o in blocks)


def test_mixed_scene_holds_every_obstacle_kind() -> None:
    kinds = {o.kind for o in generate_scene("mixed", seed=0).obstacles}
    assert kinds == {"wall", "box", "cylinder", "post", "polygon"}
