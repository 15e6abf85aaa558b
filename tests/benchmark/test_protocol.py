"""Protocols as data (issue 21): the suite's success radius, time limit and robot reach the episode, ``run``'s options
override them, and ``barn-v0``'s score uses BARN's path length at BARN's speed. Known answers from straight-line
driving in an empty room: the paper's robot covers 0.025 m per 0.1 s step at 0.25 m/s."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from benchmark.env import NavEnv
from benchmark.results import read_journal
from benchmark.runner import RunConfig, run
from scenegen.importers.barn import barn_info, read_barn
from scenegen.importers.builders import BARN_PROTOCOL
from scenegen.protocol import Protocol
from scenegen.scene import Scene
from scenegen.suites import write_suite

REPO = Path(__file__).resolve().parents[2]


def empty_room_suite(folder: Path, protocol: Protocol | None = None) -> Path:
    """A 6 x 6 m scene without obstacles; one episode from (1, 3) facing +x to (4.01, 3): 3.01 m straight ahead."""
    scene = Scene("empty", (), width_m=6.0, height_m=6.0)
    return write_suite(folder, "room", [scene], episodes={"empty": [((1.0, 3.0, 0.0), (4.01, 3.0))]},
                       protocol=protocol)  # fmt: skip


def run_straight(suite: Path, out: Path, **overrides) -> dict:
    cfg = RunConfig(suite=str(suite), policy="straight", out=out, isolate=False, mcap=False, **overrides)
    (row,) = read_journal(run(cfg, progress=False))
    return row


def steps_to_reach(radius: float, distance: float = 3.01, step: float = 0.025) -> int:
    """First step k with distance - k * step < radius."""
    return math.floor((distance - radius) / step) + 1


def test_the_suites_success_radius_decides_when_an_episode_succeeds(tmp_path: Path) -> None:
    default = run_straight(empty_room_suite(tmp_path / "d"), tmp_path / "r0")
    wide = run_straight(empty_room_suite(tmp_path / "w", Protocol(success_radius_m=1.0)), tmp_path / "r1")
    assert default["outcome"] == wide["outcome"] == "success"
    assert default["steps"] == steps_to_reach(0.25) == 111
    assert wide["steps"] == steps_to_reach(1.0) == 81


def test_run_options_override_the_suites_protocol(tmp_path: Path) -> None:
    suite = empty_room_suite(tmp_path / "s", Protocol(success_radius_m=1.0))
    narrow = run_straight(suite, tmp_path / "r0", success_radius_m=0.25)
    assert narrow["steps"] == 111
    short = run_straight(suite, tmp_path / "r1", time_limit_s=5.0)
    assert short["outcome"] == "timeout" and short["steps"] == 50


def test_the_suites_robot_is_the_one_simulated(tmp_path: Path) -> None:
    suite = empty_room_suite(tmp_path / "s", Protocol(robot="jackal"))
    env = NavEnv(str(suite), "empty", observation="scan", action="td3")
    try:
        assert env.world.robot.name == "jackal" and env.action_space.high[0] == pytest.approx(2.0)
        assert NavEnv(str(suite), "empty", robot="paper").world.robot.name == "paper"
    finally:
        env.close()


def test_a_barn_reference_scores_against_the_stored_path_length_and_speed(tmp_path: Path) -> None:
    # barn-v0 stores BARN's path length and 2 m/s per scene (barn.json). Here 3.0 m at 2 m/s: OT = 1.5 s, and the
    # 8.1 s episode lies between 4 OT and 8 OT, so the score is 1.5 / 8.1. The grid reference would give
    # OT = 3.01 m / 0.25 m/s = 12.04 s and the capped 0.25.
    scene = Scene("empty", (), width_m=6.0, height_m=6.0)
    barn = Protocol(success_radius_m=1.0, reference="barn")
    extras = {"empty": {"barn.json": {"path_length_m": 3.0, "v_max": 2.0}}}
    suite = write_suite(tmp_path / "s", "room", [scene], episodes={"empty": [((1.0, 3.0, 0.0), (4.01, 3.0))]},
                        protocol=barn, extras=extras)  # fmt: skip
    row = run_straight(suite, tmp_path / "r")
    assert row["outcome"] == "success" and row["time_s"] == pytest.approx(8.1)
    assert row["barn_score"] == pytest.approx(1.5 / 8.1)
    grid = run_straight(empty_room_suite(tmp_path / "g", Protocol(success_radius_m=1.0)), tmp_path / "rg")
    assert grid["barn_score"] == pytest.approx(0.25)
    assert grid["optimal_length_m"] == pytest.approx(3.01, abs=0.05)


def test_barn_v0_protocol_is_barns() -> None:
    assert BARN_PROTOCOL == Protocol(success_radius_m=1.0, time_limit_s=100.0, robot="jackal", reference="barn")
    (world,) = read_barn(REPO / "data" / "barn" / "barn300.tar.xz", [0])
    assert barn_info(world)["v_max"] == 2.0 and barn_info(world)["path_length_m"] == world.path_length_m
