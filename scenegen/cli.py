"""``scenebench generate | suite | scene``: thin command-line layers over scenegen's public functions."""

from __future__ import annotations

import argparse
import json
import time
from pathlib import Path
from typing import Any

from tqdm import tqdm

from scenegen.errors import ConfigError, ScenegenError
from scenegen.export import export_scene, load_grid, load_occupancy, load_scene
from scenegen.families import family_ids, generate_scene, get_family
from scenegen.mapio import load_map
from scenegen.occupancy import resample, same_resolution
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
    created = not out.exists()
    try:  # fail on an unwritable --out before the progress bar starts
        out.mkdir(parents=True, exist_ok=True)
    except OSError as err:
        raise ScenegenError(
            f"cannot create output folder {str(out)!r} ({err.strerror}); choose a writable --out"
        ) from None
    folders = []
    try:
        for s in tqdm(
            range(seed, seed + count), desc=f"generating {fam.id}", unit="scene", disable=not progress or count < 2
        ):
            scene = generate_scene(fam.id, overrides, seed=s)
            folders.append(export_scene(scene, out / scene.id))
    except ScenegenError:
        if created and not any(out.iterdir()):  # a refused first scene leaves no empty --out behind
            out.rmdir()
        raise
    return folders


def _cmd_generate(args: argparse.Namespace) -> int:
    if args.target_similarity is not None:
        from scenegen.curriculum import SimilarityCache, generate_to_similarity, resolve_scene

        if args.reference is None:
            raise ConfigError("--target-similarity needs --reference SUITE/SCENE")
        try:
            lo, hi = (float(v) for v in args.target_similarity.split(":"))
        except ValueError:
            raise ConfigError(f"--target-similarity {args.target_similarity!r} must be LO:HI, e.g. 0.5:0.6") from None
        presets = [parse_overrides(args.set)] if args.set else None
        folders, report = generate_to_similarity(
            args.family,
            resolve_scene(args.reference),
            (lo, hi),
            args.count,
            Path(args.out),
            args.seed,
            args.budget,
            SimilarityCache(args.cache),
            presets,
        )
        print(json.dumps(report))
    else:
        folders = generate_scenes(args.family, parse_overrides(args.set), args.count, args.seed, Path(args.out))
    print(f"wrote {len(folders)} scene(s) to {args.out}")
    return 0


def _cmd_suite_build(args: argparse.Namespace) -> int:
    out = build_suite(args.name, args.root, only=args.scenes.split(",") if args.scenes else None, source=args.source)
    print(f"built {args.name} in {out}")
    return 0


def _cmd_suite_list(args: argparse.Namespace) -> int:
    for name in sorted(SUITES):
        spec = get_suite_spec(name)
        built = (suite_dir(name, args.root) / "suite.json").exists()
        scenes = f"{len(spec.scenes):4d} scenes" if spec.builder is None else "imported   "
        print(f"{name:16s} {scenes} x {spec.episodes_per_scene:3d} episodes  {'built' if built else 'not built'}")
    return 0


