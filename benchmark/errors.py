"""Errors of the benchmark package (all rooted in :class:`metrics.errors.ScenebenchError`)."""

from __future__ import annotations

from metrics.scenebench_error import ScenebenchError

__all__ = ["ActionError", "BenchmarkError", "LogFormatError", "ObservationError", "ScenebenchError", "WorldError"]


class BenchmarkError(ScenebenchError):
    """Base class of benchmark errors."""


class WorldError(BenchmarkError, ValueError):
    """A scene that cannot be loaded into PyBullet, a bad pose, a bad robot or sensor setting."""


class ActionError(BenchmarkError, ValueError):
    """An action that is NaN, of the wrong shape, or outside the action space."""


class ObservationError(BenchmarkError, ValueError):
    """An unknown observation name or sensor data of the wrong shape for it."""


class LogFormatError(BenchmarkError, ValueError):
    """An MCAP episode log that cannot be read."""
