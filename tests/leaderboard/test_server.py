"""The running leaderboard: uvicorn on a free port with its worker, driven over HTTP and by headless Chromium.

Real evaluations (PyBullet + the sandbox) on the small ``leaderboard-smoke-v0``/``leaderboard-test-v0`` protocols.
"""

from __future__ import annotations

import concurrent.futures
import os
import shutil
import socket
import tarfile
import threading
import time

import httpx
import pytest
import uvicorn

from leaderboard.sandbox import bwrap_works
from leaderboard.storage import Store
from leaderboard.web import create_app

from .helpers import GOOD_AGENT, archive, free_port, hostile_agent, manifest, submission, wait_until_up

CHROMIUM = shutil.which("chromium")


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    db = tmp_path_factory.mktemp("lb") / "leaderboard.sqlite"
    token = Store(db).add_token("tester")
    app = create_app(db, default_protocol="leaderboard-smoke-v0", poll_s=0.5)
    port = free_port()
    srv = uvicorn.Server(uvicorn.Config(app, host="127.0.0.1", port=port, log_level="warning"))
    thread = threading.Thread(target=srv.run, daemon=True)
    thread.start()
    url = f"http://127.0.0.1:{port}"
    wait_until_up(url)
    yield {"url": url, "token": token, "db": str(db)}
    srv.should_exit = True
    thread.join(10)


def _post(server, data: bytes, token: str | None, protocol: str = "leaderboard-smoke-v0") -> httpx.Response:
    headers = {"Authorization": f"Bearer {token}"} if token else {}
    return httpx.post(server["url"] + "/api/submissions", files={"file": ("s.tar.gz", data)},
                      data={"protocol": protocol}, headers=headers, timeout=30)  # fmt: skip


def _wait(server, ids: list[int], limit: float = 240.0) -> dict[int, dict]:
    deadline, out = time.monotonic() + limit, {}
    while time.monotonic() < deadline:
        out = {i: httpx.get(f"{server['url']}/api/submissions/{i}", timeout=10).json() for i in ids}
        if all(s["status"] in ("done", "failed") for s in out.values()):
            return out
        time.sleep(0.5)
    raise AssertionError(f"not finished in {limit} s: {[(i, s['status']) for i, s in out.items()]}")


def test_upload_without_or_with_a_wrong_token_is_401(server):
    assert _post(server, submission("anon"), None).status_code == 401
    assert _post(server, submission("anon"), "not-a-token").status_code == 401


def test_ten_parallel_submissions_are_all_stored_and_evaluated(server):
    with concurrent.futures.ThreadPoolExecutor(10) as pool:
        responses = list(pool.map(lambda i: _post(server, submission(f"par-{i}"), server["token"]), range(10)))
    assert [r.status_code for r in responses] == [201] * 10
    ids = [r.json()["id"] for r in responses]
    assert len(set(ids)) == 10
    done = _wait(server, ids)
    assert {s["status"] for s in done.values()} == {"done"}, {i: s["reason"] for i, s in done.items()}
    board = httpx.get(server["url"] + "/api/leaderboard", timeout=10).json()
    assert set(ids) <= {r["id"] for r in board}


def _sandbox_processes() -> list[int]:
    out = []
    for entry in os.listdir("/proc"):
        try:
            with open(f"/proc/{entry}/status") as fh:
                uid = int(next(x for x in fh if x.startswith("Uid:")).split()[1])
            if 200_000 <= uid < 300_000:  # SandboxLimits' default uid range (other test modules use others)
                out.append(int(entry))
        except (OSError, StopIteration, ValueError):
            continue
    return out


@pytest.mark.skipif(os.geteuid() != 0, reason="the database and NPROC checks rely on the uid switch (root only)")
def test_hostile_submissions_end_failed_with_their_reason(server):
    bad = archive({"submission.toml": manifest("escape"), "agent.py": "", "../escape.py": "x"})
    r = _post(server, bad, server["token"])
    assert r.status_code == 400 and "'..'" in r.json()["detail"]
    expected = {
        "socket": "Network is unreachable",
        "fork": "Resource temporarily unavailable",
        "memory": "MemoryError",
        "sleep": "did not answer act within",
        # under bubblewrap the database is not even in the sandbox's view; the root sandbox covers it, mode 000
        "readdb": "FileNotFoundError" if bwrap_works() else "PermissionError",
    }
    ids = {}
    for kind in expected:
        r = _post(server, submission(f"hostile-{kind}", hostile_agent(kind, server["db"])), server["token"])
        assert r.status_code == 201, r.text
        ids[kind] = r.json()["id"]
    done = _wait(server, list(ids.values()))
    for kind, sid in ids.items():
        assert done[sid]["status"] == "failed", (kind, done[sid])
        assert expected[kind] in done[sid]["reason"], (kind, done[sid]["reason"])
    assert httpx.get(server["url"] + "/api/leaderboard", timeout=10).status_code == 200
    deadline = time.monotonic() + 10  # a killed sandbox's processes are reaped soon, not at once, on a busy machine
    while _sandbox_processes() and time.monotonic() < deadline:
        time.sleep(0.2)
    assert _sandbox_processes() == []  # a leak (the fork bomb's children sleep 20 s) would still be here


