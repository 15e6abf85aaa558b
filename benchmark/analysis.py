"""Similarity and complexity over benchmark runs, and the fit report of SR against them.

:func:`similarity_for_run` turns a run folder into one row per (policy, scene):

* ``ss_test``: SS (paper Eq. 14) of the local obstacle maps M_o collected along the policy's episodes in that scene,
  one every ``spacing`` metres travelled (step 0, then the first step at or past each multiple of ``spacing`` of
  the cumulative distance between logged poses), against the global obstacle map of the training scene
  (:func:`metrics.similarity.global_obstacle_map`, outline style by default).
* ``ss_train``: the same for the same policy's episodes in the training scene (the run must include it).
* ``ss_local = ss_test - ss_train`` (Eq. 15); ``ss_global`` of the scene's map against the training map
  (Eqs. 16-17); ``l1`` and ``l2`` of the two maps' difference (the paper's Discussion baselines).

M_o comes from the episode's MCAP file: the logged local map's obstacle layer where the step has one, else it is
rebuilt from that step's logged scan with :meth:`benchmark.observations.local_map.LocalMap.obstacle_map`, which
is identical by construction (the env builds the logged map from the same scan with the same LocalMap; the goal
and velocity only enter M_p and M_g). Weights (Eq. 13) come from ``AGENT_DIR/visits.npy`` when an agent folder
is given, with ``N_max`` defaulting to the 95th percentile of the positive visit counts (Eq. 13 leaves N_max open;
a percentile makes the default independent of how long the agent trained).

Caching: each (policy, scene) SS, and each SS_global, is stored under ``RUN_DIR/cache/similarity/`` by a
SHA-256 over the bytes of its episodes' MCAP files, the training map, the weights and every parameter, so a
second call reads JSON instead of matching, and new or changed episodes recompute only their own group.
"""

from __future__ import annotations

import hashlib
import json
import math
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
from tqdm import tqdm

from benchmark.errors import BenchmarkError
from benchmark.log import read_episode
from benchmark.observations.base import SensorFrame
from benchmark.observations.local_map import LocalMap
from benchmark.results import read_journal, to_frame
from metrics.complexity import scene_complexity
from metrics.report import build_tables, write_report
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
from scenegen.navigability import inflate
from scenegen.suites import Suite, load_suite

__all__ = [
    "AnalysisError",
    "complexity_for_run",
    "fit_runs",
    "local_obstacle_maps",
    "read_run",
    "sample_steps",
    "similarity_for_run",
]

CACHE_VERSION = 1
"""Bumped whenever the cached numbers would change for the same inputs."""
N_MAX_PERCENTILE = 95.0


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


def local_obstacle_maps(path: str | Path, spacing: float = 0.25, robot_radius: float = 0.15) -> np.ndarray:
    """M_o of one episode log sampled every ``spacing`` m (module docstring); (N, H, W) uint8, 1 = obstacle.

    Logged maps are used where the sampled step has one (channel 0 of a (C, H, W) map); other steps are rebuilt
    from their scan by :class:`LocalMap` at the log's local-map resolution and the logged maps' size (60 x 60 by
    default).
    """
    log = read_episode(path)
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


def _cached(cache: Path, key: str, compute) -> dict[str, Any]:
    path = cache / f"{key}.json"
    if path.exists():
        return json.loads(path.read_text())
    value = compute()
    cache.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(".tmp")
    tmp.write_text(json.dumps(value))
    tmp.replace(path)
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


