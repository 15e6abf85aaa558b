"""Curricula: do the training-scene choices scenebench generates make a local-map agent transfer better?

Five arms, each local-map TD3 agents with the ``fast`` preset, :data:`ARM_STEPS` steps and seeds 0, 1, 2, scored
on their final weights (``model_last.pt``: a checkpoint chosen in one scene would favour the arms trained there):

============  ===========================================================================================
``single``    paper12-v0 scene ``a`` alone: the zoo's ``td3-local-map-a[-sN]`` (trained with this protocol)
``similarity`` scene ``a`` first, then procedural-v0 ``train`` in 4 stages of falling SS_global to ``a``
``complexity`` scene ``a`` first, then the same pool in 4 stages of rising blocked share
``random``    :data:`K` ``train`` scenes drawn with ``numpy.random.default_rng(0)``, one stage
``cover``     the :data:`K` ``train`` scenes that best cover procedural-v0 ``dev`` (greedy facility location on
              SS_global, :func:`scenegen.curriculum.cover`), one stage; ``test`` is never looked at
============  ===========================================================================================

The arms' curricula are committed under ``data/curricula/ARM.json`` (:func:`build_arm_curricula` writes them; the
cover set needs the 200 x 50 SS_global matrix, tens of minutes cold) and their agents under
``data/curricula/agents/ARM-sSEED`` (weights, config, curve, curriculum.csv). Every agent runs procedural-v0's
``test`` split (the held-out sizes) and paper12-v0 (``ss_episodes`` per scene), without logs. Per arm: the mean SR
over scenes (each scene's SR averaged over the arm's seeds) with a 95 % scene-bootstrap interval, and the paired
difference to ``single`` (the same scenes resampled for both). Per (arm, test scene): SR against the scene's best
SS_global to any of the arm's training scenes (``data/curricula/ss_global_test.csv``), Spearman with a
scene-bootstrap interval.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from benchmark.study.context import Study
from benchmark.study.heldout import HELDOUT_SPLIT, HELDOUT_SUITE
from benchmark.study.paper12 import LOCAL_MAP, TRAIN_SUITE, Finding, _fmt, cite
from benchmark.study.zoo import StudyError, ZooAgent, load_zoo
from metrics.stats import correlations
from scenegen.suites import DATA_DIR, load_suite

__all__ = ["ARMS", "ARM_STEPS", "CURRICULA_DIR", "K", "arm_agents", "arm_scenes", "build_arm_curricula",
           "curricula"]  # fmt: skip

ARMS = ("single", "similarity", "complexity", "random", "cover")
ARM_STEPS = 300_000
"""Training steps of every arm's agents (the zoo's TD3 agents' budget)."""
ARM_SEEDS = (0, 1, 2)
K = 8
"""Training scenes of the ``random`` and ``cover`` arms."""
CURRICULA_DIR = DATA_DIR.parent / "curricula"
_REFERENCE = f"{TRAIN_SUITE}/a"
_CHECKPOINT = {"checkpoint": "model_last.pt"}
_COLUMNS = ["arm", "suite", "seeds", "scenes", "sr", "sr_low", "sr_high", "gain", "gain_low", "gain_high"]


def _train_command(arm: str, seed: int) -> str:
    curriculum = f" --curriculum data/curricula/{arm}.json" if arm != "single" else ""
    return (f"scenebench train td3 --preset fast{curriculum} --seed {seed} --steps {ARM_STEPS} "
            f"--out RUN && copy RUN's config.json, curve.csv, curriculum.csv, model_last.pt, model.pt, visits.npy "
            f"to data/curricula/agents/{arm}-s{seed}")  # fmt: skip


def arm_scenes(root: Path, arm: str) -> list[tuple[str, str]]:
    """(suite, scene) of every training scene of ``arm`` (``single``: scene ``a``), from ``root/ARM.json``."""
    if arm == "single":
        return [(TRAIN_SUITE, "a")]
    path = root / f"{arm}.json"
    if not path.exists():
        raise StudyError(f"{path} is missing; build the arms' curricula with "
                         "benchmark.study.curricula.build_arm_curricula()")  # fmt: skip
    data = json.loads(path.read_text())
    return [(s["suite"], s["id"]) for stage in data["stages"] for s in stage["scenes"]]


def _config(agent: ZooAgent) -> dict[str, Any]:
    return json.loads((agent.path / "config.json").read_text())["config"]


