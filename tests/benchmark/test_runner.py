"""The runner end to end: outcomes, misbehaving policies, kill and resume, parallel and Ray backends agree."""

from __future__ import annotations

import errno
import json
import math
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from benchmark.results import COLUMNS, JOURNAL, append_row, read_journal
from benchmark.runner import RunConfig, RunError, run
from scenebench_cli import main
from scenegen.scene import Obstacle, Scene
from scenegen.suites import write_suite
from tests.benchmark.test_world import box_room

POLICY = str(Path(__file__).with_name("policies_for_tests.py"))


@pytest.fixture(scope="module")
def room_suite(tmp_path_factory: pytest.TempPathFactory) -> Path:
    corridor_room = box_room(4.0, extra=(Obstacle.box((2.0, 2.0), (0.2, 2.4), height=0.5),))
    corridor_room = Scene("wall", corridor_room.obstacles, 4.0, 4.0)
    return write_suite(
        tmp_path_factory.mktemp("suite") / "rooms",
        "rooms",
        [box_room(4.0), corridor_room],
        episodes_per_scene=4,
        seed=3,
    )


def run_table(out: Path, **kw) -> pd.DataFrame:
    return pd.read_parquet(run(RunConfig(out=out, **kw), progress=False) / "episodes.parquet")


def test_driving_into_a_wall_gives_collision(room_suite: Path, tmp_path: Path) -> None:
    table = run_table(
        tmp_path / "run",
        suite=str(room_suite),
        policy=POLICY,
        policy_kwargs={"mode": "forward"},
        scenes=("room",),
        time_limit_s=60.0,
        mcap=False,
    )
    assert list(table.columns) == list(COLUMNS)
    assert (table["outcome"] == "collision").all() and len(table) == 4
    assert (table["spl"] == 0).all() and (table["barn_score"] == 0).all()


def test_goal_seeking_policy_succeeds_in_the_empty_room_with_consistent_metrics(room_suite: Path, tmp_path: Path):
    table = run_table(tmp_path / "run", suite=str(room_suite), policy=POLICY, scenes=("room",), time_limit_s=60.0)
    assert (table["outcome"] == "success").all()
    # In an empty room the inflated-grid optimum is the straight line up to the 8-connected detour (<= 8.3 %)
    # minus the 0.25 m goal radius that the robot need not drive.
    episodes = json.loads((room_suite / "scenes" / "room" / "episodes.json").read_text())["episodes"]
    straight = np.array([math.dist(e["start"][:2], e["goal"]) for e in episodes])
    assert np.all(table["optimal_length_m"] >= straight - 0.08) and np.all(table["optimal_length_m"] <= straight * 1.09)
    assert np.all(table["path_length_m"] >= straight - 0.25 - 1e-6)
    assert np.all((table["spl"] > 0.5) & (table["spl"] <= 1.0))
    assert np.all(table["steps"] == np.round(table["time_s"] / 0.1))
    for rel in table["mcap"]:
        assert (tmp_path / "run" / rel).stat().st_size > 0


@pytest.mark.parametrize("mode", ["raise", "hang", "nan", "shape"])
def test_misbehaving_policies_give_error_rows_and_the_run_completes(room_suite: Path, tmp_path: Path, mode: str):
    out = tmp_path / "run"
    table = run_table(
        out,
        suite=str(room_suite),
        policy=POLICY,
        policy_kwargs={"mode": mode},
        scenes=("room",),
        episodes=2,
        step_timeout_s=1.0,
        time_limit_s=30.0,
    )
    assert list(table["outcome"]) == ["error", "error"]
    expected = {"raise": "policy exploded", "hang": "did not answer", "nan": "non-finite", "shape": "shape"}[mode]
    assert all(expected in e for e in table["error"])
    assert json.loads((out / "manifest.json").read_text())["status"] == "finished"
    # The episode's log is finished and records the error.
    from benchmark.log import read_episode

    log = read_episode(out / table["mcap"][0])
    assert log.outcome["outcome"] == "error" and log.steps >= 3


def test_unloadable_policy_gives_error_rows(room_suite: Path, tmp_path: Path) -> None:
    table = run_table(
        tmp_path / "run", suite=str(room_suite), policy=POLICY, policy_kwargs={"bogus": 1}, scenes=("room",), episodes=1
    )
    assert table["outcome"].tolist() == ["error"] and "failed to load" in table["error"][0]


