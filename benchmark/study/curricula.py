"""Curricula: do the training scenes scenebench chooses make a local-map agent transfer better?

The arms and their agents are :mod:`benchmark.study.curricula_arms`. Every agent runs, on its final weights
(``model_last.pt``: a checkpoint chosen in one scene would favour the arms trained there), procedural-v0's ``test``
split at the held-out sizes and paper12-v0 at ``ss_episodes`` per scene, without logs.

Per arm and suite: the mean SR over (seed, scene), with a 95 % two-level bootstrap interval (scenes resampled, the
same draw for every arm, and the arm's seeds resampled within it: agents of one arm differ, and that variation
belongs in the interval), and the paired gain over ``single`` and over each other arm from the same draws. The
verdict, fixed before any arm was trained: an arm is *better than single* when its gain's interval lies above 0;
it *transfers best* when it is better than single and its interval against every other arm lies above 0 too.

Per (agent, test scene): SR against the scene's best SS_global to the scenes the agent trained in
(:func:`benchmark.study.curricula_arms.trained_scenes`), Spearman with a scene-bootstrap interval, over all arms and
within each.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from benchmark.study.context import Study
from benchmark.study.curricula_arms import (
    ARM_SEEDS,
    ARMS,
    CURRICULA_DIR,
    TRAIN_COMMAND,
    arm_agents,
    arm_progress,
    trained_scenes,
)
from benchmark.study.heldout import HELDOUT_SPLIT, HELDOUT_SUITE
from benchmark.study.paper12 import TRAIN_SUITE, Finding, _fmt, cite
from benchmark.study.zoo import ZooAgent
from metrics.stats import correlations, success_rates
from scenegen.suites import load_suite

__all__ = ["arm_bootstrap", "curricula", "curricula_verdict"]

_CHECKPOINT = {"checkpoint": "model_last.pt"}
_COLUMNS = ["arm", "suite", "seeds", "scenes", "sr", "sr_low", "sr_high", "gain", "gain_low", "gain_high"]


def arm_bootstrap(matrices: dict[str, np.ndarray], n_boot: int, seed: int) -> dict[str, np.ndarray]:
    """Bootstrap means of each arm's (seeds, scenes) SR matrix, (n_boot,) each.

    Every draw resamples the scenes once for all arms (so differences between arms are paired by scene) and each
    arm's seeds within it; the mean is over the drawn (seed, scene) cells. Arms in the dict's order, one generator
    (``numpy.random.default_rng(seed)``): the same inputs give the same draws.
    """
    rng = np.random.default_rng(seed)
    n_scenes = next(iter(matrices.values())).shape[1]
    scenes = rng.integers(0, n_scenes, size=(n_boot, 1, n_scenes))
    out = {}
    for arm, m in matrices.items():
        seeds = rng.integers(0, m.shape[0], size=(n_boot, m.shape[0], 1))
        out[arm] = m[seeds, scenes].mean(axis=(1, 2))
    return out


def curricula_verdict(table: pd.DataFrame, pairs: pd.DataFrame) -> str:
    """The rule of the module docstring on the test split's ``table`` rows and the arm-against-arm ``pairs``."""
    gains = table[table["arm"] != "single"]
    better = [r.arm for r in gains.itertuples() if r.gain_low > 0]
    for arm in better:
        against = pairs[pairs["arm"] == arm]
        if len(against) == len(gains) - 1 and (against["low"] > 0).all():
            return f"{arm} transfers best"
    return f"{', '.join(better)} better than single" if better else "no arm shown better than single"


def _scene_sr(study: Study, agents: list[ZooAgent], suite: str, scenes: tuple[str, ...], episodes: int) -> pd.DataFrame:
    """SR per (agent, scene) of final-weight runs."""
    rows = []
    for agent in agents:
        run_dir = study.run(agent, f"curricula-{suite}", suite, scenes, episodes, mcap=False, tag="last",
                            policy_kwargs=_CHECKPOINT)  # fmt: skip
        ep = study.episodes(agent, run_dir)
        ep = ep[ep["scene"].isin(scenes) & (ep["episode"] < episodes)]
        rows.append(success_rates(ep, by=("scene",))[["scene", "sr"]].assign(agent=agent.name))
    if not rows:  # an arm without agents
        return pd.DataFrame(columns=["agent", "scene", "sr"])
    return pd.concat(rows, ignore_index=True)[["agent", "scene", "sr"]]


def _quantiles(values: np.ndarray) -> tuple[float, float]:
    return float(np.quantile(values, 0.025)), float(np.quantile(values, 0.975))


