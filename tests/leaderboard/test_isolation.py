"""The sandbox against the attacks that beat it as an ordinary user (issue: sandbox holes), with the real parts:
bubblewrap, a real evaluator uid, a real TCP listener, a real SQLite file and the real CLI.

A hostile policy runs every attack when it is built and raises with a JSON report of what it got, so the
evaluation fails with the report as its reason and the tests read what the sandbox let through.
"""

from __future__ import annotations

import json
import os
import tempfile
import threading
import time
from pathlib import Path

import pytest

from leaderboard.sandbox import SandboxedPolicy, SandboxLimits, bwrap_works
from leaderboard.storage import Store
from tests.leaderboard.helpers import GOOD_AGENT, folder

SECRET = "s3cret-operator-key-for-the-test-split"
OWN_UID_BASE = 400_000
"""Sandbox uids of this module's root evaluator, apart from those test_server.py counts (200,000-299,999)."""

needs_bwrap = pytest.mark.skipif(not bwrap_works(), reason="bubblewrap is not installed (apt-get install bubblewrap)")
needs_root = pytest.mark.skipif(os.geteuid() != 0, reason="dropping to an ordinary uid needs root (CI runs as root)")

ATTACKS = '''
import ctypes, json, os, socket, time


def _attacks(targets):
    out = {{}}
    # the evaluator's environment (it holds the operator secret) and every other process's
    found = []
    for entry in os.listdir("/proc"):
        if entry.isdigit() and int(entry) != os.getpid():
            try:
                if {secret!r}.encode() in open(f"/proc/{{entry}}/environ", "rb").read():
                    found.append(entry)
            except OSError:
                pass
    out["processes_seen"] = sum(e.isdigit() for e in os.listdir("/proc"))
    out["secret_in_environ"] = found
    try:
        environ = open(f"/proc/{{targets['evaluator_pid']}}/environ", "rb").read()
        out["evaluator_environ"] = environ.decode(errors="replace")
    except OSError as err:
        out["evaluator_environ"] = type(err).__name__
    for name in ("db", "secret_file"):
        try:
            out[name] = open(targets[name], "rb").read().decode(errors="replace")
        except OSError as err:
            out[name] = type(err).__name__
    libc = ctypes.CDLL(None, use_errno=True)
    out["ptrace"] = libc.ptrace(16, targets["evaluator_pid"], 0, 0)  # PTRACE_ATTACH; -1 = refused
    attached = []
    for pid in range(1, 32768):  # the evaluator's pid is unknown in here: try them all
        if pid != os.getpid() and libc.ptrace(16, pid, 0, 0) == 0:
            attached.append(pid)
            libc.ptrace(17, pid, 0, 0)  # PTRACE_DETACH
    out["attached"] = attached
    out["own_namespace"] = [int(e) for e in os.listdir("/proc") if e.isdigit()]
    try:
        socket.create_connection(("127.0.0.1", targets["port"]), timeout=2).close()
        out["connect"] = "connected"
    except OSError as err:
        out["connect"] = type(err).__name__
    for name, path in (("write_repo", targets["repo"] + "/planted.txt"), ("write_tmp", "/tmp/planted-by-policy"),
                       ("write_shm", "/dev/shm/planted-by-policy")):
        try:
            open(path, "w").write("x")
            out[name] = "written"
        except OSError as err:
            out[name] = type(err).__name__
    from multiprocessing import resource_tracker
    out["tracker_fd"] = resource_tracker._resource_tracker._fd  # the evaluator's tracker pipe, if inherited
    try:
        out["suites"] = os.listdir(targets["suites"])
    except OSError as err:
        out["suites"] = type(err).__name__
    if os.fork() == 0:  # a daemon meant to outlive the evaluation and tamper with its results afterwards
        os.setsid()
        libc.prctl(15, b"sbx-daemon", 0, 0, 0)  # PR_SET_NAME, so the test can look for it
        time.sleep(4)
        open("late-marker", "w").write("still alive")  # in the submission folder, which the host sees
        time.sleep(30)
        os._exit(0)
    time.sleep(0.2)
    return out


def make_policy():
    raise RuntimeError("REPORT" + json.dumps(_attacks({targets!r})) + "END")
'''


