"""The immutable scene model and its JSON form, against hand-built scenes with known content."""

from __future__ import annotations

import contextlib
import dataclasses
import hashlib
import json
import math
from pathlib import Path

import pytest

from metrics.errors import ScenebenchError
from scenegen.errors import SceneFormatError
from scenegen.export import export_scene, load_scene
from scenegen.families import family_ids, generate_scene
from scenegen.scene import Obstacle, Scene, scene_from_json, scene_to_json

TRICKY = 0.1 + 0.2  # 0.30000000000000004: survives only an exact (repr) float round trip


def every_kind_scene() -> Scene:
    """One obstacle of every kind, with floats that a lossy writer would round."""
    return Scene(
        id="hand",
        obstacles=(
            Obstacle.box((5.0, 0.05), (10.0, 0.1), kind="wall"),
            Obstacle.box((2.0 + TRICKY, 3.0), (1.0 / 3.0, 0.7), yaw=TRICKY, height=TRICKY),
            Obstacle.cylinder((7.0, 7.0 + TRICKY), 0.4, height=1.25),
            Obstacle.cylinder((8.5, 2.5), 0.025 + 1e-17, kind="post"),
            Obstacle.polygon([(4.0, 6.0), (5.0 + TRICKY, 6.0), (4.5, 7.0 / 3.0 + 5.0)], height=0.75),
        ),
        width_m=10.0,
        height_m=10.0,
        family="custom",
        params={"density": TRICKY, "box_size": [0.3, 1.0], "walls": False, "name": "x"},
        seed=12345678901234,
        generator_version="test-0",
    )


def test_json_round_trip_is_lossless_for_every_obstacle_kind() -> None:
    scene = every_kind_scene()
    text = scene_to_json(scene)
    back = scene_from_json(text)
    assert back == scene
    assert back.obstacles[1].center[0] == 2.0 + TRICKY
    assert back.obstacles[1].yaw == TRICKY and back.obstacles[1].height == TRICKY
    assert back.obstacles[1].size[0] == 1.0 / 3.0
    assert back.obstacles[4].vertices == scene.obstacles[4].vertices
    assert back.params["density"] == TRICKY
    assert back.content_hash == scene.content_hash
    assert scene_to_json(back) == text
    assert [o.kind for o in back.obstacles] == ["wall", "box", "cylinder", "post", "polygon"]


@pytest.mark.parametrize("family", family_ids())
def test_generated_scene_survives_export_and_load(family: str, tmp_path: Path) -> None:
    scene = generate_scene(family, seed=3)
    assert load_scene(export_scene(scene, tmp_path / "s")) == scene
    assert load_scene(tmp_path / "s" / "scene.json").content_hash == scene.content_hash


def test_content_hash_is_sha256_of_the_canonical_json_without_hash() -> None:
    scene = every_kind_scene()
    data = json.loads(scene_to_json(scene))
    stored = data.pop("content_hash")
    canonical = json.dumps(data, sort_keys=True, separators=(",", ":"))
    assert stored == scene.content_hash == hashlib.sha256(canonical.encode()).hexdigest()[:16]


def test_content_hash_changes_when_any_obstacle_changes() -> None:
    scene = every_kind_scene()
    moved = dataclasses.replace(scene.obstacles[2], center=(7.0, 7.0 + TRICKY + 1e-12))
    other = dataclasses.replace(scene, obstacles=(*scene.obstacles[:2], moved, *scene.obstacles[3:]))
    assert other.content_hash != scene.content_hash


DELETE = object()


def edit(data: dict, path: str, value: object) -> None:
    """Sets (or with value=DELETE removes) ``data[path]``, path like ``obstacles.2.radius``."""
    *parents, last = path.split(".")
    target: object = data
    for key in parents:
        target = target[int(key)] if isinstance(target, list) else target[key]  # type: ignore[index]
    key = int(last) if isinstance(target, list) else last
    if value is DELETE:
        del target[key]  # type: ignore[index,attr-defined]
    else:
        target[key] = value  # type: ignore[index]


@pytest.mark.parametrize(
    ("path", "value", "keep_hash", "message"),
    [
        ("obstacles.2.radius", DELETE, False, r"obstacles\[2\].*'radius'"),
        ("width_m", "10", False, r"'width_m' must be"),
        ("height_m", DELETE, False, r"missing field 'height_m'"),
        ("obstacles.1.kind", "cone", False, r"obstacles\[1\].*'cone'.*unknown"),
        ("obstacles.1.size", "1x1", False, r"obstacles\[1\].*'size'"),
        ("obstacles.3.center", [8.5], False, r"obstacles\[3\]\.center"),
        ("obstacles.1.height", -1.0, False, r"obstacles\[1\].*height"),
        ("obstacles.2.center", [12.0, 5.0], False, r"obstacle 2 .*outside"),
        ("obstacles.0.colour", "red", False, r"obstacles\[0\].*unknown field.*colour"),
        ("format_version", 99, False, r"format_version 99"),
        ("seed", "seven", False, r"'seed'"),
        ("content_hash", "0123456789abcdef", True, r"content_hash"),
        ("obstacles.2.radius", 0.41, True, r"content_hash .* does not match"),
    ],
)
def test_bad_scene_json_names_the_bad_field(path: str, value: object, keep_hash: bool, message: str) -> None:
    data = json.loads(scene_to_json(every_kind_scene()))
    if not keep_hash:
        del data["content_hash"]
    edit(data, path, value)
    with pytest.raises(SceneFormatError, match=message):
        scene_from_json(json.dumps(data))


