"""Policies in their own process: observations go over a pipe, actions come back, the simulator stays out of reach.

A policy that raises, hangs past the per-step timeout, dies, or returns something other than two finite numbers
raises :class:`PolicyFailure` in the runner, which ends that episode as ``error``; :meth:`PolicyProcess.restart`
gives the next episode a fresh process.
"""

from __future__ import annotations

import multiprocessing
import traceback
from collections.abc import Mapping, Sequence
from multiprocessing.connection import Connection
from typing import Any

import numpy as np

from benchmark.errors import BenchmarkError
from benchmark.policies.base import EpisodeInfo, ObservationSpec

__all__ = ["InProcessPolicy", "PolicyFailure", "PolicyProcess", "SlotFailure", "check_action", "serve_policy"]


class PolicyFailure(BenchmarkError):
    """The policy raised, hung, died or returned a bad action; the message says which."""


class SlotFailure(PolicyFailure):
    """A multi-slot ``act`` lost its child process: ``slot`` hung or died; ``answers`` holds what the slots before
    it returned (the instances that gave them died with the process)."""

    def __init__(self, slot: int, answers: list[Any], message: str) -> None:
        super().__init__(message)
        self.slot = slot
        self.answers = answers


def check_action(action: Any) -> tuple[float, float]:
    """(v, w) as floats from a policy's output; PolicyFailure unless it is two finite numbers."""
    try:
        arr = np.asarray(action, dtype=np.float64)
    except (TypeError, ValueError):
        raise PolicyFailure(f"act returned {action!r}, not two numbers (v m/s, w rad/s)") from None
    if arr.shape != (2,):
        raise PolicyFailure(f"act returned shape {arr.shape}, expected (2,) = (v m/s, w rad/s)")
    if not np.all(np.isfinite(arr)):
        raise PolicyFailure(f"act returned non-finite values {arr.tolist()}")
    return float(arr[0]), float(arr[1])


def _describe(err: BaseException) -> str:
    frame = traceback.extract_tb(err.__traceback__)[-1:] if err.__traceback__ else []
    where = f" at {frame[0].filename}:{frame[0].lineno}" if frame else ""
    return f"{type(err).__name__}: {err}{where}"


def serve_policy(
    conn: Connection, spec: str, kwargs: Mapping[str, Any], default_observation: str | None = None
) -> None:
    """Child process: build the policy (``default_observation`` as :func:`benchmark.policies.load_policy`), then
    answer requests until told to stop.

    One child can serve several episodes at once, each in a *slot* with its own policy instance (built on first
    use): ``reset``/``act`` address slot 0; ``reset_slot (slot, episode)``, ``renew slot`` (a fresh instance after
    a failure) and ``act_slots [(slot, obs), ...]`` the others. ``act_slots`` answers one message per slot, in
    order, so a parent that times out knows which slot hung.
    """
    from benchmark.policies import load_policy  # imported here: the child starts from a fresh interpreter

    try:
        policies = {0: load_policy(spec, default_observation, **dict(kwargs))}
    except BaseException as err:
        conn.send(("error", _describe(err)))
        return
    conn.send(("ready", policies[0].observation))

    def instance(slot: int) -> Any:
        if slot not in policies:
            policies[slot] = load_policy(spec, default_observation, **dict(kwargs))
        return policies[slot]

    def answer(call: Any, *args: Any) -> None:
        try:
            result = call(*args)
        except BaseException as err:
            conn.send(("error", _describe(err)))
        else:
            conn.send(("ok", result))

    def reset(slot: int, episode: Any) -> None:
        method = getattr(instance(slot), "reset", None)
        if callable(method):
            method(episode)

    def renew(slot: int) -> None:
        policies.pop(slot, None)

    def act(slot: int, obs: Any) -> tuple[float, ...] | None:
        result = instance(slot).act(obs)
        return tuple(np.asarray(result, dtype=np.float64).ravel().tolist()) if result is not None else None

    while True:
        try:
            command, payload = conn.recv()
        except EOFError:
            return
        if command == "stop":
            return
        if command == "reset":
            answer(reset, 0, payload)
        elif command == "reset_slot":
            answer(reset, *payload)
        elif command == "renew":
            answer(renew, payload)
        elif command == "act_slots":
            for slot, obs in payload:
                answer(act, slot, obs)
        else:
            answer(act, 0, payload)


