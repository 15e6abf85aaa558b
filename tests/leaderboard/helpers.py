"""Submission builders shared by the leaderboard tests."""

from __future__ import annotations

import io
import socket
import tarfile
import time
from pathlib import Path

import httpx

GOOD_AGENT = """
from benchmark.policies.base import ObservationSpec


class GoalSeeker:
    observation = ObservationSpec("scan")

    def act(self, obs):
        _, alpha = obs["goal"]
        return (0.25 if abs(alpha) < 0.3 else 0.0, max(-1.0, min(1.0, 2.0 * float(alpha))))


def make_policy():
    return GoalSeeker()
"""

HOSTILE_ACT = {
    "socket": "import socket\n        socket.create_connection(('192.0.2.1', 80), timeout=2)",
    "memory": "blob = bytearray(10 * 2**30)\n        blob[-1] = 1",
    "sleep": "import time\n        time.sleep(3600)",
}


def manifest(name: str) -> str:
    return (f'name = "{name}"\nauthors = ["Test Author"]\ncontact = "test@example.org"\n'
            'policy = "agent:make_policy"\nobservation = "scan"\n')  # fmt: skip


# Hostile code run as the policy loads (the sandbox's limits hold from its start): a fork bomb in ``act`` can take
# longer than the 1 s step deadline to reach the process limit on a busy machine, and then fails as a timeout.
HOSTILE_LOAD = {
    "fork": (
        "import os, time\n    for _ in range(500):\n        if os.fork() == 0:\n"
        "            time.sleep(20)\n            os._exit(0)"
    ),
}


def hostile_agent(kind: str, db_path: str = "") -> str:
    if kind in HOSTILE_LOAD:
        return GOOD_AGENT.replace("def make_policy():\n", f"def make_policy():\n    {HOSTILE_LOAD[kind]}\n")
    if kind == "readdb":
        return GOOD_AGENT.replace(
            "def make_policy():\n", f"def make_policy():\n    open({db_path!r}, 'rb').read(100)\n"
        )
    return GOOD_AGENT.replace("    def act(self, obs):\n", f"    def act(self, obs):\n        {HOSTILE_ACT[kind]}\n")


def archive(files: dict[str, str | bytes], extra: list[tarfile.TarInfo] | None = None) -> bytes:
    """A .tar.gz with ``files`` (name -> content) and raw extra members."""
    buf = io.BytesIO()
    with tarfile.open(fileobj=buf, mode="w:gz") as tar:
        for name, content in files.items():
            data = content.encode() if isinstance(content, str) else content
            info = tarfile.TarInfo(name)
            info.size = len(data)
            tar.addfile(info, io.BytesIO(data))
        for info in extra or []:
            tar.addfile(info, io.BytesIO(b"x" * info.size) if info.size else None)
    return buf.getvalue()


def submission(name: str, agent: str = GOOD_AGENT) -> bytes:
    return archive({"submission.toml": manifest(name), "agent.py": agent})


def folder(path: Path, name: str, agent: str = GOOD_AGENT) -> Path:
    path.mkdir(parents=True, exist_ok=True)
    (path / "submission.toml").write_text(manifest(name))
    (path / "agent.py").write_text(agent)
    return path


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def wait_until_up(url: str, tries: int = 200) -> None:
    """Polls the leaderboard API until the server answers (0.1 s apart)."""
    for _ in range(tries):
        try:
            httpx.get(url + "/api/leaderboard", timeout=1)
            return
        except httpx.HTTPError:
            time.sleep(0.1)
