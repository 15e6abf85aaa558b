"""Training on a curriculum (``curriculum.json`` of :mod:`scenegen.curriculum`): one scene of the current stage per
episode (uniformly, from the trainer's generator); the stage advances when the success rate over the last
``curriculum_window`` episodes reaches ``curriculum_threshold``. Every episode's stage and scene go to
``curriculum.csv`` in the agent folder. The visit grid keeps counting the config's own training scene only.

With several envs in lock-step (DQN and TD3 alike) every env slot ends its episodes in turn: the episodes are
recorded in the order the loop finishes them (env order within a step), the slot gets a scene of the stage in force
at that moment, and each slot has its own env per scene, so two slots never share one simulation.

Each (scene, slot) env draws its episodes from its own generator, seeded from the run's seed, the slot and the
scene's first place in the file (never from OS entropy: the same seed gives the same run; the trainer re-seeds each
slot's first env with the slot's own seed when a fresh run starts). At most
:data:`MAX_LIVE_ENVS` envs stay open (a PyBullet world is ~30 MB, and an ordered curriculum over a 200-scene pool
with 8 slots would otherwise open 1,600 of them, ~48 GB): the least recently used is closed, its generator states
(episode draws and sensor noise) kept, and a later episode in that (scene, slot) rebuilds the env with them. Every
env's draws therefore continue as if it had stayed open, so the bound never changes a run's bytes.
"""

from __future__ import annotations

import csv
from collections import OrderedDict
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from benchmark.env import NavEnv
from benchmark.errors import BenchmarkError
from scenegen.curriculum import CurriculumSchedule, load_curriculum

__all__ = ["MAX_LIVE_ENVS", "Curriculum"]

MAX_LIVE_ENVS = 64
"""Envs a curriculum keeps open at once (~2 GB of PyBullet worlds); must exceed the number of env slots."""

_Key = tuple[str, str, int]


def _states(env: NavEnv) -> dict[str, Any]:
    """The states of ``env``'s generators: its episode draws and its world's sensor noise."""
    return {"episodes": env.np_random.bit_generator.state, "sensor": env.world.rng.bit_generator.state}


def _set_states(env: NavEnv, states: dict[str, Any]) -> None:
    if "episodes" not in states:  # a checkpoint from before sensor states were kept: the episode generator's alone
        states = {"episodes": states}
    env.np_random.bit_generator.state = states["episodes"]
    if "sensor" in states:
        env.world.rng.bit_generator.state = states["sensor"]


