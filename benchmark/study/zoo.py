"""The agent zoo: every trained agent folder under ``data/agents/`` with what the study needs to know of it.

An agent folder (:mod:`benchmark.agents`) holds ``config.json`` (algorithm, observation, seed, training scene),
``model.pt`` and, for a zoo member, ``episodes.csv``: its 100 fixed episodes in each of paper12-v0's 12 scenes
(``scenebench run --policy KIND:DIR``), from which the study takes every success rate on paper12-v0.
"""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import pandas as pd

from benchmark.errors import BenchmarkError

__all__ = ["StudyError", "ZooAgent", "first_per_group", "load_zoo"]

DEFAULT_ZOO = Path("data/agents")


class StudyError(BenchmarkError, ValueError):
    """A study that cannot run as asked (an empty zoo, an unknown experiment, a corrupt agent folder)."""


@dataclass(frozen=True)
class ZooAgent:
    """One trained agent of the zoo.

    Attributes:
        name: Folder name (``dqn-local-map-a``).
        path: The folder.
        kind: ``dqn`` or ``td3``.
        observation: Training observation (``local_map``, ``dense``, ...).
        seed: Training seed.
        train_suite: Suite of the training scene.
        train_scene: Training scene id.
    """

    name: str
    path: Path
    kind: str
    observation: str
    seed: int
    train_suite: str
    train_scene: str

    @property
    def policy(self) -> str:
        """The runner's policy spec, ``KIND:PATH``, as the committed ``episodes.csv`` names it."""
        return f"{self.kind}:{self.path.as_posix()}"

    @property
    def group(self) -> str:
        """``algorithm/observation``, the unit the paper averages agents over (``dqn/local_map``)."""
        return f"{self.kind}/{self.observation}"

    def paper12_episodes(self) -> pd.DataFrame:
        """The committed paper12-v0 episode rows (``episodes.csv``), ``policy`` renamed to the agent's name.

        Raises:
            StudyError: the folder has no ``episodes.csv``, or it is corrupt.
        """
        path = self.path / "episodes.csv"
        if not path.exists():
            raise StudyError(f"{str(self.path)!r} has no episodes.csv; run `scenebench run --suite paper12-v0 "
                             f"--policy {self.policy} --out RUN` and copy RUN/episodes.csv there")  # fmt: skip
        try:
            frame = pd.read_csv(path)
        except (OSError, ValueError) as err:
            raise StudyError(f"{str(path)!r} cannot be read ({err}); regenerate it with `scenebench run`") from None
        missing = {"scene", "episode", "outcome", "time_s"} - set(frame.columns)
        if missing:
            raise StudyError(f"{str(path)!r} lacks columns {sorted(missing)}; regenerate it with `scenebench run`")
        return frame.assign(policy=self.name)


def load_zoo(root: str | Path = DEFAULT_ZOO) -> list[ZooAgent]:
    """Every agent folder under ``root`` that has ``config.json`` and ``model.pt``, sorted by name.

    Raises:
        StudyError: ``root`` is missing or holds no agent, or a ``config.json`` is corrupt.
    """
    base = Path(root)
    if not base.is_dir():
        raise StudyError(f"zoo folder {str(base)!r} does not exist; pass --zoo DIR (the shipped zoo is data/agents)")
    agents = []
    for folder in sorted(p for p in base.iterdir() if p.is_dir()):
        config_path = folder / "config.json"
        if not (config_path.exists() and (folder / "model.pt").exists()):
            continue
        try:
            config = json.loads(config_path.read_text())["config"]
            agents.append(ZooAgent(folder.name, folder, str(config["kind"]), str(config["observation"]),
                                   int(config["seed"]), str(config["suite"]), str(config["scene"])))  # fmt: skip
        except (OSError, ValueError, KeyError, TypeError) as err:
            raise StudyError(f"{str(config_path)!r} is corrupt ({err}); retrain or restore the agent") from None
    if not agents:
        raise StudyError(f"no agent folder (config.json + model.pt) under {str(base)!r}")
    return agents


def first_per_group(agents: list[ZooAgent], k: int | None) -> list[ZooAgent]:
    """The first ``k`` agents (by name) of each algorithm/observation group, in name order; all when ``k`` is None.

    Raises:
        StudyError: ``k`` below 1.
    """
    if k is None:
        return list(agents)
    if k < 1:
        raise StudyError(f"agents_per_group={k}: give 1 or more (or None for the whole zoo)")
    taken: dict[str, int] = {}
    picked = []
    for agent in sorted(agents, key=lambda a: a.name):
        if taken.get(agent.group, 0) < k:
            taken[agent.group] = taken.get(agent.group, 0) + 1
            picked.append(agent)
    return picked

