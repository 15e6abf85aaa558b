"""Background evaluation of queued submissions: queued -> running -> done | failed.

:class:`Worker` is a thread (started by the web app or ``scenebench leaderboard submit``) that claims the oldest
queued submission atomically and evaluates it in a separate, long-lived ``spawn``ed evaluator process
(:class:`Evaluator`, running :func:`leaderboard.scoring.evaluate_submission`): the simulator and the sandbox's
parent live there, so nothing a
submission does (or a crash of PyBullet) can take the server down. An evaluator that passes the protocol's
``max_wall_s`` (+30 s) is killed and the submission ends ``failed``; one that dies leaves ``failed`` with its exit
code. A claim names its holder (host:pid) and is renewed every few seconds; at start, a worker queues again only
the submissions whose holder is gone (:meth:`Store.requeue_running`), so a server started while a CLI ``submit`` is
evaluating leaves that evaluation alone.
"""

from __future__ import annotations

import multiprocessing
import shutil
import tempfile
import threading
import time
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

from leaderboard.claims import HEARTBEAT_S, LEASE_S, claimant
from leaderboard.errors import StorageError
from leaderboard.protocol import get_protocol
from leaderboard.sandbox import SandboxLimits
from leaderboard.storage import Store

__all__ = ["Evaluator", "Worker", "WorkerPool", "evaluate_in_process", "run_queue"]


def _evaluator(conn: Any, db_path: str, secret: bytes | None, limits: SandboxLimits | None,
               trusted_code: bool = False) -> None:  # fmt: skip
    """Evaluator process: evaluates each submission id it receives, answers with the final status."""
    import os
    import resource

    os.environ.setdefault("OMP_NUM_THREADS", "1")
    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
    cap = (limits or SandboxLimits()).evaluator_memory_bytes
    _, hard = resource.getrlimit(resource.RLIMIT_AS)
    if hard == resource.RLIM_INFINITY or hard > cap:  # never raise a limit the operator already set lower
        resource.setrlimit(resource.RLIMIT_AS, (cap, cap))
    from leaderboard.scoring import evaluate_submission

    store = Store(db_path)
    while True:
        try:
            sid = conn.recv()
        except EOFError:
            return
        result = evaluate_submission(store, sid, secret, limits, trusted_code=trusted_code)
        conn.send("failed" if "failed" in result else "done")


def _remove_leftovers(submission_id: int, evaluator_pid: int) -> None:
    """Removes the evaluation folder a killed or dead evaluator left behind (its ``finally`` never ran)."""
    from leaderboard.scoring import work_prefix

    for folder in Path(tempfile.gettempdir()).glob(work_prefix(submission_id, evaluator_pid) + "*"):
        shutil.rmtree(folder, ignore_errors=True)


class Evaluator:
    """A long-lived evaluator process (warm imports and scene caches), replaced when it dies or overruns.

    Args:
        store: The database.
        secret: Operator secret for test-split protocols.
        limits: Sandbox limits.
        trusted_code: Evaluate even where no sandbox isolates (:func:`leaderboard.sandbox.isolation`); the record
            says so.
    """

    def __init__(self, store: Store, secret: bytes | None = None, limits: SandboxLimits | None = None,
                 trusted_code: bool = False) -> None:  # fmt: skip
        self.store, self.secret, self.limits, self.trusted_code = store, secret, limits, trusted_code
        self._proc: multiprocessing.process.BaseProcess | None = None
        self._conn: Any = None

    def _start(self) -> None:
        ctx = multiprocessing.get_context("spawn")
        self._conn, child = ctx.Pipe()
        self._proc = ctx.Process(target=_evaluator, args=(child, str(self.store.path), self.secret, self.limits,
                                                          self.trusted_code))  # fmt: skip
        self._proc.start()
        child.close()

    def close(self) -> None:
        """Stops the evaluator process."""
        if self._proc is not None:
            self._conn.close()
            self._proc.join(5)
            if self._proc.is_alive():
                self._proc.kill()
                self._proc.join(5)
        self._proc = self._conn = None

    def evaluate(self, submission_id: int) -> str:
        """Evaluates one claimed submission; returns its final status (``done`` or ``failed``)."""
        try:
            wall = get_protocol(self.store.archive(submission_id)[2]).max_wall_s + 30
        except Exception as err:  # a protocol removed since the upload
            self.store.fail(submission_id, f"{type(err).__name__}: {err}")
            return "failed"
        if self._proc is None or not self._proc.is_alive():
            self._start()
        assert self._proc is not None
        try:
            self._conn.send(submission_id)
            answered = self._wait(submission_id, wall)
            if answered:
                self._conn.recv()
        except (EOFError, OSError):
            answered = False
        except BaseException:  # an interrupt or a bug here: the child must not evaluate on, unsupervised
            pid = self._proc.pid
            self.close()
            _remove_leftovers(submission_id, pid)
            raise
        if not answered:
            self._proc.join(1)  # reap a dead evaluator first, or it still counts as alive (and "exceeded" its time)
            alive = self._proc.is_alive()
            code, pid = self._proc.exitcode, self._proc.pid
            self.close()
            _remove_leftovers(submission_id, pid)
            if answered is False:  # (None: the claim was lost to another evaluator, whose result stands)
                why = f"exceeded {wall:.0f} s of wall-clock time (killed)" if alive else f"died (exit code {code})"
                self.store.fail(submission_id, f"the evaluator process {why}", holder=claimant())
        return str(self.store.submission(submission_id)["status"])


    def _wait(self, submission_id: int, wall: float) -> bool | None:
        """Waits up to ``wall`` s for the evaluator's answer, renewing this process's claim every HEARTBEAT_S, so
        that another server or CLI on the same database leaves the submission to us. True: answered; False: no
        answer in time; None: the claim is no longer ours (re-queued after a lapsed lease and taken by another
        evaluator, or finished), so this evaluation is a duplicate to stop."""
        deadline = time.monotonic() + wall
        while (left := deadline - time.monotonic()) > 0:
            if self._conn.poll(min(left, HEARTBEAT_S)):
                return True
            try:
                # not held and still queued or running: re-queued (and maybe taken by another evaluator); not held
                # and done or failed: our child wrote its result and is tidying up, its answer follows
                lost = not self.store.heartbeat(submission_id) and self.store.submission(submission_id)["status"] in (
                    "queued", "running")
            except StorageError:  # a busy or briefly unwritable database: keep waiting, renew at the next beat
                continue
            if lost:
                return None
        return False


