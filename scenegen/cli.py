"""``scenebench generate | suite | scene``: thin command-line layers over scenegen's public functions."""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any

from tqdm import tqdm

from scenegen.errors import ConfigError
from scenegen.export import export_scene, load_scene
from scenegen.families import family_ids, generate_scene, get_family
from scenegen.mapio import load_map
from scenegen.raster import rasterize
from scenegen.render import write_montage
from scenegen.suites import SUITES, build_suite, get_suite_spec, load_suite, suite_dir, summarize_scene

__all__ = ["generate_scenes", "parse_overrides", "register"]


def parse_overrides(pairs: list[str]) -> dict[str, str]:
    """``["density=0.2", "walls=false"]`` -> ``{"density": "0.2", "walls": "false"}`` (typed later by the family)."""
    out: dict[str, str] = {}
    for pair in pairs:
        key, sep, value = pair.partition("=")
        if not sep or not key:
            raise ConfigError(f"--set {pair!r} is not key=value; write e.g. --set density=0.2")
        out[key.strip()] = value.strip()
    return out


def generate_scenes(
    family: str, overrides: dict[str, Any], count: int, seed: int, out: Path, progress: bool = True
) -> list[Path]:
    """Generates ``count`` scenes with seeds ``seed .. seed + count - 1`` into ``out/<scene id>/``."""
    if count < 1:
        raise ConfigError(f"--count {count} must be >= 1")
    fam = get_family(family)
    folders = []
    for s in tqdm(
        range(seed, seed + count), desc=f"generating {fam.id}", unit="scene", disable=not progress or count < 2
    ):
        scene = generate_scene(fam.id, overrides, seed=s)
        folders.append(export_scene(scene, out / scene.id))
    return folders


def _cmd_generate(args: argparse.Namespace) -> int:
    folders = generate_scenes(args.family, parse_overrides(args.set), args.count, args.seed, Path(args.out))
    print(f"wrote {len(folders)} scene(s) to {args.out}")
    return 0


def _cmd_suite_build(args: argparse.Namespace) -> int:
    out = build_suite(args.name, args.root, only=args.scenes.split(",") if args.scenes else None)
    print(f"built {args.name} in {out}")
    return 0


def _cmd_suite_list(args: argparse.Namespace) -> int:
    for name in sorted(SUITES):
        spec = get_suite_spec(name)
        built = (suite_dir(name, args.root) / "suite.json").exists()
        print(
            f"{name:16s} {len(spec.scenes):4d} scenes x {spec.episodes_per_scene:3d} episodes  "
            f"{'built' if built else 'not built'}"
        )
    return 0


def _cmd_suite_show(args: argparse.Namespace) -> int:
    print_suite_summary(args.name, args.root)
    if args.png:
        suite = load_suite(args.name, args.root)
        entries = suite.scenes[: args.limit]
        write_montage(args.png, [e.map().grid for e in entries], [f"{e.id} {e.spec.family}" for e in entries])
        print(f"wrote {args.png}")
    return 0


def print_suite_summary(name: str, root: str | None = None) -> None:
    """Prints one line per scene of a built suite (family, seed, free share, obstacles, hash)."""
    suite = load_suite(name, root)
    print(f"{suite.name}  ({len(suite.scenes)} scenes, suite hash {suite.suite_hash}, folder {suite.path})")
    print(suite.info["description"])
    print(f"{'scene':10s} {'family':20s} {'seed':>6s} {'free':>6s} {'obst':>5s} {'episodes':>8s}  hash")
    for entry in suite.scenes:
        summary = summarize_scene(entry.scene(), entry.map(), suite.info["robot_radius"])
        print(
            f"{entry.id:10s} {summary['family']:20s} {summary['seed']:6d} {summary['free_share']:6.3f} "
            f"{sum(summary['obstacles'].values()):5d} {len(entry.episodes()):8d}  {summary['hash']}"
        )


def _cmd_scene_show(args: argparse.Namespace) -> int:
    path = Path(args.path)
    if path.suffix in {".yaml", ".yml", ".png", ".pgm"}:
        occupancy = load_map(path)
        info = {
            "map": str(path),
            "shape": list(occupancy.shape),
            "resolution": occupancy.resolution,
            "origin": list(occupancy.origin),
            "free_share": round(float(1 - occupancy.grid.mean()), 4),
        }
    else:
        scene = load_scene(path)
        folder = path if path.is_dir() else path.parent
        occupancy = load_map(folder / "map.yaml") if (folder / "map.yaml").exists() else None
        if occupancy is None:
            from scenegen.mapio import OccupancyMap

            occupancy = OccupancyMap(rasterize(scene), 0.05, (0.0, 0.0, 0.0))
        info = summarize_scene(scene, occupancy)
    print(json.dumps(info) if args.json else "\n".join(f"{k:16s} {v}" for k, v in info.items()))
    return 0


def register(sub: argparse._SubParsersAction) -> None:
    """Adds the scenegen subcommands to the ``scenebench`` parser."""
    gen = sub.add_parser("generate", help="generate scenes of a family into scene folders")
    gen.add_argument("--family", required=True, help=f"family id, one of {', '.join(family_ids())}")
    gen.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="config override (repeatable)")
    gen.add_argument("--count", type=int, default=1, help="number of scenes (seeds SEED .. SEED+COUNT-1)")
    gen.add_argument("--seed", type=int, default=0, help="first seed")
    gen.add_argument("--out", required=True, help="output folder; one sub-folder per scene")
    gen.set_defaults(func=_cmd_generate)

    suite = sub.add_parser("suite", help="build, list and show benchmark suites").add_subparsers(
        dest="suite_cmd", required=True
    )
    build = suite.add_parser("build", help="build a suite from its seeds")
    build.add_argument("name")
    build.add_argument("--root", default=None, help="parent folder (default: the shipped data/suites)")
    build.add_argument("--scenes", default=None, help="comma-separated scene ids to build (default: all)")
    build.set_defaults(func=_cmd_suite_build)
    lst = suite.add_parser("list", help="list registered suites")
    lst.add_argument("--root", default=None)
    lst.set_defaults(func=_cmd_suite_list)
    show = suite.add_parser("show", help="summarise a built suite")
    show.add_argument("name", help="suite name or folder")
    show.add_argument("--root", default=None)
    show.add_argument("--png", default=None, help="also write a picture of the scenes' maps to this PNG")
    show.add_argument("--limit", type=int, default=24, help="scenes in the picture (default 24)")
    show.set_defaults(func=_cmd_suite_show)

    scene = sub.add_parser("scene", help="inspect scenes").add_subparsers(dest="scene_cmd", required=True)
    sshow = scene.add_parser("show", help="summary of a scene folder, scene.json or map YAML")
    sshow.add_argument("path")
    sshow.add_argument("--json", action="store_true", help="print one JSON object")
    sshow.set_defaults(func=_cmd_scene_show)
