"""Benchmark suites: scenes plus fixed episodes, built from seeds alone by ``scenebench suite build NAME``.

A suite is declared in code (:data:`SUITES`) as a list of scene specs (family, overrides, seed, split) and
materialised under ``data/suites/NAME/``::

    suite.json                     the spec, the scenes' content hashes and the suite hash
    scenes/<id>/scene.json         the scene (scenegen.scene)
    scenes/<id>/map.png, map.yaml  its occupancy map (ROS map_server)
    scenes/<id>/scene.urdf         its PyBullet model (+ meshes/ for polygons)
    scenes/<id>/episodes.json      its fixed episodes (scenegen.episodes)

Published suites never change for a given ``-vN`` (procgen's rule); a test rebuilds a sample and compares bytes.
Episodes of a scene are drawn from ``numpy.random.default_rng([seed, 1])``, a stream independent of the
scene's own ``default_rng(seed)``.

Why one module of ~450 lines: declaring, building and loading a suite share the folder layout and
``suite.json`` fields above, and the tests that rebuild a suite byte for byte read them together.
"""

from __future__ import annotations

import hashlib
import json
import os
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from tqdm import tqdm

from metrics.registry import Registry
from scenegen.episodes import Episode, episodes_from_json, episodes_to_json, sample_episodes
from scenegen.errors import ScenegenError, SuiteError
from scenegen.export import export_scene, load_scene
from scenegen.families import generate_scene, get_family
from scenegen.mapio import load_map
from scenegen.navigability import ROBOT_RADIUS
from scenegen.occupancy import DEFAULT_RESOLUTION, OccupancyMap
from scenegen.scene import Scene

__all__ = [
    "DATA_DIR",
    "SUITES",
    "SceneSpec",
    "Suite",
    "SuiteSpec",
    "build_suite",
    "get_suite_spec",
    "load_suite",
    "suite_dir",
    "write_suite",
]

SUITE_FORMAT_VERSION = 1
DATA_DIR = Path(os.environ.get("SCENEBENCH_DATA", Path(__file__).resolve().parents[1] / "data"))
"""Where shipped suites live (``$SCENEBENCH_DATA`` overrides; default: the repository's ``data/``)."""


@dataclass(frozen=True)
class SceneSpec:
    """How to build one scene of a suite.

    Attributes:
        id: Scene id within the suite.
        family: Family id (``clutter-v0``).
        overrides: Config overrides for the family's defaults.
        seed: Scene seed.
        split: Named split (``train``, ``dev``, ``test``) or None.
    """

    id: str
    family: str
    overrides: Mapping[str, Any]
    seed: int
    split: str | None = None


@dataclass(frozen=True)
class SuiteSpec:
    """A declared suite.

    Attributes:
        name: Versioned name (``paper12-v0``).
        description: One paragraph for ``suite show``.
        episodes_per_scene: Fixed episodes drawn per scene.
        scenes: Scene specs, in order.
        splits: Named seed ranges [start, stop) (procgen-style), empty when the suite has no splits.
        robot_radius: Robot radius the episodes' clearance is computed for, m.
    """

    name: str
    description: str
    episodes_per_scene: int
    scenes: tuple[SceneSpec, ...]
    splits: Mapping[str, tuple[int, int]] = field(default_factory=dict)
    robot_radius: float = ROBOT_RADIUS

    def spec_dict(self) -> dict[str, Any]:
        """JSON form of the declaration."""
        return {
            "name": self.name,
            "description": self.description,
            "episodes_per_scene": self.episodes_per_scene,
            "robot_radius": self.robot_radius,
            "splits": {k: list(v) for k, v in self.splits.items()},
            "scenes": [
                {"id": s.id, "family": s.family, "overrides": dict(s.overrides), "seed": s.seed, "split": s.split}
                for s in self.scenes
            ],
        }


