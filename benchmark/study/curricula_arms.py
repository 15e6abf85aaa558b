"""The curricula experiment's arms: their training-scene files and their agents.

Five arms, each local-map TD3 agents with the ``fast`` preset, :data:`ARM_STEPS` steps and seeds 0, 1, 2:

============== ========================================================================================
``single``     paper12-v0 scene ``a`` alone: the zoo's ``td3-local-map-a[-sN]`` (trained with this protocol)
``similarity`` scene ``a`` first, then procedural-v0 ``train`` in 4 stages of falling SS_global to ``a``
``complexity`` scene ``a`` first, then the same pool in 4 stages of rising blocked share
``random``     :data:`K` ``train`` scenes drawn with ``numpy.random.default_rng(0)``, one stage
``cover``      the :data:`K` ``train`` scenes that best cover procedural-v0 ``dev`` (greedy facility location on
               SS_global, :func:`scenegen.curriculum.cover`), one stage; ``test`` is never looked at
============== ========================================================================================

The two ordered arms span the whole pool, as the issue has them (``scenebench curriculum --order``); ``random`` is
the control of ``cover`` (the same size K). A stage advances only when the training SR reaches the schedule's
threshold, so an ordered agent may never see the later stages: the scenes an agent *trained in* are those of the
stages its ``curriculum.csv`` reached (:func:`trained_scenes`), not the whole file.

Files (committed): ``data/curricula/ARM.json`` (:func:`build_arm_curricula`; the cover set needs the 200 x 50
SS_global matrix of the dev split, tens of minutes cold), ``data/curricula/ss_global_test.csv`` (SS_global of every
scene an arm can train in against every test scene) and the agents, ``data/curricula/agents/ARM-sSEED`` (config,
curve, curriculum.csv, weights; never checkpoints or replay buffers).
"""

from __future__ import annotations

import csv
import json
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from benchmark.study.heldout import HELDOUT_SPLIT, HELDOUT_SUITE
from benchmark.study.paper12 import LOCAL_MAP, TRAIN_SUITE
from benchmark.study.zoo import StudyError, ZooAgent, load_zoo
from scenegen.suites import DATA_DIR

__all__ = ["ARMS", "ARM_SEEDS", "ARM_STEPS", "CURRICULA_DIR", "TRAIN_COMMAND", "K", "arm_agents", "arm_progress",
           "arm_stages", "build_arm_curricula", "trained_scenes"]  # fmt: skip

ARMS = ("single", "similarity", "complexity", "random", "cover")
ARM_STEPS = 300_000
"""Training steps of every arm's agents (the zoo's TD3 agents' budget)."""
ARM_SEEDS = (0, 1, 2)
K = 8
"""Training scenes of the ``random`` and ``cover`` arms."""
CURRICULA_DIR = DATA_DIR / "curricula"
_REFERENCE = f"{TRAIN_SUITE}/a"
TRAIN_COMMAND = (
    f"`scenebench train td3 --preset fast --curriculum data/curricula/ARM.json --seed SEED --steps {ARM_STEPS} "
    "--out RUN`, then RUN's config.json, curve.csv, curriculum.csv, model.pt and visits.npy copied to "
    "data/curricula/agents/ARM-sSEED, with model.pt (the final weights: no `train select`) also as model_last.pt, "
    "which the experiment scores (never its checkpoints or replay buffer)"
)
"""How an arm agent is trained (the findings quote it while arms are short of seeds)."""


def _config(agent: ZooAgent) -> dict[str, Any]:
    return json.loads((agent.path / "config.json").read_text())["config"]


def _finished(agent: ZooAgent, config: dict[str, Any]) -> bool:
    """The agent's curve reaches its budget: its last finished episode ends within one episode limit (T_max) per
    env of ARM_STEPS (the budget, counted over all envs, runs out mid-episode: 8 envs that all time out together
    finish their last episodes 8 T_max before it). A run stopped early, whose config still names the full budget,
    falls short."""
    path = agent.path / "curve.csv"
    if not path.exists():
        return False
    with path.open(newline="") as f:
        done = max((int(r["total_steps"]) for r in csv.DictReader(f)), default=0)
    return done >= ARM_STEPS - int(config.get("num_envs", 1)) * int(config.get("max_steps", 0))


