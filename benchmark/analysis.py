"""Similarity and complexity over benchmark runs, and the fit report of SR against them.

:func:`similarity_for_run` turns a run folder into one row per (policy, scene):

* ``ss_test``: SS (paper Eq. 14) of the local obstacle maps M_o collected along the policy's episodes in that scene,
  one every ``spacing`` metres travelled (step 0, then the first step at or past each multiple of ``spacing`` of
  the cumulative distance between logged poses), against the global obstacle map of the training scene
  (:func:`metrics.similarity.global_obstacle_map`, outline style by default).
* ``ss_train``: the same for the same policy's episodes in the training scene: from the run itself when it ran
  that scene, from another run (``train_run``), or from the file an agent folder ships (:func:`agent_ss_train`), so
  a run of any suite (unseen procedural scenes, your own) can be measured against an agent's training scene.
* ``ss_local = ss_test - ss_train`` (Eq. 15); ``ss_global`` of the scene's map against the training map
  (Eqs. 16-17); ``l1`` and ``l2`` of the two maps' difference (the paper's Discussion baselines).

Degenerate local maps: a local map with no obstacle within range (or a full one) is a constant template, which
OpenCV's ``TM_CCOEFF_NORMED`` scores 1 at every position, a "perfect match" with any training map. SS_local skips
them by default (``degenerate="skip"``: they leave the mean) and reports their share per (policy, scene) as
``constant_share``, a measure of openness in its own right; OpenCV's rule (``degenerate="opencv"``) stays available
and both rules' SS_local are in every table. SS_global keeps OpenCV's rule, as the paper defines it: its
templates are the windows of the *test* map, and an all-free window (open floor) is constant, so it scores 1 and
counts as a perfect match; ``metrics.similarity.ss_global(..., degenerate="skip")`` leaves such windows out, and
every result reports how many there were (``n_constant``).

M_o comes from the episode's MCAP file: the logged local map's obstacle layer where the step has one, else it is
rebuilt from that step's logged scan with :meth:`benchmark.observations.local_map.LocalMap.obstacle_map`, which
is identical by construction (the env builds the logged map from the same scan with the same LocalMap; the goal
and velocity only enter M_p and M_g). Weights (Eq. 13) come from ``AGENT_DIR/visits.npy`` when an agent folder
is given, with ``N_max`` defaulting to the 95th percentile of the positive visit counts (Eq. 13 leaves N_max open;
a percentile makes the default independent of how long the agent trained).

Caching: each (policy, scene) SS, and each SS_global, is stored under ``RUN_DIR/cache/similarity/`` by a
SHA-256 over the bytes of its episodes' MCAP files, the training map, the weights and every parameter, so a
second call reads JSON instead of matching, and new or changed episodes recompute only their own group.

Why one module of ~740 lines: similarity, complexity and the fit over a run share the run-folder reading, the
content-hash cache and the rule for SS_train's source; the similarity matching itself is :mod:`metrics.similarity`.
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import math
import multiprocessing
import os
import re
import tempfile
from collections.abc import Iterable, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
from tqdm import tqdm

from benchmark.agents.config import DQNConfig
from benchmark.agents.folder import load_config
from benchmark.analysis_options import DEGENERATE_DEFAULT, DEGENERATE_RULES, SS_TRAIN_EPISODES, SS_TRAIN_SEED
from benchmark.env import package_version
from benchmark.errors import BenchmarkError
from benchmark.log import read_episode
from benchmark.observations.base import SensorFrame
from benchmark.observations.local_map import LocalMap
from benchmark.results import read_journal, to_frame
from benchmark.runner import RunConfig, run
from metrics.atomic_write import write_atomic
from metrics.barn import barn_c_space, barn_measures
from metrics.complexity import scene_barn_measures, scene_complexity
from metrics.errors import ScenebenchError
from metrics.report import build_tables, write_report
from metrics.scores import success_rate
from metrics.similarity import (
    GLOBAL_ANGLES,
    LOCAL_ANGLES,
    CoarseSearch,
    global_obstacle_map,
    l1_norm,
    l2_norm,
    ss_global,
    ss_score,
    visit_weights,
)
from scenegen.errors import MapFormatError
from scenegen.navigability import ROBOT_RADIUS, inflate
from scenegen.occupancy import OccupancyMap, same_resolution
from scenegen.suites import Suite, load_suite, write_suite

__all__ = [
    "DEGENERATE_DEFAULT",
    "DEGENERATE_RULES",
    "SS_TRAIN_EPISODES",
    "SS_TRAIN_FILE",
    "SS_TRAIN_SEED",
    "AnalysisError",
    "agent_ss_train",
    "complexity_for_run",
    "fit_runs",
    "local_obstacle_maps",
    "read_run",
    "read_ss_train_file",
    "sample_steps",
    "similarity_for_run",
]

CACHE_VERSION = 2
"""Bumped whenever the cached numbers would change for the same inputs."""
N_MAX_PERCENTILE = 95.0
SS_TRAIN_FILE = "ss_train.json"


class AnalysisError(BenchmarkError, ValueError):
    """A run that cannot be analysed: missing tables, no training-scene episodes, missing similarity, bad params."""


def read_run(run_dir: str | Path) -> pd.DataFrame:
    """The results table of a run folder (``episodes.parquet``, else the journal)."""
    run = Path(run_dir)
    if (run / "episodes.parquet").exists():
        return pd.read_parquet(run / "episodes.parquet")
    rows = read_journal(run)
    if not rows:
        raise AnalysisError(f"{str(run)!r} holds no episodes; run `scenebench run ... --out {run}` first")
    return to_frame(rows)


def _manifest_suite(run: Path) -> Suite:
    try:
        cfg = json.loads((run / "manifest.json").read_text())["config"]
    except (OSError, KeyError, json.JSONDecodeError) as err:
        raise AnalysisError(f"{str(run)!r} has no readable manifest.json ({err}); is it a run folder?") from None
    return load_suite(cfg["suite"], cfg.get("suite_root"))


def sample_steps(poses: np.ndarray, spacing: float) -> np.ndarray:
    """Indices of the steps one every ``spacing`` metres travelled: step 0, then the first step at or past each
    multiple of ``spacing`` of the cumulative distance between consecutive (x, y) of ``poses`` ((T, >=2), m)."""
    if not (spacing > 0 and math.isfinite(spacing)):
        raise AnalysisError(f"--spacing {spacing!r} must be a positive distance in metres, e.g. 0.25")
    p = np.asarray(poses, dtype=np.float64)
    if len(p) == 0:
        return np.zeros(0, np.int64)
    travelled = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(p[:, :2], axis=0).T))])
    slot = np.floor(travelled / spacing + 1e-9).astype(np.int64)
    return np.flatnonzero(np.concatenate([[True], slot[1:] > slot[:-1]]))


def local_obstacle_maps(path: str | Path, spacing: float = 0.25, robot_radius: float = ROBOT_RADIUS,
                        resolution: float | None = None) -> np.ndarray:  # fmt: skip
    """M_o of one episode log sampled every ``spacing`` m (module docstring); (N, H, W) uint8, 1 = obstacle.

    Logged maps are used where the sampled step has one (channel 0 of a (C, H, W) map); other steps are rebuilt
    from their scan by :class:`LocalMap` at the log's local-map resolution and the logged maps' size (60 x 60 by
    default). ``resolution`` (m/px), when given, is the one the maps are matched at (the training map's): a log whose
    local maps have another is refused, since Eq. 14 compares pixels.
    """
    log = read_episode(path)
    if resolution is not None and not math.isclose(log.local_map_resolution, resolution, rel_tol=1e-9):
        raise AnalysisError(
            f"{path}: local maps at {log.local_map_resolution!r} m/px, the training map at {resolution!r} m/px; "
            "SS_local compares pixels, so log the episodes at the training map's resolution or build the training "
            "scene's suite at the local maps' resolution"
        )
    steps = sample_steps(log.poses, spacing)
    logged: dict[int, np.ndarray] = {}
    size = (60, 60)
    if log.local_maps is not None and len(log.local_maps):
        maps = log.local_maps if log.local_maps.ndim == 3 else log.local_maps[:, 0]
        logged = {int(k): maps[j] for j, k in enumerate(log.local_map_steps)}
        size = maps.shape[1:]
    builder = LocalMap(resolution=log.local_map_resolution, width=int(size[1]), height=int(size[0]))
    out = np.zeros((len(steps), *size), np.uint8)
    for i, k in enumerate(steps):
        if int(k) in logged:
            out[i] = np.asarray(logged[int(k)]) > 0.5
        else:
            frame = SensorFrame(log.scans[k], log.angles, log.range_max, 0.0, 0.0, (0.0, 0.0), robot_radius)
            out[i] = builder.obstacle_map(frame) > 0.5
    return out


def _digest(*parts: Any) -> str:
    h = hashlib.sha256()
    for part in parts:
        if isinstance(part, np.ndarray):
            h.update(str((part.shape, part.dtype.str)).encode())
            h.update(np.ascontiguousarray(part).tobytes())
        elif isinstance(part, Path):
            with open(part, "rb") as fh:
                h.update(hashlib.file_digest(fh, "sha256").digest())
        else:
            h.update(json.dumps(part, sort_keys=True, default=str).encode())
        h.update(b"\x00")
    return h.hexdigest()


def _file_sha256(path: Path) -> str:
    with open(path, "rb") as fh:
        return hashlib.file_digest(fh, "sha256").hexdigest()


def _cached(cache: Path, key: str, compute) -> dict[str, Any]:
    path = cache / f"{key}.json"
    if path.exists():
        return json.loads(path.read_text())
    value = compute()
    _store(path, value)
    return value


def _split_scene(train_scene: str) -> tuple[str, str]:
    suite, sep, scene = str(train_scene).rpartition("/")
    if not sep or not suite or not scene:
        raise AnalysisError(f"--train-scene {train_scene!r} must be SUITE/SCENE, e.g. paper12-v0/a")
    return suite, scene


def _weights(agent_dir: str | Path | None, shape: tuple[int, ...], n_max: float | None):
    if agent_dir is None:
        return None, None
    path = Path(agent_dir) / "visits.npy"
    try:
        counts = np.load(path)
    except OSError as err:
        raise AnalysisError(f"cannot read visit counts {str(path)!r} ({err}); pass the agent's folder") from None
    if counts.shape != shape:
        raise AnalysisError(f"{path} has shape {counts.shape}, the training map {shape}; pass the agent of that scene")
    if n_max is None:
        positive = counts[counts > 0]
        n_max = float(np.percentile(positive, N_MAX_PERCENTILE)) if positive.size else 1.0
    return visit_weights(counts, n_max), float(n_max)


def _check_degenerate(degenerate: str) -> str:
    if degenerate not in DEGENERATE_RULES:
        raise AnalysisError(f"degenerate {degenerate!r} is unknown; use one of {list(DEGENERATE_RULES)}")
    return degenerate


def _group_scores(image, maps, weights, angles, coarse, device) -> dict[str, Any]:
    """SS (Eq. 14) of one group's maps under both degenerate rules, from one matching (the rules only differ in
    which per-map maxima enter the mean); ``skip`` is NaN when every map is constant."""
    res = ss_score(image, maps, weights, angles, degenerate="opencv", coarse=coarse, device=device, progress=False)
    structured = ~np.asarray(res.constant)
    skip = float(res.scores[structured].mean()) if structured.any() else math.nan
    return {"opencv": res.score, "skip": skip, "n": res.n_templates, "n_constant": res.n_constant}


@dataclass(frozen=True)
class _Matching:
    """What every SS of one analysis shares: the training map, the weights and the matcher settings."""

    train_scene: str
    train_grid: np.ndarray
    image: np.ndarray
    weights: np.ndarray | None
    n_max: float | None
    spacing: float
    style: str
    angles: tuple[float, ...]
    coarse: CoarseSearch | None
    max_maps: int | None
    seed: int
    robot_radius: float
    device: str
    resolution: float
    """m/px of the training map (local maps must have it; not in the key: the map's bytes and the maps are)."""

    @property
    def key(self) -> str:
        """Cache key of a group's SS: the definition plus what changes the value but not its meaning (the coarse
        search and the map draw), which an agent's ``ss_train.json`` may therefore have used differently."""
        coarse = None if self.coarse is None else [self.coarse.step, self.coarse.keep]
        return _digest(self.definition(), {"coarse": coarse, "max_maps": self.max_maps, "seed": self.seed})

    def definition(self) -> dict[str, Any]:
        """The settings that define the SS value (an SS_train from elsewhere must have been computed with them); the
        ``*_sha256`` entries are SHA-256 digests over the array's shape, dtype and bytes."""
        return {"v": CACHE_VERSION, "train_scene": self.train_scene, "spacing": float(self.spacing),
                "style": self.style, "angles": [float(a) for a in self.angles],
                "n_max": None if self.n_max is None else float(self.n_max),
                "train_map_sha256": _digest(self.train_grid),
                "weights_sha256": None if self.weights is None else _digest(self.weights)}  # fmt: skip

    def scores(self, files: Sequence[Path]) -> dict[str, Any]:
        maps = np.concatenate([local_obstacle_maps(f, self.spacing, self.robot_radius, self.resolution)
                               for f in files])  # fmt: skip
        if self.max_maps is not None and len(maps) > self.max_maps:
            pick = np.sort(np.random.default_rng(self.seed).choice(len(maps), self.max_maps, replace=False))
            maps = maps[pick]
        return {**_group_scores(self.image, maps, self.weights, self.angles, self.coarse, self.device),
                "episodes": len(files)}


def _matching(train_scene: str, agent_dir, spacing, n_max, style, angles, coarse, max_maps, seed, robot_radius,
              device) -> _Matching:  # fmt: skip
    if not (spacing > 0 and math.isfinite(spacing)):
        raise AnalysisError(f"--spacing {spacing!r} must be a positive distance in metres, e.g. 0.25")
    if max_maps is not None and max_maps < 1:
        raise AnalysisError(f"max_maps {max_maps} must be >= 1 or None")
    suite_name, scene_id = _split_scene(train_scene)
    try:
        train_map = load_suite(suite_name).scene(scene_id).map()
        train_grid = np.asarray(train_map.grid)
    except ScenebenchError as err:
        raise AnalysisError(f"--train-scene {train_scene!r}: {err}") from None
    weights, n_max_used = _weights(agent_dir, train_grid.shape, n_max)
    return _Matching(str(train_scene), train_grid, global_obstacle_map(train_grid, style=style), weights, n_max_used,
                     float(spacing), style, tuple(float(a) for a in angles), coarse, max_maps, seed, robot_radius,
                     device, float(train_map.resolution))  # fmt: skip


def _logged(run: Path) -> pd.DataFrame:
    episodes = read_run(run)
    logged = episodes[episodes["mcap"].fillna("").astype(str) != ""]
    if logged.empty:
        raise AnalysisError(f"run {str(run)!r} has no MCAP logs; rerun it with MCAP logging on (the default)")
    return logged


def _group_files(run: Path, logged: pd.DataFrame, m: _Matching, policy: str, scene: str) -> tuple[Path, list[Path]]:
    """The cache file of one (policy, scene) group's SS and the MCAP files it is computed from."""
    rows = logged[(logged["policy"] == policy) & (logged["scene"] == scene)].sort_values("episode")
    files = [run / p for p in rows["mcap"]]
    return run / "cache" / "similarity" / f"{_digest(m.key, policy, scene, *files)}.json", files


def _group_ss(run: Path, logged: pd.DataFrame, m: _Matching, policy: str, scene: str) -> dict[str, Any]:
    path, files = _group_files(run, logged, m, policy, scene)
    return _cached(path.parent, path.stem, lambda: m.scores(files))


def _store(path: Path, value: dict[str, Any]) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    write_atomic(path, json.dumps(value))  # a killed run leaves whole cache files or none


def _workers(workers: int | None) -> int:
    if workers is None:
        return len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)
    if not (isinstance(workers, int) and workers >= 1):
        raise AnalysisError(f"--workers {workers!r} must be an integer >= 1 (1: match in this process)")
    return workers


