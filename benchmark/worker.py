"""What runs inside a worker: episode tasks, the per-process caches, one episode, and lock-step lanes of episodes.

A worker process keeps one :class:`~benchmark.env.NavEnv` per (scene, slot) and one policy process alive between
its tasks. With ``slots`` > 1 it runs that many episodes at once in lock-step (:func:`run_lane`): each control
period it sends every running episode's observation to the policy process in one message and gets the actions
back in one reply. Why: on the machines this project is measured on (2-vCPU microVMs), a switch between two
processes costs a few hundred microseconds, more than a simulation step, and a policy in its own process needs
two per step; a lane of K episodes pays them once per K steps.

Every episode is independent of where, in which slot and after what it ran: the env resets the world, the
sensor-noise generator is re-seeded from the episode seed, and each slot's policy instance gets that seed in
``reset``; so any number of workers and slots, and the Ray backend, give identical rows. When a policy process
hangs or dies, only the episode whose act it was serving becomes an ``error`` row; the other episodes of the
lane lost their policy instances with it, so they start again from their first step with fresh ones.

Episode metrics (DESIGN.md section 5): ``path_length_m`` sums the distance between consecutive poses;
``optimal_length_m`` is the shortest 8-connected path on the robot-inflated grid (:mod:`metrics.paths`);
``spl`` and ``barn_score`` come from :mod:`metrics.scores`; ``min_clearance_m`` is the least PyBullet distance
between the robot's surface and an obstacle over the episode, capped at ``CLEARANCE_CAP_M``; ``mean_abs_w`` is the
mean |w| of the executed commands.
"""

from __future__ import annotations

import json
import math
import os
from collections import deque
from collections.abc import Iterable, Iterator, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from benchmark.env import NavEnv
from benchmark.policies.base import EpisodeInfo, ObservationSpec
from benchmark.policies.process import InProcessPolicy, PolicyFailure, PolicyProcess, SlotFailure, clip_action
from metrics.paths import grid_graph, shortest_path_lengths
from metrics.scores import barn_score, spl
from scenegen.navigability import inflate

__all__ = ["CLEARANCE_CAP_M", "EpisodeRun", "EpisodeTask", "close_worker_cache", "run_episode", "run_lane"]

CLEARANCE_CAP_M = 2.0
"""min_clearance_m is reported up to this distance, m (PyBullet's closest-point query range)."""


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
    success_radius_m: float = 0.25
    robot: str = "paper"
    reference_length_m: float | None = None
    reference_v_max: float | None = None


# One cache per worker process: envs per (scene, slot), policy processes per policy, grids' graphs per scene.
_CACHE: dict[str, dict[Any, Any]] = {"envs": {}, "policies": {}, "paths": {}}

Policy = PolicyProcess | InProcessPolicy


def _policy(task: EpisodeTask) -> Policy:
    key = (task.policy, json.dumps(dict(task.policy_kwargs), sort_keys=True, default=str), task.isolate)
    if key not in _CACHE["policies"]:
        if task.isolate:
            _CACHE["policies"][key] = PolicyProcess(task.policy, task.policy_kwargs, step_timeout=task.step_timeout_s)
        else:
            _CACHE["policies"][key] = InProcessPolicy(task.policy, task.policy_kwargs)
    return _CACHE["policies"][key]


def _env(task: EpisodeTask, spec: ObservationSpec, slot: int = 0) -> NavEnv:
    key = (task.suite, task.scene, spec.name, json.dumps(dict(spec.settings), sort_keys=True), spec.lidar,
           task.time_limit_s, task.log_map_every, task.success_radius_m, task.robot, slot)  # fmt: skip
    if key not in _CACHE["envs"]:
        # Tasks come scene by scene: a slot's env of another scene is done with (this bounds open PyBullet
        # clients to about one per slot).
        for other in [k for k in _CACHE["envs"] if k[-1] == slot and k[:2] != key[:2]]:
            _CACHE["envs"].pop(other).close()
        _CACHE["envs"][key] = NavEnv(
            task.suite,
            task.scene,
            observation=spec.name,
            observation_settings=dict(spec.settings),
            lidar=spec.lidar,
            action="td3",
            time_limit_s=task.time_limit_s,
            goal_tolerance=task.success_radius_m,
            robot=task.robot,
            log_map_every=task.log_map_every,
        )
    return _CACHE["envs"][key]