def _protocol(agent: ZooAgent) -> bool:
    config = _config(agent)
    return (agent.kind == "td3" and agent.observation == LOCAL_MAP and config.get("total_steps") == ARM_STEPS
            and config.get("preset") == "fast" and (agent.path / "model_last.pt").exists()
            and _finished(agent, config))  # fmt: skip


def arm_agents(root: Path, zoo: list[ZooAgent], per_arm: int | None = None) -> dict[str, list[ZooAgent]]:
    """The agents of each arm (the first ``per_arm`` by name; None: all).

    ``single``: the zoo's local-map TD3 agents trained in scene ``a`` alone with this protocol. The others:
    ``root/agents/ARM-sSEED``, each checked against the protocol and its arm's curriculum.

    Raises:
        StudyError: a folder under ``root/agents`` is misnamed or was trained another way.
    """
    found: dict[str, list[ZooAgent]] = {arm: [] for arm in ARMS}
    found["single"] = [a for a in zoo if a.train_scene == "a" and _protocol(a) and not _config(a).get("curriculum")]
    folder = root / "agents"
    complete = folder.is_dir() and any((p / "config.json").exists() and (p / "model.pt").exists()
                                       for p in folder.iterdir())  # fmt: skip
    for agent in load_zoo(folder) if complete else []:
        arm = agent.name.rsplit("-s", 1)[0]
        if arm not in ARMS[1:] or agent.name != f"{arm}-s{agent.seed}":
            raise StudyError(f"{agent.path} is not named ARM-sSEED (its seed) with ARM one of {', '.join(ARMS[1:])}")
        curriculum = str(_config(agent).get("curriculum") or "")
        logged = (agent.path / "curriculum.csv").exists()  # the stages it reached, which its training scenes follow
        if not _protocol(agent) or Path(curriculum).name != f"{arm}.json" or not logged:
            raise StudyError(f"{agent.path} was not trained as the {arm} arm is (td3, local map, --preset fast, "
                             f"all {ARM_STEPS} steps in its curve.csv, --curriculum data/curricula/{arm}.json, "
                             "model_last.pt and curriculum.csv kept)")  # fmt: skip
        found[arm].append(agent)
    return {arm: sorted(agents, key=lambda a: a.name)[:per_arm] for arm, agents in found.items()}


def arm_stages(root: Path, arm: str) -> list[list[tuple[str, str]]]:
    """(suite, scene) of each stage of ``arm``'s curriculum (``single``: one stage, scene ``a``)."""
    if arm == "single":
        return [[(TRAIN_SUITE, "a")]]
    from scenegen.curriculum import load_curriculum

    path = root / f"{arm}.json"
    if not path.exists():
        raise StudyError(f"{path} is missing; build the arms' curricula with "
                         "`scenebench study curricula --build-curricula`")  # fmt: skip
    return [[(s["suite"], s["id"]) for s in stage["scenes"]] for stage in load_curriculum(path)["stages"]]


def _log(agent: ZooAgent) -> list[dict[str, str]]:
    """Rows of the agent's ``curriculum.csv`` (one per finished training episode; none without the file)."""
    path = agent.path / "curriculum.csv"
    if not path.exists():
        return []
    with path.open(newline="") as f:
        return list(csv.DictReader(f))


def _reached(log: list[dict[str, str]]) -> int:
    """The last stage a curriculum log records (0 without rows)."""
    return max((int(r["stage"]) for r in log), default=0)


def trained_scenes(root: Path, arm: str, agent: ZooAgent) -> list[tuple[str, str]]:
    """The scenes ``agent`` could draw in training: every scene of the stages up to the last its ``curriculum.csv``
    records (all of a one-stage arm's; scene ``a`` for ``single``)."""
    reached = 0 if arm == "single" else _reached(_log(agent))
    return [scene for stage in arm_stages(root, arm)[: reached + 1] for scene in stage]


