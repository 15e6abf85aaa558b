"""Curricula of training scenes ordered by similarity and complexity, cover sets, and scenes made to a similarity.

The paper shows an agent fails where test scenes are dissimilar to what it trained on (SS_global, Eqs. 16-17);
the same metric chooses and orders training scenes so that a test distribution is covered.

* :func:`build_curriculum` orders a pool of scenes from most to least similar to a reference (SS_global of the
  pool scene's windows against the reference map), by a complexity measure (easiest first), or by a mix (the mean
  of the two rank positions, ties by similarity), and cuts the order into stages of near-equal size.
* :func:`cover` picks K training scenes that maximise the mean (or worst-case) best SS_global of the test scenes
  to the chosen set: greedy facility location, which for the mean objective is within (1 - 1/e) of the optimum
  (the objective is monotone submodular), and compares it with random choices of K.
* :func:`generate_to_similarity` searches a family's difficulty presets and seeds, with a bounded budget, for
  scenes whose SS_global to a reference lies in a band.

SS_global values are cached by the content hashes of the two maps and the matcher's parameters
(:class:`SimilarityCache`), so repeated curricula over one pool are near-instant.

``curriculum.json`` (format ``scenebench-curriculum``, version 1)::

    {"format": "scenebench-curriculum", "version": 1,
     "reference": "paper12-v0/a", "order": "similarity" | "complexity" | "mixed",
     "params": {"stages": K, "window": 60, "stride": 20, "angle_step": 10, "complexity": "<measure>"},
     "stages": [{"stage": 0, "scenes": [{"id": "train-003", "suite": "procedural-v0", "path": "...",
                                          "ss_global": 0.71, "complexity": 0.12, "rank": 0}, ...]}, ...]}

Why one module of ~480 lines: ordering, cover sets and generation to a similarity all rank pool scenes by the same
SS_global values (:class:`SimilarityCache`, :func:`similarity_to`); the three are small once that is shared.
"""

from __future__ import annotations

import hashlib
import json
import os
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Literal

import numpy as np
from tqdm import tqdm

from metrics.similarity import ss_global_many
from metrics.state_dirs import cache_dir
from scenegen.errors import SceneGenerationError, ScenegenError
from scenegen.export import export_scene, load_grid
from scenegen.families import generate_scene, get_family
from scenegen.navigability import ROBOT_RADIUS, navigability
from scenegen.raster import rasterize
from scenegen.suites import PROCEDURAL_LEVELS, load_suite

__all__ = [
    "COMPLEXITY_MEASURES",
    "CURRICULUM_FORMAT",
    "CoverResult",
    "CurriculumSchedule",
    "PoolScene",
    "SimilarityCache",
    "build_curriculum",
    "cover",
    "generate_to_similarity",
    "load_curriculum",
    "resolve_pool",
    "resolve_scene",
]

CURRICULUM_FORMAT = ("scenebench-curriculum", 1)


@dataclass(frozen=True)
class PoolScene:
    """A candidate scene: where it lives and its occupancy grid.

    Attributes:
        id: Scene id.
        path: Scene folder.
        suite: Suite name, or "" for a loose folder.
        grid: (H, W) uint8 occupancy grid, 1 = obstacle.
    """

    id: str
    path: Path
    suite: str
    grid: np.ndarray = field(repr=False)

    @property
    def key(self) -> str:
        """Content hash of the grid (shape and bytes)."""
        return grid_hash(self.grid)


def grid_hash(grid: np.ndarray) -> str:
    """SHA-256 (16 hex) of a grid's shape and bytes."""
    arr = np.ascontiguousarray(grid, dtype=np.uint8)
    return hashlib.sha256(f"{arr.shape}".encode() + arr.tobytes()).hexdigest()[:16]


def resolve_scene(ref: str, suite_root: str | os.PathLike[str] | None = None) -> PoolScene:
    """``SUITE/SCENE`` (``paper12-v0/a``), a scene folder, a ``scene.json`` or a map_server YAML."""
    path = Path(ref)
    if path.exists():
        folder = path if path.is_dir() else path.parent
        return PoolScene(folder.name if path.is_dir() else path.stem, folder, "", load_grid(path))
    suite_name, sep, scene_id = ref.rpartition("/")
    if not sep:
        raise ScenegenError(f"reference {ref!r} is neither SUITE/SCENE (e.g. paper12-v0/a) nor an existing path")
    entry = load_suite(suite_name, suite_root).scene(scene_id)
    return PoolScene(scene_id, entry.path, suite_name, np.asarray(entry.map().grid))