def similarity_for_run(
    run_dir: str | Path,
    train_scene: str = "paper12-v0/a",
    agent_dir: str | Path | None = None,
    spacing: float = 0.25,
    *,
    n_max: float | None = None,
    style: str = "outline",
    degenerate: str = "opencv",
    angles: Sequence[float] = LOCAL_ANGLES,
    coarse: CoarseSearch | None = None,
    max_maps: int | None = None,
    seed: int = 0,
    robot_radius: float = 0.15,
    device: str = "cpu",
    progress: bool = True,
) -> pd.DataFrame:
    """SS_local, SS_train, SS_global, l1 and l2 per (policy, scene) of a run; writes ``RUN_DIR/similarity.parquet``.

    Args:
        run_dir: Run folder (``scenebench run --out``), with MCAP logs.
        train_scene: ``SUITE/SCENE`` of the agent's training scene; the run must include it.
        agent_dir: Agent folder with ``visits.npy`` (Eq. 13 weights); None: unweighted.
        spacing: Distance travelled between sampled local maps, m.
        n_max: N_max of Eq. 13; default: the 95th percentile of the positive visit counts.
        style: Global obstacle map style, ``outline`` or ``filled``.
        degenerate: ``opencv`` (constant maps score 1) or ``skip`` (left out), see :func:`metrics.similarity.ss_score`.
        angles: Rotations of Eq. 14, degrees.
        coarse: Opt-in approximate angle search (faster, can only under-estimate).
        max_maps: At most this many sampled maps per (policy, scene), drawn without replacement by
            ``numpy.random.default_rng(seed)`` (None: all).
        seed: Seed of that draw.
        robot_radius: Radius used to rebuild M_o (it does not enter M_o; kept for SensorFrame), m.
        device: Torch device of the matcher.
        progress: Show progress bars.

    Returns:
        One row per (policy, scene): ``suite``, ``policy``, ``scene``, ``train_scene``, ``ss_test``, ``ss_train``,
        ``ss_local``, ``ss_global``, ``l1``, ``l2``, ``n_maps``, ``n_constant``, ``n_train_maps``,
        ``n_train_constant``, ``n_episodes``, ``weighted``, ``n_max``, ``spacing_m``.

    Raises:
        AnalysisError: no MCAP logs, no episodes of a policy in the training scene, bad parameters.
    """
    run = Path(run_dir)
    episodes = read_run(run)
    train_suite, train_id = _split_scene(train_scene)
    suite = _manifest_suite(run)
    if suite.name != train_suite:
        raise AnalysisError(
            f"run {str(run)!r} ran suite {suite.name}, the training scene is in {train_suite}; SS_train needs the "
            f"policy's episodes in {train_scene}, so run that suite"
        )
    if max_maps is not None and max_maps < 1:
        raise AnalysisError(f"max_maps {max_maps} must be >= 1 or None")
    train_grid = np.asarray(suite.scene(train_id).map().grid)
    image = global_obstacle_map(train_grid, style=style)
    weights, n_max_used = _weights(agent_dir, train_grid.shape, n_max)
    params = {"v": CACHE_VERSION, "spacing": spacing, "style": style, "degenerate": degenerate,
              "angles": list(map(float, angles)), "coarse": None if coarse is None else [coarse.step, coarse.keep],
              "max_maps": max_maps, "seed": seed}  # fmt: skip
    base_key = _digest(params, image, weights if weights is not None else "unweighted")
    cache = run / "cache" / "similarity"
    logged = episodes[episodes["mcap"].fillna("").astype(str) != ""]
    if logged.empty:
        raise AnalysisError(f"run {str(run)!r} has no MCAP logs; rerun it with MCAP logging on (the default)")

    def group_ss(policy: str, scene: str) -> dict[str, Any]:
        rows = logged[(logged["policy"] == policy) & (logged["scene"] == scene)].sort_values("episode")
        files = [run / p for p in rows["mcap"]]
        key = _digest(base_key, policy, scene, *files)

        def compute() -> dict[str, Any]:
            maps = np.concatenate([local_obstacle_maps(f, spacing, robot_radius) for f in files])
            if max_maps is not None and len(maps) > max_maps:
                pick = np.sort(np.random.default_rng(seed).choice(len(maps), max_maps, replace=False))
                maps = maps[pick]
            res = ss_score(image, maps, weights, angles, degenerate=degenerate, coarse=coarse, device=device,
                           progress=False)  # fmt: skip
            return {"score": res.score, "n": res.n_templates, "n_constant": res.n_constant, "episodes": len(files)}

        return _cached(cache, key, compute)

    groups = sorted({(str(p), str(s)) for p, s in zip(logged["policy"], logged["scene"], strict=True)})
    train_of: dict[str, dict[str, Any]] = {}
    for policy in sorted({p for p, _ in groups}):
        if (policy, train_id) not in groups:
            raise AnalysisError(
                f"run {str(run)!r} has no logged episodes of policy {policy} in the training scene {train_scene}; "
                f"SS_train needs them: run that scene too (e.g. `scenebench run --scenes {train_id},...`)"
            )
    rows = []
    for policy, scene in tqdm(groups, desc="similarity", unit="group", disable=not progress):
        if policy not in train_of:
            train_of[policy] = group_ss(policy, train_id)
        test = group_ss(policy, scene)
        test_grid = np.asarray(suite.scene(scene).map().grid)
        glob = _cached(cache, _digest("global", CACHE_VERSION, train_grid, test_grid),
                       lambda g=test_grid: {"score": ss_global(train_grid, g, angles=GLOBAL_ANGLES, device=device,
                                                               progress=False).score})  # fmt: skip
        same = test_grid.shape == train_grid.shape
        train = train_of[policy]
        rows.append({"suite": suite.name, "policy": policy, "scene": scene, "train_scene": str(train_scene),
                     "ss_test": test["score"], "ss_train": train["score"], "ss_local": test["score"] - train["score"],
                     "ss_global": glob["score"], "l1": l1_norm(train_grid, test_grid) if same else math.nan,
                     "l2": l2_norm(train_grid, test_grid) if same else math.nan, "n_maps": test["n"],
                     "n_constant": test["n_constant"], "n_train_maps": train["n"],
                     "n_train_constant": train["n_constant"], "n_episodes": test["episodes"],
                     "weighted": weights is not None, "n_max": math.nan if n_max_used is None else n_max_used,
                     "spacing_m": float(spacing)})  # fmt: skip
    table = pd.DataFrame(rows)
    table.to_parquet(run / "similarity.parquet", index=False)
    return table


def complexity_for_run(run_dir: str | Path, robot_radius: float = 0.15) -> pd.DataFrame:
    """Complexity measures (:mod:`metrics.complexity`) per scene of a run, over the episodes it ran.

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
        h = grid.shape[0] * res

        def cell(x: float, y: float, shape=grid.shape, h=h, res=res) -> tuple[int, int]:
            return (min(int((h - y) / res), shape[0] - 1), min(int(x / res), shape[1] - 1))

        starts = [cell(*fixed[e].start[:2]) for e in used]
        goals = [cell(*fixed[e].goal) for e in used]
        values = scene_complexity(grid, inflate(grid, robot_radius, res), starts, goals, resolution=res)
        rows.append({"suite": suite.name, "scene": scene, **values})
    return pd.DataFrame(rows)


def fit_runs(
    run_dirs: Iterable[str | Path],
    similarity: str | Path | None = None,
    out: str | Path = "report",
    *,
    seed: int = 0,
    n_boot: int = 1000,
    bins: int = 9,
    robot_radius: float = 0.15,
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
    cx = pd.concat([complexity_for_run(r, robot_radius) for r in runs], ignore_index=True)
    cx = cx.groupby("scene", as_index=False).first()
    tables = build_tables(episodes, sim, cx, seed=seed, n_boot=n_boot, bins=bins)
    return write_report(tables, out, title=f"scenebench fit: {', '.join(r.name for r in runs)}")
