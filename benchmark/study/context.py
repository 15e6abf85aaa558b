"""What every experiment of the study shares: its sizes, its output folder and the cached runs of the zoo's agents.

Runs are ordinary run folders (``scenebench run``) under ``OUT/runs/<experiment>/<agent>``, started with
``resume=True``: a run that was stopped finishes where it stopped, a finished one costs one manifest check, and a
second ``scenebench study`` reuses everything (similarity is cached by content hash in each run folder, see
:mod:`benchmark.analysis`). Every number of the study depends only on the zoo, the suites and these settings.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import pandas as pd

from benchmark.analysis import complexity_for_run, read_run, similarity_for_run
from benchmark.runner import RunConfig, run
from benchmark.study.zoo import ZooAgent
from scenegen.suites import load_suite

__all__ = ["SMALL_RUN_EPISODES", "Study", "StudySettings"]

SMALL_RUN_EPISODES = 24
"""Runs of at most this many episodes use one worker in this process (measured: 4 episodes of scene a take 1.7 s
in-process, 7.5 s with 2 worker processes)."""


@dataclass(frozen=True)
class StudySettings:
    """Sizes of the study (``full()`` for the committed findings, ``quick()`` for a look in minutes).

    Attributes:
        ss_episodes: Logged episodes per paper12-v0 scene whose local maps give SS_test (the success rates always
            come from the agents' committed 100 episodes per scene).
        heldout_scenes: Scenes of procedural-v0's ``test`` split (its first K; None: all 50).
        heldout_episodes: Episodes per held-out scene (of the suite's fixed 20).
        sensor_episodes: Episodes of scene ``a`` per LiDAR setting (Table II).
        barn_worlds: BARN worlds of ``barn-v0`` (K evenly spaced over its 300; None: all), one episode each.
        agents_per_group: Agents of each algorithm/observation group the study takes, the first K by name (None:
            the whole zoo); keeps ``quick`` in minutes however large the zoo grows.
        n_boot: Bootstrap resamples of every interval.
        seed: Seed of every bootstrap.
        workers: Runner and matcher processes.
        label: ``full`` or ``quick`` (written into every output).
    """

    ss_episodes: int = 100
    heldout_scenes: int | None = None
    heldout_episodes: int = 20
    sensor_episodes: int = 100
    barn_worlds: int | None = None
    agents_per_group: int | None = None
    n_boot: int = 2000
    seed: int = 0
    workers: int = 2
    label: str = "full"

    @classmethod
    def full(cls, workers: int = 2) -> StudySettings:
        """The committed study: every episode the protocol has."""
        return cls(workers=workers)

    @classmethod
    def quick(cls, workers: int = 2) -> StudySettings:
        """The same pipeline on a slice: 2 agents per group, fewer episodes and scenes (minutes on 2 cores; the README
        quotes the measured time)."""
        return cls(ss_episodes=4, heldout_scenes=12, heldout_episodes=2, sensor_episodes=10, barn_worlds=10,
                   agents_per_group=2, n_boot=500, workers=workers, label="quick")  # fmt: skip

    def describe(self) -> str:
        """One line of the sizes, for every paragraph and the findings' header."""
        held = "all 50" if self.heldout_scenes is None else f"the first {self.heldout_scenes}"
        barn = "all 300" if self.barn_worlds is None else f"{self.barn_worlds} evenly spaced"
        agents = "" if self.agents_per_group is None else f"the first {self.agents_per_group} agents of each group, "
        return (f"{self.label} settings: {agents}SS_local from {self.ss_episodes} logged episodes per paper12-v0 "
                f"scene (SR from each agent's 100), {held} procedural-v0 test scenes x {self.heldout_episodes} "
                f"episodes, {self.sensor_episodes} episodes per LiDAR setting, {barn} BARN worlds x 1 episode, "
                f"{self.n_boot} scene-bootstrap resamples")


@dataclass
class Study:
    """One study: settings, the zoo and the output folder; experiments call its cached steps.

    Attributes:
        settings: Sizes.
        zoo: The agents.
        out: Output folder (``runs/``, ``tables/``, ``figures/``).
        progress: Show progress bars.
        curricula: Folder of the curricula experiment's arm files and agents (None: ``data/curricula``).
    """

    settings: StudySettings
    zoo: list[ZooAgent]
    out: Path
    progress: bool = True
    curricula: Path | None = None
    """Folder of the curricula experiment's arms (None: the shipped ``data/curricula``)."""
    _memo: dict[Any, Any] = field(default_factory=dict, repr=False)

    def memo(self, key: Any, compute: Callable[[], Any]) -> Any:
        """``compute()`` once per study for ``key`` (experiments share their data: norms reuses sslocal's runs)."""
        if key not in self._memo:
            self._memo[key] = compute()
        return self._memo[key]

    def path(self, *parts: str) -> Path:
        """``OUT/parts...``, its parent folder created."""
        p = self.out.joinpath(*parts)
        p.parent.mkdir(parents=True, exist_ok=True)
        return p

    def run(self, agent: ZooAgent, experiment: str, suite: str, scenes: tuple[str, ...] | None, episodes: int,
            mcap: bool = True, tag: str = "", policy_kwargs: dict[str, Any] | None = None,
            suite_root: str | None = None, robot: str | None = None) -> Path:  # fmt: skip
        """The run folder of ``agent`` on (``suite``, ``scenes``, first ``episodes``), run or resumed as needed
        (``suite_root``: where a named suite is built, default the shipped one; ``robot``: a robot preset instead of
        the suite protocol's)."""
        out = self.out / "runs" / experiment / (agent.name + (f"-{tag}" if tag else ""))
        # A worker process costs ~6 s to start (torch, PyBullet): a short run is faster in this process. The zoo's
        # agents are the project's own networks, so they run in the worker (isolate=False) without a sandbox.
        total = episodes * len(scenes if scenes is not None else load_suite(suite, suite_root).scenes)
        workers = 1 if total <= SMALL_RUN_EPISODES else self.settings.workers
        cfg = RunConfig(suite=suite, policy=agent.policy, out=out, scenes=scenes, episodes=episodes, workers=workers,
                        mcap=mcap, resume=(out / "manifest.json").exists(), isolate=False,
                        policy_kwargs=dict(policy_kwargs or {}), suite_root=suite_root, robot=robot)  # fmt: skip
        return run(cfg, progress=self.progress)

    def similarity(self, agent: ZooAgent, run_dir: Path) -> pd.DataFrame:
        """Per-scene SS_local (both degenerate rules), SS_global, l1, l2 and constant share of ``agent``'s run,
        against its training scene, weighted by its visits (Eq. 13); cached in the run folder."""
        def compute() -> pd.DataFrame:
            table = similarity_for_run(run_dir, f"{agent.train_suite}/{agent.train_scene}", agent_dir=agent.path,
                                       workers=self.settings.workers, progress=self.progress)  # fmt: skip
            return table.assign(policy=agent.name, agent=agent.name, group=agent.group)

        return self.memo(("similarity", run_dir), compute)

    def complexity(self, run_dir: Path) -> pd.DataFrame:
        """Complexity measures per scene of a run (:func:`benchmark.analysis.complexity_for_run`)."""
        return self.memo(("complexity", run_dir), lambda: complexity_for_run(run_dir))

    def episodes(self, agent: ZooAgent, run_dir: Path) -> pd.DataFrame:
        """The run's episode rows, ``policy`` set to the agent's name."""
        return read_run(run_dir).assign(policy=agent.name)

    def write_table(self, frame: pd.DataFrame, name: str) -> Path:
        """``OUT/tables/NAME.csv`` (floats at full precision: the findings are checked against these files)."""
        path = self.path("tables", f"{name}.csv")
        frame.to_csv(path, index=False)
        return path

    def figure(self, name: str) -> Path:
        """Path of ``OUT/figures/NAME.png``."""
        return self.path("figures", f"{name}.png")
