"""One evaluation per submission whichever process starts first (CLI submit, then serve on the same database);
what a server offers without the operator secret; the per-protocol board, the submission page, the template."""

from __future__ import annotations

import contextlib
import html.parser
import os
import re
import signal
import sqlite3
import subprocess
import sys
import time
from pathlib import Path

import httpx
import pytest
from fastapi.testclient import TestClient

from leaderboard.claims import LEASE_S, claimant
from leaderboard.errors import ProtocolError, SubmissionError
from leaderboard.storage import Store
from leaderboard.submission import parse_manifest
from leaderboard.template import init_submission
from leaderboard.web import SCORE_HELP, create_app
from metrics.leaderboard_scores import sr_interval

from .helpers import GOOD_AGENT, folder, free_port, manifest, wait_until_up

SCENEBENCH = str(Path(sys.executable).with_name("scenebench"))
ENV = {k: v for k, v in os.environ.items() if not k.startswith("SCENEBENCH_LEADERBOARD_SECRET")}


def _finish(store: Store, sid: int, protocol: str, scene_sr: dict[str, float], tier: str = "easy") -> None:
    """Stores a finished evaluation with the given per-scene SRs (one episode row per scene)."""
    sr = sum(scene_sr.values()) / len(scene_sr)
    record = {"protocol": protocol, "protocol_spec": {}, "secret_fingerprint": "", "sandbox": {"isolation": "root"},
              "reference_scene": "train-001", "sr": sr, "spl": sr, "barn": 0.1, "collision_rate": 1 - sr,
              "mean_time_s": 10.0, "transferability": sr, "sr_per_tier": {tier: sr}, "episodes": len(scene_sr),
              "wall_s": 1.0}  # fmt: skip
    scenes = [{"scene": s, "tier": tier, "ss_global": 0.5, "episodes": 1, "sr": v, "spl": v, "barn": 0.1,
               "collision_rate": 1 - v} for s, v in scene_sr.items()]  # fmt: skip
    episodes = [{"scene": s, "episode": 0, "seed": 1, "outcome": "success" if v else "collision", "time_s": 10.0,
                 "path_length_m": 5.0, "optimal_length_m": 5.0, "spl": v, "barn_score": 0.1, "min_clearance_m": 0.1,
                 "steps": 100} for s, v in scene_sr.items()]  # fmt: skip
    store.finish(sid, record, scenes, episodes)


def _add(store: Store, name: str, protocol: str = "leaderboard-test-v0") -> int:
    return store.add_submission(parse_manifest(manifest(name)), b"data", protocol)


# -- claims ------------------------------------------------------------------------------------------------------
def test_cli_submit_then_serve_on_the_same_database_evaluates_once(tmp_path: Path) -> None:
    db = tmp_path / "lb.sqlite"
    # each of the 4 episodes starts with a 4 s reset, so the CLI is still evaluating when the server is up
    slow = GOOD_AGENT.replace("    def act(self, obs):\n", "    def reset(self, episode):\n        import time\n"
                              "        time.sleep(4)\n\n    def act(self, obs):\n")  # fmt: skip
    sub = folder(tmp_path / "slow", "slow-entry", slow)
    cli = subprocess.Popen([SCENEBENCH, "leaderboard", "submit", str(sub), "--protocol", "leaderboard-test-v0",
                            "--db", str(db)], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=ENV,
                           start_new_session=True)  # fmt: skip
    server = None
    try:
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline:  # wait until the CLI holds its claim
            if db.exists() and Store(db).submissions() and Store(db).submission(1)["status"] == "running":
                break
            time.sleep(0.1)
        started = Store(db).submission(1)["started_at"]
        assert started is not None, "the CLI never started evaluating"
        port = free_port()
        with open(tmp_path / "serve.log", "w") as log:
            server = subprocess.Popen([SCENEBENCH, "leaderboard", "serve", "--db", str(db), "--port", str(port),
                                       "--protocol", "leaderboard-test-v0"], stdout=log, stderr=log, env=ENV,
                                      start_new_session=True)  # fmt: skip
        wait_until_up(f"http://127.0.0.1:{port}")
        assert Store(db).submission(1)["status"] == "running", "the CLI finished before the server was up: no race"
        out, err = cli.communicate(timeout=300)
        assert cli.returncode == 0 and ": done (SR" in out, (out, err)
        listed = httpx.get(f"http://127.0.0.1:{port}/api/submissions", timeout=10).json()
    finally:
        for proc in (cli, server):  # each with its evaluator and sandbox children
            if proc is not None and proc.poll() is None:
                with contextlib.suppress(ProcessLookupError):
                    os.killpg(proc.pid, signal.SIGKILL)
                proc.wait(10)
    record = Store(db).submission(1)  # evaluated once, by the CLI: the server neither re-queued nor re-ran it
    assert record["status"] == "done" and record["reason"] == "" and record["started_at"] == started
    with sqlite3.connect(db) as conn:
        assert conn.execute("SELECT COUNT(*) FROM evaluations WHERE submission_id = 1").fetchone()[0] == 1
    assert [(s["id"], s["status"]) for s in listed] == [(1, "done")]


