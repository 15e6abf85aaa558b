"""``scenebench run | summary``: thin command-line layers over :mod:`benchmark.runner` and :mod:`benchmark.results`."""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import pandas as pd

from benchmark.errors import BenchmarkError
from benchmark.results import format_summary, read_journal, summarize, to_frame
from benchmark.runner import RunConfig, run

__all__ = ["register"]


def _cmd_run(args: argparse.Namespace) -> int:
    try:
        kwargs = json.loads(args.policy_kwargs) if args.policy_kwargs else {}
    except json.JSONDecodeError as err:
        raise BenchmarkError(f"--policy-kwargs {args.policy_kwargs[:80]!r} is not JSON ({err.msg}); give an object "
                             'such as \'{"gain": 2.0}\'') from None  # fmt: skip
    cfg = RunConfig(
        suite=args.suite,
        policy=args.policy,
        out=Path(args.out),
        scenes=tuple(args.scenes.split(",")) if args.scenes else None,
        episodes=args.episodes,
        workers=args.workers,
        slots=args.slots,
        backend=args.backend,
        ray_address=args.ray_address,
        mcap=not args.no_mcap,
        resume=args.resume,
        seed=args.seed,
        time_limit_s=args.time_limit,
        step_timeout_s=args.step_timeout,
        isolate=not args.in_process,
        policy_kwargs=kwargs,
        log_map_every=args.log_map_every,
    )
    out = run(cfg)
    print(format_summary(summarize(to_frame(read_journal(out)))))
    print(f"\nresults: {out / 'episodes.parquet'}, {out / 'episodes.csv'}; manifest: {out / 'manifest.json'}")
    return 0


def load_run_table(run_dir: str | Path) -> pd.DataFrame:
    """The episodes table of a run folder (from its journal, so unfinished runs show too)."""
    path = Path(run_dir)
    if not (path / "episodes.jsonl").exists() and not (path / "episodes.parquet").exists():
        raise BenchmarkError(f"{str(path)!r} holds no episodes; give a folder written by `scenebench run`")
    rows = read_journal(path)
    if rows:
        return to_frame(rows)
    if not (path / "episodes.parquet").exists():
        raise BenchmarkError(f"{str(path)!r} holds no readable episode (episodes.jsonl has no valid row, there is no "
                             "episodes.parquet); rerun `scenebench run` into a fresh --out")  # fmt: skip
    return pd.read_parquet(path / "episodes.parquet")


def _cmd_summary(args: argparse.Namespace) -> int:
    summary = summarize(load_run_table(args.run_dir))
    print(summary.to_json(orient="records") if args.json else format_summary(summary))
    return 0


def register(sub: argparse._SubParsersAction) -> None:
    """Adds ``run`` and ``summary``."""
    r = sub.add_parser("run", help="run a policy across a suite (one row per episode)")
    r.add_argument("--suite", required=True, help="suite name or folder")
    r.add_argument("--scenes", default=None, help="comma-separated scene ids (default: all)")
    r.add_argument("--episodes", type=int, default=None, help="first K fixed episodes per scene (default: all)")
    r.add_argument(
        "--policy", required=True, help="apf, dwa, straight, random, dqn:DIR, td3:DIR, module:factory, file.py"
    )
    r.add_argument("--policy-kwargs", default=None, help="JSON object of policy factory arguments")
    r.add_argument("--out", required=True, help="run folder")
    r.add_argument("--workers", type=int, default=1, help="worker processes (local) or parallel Ray tasks")
    r.add_argument(
        "--slots", type=int, default=8, help="episodes per local worker in lock-step, one policy round trip per step"
    )
    r.add_argument("--backend", choices=("local", "ray"), default="local")
    r.add_argument("--ray-address", default=None, help="existing Ray cluster (default: start a local one)")
    r.add_argument("--no-mcap", action="store_true", help="do not log episodes to MCAP")
    r.add_argument("--resume", action="store_true", help="finish an interrupted run in --out")
    r.add_argument("--seed", type=int, default=0)
    r.add_argument("--time-limit", type=float, default=200.0, help="simulated seconds per episode (default 200)")
    r.add_argument("--step-timeout", type=float, default=5.0, help="wall-clock seconds per policy step")
    r.add_argument("--in-process", action="store_true", help="run the policy in the worker (no isolation)")
    r.add_argument("--log-map-every", type=int, default=1, help="log the local map every k-th step (0: never)")
    r.set_defaults(func=_cmd_run)
    s = sub.add_parser("summary", help="per-scene table of a run: SR (95%% CI), SPL, BARN, collision/timeout rates")
    s.add_argument("run_dir")
    s.add_argument("--json", action="store_true")
    s.set_defaults(func=_cmd_summary)
