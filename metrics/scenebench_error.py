"""The exception root of scenebench.

Every package roots its exceptions in :class:`ScenebenchError` and re-exports it from its ``errors`` module
(``from benchmark.errors import ScenebenchError`` works as well as ``from metrics.errors import ...``). It lives in
``metrics`` because that is the lowest package (imports only flow down: leaderboard -> benchmark -> scenegen ->
metrics). The CLI turns any ``ScenebenchError`` into one line on stderr and exit code 2.
"""

from __future__ import annotations

__all__ = ["ScenebenchError"]


class ScenebenchError(Exception):
    """Base class of every error scenebench raises on purpose; the message names the bad value and the fix."""