def arm_agents(root: Path, zoo: list[ZooAgent]) -> dict[str, list[ZooAgent]]:
    """The agents of each arm: ``single`` from the zoo (local-map TD3 in scene ``a``, :data:`ARM_STEPS` steps, the
    fast preset, with final weights), the others from ``root/agents/ARM-sSEED``."""
    single = [a for a in zoo if a.kind == "td3" and a.observation == LOCAL_MAP and a.train_scene == "a"
              and (a.path / "model_last.pt").exists() and _config(a).get("total_steps") == ARM_STEPS
              and _config(a).get("preset") == "fast"]  # fmt: skip
    found: dict[str, list[ZooAgent]] = {arm: [] for arm in ARMS}
    found["single"] = single
    folder = root / "agents"
    if folder.is_dir() and any(p.is_dir() for p in folder.iterdir()):
        for agent in load_zoo(folder):
            arm = agent.name.rsplit("-s", 1)[0]
            if arm not in ARMS or arm == "single":
                raise StudyError(f"{agent.path} is not named ARM-sSEED with ARM one of {', '.join(ARMS[1:])}")
            if agent.kind != "td3" or not (agent.path / "model_last.pt").exists():
                raise StudyError(f"{agent.path} is not a TD3 agent folder with model_last.pt")
            found[arm].append(agent)
    return found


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
        files[arm] = {"format": "scenebench-curriculum", "version": 1, "reference": None, "order": arm,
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


def _interval(values: pd.DataFrame, column: str, study: Study) -> tuple[float, float]:
    """95 % percentile interval of the mean of ``column`` over scenes (rows), scenes resampled."""
    data = values[column].to_numpy(dtype=float)
    rng = np.random.default_rng(study.settings.seed)
    means = data[rng.integers(0, len(data), size=(study.settings.n_boot, len(data)))].mean(axis=1)
    return float(np.quantile(means, 0.025)), float(np.quantile(means, 0.975))


def _scene_sr(study: Study, agents: list[ZooAgent], suite: str, scenes: tuple[str, ...], episodes: int,
              experiment: str) -> pd.DataFrame:  # fmt: skip
    """SR per (agent, scene) of final-weight runs."""
    rows = []
    for agent in agents:
        run_dir = study.run(agent, experiment, suite, scenes, episodes, mcap=False, tag="last",
                            policy_kwargs=_CHECKPOINT)  # fmt: skip
        ep = study.episodes(agent, run_dir)
        ep = ep[ep["scene"].isin(scenes) & (ep["episode"] < episodes)]
        sr = ep.assign(s=ep["outcome"] == "success").groupby("scene")["s"].mean()
        rows += [{"agent": agent.name, "scene": scene, "sr": float(v)} for scene, v in sr.items()]
    return pd.DataFrame(rows, columns=["agent", "scene", "sr"])


def curricula(study: Study) -> Finding:
    """The arms on procedural-v0 ``test`` and paper12-v0: SR per arm, its gain over ``single``, SR vs SS_global."""
    root = study.curricula or CURRICULA_DIR
    agents = arm_agents(root, study.zoo)
    if not any(agents[arm] for arm in ARMS[1:]):  # nothing to compare single with: no runs
        return _finding(study, root, agents, pd.DataFrame(columns=_COLUMNS), pd.DataFrame())
    test_scenes = tuple(s.id for s in load_suite(HELDOUT_SUITE).split(HELDOUT_SPLIT))
    if study.settings.heldout_scenes is not None:
        test_scenes = test_scenes[: study.settings.heldout_scenes]
    paper_scenes = tuple(s.id for s in load_suite(TRAIN_SUITE).scenes)
    suites = ((HELDOUT_SUITE, test_scenes, study.settings.heldout_episodes),
              (TRAIN_SUITE, paper_scenes, study.settings.ss_episodes))  # fmt: skip
    points = []
    for arm, members in agents.items():
        for suite, scenes, episodes in suites:
            sr = _scene_sr(study, members, suite, scenes, episodes, f"curricula-{suite}")
            points.append(sr.assign(arm=arm, suite=suite))
    points = pd.concat(points, ignore_index=True)
    study.write_table(points, "curricula_points")
    per_scene = points.groupby(["arm", "suite", "scene"], sort=False)["sr"].mean().reset_index()
    rows = []
    for (arm, suite), part in per_scene.groupby(["arm", "suite"], sort=False):
        low, high = _interval(part, "sr", study)
        rows.append({"arm": arm, "suite": suite, "seeds": len(agents[arm]), "scenes": len(part),
                     "sr": float(part["sr"].mean()), "sr_low": low, "sr_high": high})  # fmt: skip
        base = per_scene[(per_scene["arm"] == "single") & (per_scene["suite"] == suite)].set_index("scene")["sr"]
        if arm != "single" and len(base):
            paired = part.set_index("scene")["sr"].sub(base).dropna().to_frame("gain")
            g_low, g_high = _interval(paired, "gain", study)
            rows[-1].update(gain=float(paired["gain"].mean()), gain_low=g_low, gain_high=g_high)
    table = pd.DataFrame(rows, columns=_COLUMNS)
    study.write_table(table, "curricula")
    return _finding(study, root, agents, table, per_scene)


def _finding(study: Study, root: Path, agents: dict[str, list[ZooAgent]], table: pd.DataFrame,
             per_scene: pd.DataFrame) -> Finding:  # fmt: skip
    missing = [arm for arm in ARMS if len(agents[arm]) < len(ARM_SEEDS)]
    numbers: dict[str, Any] = {}
    words = []
    for r in table[table["suite"] == HELDOUT_SUITE].itertuples():
        key = {"arm": r.arm, "suite": HELDOUT_SUITE}
        for column in ("sr", "sr_low", "sr_high", "gain", "gain_low", "gain_high"):
            numbers[f"curricula.{r.arm}.{column}"] = cite(table, "curricula", key, column)
        gain = "" if r.arm == "single" else (f", {_fmt(r.gain)} [{_fmt(r.gain_low)}, {_fmt(r.gain_high)}] over "
                                             "single")  # fmt: skip
        words.append(f"{r.arm} ({r.seeds} seeds): {_fmt(r.sr)} [{_fmt(r.sr_low)}, {_fmt(r.sr_high)}]{gain}")
    if words:
        ss, ss_numbers = _ss_to_training(study, root, agents, per_scene)
        numbers |= ss_numbers
        measured = (f"Mean SR on procedural-v0 test ({int(table['scenes'].max())} scenes; each scene's SR averaged "
                    "over an arm's seeds; 95 % scene-bootstrap intervals, gains paired by scene): "
                    + "; ".join(words) + ". " + ss)  # fmt: skip
    else:
        measured = ("No arm beside single (the zoo's TD3 agents in scene a) has agents under "
                    f"{root}/agents, so nothing was run.")  # fmt: skip
    if missing:
        commands = "; ".join(_train_command(arm, s) for arm in missing
                             for s in ARM_SEEDS[len(agents[arm]):])  # fmt: skip
        measured += (f" Arms short of {len(ARM_SEEDS)} seeds: {', '.join(missing)}, so no verdict yet. To train "
                     f"them: {commands}.")  # fmt: skip
        verdict = "not tested"
    else:
        gains = table[(table["suite"] == HELDOUT_SUITE) & (table["arm"] != "single")]
        shown = gains[gains["gain_low"] > 0]
        best = gains.sort_values("gain", ascending=False).iloc[0]
        verdict = (f"{best['arm']} transfers best" if best["arm"] in set(shown["arm"])
                   else "no arm shown better than single")  # fmt: skip
    return Finding(
        "curricula",
        "beyond the paper: does training through a similarity- or complexity-ordered curriculum, a random K-set or "
        "a cover set of procedural-v0 scenes transfer better to unseen scenes than training in scene a alone?",
        measured, verdict, numbers, [],
        ["curricula", "curricula_points", "curricula_ss_global", "curricula_ss_global_corr"] if words else [],
    )


def _ss_to_training(study: Study, root: Path, agents: dict[str, list[ZooAgent]],
                    per_scene: pd.DataFrame) -> tuple[str, dict[str, Any]]:  # fmt: skip
    """SR per (arm, test scene) against the scene's best SS_global to the arm's training scenes: text, numbers."""
    path = root / "ss_global_test.csv"
    if not path.exists():
        return f"SR against SS_global to the training scenes: {path} is missing (build_arm_curricula).", {}
    matrix = pd.read_csv(path)
    rows = []
    test = per_scene[per_scene["suite"] == HELDOUT_SUITE]
    for arm in ARMS:
        if not agents[arm]:
            continue
        trains = set(arm_scenes(root, arm))
        part = matrix[[(s, i) in trains for s, i in zip(matrix["train_suite"], matrix["train_scene"], strict=True)]]
        best = part.groupby("test_scene")["ss_global"].max()
        sr = test[test["arm"] == arm].set_index("scene")["sr"]
        rows += [{"arm": arm, "scene": s, "sr": v, "ss_global": best.get(s, math.nan)} for s, v in sr.items()]
    frame = pd.DataFrame(rows, columns=["arm", "scene", "sr", "ss_global"])
    study.write_table(frame, "curricula_ss_global")
    c = correlations(frame["ss_global"], frame["sr"], n_boot=study.settings.n_boot, seed=study.settings.seed,
                     groups=frame["scene"])  # fmt: skip
    corr = pd.DataFrame([{"predictor": "ss_global_to_training", **c}])
    study.write_table(corr, "curricula_ss_global_corr")
    numbers = {f"curricula.ss_global.{k}": cite(corr, "curricula_ss_global_corr",
                                                {"predictor": "ss_global_to_training"}, k)
               for k in ("spearman", "spearman_low", "spearman_high")}  # fmt: skip
    text = (f"Over {int(c['n'])} (arm, test scene) points, Spearman of SR with the scene's best SS_global to the "
            f"arm's training scenes {_fmt(c['spearman'])} [{_fmt(c['spearman_low'])}, {_fmt(c['spearman_high'])}].")
    return text, numbers
