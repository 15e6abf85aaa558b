"""Every shipped agent of ``data/agents`` (the zoo: local-map DQN and TD3 agents, the DQN agents of the paper's
comparison observations): their files agree with each other, and their weights reproduce their shipped per-episode
results when the runner plays them again."""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from benchmark.results import summarize
from benchmark.runner import RunConfig, run

AGENTS = Path(__file__).resolve().parents[2] / "data" / "agents"
SHIPPED = tuple(sorted(p.name for p in AGENTS.iterdir() if (p / "model.pt").exists()))


@pytest.mark.parametrize("name", SHIPPED)
def test_shipped_agent_is_small_and_its_files_agree(name: str) -> None:
    agent = AGENTS / name
    shipped = pd.read_csv(agent / "episodes.csv")
    assert sum(p.stat().st_size for p in agent.rglob("*") if p.is_file()) < 5 * 2**20
    meta = json.loads((agent / "config.json").read_text())
    results = pd.read_csv(agent / "results.csv")
    # results.csv is the runner's summary of episodes.csv: 100 episodes in every paper12-v0 scene.
    expected = summarize(shipped)
    assert list(results["scene"]) == list("abcdefghijkl") and set(results["episodes"]) == {100}
    for column in ("sr", "sr_low", "sr_high", "spl", "collision", "timeout"):
        np.testing.assert_allclose(results[column], expected[column], atol=1e-4, err_msg=column)
    assert set(results["model_steps"]) == {meta["selected"]["global_step"]}
    assert set(shipped["policy"]) == {f"{meta['config']['kind']}:data/agents/{name}"}
    # The visit grid counts every training step in the training scene (Eq. 13's input), including the steps of
    # episodes that a phase's budget cut short (the curve only lists finished episodes): up to the chosen checkpoint
    # in visits.npy when its checkpoints carried one, all of them in visits_last.npy.
    curve = pd.read_csv(agent / "curve.csv")
    total = meta["config"]["total_steps"]
    upto = meta["selected"].get("visits_up_to_step")
    assert int(np.load(agent / "visits.npy").sum()) == (total if upto is None else upto)
    if upto is not None:
        assert int(np.load(agent / "visits_last.npy").sum()) == total
    assert curve["total_steps"].is_monotonic_increasing and curve["total_steps"].iloc[-1] <= total
    # steps not in the curve: each env's unfinished last episode, at most T_max steps each
    assert total - curve["steps"].sum() <= meta["config"].get("num_envs", 1) * meta["config"]["max_steps"]


@pytest.mark.parametrize("name", SHIPPED)
def test_shipped_weights_replay_the_shipped_episodes(name: str, tmp_path: Path) -> None:
    """Episodes 0-4 of scene a, replayed by the runner, give the shipped rows."""
    agent = AGENTS / name
    shipped = pd.read_csv(agent / "episodes.csv")
    kind = json.loads((agent / "config.json").read_text())["config"]["kind"]
    cfg = RunConfig(suite="paper12-v0", policy=f"{kind}:{agent}", out=tmp_path / "run", scenes=("a",), episodes=5,
                    mcap=False, isolate=False)  # fmt: skip
    rows = pd.read_parquet(run(cfg, progress=False) / "episodes.parquet").sort_values("episode")
    want = shipped[shipped["scene"] == "a"].sort_values("episode").head(5)
    assert (want["outcome"] == "success").any()
    for column in ("episode", "seed", "outcome", "steps"):
        assert rows[column].tolist() == want[column].tolist(), column
    for column in ("time_s", "path_length_m", "spl", "min_clearance_m"):
        np.testing.assert_allclose(rows[column], want[column], rtol=1e-9, err_msg=column)


@pytest.mark.parametrize("name", SHIPPED)
def test_shipped_ss_train_is_accepted_on_a_held_out_run_with_the_default_settings(name: str, tmp_path: Path) -> None:
    from benchmark.analysis import similarity_for_run

    agent = AGENTS / name
    kind = json.loads((agent / "config.json").read_text())["config"]["kind"]
    record = json.loads((agent / "ss_train.json").read_text())
    assert record["model_sha256"] == hashlib.sha256((agent / "model.pt").read_bytes()).hexdigest()
    assert record["episodes"] == 100 and record["n_maps"] > 1000
    out = tmp_path / "heldout"
    run(RunConfig(suite="procedural-v0", scenes=("test-003",), episodes=1, policy=f"{kind}:{agent}", out=out,
                  time_limit_s=20.0), progress=False)  # fmt: skip
    table = similarity_for_run(out, "paper12-v0/a", agent, max_maps=1, progress=False)  # default spacing, angles
    assert table["ss_train_source"].tolist() == ["agent-file"]
    assert table["ss_train"].iloc[0] == record["score"]["skip"]
