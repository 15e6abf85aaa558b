"""Benchmark suites: scenes plus fixed episodes, built from seeds alone by ``scenebench suite build NAME``.

A suite is declared in code (:data:`SUITES`) as a list of scene specs (family, overrides, seed, split) and
materialised under ``data/suites/NAME/``::

    suite.json                     the spec, the scenes' content hashes and the suite hash
    scenes/<id>/scene.json         the scene (scenegen.scene)
    scenes/<id>/map.png, map.yaml  its occupancy map (ROS map_server)
    scenes/<id>/scene.urdf         its PyBullet model (+ meshes/ for polygons)
    scenes/<id>/episodes.json      its fixed episodes (scenegen.episodes)
    scenes/<id>/barn.json          BARN's grid, path and path length (barn-v0 only)

``suite.json`` also holds the suite's protocol (:mod:`scenegen.protocol`) when it is not DESIGN.md's default, and
:func:`load_suite` checks every scene and episodes file against the hashes it records. Suites imported from others'
data (``barn-v0``, ``real-maps-v0``) are declared with a builder (:mod:`scenegen.importers.builders`) instead of
scene specs.

Published suites never change for a given ``-vN`` (procgen's rule); a test rebuilds a sample and compares bytes.
Episodes of a scene are drawn from ``numpy.random.default_rng([seed, 1])``, a stream independent of the
scene's own ``default_rng(seed)``.

Why one module of ~600 lines: declaring, building, writing and loading a suite (and checking its hashes) share the
folder layout and ``suite.json`` fields above, and the tests that rebuild a suite byte for byte read them together.
"""

from __future__ import annotations

import hashlib
import json
import os
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from tqdm import tqdm