def arm_progress(root: Path, agents: dict[str, list[ZooAgent]]) -> pd.DataFrame:
    """How far each curriculum agent got: one row per agent of every arm but ``single``.

    Columns: ``arm``, ``agent``, ``stages`` (in the arm's file; stage 0 of an ordered arm is scene ``a`` alone),
    ``reached`` (the last stage its ``curriculum.csv`` records), ``episodes`` (training episodes it logs),
    ``advanced_at`` (the training episodes that advanced a stage, ``;``-separated) and ``train_scenes``
    (:func:`trained_scenes`). An ordered arm whose agents stay in stage 0 trained in scene ``a`` alone, as ``single``.
    """
    rows = []
    for arm, members in agents.items():
        if arm == "single":
            continue
        stages = arm_stages(root, arm) if members else []
        for agent in members:
            log = _log(agent)
            reached = _reached(log)
            rows.append({"arm": arm, "agent": agent.name, "stages": len(stages), "reached": reached,
                         "episodes": len(log),
                         "advanced_at": ";".join(r["episode"] for r in log if r["advanced"] == "1"),
                         "train_scenes": sum(len(stage) for stage in stages[: reached + 1])})  # fmt: skip
    return pd.DataFrame(rows, columns=["arm", "agent", "stages", "reached", "episodes", "advanced_at",
                                       "train_scenes"])  # fmt: skip


def build_arm_curricula(root: Path = CURRICULA_DIR, pool: list[Any] | None = None, dev: list[Any] | None = None,
                        tests: list[Any] | None = None, k: int = K, stages: int = 4, cache: Any = None,
                        progress: bool = False) -> list[Path]:  # fmt: skip
    """Writes ``root/{similarity,complexity,random,cover}.json`` and ``root/ss_global_test.csv``; returns them.

    Args:
        root: Output folder.
        pool, dev, tests: :class:`scenegen.curriculum.PoolScene` lists (default procedural-v0's ``train``,
            ``dev`` and ``test`` splits): the training pool, the split the cover set covers, the held-out split.
        k: Size of the random and cover sets.
        stages: Stages of the ordered curricula (after scene ``a`` alone).
        cache: :class:`scenegen.curriculum.SimilarityCache` (default the user cache: a rebuild is cheap).
        progress: Show progress bars.

    The CSV holds SS_global of every training scene an arm can use (scene ``a`` and the pool) against every
    held-out scene: columns ``train_suite``, ``train_scene``, ``test_scene``, ``ss_global``.
    """
    from scenegen.curriculum import (
        COMPLEXITY_MEASURES,
        CURRICULUM_FORMAT,
        SimilarityCache,
        build_curriculum,
        cover,
        resolve_pool,
        resolve_scene,
    )

    cache = cache if cache is not None else SimilarityCache()
    pool = pool if pool is not None else resolve_pool(f"{HELDOUT_SUITE}:train")
    dev = dev if dev is not None else resolve_pool(f"{HELDOUT_SUITE}:dev")
    tests = tests if tests is not None else resolve_pool(f"{HELDOUT_SUITE}:{HELDOUT_SPLIT}")
    reference = resolve_scene(_REFERENCE)
    measure = "blocked_share"
    files = {}
    for order in ("similarity", "complexity"):
        files[order] = build_curriculum(pool, reference, order, stages, COMPLEXITY_MEASURES[measure], measure,
                                        cache, progress=progress, reference_first=True)  # fmt: skip
    drawn = sorted(np.random.default_rng(0).choice(len(pool), k, replace=False).tolist())
    chosen = cover(pool, dev, k, "mean", cache, progress=progress).chosen
    for arm, picks in (("random", drawn), ("cover", list(chosen))):
        files[arm] = {"format": CURRICULUM_FORMAT[0], "version": CURRICULUM_FORMAT[1], "reference": None, "order": arm,
                      "params": {"k": k, "pool_size": len(pool)},
                      "stages": [{"stage": 0, "scenes": [{"id": pool[i].id, "suite": pool[i].suite}
                                                         for i in picks]}]}  # fmt: skip
    root.mkdir(parents=True, exist_ok=True)
    written = []
    for arm, data in files.items():
        for stage in data["stages"]:
            for scene in stage["scenes"]:
                scene.pop("path", None)  # training finds scenes by suite and id; a path ties the file to a checkout
        path = root / f"{arm}.json"
        path.write_text(json.dumps(data, indent=1) + "\n")
        written.append(path)
    trains = [reference, *pool]
    rows = [{"train_suite": scene.suite, "train_scene": scene.id, "test_scene": t.id, "ss_global": v}
            for scene in trains
            for t, v in zip(tests, cache.ss_global_many(scene.grid, [t.grid for t in tests]), strict=True)]
    pd.DataFrame(rows).to_csv(root / "ss_global_test.csv", index=False)
    return [*written, root / "ss_global_test.csv"]