class PolicyProcess:
    """A policy served by a child process (``spawn``: nothing of the parent's simulator is inherited).

    Args:
        spec: Policy id for :func:`benchmark.policies.load_policy`.
        kwargs: Factory keyword arguments.
        step_timeout: Seconds ``act`` may take before the episode is an error.
        start_timeout: Seconds loading the policy may take.
    """

    def __init__(
        self,
        spec: str,
        kwargs: Mapping[str, Any] | None = None,
        step_timeout: float = 5.0,
        start_timeout: float = 120.0,
    ) -> None:
        self.spec = spec
        self.kwargs = dict(kwargs or {})
        self.step_timeout = step_timeout
        self.start_timeout = start_timeout
        self._ctx = multiprocessing.get_context("spawn")
        self._proc: multiprocessing.process.BaseProcess | None = None
        self._conn: Connection | None = None
        self.observation: ObservationSpec = self.start()

    def start(self) -> ObservationSpec:
        """Starts the child and returns the policy's ObservationSpec; PolicyFailure if it cannot load."""
        parent, child = self._ctx.Pipe()
        target, args = self._child(child)
        self._proc = self._process(target, args)
        self._proc.start()
        child.close()
        self._conn = parent
        status, payload = self._receive(self.start_timeout, "loading")
        if status != "ready":
            self.close()
            raise PolicyFailure(f"policy {self.spec!r} failed to load: {payload}")
        try:
            return self._accept(payload)
        except (PolicyFailure, TypeError, ValueError) as err:
            self.close()
            raise PolicyFailure(f"policy {self.spec!r} failed to load: {err}") from None

    def _child(self, conn: Connection) -> tuple[Any, tuple[Any, ...]]:
        """The child's target and arguments (a subclass may run it elsewhere, e.g. in a sandbox)."""
        return serve_policy, (conn, self.spec, self.kwargs)

    def _process(self, target: Any, args: tuple[Any, ...]) -> multiprocessing.process.BaseProcess:
        """The (unstarted) child process (a subclass may start it through a launcher)."""
        return self._ctx.Process(target=target, args=args, daemon=True)

    def _accept(self, spec: Any) -> ObservationSpec:
        """The ObservationSpec the child announced (a subclass may re-validate what an untrusted child sent)."""
        return spec

    def restart(self) -> None:
        """Kills the child (if any) and starts a fresh one."""
        self.close()
        self.observation = self.start()

    def _await(self, timeout: float, what: str) -> None:
        """Waits for the child's next message; kills it and raises PolicyFailure after ``timeout`` s."""
        assert self._conn is not None and self._proc is not None
        if not self._conn.poll(timeout):
            self._kill()
            raise PolicyFailure(f"policy {self.spec!r} did not answer {what} within {timeout} s (killed)")

    def _receive(self, timeout: float, what: str) -> tuple[str, Any]:
        self._await(timeout, what)
        assert self._conn is not None and self._proc is not None
        try:
            return self._conn.recv()
        except (EOFError, OSError):
            code = self._proc.exitcode
            self._kill()
            raise PolicyFailure(f"policy {self.spec!r} process died during {what} (exit code {code})") from None

    def _call(self, command: str, payload: Any, timeout: float) -> Any:
        if self._conn is None:
            raise PolicyFailure(f"policy {self.spec!r} process is not running")
        try:
            self._conn.send((command, payload))
        except (BrokenPipeError, OSError):
            self._kill()
            raise PolicyFailure(f"policy {self.spec!r} process is gone (exit code {self._exitcode()})") from None
        status, result = self._receive(timeout, command)
        if status == "error":
            raise PolicyFailure(f"policy {self.spec!r} raised in {command}: {result}")
        return result

    def reset(self, episode: EpisodeInfo) -> None:
        """Calls the policy's ``reset(episode)`` when it has one."""
        self._call("reset", episode, self.start_timeout)

    def reset_slot(self, slot: int, episode: EpisodeInfo) -> None:
        """``reset(episode)`` of the policy instance in ``slot`` (built on first use, like slot 0 at start)."""
        self._call("reset_slot", (slot, episode), self.start_timeout)

    def renew(self, slot: int) -> None:
        """Drops the instance in ``slot``, so its next episode starts from a freshly built policy."""
        self._call("renew", slot, self.start_timeout)

    def act_slots(self, requests: Sequence[tuple[int, Any]]) -> list[tuple[float, float] | PolicyFailure]:
        """One ``act`` per ``(slot, observation)`` in a single round trip; each answer is ``(v, w)`` or the
        PolicyFailure of that slot alone (it raised or returned a bad action).

        Raises:
            SlotFailure: the child hung past ``step_timeout`` on one slot's act, or died; it has been killed,
                and the exception says which slot and what the slots before it answered.
        """
        if self._conn is None:
            raise SlotFailure(requests[0][0] if requests else 0, [], f"policy {self.spec!r} process is not running")
        try:
            self._conn.send(("act_slots", list(requests)))
        except (BrokenPipeError, OSError):
            self._kill()
            message = f"policy {self.spec!r} process is gone (exit code {self._exitcode()})"
            raise SlotFailure(requests[0][0], [], message) from None
        answers: list[tuple[float, float] | PolicyFailure] = []
        for slot, _ in requests:
            try:
                status, result = self._receive(self.step_timeout, "act")
            except PolicyFailure as err:
                raise SlotFailure(slot, answers, str(err)) from None
            if status == "error":
                answers.append(PolicyFailure(f"policy {self.spec!r} raised in act: {result}"))
                continue
            try:
                answers.append(check_action(result))
            except PolicyFailure as err:
                answers.append(err)
        return answers

    def act(self, observation: Any) -> tuple[float, float]:
        """(v, w) for an observation; PolicyFailure on an exception, a timeout, a dead child or a bad action."""
        return check_action(self._call("act", observation, self.step_timeout))

    def alive(self) -> bool:
        """True while the child process runs."""
        return self._proc is not None and self._proc.is_alive()

    def _exitcode(self) -> int | None:
        return self._proc.exitcode if self._proc is not None else None

    def _kill(self) -> None:
        if self._proc is not None and self._proc.is_alive():
            self._proc.kill()
            self._proc.join(5)
        if self._conn is not None:
            self._conn.close()
        self._proc, self._conn = None, None

    def close(self) -> None:
        """Stops the child politely, then kills it if it lingers."""
        if self._conn is not None and self._proc is not None and self._proc.is_alive():
            try:
                self._conn.send(("stop", None))
                self._proc.join(2)
            except (BrokenPipeError, OSError):
                pass
        self._kill()

    def __del__(self) -> None:
        self._kill()


