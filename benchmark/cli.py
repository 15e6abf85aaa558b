"""The benchmark package's command line, thin layers over its public functions: ``scenebench run | summary``
(:mod:`benchmark.runner`, :mod:`benchmark.results`), ``scenebench similarity run | ss-train`` and ``scenebench fit``
(:mod:`benchmark.analysis`). Errors are ``ScenebenchError`` subclasses, which the entry point prints as one line with
exit code 2. (The agents' ``scenebench train`` is :mod:`benchmark.agents.cli`, the CLI of that package.)"""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import TYPE_CHECKING

from benchmark.analysis_options import DEGENERATE_DEFAULT, DEGENERATE_RULES, SS_TRAIN_EPISODES, SS_TRAIN_SEED
from benchmark.errors import BenchmarkError

if TYPE_CHECKING:
    import pandas as pd

# The handlers import the runner, the analysis and pandas themselves: those pull in torch, PyBullet and scipy
# (~6 s), which `scenebench --help` or `suite list` must not pay for.

__all__ = ["register", "register_fit", "register_similarity_maps", "register_similarity_run", "register_ss_train"]


def _cmd_run(args: argparse.Namespace) -> int:
    from benchmark.results import format_summary, read_journal, summarize, to_frame
    from benchmark.runner import RunConfig, run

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
        success_radius_m=args.success_radius,
        robot=args.robot,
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
    import pandas as pd

    from benchmark.results import read_journal, to_frame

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
    from benchmark.results import format_summary, summarize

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
    r.add_argument("--time-limit", type=float, default=None,
                   help="simulated seconds per episode (default: the suite's protocol, 200 s for paper12-v0)")
    r.add_argument("--success-radius", type=float, default=None,
                   help="success radius, m (default: the suite's protocol, 0.25 m for paper12-v0, 1 m for barn-v0)")
    r.add_argument("--robot", default=None,
                   help="robot preset: paper, turtlebot4, jackal (default: the suite's protocol)")
    r.add_argument("--step-timeout", type=float, default=5.0, help="wall-clock seconds per policy step")
    r.add_argument("--in-process", action="store_true", help="run the policy in the worker (no isolation)")
    r.add_argument("--log-map-every", type=int, default=1, help="log the local map every k-th step (0: never)")
    r.set_defaults(func=_cmd_run)
    s = sub.add_parser("summary", help="per-scene table of a run: SR (95%% CI), SPL, BARN, collision/timeout rates")
    s.add_argument("run_dir")
    s.add_argument("--json", action="store_true")
    s.set_defaults(func=_cmd_summary)



def _angles(step: int) -> tuple[int, ...]:
    from benchmark.analysis import AnalysisError

    if step < 1 or 360 % step:
        raise AnalysisError(f"--angle-step {step} must divide 360 (1, 2, 5, 10, ...)")
    return tuple(range(step, 361, step))


def _add_matching(p: argparse.ArgumentParser) -> None:
    """The options that define how local maps are matched (shared by ``similarity run`` and ``ss-train``, whose
    results must agree on them)."""
    p.add_argument("--spacing", type=float, default=0.25, help="metres travelled between local maps (default 0.25)")
    p.add_argument("--n-max", type=float, default=None, help="N_max of Eq. 13 (default: 95th pct of visit counts)")
    p.add_argument("--style", choices=("outline", "filled"), default="outline", help="global obstacle map style")
    p.add_argument("--angle-step", type=int, default=1, help="rotation step of Eq. 14, degrees (default 1)")
    p.add_argument("--coarse", action="store_true", help="approximate angle search (about 3.6x faster)")
    p.add_argument("--max-maps", type=int, default=None, help="at most this many maps per (policy, scene)")
    p.add_argument("--device", default="cpu", help="torch device of the matcher (cpu, cuda)")


def _matching(args: argparse.Namespace) -> dict:
    from metrics.similarity import CoarseSearch

    return {"spacing": args.spacing, "n_max": args.n_max, "style": args.style, "angles": _angles(args.angle_step),
            "coarse": CoarseSearch() if args.coarse else None, "max_maps": args.max_maps, "device": args.device}


