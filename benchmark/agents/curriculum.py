"""Training on a curriculum (``curriculum.json`` of :mod:`scenegen.curriculum`): one scene of the current stage per
episode (uniformly, from the trainer's generator); the stage advances when the success rate over the last
``curriculum_window`` episodes reaches ``curriculum_threshold``. Every episode's stage and scene go to
``curriculum.csv`` in the agent folder. The visit grid keeps counting the config's own training scene only.

With several envs in lock-step (DQN and TD3 alike) every env slot ends its episodes in turn: the episodes are
recorded in the order the loop finishes them (env order within a step), the slot gets a scene of the stage in force
at that moment, and each slot keeps its own env per scene, so two slots never share one simulation.
"""

from __future__ import annotations

import csv
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np

from benchmark.env import NavEnv
from benchmark.errors import BenchmarkError
from scenegen.curriculum import CurriculumSchedule, load_curriculum

__all__ = ["Curriculum"]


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
        self._make_env = make_env
        self._rng = rng
        self._envs: dict[tuple[str, str, int], NavEnv] = {}
        self._file = open(out / "curriculum.csv", "a", newline="")
        self._writer = csv.writer(self._file)
        if self._file.tell() == 0:
            self._writer.writerow(["episode", "stage", "suite", "scene", "success", "advanced", "slot"])

    def next_env(self, episode: int, success: bool, slot: int = 0) -> NavEnv:
        """Records the episode env slot ``slot`` just finished and returns that slot's env for its next one.

        A row of ``curriculum.csv`` is the finished episode's number, then the stage and scene of the slot's next
        episode (the stage after this outcome), whether this outcome advanced the stage, and the slot.
        """
        advanced = self.schedule.record(success)
        scenes = self.schedule.scenes
        pick = scenes[int(self._rng.integers(len(scenes)))]
        key = (pick["suite"], pick["id"], slot)
        self._writer.writerow([episode, self.schedule.stage, pick["suite"], pick["id"], int(success), int(advanced),
                               slot])  # fmt: skip
        self._file.flush()
        if key not in self._envs:
            self._envs[key] = self._make_env(*key)
        return self._envs[key]

    def state(self) -> dict[str, Any]:
        """What a checkpoint keeps of the curriculum: the generator state of every env it made (by suite, scene and
        slot); the stage is rebuilt from ``curriculum.csv``."""
        return {"envs": [[*key, env.np_random.bit_generator.state] for key, env in self._envs.items()]}

    def restore(self, episodes: int, state: dict[str, Any] | None, envs: list[NavEnv]) -> None:
        """Continues a run from a checkpoint taken after ``episodes`` episodes (call before the trainer's generators
        are restored): rows of later episodes are dropped from ``curriculum.csv``, the kept outcomes replayed into
        the schedule, the envs of ``state`` rebuilt with their generators, and each slot of ``envs`` set back to the
        env of its last kept row."""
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
        for suite, scene, slot, rng_state in (state or {}).get("envs", []):
            env = self._envs[(suite, scene, int(slot))] = self._make_env(suite, scene, int(slot))
            env.np_random.bit_generator.state = rng_state
        for row in rows:  # the last row of a slot names its current scene
            key = (row["suite"], row["scene"], int(row["slot"]))
            if key not in self._envs:
                self._envs[key] = self._make_env(*key)
            envs[key[2]] = self._envs[key]

    def close(self) -> None:
        for env in self._envs.values():
            env.close()
        self._file.close()
