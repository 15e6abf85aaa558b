"""SCENEBENCH_HOME holds all state (database and caches); without it the XDG folders do; explicit paths win."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from leaderboard.storage import default_db_path
from metrics.state_dirs import cache_dir, data_dir
from scenegen.curriculum import SimilarityCache


def test_scenebench_home_holds_the_database_and_the_cache(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("XDG_DATA_HOME", str(tmp_path / "xdg-data"))
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg-cache"))
    monkeypatch.delenv("SCENEBENCH_HOME", raising=False)
    assert default_db_path() == tmp_path / "xdg-data" / "scenebench" / "leaderboard.sqlite"
    assert SimilarityCache().path == tmp_path / "xdg-cache" / "scenebench" / "ss_global.jsonl"
    monkeypatch.setenv("SCENEBENCH_HOME", str(tmp_path / "home"))
    assert data_dir() == tmp_path / "home" and cache_dir() == tmp_path / "home" / "cache"
    assert default_db_path() == tmp_path / "home" / "leaderboard.sqlite"
    assert SimilarityCache().path == tmp_path / "home" / "cache" / "ss_global.jsonl"
    assert SimilarityCache(tmp_path / "mine.jsonl").path == tmp_path / "mine.jsonl"  # an explicit path wins


def test_the_command_line_writes_its_database_under_scenebench_home(tmp_path: Path) -> None:
    env = {**os.environ, "SCENEBENCH_HOME": str(tmp_path / "state"), "HOME": str(tmp_path / "user")}
    script = Path(sys.executable).with_name("scenebench")
    done = subprocess.run([str(script), "leaderboard", "token", "add", "alice"], capture_output=True, text=True,
                          env=env, timeout=120)  # fmt: skip
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "state" / "leaderboard.sqlite").is_file() and not (tmp_path / "user").exists()