def _cmd_suite_show(args: argparse.Namespace) -> int:
    print_suite_summary(args.name, args.root)
    if args.png:
        suite = load_suite(args.name, args.root)
        entries = suite.scenes[: args.limit]
        maps = [e.map() for e in entries]
        markers = [{"start": [m.world_to_cell(*ep.start[:2]) for ep in e.episodes()],
                    "goal": [m.world_to_cell(*ep.goal) for ep in e.episodes()]}
                   for m, e in zip(maps, entries, strict=True)]  # fmt: skip
        write_montage(args.png, [m.grid for m in maps], [f"{e.id} {e.spec.family}" for e in entries], scale=2,
                      markers=markers)  # fmt: skip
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
            f"{entry.id:10s} {summary['family']:20s} {summary['seed'] if summary['seed'] is not None else '-':>6} "
            f"{summary['free_share']:6.3f} "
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
            from scenegen.occupancy import OccupancyMap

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
    gen.add_argument("--reference", default=None, help="SUITE/SCENE for --target-similarity")
    gen.add_argument("--target-similarity", default=None, metavar="LO:HI", help="keep scenes with SS_global in band")
    gen.add_argument("--budget", type=int, default=200, help="most scenes drawn when targeting a similarity")
    gen.add_argument("--cache", default=None, help="SS_global cache file")
    gen.set_defaults(func=_cmd_generate)

    suite = sub.add_parser("suite", help="build, list and show benchmark suites").add_subparsers(
        dest="suite_cmd", required=True
    )
    build = suite.add_parser("build", help="build a suite from its seeds")
    build.add_argument("name")
    build.add_argument("--root", default=None, help="parent folder (default: the shipped data/suites)")
    build.add_argument("--scenes", default=None, help="comma-separated scene ids to build (default: all)")
    build.add_argument("--from", dest="source", default=None,
                       help="data an imported suite is built from (barn-v0: BARN's folder or .tar.xz; default: the"
                       " copy under data/)")  # fmt: skip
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


# -- similarity (lives here because it reads maps with scenegen's loaders; the numerics are metrics') ----------
def _cmd_similarity_global(args: argparse.Namespace) -> int:
    import numpy as np

    from metrics.errors import MetricsError
    from metrics.similarity import ss_global

    if args.angle_step < 1 or 360 % args.angle_step:
        raise MetricsError(f"--angle-step {args.angle_step} must divide 360 (1, 2, 5, 10, ...)")
    train, test = load_occupancy(args.train), load_occupancy(args.test)
    if args.resample and train.resolution != test.resolution:
        # the finer map goes to the coarser one's resolution (a coarse cell cannot be split without inventing detail)
        coarse = max(train.resolution, test.resolution)
        train, test = resample(train, coarse), resample(test, coarse)
    same_resolution(train, test, f"similarity global {args.train} {args.test}")
    start = time.perf_counter()
    result = ss_global(
        np.asarray(train.grid),
        np.asarray(test.grid),
        window=args.window,
        stride=args.stride,
        angles=range(args.angle_step, 361, args.angle_step),
        method=args.method,
    )
    out = {
        "ss_global": result.score,
        "resolution": train.resolution,
        "n_windows": result.n_templates,
        "n_constant": result.n_constant,
        "seconds": round(time.perf_counter() - start, 4),
    }
    _print_result(out, args.json)
    return 0


def _cmd_similarity_local(args: argparse.Namespace) -> int:
    import numpy as np

    from metrics.errors import MetricsError
    from metrics.similarity import global_obstacle_map, ss_score, visit_weights

    grid = load_grid(args.train_map)
    maps = _load_array(args.local_maps, key="maps")
    if maps.ndim == 4 and maps.shape[1] == 3:  # logged local maps [M_o, M_p, M_g]: Eq. 14 matches M_o
        maps = maps[:, 0]
    if maps.ndim != 3:
        raise MetricsError(f"{args.local_maps}: 'maps' must have shape (N, 60, 60) (or (N, 3, 60, 60), logged maps "
                           f"whose obstacle channel is used), got {maps.shape}")  # fmt: skip
    weights = None
    if args.weights is not None:
        if args.n_max is None:
            raise MetricsError("--weights needs --n-max (the visit count at which the weight saturates, Eq. 13)")
        weights = visit_weights(_load_array(args.weights), args.n_max)
    elif args.n_max is not None:
        raise MetricsError("--n-max is given without --weights COUNTS.npy")
    start = time.perf_counter()
    result = ss_score(global_obstacle_map(grid, style=args.style), np.asarray(maps), weights, method=args.method,
                      degenerate=args.degenerate)  # fmt: skip
    out = {
        "ss": result.score,
        "degenerate": args.degenerate,
        "n_maps": result.n_templates,
        "n_constant": result.n_constant,
        "constant_share": result.n_constant / result.n_templates,
        "weighted": result.weighted,
        "seconds": round(time.perf_counter() - start, 4),
    }
    _print_result(out, args.json)
    return 0


