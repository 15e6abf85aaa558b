"""Run any policy across a suite: one trustworthy row per episode, in parallel, resumable.

Work is a list of episode tasks (scene, episode index, seed). Tasks run in workers: the main process, local
worker processes, or Ray tasks. What runs inside a worker (caches, one episode, lock-step lanes of ``slots``
episodes sharing one policy process, the episode metrics) is :mod:`benchmark.worker`. The main process alone
appends finished rows to the journal (:mod:`benchmark.results`), so a killed run keeps every finished episode and
``resume`` skips them. Rows do not depend on the backend, the number of workers or slots, or the order tasks ran.
A run folder that stops taking writes (read-only, full, permissions changed) stops the run with one
:class:`RunError` naming the file; the rows already journaled stay intact and ``resume`` finishes the run.
"""

from __future__ import annotations

import dataclasses
import json
import math
import multiprocessing
import os
import platform
import queue
import subprocess
import time
import zlib
from collections.abc import Generator, Iterator, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

import numpy as np
from tqdm import tqdm

from benchmark.env import package_version
from benchmark.errors import BenchmarkError
from benchmark.policies import resolve_policy
from benchmark.results import JOURNAL, append_row, read_journal, write_tables
from benchmark.robot import ROBOTS
from benchmark.worker import (
    CLEARANCE_CAP_M,
    EpisodeTask,
    close_worker_cache,
    lane_process,
    run_episode,
    run_lane,
    worker_init,
)
from metrics.atomic_write import write_atomic
from metrics.errors import ScenebenchError
from scenegen.protocol import DEFAULT_PROTOCOL, Protocol
from scenegen.suites import load_suite

__all__ = ["CLEARANCE_CAP_M", "EpisodeTask", "RunConfig", "RunError", "run", "run_episode"]

MANIFEST_VERSION = 1


class RunError(BenchmarkError, ValueError):
    """A run that cannot start or resume: bad scenes, a mismatching manifest, an unwritable folder."""


@dataclass(frozen=True)
class RunConfig:
    """Everything that defines a run (recorded in ``manifest.json``).

    Attributes:
        suite: Suite name or folder.
        policy: Policy id (see :func:`benchmark.policies.load_policy`).
        out: Run folder.
        scenes: Scene ids to run (default: all of the suite).
        episodes: Run the first K fixed episodes of each scene (default: all).
        workers: Worker processes (local) or parallel Ray tasks.
        slots: Episodes each local worker runs at once in lock-step, served by one policy process in one round
            trip per control period (amortises process switches; rows do not depend on it). 1: one at a time.
        backend: ``local`` (processes on this machine) or ``ray``.
        ray_address: Address of an existing Ray cluster (default: start a local Ray with ``workers`` CPUs).
        mcap: Log every episode to MCAP under ``out/mcap/<scene>/``.
        resume: Continue a run in ``out``, skipping finished episodes.
        seed: Base seed; episode seeds derive from it, the scene and the episode index.
        time_limit_s: Simulated-time limit per episode, s (default: the suite protocol's).
        success_radius_m: Success radius, m (default: the suite protocol's).
        robot: Robot preset (default: the suite protocol's).
        step_timeout_s: Wall-clock seconds the policy may take per ``act``.
        isolate: Run the policy in its own process (default); False runs it in the worker (faster, no timeout).
        policy_kwargs: Keyword arguments of the policy factory.
        suite_root: Parent folder of named suites.
        log_map_every: Log the local map every k-th step (0: never).
    """

    suite: str
    policy: str
    out: Path
    scenes: tuple[str, ...] | None = None
    episodes: int | None = None
    workers: int = 1
    slots: int = 8
    backend: Literal["local", "ray"] = "local"
    ray_address: str | None = None
    mcap: bool = True
    resume: bool = False
    seed: int = 0
    time_limit_s: float | None = None
    success_radius_m: float | None = None
    robot: str | None = None
    step_timeout_s: float = 5.0
    isolate: bool = True
    policy_kwargs: Mapping[str, Any] = field(default_factory=dict)
    suite_root: str | None = None
    log_map_every: int = 1

    def identity(self, protocol: Protocol) -> dict[str, Any]:
        """The fields that must match for ``resume`` (the rest may change between attempts), with the protocol in
        force (the suite's, with this config's overrides), so that leaving an option at the suite's value and
        giving that value are the same run."""
        return {
            "suite": str(self.suite),
            "policy": self.policy,
            "policy_kwargs": dict(self.policy_kwargs),
            "seed": self.seed,
            "time_limit_s": protocol.time_limit_s,
            "success_radius_m": protocol.success_radius_m,
            "robot": protocol.robot,
        }