def _paper12() -> SuiteSpec:
    """Twelve scenes in the spirit of the paper's Fig. "12 test scenes"; ``a`` is the training scene."""
    rows: list[tuple[str, str, dict[str, Any]]] = [
        ("a", "clutter-v0", {"density": 0.1, "cylinder_share": 0.0, "box_size": (0.5, 1.0), "rotated_share": 0.0}),
        ("b", "clutter-v0", {"density": 0.1, "cylinder_share": 0.5}),
        ("c", "rooms-v0", {"rows": 2, "cols": 2, "n_furniture": 4}),
        ("d", "maze-v0", {"cells": 5}),
        ("e", "corridors-v0", {"width": 0.45, "width_jitter": 0.1}),
        ("f", "cellular-v0", {"fill": 0.3}),
        ("g", "clutter-v0", {"density": 0.12, "min_gap": 0.4, "rotated_share": 0.6}),
        ("h", "small-obstacles-v0", {"n_posts": 50, "n_boxes": 2}),
        ("i", "rooms-v0", {"rows": 2, "cols": 3, "n_furniture": 6}),
        ("j", "open-v0", {"n_obstacles": 2}),
        ("k", "mixed-v0", {"n_posts": 16}),
        ("l", "small-obstacles-v0", {"n_posts": 30, "n_boxes": 6, "box_size": (0.5, 1.2)}),
    ]
    return SuiteSpec(
        name="paper12-v0",
        description=(
            "Twelve 10 x 10 m scenes a..l after the paper's test scenes: a is the training scene (medium boxes, no"
            " small obstacles), e has narrow passages, h, k and l hold small obstacles, j is mostly open space."
        ),
        episodes_per_scene=100,
        scenes=tuple(SceneSpec(sid, fam, ov, 1200 + i) for i, (sid, fam, ov) in enumerate(rows)),
    )


PROCEDURAL_FAMILIES = (
    "open-v0",
    "clutter-v0",
    "small-obstacles-v0",
    "rooms-v0",
    "corridors-v0",
    "maze-v0",
    "cellular-v0",
    "mixed-v0",
)
PROCEDURAL_LEVELS: dict[str, tuple[dict[str, Any], dict[str, Any], dict[str, Any]]] = {
    # easy, medium, hard overrides per family
    "open-v0": ({"n_obstacles": 2}, {"n_obstacles": 4}, {"n_obstacles": 7}),
    "clutter-v0": ({"density": 0.06}, {"density": 0.1}, {"density": 0.12, "min_gap": 0.4}),
    "small-obstacles-v0": ({"n_posts": 20}, {"n_posts": 40}, {"n_posts": 70}),
    "rooms-v0": (
        {"rows": 1, "cols": 2, "door_width": 1.0},
        {"rows": 2, "cols": 2},
        {"rows": 3, "cols": 3, "door_width": 0.7},
    ),
    "corridors-v0": (
        {"width": 0.8},
        {"width": 0.6},
        {"width": 0.45, "width_jitter": 0.1, "blocks_x": 4, "blocks_y": 4},
    ),
    "maze-v0": ({"cells": 4}, {"cells": 6}, {"cells": 8}),
    "cellular-v0": ({"fill": 0.25}, {"fill": 0.3}, {"fill": 0.35}),
    "mixed-v0": ({"n_clutter": 4, "n_posts": 4}, {"n_clutter": 8, "n_posts": 8}, {"n_clutter": 12, "n_posts": 16}),
}
PROCEDURAL_SPLITS = {"train": (0, 200), "dev": (10_000, 10_050), "test": (20_000, 20_050)}