def test_scene_json_without_content_hash_loads_as_an_accepted_edit() -> None:
    data = json.loads(scene_to_json(every_kind_scene()))
    del data["content_hash"]
    data["obstacles"][2]["radius"] = 0.41
    assert scene_from_json(json.dumps(data)).obstacles[2].radius == 0.41


@pytest.mark.parametrize("text", ["", "{", '{"id": "a",', "[1, 2]", "not json at all"])
def test_corrupt_scene_json_is_a_scene_format_error(text: str) -> None:
    with pytest.raises(SceneFormatError, match=r"scene\.json") as info:
        scene_from_json(text)
    assert isinstance(info.value, ScenebenchError)


def test_missing_scene_file_is_a_scene_format_error(tmp_path: Path) -> None:
    with pytest.raises(SceneFormatError, match="cannot read scene"):
        load_scene(tmp_path / "nowhere")


def test_scene_and_obstacle_are_frozen() -> None:
    scene = every_kind_scene()
    with pytest.raises(dataclasses.FrozenInstanceError):
        scene.id = "other"  # type: ignore[misc]
    with pytest.raises(dataclasses.FrozenInstanceError):
        scene.width_m = 20.0  # type: ignore[misc]
    with pytest.raises(dataclasses.FrozenInstanceError):
        scene.obstacles[2].radius = 1.0  # type: ignore[misc]
    assert isinstance(scene.obstacles, tuple)


def test_scene_obstacles_given_as_list_are_stored_as_tuple() -> None:
    obstacles = [Obstacle.box((5.0, 5.0), (1.0, 1.0))]
    scene = Scene(id="l", obstacles=obstacles)  # type: ignore[arg-type]
    obstacles.append(Obstacle.box((2.0, 2.0), (1.0, 1.0)))
    assert scene.obstacles == (Obstacle.box((5.0, 5.0), (1.0, 1.0)),)


def test_caller_mutating_its_params_dict_does_not_change_the_scene() -> None:
    params = {"density": 0.1, "box_size": [0.3, 1.0]}
    scene = Scene(id="p", obstacles=(), params=params)
    before = scene_to_json(scene)
    params["density"] = 0.9
    params["box_size"].append(5.0)
    assert scene_to_json(scene) == before


def test_scene_params_cannot_be_mutated_through_the_scene() -> None:
    """An immutable scene keeps its JSON and hash consistent: writing to ``scene.params`` must not change it."""
    scene = every_kind_scene()
    before = scene_to_json(scene)
    with contextlib.suppress(TypeError, AttributeError):
        scene.params["density"] = 0.9  # type: ignore[index]
    with contextlib.suppress(TypeError, AttributeError):
        scene.params["box_size"].append(5.0)  # type: ignore[index]
    assert scene_to_json(scene) == before
    assert scene_from_json(scene_to_json(scene)) == scene


@pytest.mark.parametrize(
    ("make", "message"),
    [
        (lambda: Obstacle.cylinder((1.0, 1.0), -0.2), "radius"),
        (lambda: Obstacle.cylinder((1.0, 1.0), 0.2, height=0.0), "height"),
        (lambda: Obstacle.box((1.0, 1.0), (0.0, 1.0)), "size"),
        (lambda: Obstacle.box((1.0, 1.0), (1.0, 1.0), height=math.nan), "height"),
        (lambda: Obstacle(kind="cone", height=1.0), "cone"),  # type: ignore[arg-type]
        (lambda: Obstacle(kind="polygon", height=1.0, vertices=((0, 0), (1, 1))), "3 vertices"),
        (lambda: Obstacle(kind="polygon", height=1.0, vertices=((0, 0), (1, 1), (1, 0), (0, 1))), "simple polygon"),
        (lambda: Scene(id="w", obstacles=(), width_m=-10.0), "width_m"),
        (lambda: Scene(id="w", obstacles=(), height_m=0.0), "height_m"),
        (lambda: Scene(id="o", obstacles=(Obstacle.cylinder((9.9, 5.0), 0.2),)), "outside"),
    ],
)
def test_invalid_obstacles_and_scenes_are_rejected(make, message: str) -> None:
    with pytest.raises(SceneFormatError, match=message):
        make()


def test_polygon_vertices_are_stored_counter_clockwise() -> None:
    clockwise = [(1.0, 1.0), (1.0, 2.0), (2.0, 2.0), (2.0, 1.0)]
    vertices = Obstacle.polygon(clockwise).vertices
    shoelace = sum(x0 * y1 - x1 * y0 for (x0, y0), (x1, y1) in zip(vertices, vertices[1:] + vertices[:1], strict=True))
    assert shoelace / 2 == pytest.approx(1.0)
    assert set(vertices) == set(clockwise)


def test_footprint_is_the_union_of_obstacle_areas() -> None:
    scene = Scene(
        id="f",
        obstacles=(
            Obstacle.box((2.0, 2.0), (1.0, 2.0)),
            Obstacle.box((2.5, 2.0), (1.0, 2.0)),
            Obstacle.cylinder((7, 7), 1.0),
        ),
    )
    # Two overlapping 1 x 2 boxes cover 1.5 x 2; the circle is a 64-gon, within 0.2 % of pi.
    assert scene.footprint.area == pytest.approx(3.0 + math.pi, rel=2e-3)