class InProcessPolicy:
    """The same interface without isolation (``--in-process``): faster, but a hang cannot be interrupted."""

    def __init__(self, spec: str, kwargs: Mapping[str, Any] | None = None) -> None:
        self.spec = spec
        self.kwargs = dict(kwargs or {})
        self._slots: dict[int, Any] = {}
        self.observation: ObservationSpec = self._instance(0).observation

    @property
    def policy(self) -> Any:
        """The policy instance of slot 0."""
        return self._instance(0)

    def _instance(self, slot: int) -> Any:
        from benchmark.policies import load_policy

        if slot not in self._slots:
            self._slots[slot] = load_policy(self.spec, **self.kwargs)
        return self._slots[slot]

    def restart(self) -> None:
        """Rebuilds the policy from its factory (every slot)."""
        self._slots.clear()
        self._instance(0)

    def alive(self) -> bool:
        """Always True: there is no process to lose."""
        return True

    def renew(self, slot: int) -> None:
        """Drops the instance in ``slot``; its next use builds a fresh one."""
        self._slots.pop(slot, None)

    def reset_slot(self, slot: int, episode: EpisodeInfo) -> None:
        reset = getattr(self._instance(slot), "reset", None)
        if callable(reset):
            try:
                reset(episode)
            except Exception as err:
                raise PolicyFailure(f"policy {self.spec!r} raised in reset: {_describe(err)}") from None

    def reset(self, episode: EpisodeInfo) -> None:
        self.reset_slot(0, episode)

    def _act(self, slot: int, observation: Any) -> tuple[float, float]:
        try:
            result = self._instance(slot).act(observation)
        except Exception as err:
            raise PolicyFailure(f"policy {self.spec!r} raised in act: {_describe(err)}") from None
        return check_action(result)

    def act(self, observation: Any) -> tuple[float, float]:
        return self._act(0, observation)

    def act_slots(self, requests: Sequence[tuple[int, Any]]) -> list[tuple[float, float] | PolicyFailure]:
        """Like :meth:`PolicyProcess.act_slots` (never raises SlotFailure: nothing here can hang-and-recover)."""
        answers: list[tuple[float, float] | PolicyFailure] = []
        for slot, observation in requests:
            try:
                answers.append(self._act(slot, observation))
            except PolicyFailure as err:
                answers.append(err)
        return answers

    def close(self) -> None:
        self._slots.clear()


def clip_action(v: float, w: float, v_max: float, w_max: float) -> tuple[float, float]:
    """(v, w) clipped to v in [0, v_max], |w| <= w_max."""
    return min(max(v, 0.0), v_max), min(max(w, -w_max), w_max)