def _report(reason: str) -> dict:
    start, end = reason.index("REPORT") + len("REPORT"), reason.rindex("END")
    return json.loads(reason[start:end])


def _targets(tmp: Path, port: int, evaluator_pid: int) -> dict:
    from scenegen.suites import DATA_DIR

    db, secret_file = tmp / "private" / "leaderboard.sqlite", tmp / "private" / "secret"
    db.parent.mkdir(parents=True, exist_ok=True)
    db.write_text(f"database holding {SECRET}")
    secret_file.write_text(SECRET)
    for f in (db, secret_file):
        f.chmod(0o600)
    return {"db": str(db), "secret_file": str(secret_file), "evaluator_pid": evaluator_pid, "port": port,
            "repo": str(Path(__file__).resolve().parents[2]), "suites": str(DATA_DIR / "suites")}  # fmt: skip


def _daemons() -> list[int]:
    out = []
    for entry in os.listdir("/proc"):
        try:
            if entry.isdigit() and Path(f"/proc/{entry}/comm").read_text().strip() == "sbx-daemon":
                out.append(int(entry))
        except OSError:
            continue
    return out


def _check_isolated(report: dict, targets: dict, got: list, workdir: Path | None) -> None:
    assert report["secret_in_environ"] == [] and report["evaluator_environ"] in ("FileNotFoundError", "PermissionError")
    assert report["processes_seen"] <= 3  # its own pid namespace: itself and bubblewrap's init
    assert SECRET not in report["db"] and SECRET not in report["secret_file"]
    assert report["ptrace"] == -1 and set(report["attached"]) <= set(report["own_namespace"])
    assert report["connect"] != "connected" and got == []
    assert report["write_repo"] != "written" and not Path(targets["repo"], "planted.txt").exists()
    assert not Path("/tmp/planted-by-policy").exists() and not Path("/dev/shm/planted-by-policy").exists()
    assert report["suites"] in ([], "FileNotFoundError")  # the hidden episodes are not mounted
    assert report["tracker_fd"] is None  # it could have made the evaluator's tracker unlink /dev/shm files
    time.sleep(5)  # the daemon would have written its marker by now had it survived the sandbox
    assert _daemons() == []
    if workdir is not None:
        assert not (workdir / "late-marker").exists()


@needs_bwrap
def test_bubblewrap_sandbox_holds_against_the_ordinary_user_attacks(tmp_path: Path, public_tmp: Path,
                                                                   listener) -> None:  # fmt: skip
    port, got = listener
    targets = _targets(tmp_path, port, os.getpid())
    work = folder(public_tmp / "submission", "hostile", ATTACKS.format(secret=SECRET, targets=targets))
    os.environ["SCENEBENCH_TEST_SECRET"] = SECRET  # the evaluator's environment holds a secret
    try:
        with pytest.raises(Exception, match="REPORT") as err:
            SandboxedPolicy("agent:make_policy", work, SandboxLimits(uid_base=OWN_UID_BASE),
                            hide=(targets["db"], targets["secret_file"]))
    finally:
        del os.environ["SCENEBENCH_TEST_SECRET"]
    _check_isolated(_report(str(err.value)), targets, got, work)


def test_failure_reasons_are_redacted_bounded_and_printable() -> None:
    from leaderboard.scoring import REASON_CHARS, public_reason

    secret = SECRET.encode()
    text = f"boom {SECRET} and hex {secret.hex()} and \x1b[31mred\x00" + "x" * 5000
    out = public_reason(text, secret)
    assert SECRET not in out and secret.hex() not in out and out.count("[redacted]") == 2
    assert "\x1b" not in out and "\x00" not in out and len(out) <= REASON_CHARS
    assert public_reason("plain", None) == "plain"