def _procedural() -> SuiteSpec:
    """Every family at three difficulty levels, scene i of a split using family i mod 8 and level (i // 8) mod 3."""
    scenes = []
    for split, (start, stop) in PROCEDURAL_SPLITS.items():
        for i, seed in enumerate(range(start, stop)):
            family = PROCEDURAL_FAMILIES[i % len(PROCEDURAL_FAMILIES)]
            level = (i // len(PROCEDURAL_FAMILIES)) % 3
            scenes.append(SceneSpec(f"{split}-{i:03d}", family, PROCEDURAL_LEVELS[family][level], seed, split))
    return SuiteSpec(
        name="procedural-v0",
        description=(
            "300 scenes over all eight families at three difficulty levels, with procgen-style seed ranges"
            " train [0, 200), dev [10000, 10050), test [20000, 20050); 20 episodes per scene."
        ),
        episodes_per_scene=20,
        scenes=tuple(scenes),
        splits=PROCEDURAL_SPLITS,
    )


SUITES: Registry[Callable[[], SuiteSpec]] = Registry("suite", SuiteError)
"""Registered suites by versioned name (a :class:`metrics.registry.Registry` of spec factories; a bare name means
the newest version)."""
SUITES.register("paper12-v0", _paper12, tags=("paper",), description="the paper's 12 scenes a-l")
SUITES.register("procedural-v0", _procedural, tags=("procedural",), description="300 scenes over eight families")


def get_suite_spec(name: str) -> SuiteSpec:
    """The declared suite ``name`` (an id, or a bare name for its newest version); an unknown name suggests the
    nearest one.

    Raises:
        SuiteError: unknown suite.
    """
    return SUITES.get(name)()


def suite_dir(name: str, root: str | os.PathLike[str] | None = None) -> Path:
    """Folder of suite ``name`` under ``root`` (default :data:`DATA_DIR`/suites)."""
    return Path(root) / name if root is not None else DATA_DIR / "suites" / name


def build_scene(spec: SceneSpec, suite: SuiteSpec, out: Path) -> tuple[Scene, list[Episode]]:
    """Generates, exports and draws the episodes of one scene of a suite into ``out``."""
    family = get_family(spec.family)
    scene = generate_scene(family.id, dict(spec.overrides), seed=spec.seed, scene_id=spec.id)
    return scene, write_scene_with_episodes(scene, out, suite.episodes_per_scene, [spec.seed, 1], suite.robot_radius)


def write_scene_with_episodes(
    scene: Scene,
    out: Path,
    count: int,
    rng_seed: list[int],
    robot_radius: float = ROBOT_RADIUS,
    resolution: float = DEFAULT_RESOLUTION,
) -> list[Episode]:
    """Exports ``scene`` into ``out`` with its map at ``resolution`` m/px and writes ``count`` fixed episodes drawn
    from ``default_rng(rng_seed)`` on that map."""
    export_scene(scene, out, resolution)
    occupancy = load_map(out / "map.yaml")
    params = {"robot_radius": robot_radius, "margin": 0.05, "min_distance": 1.0, "rng": list(rng_seed)}
    episodes = sample_episodes(
        occupancy.grid,
        count,
        np.random.default_rng(rng_seed),
        height_m=scene.height_m,
        resolution=occupancy.resolution,
        robot_radius=robot_radius,
        margin=0.05,
        min_distance=1.0,
    )
    (out / "episodes.json").write_text(episodes_to_json(episodes, scene.id, scene.content_hash, params))
    return episodes


def _write_suite_json(out: Path, spec: SuiteSpec, hashes: dict[str, dict[str, str]]) -> None:
    data = {"format_version": SUITE_FORMAT_VERSION, **spec.spec_dict(), "hashes": hashes}
    data["suite_hash"] = hashlib.sha256(json.dumps(hashes, sort_keys=True).encode()).hexdigest()[:16]
    (out / "suite.json").write_text(json.dumps(data, indent=1, sort_keys=True) + "\n")


def _scene_hashes(scene: Scene, folder: Path) -> dict[str, str]:
    return {
        "scene": scene.content_hash,
        "episodes": hashlib.sha256((folder / "episodes.json").read_bytes()).hexdigest()[:16],
    }


def write_suite(
    folder: str | os.PathLike[str],
    name: str,
    scenes: Iterable[Scene],
    episodes_per_scene: int = 20,
    seed: int = 0,
    robot_radius: float = ROBOT_RADIUS,
    description: str = "",
    resolution: float = DEFAULT_RESOLUTION,
) -> Path:
    """Writes a suite of your own scenes (hand-built, generated or from maps) that :func:`load_suite` opens.

    Episodes of the i-th scene are drawn from ``numpy.random.default_rng([seed, i, 1])``; the scenes' maps are
    rasterised at ``resolution`` m/px (everything downstream reads it from ``map.yaml``).

    Returns:
        The suite folder.
    """
    out = Path(folder)
    scenes = list(scenes)
    ids = [sc.id for sc in scenes]
    if len(set(ids)) != len(ids) or not scenes:
        raise SuiteError(f"suite {name!r} needs at least one scene and unique scene ids, got {ids}")
    specs = tuple(SceneSpec(sc.id, sc.family, dict(sc.params), sc.seed if sc.seed is not None else -1) for sc in scenes)
    spec = SuiteSpec(
        name,
        description or f"custom suite of {len(scenes)} scenes",
        episodes_per_scene,
        specs,
        robot_radius=robot_radius,
    )
    hashes = {}
    for i, scene in enumerate(scenes):
        scene_out = out / "scenes" / scene.id
        try:
            write_scene_with_episodes(scene, scene_out, episodes_per_scene, [seed, i, 1], robot_radius, resolution)
        except OSError as err:
            raise SuiteError(
                f"cannot write suite folder {str(out)!r} ({err.strerror}); choose a writable folder"
            ) from None
        hashes[scene.id] = _scene_hashes(scene, scene_out)
    _write_suite_json(out, spec, hashes)
    return out


def build_suite(
    name: str,
    root: str | os.PathLike[str] | None = None,
    only: Iterable[str] | None = None,
    progress: bool = True,
) -> Path:
    """Builds suite ``name`` from its seeds into ``root/name`` (default: the shipped ``data/suites``).

    Args:
        name: Registered suite name.
        root: Parent folder; default :data:`DATA_DIR`/suites.
        only: Build just these scene ids (``suite.json`` is then not rewritten).
        progress: Show a progress bar.

    Returns:
        The suite folder.
    """
    spec = get_suite_spec(name)
    out = suite_dir(spec.name, root)
    wanted = None if only is None else set(only)
    if wanted is not None and (missing := wanted - {s.id for s in spec.scenes}):
        raise SuiteError(f"suite {name} has no scene(s) {sorted(missing)}; see `scenebench suite show {name}`")
    specs = [s for s in spec.scenes if wanted is None or s.id in wanted]
    hashes: dict[str, dict[str, str]] = {}
    try:
        (out / "scenes").mkdir(parents=True, exist_ok=True)
    except OSError as err:
        raise SuiteError(f"cannot create suite folder {str(out)!r} ({err.strerror}); choose a writable root") from None
    for scene_spec in tqdm(specs, desc=f"building {name}", unit="scene", disable=not progress or len(specs) < 2):
        scene_out = out / "scenes" / scene_spec.id
        scene, _ = build_scene(scene_spec, spec, scene_out)
        hashes[scene.id] = _scene_hashes(scene, scene_out)
    if wanted is None:
        _write_suite_json(out, spec, hashes)
    return out


@dataclass(frozen=True)
class SuiteScene:
    """One built scene of a suite: its spec and folder."""

    spec: SceneSpec
    path: Path

    @property
    def id(self) -> str:
        return self.spec.id

    def scene(self) -> Scene:
        """The scene, read from ``scene.json``."""
        return load_scene(self.path)

    def map(self) -> OccupancyMap:
        """The occupancy map, read from ``map.yaml``."""
        return load_map(self.path / "map.yaml")

    def episodes(self) -> list[Episode]:
        """The fixed episodes, read from ``episodes.json``."""
        path = self.path / "episodes.json"
        try:
            text = path.read_text()
        except OSError as err:
            raise SuiteError(f"cannot read {str(path)!r} ({err.strerror}); rebuild the suite") from None
        return episodes_from_json(text, str(path))[1]


@dataclass(frozen=True)
class Suite:
    """A built suite on disk.

    Attributes:
        name: Suite name.
        path: Suite folder.
        info: Parsed ``suite.json``.
        scenes: Scenes in declaration order.
    """

    name: str
    path: Path
    info: Mapping[str, Any]
    scenes: tuple[SuiteScene, ...]

    @property
    def suite_hash(self) -> str:
        """Hash over every scene's content hash and episodes file."""
        return str(self.info["suite_hash"])

    def scene(self, scene_id: str) -> SuiteScene:
        """The scene ``scene_id``; an unknown id names the valid ones."""
        for s in self.scenes:
            if s.id == scene_id:
                return s
        raise SuiteError(f"suite {self.name} has no scene {scene_id!r}; valid ids: {[s.id for s in self.scenes][:20]}")

    def split(self, name: str) -> tuple[SuiteScene, ...]:
        """Scenes of a named split."""
        if name not in self.info.get("splits", {}):
            raise SuiteError(f"suite {self.name} has no split {name!r}; splits: {sorted(self.info.get('splits', {}))}")
        return tuple(s for s in self.scenes if s.spec.split == name)


def load_suite(name_or_path: str | os.PathLike[str], root: str | os.PathLike[str] | None = None) -> Suite:
    """Opens a built suite by registered name (under ``root``) or by folder path.

    Raises:
        SuiteError: unknown suite, a suite that was never built, or a corrupt ``suite.json``.
    """
    path = Path(name_or_path)
    if not (path / "suite.json").exists():
        path = suite_dir(SUITES.resolve(str(name_or_path)), root)  # an unknown name raises with a suggestion
    info_path = path / "suite.json"
    if not info_path.exists():
        raise SuiteError(
            f"suite {str(name_or_path)!r} is not built at {str(path)!r}; run `scenebench suite build {name_or_path}`"
        )
    try:
        info = json.loads(info_path.read_text())
        specs = tuple(
            SceneSpec(s["id"], s["family"], s["overrides"], int(s["seed"]), s.get("split")) for s in info["scenes"]
        )
        info["suite_hash"]
    except (json.JSONDecodeError, KeyError, TypeError, ValueError, RecursionError) as err:
        raise SuiteError(f"{str(info_path)!r} is corrupt ({type(err).__name__}: {err}); rebuild the suite") from None
    return Suite(str(info["name"]), path, info, tuple(SuiteScene(s, path / "scenes" / s.id) for s in specs))


def summarize_scene(scene: Scene, occupancy: OccupancyMap, robot_radius: float = ROBOT_RADIUS) -> dict[str, Any]:
    """Summary of a scene for ``scene show`` / ``suite show``: family, seed, free share, obstacles, hash."""
    from scenegen.navigability import navigability

    nav = navigability(np.asarray(occupancy.grid), robot_radius, occupancy.resolution)
    kinds: dict[str, int] = {}
    for o in scene.obstacles:
        kinds[o.kind] = kinds.get(o.kind, 0) + 1
    return {
        "id": scene.id,
        "family": scene.family,
        "seed": scene.seed,
        "size_m": [scene.width_m, scene.height_m],
        "free_share": round(float(1.0 - np.asarray(occupancy.grid).mean()), 4),
        "navigable_share": round(nav.share, 4),
        "obstacles": kinds,
        "hash": scene.content_hash,
    }


def check_scene_folder(path: Path) -> None:
    """Raises ScenegenError unless ``path`` holds the files of an exported scene."""
    missing = [n for n in ("scene.json", "map.png", "map.yaml", "scene.urdf") if not (path / n).exists()]
    if missing:
        raise ScenegenError(f"{str(path)!r} is not a scene folder (missing {missing})")
