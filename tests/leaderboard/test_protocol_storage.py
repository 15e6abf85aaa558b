"""Protocol episodes from the operator secret; the SQLite store under concurrent writers; exports."""

from __future__ import annotations

import csv
import io
import json
import sqlite3
import threading
import time

import pytest

from leaderboard.errors import ProtocolError
from leaderboard.protocol import get_protocol, load_secret, secret_fingerprint
from leaderboard.storage import SCHEMA_VERSION, Store, hash_token
from leaderboard.submission import parse_manifest
from scenegen.suites import load_suite

from .helpers import manifest


def test_test_split_episodes_come_from_the_secret():
    protocol = get_protocol("leaderboard-v1")
    suite = protocol.load_suite()
    a = protocol.episodes(suite, b"secret-a")
    assert a == protocol.episodes(suite, b"secret-a")
    assert a != protocol.episodes(suite, b"secret-b")
    assert len(a) == 24 * 5 and {s for s, _, _ in a} == set(protocol.scenes)
    with pytest.raises(ProtocolError, match="SCENEBENCH_LEADERBOARD_SECRET"):
        protocol.episodes(suite, None)


def test_dev_protocol_is_public_and_tiered():
    protocol = get_protocol("leaderboard-dev-v1")
    suite = load_suite(protocol.suite)
    assert protocol.episodes(suite, None)[:2] == protocol.episodes(suite, b"anything")[:2]
    tiers = [protocol.tier(suite, s) for s in protocol.scenes]
    assert tiers.count("easy") == tiers.count("medium") == tiers.count("hard") == 8


def test_secret_file_wins_and_fingerprint_hides_it(tmp_path, monkeypatch):
    (tmp_path / "s").write_text("from-file\n")
    monkeypatch.setenv("SCENEBENCH_LEADERBOARD_SECRET", "from-env")
    assert load_secret(tmp_path / "s") == b"from-file"
    assert load_secret() == b"from-env"
    assert "from-env" not in secret_fingerprint(b"from-env") and len(secret_fingerprint(b"x")) == 12


def test_schema_is_strict_wal_and_versioned(tmp_path):
    store = Store(tmp_path / "lb.sqlite")
    conn = sqlite3.connect(store.path)
    assert conn.execute("PRAGMA user_version").fetchone()[0] == SCHEMA_VERSION
    assert conn.execute("PRAGMA journal_mode").fetchone()[0] == "wal"
    assert all("STRICT" in sql for (sql,) in conn.execute("SELECT sql FROM sqlite_master WHERE type = 'table'"))
    conn.execute("PRAGMA user_version = 99")
    conn.commit()
    with pytest.raises(Exception, match="newer than this scenebench"):
        Store(store.path)
    assert oct(store.path.stat().st_mode & 0o777) == "0o600"


def test_concurrent_writers_lose_nothing_and_tokens_are_hashed(tmp_path):
    store = Store(tmp_path / "lb.sqlite")
    token = store.add_token("alice")
    m = parse_manifest(manifest("many"))
    ids: list[int] = []

    def add() -> None:
        for _ in range(10):
            ids.append(store.add_submission(m, b"data", "leaderboard-test-v0", store.submitter_for_token(token)))

    threads = [threading.Thread(target=add) for _ in range(8)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert len(set(ids)) == 80 and len(store.submissions()) == 80
    raw = b"".join(p.read_bytes() for p in tmp_path.glob("lb.sqlite*"))
    assert token.encode() not in raw and hash_token(token).encode() in raw
    claimed = {store.claim_next() for _ in range(80)}
    assert len(claimed) == 80 and store.claim_next() is None


def test_claiming_one_submission_sets_running_and_started_at_once(tmp_path):
    store = Store(tmp_path / "lb.sqlite")
    sid = store.add_submission(parse_manifest(manifest("one")), b"data", "leaderboard-test-v0")
    assert store.submission(sid)["started_at"] is None
    before = time.time()
    results: list[bool] = []
    threads = [threading.Thread(target=lambda: results.append(store.claim(sid))) for _ in range(6)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert sorted(results) == [False] * 5 + [True]  # one caller wins
    record = store.submission(sid)
    assert record["status"] == "running" and before <= record["started_at"] <= time.time()
    assert store.claim_next() is None and not store.claim(sid)


def test_exports_are_valid_csv_and_json(tmp_path):
    store = Store(tmp_path / "lb.sqlite")
    sid = store.add_submission(parse_manifest(manifest("exp")), b"data", "leaderboard-test-v0")
    store.fail(sid, "because")
    doc = json.loads(store.export_json())
    assert doc["submissions"][0]["reason"] == "because" and doc["schema_version"] == SCHEMA_VERSION
    assert next(csv.reader(io.StringIO(store.export_csv())))[:3] == ["rank", "protocol", "id"]