def test_parallel_workers_give_the_same_rows_as_one(room_suite: Path, tmp_path: Path) -> None:
    one = run_table(tmp_path / "one", suite=str(room_suite), policy=POLICY, time_limit_s=30.0, mcap=False)
    two = run_table(tmp_path / "two", suite=str(room_suite), policy=POLICY, time_limit_s=30.0, mcap=False, workers=2)
    pd.testing.assert_frame_equal(one, two)
    assert set(one["scene"]) == {"room", "wall"} and len(one) == 8


def test_lock_step_slots_give_the_same_rows_as_one_episode_at_a_time(room_suite: Path, tmp_path: Path) -> None:
    common = {"suite": str(room_suite), "policy": POLICY, "time_limit_s": 30.0, "mcap": False}
    one = run_table(tmp_path / "one", slots=1, **common)
    # 3 slots over 4 episodes per scene: slots are reused, and episodes of both scenes share a lane.
    lanes = run_table(tmp_path / "lanes", slots=3, **common)
    both = run_table(tmp_path / "both", slots=3, workers=2, **common)
    pd.testing.assert_frame_equal(one, lanes)
    pd.testing.assert_frame_equal(one, both)


@pytest.mark.parametrize("mode", ["hang", "die", "raise", "nan"])
def test_one_bad_episode_in_a_lane_leaves_the_others_untouched(room_suite: Path, tmp_path: Path, mode: str):
    """A hang or death kills the lane's policy process: the other episodes must start over and end exactly as
    in a run where nothing went wrong; a raise or NaN only renews that slot's instance."""
    common = {"suite": str(room_suite), "policy": POLICY, "scenes": ("room",), "time_limit_s": 30.0, "mcap": True}
    good = run_table(tmp_path / "good", slots=1, **common)
    bad = run_table(
        tmp_path / "bad", slots=4, step_timeout_s=1.0, policy_kwargs={"mode": mode, "bad_episode": 1}, **common
    )
    assert bad.loc[1, "outcome"] == "error"
    expected = {"hang": "did not answer", "die": "died", "raise": "policy exploded", "nan": "non-finite"}[mode]
    assert expected in bad.loc[1, "error"]
    others = [0, 2, 3]
    columns = [c for c in bad.columns if c not in ("policy",)]
    pd.testing.assert_frame_equal(good.loc[others, columns], bad.loc[others, columns])
    from benchmark.log import read_episode

    # The restarted episodes' logs hold one whole episode each (as in the clean run), not the aborted start.
    for rel in bad.loc[others, "mcap"]:
        log, reference = read_episode(tmp_path / "bad" / rel), read_episode(tmp_path / "good" / rel)
        assert log.steps == reference.steps and np.array_equal(log.poses, reference.poses)
        assert log.outcome["outcome"] == "success"


def test_ray_backend_gives_the_same_rows_as_local(room_suite: Path, tmp_path: Path) -> None:
    pytest.importorskip("ray", reason="CI installs the ray extra (make test)")
    local = run_table(tmp_path / "local", suite=str(room_suite), policy=POLICY, time_limit_s=30.0, mcap=False)
    on_ray = run_table(
        tmp_path / "ray", suite=str(room_suite), policy=POLICY, time_limit_s=30.0, mcap=False, backend="ray", workers=2
    )
    pd.testing.assert_frame_equal(local, on_ray)


def test_a_killed_run_resumes_to_the_uninterrupted_table(room_suite: Path, tmp_path: Path) -> None:
    args = ["run", "--suite", str(room_suite), "--policy", POLICY, "--time-limit", "30", "--no-mcap"]
    assert main([*args, "--out", str(tmp_path / "whole")]) == 0
    whole = pd.read_parquet(tmp_path / "whole" / "episodes.parquet")
    killed = tmp_path / "killed"
    proc = subprocess.Popen(
        [sys.executable, "-m", "scenebench_cli", *args, "--out", str(killed)],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        start_new_session=True,
    )
    deadline = time.monotonic() + 120
    while len(read_journal(killed)) < 3 and time.monotonic() < deadline and proc.poll() is None:
        time.sleep(0.05)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    partial = len(read_journal(killed))
    assert 3 <= partial < len(whole), "the run must be killed mid-way"
    with pytest.raises(RunError, match="--resume"):
        run(RunConfig(suite=str(room_suite), policy=POLICY, out=killed, time_limit_s=30.0, mcap=False), progress=False)
    assert main([*args, "--out", str(killed), "--resume"]) == 0
    pd.testing.assert_frame_equal(pd.read_parquet(killed / "episodes.parquet"), whole)


