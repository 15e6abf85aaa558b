"""Exception root of scenebench and the errors of the metrics package.

Every package of scenebench roots its exceptions in :class:`ScenebenchError`, which lives here because
``metrics`` is the lowest package (imports only flow down: leaderboard -> benchmark -> scenegen -> metrics).
The CLI turns any ``ScenebenchError`` into one line on stderr and exit code 2.
"""

from __future__ import annotations

__all__ = ["MetricsError", "ScenebenchError"]


class ScenebenchError(Exception):
    """Base class of every error scenebench raises on purpose; the message names the bad value and the fix."""


class MetricsError(ScenebenchError, ValueError):
    """Bad input to a metric: wrong shape, non-binary values, empty sets, bad parameters."""