# Runs written before protocols were stored have no such keys in their identity: they ran DESIGN.md's protocol.
_IDENTITY_BEFORE_PROTOCOLS = {"success_radius_m": DEFAULT_PROTOCOL.success_radius_m, "robot": DEFAULT_PROTOCOL.robot}


def run_protocol(cfg: RunConfig, suite: Any) -> Protocol:
    """The protocol a run uses: the suite's, with the config's overrides.

    Raises:
        RunError: an override out of range (named).
    """
    try:
        return suite.protocol.override(
            time_limit_s=cfg.time_limit_s, success_radius_m=cfg.success_radius_m, robot=cfg.robot
        )
    except ScenebenchError as err:
        raise RunError(f"protocol override: {err}") from None


def episode_seed(base: int, scene: str, episode: int) -> int:
    """Seed of one episode: a hash of (base seed, scene id, episode index), stable across processes."""
    return int(np.random.SeedSequence([base, zlib.crc32(scene.encode()), episode]).generate_state(1)[0])


# -- main side ----------------------------------------------------------------------------------------------------
def _barn_reference(scene_path: Path) -> tuple[float, float]:
    """(path length m, speed m/s) of BARN's optimal time, from the scene's ``barn.json`` (``barn-v0``)."""
    try:
        info = json.loads((scene_path / "barn.json").read_text())
        return float(info["path_length_m"]), float(info["v_max"])
    except (OSError, ValueError, KeyError, TypeError) as err:
        raise RunError(f"{str(scene_path / 'barn.json')!r} is missing or corrupt ({err}); rebuild the suite") from None


def plan(cfg: RunConfig) -> tuple[Any, list[EpisodeTask]]:
    """The suite and every task of the run, in (scene, episode) order."""
    suite = load_suite(cfg.suite, cfg.suite_root)
    protocol = run_protocol(cfg, suite)
    ids = [s.id for s in suite.scenes]
    scenes = list(cfg.scenes) if cfg.scenes else ids
    unknown = [s for s in scenes if s not in ids]
    if unknown:
        raise RunError(f"suite {suite.name} has no scene(s) {unknown}; valid ids: {ids[:24]}")
    tasks = []
    for scene in scenes:
        count = len(suite.scene(scene).episodes())
        k = count if cfg.episodes is None else cfg.episodes
        if not 1 <= k <= count:
            raise RunError(f"--episodes {k} must be in 1..{count} (scene {scene} has {count} fixed episodes)")
        reference = _barn_reference(suite.scene(scene).path) if protocol.reference == "barn" else (None, None)
        for e in range(k):
            tasks.append(EpisodeTask(
                str(suite.path), suite.name, scene, e, episode_seed(cfg.seed, scene, e), cfg.policy,
                dict(cfg.policy_kwargs), str(cfg.out), cfg.mcap, protocol.time_limit_s, cfg.step_timeout_s,
                cfg.isolate, cfg.log_map_every, protocol.success_radius_m, protocol.robot, *reference,
            ))  # fmt: skip
    return suite, tasks


def _git_commit() -> str:
    try:
        out = subprocess.run(["git", "rev-parse", "HEAD"], cwd=Path(__file__).resolve().parent, capture_output=True,
                             text=True, timeout=5, check=False)  # fmt: skip
        return out.stdout.strip() if out.returncode == 0 else "unknown"
    except (OSError, subprocess.SubprocessError):
        return "unknown"


def _write_manifest(cfg: RunConfig, suite: Any, tasks: list[EpisodeTask], status: str) -> None:
    manifest = {
        "format_version": MANIFEST_VERSION,
        "config": {k: (str(v) if isinstance(v, Path) else v) for k, v in dataclasses.asdict(cfg).items()},
        "identity": cfg.identity(run_protocol(cfg, suite)),
        "package_version": package_version(),
        "git_commit": _git_commit(),
        "suite": {"name": suite.name, "path": str(suite.path), "hash": suite.suite_hash},
        "seeds": {f"{t.scene}/{t.episode}": t.seed for t in tasks},
        "episodes": len(tasks),
        "status": status,
        "updated": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
        "python": platform.python_version(),
        "platform": platform.platform(),
    }
    write_atomic(cfg.out / "manifest.json", json.dumps(manifest, indent=1, sort_keys=True, default=str) + "\n")


