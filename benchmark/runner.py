"""Run any policy across a suite: one trustworthy row per episode, in parallel, resumable.

Work is a list of episode tasks (scene, episode index, seed). Each task runs in a worker (the main process,
local worker processes, or Ray tasks), which keeps one :class:`~benchmark.env.NavEnv` per scene and one policy
process alive between its tasks. The main process alone appends finished rows to the journal
(:mod:`benchmark.results`), so a killed run keeps every finished episode and ``resume`` skips them.

Every episode is independent of where and after what it ran: the env resets the world, the sensor-noise
generator is re-seeded from the episode seed, and the policy gets that seed in ``reset``; so the local, parallel
and Ray backends give identical rows.

Episode metrics (DESIGN.md section 5): ``path_length_m`` sums the distance between consecutive poses;
``optimal_length_m`` is the shortest 8-connected path on the robot-inflated grid (:mod:`metrics.paths`);
``spl`` and ``barn_score`` come from :mod:`metrics.scores`; ``min_clearance_m`` is the least PyBullet distance
between the robot's surface and an obstacle over the episode, capped at ``CLEARANCE_CAP_M``; ``mean_abs_w`` is the
mean |w| of the executed commands.
"""

from __future__ import annotations

import concurrent.futures
import dataclasses
import json
import math
import multiprocessing
import os
import platform
import subprocess
import time
import zlib
from collections.abc import Iterable, Iterator, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

import numpy as np
from tqdm import tqdm

from benchmark.env import NavEnv, package_version
from benchmark.errors import BenchmarkError
from benchmark.policies.base import EpisodeInfo, ObservationSpec
from benchmark.policies.process import InProcessPolicy, PolicyFailure, PolicyProcess, clip_action
from benchmark.results import append_row, read_journal, write_tables
from metrics.paths import grid_graph, shortest_path_lengths
from metrics.scores import barn_score, spl
from scenegen.navigability import inflate
from scenegen.suites import load_suite

__all__ = ["CLEARANCE_CAP_M", "EpisodeTask", "RunConfig", "RunError", "run", "run_episode"]

CLEARANCE_CAP_M = 2.0
"""min_clearance_m is reported up to this distance, m (PyBullet's closest-point query range)."""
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
        workers: Parallel episodes.
        backend: ``local`` (processes on this machine) or ``ray``.
        ray_address: Address of an existing Ray cluster (default: start a local Ray with ``workers`` CPUs).
        mcap: Log every episode to MCAP under ``out/mcap/<scene>/``.
        resume: Continue a run in ``out``, skipping finished episodes.
        seed: Base seed; episode seeds derive from it, the scene and the episode index.
        time_limit_s: Simulated-time limit per episode, s.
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
    backend: Literal["local", "ray"] = "local"
    ray_address: str | None = None
    mcap: bool = True
    resume: bool = False
    seed: int = 0
    time_limit_s: float = 200.0
    step_timeout_s: float = 5.0
    isolate: bool = True
    policy_kwargs: Mapping[str, Any] = field(default_factory=dict)
    suite_root: str | None = None
    log_map_every: int = 1

    def identity(self) -> dict[str, Any]:
        """The fields that must match for ``resume`` (the rest may change between attempts)."""
        return {
            "suite": str(self.suite),
            "policy": self.policy,
            "policy_kwargs": dict(self.policy_kwargs),
            "seed": self.seed,
            "time_limit_s": self.time_limit_s,
        }


@dataclass(frozen=True)
class EpisodeTask:
    """One episode to run, self-contained so that any process can run it."""

    suite: str
    suite_name: str
    scene: str
    episode: int
    seed: int
    policy: str
    policy_kwargs: Mapping[str, Any]
    run_dir: str
    mcap: bool
    time_limit_s: float
    step_timeout_s: float
    isolate: bool
    log_map_every: int


def episode_seed(base: int, scene: str, episode: int) -> int:
    """Seed of one episode: a hash of (base seed, scene id, episode index), stable across processes."""
    return int(np.random.SeedSequence([base, zlib.crc32(scene.encode()), episode]).generate_state(1)[0])


# -- worker side ---------------------------------------------------------------------------------------------------
# One cache per worker process: envs per scene, policy processes per policy and grids' graphs per scene.
_CACHE: dict[str, dict[Any, Any]] = {"envs": {}, "policies": {}, "paths": {}}


