"""The ``scenebench import`` commands: thin layers over :mod:`scenegen.importers` (any error is one line, exit 2)."""

from __future__ import annotations

import argparse
from pathlib import Path

from scenegen.errors import ScenegenError
from scenegen.export import export_scene
from scenegen.importers.builders import build_barn_suite
from scenegen.importers.grid import import_map
from scenegen.importers.sdf import import_sdf

__all__ = ["register"]


def _cmd_import_sdf(args: argparse.Namespace) -> int:
    bounds = _floats(args.bounds, 4, "--bounds") if args.bounds else None
    imported = import_sdf(args.world, scene_id=args.id, bounds=bounds)  # type: ignore[arg-type]
    export_scene(imported.scene, args.out, args.resolution)
    print(f"wrote {args.out}: {len(imported.scene.obstacles)} obstacles, {imported.scene.width_m:g} x "
          f"{imported.scene.height_m:g} m, world origin {imported.origin}")  # fmt: skip
    return 0


def _cmd_import_map(args: argparse.Namespace) -> int:
    imported = import_map(args.map, scene_id=args.id, unknown_as=args.unknown_as, resolution=args.resolution)
    export_scene(imported.scene, args.out, float(imported.scene.params["resolution"]))
    print(f"wrote {args.out}: {len(imported.scene.obstacles)} boxes, {imported.scene.width_m:g} x "
          f"{imported.scene.height_m:g} m at {imported.scene.params['resolution']} m/px")  # fmt: skip
    return 0


def _cmd_import_barn(args: argparse.Namespace) -> int:
    out = build_barn_suite(Path(args.out), args.source, repeats=args.repeats)
    print(f"built barn-v0 in {out}")
    return 0


def _floats(text: str, count: int, flag: str) -> tuple[float, ...]:
    try:
        values = tuple(float(v) for v in text.split(","))
    except ValueError:
        values = ()
    if len(values) != count:
        raise ScenegenError(f"{flag} {text!r} must be {count} comma-separated numbers")
    return values


def register(sub: argparse._SubParsersAction) -> None:
    """Adds ``import sdf|map|barn`` to the top-level subparsers."""
    imp = sub.add_parser("import", help="import the field's worlds: Gazebo SDF, BARN, map_server maps").add_subparsers(
        dest="import_cmd", required=True
    )
    sdf = imp.add_parser("sdf", help="a Gazebo SDF world (static boxes and cylinders) -> a scene folder")
    sdf.add_argument("world", help="the .world / .sdf file")
    sdf.add_argument("--out", required=True, help="scene folder to write")
    sdf.add_argument("--id", default=None, help="scene id (default: the file name)")
    sdf.add_argument("--bounds", default=None, help="xmin,ymin,xmax,ymax of the world that becomes the scene, m")
    sdf.add_argument("--resolution", type=float, default=0.05, help="map resolution of the folder, m/px")
    sdf.set_defaults(func=_cmd_import_sdf)
    imap = imp.add_parser("map", help="an occupancy map (map_server YAML, PNG/PGM) -> a scene folder of boxes")
    imap.add_argument("map", help="the .yaml (or a bare image)")
    imap.add_argument("--out", required=True, help="scene folder to write")
    imap.add_argument("--id", default=None, help="scene id (default: the file name)")
    imap.add_argument("--unknown-as", choices=("occupied", "free"), default="occupied")
    imap.add_argument("--resolution", type=float, default=None, help="m/px of a bare image (default 0.05)")
    imap.set_defaults(func=_cmd_import_map)
    barn = imp.add_parser("barn", help="BARN's 300 worlds -> suite barn-v0")
    barn.add_argument("source", help="BARN's folder (holding BARN/world_N.world, path_N.npy) or its .tar.xz")
    barn.add_argument("--out", required=True, help="suite folder to write")
    barn.add_argument("--repeats", type=int, default=1,
                      help="runs per world: BARN's start, then repeats from seeded jittered starts (default 1)")
    barn.set_defaults(func=_cmd_import_barn)