@pytest.mark.skipif(CHROMIUM is None, reason="Debian's chromium is not installed")
def test_browser_upload_waits_for_done_and_sees_it_ranked(server, tmp_path):
    from playwright.sync_api import expect, sync_playwright

    path = tmp_path / "browser.tar.gz"
    path.write_bytes(submission("browser-entry"))
    with sync_playwright() as pw:
        browser = pw.chromium.launch(
            executable_path=CHROMIUM,
            args=["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking"],
        )
        try:
            page = browser.new_page()
            page.goto(server["url"] + "/submit")
            page.set_input_files("#file", str(path))
            page.fill("#token", server["token"])
            page.select_option("#protocol", "leaderboard-test-v0")
            page.click("#upload")
            page.wait_for_url("**/submissions/*")
            expect(page.locator("#status")).to_have_text("done", timeout=180_000)
            assert page.locator("#scenes tbody tr").count() == 2
            assert page.locator("#sr-vs-ss circle").count() == 2
            page.goto(server["url"] + "/?protocol=leaderboard-test-v0")
            board = 'table.board[data-protocol="leaderboard-test-v0"]'  # one board per protocol
            row = page.locator(f"{board} tbody tr", has_text="browser-entry")
            assert row.count() == 1 and row.locator("td").first.text_content().strip() == "1"
            page.locator(f"{board} th", has_text="SR").first.click()  # sorting keeps the row
            assert page.locator(f"{board} tbody tr", has_text="browser-entry").count() == 1
            errors: list[str] = []
            page.on("pageerror", lambda err: errors.append(str(err)))
            page.goto(server["url"] + "/")  # every protocol's board on one page: sort the last one by name
            last = page.locator("table.board").last
            names = [t.strip() for t in last.locator("tbody tr td:nth-child(2)").all_text_contents()]
            last.locator("th", has_text="name").click()
            after = [t.strip() for t in last.locator("tbody tr td:nth-child(2)").all_text_contents()]
            assert not errors and after == sorted(names), (errors, names, after)
        finally:
            browser.close()


def _raw_request(server, head: str) -> str:
    """Sends only a request head (no body) and returns the status line the server answers with."""
    host, port = server["url"].removeprefix("http://").split(":")
    with socket.create_connection((host, int(port)), timeout=10) as conn:
        conn.sendall(head.encode())
        return conn.recv(4096).decode(errors="replace").splitlines()[0]


def test_an_upload_is_refused_before_its_body_is_sent(server):
    # 300 MB announced, no byte of it sent: the answer comes from the headers alone
    big = "Content-Type: multipart/form-data; boundary=x\r\nContent-Length: 314572800\r\n"
    assert " 401 " in _raw_request(server, f"POST /api/submissions HTTP/1.1\r\nHost: x\r\n{big}\r\n")
    authed = f"Authorization: Bearer {server['token']}\r\n"
    assert " 413 " in _raw_request(server, f"POST /api/submissions HTTP/1.1\r\nHost: x\r\n{authed}{big}\r\n")
    assert " 413 " in _raw_request(server, f"POST /submit HTTP/1.1\r\nHost: x\r\n{big}\r\n")
    chunked = "Transfer-Encoding: chunked\r\n"
    assert " 411 " in _raw_request(server, f"POST /api/submissions HTTP/1.1\r\nHost: x\r\n{authed}{chunked}\r\n")


def test_bad_ids_and_archives_are_4xx_never_500(server):
    for sid in ("99999999999999999999", "0", "-3"):
        assert httpx.get(f"{server['url']}/api/submissions/{sid}", timeout=10).status_code in (404, 422)
        assert httpx.get(f"{server['url']}/submissions/{sid}", timeout=10).status_code in (404, 422)
    file_then_child = archive({"submission.toml": manifest("a"), "agent.py": "", "a": "x", "a/b": "y"})
    dir_then_file = archive({"submission.toml": manifest("b"), "agent.py": ""},
                            extra=[_dir("c"), _file("c", 3)])  # fmt: skip
    long_name = archive({"submission.toml": manifest("c"), "agent.py": "", "n" * 300: "x"})
    huge_author = archive({"submission.toml": manifest("d").replace("Test Author", "A" * (8 * 2**20)),
                           "agent.py": GOOD_AGENT})  # fmt: skip
    for data, words in ((file_then_child, "cannot be unpacked"), (dir_then_file, "cannot be unpacked"),
                        (long_name, "longer than"), (huge_author, "authors")):  # fmt: skip
        r = _post(server, data, server["token"])
        assert r.status_code == 400 and words in r.json()["detail"], r.text


def _dir(name: str) -> tarfile.TarInfo:
    info = tarfile.TarInfo(name)
    info.type = tarfile.DIRTYPE
    return info


def _file(name: str, size: int) -> tarfile.TarInfo:
    info = tarfile.TarInfo(name)
    info.size = size
    return info