def test_only_claims_whose_holder_is_gone_are_queued_again(tmp_path: Path) -> None:
    store = Store(tmp_path / "lb.sqlite")
    live, dead, recycled, stale, remote = (_add(store, n) for n in ("live", "dead", "recycled", "stale", "remote"))
    for sid in (live, dead, recycled, stale, remote):
        assert store.claim(sid)
    gone = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"], capture_output=True, text=True)
    host, ns, pid, started = claimant().split(":")
    old = time.time() - LEASE_S - 1
    with sqlite3.connect(store.path) as conn:  # what other processes' claims look like in the database
        conn.execute("UPDATE submissions SET claimed_by = ? WHERE id = ?", (claimant(int(gone.stdout)), dead))
        # our own pid with another start time: a process that held the claim and whose pid was recycled
        conn.execute("UPDATE submissions SET claimed_by = ? WHERE id = ?", (f"{host}:{ns}:{pid}:1", recycled))
        conn.execute("UPDATE submissions SET claimed_by = ?, heartbeat_at = ? WHERE id = ?",
                     (f"another-host:{ns}:{pid}:{started}", old, stale))  # fmt: skip
        conn.execute("UPDATE submissions SET claimed_by = ? WHERE id = ?", (f"{host}:other-ns:{pid}:1", remote))
        conn.execute("UPDATE submissions SET heartbeat_at = ? WHERE id = ?", (old, live))  # a stalled, live holder
    assert store.requeue_running() == 3
    status = {sid: store.submission(sid)["status"] for sid in (live, dead, recycled, stale, remote)}
    assert status == {live: "running", dead: "queued", recycled: "queued", stale: "queued", remote: "running"}
    assert store.heartbeat(live) and not store.heartbeat(dead)  # a re-queued claim is no longer ours to renew
    assert not store.fail(remote, "not ours", holder=claimant()) and store.submission(remote)["status"] == "running"
    assert store.fail(live, "ours", holder=claimant()) and store.submission(live)["status"] == "failed"


def test_a_server_without_the_secret_leaves_hidden_protocols_queued(tmp_path: Path) -> None:
    store = Store(tmp_path / "lb.sqlite")
    hidden = _add(store, "for-the-operator", "leaderboard-v1")
    public = _add(store, "public", "leaderboard-dev-v1")
    assert store.claim_next(["leaderboard-dev-v1", "leaderboard-test-v0"]) == public
    assert store.claim_next(["leaderboard-dev-v1"]) is None and store.submission(hidden)["status"] == "queued"
    assert store.claim_next() == hidden
    now = store.add_submission(parse_manifest(manifest("now")), b"data", "leaderboard-test-v0", claim=True)
    record = store.submission(now)
    assert record["status"] == "running" and record["started_at"] is not None and store.claim_next() is None


def test_a_second_evaluation_neither_adds_a_row_nor_undoes_the_first(tmp_path: Path) -> None:
    store = Store(tmp_path / "lb.sqlite")
    sid = _add(store, "twice")
    _finish(store, sid, "leaderboard-test-v0", {"a": 1.0, "b": 0.0})
    _finish(store, sid, "leaderboard-test-v0", {"a": 0.0, "b": 0.0})  # a late duplicate
    store.fail(sid, "the duplicate's evaluator died")
    record = store.submission(sid)
    assert record["status"] == "done" and record["evaluation"]["sr"] == 0.5 and record["reason"] == ""
    with sqlite3.connect(store.path) as conn:
        assert conn.execute("SELECT COUNT(*) FROM evaluations").fetchone()[0] == 1