def _group_scores_job(m: _Matching, files: list[Path]) -> dict[str, Any]:
    """One group's SS in a worker process (module level, so that it pickles)."""
    return m.scores(files)


def _fill_group_caches(m: _Matching, jobs: Sequence[tuple[Path, list[Path]]], workers: int, progress: bool) -> None:
    """Computes the groups of ``jobs`` whose cache file is missing, over ``workers`` processes (1: in this one),
    largest first so that the last group to finish is a small one; each result is stored as soon as it is done, so
    a killed run keeps every finished group and the next call resumes from them. Each value is exact whatever the
    number of workers: a group is matched whole by one process."""
    missing = {path: files for path, files in jobs if not path.exists()}
    if not missing:
        return
    order = sorted(missing, key=lambda p: (-sum(f.stat().st_size for f in missing[p] if f.exists()), str(p)))
    bar = tqdm(total=len(order), desc="similarity", unit="group", disable=not progress)
    if workers <= 1 or len(order) == 1:
        for path in order:
            _store(path, m.scores(missing[path]))
            bar.update(1)
        bar.close()
        return
    # spawn, not fork: the parent may hold torch's and numba's thread pools, which a forked child would inherit
    # in whatever state they were. Each worker's matcher picks its threads from the cores left free.
    context = multiprocessing.get_context("spawn")
    with ProcessPoolExecutor(min(workers, len(order)), mp_context=context) as pool:
        futures = {pool.submit(_group_scores_job, m, missing[path]): path for path in order}
        try:
            for future in as_completed(futures):
                _store(futures[future], future.result())
                bar.update(1)
        except BaseException:
            for future in futures:
                future.cancel()
            raise
    bar.close()



