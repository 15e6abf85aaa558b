"""Errors of the leaderboard package (rooted in :class:`metrics.errors.ScenebenchError`)."""

from __future__ import annotations

from metrics.scenebench_error import ScenebenchError

__all__ = [
    "EvaluationFailed", "LeaderboardError", "ProtocolError", "ScenebenchError", "StorageError", "SubmissionError",
]  # fmt: skip


class LeaderboardError(ScenebenchError):
    """Base class of leaderboard errors."""


class SubmissionError(LeaderboardError, ValueError):
    """A submission that is refused: bad archive, bad ``submission.toml``, too large; the message says why."""


class ProtocolError(LeaderboardError, ValueError):
    """An unknown protocol, or a protocol that cannot run (e.g. the test split without the operator secret)."""


class StorageError(LeaderboardError):
    """The database cannot be opened, is of a newer schema, or a record does not exist."""


class EvaluationFailed(LeaderboardError):
    """An evaluation that ended ``failed``; the message is the reason stored with the submission."""