def evaluate_in_process(store: Store, submission_id: int, secret: bytes | None = None,
                        limits: SandboxLimits | None = None, trusted_code: bool = False) -> str:  # fmt: skip
    """Evaluates one claimed submission in a fresh evaluator process; returns its final status."""
    evaluator = Evaluator(store, secret, limits, trusted_code)
    try:
        return evaluator.evaluate(submission_id)
    finally:
        evaluator.close()


def run_queue(store: Store, secret: bytes | None = None, limits: SandboxLimits | None = None,
              trusted_code: bool = False) -> int:  # fmt: skip
    """Evaluates queued submissions until none is left; returns how many were evaluated."""
    count = 0
    evaluator = Evaluator(store, secret, limits, trusted_code)
    try:
        while (sid := store.claim_next()) is not None:
            evaluator.evaluate(sid)
            count += 1
    finally:
        evaluator.close()
    return count


class Worker(threading.Thread):
    """A daemon thread evaluating the queue of ``store`` one submission at a time.

    Args:
        store: The database.
        secret: Operator secret for test-split protocols.
        limits: Sandbox limits.
        poll_s: Seconds between looks at an empty queue (a new upload calls :meth:`wake`).
        on_done: Called with each finished submission id (tests use it).
        trusted_code: As :class:`Evaluator`.
        requeue: Put back in the queue the submissions whose holder is gone, at start and every LEASE_S while
            idle (safe in any number of workers and processes: live claims are left alone).
        name: Thread name.
        protocols: The protocols this worker evaluates (default all): a server without the operator secret leaves
            submissions of hidden protocols queued for one that has it.
    """

    def __init__(self, store: Store, secret: bytes | None = None, limits: SandboxLimits | None = None,
                 poll_s: float = 2.0, on_done: Callable[[int], None] | None = None,
                 trusted_code: bool = False, requeue: bool = True, name: str = "leaderboard-worker",
                 protocols: Sequence[str] | None = None) -> None:  # fmt: skip
        super().__init__(name=name, daemon=True)
        self.store, self.secret, self.limits, self.poll_s, self.on_done = store, secret, limits, poll_s, on_done
        self.trusted_code, self.requeue = trusted_code, requeue
        self.protocols = None if protocols is None else tuple(protocols)
        self._wake = threading.Event()
        self._stop = threading.Event()

    def wake(self) -> None:
        """Looks at the queue now."""
        self._wake.set()

    def stop(self) -> None:
        """Stops after the current evaluation."""
        self._stop.set()
        self._wake.set()

    def run(self) -> None:
        if self.requeue:
            self.store.requeue_running()
        evaluator = Evaluator(self.store, self.secret, self.limits, self.trusted_code)
        try:
            self._loop(evaluator)
        finally:
            evaluator.close()

    def _loop(self, evaluator: Evaluator) -> None:
        swept = time.monotonic()
        while not self._stop.is_set():
            try:
                if self.requeue and time.monotonic() - swept > LEASE_S:
                    # a CLI submit or another server that died while this one runs leaves its claim behind
                    self.store.requeue_running()
                    swept = time.monotonic()
                sid = self.store.claim_next(self.protocols)
            except StorageError:  # the database is busy or unwritable for now: the worker must outlive it
                self._wake.wait(self.poll_s)
                continue
            if sid is None:
                self._wake.wait(self.poll_s)
                self._wake.clear()
                continue
            try:
                evaluator.evaluate(sid)
            except Exception as err:  # the worker must outlive any single evaluation
                try:
                    self.store.fail(sid, f"worker error: {type(err).__name__}: {err}", holder=claimant())
                except StorageError:  # the claim lapses and is queued again
                    pass
            if self.on_done is not None:
                self.on_done(sid)


class WorkerPool:
    """``n`` :class:`Worker` threads over one queue, each with its own evaluator process, so one slow submission
    holds one evaluator and not the whole leaderboard (``serve --evaluators N``). Claims are atomic in the
    database (:meth:`Store.claim_next`), so no submission is evaluated twice.

    Args:
        store: The database.
        n: Evaluators side by side (>= 1).
        **kwargs: As :class:`Worker` (``secret``, ``limits``, ``poll_s``, ``on_done``, ``trusted_code``).
    """

    def __init__(self, store: Store, n: int = 1, **kwargs: Any) -> None:
        if not isinstance(n, int) or n < 1:
            raise ValueError(f"evaluators={n!r} must be an integer >= 1")
        self.workers = [Worker(store, name=f"leaderboard-worker-{i}", **kwargs) for i in range(n)]
        self.store = store

    def start(self) -> None:
        """Re-queues what a dead server left ``running``, then starts every worker."""
        self.store.requeue_running()
        for worker in self.workers:
            worker.start()

    def wake(self) -> None:
        """Looks at the queue now (every idle worker)."""
        for worker in self.workers:
            worker.wake()

    def stop(self) -> None:
        """Stops every worker after its current evaluation."""
        for worker in self.workers:
            worker.stop()
