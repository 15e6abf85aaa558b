"""Scene generation throughput per family, on one core: generation alone and with every export.

Prints one JSON line: for each family, scenes/s for ``generate_scene`` alone and for generation plus
``export_scene`` (scene.json, map.png + map.yaml, scene.urdf, meshes), both measured in this run over the same
seeds, with their ratio, and whether the 20 scenes/s target with all exports holds.

    .venv/bin/python perf/scenegen.py [--scenes 40]
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import sys
import tempfile
import time
from pathlib import Path

# This script is named like the package it measures: keep its own folder off the import path.
sys.path[:] = [p for p in sys.path if Path(p or ".").resolve() != Path(__file__).resolve().parent]

import cv2

from scenegen.export import export_scene
from scenegen.families import family_ids, generate_scene

TARGET_WITH_EXPORTS = 20.0


def measure(family: str, seeds: range, out: Path | None) -> float:
    """Scenes per second over ``seeds`` (exporting into ``out`` when given)."""
    start = time.perf_counter()
    for seed in seeds:
        scene = generate_scene(family, seed=seed)
        if out is not None:
            export_scene(scene, out / scene.id)
    return len(seeds) / (time.perf_counter() - start)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenes", type=int, default=40, help="scenes per family and mode")
    args = parser.parse_args()
    if hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {sorted(os.sched_getaffinity(0))[0]})
    cv2.setNumThreads(1)
    seeds = range(1000, 1000 + args.scenes)
    results = {}
    with tempfile.TemporaryDirectory() as tmp:
        for family in family_ids():
            measure(family, range(2), None)  # warm caches and imports
            gen = measure(family, seeds, None)
            full = measure(family, seeds, Path(tmp) / family)
            results[family] = {
                "generate_per_s": round(gen, 1),
                "with_exports_per_s": round(full, 1),
                "export_slowdown": round(gen / full, 2),
            }
    worst = min(r["with_exports_per_s"] for r in results.values())
    print(
        json.dumps(
            {
                "bench": "scenegen",
                "cores": 1,
                "scenes_per_family": args.scenes,
                "python": platform.python_version(),
                "families": results,
                "min_with_exports_per_s": worst,
                "target_with_exports_per_s": TARGET_WITH_EXPORTS,
                "target_met": worst >= TARGET_WITH_EXPORTS,
            }
        )
    )


if __name__ == "__main__":
    main()