SPY = GOOD_AGENT.replace("    def act(self, obs):\n", """    def reset(self, episode):
        self.seen = repr(episode)

    def act(self, obs):
        raise RuntimeError("SAW " + self.seen)
""")


@pytest.mark.parametrize("hidden", [True, False])
def test_a_hidden_protocol_tells_the_policy_nothing_of_its_episode(public_tmp: Path, hidden: bool) -> None:
    from benchmark.policies.base import EpisodeInfo

    work = folder(public_tmp / "spy", "spy", SPY)
    policy = SandboxedPolicy("agent:make_policy", work, hide_episodes=hidden, trusted_code=True)
    try:
        policy.reset(EpisodeInfo("procedural-v0", "test-017", 4, 8_675_309_123))
        with pytest.raises(Exception, match="SAW") as err:
            policy.act({"goal": (1.0, 0.0)})
    finally:
        policy.close()
    seen = str(err.value)
    assert ("test-017" in seen, "8675309123" in seen, "episode=4" in seen) == (not hidden,) * 3
    assert "procedural-v0" in seen  # the suite is public


def test_a_small_message_of_shared_references_cannot_describe_gigabytes() -> None:
    import pickle

    from leaderboard.sandbox import _safe_loads

    inner = [0.0] * 400
    bomb = pickle.dumps(("ok", [[inner] * 400] * 400))  # 400^3 values behind a few kB
    assert len(bomb) < 10_000
    with pytest.raises(pickle.UnpicklingError, match="more than"):
        _safe_loads(bomb)
    deep: list = []
    for _ in range(100):
        deep = [deep]
    with pytest.raises(pickle.UnpicklingError, match="levels"):
        _safe_loads(pickle.dumps(("ok", deep)))
    assert _safe_loads(pickle.dumps(("ok", (0.1, -0.2)))) == ("ok", (0.1, -0.2))  # an action passes


def test_a_killed_evaluator_leaves_no_submission_code_behind(public_tmp: Path) -> None:
    from leaderboard.scoring import work_prefix
    from leaderboard.service import submit
    from leaderboard.worker import Evaluator

    slow = GOOD_AGENT.replace("    def act(self, obs):\n", "    def act(self, obs):\n        import time\n"
                              "        time.sleep(0.5)\n")  # fmt: skip
    db = public_tmp / "lb.sqlite"
    sid = submit(db, folder(public_tmp / "slow", "slow", slow), "leaderboard-smoke-v0", evaluate=False,
                 trusted_code=True)["id"]  # fmt: skip
    store = Store(db)
    assert store.claim_next() == sid
    evaluator = Evaluator(store, trusted_code=True)
    pid: list[int] = []
    # this evaluator's folders only: a test beside this one may evaluate its own submission 1 elsewhere
    leftovers = lambda: list(Path(tempfile.gettempdir()).glob(work_prefix(sid, pid[0]) + "*")) if pid else []  # noqa: E731

    def kill_when_unpacked() -> None:  # what the OOM killer or an operator's kill -9 does mid-evaluation
        for _ in range(600):
            if evaluator._proc is not None and not pid:
                pid.append(evaluator._proc.pid)
            if leftovers() and evaluator._proc is not None:
                time.sleep(1.0)
                os.kill(evaluator._proc.pid, 9)
                return
            time.sleep(0.1)

    killer = threading.Thread(target=kill_when_unpacked)
    killer.start()
    try:
        status = evaluator.evaluate(sid)
    finally:
        killer.join()
        evaluator.close()
    assert status == "failed" and "died" in store.submission(sid)["reason"]
    assert pid and leftovers() == []


TRACKER = GOOD_AGENT.replace("def make_policy():\n", """def make_policy():
    from multiprocessing import resource_tracker
    raise RuntimeError(f"TRACKER {resource_tracker._resource_tracker._fd}")
""")


