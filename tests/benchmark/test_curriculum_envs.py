"""A curriculum keeps a bounded number of PyBullet worlds open, and the bound never changes a run: the same seed gives
the same curriculum log and weights with a bound of 3 open envs (worlds closed and rebuilt all along) as with the
default, and a curriculum restored from a checkpoint draws the episodes the unbroken one draws. Every episode, each
env's first included, runs in a scene of the curriculum."""

from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import numpy as np
import pytest

import benchmark.agents.curriculum as curriculum_module
import benchmark.agents.td3 as td3_module
from benchmark.agents.bookkeeping import env_seed
from benchmark.agents.cli import main as agents_main
from benchmark.agents.config import TD3Config
from benchmark.agents.curriculum import Curriculum
from benchmark.env import NavEnv
from scenegen.suites import write_suite
from tests.benchmark.test_world import box_room

SCENES = ("room", "room2", "room3")


PEAKS: list[int] = []
"""Envs the counting curriculum held open after each pick."""


class _Counting(curriculum_module.Curriculum):
    """The trainer's curriculum, recording in PEAKS how many envs it holds open after each pick."""

    def next_env(self, episode, success, slot=0):
        env = super().next_env(episode, success, slot)
        PEAKS.append(self.live_envs)
        return env


@pytest.fixture(scope="module")
def three_rooms(tmp_path_factory) -> tuple[Path, Path]:
    root = tmp_path_factory.mktemp("rooms")
    rooms = [dataclasses.replace(box_room(4.0 - 0.5 * k), id=name) for k, name in enumerate(SCENES)]
    suite = write_suite(root / "s", "three", rooms, episodes_per_scene=2)
    curriculum = {"format": "scenebench-curriculum", "version": 1, "reference": "", "order": "random", "params": {},
                  "stages": [{"stage": 0, "scenes": [{"id": r.id, "suite": str(suite)} for r in rooms]}]}  # fmt: skip
    (root / "curriculum.json").write_text(json.dumps(curriculum))
    return suite, root / "curriculum.json"


def _train(three_rooms: tuple[Path, Path], out: Path, steps: int) -> Path:
    suite, curriculum = three_rooms
    rc = agents_main(["train", "td3", "--suite", str(suite), "--scene", "room", "--max-steps", "20",
                      "--learning-starts", "60", "--seed", "5", "--num-envs", "2", "--curriculum", str(curriculum),
                      "--steps", str(steps), "--checkpoint-every", "100", "--out", str(out),
                      "--no-progress"])  # fmt: skip
    assert rc == 0
    return out


def _same_run(a: Path, b: Path) -> None:
    assert (a / "curriculum.csv").read_text() == (b / "curriculum.csv").read_text()
    assert (a / "model.pt").read_bytes() == (b / "model.pt").read_bytes()


def test_closing_and_rebuilding_worlds_to_stay_under_the_bound_changes_no_byte(three_rooms, tmp_path, monkeypatch):
    unbounded = _train(three_rooms, tmp_path / "unbounded", 300)
    monkeypatch.setattr(curriculum_module, "MAX_LIVE_ENVS", 3)  # 3 scenes x 2 slots = 6 envs without the bound
    monkeypatch.setattr(td3_module, "Curriculum", _Counting)
    PEAKS.clear()
    bounded = _train(three_rooms, tmp_path / "bounded", 300)
    assert max(PEAKS) == 3 and len(PEAKS) > 6  # it did close worlds, and never held more
    rows = (bounded / "curriculum.csv").read_text().splitlines()[1:]
    assert len({tuple(r.split(",")[i] for i in (3, 6)) for r in rows}) > 3  # more (scene, slot) envs than the bound
    _same_run(bounded, unbounded)


def _episodes(curriculum: Curriculum, envs: list[NavEnv], first: int, n: int) -> list[tuple]:
    """Runs ``n`` curriculum picks from episode ``first`` on, slots in turn; each env's drawn (start, goal)."""
    drawn = []
    for k in range(first, first + n):
        slot = k % len(envs)
        env = envs[slot] = curriculum.next_env(k + 1, success=False, slot=slot)
        _, info = env.reset()
        drawn.append((env.suite_scene.id, slot, info["pose"], info["goal"]))
    return drawn


