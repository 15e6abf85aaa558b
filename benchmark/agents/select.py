"""Checkpoint selection on held-out validation episodes: which of an agent's checkpoints to ship as ``model.pt``.

DQN's greedy policy oscillates between checkpoints (on paper12-v0 scene a, 50k steps apart, its success rate on
the same 100 episodes moved between 0.59 and 0.81), so the last weights are a poor choice. Choosing the best
checkpoint on the suite's own fixed episodes would fit the test set; this module instead writes a *validation
suite* of the training scene with freshly drawn episodes (its own seed; same rules as every suite: start and goal
in the same free region, clearance >= robot radius + 0.05 m) and runs every checkpoint on it with the runner.

    scenebench train select AGENT_DIR [--episodes 100] [--seed 1000] [--workers 2] [--from-step 0]

writes ``AGENT_DIR/validation/`` (the suite, one run folder per checkpoint, resumable, and ``checkpoints.csv``:
step, checkpoint, sr, spl, collision, timeout), copies the best checkpoint's weights to ``model.pt`` and its visit
grid to ``visits.npy`` (the last weights and the grid of all training steps stay in ``model_last.pt`` and
``visits_last.npy``) and records the choice under ``selected`` in ``config.json``. Ties go to the later checkpoint.
"""

from __future__ import annotations

import hashlib
import json
import re
import shutil
import tempfile
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from benchmark.agents.config import AgentConfigError, DQNConfig
from benchmark.agents.folder import load_config
from benchmark.runner import RunConfig, run
from metrics.leaderboard_scores import collision_rate
from metrics.scores import success_rate
from scenegen.suites import load_suite, write_suite

__all__ = ["select_checkpoint"]

_STEP = re.compile(r"step_(\d{8})\.pt$")


def _validation_suite(folder: Path, config: Any, episodes: int, seed: int) -> Path:
    path = folder / "suite"
    scene = load_suite(config.suite).scene(config.scene).scene()
    if not (path / "suite.json").exists():
        write_suite(path, f"{config.scene}-validation", [scene], episodes_per_scene=episodes, seed=seed)
        return path
    # The cached runs are only comparable if they ran on the episodes asked for now: redraw them (one scene,
    # cheap) and compare the suite hash, which covers every episode.
    with tempfile.TemporaryDirectory() as tmp:
        wanted = write_suite(Path(tmp) / "suite", f"{config.scene}-validation", [scene], episodes, seed)
        cached = load_suite(path)
        if load_suite(wanted).suite_hash != cached.suite_hash:
            drawn = json.loads((path / "scenes" / config.scene / "episodes.json").read_text())["params"]["rng"][0]
            n = cached.info["episodes_per_scene"]
            why = (
                f"drawn with --episodes {n} --seed {drawn}; pass those"
                if (n, drawn) != (episodes, seed)
                else "drawn from another version of the scene or of the episode sampler"
            )
            raise AgentConfigError(
                f"{str(folder)!r} holds validation runs on other episodes than --episodes {episodes} --seed {seed} "
                f"({why}), or move that folder away to validate afresh"
            )
    return path