def _load_array(path: str, key: str | None = None):
    """The array in a .npy file, or the array ``key`` of a .npz file."""
    import numpy as np

    from metrics.errors import MetricsError

    try:
        with open(path, "rb") as fh:
            data = np.load(fh, allow_pickle=False)
            is_archive = hasattr(data, "files")
            value = data[key] if is_archive and key in data.files else data
    except (OSError, ValueError, EOFError) as err:
        raise MetricsError(f"cannot read {path} ({type(err).__name__}: {err}); give a NumPy .npy/.npz file") from None
    if key is not None and not (is_archive and key in data.files):
        raise MetricsError(f"{path} must be an .npz holding an array named {key!r} (np.savez(path, {key}=array))")
    if key is None and is_archive:
        raise MetricsError(f"{path} is an .npz archive; give a .npy file holding one array")
    return value


def _print_result(out: dict[str, Any], as_json: bool) -> None:
    print(json.dumps(out) if as_json else "\n".join(f"{k:12s} {v}" for k, v in out.items()))


def register_similarity(sub: argparse._SubParsersAction) -> argparse._SubParsersAction:
    """Adds ``similarity global|local``; returns the ``similarity`` subparsers so other packages can add theirs."""
    sim = sub.add_parser("similarity", help="SS_global and SS_local (paper Sec. V)").add_subparsers(
        dest="similarity_cmd", required=True
    )
    glob = sim.add_parser("global", help="SS_global of TEST against TRAIN (Eqs. 16-17)")
    glob.add_argument("train", help="training map: map_server YAML, PNG/PGM, scene folder or scene.json")
    glob.add_argument("test", help="test map, same forms")
    glob.add_argument("--window", type=int, default=60, help="window side, px (default 60)")
    glob.add_argument("--stride", type=int, default=20, help="window stride, px (default 20)")
    glob.add_argument("--angle-step", type=int, default=10, help="rotation step, degrees (default 10)")
    glob.add_argument("--method", choices=("fast", "reference"), default="fast")
    glob.add_argument("--resample", action="store_true",
                      help="maps of different resolutions: resample the finer to the coarser (default: refuse)")
    glob.add_argument("--json", action="store_true", help="print one JSON object")
    glob.set_defaults(func=_cmd_similarity_global)
    loc = sim.add_parser("local", help="SS of local obstacle maps against a training map (Eq. 14)")
    loc.add_argument("train_map", help="training scene's occupancy map (YAML, PNG/PGM, scene folder or JSON)")
    loc.add_argument("local_maps", help=".npz with an array 'maps' of shape (N, 60, 60), 1 = obstacle (`scenebench "
                     "similarity maps LOG.mcap --out FILE.npz` writes one from episode logs)")  # fmt: skip
    loc.add_argument("--style", choices=("outline", "filled"), default="outline", help="global obstacle map style")
    loc.add_argument("--weights", default=None, help="visit counts COUNTS.npy of the training map's shape (Eq. 13)")
    loc.add_argument("--n-max", type=float, default=None, help="N_max of Eq. 13")
    loc.add_argument("--method", choices=("fast", "reference"), default="fast")
    loc.add_argument("--degenerate", choices=("skip", "opencv"), default="skip",
                     help="constant (e.g. empty) local maps: left out (default) or scored 1 (OpenCV's rule)")
    loc.add_argument("--json", action="store_true", help="print one JSON object")
    loc.set_defaults(func=_cmd_similarity_local)
    return sim