def _same_suite(a: Suite, b: Suite) -> bool:
    """The same suite, whether it was named or given as a folder (a copy elsewhere is another suite)."""
    return Path(a.path).resolve() == Path(b.path).resolve()


def _agent_folder(policy: str) -> Path | None:
    kind, sep, rest = str(policy).partition(":")
    return Path(rest) if sep and kind in ("dqn", "td3") else None


def _is_agent(policy: str, agent_dir: Path) -> bool:
    """Whether ``policy`` (``dqn:DIR`` / ``td3:DIR``) names ``agent_dir``: the same path, or the same folder name
    (a run made from another working directory records another relative path)."""
    folder = _agent_folder(policy)
    if folder is None:
        return False
    return folder.resolve() == agent_dir.resolve() or folder.name == agent_dir.name


def read_ss_train_file(agent_dir: str | Path, definition: dict[str, Any]) -> dict[str, Any]:
    """The SS_train an agent folder ships (``AGENT_DIR/ss_train.json``, :func:`agent_ss_train`), checked against the
    settings of the SS it will be subtracted from.

    Raises:
        AnalysisError: no file, or one computed with other settings (training scene, spacing, style, angles, N_max,
            training map or visit weights) or for other weights than ``model.pt``; the message names the command that
            writes a matching one.
    """
    path = Path(agent_dir) / SS_TRAIN_FILE
    fix = (f"run `scenebench similarity ss-train {agent_dir}` with the same --spacing/--style/--angle-step/--n-max, "
           f"or pass --train-run RUN_DIR holding the policy's episodes in {definition['train_scene']}")  # fmt: skip
    try:
        record = json.loads(path.read_text())
    except FileNotFoundError:
        raise AnalysisError(f"no SS_train for agent {str(agent_dir)!r} ({path} is missing): {fix}") from None
    except (OSError, json.JSONDecodeError) as err:
        raise AnalysisError(f"cannot read {str(path)!r} ({err}): {fix}") from None
    theirs = record.get("definition", {})
    differ = sorted(k for k in definition if theirs.get(k) != definition[k])
    if differ:
        shown = {k: (theirs.get(k), definition[k]) for k in differ if not k.endswith("sha256") and k != "angles"}
        raise AnalysisError(f"{path} was computed with other settings ({', '.join(differ)}; file vs now: {shown}): "
                            f"{fix}")  # fmt: skip
    model = Path(agent_dir) / "model.pt"
    if model.exists() and record.get("model_sha256") != _file_sha256(model):
        raise AnalysisError(f"{path} was computed for other weights than {model} (retrained or reselected since): "
                            f"{fix}")  # fmt: skip
    return record


