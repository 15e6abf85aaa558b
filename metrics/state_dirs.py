"""Where scenebench keeps state between commands: the leaderboard database and the SS_global cache.

``SCENEBENCH_HOME`` (when set) holds everything: ``$SCENEBENCH_HOME/leaderboard.sqlite`` and
``$SCENEBENCH_HOME/cache/``, so two checkouts or two experiments never share state by accident (set it per project,
e.g. ``export SCENEBENCH_HOME=$PWD/.scenebench``). Unset, the XDG defaults of the user apply:
``$XDG_DATA_HOME/scenebench`` (``~/.local/share/scenebench``) for data and ``$XDG_CACHE_HOME/scenebench``
(``~/.cache/scenebench``) for caches. Every command that uses one also takes an explicit path (``--db``,
``--cache``), which wins over both.
"""

from __future__ import annotations

import os
from pathlib import Path

__all__ = ["HOME_ENV", "cache_dir", "data_dir"]

HOME_ENV = "SCENEBENCH_HOME"


def data_dir() -> Path:
    """Folder of scenebench's lasting data (the leaderboard database): ``$SCENEBENCH_HOME``, else
    ``$XDG_DATA_HOME/scenebench`` (``~/.local/share/scenebench`` when unset)."""
    if os.environ.get(HOME_ENV):
        return Path(os.environ[HOME_ENV])
    return Path(os.environ.get("XDG_DATA_HOME") or Path.home() / ".local" / "share") / "scenebench"


def cache_dir() -> Path:
    """Folder of scenebench's caches (safe to delete): ``$SCENEBENCH_HOME/cache``, else
    ``$XDG_CACHE_HOME/scenebench`` (``~/.cache/scenebench`` when unset)."""
    if os.environ.get(HOME_ENV):
        return Path(os.environ[HOME_ENV]) / "cache"
    return Path(os.environ.get("XDG_CACHE_HOME") or Path.home() / ".cache") / "scenebench"
