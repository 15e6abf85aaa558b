"""The suites built from the field's own data: ``barn-v0`` (BARN's 300 worlds) and ``real-maps-v0`` (real maps).

Neither is generated from seeds, so neither is shipped built: ``scenebench suite build barn-v0 [--from DIR]``
imports BARN (default: the archive shipped under ``data/barn/``, with its MIT licence) and ``scenebench suite build
real-maps-v0`` the three map_server maps under ``data/maps/`` (Apache-2.0), into ``data/suites/NAME`` or
``--root``.
"""

from __future__ import annotations

from pathlib import Path

from scenegen.importers.barn import (
    BARN_GOAL_RADIUS_M,
    BARN_ROBOT,
    BARN_ROBOT_RADIUS,
    BARN_TIME_LIMIT_S,
    barn_info,
    read_barn,
)
from scenegen.importers.grid import import_map
from scenegen.protocol import Protocol
from scenegen.suites import DATA_DIR, write_suite

__all__ = ["BARN_PROTOCOL", "REAL_MAPS", "build_barn_suite", "build_real_maps_suite"]

BARN_PROTOCOL = Protocol(
    success_radius_m=BARN_GOAL_RADIUS_M, time_limit_s=BARN_TIME_LIMIT_S, robot=BARN_ROBOT, reference="barn"
)
"""BARN's protocol: 1 m goal region, 100 s, a Jackal-sized robot, BARN's path length in the score."""
REAL_MAPS = ("tb3_world", "tb3_sandbox", "depot")
"""The maps of ``real-maps-v0``: TurtleBot3's world, nav2's sandbox and depot (``data/maps/README.md``)."""


def build_barn_suite(out: Path, source: str | None = None, repeats: int = 1, progress: bool = True) -> Path:
    """Imports BARN's 300 worlds from ``source`` (folder or ``.tar.xz``) as suite ``barn-v0`` in ``out``; with
    ``repeats`` N, each world holds BARN's episode and N - 1 repeats from jittered starts (the challenge ran
    several trials per world)."""
    worlds = read_barn(source if source is not None else DATA_DIR / "barn" / "barn300.tar.xz")
    ids = [w.imported.scene.id for w in worlds]
    return write_suite(
        out,
        "barn-v0",
        [w.imported.scene for w in worlds],
        robot_radius=BARN_ROBOT_RADIUS,
        description=(
            "BARN's 300 worlds (Perille et al. 2020; BARN Challenge release, MIT licence): 30 x 30 grids of 0.075 m"
            " cylinders, one episode each from BARN's start to its goal 10 m ahead, BARN's protocol (1 m goal region,"
            " 100 s, Jackal-sized robot) and splits (train 250, validation 10, test 40)."
        ),
        episodes={i: [w.episode] for i, w in zip(ids, worlds, strict=True)},
        protocol=BARN_PROTOCOL,
        splits={i: w.split for i, w in zip(ids, worlds, strict=True)},
        extras={i: {"barn.json": barn_info(w)} for i, w in zip(ids, worlds, strict=True)},
        repeats=repeats,
        progress=progress,
    )


def build_real_maps_suite(out: Path, source: str | None = None, progress: bool = True) -> Path:
    """Imports the maps of :data:`REAL_MAPS` from ``source`` (default ``data/maps``) as suite ``real-maps-v0``:
    20 seeded episodes per map in its free space, each map at its own resolution."""
    folder = Path(source) if source is not None else DATA_DIR / "maps"
    imported = [import_map(folder / f"{name}.yaml", scene_id=name) for name in REAL_MAPS]
    return write_suite(
        out,
        "real-maps-v0",
        [m.scene for m in imported],
        episodes_per_scene=20,
        seed=0,
        resolution={m.scene.id: float(m.scene.params["resolution"]) for m in imported},
        description=(
            "Three real map_server maps (TurtleBot3 world, nav2 sandbox and depot; Apache-2.0) as scenes of boxes,"
            " exact on their grids, unknown cells as obstacles; 20 seeded episodes each in their free space."
        ),
        progress=progress,
    )