def _optimal_length(env: NavEnv, start: tuple[float, ...], goal: tuple[float, ...]) -> float:
    """Shortest path, m, on the robot-inflated grid of the env's scene (graph cached per scene)."""
    key = (env.suite.path, env.suite_scene.id)
    occupancy = env.map
    res = occupancy.resolution
    if key not in _CACHE["paths"]:
        free = inflate(np.asarray(occupancy.grid), env.world.robot.radius, res) == 0
        _CACHE["paths"][key] = (free, grid_graph(free))
    free, graph = _CACHE["paths"][key]
    goal_cell = np.array([occupancy.world_to_cell(*goal[:2])])
    return float(shortest_path_lengths(free, occupancy.world_to_cell(*start[:2]), goal_cell, res, graph)[0])


def error_row(task: EpisodeTask, message: str) -> dict[str, Any]:
    """The results row of an episode that never ran (its policy could not load)."""
    return {
        "suite": task.suite_name, "scene": task.scene, "episode": task.episode, "policy": task.policy,
        "seed": task.seed, "outcome": "error", "time_s": 0.0, "path_length_m": 0.0, "optimal_length_m": math.nan,
        "spl": math.nan, "barn_score": math.nan, "min_clearance_m": math.nan, "mean_abs_w": math.nan, "steps": 0,
        "mcap": "", "error": message,
    }  # fmt: skip


class EpisodeRun:
    """One episode in an env: :meth:`start`, then :meth:`advance` per action until it returns True (or
    :meth:`fail`), then :meth:`row`. Holds the running metrics."""

    def __init__(self, task: EpisodeTask, env: NavEnv) -> None:
        self.task, self.env = task, env
        robot = env.world.robot
        self.info = EpisodeInfo(task.suite_name, task.scene, task.episode, task.seed, env.world.control_period,
                                robot.v_max, robot.w_max, robot.radius)  # fmt: skip
        self.obs: Any = None
        self.outcome, self.error, self.steps = "error", "", 0
        self.path, self.abs_w, self.clearance = 0.0, 0.0, CLEARANCE_CAP_M
        self._xy = (0.0, 0.0)

    def start(self) -> None:
        """Resets the env to the task's fixed episode (and opens its MCAP log)."""
        task, env = self.task, self.env
        env.log_dir = Path(task.run_dir) / "mcap" / task.scene if task.mcap else None
        env.log_metadata = {"policy": task.policy, "run_seed": str(task.seed)}
        env.world.rng = np.random.default_rng(task.seed)
        self.obs, _ = env.reset(seed=task.seed % 2**31, options={"episode": task.episode})
        self._xy = env.world.pose[:2]

    def advance(self, v: float, w: float) -> bool:
        """Executes one (v, w) command (clipped to the robot's limits); True when the episode has ended."""
        robot = self.env.world.robot
        v, w = clip_action(v, w, robot.v_max, robot.w_max)
        self.obs, _, terminated, truncated, step_info = self.env.step(np.array([v, w], dtype=np.float32))
        world = self.env.world
        self.steps += 1
        x1, y1 = world.pose[:2]
        self.path += math.hypot(x1 - self._xy[0], y1 - self._xy[1])
        self._xy = (x1, y1)
        self.abs_w += abs(world.velocity[1])
        self.clearance = min(self.clearance, max(world.clearance(CLEARANCE_CAP_M), 0.0))
        if terminated or truncated:
            self.outcome = step_info["outcome"]
            return True
        return False

    def fail(self, message: str) -> None:
        """Ends the episode as ``error`` (the policy failed); its log records why."""
        self.outcome, self.error = "error", message
        self.env.end_episode({"outcome": "error", "error": message, "steps": self.steps})

    def _barn_score(self, success: bool, optimal: float) -> float:
        """BARN's score: against BARN's own path length and speed where the protocol says so (``barn-v0``), else
        against the grid's shortest path at the robot's top speed."""
        task, period = self.task, self.env.world.control_period
        if task.reference_length_m is not None and task.reference_v_max is not None:
            return barn_score(success, task.reference_length_m, self.steps * period, task.reference_v_max)
        return barn_score(success, optimal, self.steps * period, self.env.world.robot.v_max)

    def row(self) -> dict[str, Any]:
        """The results row (columns of :data:`benchmark.results.COLUMNS`)."""
        task, env = self.task, self.env
        episode = env.fixed_episodes[task.episode]
        optimal = _optimal_length(env, episode.start, episode.goal)
        success = self.outcome == "success"
        period = env.world.control_period
        row = error_row(task, self.error)
        row.update(
            outcome=self.outcome,
            time_s=round(self.steps * period, 9),
            path_length_m=self.path,
            optimal_length_m=optimal if math.isfinite(optimal) else math.nan,
            spl=spl(success, optimal, self.path),
            barn_score=self._barn_score(success, optimal),
            min_clearance_m=self.clearance,
            mean_abs_w=self.abs_w / self.steps if self.steps else math.nan,
            steps=self.steps,
            mcap=str(Path("mcap") / task.scene / f"episode_{task.episode:04d}.mcap") if task.mcap else "",
        )
        return row


