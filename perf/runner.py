"""Runner throughput: APF episodes/s on paper12-v0 with 1 and 2 local workers, with the Ray backend, and with one
episode at a time per worker (``slots`` 1) against lock-step lanes (the default 8), on the same episodes in this
run, plus (``--full``) the wall time of the full paper protocol (12 scenes x 100 episodes, APF, 2 workers, default
settings: policy in its own process, MCAP logs). Prints one JSON line.

Targets (issue 5): 2-worker / 1-worker ratio >= 1.7; full protocol <= 600 s on the 2-core machine.

    .venv/bin/python perf/runner.py [--episodes 4] [--full]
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

import pandas as pd

from benchmark.runner import RunConfig, run


def timed(cfg: RunConfig) -> tuple[float, pd.DataFrame]:
    start = time.perf_counter()
    out = run(cfg, progress=False)
    return time.perf_counter() - start, pd.read_parquet(out / "episodes.parquet")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--episodes", type=int, default=4, help="episodes per scene for the 1/2-worker/Ray runs")
    parser.add_argument("--policy", default="apf")
    parser.add_argument("--full", action="store_true", help="also time the full 12 x 100 protocol with 2 workers")
    parser.add_argument("--full-out", default=None, help="keep the full protocol's run folder here (new folder)")
    args = parser.parse_args()
    result: dict = {"bench": "runner", "policy": args.policy, "suite": "paper12-v0"}
    result["episodes_per_scene"] = args.episodes
    with tempfile.TemporaryDirectory() as tmp:
        base = {"suite": "paper12-v0", "policy": args.policy, "episodes": args.episodes}
        t1, one = timed(RunConfig(out=Path(tmp) / "w1", workers=1, **base))
        t2, two = timed(RunConfig(out=Path(tmp) / "w2", workers=2, **base))
        ts, single = timed(RunConfig(out=Path(tmp) / "s1", workers=1, slots=1, **base))
        tr, ray_table = timed(RunConfig(out=Path(tmp) / "ray", workers=2, backend="ray", **base))
        # Ray's fixed start-up (ray.init with 2 CPUs and shutdown), which the Ray run above includes.
        import ray

        start = time.perf_counter()
        ray.init(num_cpus=2, include_dashboard=False, log_to_driver=False)
        ray.shutdown()
        t_ray_start = time.perf_counter() - start
        n = len(one)
        result.update(
            {
                "episodes": n,
                "steps": int(one["steps"].sum()),
                "episodes_per_s_1_worker": round(n / t1, 3),
                "episodes_per_s_2_workers": round(n / t2, 3),
                "ratio_2_over_1": round(t1 / t2, 3),
                "episodes_per_s_ray_2_workers": round(n / tr, 3),
                "ray_overhead_vs_local_2_workers": round(tr / t2 - 1, 3),
                "ray_start_s": round(t_ray_start, 2),
                "ray_overhead_without_start": round((tr - t_ray_start) / t2 - 1, 3),
                "episodes_per_s_1_worker_1_slot": round(n / ts, 3),
                "lanes_speedup_1_worker": round(ts / t1, 3),
                "tables_equal": bool(one.equals(two) and one.equals(ray_table) and one.equals(single)),
                "targets": {"ratio_2_over_1": 1.7, "full_protocol_s": 600},
            }
        )
        if args.full:
            out = Path(args.full_out) if args.full_out else Path(tmp) / "full"
            tf, full = timed(RunConfig(out=out, workers=2, suite="paper12-v0", policy=args.policy))
            result["full_protocol_s"] = round(tf, 1)
            result["full_protocol_sr_per_scene"] = {
                s: round(float((g["outcome"] == "success").mean()), 3) for s, g in full.groupby("scene")
            }
    print(json.dumps(result))


if __name__ == "__main__":
    main()