def _ss_train_run(agent: Path, kind: str, config: Any, m: _Matching, work: Path, episodes: int, seed: int,
                  workers: int, progress: bool) -> tuple[dict[str, Any], pd.Series, str]:  # fmt: skip
    """Runs the agent on fresh episodes of its training scene under ``work`` and matches their local maps."""
    scene = load_suite(config.suite).scene(config.scene).scene()
    suite_dir = write_suite(work / "suite", f"{config.scene}-ss-train", [scene], episodes_per_scene=episodes,
                            seed=seed)  # fmt: skip
    out = work / "run"
    run(RunConfig(suite=str(suite_dir), policy=f"{kind}:{agent}", out=out, workers=workers,
                  resume=(out / "manifest.json").exists()), progress=progress)  # fmt: skip
    logged = _logged(out)
    value = _group_ss(out, logged, m, str(logged["policy"].iloc[0]), config.scene)
    return value, read_run(out)["outcome"], load_suite(suite_dir).suite_hash


def agent_ss_train(
    agent_dir: str | Path,
    *,
    episodes: int = SS_TRAIN_EPISODES,
    seed: int = SS_TRAIN_SEED,
    spacing: float = 0.25,
    n_max: float | None = None,
    style: str = "outline",
    angles: Sequence[float] = LOCAL_ANGLES,
    coarse: CoarseSearch | None = None,
    max_maps: int | None = None,
    workers: int = 1,
    work_dir: str | Path | None = None,
    robot_radius: float = ROBOT_RADIUS,
    device: str = "cpu",
    progress: bool = True,
) -> dict[str, Any]:
    """Computes the agent's SS_train once and writes it to ``AGENT_DIR/ss_train.json`` (Eq. 15's subtrahend).

    The agent (``model.pt``) runs ``episodes`` validation episodes of its training scene, drawn afresh with
    ``seed`` (never the suite's fixed episodes, which are test episodes), logged to MCAP under ``work_dir``
    (resumable there; default a temporary folder, removed afterwards, so nothing large lands in the agent folder,
    which is what gets shipped and submitted); SS (Eq. 14) of their local maps against the
    training scene's global map, weighted by the agent's ``visits.npy``, is recorded under both degenerate rules
    with every setting it depends on, the episodes' hash, the weights' hash and the validation success rate.

    Returns:
        The record written.
    """
    agent = Path(agent_dir)
    config = load_config(agent)
    kind = "dqn" if isinstance(config, DQNConfig) else "td3"
    if getattr(config, "curriculum", None):  # only DQN trains on curricula
        raise AnalysisError(f"agent {str(agent)!r} trained on a curriculum, which has no single training scene; "
                            "compute SS_train from a run with --train-run")  # fmt: skip
    train_scene = f"{config.suite}/{config.scene}"
    # the episodes' seed draws the episodes; a --max-maps draw uses seed 0, as similarity_for_run's default
    m = _matching(train_scene, agent, spacing, n_max, style, angles, coarse, max_maps, 0, robot_radius, device)
    scratch = tempfile.TemporaryDirectory(prefix="scenebench-ss-train-") if work_dir is None else None
    with scratch or contextlib.nullcontext():
        work = Path(scratch.name if scratch else work_dir)
        value, outcomes, suite_hash = _ss_train_run(agent, kind, config, m, work, episodes, seed, workers, progress)
    record = {
        "format": 1, "definition": m.definition(), "score": {"opencv": value["opencv"], "skip": value["skip"]},
        "n_maps": value["n"], "n_constant": value["n_constant"], "episodes": episodes, "seed": seed,
        "episodes_hash": suite_hash, "validation_sr": success_rate(outcomes),
        "coarse": None if coarse is None else [coarse.step, coarse.keep], "max_maps": max_maps,
        "model_sha256": _file_sha256(agent / "model.pt"), "package_version": package_version(),
    }  # fmt: skip
    # one line per list of numbers (the 360 angles), so the file stays readable
    text = re.sub(r"\[([^\[\]{}\"]*)\]", lambda g: f"[{' '.join(g.group(1).split())}]", json.dumps(record, indent=2))
    write_atomic(agent / SS_TRAIN_FILE, text + "\n")
    return record