def run_episode(task: EpisodeTask, policy: Policy | None = None) -> dict[str, Any]:
    """Runs one episode and returns its results row (columns of :data:`benchmark.results.COLUMNS`).

    Args:
        task: The episode.
        policy: A policy handle to use instead of the worker's cached one for ``task.policy`` (e.g. the
            leaderboard's sandboxed process); it needs ``observation``, ``reset``, ``act`` and ``restart``.
    """
    if policy is None:
        try:
            policy = _policy(task)
        except PolicyFailure as err:
            return error_row(task, str(err))
    run = EpisodeRun(task, _env(task, policy.observation))
    try:
        policy.reset(run.info)
        run.start()
        while not run.advance(*policy.act(run.obs)):
            pass
    except PolicyFailure as err:
        run.fail(str(err))
        try:
            policy.restart()  # the next episode gets a fresh process
        except PolicyFailure:
            _CACHE["policies"].clear()
    return run.row()


def run_lane(tasks: Iterable[EpisodeTask], slots: int, policy: Policy | None = None) -> Iterator[dict[str, Any]]:
    """Runs ``tasks`` (all of one policy) with up to ``slots`` episodes in lock-step, yielding each episode's row
    as it ends. Rows are the ones :func:`run_episode` gives for the same tasks. The next task is taken from
    ``tasks`` only when a slot frees, so ``tasks`` may be a shared queue.

    Args:
        tasks: The episodes.
        slots: Episodes at once (1: :func:`run_episode` one after another).
        policy: A policy handle to use instead of the worker's cached one (as in :func:`run_episode`); with
            ``slots`` > 1 it also needs ``reset_slot``, ``act_slots``, ``renew`` and ``alive``.
    """
    queue: Iterator[EpisodeTask] = iter(tasks)
    first = next(queue, None)
    if first is None:
        return
    if slots <= 1:
        yield run_episode(first, policy)
        for task in queue:
            yield run_episode(task, policy)
        return
    ended: list[dict[str, Any]] = []  # rows of episodes that ended, handed out after each step of the loop
    emit = ended.append
    waiting: deque[EpisodeTask] = deque([first])
    running: dict[int, EpisodeRun] = {}
    broken = ""
    if policy is None:
        try:
            policy = _policy(first)
        except PolicyFailure as err:
            broken = str(err)

    def begin(slot: int, task: EpisodeTask) -> None:
        run = EpisodeRun(task, _env(task, policy.observation, slot))
        try:
            policy.reset_slot(slot, run.info)
        except PolicyFailure as err:
            run.fail(str(err))
            emit(run.row())
            renew(slot)
            return
        run.start()
        running[slot] = run

    def renew(slot: int) -> None:
        # A fresh instance for the slot's next episode; a process that is gone takes the lane's other episodes.
        try:
            if policy.alive():
                policy.renew(slot)
                return
        except PolicyFailure:
            pass
        lost(None)

    def lost(culprit: int | None, message: str = "") -> None:
        # The process hung or died (on the culprit's act, if known): that episode is an error; the others lost
        # their policy instances with the process, so they start over, from their first step, with fresh ones.
        nonlocal broken
        if culprit is not None:
            running[culprit].fail(message)
            emit(running.pop(culprit).row())
        waiting.extendleft(reversed([running.pop(slot).task for slot in sorted(running)]))
        try:
            policy.restart()
        except PolicyFailure as err:
            broken = str(err)

    while True:
        yield from ended
        ended.clear()
        if broken:
            for task in [*waiting, *queue]:
                yield error_row(task, broken)
            return
        for slot in range(slots):
            while slot not in running and not broken:
                task = waiting.popleft() if waiting else next(queue, None)
                if task is None:
                    break
                begin(slot, task)
        if broken:
            continue
        if not running:
            yield from ended
            return
        order = sorted(running)
        try:
            answers = policy.act_slots([(slot, running[slot].obs) for slot in order])
        except SlotFailure as err:
            lost(err.slot, str(err))
            continue
        for slot, answer in zip(order, answers, strict=True):
            if slot not in running:  # a renew found the process gone: the rest of this round starts over
                continue
            if isinstance(answer, PolicyFailure):
                running[slot].fail(str(answer))
                emit(running.pop(slot).row())
                renew(slot)
            elif running[slot].advance(*answer):
                emit(running.pop(slot).row())


