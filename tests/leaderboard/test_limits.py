"""Limits a hostile but well-formed submission meets (issue: sandbox holes, findings 6 and 8): what it may declare
as its observation, the evaluator's own memory, the evaluation's deadline, and evaluators side by side."""

from __future__ import annotations

import dataclasses
import shutil
import tempfile
import time
from pathlib import Path

import pytest
from fastapi.testclient import TestClient

from benchmark.lidar import LidarConfig
from benchmark.policies.base import ObservationSpec
from benchmark.policies.process import PolicyFailure
from leaderboard import protocol as protocol_module
from leaderboard.sandbox import MAX_OBSERVATION_VALUES, SandboxedPolicy, SandboxLimits, _clean_spec
from leaderboard.scoring import evaluate_submission
from leaderboard.service import submit
from leaderboard.storage import Store
from leaderboard.web import create_app
from leaderboard.worker import Evaluator
from metrics.registry import RegistryEntry
from tests.leaderboard.helpers import GOOD_AGENT, folder


def test_an_observation_too_large_for_the_sandbox_is_refused() -> None:
    assert _clean_spec(ObservationSpec("local_map")).name == "local_map"  # the paper's 3 x 60 x 60 passes
    with pytest.raises(PolicyFailure, match="numbers per step") as err:
        _clean_spec(ObservationSpec("local_map", {"width": 400, "height": 400}))  # 480,000 numbers
    assert str(MAX_OBSERVATION_VALUES) in str(err.value)
    started = time.perf_counter()
    with pytest.raises(PolicyFailure, match="product"):
        _clean_spec(ObservationSpec("local_map", {"width": 2000, "height": 2000}))  # refused before it is built
    with pytest.raises(PolicyFailure, match="product"):
        _clean_spec(ObservationSpec("local_map", {"width": 10**9, "height": 10**9}))
    assert time.perf_counter() - started < 1.0  # nothing of that size was allocated


def test_settings_bombs_and_bad_types_give_short_errors() -> None:
    bomb: list = ["x" * 1000] * 1000
    cases = {
        "nested settings": ObservationSpec("local_map", {"kernel": [bomb] * 50}),
        "many settings": ObservationSpec("local_map", {f"k{i}": i for i in range(10_000)}),
        "long key": ObservationSpec("local_map", {"k" * 100_000: 1}),
        "long name": ObservationSpec("n" * 100_000),
        "unknown name": ObservationSpec("nope" * 10),
        "string resolution": ObservationSpec("local_map", {"resolution": "x" * 150}),
    }
    lidar = LidarConfig()
    object.__setattr__(lidar, "range_max", bomb)  # a child can pickle any value into the frozen fields
    cases["lidar bomb"] = ObservationSpec("scan", {}, lidar)
    for name, spec in cases.items():
        with pytest.raises(PolicyFailure) as err:
            _clean_spec(spec)
        assert len(str(err.value)) < 600, (name, len(str(err.value)))


LARGE = GOOD_AGENT.replace('ObservationSpec("scan")', 'ObservationSpec("local_map", {"width": 400, "height": 400})')


def test_a_policy_declaring_a_huge_local_map_fails_to_load(public_tmp: Path) -> None:
    work = folder(public_tmp / "large", "large", LARGE)
    with pytest.raises(PolicyFailure, match="numbers per step"):
        SandboxedPolicy("agent:make_policy", work, trusted_code=True)


def test_the_evaluator_runs_under_its_memory_limit() -> None:
    limits = SandboxLimits(evaluator_memory_bytes=6 * 2**30)
    store = Store(Path(tempfile.mkdtemp(prefix="scenebench-test-")) / "lb.sqlite")
    evaluator = Evaluator(store, limits=limits, trusted_code=True)
    evaluator._start()
    try:
        line = ""
        for _ in range(300):  # the limit is set first thing in the evaluator
            line = next(x for x in Path(f"/proc/{evaluator._proc.pid}/limits").read_text().splitlines()
                        if x.startswith("Max address space"))  # fmt: skip
            if str(6 * 2**30) in line:
                break
            time.sleep(0.1)
        assert line.split()[3:5] == [str(6 * 2**30)] * 2, line
    finally:
        evaluator.close()
        shutil.rmtree(store.path.parent, ignore_errors=True)


SLOW = GOOD_AGENT.replace("    def act(self, obs):\n", "    def act(self, obs):\n        import time\n"
                          "        time.sleep(0.5)\n")  # fmt: skip


def test_the_protocols_deadline_stops_a_slow_policy_mid_episode(public_tmp: Path, monkeypatch) -> None:
    # 0.5 s per step is within the 1 s step limit; the one 5 s episode takes 50 steps, 25 s: past the 12 s deadline
    smoke = protocol_module.get_protocol("leaderboard-smoke-v0")
    entry = RegistryEntry("leaderboard-smoke-v0", dataclasses.replace(smoke, max_wall_s=12.0))
    monkeypatch.setitem(protocol_module.PROTOCOLS._entries, "leaderboard-smoke-v0", entry)
    db = public_tmp / "lb.sqlite"
    sid = submit(db, folder(public_tmp / "slow", "slow", SLOW), "leaderboard-smoke-v0", evaluate=False,
                 trusted_code=True)["id"]  # fmt: skip
    started = time.monotonic()
    result = evaluate_submission(Store(db), sid, trusted_code=True)
    elapsed = time.monotonic() - started
    assert "deadline" in result["failed"], result
    assert elapsed < 12.0 + 5.0, elapsed  # stopped at the deadline, not at the end of the episode
    assert Store(db).submission(sid)["status"] == "failed"


QUICK = GOOD_AGENT.replace("    def act(self, obs):\n", "    def act(self, obs):\n        import time\n"
                           "        time.sleep(0.04)\n")  # fmt: skip


def test_two_evaluators_evaluate_two_submissions_side_by_side_once_each(public_tmp: Path) -> None:
    db = public_tmp / "lb.sqlite"
    ids = [submit(db, folder(public_tmp / f"q{i}", f"q{i}", QUICK), "leaderboard-smoke-v0", evaluate=False,
                  trusted_code=True)["id"] for i in range(2)]  # fmt: skip
    store = Store(db)
    with TestClient(create_app(db, default_protocol="leaderboard-smoke-v0", trusted_code=True, evaluators=2,
                               poll_s=0.2)):  # fmt: skip
        deadline = time.time() + 300
        while time.time() < deadline and any(store.submission(i)["status"] in ("queued", "running") for i in ids):
            time.sleep(0.5)
    records = [store.submission(i) for i in ids]
    assert [r["status"] for r in records] == ["done", "done"], [r.get("reason") for r in records]
    (a, b) = sorted(records, key=lambda r: r["started_at"])
    assert b["started_at"] < a["finished_at"]  # the second started before the first ended: side by side


def test_evaluators_must_be_a_positive_integer(tmp_path: Path) -> None:
    from leaderboard.errors import LeaderboardError

    with pytest.raises(LeaderboardError, match="--evaluators 0"):
        create_app(tmp_path / "lb.sqlite", evaluators=0, worker=False)