def _check_resume(cfg: RunConfig, suite: Any) -> None:
    path = cfg.out / "manifest.json"
    if not path.exists():
        if read_journal(cfg.out):
            raise RunError(f"{cfg.out} holds episodes but no manifest.json; it is not a scenebench run folder")
        return
    try:
        old = json.loads(path.read_text())
    except json.JSONDecodeError:
        raise RunError(f"{path} is corrupt; move the folder away or fix the file") from None
    if old.get("suite", {}).get("hash") != suite.suite_hash:
        raise RunError(f"{cfg.out} was run on suite hash {old.get('suite', {}).get('hash')}, not {suite.suite_hash}")
    before = {**_IDENTITY_BEFORE_PROTOCOLS, **old.get("identity", {})}
    now = json.loads(json.dumps(cfg.identity(run_protocol(cfg, suite))))
    mismatch = {k: (before.get(k), v) for k, v in now.items() if before.get(k) != v}
    if mismatch:
        raise RunError(f"cannot resume {cfg.out}: settings differ from the first attempt (old, new): {mismatch}")


def _local_results(tasks: list[EpisodeTask], workers: int, slots: int) -> Generator[dict[str, Any], None, None]:
    if workers > 1:
        yield from _worker_processes(tasks, workers, slots)
        return
    worker_init()
    try:
        yield from run_lane(tasks, slots)
    finally:
        close_worker_cache()


def _worker_processes(tasks: list[EpisodeTask], workers: int, slots: int) -> Iterator[dict[str, Any]]:
    """Runs tasks in ``workers`` spawned processes pulling from one queue; yields rows as episodes end."""
    ctx = multiprocessing.get_context("spawn")
    task_queue, result_queue = ctx.Queue(), ctx.Queue()
    for task in tasks:
        task_queue.put(task)
    for _ in range(workers):
        task_queue.put(None)
    # Not daemonic: a worker starts policy processes of its own. The finally clause below stops them instead.
    procs = [ctx.Process(target=lane_process, args=(task_queue, result_queue, slots, os.getpid()))
             for _ in range(workers)]  # fmt: skip
    for proc in procs:
        proc.start()
    running = workers
    try:
        while running:
            try:
                kind, payload = result_queue.get(timeout=5.0)
            except queue.Empty:
                if not any(p.is_alive() for p in procs) and result_queue.empty():
                    codes = [p.exitcode for p in procs]
                    raise RunError(
                        f"worker processes exited unexpectedly (exit codes {codes}); --resume the run"
                    ) from None
                continue
            if kind == "row":
                yield payload
            elif kind == "done":
                running -= 1
            elif kind == "oserror":  # e.g. an MCAP log the run folder no longer takes: handled as in one process
                raise OSError(*payload)
            else:
                raise RunError(f"a worker crashed; rows so far are kept, --resume finishes the run:\n{payload}")
    finally:
        for proc in procs:
            if proc.is_alive():
                proc.terminate()
        for proc in procs:
            proc.join(10)


def _ray_results(
    tasks: list[EpisodeTask], workers: int, address: str | None, slots: int
) -> Generator[dict[str, Any], None, None]:
    """Ray tasks of up to ``2 * slots`` episodes each, every one a lane (rows come back per Ray task)."""
    try:
        import ray
    except ImportError:
        raise RunError("the Ray backend needs the ray extra: pip install 'scenebench[ray]'") from None
    started = not ray.is_initialized()
    if started:
        if address:
            ray.init(address=address, log_to_driver=False)
        else:
            ray.init(num_cpus=workers, include_dashboard=False, log_to_driver=False)
    remote = ray.remote(num_cpus=1)(_ray_lane)
    # Lanes of up to 2 * slots episodes, but at least four Ray tasks per worker so that they balance.
    size = max(1, min(2 * slots, math.ceil(len(tasks) / (4 * workers)))) if slots > 1 else 1
    pending = [remote.remote(tasks[i : i + size], slots) for i in range(0, len(tasks), size)]
    try:
        while pending:
            done, pending = ray.wait(pending, num_returns=1)
            yield from ray.get(done[0])
    finally:
        for ref in pending:
            ray.cancel(ref, force=True)
        if started:
            ray.shutdown()


def _ray_lane(tasks: list[EpisodeTask], slots: int) -> list[dict[str, Any]]:
    worker_init()  # idempotent: a Ray worker process runs many tasks (and keeps its caches between them)
    return list(run_lane(tasks, slots))


