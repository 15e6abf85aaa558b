"""``serve --secret-file``: the file stays hidden from every submission and its text never reaches the page (issue:
sandbox holes, finding 2), through a real server in a subprocess. Its own file, so the hostile suite's slow halves
run side by side."""

from __future__ import annotations

import subprocess
import sys
import time
from pathlib import Path

import httpx

from leaderboard.storage import Store
from tests.leaderboard.helpers import GOOD_AGENT, free_port, submission, wait_until_up
from tests.leaderboard.test_isolation import SECRET, needs_root

READ_SECRET = GOOD_AGENT.replace(
    "def make_policy():\n", "def make_policy():\n    raise RuntimeError('READ:' + open({path!r}).read())\n"
)


@needs_root
def test_serve_secret_file_stays_hidden_from_every_submission_and_never_reaches_the_page(public_tmp: Path) -> None:
    # The root sandbox (no bubblewrap on PATH), where a world-readable secret file was readable unless hidden.
    secret_file = public_tmp / "secret.txt"
    secret_file.write_text(SECRET + "\n")
    secret_file.chmod(0o644)
    db = public_tmp / "lb.sqlite"
    token = Store(db).add_token("tester")
    port = free_port()
    script = Path(sys.executable).with_name("scenebench")
    env = {"PATH": "/nonexistent", "HOME": str(public_tmp)}
    server = subprocess.Popen([str(script), "leaderboard", "serve", "--db", str(db), "--port", str(port),
                               "--secret-file", str(secret_file), "--protocol", "leaderboard-smoke-v0"], env=env,
                              stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)  # fmt: skip
    try:
        url = f"http://127.0.0.1:{port}"
        wait_until_up(url)
        agent = READ_SECRET.format(path=str(secret_file))
        ids = []
        for i in range(2):  # the second one runs in the same long-lived evaluator as the first
            r = httpx.post(url + "/api/submissions", files={"file": ("s.tar.gz", submission(f"reader{i}", agent))},
                           data={"protocol": "leaderboard-smoke-v0"}, headers={"Authorization": f"Bearer {token}"},
                           timeout=60)  # fmt: skip
            assert r.status_code == 201, r.text
            ids.append(r.json()["id"])
        deadline = time.time() + 240
        while time.time() < deadline and any(Store(db).submission(i)["status"] in ("queued", "running") for i in ids):
            time.sleep(1)
        for sid in ids:
            s = Store(db).submission(sid)
            assert s["status"] == "failed" and "READ:" not in s["reason"], s["reason"]  # it could not even open it
            assert SECRET not in httpx.get(f"{url}/submissions/{sid}", timeout=10).text
    finally:
        server.terminate()
        server.wait(20)