# after 1 pick slot 1 has finished no episode (no row names its scene); old: a checkpoint written before the
# sensor generators and the slots' envs were kept (its episode generators alone)
@pytest.mark.parametrize(("stop_at", "old"), [(1, False), (12, False), (12, True)])
def test_a_restored_curriculum_draws_the_episodes_the_unbroken_one_draws(three_rooms, tmp_path, monkeypatch, stop_at,
                                                                         old):  # fmt: skip
    suite, path = three_rooms
    monkeypatch.setattr(curriculum_module, "MAX_LIVE_ENVS", 3)  # 2 slots x 3 scenes: worlds close and reopen
    config = TD3Config(suite=str(suite), scene="room", seed=5, curriculum=str(path))

    def make_env(suite_name: str, scene: str, slot: int) -> NavEnv:
        return NavEnv(suite_name, scene, observation="dense", action="td3", seed=env_seed(5, slot))

    def fresh(out: Path, rng: np.random.Generator) -> tuple[Curriculum, list[NavEnv]]:
        """A curriculum and its slots' first envs, as the trainer makes them."""
        out.mkdir(exist_ok=True)
        curriculum = Curriculum(config, out, make_env, rng)
        return curriculum, curriculum.start([make_env(str(suite), "room", i) for i in range(2)])

    def first(envs: list[NavEnv]) -> list[tuple]:
        return [(env.suite_scene.id, *env.reset()[1]["pose"]) for env in envs]

    unbroken, envs = fresh(tmp_path / "unbroken", np.random.default_rng(1))
    expected = first(envs), _episodes(unbroken, envs, 0, 24)
    unbroken.close()
    assert len({(scene, slot) for scene, slot, _, _ in expected[1]}) == 6  # every (scene, slot) env was made
    picks = np.random.default_rng(1)  # the trainer's generator, which the curriculum draws its scenes from
    stopped, envs = fresh(tmp_path / "stopped", picks)
    assert first(envs) == expected[0] and _episodes(stopped, envs, 0, stop_at) == expected[1][:stop_at]
    state, rng_state = stopped.state(), picks.bit_generator.state
    if old:
        state = {"envs": [[name, scene, slot, kept["episodes"]] for name, scene, slot, kept in state["envs"]]}
    stopped.close()
    # the trainer on --resume: a new curriculum, start(), restore(), then its own generator from the checkpoint
    rng = np.random.default_rng(1)
    restored, envs = fresh(tmp_path / "stopped", rng)
    restored.restore(stop_at, state, envs)
    rng.bit_generator.state = rng_state
    assert _episodes(restored, envs, stop_at, 24 - stop_at) == expected[1][stop_at:]
    restored.close()


def test_an_agent_of_a_curriculum_without_its_config_scene_never_drives_there(three_rooms, tmp_path):
    suite, path = three_rooms
    curriculum = json.loads(path.read_text())
    curriculum["stages"][0]["scenes"] = curriculum["stages"][0]["scenes"][1:]  # room2 and room3, not "room"
    other = tmp_path / "others.json"
    other.write_text(json.dumps(curriculum))
    out = tmp_path / "agent"
    rc = agents_main(["train", "td3", "--suite", str(suite), "--scene", "room", "--max-steps", "20", "--seed", "5",
                      "--learning-starts", "60", "--num-envs", "2", "--curriculum", str(other), "--steps", "120",
                      "--out", str(out), "--no-progress"])  # fmt: skip
    assert rc == 0
    # the visit grid counts the steps taken in the config's own scene: none, not even each env's first episode
    visits = np.load(out / "visits.npy")
    assert int(visits.sum()) == 0 and visits.shape == NavEnv(str(suite), "room").map.grid.shape  # room's own grid
    scenes = {r.split(",")[3] for r in (out / "curriculum.csv").read_text().splitlines()[1:]}
    assert scenes and scenes <= {"room2", "room3"}