def _policy(task: EpisodeTask) -> PolicyProcess | InProcessPolicy:
    key = (task.policy, json.dumps(dict(task.policy_kwargs), sort_keys=True, default=str), task.isolate)
    if key not in _CACHE["policies"]:
        if task.isolate:
            _CACHE["policies"][key] = PolicyProcess(task.policy, task.policy_kwargs, step_timeout=task.step_timeout_s)
        else:
            _CACHE["policies"][key] = InProcessPolicy(task.policy, task.policy_kwargs)
    return _CACHE["policies"][key]


def _env(task: EpisodeTask, spec: ObservationSpec) -> NavEnv:
    key = (task.suite, task.scene, spec.name, json.dumps(dict(spec.settings), sort_keys=True), spec.lidar,
           task.time_limit_s, task.log_map_every)  # fmt: skip
    if key not in _CACHE["envs"]:
        _CACHE["envs"][key] = NavEnv(
            task.suite,
            task.scene,
            observation=spec.name,
            observation_settings=dict(spec.settings),
            lidar=spec.lidar,
            action="td3",
            time_limit_s=task.time_limit_s,
            log_map_every=task.log_map_every,
        )
    return _CACHE["envs"][key]


def _optimal_length(env: NavEnv, start: tuple[float, ...], goal: tuple[float, ...]) -> float:
    """Shortest path, m, on the robot-inflated grid of the env's scene (graph cached per scene)."""
    key = (env.suite.path, env.suite_scene.id)
    res = 0.05
    if key not in _CACHE["paths"]:
        free = inflate(np.asarray(env._grid), env.world.robot.radius, res) == 0
        _CACHE["paths"][key] = (free, grid_graph(free))
    free, graph = _CACHE["paths"][key]
    height = free.shape[0] * res

    def cell(x: float, y: float) -> tuple[int, int]:
        return (min(int((height - y) / res), free.shape[0] - 1), min(int(x / res), free.shape[1] - 1))

    return float(shortest_path_lengths(free, cell(*start[:2]), np.array([cell(*goal)]), res, graph)[0])


def run_episode(task: EpisodeTask, policy: PolicyProcess | InProcessPolicy | None = None) -> dict[str, Any]:
    """Runs one episode and returns its results row (columns of :data:`benchmark.results.COLUMNS`).

    Args:
        task: The episode.
        policy: A policy handle to use instead of the worker's cached one for ``task.policy`` (e.g. the
            leaderboard's sandboxed process); it needs ``observation``, ``reset``, ``act`` and ``restart``.
    """
    error = ""
    if policy is None:
        try:
            policy = _policy(task)
        except PolicyFailure as err:
            error = str(err)
    row: dict[str, Any] = {
        "suite": task.suite_name, "scene": task.scene, "episode": task.episode, "policy": task.policy,
        "seed": task.seed, "outcome": "error", "time_s": 0.0, "path_length_m": 0.0, "optimal_length_m": math.nan,
        "spl": math.nan, "barn_score": math.nan, "min_clearance_m": math.nan, "mean_abs_w": math.nan, "steps": 0,
        "mcap": "", "error": error,
    }  # fmt: skip
    if policy is None:
        return row
    env = _env(task, policy.observation)
    robot = env.world.robot
    mcap_dir = Path(task.run_dir) / "mcap" / task.scene
    env.log_dir = mcap_dir if task.mcap else None
    env.log_metadata = {"policy": task.policy, "run_seed": str(task.seed)}
    env.world.rng = np.random.default_rng(task.seed)
    info = EpisodeInfo(task.suite_name, task.scene, task.episode, task.seed, env.world.control_period,
                       robot.v_max, robot.w_max, robot.radius)  # fmt: skip
    episode = env.fixed_episodes[task.episode]
    outcome, steps, path, abs_w, clearance = "error", 0, 0.0, 0.0, CLEARANCE_CAP_M
    try:
        policy.reset(info)
        obs, _ = env.reset(seed=task.seed % 2**31, options={"episode": task.episode})
        x0, y0 = env.world.pose[:2]
        while True:
            v, w = clip_action(*policy.act(obs), robot.v_max, robot.w_max)
            obs, _, terminated, truncated, step_info = env.step(np.array([v, w], dtype=np.float32))
            steps += 1
            x1, y1 = env.world.pose[:2]
            path += math.hypot(x1 - x0, y1 - y0)
            x0, y0 = x1, y1
            abs_w += abs(env.world.velocity[1])
            clearance = min(clearance, max(env.world.clearance(CLEARANCE_CAP_M), 0.0))
            if terminated or truncated:
                outcome = step_info["outcome"]
                break
    except PolicyFailure as err:
        row["error"] = str(err)
        env.end_episode({"outcome": "error", "error": str(err), "steps": steps})
        try:
            policy.restart()  # the next episode gets a fresh process
        except PolicyFailure:
            _CACHE["policies"].clear()
    optimal = _optimal_length(env, episode.start, episode.goal)
    success = outcome == "success"
    row.update(
        outcome=outcome,
        time_s=round(steps * env.world.control_period, 9),
        path_length_m=path,
        optimal_length_m=optimal if math.isfinite(optimal) else math.nan,
        spl=spl(success, optimal, path),
        barn_score=barn_score(success, optimal, steps * env.world.control_period, robot.v_max),
        min_clearance_m=clearance,
        mean_abs_w=abs_w / steps if steps else math.nan,
        steps=steps,
        mcap=str(Path("mcap") / task.scene / f"episode_{task.episode:04d}.mcap") if task.mcap else "",
    )
    return row