def resolve_pool(spec: str, suite_root: str | os.PathLike[str] | None = None) -> list[PoolScene]:
    """Scenes of ``SUITE``, ``SUITE:SPLIT`` (``procedural-v0:train``) or of a folder of scene folders."""
    path = Path(spec)
    if path.is_dir() and not (path / "suite.json").exists():
        folders = sorted(p for p in path.iterdir() if (p / "map.yaml").exists() or (p / "scene.json").exists())
        if not folders:
            raise ScenegenError(f"{spec!r} holds no scene folders (with map.yaml or scene.json)")
        return [PoolScene(p.name, p, "", load_grid(p)) for p in folders]
    name, _, split = spec.partition(":")
    suite = load_suite(name, suite_root)
    entries = suite.split(split) if split else suite.scenes
    return [PoolScene(e.id, e.path, suite.name, np.asarray(e.map().grid)) for e in entries]


class SimilarityCache:
    """SS_global values on disk, keyed by (train map hash, test map hash, window, stride, angle step).

    One JSON object per line (append-only, so concurrent writers at worst repeat work); the default file is
    ``ss_global.jsonl`` in :func:`metrics.state_dirs.cache_dir` (``$SCENEBENCH_HOME/cache`` when set, else
    ``$XDG_CACHE_HOME/scenebench``, ``~/.cache/scenebench``).
    """

    def __init__(self, path: str | os.PathLike[str] | None = None) -> None:
        self.path = Path(path) if path is not None else cache_dir() / "ss_global.jsonl"
        self._values: dict[str, float] = {}
        if self.path.exists():
            for line in self.path.read_text().splitlines():
                try:
                    item = json.loads(line)
                    self._values[item["key"]] = float(item["ss_global"])
                except (json.JSONDecodeError, KeyError, TypeError, ValueError):
                    continue  # a torn line of an interrupted run
        self.hits = self.misses = 0

    def ss_global(self, train: np.ndarray, test: np.ndarray, window: int = 60, stride: int = 20, angle_step: int = 10):
        """SS_global(train, test) (Eqs. 16-17), from the cache when known."""
        return self.ss_global_many(train, [test], window, stride, angle_step)[0]

    def ss_global_many(self, train: np.ndarray, tests: Sequence[np.ndarray], window: int = 60, stride: int = 20,
                       angle_step: int = 10) -> list[float]:  # fmt: skip
        """SS_global(train, test) for each of ``tests``: the known ones from the cache, the others in one matching
        pass (:func:`metrics.similarity.ss_global_many`), appended to the cache together."""
        train_key = grid_hash(train)
        keys = [f"{train_key}:{grid_hash(t)}:{window}:{stride}:{angle_step}" for t in tests]
        missing = sorted({k: i for i, k in enumerate(keys) if k not in self._values}.values())
        self.hits += len(keys) - len(missing)
        self.misses += len(missing)
        if missing:
            results = ss_global_many(train, [tests[i] for i in missing], window=window, stride=stride,
                                     angles=range(angle_step, 361, angle_step))  # fmt: skip
            lines = []
            for i, result in zip(missing, results, strict=True):
                self._values[keys[i]] = float(result.score)
                lines.append(json.dumps({"key": keys[i], "ss_global": float(result.score)}) + "\n")
            try:
                self.path.parent.mkdir(parents=True, exist_ok=True)
                with open(self.path, "a") as fh:
                    fh.write("".join(lines))
            except OSError:
                pass  # a read-only cache only costs recomputation
        return [self._values[k] for k in keys]


def blocked_share(scene: PoolScene, robot_radius: float = ROBOT_RADIUS) -> float:
    """Share of the scene the robot's centre cannot reach: 1 - |main navigable region| / |grid| (higher = harder)."""
    nav = navigability(scene.grid, robot_radius)
    return 1.0 - float(nav.region.sum()) / scene.grid.size


COMPLEXITY_MEASURES: dict[str, Callable[[PoolScene], float]] = {"blocked_share": blocked_share}
"""Complexity measures by name for ``--complexity``; higher means harder."""