# -- protocols a server can run ------------------------------------------------------------------------------------
def test_a_server_without_the_secret_refuses_hidden_protocols_and_offers_what_it_can_run(tmp_path: Path) -> None:
    db = tmp_path / "lb.sqlite"
    with pytest.raises(ProtocolError, match=r"leaderboard-v1 draws its episodes from the operator secret.*--secret"):
        create_app(db, None, "leaderboard-v1", trusted_code=True)
    token = Store(db).add_token("t")
    with TestClient(create_app(db, None, worker=False)) as plain:
        form = plain.get("/submit").text
        assert 'value="leaderboard-dev-v1" selected' in form and 'value="leaderboard-v1"' in form  # no worker here
    with TestClient(create_app(db, None, trusted_code=True, poll_s=60)) as client:
        form = client.get("/submit").text
        offered = re.findall(r'<option value="([^"]+)"', form)
        assert 'value="leaderboard-dev-v1" selected' in form and "leaderboard-v1" not in offered, offered
        auth = {"Authorization": f"Bearer {token}"}
        answer = client.post("/api/submissions", files={"file": ("s.tar.gz", b"x")},
                             data={"protocol": "leaderboard-v1"},
                             headers=auth)  # fmt: skip
        assert answer.status_code == 400 and "cannot evaluate leaderboard-v1" in answer.json()["detail"]
        assert client.get("/api/submissions").json() == []
    with TestClient(create_app(db, b"operator secret", trusted_code=True, poll_s=60)) as client:
        assert 'value="leaderboard-v1" selected' in client.get("/submit").text


def test_cli_submit_of_a_hidden_protocol_without_secret_is_refused_before_anything_is_stored(tmp_path: Path) -> None:
    db = tmp_path / "lb.sqlite"
    sub = folder(tmp_path / "s", "hidden")
    done = subprocess.run([SCENEBENCH, "leaderboard", "submit", str(sub), "--protocol", "leaderboard-v1", "--db",
                           str(db)], capture_output=True, text=True, env=ENV, timeout=120)  # fmt: skip
    assert done.returncode == 2 and done.stderr.count("\n") == 1 and "operator secret" in done.stderr, done.stderr
    assert Store(db).submissions() == []


# -- the board and the submission page -------------------------------------------------------------------------------
class _Tables(html.parser.HTMLParser):
    """Rows of every <table> of a page, as lists of cell texts, with the table's attributes."""

    def __init__(self) -> None:
        super().__init__()
        self.tables: list[tuple[dict[str, str], list[list[str]]]] = []
        self._cell: list[str] | None = None

    def handle_starttag(self, tag: str, attrs: list[tuple[str, str | None]]) -> None:
        if tag == "table":
            self.tables.append(({k: v or "" for k, v in attrs}, []))
        elif tag == "tr" and self.tables:
            self.tables[-1][1].append([])
        elif tag in ("td", "th"):
            self._cell = []

    def handle_endtag(self, tag: str) -> None:
        if tag in ("td", "th") and self._cell is not None and self.tables:
            self.tables[-1][1][-1].append("".join(self._cell).strip())
            self._cell = None

    def handle_data(self, data: str) -> None:
        if self._cell is not None:
            self._cell.append(data)


def test_the_board_ranks_each_protocol_apart_with_scene_intervals_and_explains_every_score(tmp_path: Path) -> None:
    db = tmp_path / "lb.sqlite"
    store = Store(db)
    runs = {("good", "leaderboard-test-v0"): {"a": 1.0, "b": 1.0, "c": 0.5},
            ("fair", "leaderboard-test-v0"): {"a": 1.0, "b": 0.0, "c": 0.0},
            ("solo", "leaderboard-dev-v1"): {"a": 0.6, "b": 0.6}}  # fmt: skip
    for (name, protocol), scene_sr in runs.items():
        _finish(store, _add(store, name, protocol), protocol, scene_sr)
    with TestClient(create_app(db, worker=False)) as client:
        page = client.get("/").text
    parser = _Tables()
    parser.feed(page)
    boards = {attrs["data-protocol"]: rows for attrs, rows in parser.tables if "board" in attrs.get("class", "")}
    assert set(boards) == {"leaderboard-test-v0", "leaderboard-dev-v1"}
    header = boards["leaderboard-test-v0"][0]
    ranked = [(r[0], r[1], r[header.index("SR [95 % CI]")]) for r in boards["leaderboard-test-v0"][1:]]
    # the interval of 3 scenes {1, 1, 0.5}: bootstrap means from 0.5 (all three draws 0.5) to 1 (no 0.5 drawn)
    assert ranked == [("1", "good", "0.833 [0.50, 1.00]"), ("2", "fair", "0.333 [0.00, 1.00]")], ranked
    assert [r[:2] for r in boards["leaderboard-dev-v1"][1:]] == [["1", "solo"]]
    assert boards["leaderboard-dev-v1"][1][header.index("SR [95 % CI]")] == "0.600 [0.60, 0.60]"
    explained = set(SCORE_HELP)
    assert {c.split(" [")[0] for c in header} - {"rank", "name", "authors", "episodes", "sandbox"} == explained
    assert all(f"<dt>{k}</dt>" in page for k in explained) and "Eqs. 16-17" in page


