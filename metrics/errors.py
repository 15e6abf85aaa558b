"""The errors of the metrics package, and the exception root :class:`ScenebenchError` (defined in
:mod:`metrics.scenebench_error`, re-exported here as from every package's ``errors`` module)."""

from __future__ import annotations

from metrics.scenebench_error import ScenebenchError

__all__ = ["MetricsError", "ScenebenchError"]


class MetricsError(ScenebenchError, ValueError):
    """Bad input to a metric: wrong shape, non-binary values, empty sets, bad parameters."""