def select_checkpoint(
    agent_dir: str | Path,
    episodes: int = 100,
    seed: int = 1000,
    workers: int = 1,
    from_step: int = 0,
    progress: bool = True,
) -> pd.DataFrame:
    """Evaluates every ``checkpoints/step_*.pt`` from ``from_step`` on validation episodes, promotes the best.

    Args:
        agent_dir: Agent folder (``scenebench train dqn|td3 --out``).
        episodes: Validation episodes in the training scene.
        seed: Seed of the validation episodes (not the suite's).
        workers: Runner workers.
        from_step: Skip checkpoints before this env step.
        progress: Progress bars.

    Returns:
        One row per checkpoint: step, checkpoint (path relative to the folder), sr, spl, collision, timeout.

    Raises:
        AgentConfigError: not an agent folder, or no checkpoint at or after ``from_step``.
    """
    folder = Path(agent_dir)
    config = load_config(folder)
    kind = "dqn" if isinstance(config, DQNConfig) else "td3"
    checkpoints = sorted(
        (int(m.group(1)), p) for p in (folder / "checkpoints").glob("step_*.pt") if (m := _STEP.search(p.name))
    )
    checkpoints = [(step, p) for step, p in checkpoints if step >= from_step]
    if not checkpoints:
        raise AgentConfigError(f"{str(folder)!r} has no checkpoints/step_*.pt at or after step {from_step}")
    validation = folder / "validation"
    suite = _validation_suite(validation, config, episodes, seed)
    rows = []
    for step, path in checkpoints:
        out = validation / "runs" / path.stem
        rel = str(path.relative_to(folder))
        cfg = RunConfig(suite=str(suite), policy=f"{kind}:{folder}", policy_kwargs={"checkpoint": rel}, out=out,
                        workers=workers, mcap=False, resume=out.exists())  # fmt: skip
        table = pd.read_parquet(run(cfg, progress=progress) / "episodes.parquet")
        outcome = table["outcome"]
        rows.append({
            "step": step, "checkpoint": rel, "sr": success_rate(outcome),
            "spl": float(table["spl"].mean()), "collision": collision_rate(outcome),
            "timeout": float((outcome == "timeout").mean()),
        })  # fmt: skip
    frame = pd.DataFrame(rows)
    frame.to_csv(validation / "checkpoints.csv", index=False, float_format="%.4f")
    best = frame.iloc[frame["sr"][::-1].idxmax()]  # the last of the best: ties go to the later checkpoint
    _promote(folder, best, episodes, seed)
    return frame


def _promote(folder: Path, best: pd.Series, episodes: int, seed: int) -> None:
    import torch

    meta_path = folder / "config.json"
    meta = json.loads(meta_path.read_text())
    # model.pt and visits.npy are training's last outputs unless they are copies a selection wrote. That is told by
    # content: every selection records the sha256 of the copies it writes under "selection_copies" (kept across
    # resumes), so neither a training run that ends after a selection nor a kill at any point below makes the next
    # selection take an old copy for the last weights.
    copies = set(meta.get("selection_copies", []))
    legacy = "selection_copies" not in meta and "selected" in meta  # selected before hashes were recorded
    for name, last in (("model.pt", "model_last.pt"), ("visits.npy", "visits_last.npy")):
        if not (folder / name).exists():
            continue
        promoted = (legacy and name == "model.pt" and (folder / last).exists()) or _sha256(folder / name) in copies
        if not promoted:
            _atomic_copy(folder / name, folder / last)
    state = torch.load(folder / best["checkpoint"], map_location="cpu", weights_only=True)
    staged = {"model.pt": folder / "model.pt.tmp"}
    torch.save({k: v for k, v in state.items() if k not in ("global_step", "visits")}, staged["model.pt"])
    # Eq. 13 weights by where the agent went while learning the shipped weights, so the visit grid travels with
    # them. Checkpoints written before step checkpoints carried it get the grid of all training steps.
    visits_step = None
    if "visits" in state:
        staged["visits.npy"] = folder / "visits.npy.tmp"
        with staged["visits.npy"].open("wb") as f:
            np.save(f, state["visits"].numpy())
        visits_step = int(best["step"])
    elif (folder / "visits_last.npy").exists():
        staged["visits.npy"] = folder / "visits.npy.tmp"
        shutil.copyfile(folder / "visits_last.npy", staged["visits.npy"])
    meta["selection_copies"] = sorted(copies | {_sha256(path) for path in staged.values()})
    meta["selected"] = {
        "checkpoint": best["checkpoint"], "global_step": int(best["step"]), "validation_sr": float(best["sr"]),
        "validation_episodes": episodes, "validation_seed": seed, "last_weights": "model_last.pt",
        "visits_up_to_step": visits_step, "last_visits": "visits_last.npy",
    }  # fmt: skip
    # The record first, then the files: a kill in between leaves copies that are already known as copies.
    tmp = folder / "config.json.tmp"
    tmp.write_text(json.dumps(meta, indent=2) + "\n")
    tmp.replace(meta_path)
    for name, path in staged.items():
        path.replace(folder / name)


def _atomic_copy(src: Path, dst: Path) -> None:
    tmp = dst.with_name(dst.name + ".tmp")
    shutil.copyfile(src, tmp)
    tmp.replace(dst)


def _sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()