def similarity_for_run(
    run_dir: str | Path,
    train_scene: str = "paper12-v0/a",
    agent_dir: str | Path | None = None,
    spacing: float = 0.25,
    *,
    train_run: str | Path | None = None,
    n_max: float | None = None,
    style: str = "outline",
    degenerate: str = DEGENERATE_DEFAULT,
    angles: Sequence[float] = LOCAL_ANGLES,
    coarse: CoarseSearch | None = None,
    max_maps: int | None = None,
    seed: int = 0,
    robot_radius: float = ROBOT_RADIUS,
    device: str = "cpu",
    workers: int | None = None,
    progress: bool = True,
) -> pd.DataFrame:
    """SS_local, SS_train, SS_global, l1 and l2 per (policy, scene) of a run; writes ``RUN_DIR/similarity.parquet``.

    The run may be of any suite (the training scene's suite, another shipped suite, a split, a suite of your own).
    SS_train (Eq. 15) of each policy comes from, in this order: the run's own episodes in the training scene; the
    policy's episodes in the training scene in ``train_run``; for the agent of ``agent_dir``, the SS_train its
    folder ships (:func:`agent_ss_train`, checked to have the same settings). The ``ss_train_source`` column says
    which (``run``, ``train-run`` or ``agent-file``).

    Args:
        run_dir: Run folder (``scenebench run --out``), with MCAP logs.
        train_scene: ``SUITE/SCENE`` of the agent's training scene.
        agent_dir: Agent folder with ``visits.npy`` (Eq. 13 weights) and possibly ``ss_train.json``; None: unweighted.
        spacing: Distance travelled between sampled local maps, m.
        train_run: A run folder with the policies' episodes in the training scene (for SS_train).
        n_max: N_max of Eq. 13; default: the 95th percentile of the positive visit counts.
        style: Global obstacle map style, ``outline`` or ``filled``.
        degenerate: Which SS enters ``ss_test``, ``ss_train`` and ``ss_local``: ``skip`` (default: constant local maps,
            e.g. empty ones, are left out of the mean) or ``opencv`` (they score 1, OpenCV's rule). Both rules' SS_local
            are always in the table (``ss_local_skip``, ``ss_local_opencv``), with the constant share.
        angles: Rotations of Eq. 14, degrees.
        coarse: Opt-in approximate angle search (faster, can only under-estimate).
        max_maps: At most this many sampled maps per (policy, scene), drawn without replacement by
            ``numpy.random.default_rng(seed)`` (None: all).
        seed: Seed of that draw.
        robot_radius: Radius used to rebuild M_o (it does not enter M_o; kept for SensorFrame), m.
        device: Torch device of the matcher.
        workers: Processes that match the groups not in the cache yet, one group each at a time (default: the
            usable cores; 1: in this process). The values do not depend on it.
        progress: Show progress bars.

    Returns:
        One row per (policy, scene): ``suite``, ``policy``, ``scene``, ``train_scene``, ``degenerate``, ``ss_test``,
        ``ss_train``, ``ss_local``, ``ss_local_skip``, ``ss_local_opencv``, ``constant_share`` (share of the sampled
        local maps that are constant, e.g. empty: the scene's openness as the agent saw it), ``train_constant_share``,
        ``ss_global``, ``l1``, ``l2``, ``n_maps``, ``n_constant``, ``n_train_maps``, ``n_train_constant``,
        ``n_episodes``, ``ss_train_source``, ``weighted``, ``n_max``, ``spacing_m``. ``ss_local_skip`` is NaN for a
        group whose maps are all constant.

    Raises:
        AnalysisError: no MCAP logs, no SS_train for a policy (the message says what to run), bad parameters.
    """
    run = Path(run_dir)
    _check_degenerate(degenerate)
    suite = _manifest_suite(run)
    m = _matching(train_scene, agent_dir, spacing, n_max, style, angles, coarse, max_maps, seed, robot_radius, device)
    train_suite_name, train_id = _split_scene(train_scene)
    train_home = load_suite(train_suite_name)  # loads (so _matching has checked it); a name or a folder
    logged = _logged(run)
    groups = sorted({(str(p), str(s)) for p, s in zip(logged["policy"], logged["scene"], strict=True)})
    train_logged, train_groups = None, set()
    if train_run is not None:
        train_suite = _manifest_suite(Path(train_run))
        if not _same_suite(train_suite, train_home):
            raise AnalysisError(f"--train-run {str(train_run)!r} ran suite {train_suite.name}, the training scene "
                                f"is {train_scene}; give a run of that suite")  # fmt: skip
        train_logged = _logged(Path(train_run))
        train_groups = set(zip(train_logged["policy"].astype(str), train_logged["scene"].astype(str), strict=True))

    def train_source(policy: str) -> str:
        """Where SS_train of ``policy`` comes from (docstring order); decided before any matching, so that a
        missing SS_train fails at once instead of after the test groups."""
        if _same_suite(suite, train_home) and (policy, train_id) in groups:
            return "run"
        if (policy, train_id) in train_groups:
            return "train-run"
        if agent_dir is not None and _is_agent(policy, Path(agent_dir)):
            return "agent-file"
        hint = "`scenebench similarity ss-train AGENT_DIR` and --agent AGENT_DIR" if _agent_folder(policy) else ""
        raise AnalysisError(
            f"no SS_train for policy {policy}: run {str(run)!r} has no logged episodes of it in the training scene "
            f"{train_scene}; pass "
            f"--train-run RUN_DIR with them (e.g. `scenebench run --suite {m.train_scene.rpartition('/')[0]} --scenes "
            f"{train_id} --policy {policy} --out RUN_DIR`){' or ' + hint if hint else ''}"
        )

    policies = sorted({p for p, _ in groups})
    sources = {policy: train_source(policy) for policy in policies}
    agent_records = {
        p: read_ss_train_file(agent_dir, m.definition()) for p, src in sources.items() if src == "agent-file"
    }
    test_maps = {scene: suite.scene(scene).map() for scene in sorted({s for _, s in groups})}
    train_map = OccupancyMap(m.train_grid, m.resolution, (0.0, 0.0, 0.0))
    for scene, test_map in test_maps.items():  # SS_global, l1 and l2 compare pixels of the two maps
        try:
            same_resolution(train_map, test_map, f"scene {scene} of {suite.name} against {train_scene}")
        except MapFormatError as err:
            raise AnalysisError(str(err)) from None
    # Every group SS the table needs is matched up front, over the workers; the lookups below read the cache.
    jobs = [_group_files(run, logged, m, policy, scene) for policy, scene in groups]
    jobs += [
        _group_files(Path(train_run), train_logged, m, p, train_id) for p, src in sources.items() if src == "train-run"
    ]
    _fill_group_caches(m, jobs, _workers(workers), progress)

    def train_ss(policy: str) -> dict[str, Any]:
        if sources[policy] == "run":
            return _group_ss(run, logged, m, policy, train_id)
        if sources[policy] == "train-run":
            return _group_ss(Path(train_run), train_logged, m, policy, train_id)
        record = agent_records[policy]
        return {**record["score"], "n": record["n_maps"], "n_constant": record["n_constant"]}

    train_of = {policy: (train_ss(policy), sources[policy]) for policy in policies}
    cache = run / "cache" / "similarity"
    train_grid = m.train_grid
    rows = []
    for policy, scene in groups:
        test = _group_ss(run, logged, m, policy, scene)
        train, source = train_of[policy]
        test_grid = np.asarray(test_maps[scene].grid)
        glob = _cached(cache, _digest("global", CACHE_VERSION, train_grid, test_grid),
                       lambda g=test_grid: {"score": ss_global(train_grid, g, angles=GLOBAL_ANGLES, device=device,
                                                               progress=False).score})  # fmt: skip
        same = test_grid.shape == train_grid.shape
        local = {rule: test[rule] - train[rule] for rule in DEGENERATE_RULES}
        rows.append({"suite": suite.name, "policy": policy, "scene": scene, "train_scene": str(train_scene),
                     "degenerate": degenerate, "ss_test": test[degenerate], "ss_train": train[degenerate],
                     "ss_local": local[degenerate], "ss_local_skip": local["skip"],
                     "ss_local_opencv": local["opencv"], "constant_share": test["n_constant"] / test["n"],
                     "train_constant_share": train["n_constant"] / train["n"], "ss_global": glob["score"],
                     "l1": l1_norm(train_grid, test_grid) if same else math.nan,
                     "l2": l2_norm(train_grid, test_grid) if same else math.nan, "n_maps": test["n"],
                     "n_constant": test["n_constant"], "n_train_maps": train["n"],
                     "n_train_constant": train["n_constant"], "n_episodes": test["episodes"],
                     "ss_train_source": source, "weighted": m.weights is not None,
                     "n_max": math.nan if m.n_max is None else m.n_max, "spacing_m": float(spacing)})  # fmt: skip
    table = pd.DataFrame(rows)
    table.to_parquet(run / "similarity.parquet", index=False)
    return table


