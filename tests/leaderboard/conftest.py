"""Fixtures of the leaderboard's hostile suite."""

from __future__ import annotations

import shutil
import socket
import tempfile
import threading
from pathlib import Path

import pytest


@pytest.fixture()
def public_tmp():
    """A folder other uids can enter (pytest's own tmp_path sits under a mode-0700 folder)."""
    path = Path(tempfile.mkdtemp(prefix="scenebench-test-"))
    path.chmod(0o755)
    yield path
    shutil.rmtree(path, ignore_errors=True)


@pytest.fixture()
def listener():
    """A TCP listener on the host's loopback that counts the connections it gets."""
    srv = socket.create_server(("127.0.0.1", 0))
    srv.settimeout(0.2)
    got = []
    stop = threading.Event()

    def loop() -> None:
        while not stop.is_set():
            try:
                got.append(srv.accept()[0])
            except OSError:
                continue

    thread = threading.Thread(target=loop, daemon=True)
    thread.start()
    yield srv.getsockname()[1], got
    stop.set()
    thread.join(2)
    srv.close()
