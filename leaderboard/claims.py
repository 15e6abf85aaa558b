"""Who holds a running evaluation: a claim names its holder (``host:pid``) and carries a lease the holder renews.

A submission moves ``queued -> running`` in one atomic statement (:meth:`leaderboard.storage.Store.claim_next`), so
of two evaluators one wins; the claim then records :func:`claimant` and a heartbeat that the holder renews every
:data:`HEARTBEAT_S` while it waits for its evaluator. Another process (a server started while a CLI ``submit``
evaluates, or a second server on the same database) re-queues a running submission only when :func:`holder_gone`
says its holder is gone: a process of this host that no longer exists, or a lease not renewed for :data:`LEASE_S`
(a holder on another machine that died or hung).
"""

from __future__ import annotations

import os
import socket

__all__ = ["HEARTBEAT_S", "LEASE_S", "claimant", "holder_gone"]

LEASE_S = 60.0
"""A ``running`` claim whose holder has not renewed it for this long (s) is taken as abandoned: its holder's machine
died or hung. Holders renew every :data:`HEARTBEAT_S`."""
HEARTBEAT_S = 10.0


def claimant() -> str:
    """This process as a claim holder: ``host:pid``."""
    return f"{socket.gethostname()}:{os.getpid()}"


def holder_gone(holder: str, heartbeat_at: float | None, now: float) -> bool:
    """Whether a ``running`` claim is abandoned: its lease ran out, or its holder was a process of this host that no
    longer exists (found at once, without waiting for the lease)."""
    if heartbeat_at is None or now - heartbeat_at > LEASE_S:
        return True
    host, _, pid = holder.rpartition(":")
    if host != socket.gethostname() or not pid.isdigit():
        return False
    try:
        os.kill(int(pid), 0)
    except ProcessLookupError:
        return True
    except PermissionError:  # alive, another user's
        return False
    return False