class Curriculum:
    """Picks the env of each training episode from a curriculum's current stage."""

    def __init__(self, config: Any, out: Path, make_env: Callable[[str, str, int], NavEnv],
                 rng: np.random.Generator) -> None:  # fmt: skip
        data = load_curriculum(config.curriculum)
        for stage in data["stages"]:
            for scene in stage["scenes"]:
                if not scene.get("suite"):
                    raise BenchmarkError(
                        f"curriculum scene {scene.get('id')!r} has no suite; training needs suite scenes"
                        " (write loose scenes into a suite with scenegen.suites.write_suite)"
                    )
        self.schedule = CurriculumSchedule(data, config.curriculum_window, config.curriculum_threshold)
        self._seed = int(config.seed)
        self._place: dict[tuple[str, str], tuple[int, int]] = {}  # (suite, id) -> its first (stage, position)
        for k, stage in enumerate(data["stages"]):
            for i, scene in enumerate(stage["scenes"]):
                self._place.setdefault((scene["suite"], scene["id"]), (k, i))
        self._make_env = make_env
        self._rng = rng
        self._envs: OrderedDict[_Key, NavEnv] = OrderedDict()  # open envs, least recently used first
        self._closed: dict[_Key, dict[str, Any]] = {}  # generator states of the envs closed to keep the bound
        self._current: dict[int, _Key] = {}  # each slot's env, never closed while the slot runs it
        self._file = open(out / "curriculum.csv", "a", newline="")
        self._writer = csv.writer(self._file)
        if self._file.tell() == 0:
            self._writer.writerow(["episode", "stage", "suite", "scene", "success", "advanced", "slot"])

    def start(self, envs: list[NavEnv]) -> list[NavEnv]:
        """Each slot's env for its first episode, drawn from the first stage like every later one; closes ``envs``
        (the trainer's envs of its own scene, which set the spaces: a curriculum's agent trains only where the
        curriculum says, so an arm of pool scenes never sees the config's scene unless the file lists it)."""
        scenes = self.schedule.scenes
        first = []
        for slot, env in enumerate(envs):
            env.close()
            pick = scenes[int(self._rng.integers(len(scenes)))]
            first.append(self._env((pick["suite"], pick["id"], slot)))
        return first

    def next_env(self, episode: int, success: bool, slot: int = 0) -> NavEnv:
        """Records the episode env slot ``slot`` just finished and returns that slot's env for its next one.

        A row of ``curriculum.csv`` is the finished episode's number, then the stage and scene of the slot's next
        episode (the stage after this outcome), whether this outcome advanced the stage, and the slot.
        """
        advanced = self.schedule.record(success)
        scenes = self.schedule.scenes
        pick = scenes[int(self._rng.integers(len(scenes)))]
        self._writer.writerow([episode, self.schedule.stage, pick["suite"], pick["id"], int(success), int(advanced),
                               slot])  # fmt: skip
        self._file.flush()
        return self._env((pick["suite"], pick["id"], slot))

    def _env(self, key: _Key) -> NavEnv:
        """The open env of ``key`` (made, or rebuilt with its kept generator state, when it is not open), now the
        env of its slot; closes the least recently used other envs beyond :data:`MAX_LIVE_ENVS`."""
        env = self._envs.get(key)
        if env is None:
            env = self._envs[key] = self._make_env(*key)
            if key in self._closed:
                _set_states(env, self._closed.pop(key))
            else:  # a new env: its own stream, whatever else the run has drawn (a path in suite is not hashed)
                stage, position = self._place.get(key[:2], (-1, -1))
                sequence = np.random.SeedSequence(self._seed, spawn_key=(key[2], stage + 1, position + 1))
                env.np_random = np.random.Generator(np.random.PCG64(sequence))
        self._envs.move_to_end(key)
        self._current[key[2]] = key
        running = set(self._current.values())
        for old in [k for k in self._envs if k not in running][: max(0, len(self._envs) - MAX_LIVE_ENVS)]:
            closing = self._envs.pop(old)
            self._closed[old] = _states(closing)
            closing.close()
        return env

    @property
    def live_envs(self) -> int:
        """Envs open right now (at most :data:`MAX_LIVE_ENVS`, or the slots' own when those are more)."""
        return len(self._envs)

    def state(self) -> dict[str, Any]:
        """What a checkpoint keeps of the curriculum: the generator states of every env it made, open or closed (by
        suite, scene and slot, sorted: the file does not depend on which are open), and each slot's env; the stage
        is rebuilt from ``curriculum.csv``."""
        states = {**self._closed, **{key: _states(env) for key, env in self._envs.items()}}
        return {"envs": [[*key, states[key]] for key in sorted(states)],
                "current": [[slot, *self._current[slot][:2]] for slot in sorted(self._current)]}  # fmt: skip

    def restore(self, episodes: int, state: dict[str, Any] | None, envs: list[NavEnv]) -> None:
        """Continues a run from a checkpoint taken after ``episodes`` episodes (call before the trainer's generators
        are restored): rows of later episodes are dropped from ``curriculum.csv``, the kept outcomes replayed into
        the schedule, the generator states of ``state`` kept for the envs they belong to, and each slot of ``envs``
        set back to the env it had (rebuilt with its states; call after :meth:`start`, whose env a slot keeps
        when the checkpoint names none for it)."""
        self._file.close()
        path = Path(self._file.name)
        with path.open(newline="") as f:
            rows = [r for r in csv.DictReader(f) if int(r["episode"]) <= episodes]
        with path.open("w", newline="") as f:
            writer = csv.writer(f)
            writer.writerow(["episode", "stage", "suite", "scene", "success", "advanced", "slot"])
            writer.writerows([[r[k] for k in ("episode", "stage", "suite", "scene", "success", "advanced", "slot")]
                              for r in rows])  # fmt: skip
        self._file = path.open("a", newline="")
        self._writer = csv.writer(self._file)
        for row in rows:
            self.schedule.record(row["success"] == "1")
        picked = dict(self._current)  # what start() gave each slot, for a slot the checkpoint names no env of
        for key in list(self._envs):  # a restore starts from the checkpoint's generator states alone
            self._envs.pop(key).close()
        self._current.clear()
        saved = state or {}
        self._closed = {(suite, scene, int(slot)): rng_state for suite, scene, slot, rng_state in saved.get("envs", [])}
        current = {int(slot): (suite, scene, int(slot)) for slot, suite, scene in saved.get("current", [])}
        if not current:  # a checkpoint from before slots were kept: the last row of a slot names its scene
            current = {int(row["slot"]): (row["suite"], row["scene"], int(row["slot"])) for row in rows}
        for slot in range(len(envs)):
            key = current.get(slot, picked.get(slot))
            if key is not None:
                envs[slot] = self._env(key)

    def close(self) -> None:
        for env in self._envs.values():
            env.close()
        self._file.close()
