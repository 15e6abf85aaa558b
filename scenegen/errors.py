"""Errors of the scenegen package (all rooted in :class:`metrics.errors.ScenebenchError`)."""

from __future__ import annotations

from metrics.scenebench_error import ScenebenchError

__all__ = [
    "ConfigError", "ImportFormatError", "MapFormatError", "SceneFormatError", "SceneGenerationError",
    "ScenebenchError", "ScenegenError", "SuiteError",
]  # fmt: skip


class ScenegenError(ScenebenchError):
    """Base class of scenegen errors."""


class ConfigError(ScenegenError, ValueError):
    """A family config with an unknown or ill-typed key, or a value out of range."""


class SceneFormatError(ScenegenError, ValueError):
    """A scene JSON that cannot be read: corrupt, missing a field or holding a bad value (the field is named)."""


class MapFormatError(ScenegenError, ValueError):
    """A map_server YAML/PNG/PGM pair that cannot be read or written."""


class SceneGenerationError(ScenegenError, RuntimeError):
    """Rejection sampling gave up: no navigable scene within the allowed number of tries."""


class SuiteError(ScenegenError, ValueError):
    """An unknown suite, a corrupt suite folder, or a suite build that cannot be written."""


class ImportFormatError(ScenegenError, ValueError):
    """A world or map from another tool (Gazebo SDF, BARN, map_server) that cannot be represented as a Scene."""
