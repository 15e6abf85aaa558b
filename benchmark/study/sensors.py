"""Table II: the local-map agents in scene ``a`` with the LiDAR's FoV and beam count changed at deployment.

The local map draws whatever scan it gets (DESIGN.md section 3), so a local-map agent can be deployed with
another LiDAR without retraining (``load_dqn_policy(..., beams=, fov_deg=)``). Each agent runs the first
``sensor_episodes`` fixed episodes of paper12-v0 scene ``a`` under each of the paper's seven settings; the table
gives, per algorithm, mean +- std over agents of SR and of the mean navigation time of the successes, as the
paper's does.

Verdict rule (fixed in advance): the claim "maintains a high success rate in almost all presented LiDAR setups.
Only when the number of measurements is significantly small (30), the success rate of the DQN-based algorithm
decreases slightly" holds for a setting when the pooled SR's Wilson interval overlaps that of 360/360 for the same
algorithm; it reproduces when it holds for every setting except DQN at 30 beams.
"""

from __future__ import annotations

import numpy as np
import pandas as pd

from benchmark.study.context import Study
from benchmark.study.paper12 import LOCAL_MAP, TRAIN_SUITE, Finding, _count, cite
from metrics.stats import wilson_interval

__all__ = ["SENSOR_SETTINGS", "sensors"]

SENSOR_SETTINGS = ((360, 360), (360, 260), (360, 160), (360, 60), (360, 30), (270, 270), (180, 180))
"""(FoV degrees, beams) of Table II, in its order."""
PAPER_TABLE2 = {(360, 360): ("99.8 ± 0.4", "100.0 ± 0.0"), (360, 260): ("100.0 ± 0.0", "100.0 ± 0.0"),
                (360, 160): ("99.6 ± 0.8", "100.0 ± 0.0"), (360, 60): ("97.0 ± 2.7", "100.0 ± 0.0"),
                (360, 30): ("95.4 ± 1.9", "99.4 ± 1.2"), (270, 270): ("99.8 ± 0.4", "100.0 ± 0.0"),
                (180, 180): ("99.8 ± 0.4", "99.2 ± 1.2")}  # fmt: skip
"""Table II's SR, % (mean ± std over the paper's agents): DQN, TD3."""


def sensors(study: Study) -> Finding:
    """Table II over the zoo's local-map agents."""
    agents = [a for a in study.zoo if a.observation == LOCAL_MAP and a.train_suite == TRAIN_SUITE]
    rows = []
    for agent in agents:
        for fov, beams in SENSOR_SETTINGS:
            run_dir = study.run(agent, "sensors", TRAIN_SUITE, (agent.train_scene,),
                                study.settings.sensor_episodes, mcap=False, tag=f"fov{fov}-b{beams}",
                                policy_kwargs={"beams": beams, "fov_deg": fov})  # fmt: skip
            ep = study.episodes(agent, run_dir)
            ok = ep[ep["outcome"] == "success"]
            rows.append({"agent": agent.name, "kind": agent.kind, "fov_deg": fov, "beams": beams, "n": len(ep),
                         "successes": len(ok), "sr": len(ok) / len(ep),
                         "mean_time_s": float(ok["time_s"].mean()) if len(ok) else float("nan")})  # fmt: skip
    per_agent = pd.DataFrame(rows)
    study.write_table(per_agent, "sensors_per_agent")
    stats = (per_agent.groupby(["kind", "fov_deg", "beams"], sort=False)
             .agg(agents=("agent", "nunique"), sr_mean=("sr", "mean"), sr_std=("sr", "std"),
                  time_mean=("mean_time_s", "mean"), time_std=("mean_time_s", "std"), n=("n", "sum"),
                  successes=("successes", "sum")).reset_index())  # fmt: skip
    # the pooled SR of all agents' episodes, with its Wilson interval: what the verdict compares
    bounds = [wilson_interval(int(s), int(n)) for s, n in zip(stats["successes"], stats["n"], strict=True)]
    table = stats.assign(sr=stats["successes"] / stats["n"], sr_low=[b[0] for b in bounds],
                         sr_high=[b[1] for b in bounds])  # fmt: skip
    study.write_table(table, "sensors")
    held, failed = [], []
    for kind, g in table.groupby("kind"):
        ref = g[(g["fov_deg"] == 360) & (g["beams"] == 360)].iloc[0]
        for r in g.itertuples():
            if (r.fov_deg, r.beams) == (360, 360) or (kind == "dqn" and r.beams == 30):
                continue
            (held if r.sr_high >= ref.sr_low and r.sr_low <= ref.sr_high else failed).append(
                f"{kind} {r.fov_deg}/{r.beams}")
    measured = (f"Scene a, {_count(len(agents), 'local-map agent')}, "
                f"{study.settings.sensor_episodes} episodes per agent and setting; SR and time as mean +- std over "
                "agents, pooled SR with its Wilson interval. " +
                (f"SR below the 360/360 interval: {', '.join(failed)}." if failed else
                 "Every setting's pooled SR interval overlaps that of 360/360."))  # fmt: skip
    numbers = {f"sensors.{r.kind}.{r.fov_deg}.{r.beams}.sr_mean": cite(
        table, "sensors", {"kind": r.kind, "fov_deg": r.fov_deg, "beams": r.beams}, "sr_mean", "{:.1f}", 100.0)
        for r in table.itertuples()}
    result = "reproduces" if held and not failed else "partly" if held else "does not reproduce"
    return Finding(
        "sensors",
        "\"The local map-based DRL navigation algorithm maintains a high success rate in almost all presented LiDAR "
        "setups. Only when the number of measurements is significantly small (# of Meas.=30), the navigation "
        "success rate of the DQN-based algorithm decreases slightly\" (Sec. VII-C, Table II)",
        measured, result if agents else "not tested", numbers, [], ["sensors", "sensors_per_agent"],
        _markdown(table),
    )


def _pm(mean: float, std: float, scale: float) -> str:
    """``mean ± std`` at one decimal after scaling (a single agent has no std: 0, as the paper prints it)."""
    std = 0.0 if not np.isfinite(std) else std
    return "n/a" if not np.isfinite(mean) else f"{scale * mean:.1f} ± {scale * std:.1f}"


def _pct(mean: float, std: float) -> str:
    return _pm(mean, std, 100.0)


def _markdown(table: pd.DataFrame) -> str:
    """Table II as the paper prints it, measured and the paper's side by side (SR %, time s, mean ± std)."""
    head = ["| FoV | beams | DQN SR % | DQN time s | TD3 SR % | TD3 time s | paper DQN SR % | paper TD3 SR % |",
            "|---|---|---|---|---|---|---|---|"]  # fmt: skip
    rows = []
    for fov, beams in SENSOR_SETTINGS:
        cells = []
        for kind in ("dqn", "td3"):
            r = table[(table["kind"] == kind) & (table["fov_deg"] == fov) & (table["beams"] == beams)]
            if r.empty:
                cells += ["n/a", "n/a"]
                continue
            r = r.iloc[0]
            cells += [_pct(r["sr_mean"], r["sr_std"]), _pm(r["time_mean"], r["time_std"], 1.0)]
        paper = PAPER_TABLE2[(fov, beams)]
        rows.append(f"| {fov} | {beams} | " + " | ".join(cells) + f" | {paper[0]} | {paper[1]} |")
    return "\n".join(head + rows)
