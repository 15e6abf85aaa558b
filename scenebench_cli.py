"""The ``scenebench`` command: gathers each package's ``cli.register`` into one parser.

It sits outside the four packages because it is the one place that imports all of them; every subcommand is a
thin layer over a public function, and any :class:`ScenebenchError` becomes one line on stderr with exit code 2.
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence
from pathlib import Path

from benchmark import cli as benchmark_cli
from benchmark import plot_cli, study_cli
from benchmark.agents import cli as agents_cli
from leaderboard import cli as leaderboard_cli
from metrics.errors import ScenebenchError
from scenegen import cli as scenegen_cli
from scenegen.importers import cli as importers_cli

__all__ = ["build_parser", "main"]


def _cmd_demo(args: argparse.Namespace) -> int:
    from scenebench_demo import DemoSettings, run_demo

    settings = DemoSettings.quick() if args.quick else DemoSettings()
    run_demo(Path(args.out), settings, Path(args.db) if args.db else None)
    return 0


def build_parser() -> argparse.ArgumentParser:
    """The full ``scenebench`` argument parser."""
    parser = argparse.ArgumentParser(
        prog="scenebench", description="Scene-similarity benchmark for robot navigation (Lian & Zhang)."
    )
    sub = parser.add_subparsers(dest="command", required=True)
    demo = sub.add_parser("demo", help="run the main job on its embedded defaults")
    demo.add_argument("--out", default="runs/demo", help="output folder (default: runs/demo)")
    demo.add_argument("--quick", action="store_true", help="fewer episodes and maps: the same pipeline in ~3 minutes")
    demo.add_argument("--db", default=None, help="leaderboard database (default: OUT/leaderboard.sqlite)")
    demo.set_defaults(func=_cmd_demo)
    scenegen_cli.register(sub)
    importers_cli.register(sub)
    similarity = scenegen_cli.register_similarity(sub)
    benchmark_cli.register_similarity_run(similarity)
    benchmark_cli.register_ss_train(similarity)
    benchmark_cli.register_similarity_maps(similarity)
    benchmark_cli.register_fit(sub)
    scenegen_cli.register_curriculum(sub)
    benchmark_cli.register(sub)
    plot_cli.register(sub)
    leaderboard_cli.register(sub)
    agents_cli.register(sub)
    study_cli.register(sub)
    return parser


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the console script; returns the exit code."""
    args = build_parser().parse_args(argv)
    try:
        return int(args.func(args) or 0)
    except ScenebenchError as err:
        print(f"scenebench: error: {err}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print("scenebench: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":
    sys.exit(main())
