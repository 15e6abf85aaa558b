"""Suites with your own episodes (issue 21): fixed start/goal poses validated on the map, stored protocols, and
``load_suite`` refusing files that no longer match the hashes ``suite.json`` records."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest

from scenegen.episodes import Episode
from scenegen.errors import SuiteError
from scenegen.protocol import DEFAULT_PROTOCOL, Protocol
from scenegen.scene import Obstacle, Scene
from scenegen.suites import load_suite, write_suite


def walled_scene() -> Scene:
    """6 x 6 m with a closed 1 x 1 m room (walls 0.1 m thick) around (4.5, 4.5) and a box at (2, 2)."""
    room = [
        Obstacle.box((4.5, 4.0), (1.0, 0.1), kind="wall"),
        Obstacle.box((4.5, 5.0), (1.0, 0.1), kind="wall"),
        Obstacle.box((4.0, 4.5), (0.1, 1.0), kind="wall"),
        Obstacle.box((5.0, 4.5), (0.1, 1.0), kind="wall"),
    ]
    return Scene("room", (*room, Obstacle.box((2.0, 2.0), (0.6, 0.6))), width_m=6.0, height_m=6.0)


def test_fixed_episodes_are_stored_as_given_and_load_back(tmp_path: Path) -> None:
    episodes = [((1.0, 1.0, 0.5), (3.0, 1.0)), Episode(7, (1.0, 5.0, -1.0), (1.0, 3.0))]
    write_suite(tmp_path / "s", "mine", [walled_scene()], episodes={"room": episodes})
    got = load_suite(tmp_path / "s").scene("room").episodes()
    assert got == [Episode(0, (1.0, 1.0, 0.5), (3.0, 1.0)), Episode(1, (1.0, 5.0, -1.0), (1.0, 3.0))]
    header = json.loads((tmp_path / "s" / "scenes" / "room" / "episodes.json").read_text())
    assert header["params"]["fixed"] is True


@pytest.mark.parametrize(
    ("episode", "named"),
    [
        (((2.0, 2.0, 0.0), (3.0, 1.0)), "start (2.000, 2.000) has clearance 0.000 m"),  # inside the box
        (((2.0, 2.5, 0.0), (3.0, 1.0)), "< 0.200 m"),  # 0.2 m from the box edge: not the 0.15 + 0.05 m needed
        (((1.0, 1.0, 0.0), (4.5, 4.5)), "cannot be reached"),  # the goal is inside the closed room
        (((1.0, 1.0, 0.0), (6.5, 1.0)), "outside the 6 x 6 m scene"),
        (((1.0, 1.0, float("nan")), (3.0, 1.0)), "must be finite"),
    ],
)
def test_a_bad_fixed_episode_is_an_error_that_names_it(tmp_path: Path, episode, named: str) -> None:
    with pytest.raises(SuiteError) as err:
        write_suite(tmp_path / "s", "mine", [walled_scene()], episodes={"room": [((1.0, 1.0, 0.0), (3.0, 1.0)),
                                                                                 episode]})  # fmt: skip
    assert "scene room episode 1" in str(err.value) and named in str(err.value), str(err.value)


def test_every_scene_needs_its_episodes(tmp_path: Path) -> None:
    with pytest.raises(SuiteError, match="room"):
        write_suite(tmp_path / "s", "mine", [walled_scene()], episodes={})


def test_a_stored_protocol_and_splits_come_back(tmp_path: Path) -> None:
    protocol = Protocol(success_radius_m=1.0, time_limit_s=100.0, robot="jackal", reference="grid")
    write_suite(tmp_path / "s", "mine", [walled_scene()], episodes_per_scene=3, protocol=protocol,
                splits={"room": "test"})  # fmt: skip
    suite = load_suite(tmp_path / "s")
    assert suite.protocol == protocol and [s.id for s in suite.split("test")] == ["room"]
    write_suite(tmp_path / "d", "plain", [walled_scene()], episodes_per_scene=3)
    plain = load_suite(tmp_path / "d")
    assert plain.protocol == DEFAULT_PROTOCOL and "protocol" not in plain.info  # DESIGN.md's suites keep their bytes


def test_protocol_values_are_checked() -> None:
    with pytest.raises(SuiteError, match="success_radius_m"):
        Protocol(success_radius_m=0.0)
    with pytest.raises(SuiteError, match="did you mean 'time_limit_s'"):
        Protocol.from_mapping({"time_limit": 5})
    assert Protocol().override(time_limit_s=5.0, robot=None) == Protocol(time_limit_s=5.0)


@pytest.mark.parametrize("edit", ["episodes", "scene"])
def test_load_suite_refuses_files_that_do_not_match_the_recorded_hashes(tmp_path: Path, edit: str) -> None:
    folder = write_suite(tmp_path / "s", "mine", [walled_scene()], episodes_per_scene=3)
    scene_dir = folder / "scenes" / "room"
    if edit == "episodes":  # what a user did by hand: overwrite episodes.json
        data = json.loads((scene_dir / "episodes.json").read_text())
        data["episodes"][0]["goal"] = [3.0, 1.0]
        (scene_dir / "episodes.json").write_text(json.dumps(data))
    else:  # a scene edited with a fresh, self-consistent content hash still differs from suite.json's
        data = json.loads((scene_dir / "scene.json").read_text())
        data["content_hash"] = "0" * 16
        (scene_dir / "scene.json").write_text(json.dumps(data))
    with pytest.raises(SuiteError, match=f"{'episodes' if edit == 'episodes' else 'scene'} of scene room"):
        load_suite(folder)


def test_repeats_start_from_seeded_jitters_and_keep_the_goal(tmp_path: Path) -> None:
    given = [((1.0, 1.0, 0.5), (3.0, 1.0)), ((1.0, 5.0, -1.0), (1.0, 3.0))]
    write_suite(tmp_path / "a", "mine", [walled_scene()], episodes={"room": given}, repeats=3)
    write_suite(tmp_path / "b", "mine", [walled_scene()], episodes={"room": given}, repeats=3)
    got = load_suite(tmp_path / "a").scene("room").episodes()
    assert len(got) == 6 and [e.index for e in got] == list(range(6))
    assert [e.repeat_of for e in got] == [None, 0, 0, None, 3, 3]
    for e in got:
        original = got[e.repeat_of] if e.repeat_of is not None else e
        assert e.goal == original.goal
        moved = math.dist(e.start[:2], original.start[:2])
        turned = abs(math.remainder(e.start[2] - original.start[2], 2 * math.pi))
        assert moved <= 0.05 + 1e-12 and turned <= 0.1 + 1e-12
        if e.repeat_of is not None:
            assert e.start != original.start  # not a bit-identical copy
    assert len({e.start for e in got}) == 6
    files = [(tmp_path / d / "scenes" / "room" / "episodes.json").read_bytes() for d in ("a", "b")]
    assert files[0] == files[1]  # same seed, same bytes


def test_repeats_need_fixed_episodes(tmp_path: Path) -> None:
    with pytest.raises(SuiteError, match="repeats"):
        write_suite(tmp_path / "s", "mine", [walled_scene()], repeats=2)
