"""Curriculum timings: ordering a pool against one reference with the fast matcher, cold and cached, and the
acceptance rate of a targeted band. Prints one JSON line.

    .venv/bin/python perf/curriculum.py [--pool procedural-v0] [--reference paper12-v0/a] [--limit N]
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from pathlib import Path

# perf/scenegen.py is named like the package: keep this folder off the import path.
sys.path[:] = [p for p in sys.path if Path(p or ".").resolve() != Path(__file__).resolve().parent]

from scenegen.curriculum import SimilarityCache, build_curriculum, generate_to_similarity, resolve_pool, resolve_scene


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--pool", default="procedural-v0")
    parser.add_argument("--reference", default="paper12-v0/a")
    parser.add_argument("--limit", type=int, default=None, help="first N pool scenes only")
    parser.add_argument("--band", default="0.5:0.7")
    args = parser.parse_args()
    pool = resolve_pool(args.pool)[: args.limit]
    reference = resolve_scene(args.reference)
    lo, hi = (float(v) for v in args.band.split(":"))
    with tempfile.TemporaryDirectory() as tmp:
        cache = SimilarityCache(Path(tmp) / "ss.jsonl")
        start = time.perf_counter()
        build_curriculum(pool, reference, "similarity", stages=3, cache=cache)
        cold = time.perf_counter() - start
        start = time.perf_counter()
        build_curriculum(pool, reference, "similarity", stages=3, cache=SimilarityCache(cache.path))
        cached = time.perf_counter() - start
        _, report = generate_to_similarity(
            "clutter", reference, (lo, hi), 5, Path(tmp) / "gen", seed=0, budget=60, cache=cache, progress=False
        )
    print(
        json.dumps(
            {
                "bench": "curriculum",
                "pool": args.pool,
                "pool_size": len(pool),
                "reference": args.reference,
                "order_cold_s": round(cold, 2),
                "order_cached_s": round(cached, 3),
                "cold_s_per_scene": round(cold / len(pool), 3),
                "cached_speedup": round(cold / cached, 1),
                "targeted_band": [lo, hi],
                "targeted_acceptance_rate": round(report["acceptance_rate"], 3),
                "targeted_tries": report["tries"],
            }
        )
    )


if __name__ == "__main__":
    main()
