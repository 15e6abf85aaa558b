"""Who holds a running evaluation: a claim names its holder process and carries a lease the holder renews.

A submission moves ``queued -> running`` in one atomic statement (:meth:`leaderboard.storage.Store.claim_next`), so
of two evaluators one wins; the claim then records :func:`claimant` and a heartbeat that the holder renews every
:data:`HEARTBEAT_S` while it waits for its evaluator. Another process (a server started while a CLI ``submit``
evaluates, or a second server on the same database) re-queues a running submission only when :func:`holder_gone`
says its holder is gone:

* a holder on this host, in this pid namespace, is asked directly: gone when no process has its pid *and* its start
  time (so a recycled pid does not keep a dead claim alive), alive otherwise, however long its lease (a suspended
  laptop's live evaluation is left alone);
* any other holder (another machine, or a container with its own pid namespace under the same host name) is judged
  by its lease: gone when its heartbeat is older than :data:`LEASE_S`. Heartbeats are the holders' wall clocks, so
  hosts sharing one database need clocks within a fraction of the lease (NTP gives milliseconds).
"""

from __future__ import annotations

import os
import socket
from pathlib import Path

__all__ = ["HEARTBEAT_S", "LEASE_S", "claimant", "holder_gone"]

LEASE_S = 60.0
"""A ``running`` claim of a holder elsewhere whose heartbeat is older than this (s) is taken as abandoned: its
machine died or hung. Holders renew every :data:`HEARTBEAT_S`."""
HEARTBEAT_S = 10.0


def _pid_namespace() -> str:
    try:
        return os.readlink("/proc/self/ns/pid").removeprefix("pid:").strip("[]")
    except OSError:  # no /proc (not Linux): the host name alone names the machine
        return "-"


def _start_time(pid: int) -> str | None:
    """The process's start time in clock ticks since boot (``/proc/PID/stat`` field 22), "-" without /proc, None
    when no such process exists."""
    try:
        stat = Path(f"/proc/{pid}/stat").read_text()
    except FileNotFoundError:
        return None
    except OSError:
        return "-"
    return stat.rpartition(")")[2].split()[19]  # fields after the command name (which may hold spaces)


def claimant(pid: int | None = None) -> str:
    """A claim holder: ``host:pid-namespace:pid:start-time`` of this process (or of ``pid``)."""
    pid = os.getpid() if pid is None else pid
    return f"{socket.gethostname()}:{_pid_namespace()}:{pid}:{_start_time(pid) or '-'}"


def holder_gone(holder: str, heartbeat_at: float | None, now: float) -> bool:
    """Whether a ``running`` claim is abandoned (see the module docstring).

    Args:
        holder: The claim's :func:`claimant` string (claims from before holders were recorded: empty).
        heartbeat_at: Its last heartbeat, s since the epoch (None: never renewed).
        now: The present, s since the epoch.
    """
    parts = holder.split(":")
    if len(parts) == 4 and parts[0] == socket.gethostname() and parts[1] == _pid_namespace() and parts[2].isdigit():
        started = _start_time(int(parts[2]))
        if started is None:
            return True
        return started != "-" and parts[3] != "-" and started != parts[3]  # a recycled pid: the holder is gone
    return heartbeat_at is None or now - heartbeat_at > LEASE_S