def similarity_to(
    reference: PoolScene, pool: Sequence[PoolScene], cache: SimilarityCache, progress: bool = False, **params: int
) -> np.ndarray:
    """(N,) SS_global of each pool scene against the reference (the reference is M_train, the scene M_test)."""
    # One matching pass per batch of scenes (the reference's statistics and the matcher shared); batches keep the
    # progress bar moving and a killed run's finished batches in the cache.
    batch = 25
    values: list[float] = []
    for start in tqdm(range(0, len(pool), batch), desc="SS_global", unit="batch", disable=not progress):
        values += cache.ss_global_many(reference.grid, [p.grid for p in pool[start : start + batch]], **params)
    return np.array(values)


def build_curriculum(
    pool: Sequence[PoolScene],
    reference: PoolScene,
    order: Literal["similarity", "complexity", "mixed"] = "similarity",
    stages: int = 3,
    complexity: Callable[[PoolScene], float] | None = None,
    complexity_name: str = "",
    cache: SimilarityCache | None = None,
    window: int = 60,
    stride: int = 20,
    angle_step: int = 10,
    progress: bool = False,
    reference_first: bool = False,
) -> dict[str, Any]:
    """A curriculum as the ``curriculum.json`` object (see the module docstring).

    Args:
        pool: Candidate training scenes.
        reference: The scene the order refers to (e.g. the target test scene).
        order: ``similarity`` (SS_global descending: most similar first), ``complexity`` (ascending: simplest
            first), or ``mixed`` (mean of the two rank positions, ascending; ties broken by similarity).
        stages: Number of stages (contiguous, near-equal chunks of the order).
        complexity: Scene -> complexity value (higher = harder); needed for ``complexity`` and ``mixed``.
        complexity_name: Name of the measure, recorded in the file.
        cache: SS_global cache (default: the user cache file).
        reference_first: Put the reference scene alone in a first stage (``rank`` -1) before the ``stages`` stages
            of the ordered pool: a curriculum that starts in the scene the agent is meant for, then widens.
    """
    if order not in ("similarity", "complexity", "mixed"):
        raise ScenegenError(f"--order {order!r} is unknown; use similarity, complexity or mixed")
    if not 1 <= stages <= len(pool):
        raise ScenegenError(f"--stages {stages} must be between 1 and the pool size {len(pool)}")
    if order != "similarity" and complexity is None:
        raise ScenegenError(f"order {order!r} needs a complexity measure")
    cache = cache or SimilarityCache()
    sims = similarity_to(reference, pool, cache, progress, window=window, stride=stride, angle_step=angle_step)
    comps = np.array([complexity(p) for p in pool]) if complexity is not None else np.full(len(pool), np.nan)
    sim_rank = np.argsort(np.argsort(-sims, kind="stable"), kind="stable")
    if order == "similarity":
        ordered = np.argsort(-sims, kind="stable")
    elif order == "complexity":
        ordered = np.argsort(comps, kind="stable")
    else:
        comp_rank = np.argsort(np.argsort(comps, kind="stable"), kind="stable")
        ordered = np.lexsort((sim_rank, (sim_rank + comp_rank) / 2.0))
    out_stages = []
    if reference_first:
        own = similarity_to(reference, [reference], cache, window=window, stride=stride, angle_step=angle_step)
        out_stages.append({"stage": 0, "scenes": [{
            "id": reference.id, "suite": reference.suite, "path": str(reference.path), "ss_global": float(own[0]),
            "complexity": None if complexity is None else float(complexity(reference)), "rank": -1}]})  # fmt: skip
    for k, chunk in enumerate(np.array_split(ordered, stages), start=len(out_stages)):
        out_stages.append(
            {
                "stage": k,
                "scenes": [
                    {
                        "id": pool[i].id,
                        "suite": pool[i].suite,
                        "path": str(pool[i].path),
                        "ss_global": float(sims[i]),
                        "complexity": None if np.isnan(comps[i]) else float(comps[i]),
                        "rank": int(np.flatnonzero(ordered == i)[0]),
                    }
                    for i in chunk
                ],
            }
        )
    return {
        "format": CURRICULUM_FORMAT[0],
        "version": CURRICULUM_FORMAT[1],
        "reference": f"{reference.suite}/{reference.id}" if reference.suite else str(reference.path),
        "order": order,
        "params": {
            "stages": stages,
            "window": window,
            "stride": stride,
            "angle_step": angle_step,
            "complexity": complexity_name or None,
            "reference_first": reference_first,
        },
        "stages": out_stages,
    }


