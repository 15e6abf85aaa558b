"""The agent folder shared by the training loops: config.json, the CSV curve, checkpoints (layout in the package
docstring)."""

from __future__ import annotations

import contextlib
import csv
import json
import signal
import subprocess
import threading
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
import torch

from benchmark.agents.config import AgentConfig, AgentConfigError, config_from_dict, config_to_dict
from benchmark.env import package_version

__all__ = [
    "CURVE_FIELDS", "RESUMABLE_FIELDS", "Curve", "load_checkpoint", "load_config", "prepare_folder", "save_torch",
    "set_learning_rate",
]  # fmt: skip

CURVE_FIELDS = ("episode", "steps", "total_steps", "return", "outcome", "rolling_sr", "exploration", "loss")
"""Columns of ``curve.csv``: episode index, its steps, env steps so far, its return, its outcome, the success
rate over the last ``rolling_window`` episodes, epsilon (DQN) or noise std (TD3) at its end, mean TD loss of
its updates (empty before learning starts)."""
RESUMABLE_FIELDS = (
    "total_steps", "episodes", "checkpoint_every", "device", "torch_threads", "max_steps", "learning_rate",
    "actor_learning_rate", "critic_learning_rate",
)  # fmt: skip
"""Config fields a ``--resume`` may change: the budget, where it runs, the training episodes' step limit T_max
(lengthening it mid-run is a common way to start short and finish at the paper's limit) and the learning rates
(a lower rate to finish is a common schedule). Any other change is an error. Each resume that changes one is
appended to ``config.json``'s ``resumes`` list with the env step it took effect at, so the folder says how the
agent was really trained."""


def _git_commit() -> str:
    try:
        out = subprocess.run(
            ["git", "rev-parse", "HEAD"], capture_output=True, text=True, check=True, cwd=Path(__file__).parent
        )
        return out.stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def load_config(folder: Path) -> AgentConfig:
    """The config of an agent folder; AgentConfigError when it has none."""
    path = Path(folder) / "config.json"
    if not path.exists():
        raise AgentConfigError(f"{str(folder)!r} is not an agent folder (no config.json); train one first")
    return config_from_dict(json.loads(path.read_text())["config"])


def prepare_folder(out: Path, config: AgentConfig, resume: bool) -> bool:
    """Creates the folder and writes config.json; returns True when a checkpoint to resume from exists.

    Raises:
        AgentConfigError: resuming with a config that differs outside :data:`RESUMABLE_FIELDS`, or writing a new
            run into a folder that already holds one.
    """
    out = Path(out)
    latest = out / "checkpoints" / "latest.pt"
    resumes: list[dict[str, Any]] = []
    copies = None
    if resume and latest.exists():
        old_meta = json.loads((out / "config.json").read_text())
        old = config_to_dict(load_config(out))
        new = config_to_dict(config)
        changed = sorted(k for k in new if k not in RESUMABLE_FIELDS and old.get(k) != new[k])
        if changed:
            raise AgentConfigError(
                f"--resume with a different config: {[(k, old.get(k), new[k]) for k in changed]}; "
                f"only {list(RESUMABLE_FIELDS)} may change"
            )
        resumes = list(old_meta.get("resumes", []))
        # `train select` tells its own copies of model.pt / visits.npy from training's by these hashes; a resume
        # must keep them even though it drops "selected" (a crash before the run writes model.pt leaves a copy).
        copies = old_meta.get("selection_copies")
        changes = {k: [old.get(k), new[k]] for k in sorted(new) if old.get(k) != new[k]}
        if changes:
            step = int(load_checkpoint(latest)["global_step"])
            resumes.append({"global_step": step, "changed": changes, "git_commit": _git_commit()})
    elif (out / "config.json").exists() and not resume:
        raise AgentConfigError(f"{str(out)!r} already holds an agent; pass --resume or choose another --out")
    (out / "checkpoints").mkdir(parents=True, exist_ok=True)
    meta = {"config": config_to_dict(config), "git_commit": _git_commit(), "package_version": package_version()}
    if resumes:
        meta["resumes"] = resumes
    if copies is not None:
        meta["selection_copies"] = copies
    (out / "config.json").write_text(json.dumps(meta, indent=2) + "\n")
    return resume and latest.exists()


