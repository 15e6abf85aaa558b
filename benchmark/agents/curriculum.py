"""Training on a curriculum (``curriculum.json`` of :mod:`scenegen.curriculum`): one scene of the current stage per
episode (uniformly, from the trainer's generator); the stage advances when the success rate over the last
``curriculum_window`` episodes reaches ``curriculum_threshold``. Every episode's stage and scene go to
``curriculum.csv`` in the agent folder. The visit grid keeps counting the config's own training scene only.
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

    def __init__(self, config: Any, out: Path, make_env: Callable[[str, str], NavEnv], rng: np.random.Generator):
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
        self._envs: dict[tuple[str, str], NavEnv] = {}
        self._file = open(out / "curriculum.csv", "a", newline="")
        self._writer = csv.writer(self._file)
        if self._file.tell() == 0:
            self._writer.writerow(["episode", "stage", "suite", "scene", "success", "advanced"])

    def next_env(self, episode: int, success: bool, current: NavEnv) -> NavEnv:
        """Records the finished episode and returns the env for the next one."""
        advanced = self.schedule.record(success)
        scenes = self.schedule.scenes
        pick = scenes[int(self._rng.integers(len(scenes)))]
        key = (pick["suite"], pick["id"])
        self._writer.writerow([episode, self.schedule.stage, pick["suite"], pick["id"], int(success), int(advanced)])
        self._file.flush()
        if key not in self._envs:
            self._envs[key] = self._make_env(*key)
        return self._envs[key]

    def close(self) -> None:
        for env in self._envs.values():
            env.close()
        self._file.close()