def _arm_tables(study: Study, points: pd.DataFrame, suite: str) -> tuple[list[dict[str, Any]], list[dict[str, Any]]]:
    """Rows of the arm table and of the arm-against-arm table for one suite."""
    part = points[points["suite"] == suite]
    scenes = sorted(part["scene"].unique())
    matrices = {arm: g.pivot(index="agent", columns="scene", values="sr")[scenes].to_numpy(dtype=float)
                for arm, g in part.groupby("arm", sort=False)}  # fmt: skip
    boots = arm_bootstrap(matrices, study.settings.n_boot, study.settings.seed)
    rows, pairs = [], []
    for arm, m in matrices.items():
        row = {"arm": arm, "suite": suite, "seeds": m.shape[0], "scenes": m.shape[1], "sr": float(m.mean()),
               "gain": math.nan, "gain_low": math.nan, "gain_high": math.nan}  # fmt: skip
        row["sr_low"], row["sr_high"] = _quantiles(boots[arm])
        if arm != "single" and "single" in matrices:
            row["gain"] = float(m.mean() - matrices["single"].mean())
            row["gain_low"], row["gain_high"] = _quantiles(boots[arm] - boots["single"])
        rows.append(row)
        for other in matrices:
            if other not in (arm, "single") and arm != "single":
                low, high = _quantiles(boots[arm] - boots[other])
                pairs.append({"suite": suite, "arm": arm, "other": other,
                              "diff": float(m.mean() - matrices[other].mean()), "low": low, "high": high})  # fmt: skip
    return rows, pairs


def curricula(study: Study) -> Finding:
    """The arms on procedural-v0 ``test`` and paper12-v0: SR per arm, its gain over the others, SR vs SS_global."""
    root = study.curricula or CURRICULA_DIR
    per_arm = None if study.settings.agents_per_group is None else min(len(ARM_SEEDS), study.settings.agents_per_group)
    agents = arm_agents(root, study.zoo, per_arm)
    needed = per_arm or len(ARM_SEEDS)
    if not any(agents[arm] for arm in ARMS[1:]):  # nothing to compare single with: no runs
        return _finding(study, root, agents, needed, pd.DataFrame(columns=_COLUMNS), pd.DataFrame(), None, None)
    test_scenes = tuple(s.id for s in load_suite(HELDOUT_SUITE).split(HELDOUT_SPLIT))
    if study.settings.heldout_scenes is not None:
        test_scenes = test_scenes[: study.settings.heldout_scenes]
    paper_scenes = tuple(s.id for s in load_suite(TRAIN_SUITE).scenes)
    frames = []
    for arm, members in agents.items():
        for suite, scenes, episodes in ((HELDOUT_SUITE, test_scenes, study.settings.heldout_episodes),
                                        (TRAIN_SUITE, paper_scenes, study.settings.ss_episodes)):  # fmt: skip
            frames.append(_scene_sr(study, members, suite, scenes, episodes).assign(arm=arm, suite=suite))
    points = pd.concat(frames, ignore_index=True)
    study.write_table(points, "curricula_points")
    progress = arm_progress(root, agents)
    study.write_table(progress, "curricula_agents")
    rows, pairs = [], []
    for suite in (HELDOUT_SUITE, TRAIN_SUITE):
        r, p = _arm_tables(study, points, suite)
        rows += r
        pairs += p
    table = pd.DataFrame(rows, columns=_COLUMNS)
    pair_table = pd.DataFrame(pairs, columns=["suite", "arm", "other", "diff", "low", "high"])
    study.write_table(table, "curricula")
    study.write_table(pair_table, "curricula_pairs")
    return _finding(study, root, agents, needed, table, pair_table, points, progress)


