"""The study: the paper's experiments over the agent zoo, on its scenes and on held-out ones, and what holds.

    scenebench study all --quick --out runs/study            # the pipeline on a slice, minutes
    scenebench study all --out runs/study --findings docs/findings.md

Each experiment (:data:`EXPERIMENTS`) is a function of a :class:`Study` that runs what it needs (cached and
resumable: ordinary run folders under ``OUT/runs``), writes its tables and figures, and returns a
:class:`Finding` (claim, measurement, verdict). :func:`run_study` runs a list of them and writes ``findings.md``.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from pathlib import Path

from benchmark.study.barn import barn
from benchmark.study.context import Study, StudySettings
from benchmark.study.curricula import curricula
from benchmark.study.findings import write_findings
from benchmark.study.heldout import heldout
from benchmark.study.observations import generalization, observations
from benchmark.study.paper12 import Finding, norms, sslocal
from benchmark.study.sensors import sensors
from benchmark.study.transfer import transfer
from benchmark.study.zoo import StudyError, ZooAgent, first_per_group, load_zoo

__all__ = [
    "EXPERIMENTS", "Finding", "Study", "StudyError", "StudySettings", "ZooAgent", "load_zoo", "run_study",
]  # fmt: skip

EXPERIMENTS: dict[str, Callable[[Study], Finding]] = {
    "sslocal": sslocal,
    "norms": norms,
    "observations": observations,
    "generalization": generalization,
    "sensors": sensors,
    "heldout": heldout,
    "transfer": transfer,
    "barn": barn,
    "curricula": curricula,
}
"""Experiments by name, in the order ``all`` runs them."""


def experiment_names(names: Sequence[str]) -> list[str]:
    """``names`` with ``all`` expanded, duplicates dropped, in :data:`EXPERIMENTS` order.

    Raises:
        StudyError: an unknown name (the known ones are listed).
    """
    wanted = set()
    for name in names:
        if name == "all":
            wanted |= set(EXPERIMENTS)
        elif name in EXPERIMENTS:
            wanted.add(name)
        else:
            raise StudyError(f"unknown experiment {name!r}; use all or any of {', '.join(EXPERIMENTS)}")
    return [n for n in EXPERIMENTS if n in wanted]


def run_study(names: Sequence[str], settings: StudySettings, out: str | Path, zoo: str | Path = "data/agents",
              findings: str | Path | None = None, command: str = "scenebench study",
              progress: bool = True, curricula: str | Path | None = None) -> Path:  # fmt: skip
    """Runs the experiments ``names`` and writes the findings document; returns its path.

    Args:
        names: Experiment names or ``all``.
        settings: Sizes (:meth:`StudySettings.full` or :meth:`StudySettings.quick`).
        out: Study folder (runs, tables, figures); reruns reuse it.
        zoo: Folder of agent folders.
        findings: Markdown file to write (default ``OUT/findings.md``).
        command: The command line quoted at the top of the document.
        progress: Show progress bars.
        curricula: Folder of the curricula experiment's arms (default ``data/curricula``).
    """
    study = Study(settings, first_per_group(load_zoo(zoo), settings.agents_per_group), Path(out), progress,
                  Path(curricula) if curricula is not None else None)
    results = [EXPERIMENTS[name](study) for name in experiment_names(names)]
    path = Path(findings) if findings is not None else study.path("findings.md")
    path.parent.mkdir(parents=True, exist_ok=True)
    return write_findings(study, results, path, command)