def _check_inputs(cfg: RunConfig) -> None:
    """What must hold before anything is written: finite positive limits, a seed numpy accepts, keyword arguments
    as a mapping, a policy that resolves (a typo is one error, not a run of ``error`` rows)."""
    for flag, value in (("--time-limit", cfg.time_limit_s), ("--step-timeout", cfg.step_timeout_s),
                        ("--success-radius", cfg.success_radius_m)):  # fmt: skip
        if value is None and flag != "--step-timeout":
            continue  # the suite's protocol decides
        if not (isinstance(value, int | float) and math.isfinite(value) and value > 0):
            raise RunError(f"{flag} {value!r} must be a positive number of seconds")
    if not (isinstance(cfg.seed, int) and cfg.seed >= 0):
        raise RunError(f"--seed {cfg.seed!r} must be a non-negative integer")
    if cfg.robot is not None and cfg.robot not in ROBOTS:
        raise RunError(f"--robot {cfg.robot!r} is not a robot preset; use one of {sorted(ROBOTS)}")
    if not isinstance(cfg.policy_kwargs, Mapping):
        kind = type(cfg.policy_kwargs).__name__
        raise RunError(f"--policy-kwargs must be a JSON object ({{\"key\": value}}), got a {kind}")
    resolve_policy(cfg.policy)


def run(cfg: RunConfig, progress: bool = True) -> Path:
    """Runs (or resumes) a suite with a policy; returns the run folder.

    Raises:
        RunError: unknown scenes, bad episode counts, a run folder that cannot be resumed, or an unwritable folder
            (also when it stops taking writes mid-run: the rows written so far are kept for ``resume``).
    """
    if cfg.workers < 1:
        raise RunError(f"--workers {cfg.workers} must be >= 1")
    if cfg.slots < 1:
        raise RunError(f"--slots {cfg.slots} must be >= 1 (1 runs one episode at a time per worker)")
    if cfg.backend not in ("local", "ray"):
        raise RunError(f"--backend {cfg.backend!r} is unknown; use local or ray")
    _check_inputs(cfg)
    suite, tasks = plan(cfg)
    try:
        cfg.out.mkdir(parents=True, exist_ok=True)
    except OSError as err:
        raise RunError(f"cannot create run folder {str(cfg.out)!r} ({err.strerror}); choose a writable --out") from None
    if read_journal(cfg.out) and not cfg.resume:
        raise RunError(f"{cfg.out} already holds results; pass --resume to finish it or choose another --out")
    if cfg.resume:
        _check_resume(cfg, suite)
    done = {(r["scene"], int(r["episode"])) for r in read_journal(cfg.out)}
    todo = [t for t in tasks if (t.scene, t.episode) not in done]
    results: Generator[dict[str, Any], None, None] | None = None
    try:
        _write_manifest(cfg, suite, tasks, "running")
        if cfg.backend == "ray":
            results = _ray_results(todo, cfg.workers, cfg.ray_address, cfg.slots)
        else:
            results = _local_results(todo, cfg.workers, cfg.slots)
        last_tables = time.monotonic()
        with tqdm(total=len(tasks), initial=len(tasks) - len(todo), desc=f"{cfg.policy} on {suite.name}",
                  unit="ep", disable=not progress) as bar:  # fmt: skip
            for row in results:
                append_row(cfg.out, row)
                bar.update(1)
                bar.set_postfix_str(f"{row['scene']}/{row['episode']} {row['outcome']}", refresh=False)
                if time.monotonic() - last_tables > 10:
                    write_tables(cfg.out)
                    last_tables = time.monotonic()
        write_tables(cfg.out)
        _write_manifest(cfg, suite, tasks, "finished")
    except OSError as err:
        if not _inside(err.filename, cfg.out):
            raise
        raise _unwritable(cfg, err, len(tasks)) from None
    finally:
        if results is not None:
            _close_quietly(results)
    return cfg.out


def _inside(filename: Any, folder: Path) -> bool:
    """Whether an OSError's ``filename`` lies in ``folder`` (the run folder's own files, not the suite or a policy)."""
    if filename is None:
        return False
    # abspath, not resolve: the journal may be a link to another disk, and it still is the run folder's file
    return Path(os.path.abspath(os.fsdecode(filename))).is_relative_to(os.path.abspath(folder))


def _unwritable(cfg: RunConfig, err: OSError, total: int) -> RunError:
    kept = len(read_journal(cfg.out))  # reading still works in a read-only folder
    reason = os.strerror(err.errno) if err.errno else str(err)  # pyarrow's strerror repeats the path
    return RunError(
        f"cannot write {os.fsdecode(err.filename)} ({reason}); the run stopped with {kept} of {total} "
        f"episodes kept in {cfg.out / JOURNAL}: make {cfg.out} writable (or free disk space) and rerun with --resume"
    )


def _close_quietly(results: Generator[dict[str, Any], None, None]) -> None:
    """Stops the workers behind ``results`` (a generator), e.g. when the journal refused a row."""
    try:
        results.close()
    except OSError:
        # The run already stopped on a folder that takes no writes; a log that cannot be finished now is one of the
        # episodes without a row, which --resume runs again.
        pass