def _finding(study: Study, root: Path, agents: dict[str, list[ZooAgent]], needed: int, table: pd.DataFrame,
             pairs: pd.DataFrame, points: pd.DataFrame | None, progress: pd.DataFrame | None) -> Finding:  # fmt: skip
    numbers: dict[str, Any] = {}
    test = table[table["suite"] == HELDOUT_SUITE]
    words = []
    for r in test.itertuples():
        key = {"arm": r.arm, "suite": HELDOUT_SUITE}
        columns = ("sr", "sr_low", "sr_high") + (() if r.arm == "single" else ("gain", "gain_low", "gain_high"))
        for column in columns:
            numbers[f"curricula.{r.arm}.{column}"] = cite(table, "curricula", key, column)
        gain = "" if r.arm == "single" else f", {_fmt(r.gain)} [{_fmt(r.gain_low)}, {_fmt(r.gain_high)}] over single"
        words.append(f"{r.arm} ({r.seeds} seeds): {_fmt(r.sr)} [{_fmt(r.sr_low)}, {_fmt(r.sr_high)}]{gain}")
    tables: list[str] = []
    if points is not None:
        ss, ss_numbers = _ss_to_training(study, root, agents, points)
        numbers |= ss_numbers
        measured = (f"Mean SR on procedural-v0 test over {int(test['scenes'].max())} scenes and each arm's seeds (95 % "
                    "intervals resampling scenes and seeds; gains paired by scene; arm-against-arm differences in "
                    "table curricula_pairs): " + "; ".join(words) + ". " + _stages(progress) + ss)  # fmt: skip
        tables = ["curricula", "curricula_pairs", "curricula_points", "curricula_agents", "curricula_ss_global",
                  "curricula_ss_global_corr"]  # fmt: skip
    else:
        measured = ("No arm beside single (the zoo's TD3 agents in scene a) has agents under "
                    f"{_shown(root)}/agents, so nothing was run.")  # fmt: skip
    short = [arm for arm in ARMS if len(agents[arm]) < needed]
    if short:
        have = {a.name for arm in ARMS[1:] for a in agents[arm]}
        absent = [f"{arm}-s{s}" for arm in ARMS[1:] for s in ARM_SEEDS[:needed] if f"{arm}-s{s}" not in have]
        single = (" single needs the zoo's TD3 agents of scene a (`scenebench train td3 --preset fast --seed SEED "
                  "--steps 300000`, shipped to data/agents as td3-local-map-a-sSEED)." if "single" in short else "")
        measured += (f" Arms short of {needed} seeds: {', '.join(short)}, so no verdict yet. Missing arm agents: "
                     f"{', '.join(absent) if absent else 'none'}; each is trained with {TRAIN_COMMAND}.{single}")
        verdict = "not tested"
    else:
        verdict = curricula_verdict(test, pairs[pairs["suite"] == HELDOUT_SUITE])
    return Finding(
        "curricula",
        "beyond the paper: does training through a similarity- or complexity-ordered curriculum, a random K-set or "
        "a cover set of procedural-v0 scenes transfer better to unseen scenes than training in scene a alone?",
        measured, verdict, numbers, [], tables,
    )


def _stages(progress: pd.DataFrame) -> str:
    """How far the ordered arms' agents got through their stages (table curricula_agents), as a sentence."""
    parts = [f"{arm} {', '.join(str(r) for r in g['reached'])} of {int(g['stages'].iloc[0]) - 1}"
             for arm, g in progress.groupby("arm", sort=False) if int(g["stages"].iloc[0]) > 1]  # fmt: skip
    if not parts:
        return ""
    return ("Stages the ordered arms' agents reached (after stage 0, scene a alone; table curricula_agents): "
            + "; ".join(parts) + ". ")


def _shown(path: Path) -> str:
    """``path`` relative to the repository when it lies inside it (committed findings name no checkout)."""
    try:
        return str(path.resolve().relative_to(CURRICULA_DIR.parent.parent.resolve()))  # data/curricula -> repo
    except ValueError:
        return str(path)


def _ss_to_training(study: Study, root: Path, agents: dict[str, list[ZooAgent]],
                    points: pd.DataFrame) -> tuple[str, dict[str, Any]]:  # fmt: skip
    """SR per (agent, test scene) against the scene's best SS_global to the scenes the agent trained in."""
    path = root / "ss_global_test.csv"
    if not path.exists():
        return (f"SR against SS_global to the training scenes: {_shown(path)} is missing "
                "(`scenebench study curricula --build-curricula`).", {})  # fmt: skip
    matrix = pd.read_csv(path)
    pair = list(zip(matrix["train_suite"], matrix["train_scene"], strict=True))
    test = points[points["suite"] == HELDOUT_SUITE]
    rows = []
    for arm, members in agents.items():
        for agent in members:
            trains = set(trained_scenes(root, arm, agent))
            best = matrix[[p in trains for p in pair]].groupby("test_scene")["ss_global"].max()
            sr = test[test["agent"] == agent.name].set_index("scene")["sr"]
            rows += [{"arm": arm, "agent": agent.name, "scene": s, "sr": v, "ss_global": best.get(s, math.nan),
                      "train_scenes": len(trains)} for s, v in sr.items()]  # fmt: skip
    frame = pd.DataFrame(rows, columns=["arm", "agent", "scene", "sr", "ss_global", "train_scenes"])
    study.write_table(frame, "curricula_ss_global")
    corr_rows = []
    for arm, part in [("all", frame), *frame.groupby("arm", sort=False)]:
        c = correlations(part["ss_global"], part["sr"], n_boot=study.settings.n_boot, seed=study.settings.seed,
                         groups=part["scene"])  # fmt: skip
        corr_rows.append({"arm": arm, **c})
    corr = pd.DataFrame(corr_rows)
    study.write_table(corr, "curricula_ss_global_corr")
    numbers = {f"curricula.ss_global.{k}": cite(corr, "curricula_ss_global_corr", {"arm": "all"}, k)
               for k in ("spearman", "spearman_low", "spearman_high")}  # fmt: skip
    c = corr.iloc[0]
    text = (f"Over {int(c['n'])} (agent, test scene) points, Spearman of SR with the scene's best SS_global to the "
            f"scenes the agent trained in {_fmt(c['spearman'])} [{_fmt(c['spearman_low'])}, "
            f"{_fmt(c['spearman_high'])}] (within each arm: table curricula_ss_global_corr).")
    return text, numbers