def complexity_for_run(run_dir: str | Path, robot_radius: float = ROBOT_RADIUS) -> pd.DataFrame:
    """Complexity measures (:mod:`metrics.complexity`) per scene of a run, over the episodes it ran: the project's
    own variants and BARN's five exactly (``barn_*``, in cells, on BARN's c-space with the robot radius rounded up to
    whole cells, along BARN's A* path of each episode).

    Start and goal cells are the pixels holding the episodes' (x, y) (DESIGN.md section 2), as for the runner's
    optimal length; the inflated grid uses ``robot_radius`` (m) like the runner.
    """
    run = Path(run_dir)
    episodes = read_run(run)
    suite = _manifest_suite(run)
    rows = []
    for scene in sorted(episodes["scene"].unique()):
        occ = suite.scene(scene).map()
        grid, res = np.asarray(occ.grid), float(occ.resolution)
        fixed = suite.scene(scene).episodes()
        used = sorted(set(int(e) for e in episodes.loc[episodes["scene"] == scene, "episode"]))
        starts = [occ.world_to_cell(*fixed[e].start[:2]) for e in used]
        goals = [occ.world_to_cell(*fixed[e].goal) for e in used]
        values = scene_complexity(grid, inflate(grid, robot_radius, res), starts, goals, resolution=res)
        barn_file = suite.scene(scene).path / "barn.json"
        if barn_file.exists():  # a BARN world (barn-v0): BARN's own grid and path, as BARN rates its worlds
            barn = _barn_world_measures(barn_file)
        else:
            rho = math.ceil(robot_radius / res - 1e-9)  # BARN's footprint reaches rho whole cells beyond the centre
            barn = scene_barn_measures(grid, starts, goals, rho)
        rows.append({"suite": suite.name, "scene": scene, **values, **barn})
    return pd.DataFrame(rows)