def load_curriculum(path: str | os.PathLike[str]) -> dict[str, Any]:
    """Reads and checks a ``curriculum.json``; ScenegenError naming the problem otherwise."""
    try:
        data = json.loads(Path(path).read_text())
    except (OSError, json.JSONDecodeError) as err:
        raise ScenegenError(
            f"cannot read curriculum {str(path)!r} ({err}); build one with `scenebench curriculum`"
        ) from None
    if not isinstance(data, dict) or (data.get("format"), data.get("version")) != CURRICULUM_FORMAT:
        raise ScenegenError(f"{path} is not a {CURRICULUM_FORMAT[0]} v{CURRICULUM_FORMAT[1]} file")
    stages = data.get("stages")
    if not isinstance(stages, list) or not stages or not all(isinstance(s, dict) and s.get("scenes") for s in stages):
        raise ScenegenError(f"{path} has an empty stage; every stage needs at least one scene")
    return data


@dataclass(frozen=True)
class CoverResult:
    """Result of :func:`cover`.

    Attributes:
        chosen: Indices of the chosen pool scenes, in the order greedy picked them.
        coverage: Objective value of the chosen set (mean or worst best-SS_global over the test scenes).
        random_mean: Mean objective of ``random_draws`` random choices of the same size.
        random_best: Best objective among the random choices.
        matrix: (pool, test) SS_global matrix.
    """

    chosen: tuple[int, ...]
    coverage: float
    random_mean: float
    random_best: float
    matrix: np.ndarray = field(repr=False)


def cover_objective(matrix: np.ndarray, chosen: Iterable[int], objective: str = "mean") -> float:
    """Mean (or min) over test scenes of the best SS_global to any chosen training scene."""
    best = matrix[list(chosen)].max(axis=0)
    return float(best.mean() if objective == "mean" else best.min())


def greedy_cover(matrix: np.ndarray, budget: int, objective: Literal["mean", "worst"] = "mean") -> list[int]:
    """Greedy facility location on a (pool, test) similarity matrix: add the scene that raises the objective most.

    The worst-case objective is flat until every test scene is covered, so its ties are broken by the mean.
    """
    chosen: list[int] = []
    for _ in range(budget):
        candidates = [i for i in range(matrix.shape[0]) if i not in chosen]
        gains = [
            (cover_objective(matrix, [*chosen, i], objective), cover_objective(matrix, [*chosen, i], "mean"))
            for i in candidates
        ]
        chosen.append(candidates[max(range(len(candidates)), key=lambda k: gains[k])])
    return chosen


def cover(
    pool: Sequence[PoolScene],
    tests: Sequence[PoolScene],
    budget: int,
    objective: Literal["mean", "worst"] = "mean",
    cache: SimilarityCache | None = None,
    random_draws: int = 200,
    seed: int = 0,
    progress: bool = False,
    **params: int,
) -> CoverResult:
    """K training scenes from ``pool`` that best cover ``tests`` (greedy facility location), against random sets."""
    if not 1 <= budget <= len(pool):
        raise ScenegenError(f"--budget {budget} must be between 1 and the pool size {len(pool)}")
    if objective not in ("mean", "worst"):
        raise ScenegenError(f"objective {objective!r} is unknown; use mean or worst")
    cache = cache or SimilarityCache()
    # One matching pass per pool scene: all test maps' windows against it (its statistics and matcher shared).
    matrix = np.array(
        [
            cache.ss_global_many(p.grid, [t.grid for t in tests], **params)
            for p in tqdm(pool, desc="SS_global matrix", unit="scene", disable=not progress)
        ]
    )
    chosen = greedy_cover(matrix, budget, objective)
    rng = np.random.default_rng(seed)
    draws = [
        cover_objective(matrix, rng.choice(len(pool), budget, replace=False), objective) for _ in range(random_draws)
    ]
    return CoverResult(
        tuple(chosen), cover_objective(matrix, chosen, objective), float(np.mean(draws)), float(np.max(draws)), matrix
    )