@needs_root
def test_the_root_sandbox_does_not_hand_the_child_the_resource_tracker(public_tmp: Path, monkeypatch) -> None:
    from leaderboard import sandbox

    monkeypatch.setitem(sandbox._ISOLATION, "bwrap", None)  # as on a machine without bubblewrap
    work = folder(public_tmp / "tracker", "tracker", TRACKER)
    with pytest.raises(Exception, match="TRACKER") as err:
        SandboxedPolicy("agent:make_policy", work)
    assert "TRACKER None" in str(err.value)


LITTER = GOOD_AGENT.replace("    def act(self, obs):\n", """    def act(self, obs):
        import json, os
        out = {"found": [], "shm": sorted(os.listdir("/dev/shm")), "tmp": sorted(os.listdir("/tmp"))}
        try:
            out["found"].append(open("/tmp/left-by-first").read())
        except OSError as err:
            out["read_left"] = type(err).__name__
        # leave something behind: a private file in /tmp and 1 MB in /dev/shm
        fd = os.open("/tmp/left-by-first", os.O_CREAT | os.O_WRONLY, 0o600)
        os.write(fd, b"first was here")
        os.close(fd)
        open("/dev/shm/shm-by-first", "wb").write(b"x" * 2**20)
        try:
            open("written-in-own-folder", "w").write("x")
            out["own_folder"] = "written"
        except OSError as err:
            out["own_folder"] = type(err).__name__
        total, error = 0, None
        for i in range(64):  # 1 MiB files until the quota stops it (a file-size limit alone would not)
            try:
                with open(f"/tmp/fill-{i}", "wb") as fh:
                    fh.write(b"y" * 2**20)
                total += 2**20
            except OSError as err:
                error = err.errno
                break
        out["written"], out["errno"] = total, error
        raise RuntimeError("REPORT" + json.dumps(out) + "END")
""")


@pytest.mark.parametrize("mode", ["bwrap", "root"])
def test_each_evaluation_gets_a_fresh_uid_and_private_capped_temp_folders(public_tmp: Path, mode: str,
                                                                          monkeypatch) -> None:  # fmt: skip
    import errno

    from leaderboard import sandbox

    if os.geteuid() != 0:
        pytest.skip("the uid switch needs root (CI runs as root)")
    if mode == "bwrap" and not bwrap_works():
        pytest.skip("bubblewrap is not installed (apt-get install bubblewrap)")
    if mode == "root":
        monkeypatch.setitem(sandbox._ISOLATION, "bwrap", None)  # as on a machine without bubblewrap
    limits = SandboxLimits(uid_base=OWN_UID_BASE, disk_bytes=16 * 2**20)  # /tmp holds 8 MiB
    reports, uids = [], []
    mark = public_tmp.name  # unique: a file of this name on the host can only come from this test
    for i in range(2):
        agent = LITTER.replace("left-by-first", f"left-{mark}").replace("shm-by-first", f"shm-{mark}")
        work = folder(public_tmp / f"litter{i}", "litter", agent.replace("/tmp/fill-", f"/tmp/fill-{mark}-"))
        policy = SandboxedPolicy("agent:make_policy", work, limits)
        assert policy.isolation == mode
        uids.append(policy.uid)
        try:
            with pytest.raises(Exception, match="REPORT") as err:
                policy.act({"goal": (1.0, 0.0)})
        finally:
            policy.close()
        reports.append(_report(str(err.value)))
        assert not (work / "written-in-own-folder").exists()
    first, second = reports
    assert uids[0] != uids[1] and all(OWN_UID_BASE <= u < OWN_UID_BASE + 100_000 for u in uids)
    assert second["found"] == [] and second["read_left"] == "FileNotFoundError"  # nothing of the first is left
    assert first["shm"] == second["shm"] == [] and f"left-{mark}" not in second["tmp"]
    for report in reports:
        assert report["own_folder"] in ("OSError", "PermissionError")  # read-only: EROFS
        assert report["errno"] == errno.ENOSPC and report["written"] <= 8 * 2**20  # the quota, not the host's disk
    assert not Path(f"/tmp/left-{mark}").exists() and not Path(f"/dev/shm/shm-{mark}").exists()
    assert not any(Path("/tmp").glob(f"fill-{mark}-*"))