# -- curricula -------------------------------------------------------------------------------------------------
def _cmd_curriculum(args: argparse.Namespace) -> int:
    from scenegen.curriculum import (
        COMPLEXITY_MEASURES,
        SimilarityCache,
        build_curriculum,
        cover,
        resolve_pool,
        resolve_scene,
    )

    cache = SimilarityCache(args.cache)
    pool, seen = [], set()
    for spec in args.pool:  # several --pool specs mix suites; a scene named twice counts once
        for scene in resolve_pool(spec):
            if (scene.suite, scene.id, str(scene.path)) not in seen:
                seen.add((scene.suite, scene.id, str(scene.path)))
                pool.append(scene)
    start = time.perf_counter()
    if args.cover:
        tests = resolve_pool(args.cover)
        result = cover(pool, tests, args.budget, args.objective, cache, seed=args.seed, progress=True)
        data = {
            "format": "scenebench-cover",
            "version": 1,
            "pool": args.pool[0] if len(args.pool) == 1 else args.pool,
            "tests": args.cover,
            "objective": args.objective,
            "budget": args.budget,
            "chosen": [{"id": pool[i].id, "suite": pool[i].suite, "path": str(pool[i].path)} for i in result.chosen],
            "coverage": result.coverage,
            "random_mean": result.random_mean,
            "random_best": result.random_best,
        }
        print(
            f"coverage ({args.objective}) {result.coverage:.4f} vs random {result.random_mean:.4f} "
            f"(best of 200 random {result.random_best:.4f})"
        )
    else:
        if args.reference is None:
            raise ConfigError("curriculum needs --reference SUITE/SCENE (or --cover TEST --budget K)")
        if args.complexity not in COMPLEXITY_MEASURES:
            raise ConfigError(f"--complexity {args.complexity!r} is unknown; use one of {sorted(COMPLEXITY_MEASURES)}")
        data = build_curriculum(
            pool,
            resolve_scene(args.reference),
            args.order,
            args.stages,
            COMPLEXITY_MEASURES[args.complexity],
            args.complexity,
            cache,
            progress=True,
            reference_first=args.reference_first,
        )
        for stage in data["stages"]:
            print(
                f"stage {stage['stage']}: "
                + ", ".join(s["id"] for s in stage["scenes"][:8])
                + (" ..." if len(stage["scenes"]) > 8 else "")
            )
    try:
        Path(args.out).write_text(json.dumps(data, indent=1) + "\n")
    except OSError as err:
        raise ScenegenError(f"cannot write {args.out!r} ({err.strerror}); choose a writable --out") from None
    print(f"wrote {args.out} in {time.perf_counter() - start:.1f} s (cache: {cache.hits} hits, {cache.misses} misses)")
    return 0


def register_curriculum(sub: argparse._SubParsersAction) -> None:
    """Adds ``curriculum``."""
    cur = sub.add_parser("curriculum", help="order training scenes by similarity/complexity, or pick a cover set")
    cur.add_argument("--pool", required=True, action="append",
                     help="SUITE, SUITE:SPLIT or a folder of scene folders; repeat it to mix suites")  # fmt: skip
    cur.add_argument("--reference", default=None, help="SUITE/SCENE the order refers to (e.g. paper12-v0/a)")
    cur.add_argument("--reference-first", action="store_true",
                     help="a first stage of the reference scene alone, then the ordered pool")  # fmt: skip
    cur.add_argument("--order", choices=("similarity", "complexity", "mixed"), default="similarity")
    cur.add_argument("--complexity", default="blocked_share", help="complexity measure (default blocked_share)")
    cur.add_argument("--stages", type=int, default=3)
    cur.add_argument("--cover", default=None, help="test SUITE or SUITE:SPLIT to cover (cover mode)")
    cur.add_argument("--budget", type=int, default=5, help="training scenes to pick in cover mode")
    cur.add_argument("--objective", choices=("mean", "worst"), default="mean")
    cur.add_argument("--seed", type=int, default=0, help="seed of the random baseline in cover mode")
    cur.add_argument("--cache", default=None,
                     help="SS_global cache file (default $SCENEBENCH_HOME/cache/ss_global.jsonl, else "
                          "~/.cache/scenebench/ss_global.jsonl)")  # fmt: skip
    cur.add_argument("--out", required=True, help="curriculum.json to write")
    cur.set_defaults(func=_cmd_curriculum)
