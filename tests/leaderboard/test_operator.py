"""The sandbox as an ordinary (non-root) operator runs it, and the secret file of ``serve``, through the real CLI in
subprocesses (issue: sandbox holes, findings 1 and 2). Split from ``test_isolation.py`` so the two halves of the
hostile suite run side by side."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

from fastapi.testclient import TestClient

from leaderboard.sandbox import expose_interpreter
from leaderboard.storage import Store
from leaderboard.web import create_app
from tests.leaderboard.helpers import GOOD_AGENT, folder
from tests.leaderboard.test_isolation import (
    ATTACKS,
    SECRET,
    _check_isolated,
    _report,
    _targets,
    needs_bwrap,
    needs_root,
)

OPERATOR_UID = 150_777
"""An ordinary (non-root) uid the operator-side processes of these tests run as."""


def _as_operator(uid: int):
    """preexec_fn: an ordinary operator uid; the interpreter under /root stays reachable (a private mount
    namespace, as the sandbox itself does it), nothing else of root's."""

    def drop() -> None:
        expose_interpreter()
        os.setgroups([])
        os.setgid(uid)
        os.setuid(uid)

    return drop


def _cli(args: list[str], uid: int, env: dict[str, str]) -> subprocess.CompletedProcess:
    script = Path(sys.executable).with_name("scenebench")
    return subprocess.run([str(script), *args], capture_output=True, text=True, timeout=600, env=env,
                          preexec_fn=_as_operator(uid), cwd="/")  # fmt: skip


def _operator_home(tmp: Path) -> Path:
    home = tmp / "operator"
    home.mkdir()
    os.chown(home, OPERATOR_UID, OPERATOR_UID)
    return home


@needs_root
def test_an_ordinary_operator_without_isolation_is_refused_and_trusted_code_is_marked(public_tmp: Path) -> None:
    home = _operator_home(public_tmp)
    sub = folder(home / "good", "good", GOOD_AGENT)
    for path in [sub, *sub.rglob("*")]:
        os.chown(path, OPERATOR_UID, OPERATOR_UID)
    db = home / "lb.sqlite"
    # no bubblewrap on PATH and not root: nothing can isolate the code
    env = {"PATH": "/nonexistent", "HOME": str(home), "SCENEBENCH_LEADERBOARD_SECRET": SECRET}
    args = ["leaderboard", "submit", str(sub), "--protocol", "leaderboard-smoke-v0", "--db", str(db)]
    refused = _cli(args, OPERATOR_UID, env)
    assert refused.returncode == 2, refused.stderr
    line = refused.stderr.strip()
    assert "\n" not in line and "bubblewrap" in line and "--trusted-code" in line
    assert not db.exists() or Store(db).submissions() == []
    trusted = _cli([*args, "--trusted-code"], OPERATOR_UID, env)
    assert trusted.returncode == 0, trusted.stderr
    record = Store(db).submission(1)
    assert record["status"] == "done" and record["evaluation"]["sandbox"]["isolation"] == "trusted-code"
    page = TestClient(create_app(db, worker=False)).get("/").text
    assert "trusted code, unsandboxed" in page


@needs_root
@needs_bwrap
def test_an_ordinary_operator_with_bubblewrap_evaluates_in_isolation(public_tmp: Path, listener) -> None:
    port, got = listener
    home = _operator_home(public_tmp)
    db = home / "lb.sqlite"
    targets = {**_targets(home, port, os.getpid()), "db": str(db)}
    targets.pop("secret_file")
    secret_file = home / "private" / "secret"
    agent = ATTACKS.format(secret=SECRET, targets={**targets, "secret_file": str(secret_file)})
    sub = folder(home / "hostile", "hostile", agent)
    for path in [home, *home.rglob("*")]:
        os.chown(path, OPERATOR_UID, OPERATOR_UID)
    env = {"PATH": os.environ["PATH"], "HOME": str(home), "SCENEBENCH_LEADERBOARD_SECRET": SECRET,
           "SCENEBENCH_LEADERBOARD_SECRET_FILE": str(secret_file)}  # fmt: skip
    done = _cli(["leaderboard", "submit", str(sub), "--protocol", "leaderboard-smoke-v0", "--db", str(db)],
                OPERATOR_UID, env)  # fmt: skip
    # the hostile policy fails to load: its report is the reason, printed as the one error line of exit code 2
    assert done.returncode == 2 and "failed" in done.stderr and done.stderr.count("\n") == 1, done.stderr
    record = Store(db).submission(1)
    assert record["status"] == "failed"
    _check_isolated(_report(record["reason"]), {**targets, "secret_file": str(secret_file)}, got, None)
