"""``scenebench plot episode | run``: pictures of what happened, thin layers over :mod:`benchmark.trajectory_plots`.

The handlers import matplotlib and the plotting module themselves: matplotlib, the log reader and the scene
rasteriser cost ~1 s, which ``scenebench --help`` must not pay for.
"""

from __future__ import annotations

import argparse
from pathlib import Path

__all__ = ["register"]


def _cmd_plot_episode(args: argparse.Namespace) -> int:
    from benchmark.trajectory_plots import plot_episode

    path = plot_episode(Path(args.episode), Path(args.out) if args.out else None, dpi=args.dpi,
                        success_radius_m=args.success_radius, robot_radius_m=args.robot_radius)  # fmt: skip
    print(f"wrote {path}")
    return 0


def _cmd_plot_run(args: argparse.Namespace) -> int:
    from benchmark.trajectory_plots import plot_run

    path = plot_run(Path(args.run_dir), args.scene, Path(args.out) if args.out else None, dpi=args.dpi)
    print(f"wrote {path}")
    return 0


def register(sub: argparse._SubParsersAction) -> argparse.ArgumentParser:
    """Adds ``plot episode EPISODE.mcap [--out PNG]`` and ``plot run RUN_DIR [--scene X] [--out PNG]`` to the
    ``scenebench`` subcommands; returns the ``plot`` parser."""
    plot = sub.add_parser("plot", help="pictures of what happened: one episode log, or a scene's runs")
    kinds = plot.add_subparsers(dest="plot_command", required=True)
    e = kinds.add_parser("episode", help="one episode's MCAP log on its scene's map: trajectory, scan, outcome")
    e.add_argument("episode", metavar="EPISODE.mcap", help="episode log (RUN/mcap/<scene>/episode_XXXX.mcap)")
    e.add_argument("--out", default=None, help="PNG to write (default: the log's path with .png)")
    e.add_argument("--dpi", type=float, default=120.0, help="dots per inch (default 120)")
    e.add_argument("--success-radius", type=float, default=None,
                   help="success radius, m (default: the run's manifest; not drawn when unknown)")  # fmt: skip
    e.add_argument("--robot-radius", type=float, default=None,
                   help="footprint radius, m (default: the run's robot, else the default robot)")  # fmt: skip
    e.set_defaults(func=_cmd_plot_episode)
    r = kinds.add_parser("run", help="every logged trajectory of one scene of a run, coloured by outcome")
    r.add_argument("run_dir", metavar="RUN_DIR", help="run folder (the --out of `scenebench run`)")
    r.add_argument("--scene", default=None, help="scene id (default: the run's only scene)")
    r.add_argument("--out", default=None, help="PNG to write (default: RUN_DIR/trajectories_<scene>.png)")
    r.add_argument("--dpi", type=float, default=120.0, help="dots per inch (default 120)")
    r.set_defaults(func=_cmd_plot_run)
    return plot