def _cmd_similarity_run(args: argparse.Namespace) -> int:
    from benchmark.analysis import similarity_for_run

    table = similarity_for_run(args.run_dir, args.train_scene, args.agent, train_run=args.train_run,
                               degenerate=args.degenerate, seed=args.seed, workers=args.workers,
                               **_matching(args))  # fmt: skip
    cols = ["policy", "scene", "ss_local", "ss_local_opencv", "constant_share", "ss_test", "ss_train", "ss_global",
            "l1", "l2", "n_maps"]  # fmt: skip
    print(table[cols].to_string(index=False, float_format=lambda v: f"{v:.4f}"))
    print(f"\nwrote {Path(args.run_dir) / 'similarity.parquet'}")
    return 0


def register_similarity_run(similarity_subparsers: argparse._SubParsersAction) -> argparse.ArgumentParser:
    """Adds ``similarity run RUN_DIR --train-scene SUITE/SCENE [--agent DIR] [--spacing M]`` to the ``similarity``
    subparsers (:func:`scenegen.cli.register_similarity` returns them); returns the new parser."""
    p = similarity_subparsers.add_parser("run", help="SS_local, SS_global, l1, l2 per (policy, scene) of a run")
    p.add_argument("run_dir", help="run folder (scenebench run --out), with MCAP logs")
    p.add_argument("--train-scene", required=True, help="training scene SUITE/SCENE, e.g. paper12-v0/a")
    p.add_argument("--agent", default=None,
                   help="agent folder: visits.npy (Eq. 13 weights) and its ss_train.json; default unweighted")
    p.add_argument("--train-run", default=None,
                   help="run folder with the policies' episodes in the training scene (SS_train, Eq. 15)")
    _add_matching(p)
    p.add_argument("--degenerate", choices=DEGENERATE_RULES, default=DEGENERATE_DEFAULT,
                   help="constant (e.g. empty) local maps: skip them (default) or score them 1 (OpenCV's rule)")
    p.add_argument("--seed", type=int, default=0, help="seed of the --max-maps draw")
    p.add_argument("--workers", type=int, default=None,
                   help="processes matching the (policy, scene) groups (default: the usable cores)")
    p.set_defaults(func=_cmd_similarity_run)
    return p


def _cmd_ss_train(args: argparse.Namespace) -> int:
    from benchmark.analysis import agent_ss_train

    record = agent_ss_train(args.agent_dir, episodes=args.episodes, seed=args.seed, workers=args.workers,
                            work_dir=args.work_dir, **_matching(args))  # fmt: skip
    score = record["score"]
    print(f"SS_train {score['skip']:.4f} (constant maps skipped), {score['opencv']:.4f} (OpenCV's rule) from "
          f"{record['n_maps']} local maps ({record['n_constant']} constant) of {record['episodes']} episodes; "
          f"validation SR {record['validation_sr']:.3f}")  # fmt: skip
    print(f"wrote {Path(args.agent_dir) / 'ss_train.json'}")
    return 0


def _cmd_similarity_maps(args: argparse.Namespace) -> int:
    import numpy as np

    from benchmark.analysis import AnalysisError, local_obstacle_maps

    files: list[Path] = []
    for given in map(Path, args.logs):
        files += sorted(given.rglob("*.mcap")) if given.is_dir() else [given]
    if not files:
        raise AnalysisError(f"{' '.join(args.logs)!r} holds no .mcap episode log; give the logs of a `scenebench run`")
    parts = [local_obstacle_maps(f, spacing=args.spacing) for f in files]
    maps = np.concatenate(parts) if parts else np.zeros((0, 60, 60), np.uint8)
    episode = np.concatenate([np.full(len(m), i, np.int64) for i, m in enumerate(parts)])
    out = Path(args.out)
    try:
        out.parent.mkdir(parents=True, exist_ok=True)
        np.savez_compressed(out, maps=maps, episode=episode, files=np.array([str(f) for f in files]))
    except OSError as err:
        raise AnalysisError(f"cannot write --out {args.out!r} ({err.strerror}); give a writable path") from None
    print(f"wrote {out}: {len(maps)} local obstacle maps {maps.shape[1:]} of {len(files)} episode(s), one every "
          f"{args.spacing:g} m travelled")  # fmt: skip
    return 0