def generate_to_similarity(
    family: str,
    reference: PoolScene,
    band: tuple[float, float],
    count: int,
    out: Path,
    seed: int = 0,
    budget: int = 200,
    cache: SimilarityCache | None = None,
    presets: Sequence[Mapping[str, Any]] | None = None,
    progress: bool = True,
) -> tuple[list[Path], dict[str, Any]]:
    """Scenes of ``family`` whose SS_global to ``reference`` lies in ``band`` = (lo, hi).

    The search draws seeds ``seed, seed + 1, ...`` and cycles through the family's difficulty presets (those of
    ``procedural-v0`` unless given); after one round it tries presets in order of how close their mean SS_global
    came to the band's centre. At most ``budget`` scenes are generated.

    Returns:
        (folders of the accepted scenes, report with tries, accepted, acceptance_rate and per-preset means).

    Raises:
        SceneGenerationError: fewer than ``count`` scenes in the band within the budget (the closest values seen
            are named).
    """
    lo, hi = band
    if not 0 <= lo <= hi <= 1:
        raise ScenegenError(f"--target-similarity {lo}:{hi} must satisfy 0 <= LO <= HI <= 1")
    fam = get_family(family)
    presets = list(presets) if presets is not None else list(PROCEDURAL_LEVELS.get(fam.id, ({},)))
    cache = cache or SimilarityCache()
    seen: dict[int, list[float]] = {i: [] for i in range(len(presets))}
    accepted: list[Path] = []
    closest: list[float] = []
    tries = 0
    s = seed
    with tqdm(total=count, desc=f"targeting {lo}:{hi}", unit="scene", disable=not progress) as bar:
        while len(accepted) < count and tries < budget:
            if tries < len(presets):
                k = tries
            else:
                centre = (lo + hi) / 2
                k = min(seen, key=lambda i: abs(np.mean(seen[i]) - centre) if seen[i] else 0.0)
            tries += 1
            try:
                scene = generate_scene(fam.id, dict(presets[k]), seed=s)
            except SceneGenerationError:
                s += 1
                continue
            s += 1
            value = cache.ss_global(reference.grid, rasterize(scene))
            seen[k].append(value)
            closest.append(value)
            if lo <= value <= hi:
                accepted.append(export_scene(scene, out / scene.id))
                bar.update(1)
    report = {
        "family": fam.id,
        "band": [lo, hi],
        "tries": tries,
        "accepted": len(accepted),
        "acceptance_rate": len(accepted) / tries if tries else 0.0,
        "preset_mean_ss": {
            json.dumps(dict(presets[i]), sort_keys=True): (float(np.mean(v)) if v else None) for i, v in seen.items()
        },
    }
    if len(accepted) < count:
        near = sorted(closest, key=lambda v: min(abs(v - lo), abs(v - hi)))[:3]
        raise SceneGenerationError(
            f"only {len(accepted)} of {count} {fam.id} scenes reached SS_global in [{lo}, {hi}] within {tries} tries"
            f" (closest values {[round(v, 3) for v in near]}); widen the band, raise --budget or try another family"
        )
    return accepted, report


class CurriculumSchedule:
    """Which stage of a curriculum a trainer is in: advance when the success rate over the last ``window``
    episodes reaches ``threshold`` (then the window starts afresh in the next stage).

    Args:
        curriculum: A ``curriculum.json`` object (see :func:`load_curriculum`).
        window: Episodes the success rate is measured over.
        threshold: Success rate in [0, 1] that advances a stage.
    """

    def __init__(self, curriculum: Mapping[str, Any], window: int = 50, threshold: float = 0.8) -> None:
        if window < 1 or not 0.0 <= threshold <= 1.0:
            raise ScenegenError(f"curriculum window {window} must be >= 1 and threshold {threshold} in [0, 1]")
        self.stages = [list(stage["scenes"]) for stage in curriculum["stages"]]
        self.window = window
        self.threshold = threshold
        self.stage = 0
        self._outcomes: list[bool] = []
        self.advanced_at: list[int] = []
        self.episodes = 0

    @property
    def scenes(self) -> list[dict[str, Any]]:
        """Scene entries (id, suite, path, ...) of the current stage."""
        return self.stages[self.stage]

    @property
    def finished(self) -> bool:
        """True once the last stage's threshold was met."""
        return self.stage == len(self.stages) - 1 and self._met()

    def _met(self) -> bool:
        recent = self._outcomes[-self.window :]
        return len(recent) == self.window and sum(recent) / self.window >= self.threshold

    def record(self, success: bool) -> bool:
        """Records one training episode's outcome; returns True when this episode advanced the stage."""
        self.episodes += 1
        self._outcomes.append(bool(success))
        if self._met() and self.stage < len(self.stages) - 1:
            self.stage += 1
            self._outcomes.clear()
            self.advanced_at.append(self.episodes)
            return True
        return False
