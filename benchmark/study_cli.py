"""``scenebench study EXPERIMENT... [--quick] --out DIR``: a thin layer over :func:`benchmark.study.run_study`.

The handler imports the study itself: it pulls in the runner, the matcher and matplotlib, which
``scenebench --help`` must not pay for.
"""

from __future__ import annotations

import argparse
import dataclasses
import shlex
import sys
from pathlib import Path

__all__ = ["register"]

NAMES = ("all", "sslocal", "norms", "observations", "generalization", "sensors", "heldout", "transfer", "barn",
         "curricula")  # fmt: skip
_SIZES = {
    "ss_episodes": "logged episodes per paper12-v0 scene for SS_local (full 100, quick 4)",
    "heldout_scenes": "first K procedural-v0 test scenes (full: all 50, quick 12)",
    "heldout_episodes": "episodes per held-out scene (full 20, quick 2)",
    "sensor_episodes": "episodes of scene a per LiDAR setting (full 100, quick 10)",
    "barn_worlds": "K BARN worlds of barn-v0, evenly spaced, 1 episode each (full: all 300, quick 10)",
    "agents_per_group": "first K agents (by name) of each algorithm/observation group (full: all, quick 2)",
    "n_boot": "bootstrap resamples (full 2000, quick 500)",
}


def _cmd_study(args: argparse.Namespace) -> int:
    from benchmark.study import StudySettings, run_study

    if args.build_curricula:
        from benchmark.study.curricula_arms import CURRICULA_DIR, build_arm_curricula

        for path in build_arm_curricula(Path(args.curricula) if args.curricula else CURRICULA_DIR,
                                        progress=not args.no_progress):  # fmt: skip
            print(f"wrote {path}")

    settings = StudySettings.quick(args.workers) if args.quick else StudySettings.full(args.workers)
    sizes = {k: getattr(args, k) for k in _SIZES if getattr(args, k) is not None}
    if sizes:  # a named size changed: the label says so, and the findings quote the command line
        settings = dataclasses.replace(settings, **sizes, label=f"{settings.label}, resized")
    command = "scenebench " + shlex.join(sys.argv[1:]) if sys.argv[1:2] == ["study"] else "scenebench study"
    path = run_study(args.experiments, settings, args.out, zoo=args.zoo, findings=args.findings, command=command,
                     progress=not args.no_progress, curricula=args.curricula)  # fmt: skip
    print(f"wrote {path}")
    return 0


def register(sub: argparse._SubParsersAction) -> argparse.ArgumentParser:
    """Adds ``study`` to the ``scenebench`` subcommands; returns its parser."""
    p = sub.add_parser("study", help="the paper's experiments over the agent zoo; writes findings.md")
    p.add_argument("experiments", nargs="+", metavar="EXPERIMENT", help=f"one or more of: {', '.join(NAMES)}")
    p.add_argument("--out", required=True, help="study folder (runs, tables, figures); a rerun reuses it")
    p.add_argument("--quick", action="store_true", help="the same pipeline on a slice of episodes and scenes")
    p.add_argument("--zoo", default="data/agents", help="folder of agent folders (default data/agents)")
    p.add_argument("--findings", default=None, help="Markdown file to write (default OUT/findings.md)")
    p.add_argument("--workers", type=int, default=2, help="runner and matcher processes (default 2)")
    p.add_argument("--no-progress", action="store_true", help="no progress bars")
    p.add_argument("--curricula", default=None,
                   help="folder of the curricula experiment's arm files and agents (default data/curricula)")
    p.add_argument("--build-curricula", action="store_true",
                   help="first (re)write the arms' curricula and their SS_global to the test split (tens of "
                        "minutes cold; the SS_global cache makes a rebuild cheap)")  # fmt: skip
    for name, help_ in _SIZES.items():
        p.add_argument("--" + name.replace("_", "-"), type=int, default=None, help=help_)
    p.set_defaults(func=_cmd_study)
    return p