def register_similarity_maps(similarity_subparsers: argparse._SubParsersAction) -> argparse.ArgumentParser:
    """Adds ``similarity maps LOG... --out FILE.npz``: the local obstacle maps M_o of episode logs, sampled as
    ``similarity run`` samples them, in the form ``similarity local`` reads."""
    p = similarity_subparsers.add_parser(
        "maps", help="local obstacle maps (M_o) of episode logs, as the .npz that `similarity local` reads"
    )
    p.add_argument("logs", nargs="+", help="episode logs (.mcap) or folders holding them (a run's mcap/ folder)")
    p.add_argument("--out", required=True, help=".npz to write: maps (N, 60, 60) uint8, episode (N,), files")
    p.add_argument("--spacing", type=float, default=0.25, help="metres travelled between maps (default 0.25)")
    p.set_defaults(func=_cmd_similarity_maps)
    return p


def register_ss_train(similarity_subparsers: argparse._SubParsersAction) -> argparse.ArgumentParser:
    """Adds ``similarity ss-train AGENT_DIR`` (the SS_train an agent folder ships) to the ``similarity`` subparsers."""
    p = similarity_subparsers.add_parser(
        "ss-train", help="compute the SS_train an agent ships (Eq. 15), from fresh episodes in its training scene"
    )
    p.add_argument("agent_dir", help="agent folder (scenebench train --out)")
    p.add_argument("--episodes", type=int, default=SS_TRAIN_EPISODES,
                   help=f"validation episodes in the training scene (default {SS_TRAIN_EPISODES})")
    p.add_argument("--seed", type=int, default=SS_TRAIN_SEED,
                   help=f"seed of those episodes, never the suite's (default {SS_TRAIN_SEED})")
    _add_matching(p)
    p.add_argument("--workers", type=int, default=1, help="runner workers (default 1)")
    p.add_argument("--work-dir", default=None,
                   help="folder for the validation run (resumable; default a temporary one, removed afterwards)")
    p.set_defaults(func=_cmd_ss_train)
    return p


def _cmd_fit(args: argparse.Namespace) -> int:
    from benchmark.analysis import fit_runs

    page = fit_runs(args.run_dirs, args.similarity, args.out, seed=args.seed, n_boot=args.n_boot, bins=args.bins,
                    degenerate=args.degenerate)  # fmt: skip
    print(f"wrote {page}")
    return 0


def register_fit(sub: argparse._SubParsersAction) -> argparse.ArgumentParser:
    """Adds ``fit RUN_DIR... [--similarity FILE] --out REPORT_DIR`` to the top-level subparsers; returns it."""
    p = sub.add_parser("fit", help="fit SR against similarity and complexity; write tables, plots, report.html")
    p.add_argument("run_dirs", nargs="+", help="run folders (episodes pooled)")
    p.add_argument("--similarity", default=None, help="similarity table (Parquet/CSV); default each run's own")
    p.add_argument("--out", required=True, help="report folder")
    p.add_argument("--seed", type=int, default=0, help="bootstrap seed (default 0)")
    p.add_argument("--n-boot", type=int, default=1000, help="bootstrap resamples (default 1000)")
    p.add_argument("--bins", type=int, default=9, help="bins of the binned view (default 9, as the paper)")
    p.add_argument("--degenerate", choices=DEGENERATE_RULES, default=DEGENERATE_DEFAULT,
                   help="which SS_local to fit: constant local maps skipped (default) or OpenCV's rule")
    p.set_defaults(func=_cmd_fit)
    return p