def close_worker_cache() -> None:
    """Stops this process's policy processes and disconnects its worlds."""
    for policy in _CACHE["policies"].values():
        policy.close()
    for env in _CACHE["envs"].values():
        env.close()
    for cache in _CACHE.values():
        cache.clear()


def _worker_init() -> None:
    # Two worker processes on two cores: one BLAS/OpenMP thread each keeps them from fighting.
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    try:
        import torch

        torch.set_num_threads(1)
    except ImportError:  # pragma: no cover - torch is a dependency
        pass


# -- main side ----------------------------------------------------------------------------------------------------
def plan(cfg: RunConfig) -> tuple[Any, list[EpisodeTask]]:
    """The suite and every task of the run, in (scene, episode) order."""
    suite = load_suite(cfg.suite, cfg.suite_root)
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
        for e in range(k):
            tasks.append(EpisodeTask(
                str(suite.path), suite.name, scene, e, episode_seed(cfg.seed, scene, e), cfg.policy,
                dict(cfg.policy_kwargs), str(cfg.out), cfg.mcap, cfg.time_limit_s, cfg.step_timeout_s, cfg.isolate,
                cfg.log_map_every,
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
        "identity": cfg.identity(),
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
    path = cfg.out / "manifest.json"
    tmp = path.with_name(".manifest.json.tmp")
    tmp.write_text(json.dumps(manifest, indent=1, sort_keys=True, default=str) + "\n")
    os.replace(tmp, path)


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
    mismatch = {k: (old.get("identity", {}).get(k), v) for k, v in json.loads(json.dumps(cfg.identity())).items()
                if old.get("identity", {}).get(k) != v}  # fmt: skip
    if mismatch:
        raise RunError(f"cannot resume {cfg.out}: settings differ from the first attempt (old, new): {mismatch}")


def _local_results(tasks: list[EpisodeTask], workers: int) -> Iterator[dict[str, Any]]:
    if workers <= 1:
        _worker_init()
        try:
            for task in tasks:
                yield run_episode(task)
        finally:
            close_worker_cache()
        return
    ctx = multiprocessing.get_context("spawn")
    with concurrent.futures.ProcessPoolExecutor(workers, mp_context=ctx, initializer=_worker_init) as pool:
        futures = [pool.submit(run_episode, t) for t in tasks]
        try:
            for future in concurrent.futures.as_completed(futures):
                yield future.result()
        finally:
            for f in futures:
                f.cancel()


def _ray_results(tasks: list[EpisodeTask], workers: int, address: str | None) -> Iterator[dict[str, Any]]:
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
    remote = ray.remote(num_cpus=1)(_ray_episode)
    pending = [remote.remote(t) for t in tasks]
    try:
        while pending:
            done, pending = ray.wait(pending, num_returns=1)
            yield ray.get(done[0])
    finally:
        for ref in pending:
            ray.cancel(ref, force=True)
        if started:
            ray.shutdown()


def _ray_episode(task: EpisodeTask) -> dict[str, Any]:
    if not _CACHE["envs"] and not _CACHE["policies"]:
        _worker_init()
    return run_episode(task)


def run(cfg: RunConfig, progress: bool = True) -> Path:
    """Runs (or resumes) a suite with a policy; returns the run folder.

    Raises:
        RunError: unknown scenes, bad episode counts, a run folder that cannot be resumed, or an unwritable folder.
    """
    if cfg.workers < 1:
        raise RunError(f"--workers {cfg.workers} must be >= 1")
    if cfg.backend not in ("local", "ray"):
        raise RunError(f"--backend {cfg.backend!r} is unknown; use local or ray")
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
    _write_manifest(cfg, suite, tasks, "running")
    results: Iterable[dict[str, Any]]
    if cfg.backend == "ray":
        results = _ray_results(todo, cfg.workers, cfg.ray_address)
    else:
        results = _local_results(todo, cfg.workers)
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
    return cfg.out
