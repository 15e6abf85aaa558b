"""Policies in their own process: observations go over a pipe, actions come back, the simulator stays out of reach.

A policy that raises, hangs past the per-step timeout, dies, or returns something other than two finite numbers
raises :class:`PolicyFailure` in the runner, which ends that episode as ``error``; :meth:`PolicyProcess.restart`
gives the next episode a fresh process.
"""

from __future__ import annotations

import multiprocessing
import traceback
from collections.abc import Mapping
from multiprocessing.connection import Connection
from typing import Any

import numpy as np

from benchmark.errors import BenchmarkError
from benchmark.policies.base import EpisodeInfo, ObservationSpec

__all__ = ["InProcessPolicy", "PolicyFailure", "PolicyProcess", "check_action"]


class PolicyFailure(BenchmarkError):
    """The policy raised, hung, died or returned a bad action; the message says which."""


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


def _serve(conn: Connection, spec: str, kwargs: Mapping[str, Any]) -> None:
    """Child process: build the policy, then answer reset/act requests until told to stop."""
    from benchmark.policies import load_policy  # imported here: the child starts from a fresh interpreter

    try:
        policy = load_policy(spec, **dict(kwargs))
    except BaseException as err:
        conn.send(("error", _describe(err)))
        return
    conn.send(("ready", policy.observation))
    while True:
        try:
            command, payload = conn.recv()
        except EOFError:
            return
        if command == "stop":
            return
        try:
            if command == "reset":
                reset = getattr(policy, "reset", None)
                result = reset(payload) if callable(reset) else None
            else:
                result = policy.act(payload)
                result = tuple(np.asarray(result, dtype=np.float64).ravel().tolist()) if result is not None else None
        except BaseException as err:
            conn.send(("error", _describe(err)))
            continue
        conn.send(("ok", result))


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
        self._proc = self._ctx.Process(target=_serve, args=(child, self.spec, self.kwargs), daemon=True)
        self._proc.start()
        child.close()
        self._conn = parent
        status, payload = self._receive(self.start_timeout, "loading")
        if status != "ready":
            self.close()
            raise PolicyFailure(f"policy {self.spec!r} failed to load: {payload}")
        return payload

    def restart(self) -> None:
        """Kills the child (if any) and starts a fresh one."""
        self.close()
        self.observation = self.start()

    def _receive(self, timeout: float, what: str) -> tuple[str, Any]:
        assert self._conn is not None and self._proc is not None
        if not self._conn.poll(timeout):
            self._kill()
            raise PolicyFailure(f"policy {self.spec!r} did not answer {what} within {timeout} s (killed)")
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

    def act(self, observation: Any) -> tuple[float, float]:
        """(v, w) for an observation; PolicyFailure on an exception, a timeout, a dead child or a bad action."""
        return check_action(self._call("act", observation, self.step_timeout))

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
        from benchmark.policies import load_policy

        self.spec = spec
        self.kwargs = dict(kwargs or {})
        self.policy = load_policy(spec, **self.kwargs)
        self.observation: ObservationSpec = self.policy.observation

    def restart(self) -> None:
        """Rebuilds the policy from its factory."""
        self.__init__(self.spec, self.kwargs)  # type: ignore[misc]

    def reset(self, episode: EpisodeInfo) -> None:
        reset = getattr(self.policy, "reset", None)
        if callable(reset):
            try:
                reset(episode)
            except Exception as err:
                raise PolicyFailure(f"policy {self.spec!r} raised in reset: {_describe(err)}") from None

    def act(self, observation: Any) -> tuple[float, float]:
        try:
            result = self.policy.act(observation)
        except Exception as err:
            raise PolicyFailure(f"policy {self.spec!r} raised in act: {_describe(err)}") from None
        return check_action(result)

    def close(self) -> None:
        pass


def clip_action(v: float, w: float, v_max: float, w_max: float) -> tuple[float, float]:
    """(v, w) clipped to v in [0, v_max], |w| <= w_max."""
    return min(max(v, 0.0), v_max), min(max(w, -w_max), w_max)