BARN_JACKAL_RADIUS_CELLS = 2
"""BARN's ``jackal_radius`` in its 0.15 m cells (``metrics.barn``)."""


def _barn_world_measures(path: Path) -> dict[str, float]:
    """BARN's five measures of a BARN world from its ``barn.json``: BARN's path on the c-space of BARN's 30 x 30 grid
    with BARN's Jackal radius of 2 cells (``metrics.barn``)."""
    try:
        info = json.loads(path.read_text())
        grid = np.array([[int(v) for v in row] for row in info["grid"]], dtype=np.uint8)
        cells = np.asarray(info["path"], dtype=np.int64)
    except (OSError, ValueError, KeyError, TypeError) as err:
        raise AnalysisError(f"{str(path)!r} is missing or corrupt ({err}); rebuild the suite") from None
    values = barn_measures(barn_c_space(grid, BARN_JACKAL_RADIUS_CELLS), cells)
    return {**{f"barn_{k}": float(v) for k, v in values.items()}, "barn_n_paths": 1.0}


def fit_runs(
    run_dirs: Iterable[str | Path],
    similarity: str | Path | None = None,
    out: str | Path = "report",
    *,
    seed: int = 0,
    n_boot: int = 1000,
    bins: int = 9,
    robot_radius: float = ROBOT_RADIUS,
    degenerate: str = DEGENERATE_DEFAULT,
) -> Path:
    """Gathers runs, their similarity and complexity, fits SR against them and writes the report.

    Args:
        run_dirs: Run folders (their episodes are pooled).
        similarity: A similarity table (Parquet or CSV); default: each run's ``similarity.parquet``.
        out: Report folder (``report.html``, PNGs, ``tables/``).
        seed: Bootstrap seed.
        n_boot: Bootstrap resamples.
        bins: Bins of the binned view.
        robot_radius: Robot radius of the complexity measures, m.
        degenerate: Which SS_local to fit, ``skip`` (constant local maps left out, the default) or ``opencv``; a
            table written by ``similarity run`` holds both (``ss_local_skip``, ``ss_local_opencv``).

    Returns:
        Path of ``report.html``.
    """
    runs = [Path(r) for r in run_dirs]
    if not runs:
        raise AnalysisError("give at least one RUN_DIR")
    episodes = pd.concat([read_run(r) for r in runs], ignore_index=True)
    if similarity is not None:
        path = Path(similarity)
        if not path.exists():
            raise AnalysisError(f"--similarity {str(path)!r} does not exist")
        sim = pd.read_csv(path) if path.suffix == ".csv" else pd.read_parquet(path)
    else:
        missing = [str(r) for r in runs if not (r / "similarity.parquet").exists()]
        if missing:
            raise AnalysisError(
                f"no similarity.parquet in {missing}; run `scenebench similarity run RUN_DIR --train-scene SUITE/SCENE`"
                " for each, or pass --similarity FILE"
            )
        sim = pd.concat([pd.read_parquet(r / "similarity.parquet") for r in runs], ignore_index=True)
    _check_degenerate(degenerate)
    column = f"ss_local_{degenerate}"
    if column in sim:
        sim = sim.assign(ss_local=sim[column], degenerate=degenerate)
    elif "n_constant" in sim:  # written by an older `similarity run`, whose ss_local used OpenCV's rule only
        raise AnalysisError(f"the similarity table has no {column!r} column (written by an older scenebench); rerun "
                            "`scenebench similarity run RUN_DIR --train-scene SUITE/SCENE`")  # fmt: skip
    cx = pd.concat([complexity_for_run(r, robot_radius) for r in runs], ignore_index=True)
    cx = cx.groupby("scene", as_index=False).first()
    tables = build_tables(episodes, sim, cx, seed=seed, n_boot=n_boot, bins=bins)
    return write_report(tables, out, title=f"scenebench fit: {', '.join(r.name for r in runs)}")