def close_worker_cache() -> None:
    """Stops this process's policy processes and disconnects its worlds."""
    for policy in _CACHE["policies"].values():
        policy.close()
    for env in _CACHE["envs"].values():
        env.close()
    for cache in _CACHE.values():
        cache.clear()


def worker_init() -> None:
    """Per worker process: one BLAS/OpenMP/torch thread, so parallel workers on few cores do not fight."""
    os.environ.setdefault("OMP_NUM_THREADS", "1")
    try:
        import torch

        torch.set_num_threads(1)
    except ImportError:  # pragma: no cover - torch is a dependency
        pass


def _die_with_parent(parent: int) -> None:
    """Linux: the kernel kills this process when the run's main process dies (even by SIGKILL), so no orphan
    keeps writing MCAP files that a resumed run is rewriting."""
    import ctypes
    import signal

    try:
        ctypes.CDLL(None, use_errno=True).prctl(1, signal.SIGKILL)  # 1 = PR_SET_PDEATHSIG
    except (OSError, AttributeError):  # not Linux: the ppid check in lane_process's loop still stops it
        pass
    if os.getppid() != parent:  # died before the prctl took effect
        os._exit(1)


def lane_process(tasks: Any, results: Any, slots: int, parent: int) -> None:
    """Body of a local worker process: runs tasks from the ``tasks`` queue (None ends) in a lane, putting
    ``("row", row)`` on ``results`` per episode, then ``("done", None)``; ``("oserror", (errno, strerror,
    filename))`` if a file cannot be written or read, ``("crash", text)`` if our code raises otherwise.
    ``parent`` is the pid of the run's main process; the worker ends when it is gone."""
    import traceback

    _die_with_parent(parent)
    worker_init()

    def pull() -> Iterator[EpisodeTask]:
        while os.getppid() == parent and (task := tasks.get()) is not None:
            yield task

    try:
        for row in run_lane(pull(), slots):
            results.put(("row", row))
        results.put(("done", None))
    except OSError as err:  # the main process decides whether it is the run folder (one line) or a crash
        results.put(("oserror", (err.errno, err.strerror, err.filename)))
    except BaseException:
        results.put(("crash", traceback.format_exc()))
    finally:
        close_worker_cache()