def test_sr_interval_matches_the_exact_bootstrap_distribution() -> None:
    # scenes {0, 0, 1}: the resampled mean is 0 with probability 8/27 (> 2.5 %) and 1 with 1/27 (> 2.5 %)
    assert sr_interval([0.0, 0.0, 1.0], n_boot=20000) == (0.0, 1.0)
    # scenes {0, 1, 1, 1, 1, 1, 1, 1, 1, 1}: P(mean <= 0.6) ~ 0.0128, P(mean <= 0.7) ~ 0.070, so the 2.5th
    # percentile is 0.7; the mean is 1 with probability 0.9^10 = 0.349, so the 97.5th is 1
    assert sr_interval([0.0] + [1.0] * 9, n_boot=20000) == pytest.approx((0.7, 1.0))
    assert sr_interval([0.4, 0.4]) == (0.4, 0.4)
    assert all(v != v for v in sr_interval([]))


def test_the_submission_page_has_a_tier_table_and_a_labelled_plot(tmp_path: Path) -> None:
    db = tmp_path / "lb.sqlite"
    store = Store(db)
    sid = _add(store, "paged")
    _finish(store, sid, "leaderboard-test-v0", {"a": 1.0, "b": 0.0})
    with TestClient(create_app(db, worker=False)) as client:
        page = client.get(f"/submissions/{sid}").text
    parser = _Tables()
    parser.feed(page)
    tables = {attrs.get("id"): rows for attrs, rows in parser.tables}
    assert tables["tiers"] == [["tier", "scenes", "episodes", "SR", "mean SS_global"], ["easy", "2", "2", "0.500",
                                                                                        "0.500"]]  # fmt: skip
    assert ["SR", "0.500 [0.00, 1.00]"] in tables["summary"]
    svg = page[page.index('<svg id="sr-vs-ss"'):page.index("</svg>")]
    ticks = re.findall(r'font-size="12">([0-9.]+)</text>', svg)
    assert ticks == [f"{i / 5:.1f}" for i in range(6) for _ in (0, 1)]  # x and y ticks 0.0 .. 1.0
    assert "SS_global to the reference scene train-001" in svg and "success rate (SR)" in svg
    assert svg.count("<circle") == 2 and "{'" not in page  # no raw Python dict on the page


# -- the template ------------------------------------------------------------------------------------------------------
def test_the_template_submits_as_written_declaring_its_observation_once(tmp_path: Path) -> None:
    target = tmp_path / "my-policy"
    made = subprocess.run([SCENEBENCH, "leaderboard", "init", str(target)], capture_output=True, text=True, env=ENV)
    assert made.returncode == 0, made.stderr
    assert 'observation = "scan"' in (target / "submission.toml").read_text()
    assert "observation" not in (target / "agent.py").read_text().split("class GoalSeeker")[1].split("def act")[0]
    db = tmp_path / "lb.sqlite"
    done = subprocess.run([SCENEBENCH, "leaderboard", "submit", str(target), "--protocol", "leaderboard-smoke-v0",
                           "--db", str(db)], capture_output=True, text=True, env=ENV, timeout=300)  # fmt: skip
    assert done.returncode == 0 and "my-policy (leaderboard-smoke-v0): done (SR" in done.stdout, done.stderr
    with pytest.raises(SubmissionError, match=r"already holds submission\.toml, agent\.py, README\.md"):
        init_submission(target)