from metrics.registry import Registry
from scenegen.episodes import (
    Episode,
    check_episodes,
    episodes_from_json,
    episodes_to_json,
    repeat_episodes,
    sample_episodes,
)
from scenegen.errors import ScenegenError, SuiteError
from scenegen.export import export_scene, load_scene
from scenegen.families import generate_scene, get_family
from scenegen.mapio import load_map
from scenegen.navigability import ROBOT_RADIUS
from scenegen.occupancy import DEFAULT_RESOLUTION, OccupancyMap
from scenegen.protocol import DEFAULT_PROTOCOL, Protocol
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
        protocol: How its episodes are run and judged (written to ``suite.json`` when not DESIGN.md's default).
        builder: For suites imported from data that is not ours (BARN, real maps): ``builder(out, source,
            progress=)`` writes the suite into ``out`` from ``source`` (None: the builder's default source) and
            returns ``out``; such a suite declares no scenes of its own.
    """

    name: str
    description: str
    episodes_per_scene: int
    scenes: tuple[SceneSpec, ...]
    splits: Mapping[str, Any] = field(default_factory=dict)
    robot_radius: float = ROBOT_RADIUS
    protocol: Protocol = DEFAULT_PROTOCOL
    builder: Callable[..., Path] | None = field(default=None, compare=False)

    def spec_dict(self) -> dict[str, Any]:
        """JSON form of the declaration."""
        out = {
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
        if self.protocol != DEFAULT_PROTOCOL:  # published suites built before protocols keep their bytes
            out["protocol"] = self.protocol.to_dict()
        return out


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


def _barn() -> SuiteSpec:
    from scenegen.importers.builders import BARN_PROTOCOL, build_barn_suite  # the importers build on this module

    return SuiteSpec("barn-v0", "BARN's 300 worlds (imported: `scenebench suite build barn-v0 [--from DIR]`)", 1, (),
                     protocol=BARN_PROTOCOL, builder=build_barn_suite)  # fmt: skip


def _real_maps() -> SuiteSpec:
    from scenegen.importers.builders import build_real_maps_suite

    return SuiteSpec("real-maps-v0", "three real map_server maps (imported)", 20, (), builder=build_real_maps_suite)


SUITES.register("barn-v0", _barn, tags=("imported", "barn"), description="BARN's 300 worlds, BARN's protocol")
SUITES.register("real-maps-v0", _real_maps, tags=("imported", "real"), description="three real map_server maps")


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
    fixed: Sequence[Episode] | None = None,
    repeats: int = 1,
) -> list[Episode]:
    """Exports ``scene`` into ``out`` with its map at ``resolution`` m/px and writes its episodes: ``fixed`` ones
    (validated on that map, :func:`scenegen.episodes.check_episodes`) or ``count`` drawn from
    ``default_rng(rng_seed)``."""
    export_scene(scene, out, resolution)
    occupancy = load_map(out / "map.yaml")
    if fixed is not None:
        episodes = check_episodes(occupancy.grid, fixed, scene.id, height_m=scene.height_m,
                                  resolution=occupancy.resolution, robot_radius=robot_radius, margin=0.05)  # fmt: skip
        params: dict[str, Any] = {"robot_radius": robot_radius, "margin": 0.05, "fixed": True}
        if repeats > 1:  # repeats of the start/goal pairs, with jittered starts drawn from their own stream
            episodes = repeat_episodes(occupancy.grid, episodes, repeats, np.random.default_rng([*rng_seed, 2]),
                                       height_m=scene.height_m, resolution=occupancy.resolution,
                                       robot_radius=robot_radius)  # fmt: skip
            params.update(repeats=repeats, jitter_m=0.05, jitter_yaw=0.1, rng=[*rng_seed, 2])
    else:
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
    resolution: float | Mapping[str, float] = DEFAULT_RESOLUTION,
    *,
    episodes: Mapping[str, Sequence[Episode | tuple[Sequence[float], Sequence[float]]]] | None = None,
    protocol: Protocol | None = None,
    splits: Mapping[str, str] | None = None,
    extras: Mapping[str, Mapping[str, Any]] | None = None,
    repeats: int = 1,
    progress: bool = False,
) -> Path:
    """Writes a suite of your own scenes (hand-built, generated, imported) that :func:`load_suite` opens.

    Args:
        folder: Suite folder (created).
        name: Suite name.
        scenes: The scenes, unique ids.
        episodes_per_scene: Episodes drawn per scene when ``episodes`` is not given; those of the i-th scene come
            from ``numpy.random.default_rng([seed, i, 1])``.
        seed: Seed of the drawn episodes.
        robot_radius: Radius the episodes' clearance is checked for, m.
        description: One paragraph for ``suite show``.
        resolution: m/px of the scenes' maps (everything downstream reads it from ``map.yaml``), or one per scene id.
        episodes: Fixed episodes per scene id, every scene given: :class:`Episode` objects or ``((x, y, yaw), (x,
            y))`` pairs in the scene frame (m, rad). Each start and goal must lie in free space with clearance >=
            ``robot_radius`` + 0.05 m and in one connected region; a bad one is an error naming it.
        protocol: The suite's episode protocol (default DESIGN.md's).
        splits: Split name per scene id (``suite.split(NAME)`` then selects them).
        extras: Extra JSON files per scene id, ``{scene_id: {file_name: data}}`` (BARN's ``barn.json``).
        repeats: Runs of each fixed start/goal pair: copies 2..N start from a seeded jitter of the start (0.05 m,
            0.1 rad; :func:`scenegen.episodes.repeat_episodes`, drawn from ``default_rng([seed, i, 1, 2])``), so
            repeats are not bit-identical; each copy is an episode of its own with ``repeat_of`` set.
        progress: Show a progress bar.

    Returns:
        The suite folder.

    Raises:
        SuiteError: duplicate ids, a bad episode, or a folder that cannot be written.
    """
    out = Path(folder)
    scenes = list(scenes)
    ids = [sc.id for sc in scenes]
    if len(set(ids)) != len(ids) or not scenes:
        raise SuiteError(f"suite {name!r} needs at least one scene and unique scene ids, got {ids[:20]}")
    if repeats != 1 and episodes is None:
        raise SuiteError("repeats= repeats fixed episodes; give episodes= (drawn episodes are all different already)")
    if episodes is not None and (missing := [i for i in ids if i not in episodes]):
        raise SuiteError(f"episodes= gives no episodes for scene(s) {missing[:10]}; give every scene its episodes")
    splits = dict(splits or {})
    specs = tuple(SceneSpec(sc.id, sc.family, dict(sc.params), sc.seed if sc.seed is not None else -1,
                            splits.get(sc.id)) for sc in scenes)  # fmt: skip
    split_names = sorted(set(splits.values()))
    spec = SuiteSpec(
        name,
        description or f"custom suite of {len(scenes)} scenes",
        episodes_per_scene if episodes is None else repeats * max(len(episodes[i]) for i in ids),
        specs,
        splits={k: [i for i in ids if splits.get(i) == k] for k in split_names},
        robot_radius=robot_radius,
        protocol=protocol or DEFAULT_PROTOCOL,
    )
    hashes = {}
    for i, scene in enumerate(tqdm(scenes, desc=f"writing {name}", unit="scene", disable=not progress)):
        scene_out = out / "scenes" / scene.id
        res = resolution[scene.id] if isinstance(resolution, Mapping) else resolution
        fixed = None if episodes is None else [_episode(e, k) for k, e in enumerate(episodes[scene.id])]
        try:
            write_scene_with_episodes(scene, scene_out, episodes_per_scene, [seed, i, 1], robot_radius, res, fixed,
                                      repeats)  # fmt: skip
            for file_name, data in (extras or {}).get(scene.id, {}).items():
                (scene_out / file_name).write_text(json.dumps(data, sort_keys=True, separators=(",", ":")) + "\n")
        except OSError as err:
            raise SuiteError(
                f"cannot write suite folder {str(out)!r} ({err.strerror}); choose a writable folder"
            ) from None
        hashes[scene.id] = _scene_hashes(scene, scene_out)
    _write_suite_json(out, spec, hashes)
    return out


def _episode(value: Episode | tuple[Sequence[float], Sequence[float]], index: int) -> Episode:
    if isinstance(value, Episode):
        return Episode(index, value.start, value.goal)
    try:
        start, goal = value
        return Episode(index, tuple(float(v) for v in start), tuple(float(v) for v in goal))  # type: ignore[arg-type]
    except (TypeError, ValueError):
        raise SuiteError(
            f"episode {index} {value!r} must be an Episode or a ((x, y, yaw), (x, y)) pair in metres and radians"
        ) from None


def build_suite(
    name: str,
    root: str | os.PathLike[str] | None = None,
    only: Iterable[str] | None = None,
    progress: bool = True,
    source: str | os.PathLike[str] | None = None,
) -> Path:
    """Builds suite ``name`` from its seeds (or, for an imported suite, from ``source``) into ``root/name``
    (default: the shipped ``data/suites``).

    Args:
        name: Registered suite name.
        root: Parent folder; default :data:`DATA_DIR`/suites.
        only: Build just these scene ids (``suite.json`` is then not rewritten).
        progress: Show a progress bar.
        source: The data an imported suite is built from (``barn-v0``: BARN's folder or tarball; default: the copy
            shipped under ``data/``).

    Returns:
        The suite folder.
    """
    spec = get_suite_spec(name)
    out = suite_dir(spec.name, root)
    if spec.builder is not None:
        if only is not None:
            raise SuiteError(f"suite {spec.name} is imported as a whole; build it without --only")
        return spec.builder(out, None if source is None else str(source), progress=progress)
    if source is not None:
        raise SuiteError(f"suite {spec.name} is built from its seeds; --from is for imported suites (barn-v0, ...)")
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
    def protocol(self) -> Protocol:
        """The suite's episode protocol (DESIGN.md's default when ``suite.json`` stores none)."""
        return Protocol.from_mapping(self.info.get("protocol"), f"protocol of suite {self.name}")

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
    suite = Suite(str(info["name"]), path, info, tuple(SuiteScene(s, path / "scenes" / s.id) for s in specs))
    _ = suite.protocol  # a corrupt protocol fails here, not in the middle of a run
    _verify_hashes(suite, info_path)
    return suite


def _verify_hashes(suite: Suite, info_path: Path) -> None:
    """Checks the ``content_hash`` and episodes file of every scene folder present against the hashes ``suite.json``
    records.

    The scene's own file checks its content against its ``content_hash`` when it is read, so together an edit of
    a scene or of its episodes anywhere is caught.
    """
    hashes = suite.info.get("hashes")
    if not isinstance(hashes, dict) or set(hashes) != {s.id for s in suite.scenes}:
        raise SuiteError(f"{str(info_path)!r} records no hashes for its scenes; rebuild the suite")
    for s in suite.scenes:
        if not s.path.is_dir():
            continue  # a suite copied in part (only the scenes a run needs): its missing scenes fail when read
        recorded = hashes[s.id]
        try:
            episodes = hashlib.sha256((s.path / "episodes.json").read_bytes()).hexdigest()[:16]
            scene_hash = json.loads((s.path / "scene.json").read_text()).get("content_hash")
        except (OSError, ValueError, AttributeError) as err:
            raise SuiteError(f"scene {s.id} of suite {suite.name} cannot be read ({err}); rebuild the suite") from None
        for what, found in (("episodes", episodes), ("scene", scene_hash)):
            if not isinstance(recorded, dict) or recorded.get(what) != found:
                raise SuiteError(
                    f"{what} of scene {s.id} in suite {suite.name} do not match the hash suite.json records (the files"
                    f" were edited or corrupted); rebuild with `scenebench suite build`, or write your own episodes"
                    " with write_suite(..., episodes=...)"
                )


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