def test_resume_refuses_other_settings(room_suite: Path, tmp_path: Path) -> None:
    run(
        RunConfig(suite=str(room_suite), policy=POLICY, out=tmp_path, scenes=("room",), episodes=1, mcap=False),
        progress=False,
    )
    with pytest.raises(RunError, match="seed"):
        run(
            RunConfig(
                suite=str(room_suite), policy=POLICY, out=tmp_path, scenes=("room",), episodes=1, seed=9, resume=True
            ),
            progress=False,
        )


def test_resume_compares_the_protocol_in_force_and_accepts_runs_from_before_protocols(
    room_suite: Path, tmp_path: Path
) -> None:
    def attempt(**kw) -> None:
        kw = {"episodes": 2, **kw}
        run(RunConfig(suite=str(room_suite), policy=POLICY, out=tmp_path, scenes=("room",), mcap=False, **kw),
            progress=False)  # fmt: skip

    attempt(episodes=1)
    attempt(time_limit_s=200.0, robot="paper", resume=True)  # the suite's own values: the same run
    with pytest.raises(RunError, match="success_radius_m"):
        attempt(success_radius_m=1.0, resume=True)
    # A manifest written before protocols were stored: no success radius or robot, the time limit given as 200 s.
    manifest = json.loads((tmp_path / "manifest.json").read_text())
    for key in ("success_radius_m", "robot"):
        del manifest["identity"][key]
    (tmp_path / "manifest.json").write_text(json.dumps(manifest))
    attempt(resume=True)
    assert len(read_journal(tmp_path)) == 2


def test_summary_reports_success_rate_with_wilson_interval(room_suite: Path, tmp_path: Path, capsys) -> None:
    run(RunConfig(suite=str(room_suite), policy=POLICY, out=tmp_path, time_limit_s=30.0, mcap=False), progress=False)
    capsys.readouterr()
    assert main(["summary", str(tmp_path), "--json"]) == 0
    rows = {r["scene"]: r for r in json.loads(capsys.readouterr().out)}
    table = pd.read_parquet(tmp_path / "episodes.parquet")
    for scene, group in table.groupby("scene"):
        sr = (group["outcome"] == "success").mean()
        assert rows[scene]["sr"] == pytest.approx(sr) and rows[scene]["sr_low"] <= sr <= rows[scene]["sr_high"]


def test_bad_run_arguments_are_one_line_errors(room_suite: Path, tmp_path: Path, capsys) -> None:
    for argv in (["--scenes", "nope"], ["--episodes", "99"], ["--workers", "0"]):
        code = main(["run", "--suite", str(room_suite), "--policy", POLICY, "--out", str(tmp_path / "x"), *argv])
        err = capsys.readouterr().err.strip().splitlines()
        assert code == 2 and len(err) == 1 and err[0].startswith("scenebench: error:")


def _row(episode: int) -> dict:
    return {**dict.fromkeys(COLUMNS, 0.0), "suite": "s", "scene": "a", "episode": episode, "outcome": "timeout"}


def test_a_torn_last_journal_line_does_not_swallow_the_next_row(tmp_path: Path) -> None:
    append_row(tmp_path, _row(0))
    with open(tmp_path / JOURNAL, "ab") as fh:
        fh.write(b'{"suite": "s", "scene": "a", "epis')  # the end of a killed run, or of a disk that filled up
    append_row(tmp_path, _row(1))
    assert [r["episode"] for r in read_journal(tmp_path)] == [0, 1]


@pytest.mark.skipif(not os.path.exists("/dev/full"), reason="needs /dev/full, a device whose writes fail with ENOSPC")
def test_a_full_disk_error_names_the_journal(tmp_path: Path) -> None:
    (tmp_path / JOURNAL).symlink_to("/dev/full")
    with pytest.raises(OSError) as info:
        append_row(tmp_path, _row(0))
    assert info.value.errno == errno.ENOSPC and info.value.filename == str(tmp_path / JOURNAL)