class Curve:
    """Appends rows to ``curve.csv`` (the header once), flushing each so a killed run keeps its curve."""

    def __init__(self, path: Path, resume: bool, keep_episodes: int) -> None:
        if resume and path.exists():
            # Drop rows of episodes after the checkpoint, which the resumed run plays again.
            with path.open(newline="") as f:
                rows = [r for r in csv.DictReader(f) if int(r["episode"]) < keep_episodes]
        else:
            rows = []
        self._file = path.open("w", newline="")
        self._writer = csv.DictWriter(self._file, fieldnames=CURVE_FIELDS)
        self._writer.writeheader()
        self._writer.writerows(rows)
        self._file.flush()

    def write(self, **row: Any) -> None:
        self._writer.writerow(row)
        self._file.flush()

    def write_episode(self, episode: int, steps: int, total_steps: int, episode_return: float, outcome: str,
                      rolling_sr: float, exploration: float, losses: list[float]) -> None:  # fmt: skip
        """One row of :data:`CURVE_FIELDS` for a finished training episode (``losses``: its TD losses)."""
        self.write(
            episode=episode, steps=steps, total_steps=total_steps, outcome=outcome, rolling_sr=f"{rolling_sr:.4f}",
            exploration=f"{exploration:.4f}", loss=f"{np.mean(losses):.6f}" if losses else "",
            **{"return": f"{episode_return:.4f}"},
        )  # fmt: skip

    def close(self) -> None:
        self._file.close()


def set_learning_rate(optimizer: torch.optim.Optimizer, lr: float) -> None:
    """Sets every parameter group's rate: a restored optimiser state carries the old one, and a resume may change it."""
    for group in optimizer.param_groups:
        group["lr"] = lr


_MULTIARRAY = np._core.multiarray if hasattr(np, "_core") else np.core.multiarray  # numpy 2 renamed core
_NUMPY_ARRAYS = (_MULTIARRAY._reconstruct, np.ndarray, np.dtype, np.dtypes.Int64DType, np.dtypes.Int32DType,
                 np.dtypes.UInt32DType, np.dtypes.UInt8DType, np.dtypes.Float32DType, np.dtypes.Float64DType)
"""What a checkpoint may hold besides tensors and plain data: numpy arrays (visit grids of checkpoints written before
they were stored as tensors). Rebuilding an array runs no code of the file's choosing."""


def load_checkpoint(path: Path) -> dict[str, Any]:
    """A training checkpoint, loaded with ``weights_only=True``: tensors, plain data and numpy arrays only, so a
    planted or tampered file cannot run code (``weights_only=False`` unpickles any object).

    Raises:
        AgentConfigError: the file holds anything else, or is not a checkpoint.
    """
    try:
        with torch.serialization.safe_globals(list(_NUMPY_ARRAYS)):
            state = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as err:  # UnpicklingError, RuntimeError of a corrupt zip, EOFError, ...
        first = str(err).strip().splitlines()[0][:200] if str(err).strip() else type(err).__name__
        raise AgentConfigError(f"{str(path)!r} is not a checkpoint of plain data and tensors ({first}); it is not "
                               "loaded, since unpickling anything else could run code: retrain or restore the file"
                               ) from None
    if not isinstance(state, dict):
        raise AgentConfigError(f"{str(path)!r} holds a {type(state).__name__}, not a checkpoint dict")
    return state


def save_torch(obj: Any, path: Path) -> None:
    """``torch.save`` through a temporary file, so a kill never leaves a half-written checkpoint."""
    tmp = path.with_name(path.name + ".tmp")
    torch.save(obj, tmp)
    tmp.replace(path)


_STOP = threading.Event()


@contextlib.contextmanager
def stop_on_sigterm() -> Iterator[None]:
    """While active, SIGTERM and Ctrl-C ask the training loop to stop at the next step instead of killing it, so
    the run still writes its checkpoint, weights and visit grid (and can be resumed)."""
    _STOP.clear()
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = {sig: signal.getsignal(sig) for sig in (signal.SIGTERM, signal.SIGINT)}
    for sig in previous:
        signal.signal(sig, lambda *_: _STOP.set())
    try:
        yield
    finally:
        for sig, handler in previous.items():
            signal.signal(sig, handler)


def interrupted(bar: Any = None) -> bool:
    """True once a stop was requested (it is then reported once through the progress bar)."""
    if _STOP.is_set() and bar is not None and not getattr(bar, "_stop_reported", False):
        bar.write("stop requested: writing checkpoint, weights and visit grid")
        bar._stop_reported = True
    return _STOP.is_set()
