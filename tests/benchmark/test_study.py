"""The study: verdict rules on analytic cases, a slice of the real pipeline on a one-agent zoo, and the committed
findings checked number by number against the tables they were generated from."""

from __future__ import annotations

import json
import math
import re
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import scipy.stats

from benchmark.agents.config import AgentConfigError
from benchmark.agents.policy import load_dqn_policy, load_td3_policy
from benchmark.study import EXPERIMENTS, StudyError, StudySettings, load_zoo, run_study
from benchmark.study.barn import barn_worlds
from benchmark.study.observations import observation_gap
from benchmark.study.paper12 import trend, verdict
from benchmark.study.transfer import split_half_ceiling
from benchmark.study.zoo import first_per_group
from metrics.stats import wilson_interval

ROOT = Path(__file__).resolve().parents[2]
FINDINGS = ROOT / "docs" / "findings.md"
AGENT = ROOT / "data" / "agents" / "td3-local-map-a-s1"
LOCAL_DQN = ROOT / "data" / "agents" / "dqn-local-map-a-s1"
DENSE_DQN = ROOT / "data" / "agents" / "dqn-dense-a"


def check_numbers(document: Path) -> int:
    """Every number of ``numbers.json`` equals its table cell and appears, as formatted, in the document; returns
    how many were checked."""
    assets = document.parent / document.stem
    numbers = json.loads((assets / "numbers.json").read_text())
    text = document.read_text()
    for key, ref in numbers.items():
        table = pd.read_csv(assets / "tables" / f"{ref['table']}.csv")
        mask = np.ones(len(table), dtype=bool)
        for column, value in ref["row"].items():
            mask &= (table[column] == value).to_numpy()
        assert mask.sum() == 1, f"{key}: {mask.sum()} rows of {ref['table']} match {ref['row']}"
        cell = float(table.loc[mask, ref["column"]].iloc[0])
        if ref["value"] is None:
            assert math.isnan(cell), key
            continue
        assert cell == pytest.approx(ref["value"], rel=1e-12, abs=1e-12), key
        shown = ref["format"].format(ref["scale"] * cell)
        assert shown in text, f"{key} = {shown} is not in {document.name}"
    return len(numbers)


def test_a_trend_holds_only_when_its_interval_excludes_zero_in_the_claimed_direction():
    assert trend(0.1, 0.5, +1) == "holds"
    assert trend(-0.5, -0.1, -1) == "holds"
    assert trend(-0.5, -0.1, +1) == "is reversed"
    assert trend(-0.1, 0.5, +1) == "is absent"
    assert trend(math.nan, 0.5, +1) == "is absent"
    assert verdict(["holds", "holds"]) == "reproduces"
    assert verdict(["holds", "is absent"]) == "partly"
    assert verdict(["is reversed", "is absent"]) == "does not reproduce"


def _binomial_episodes(p: np.ndarray, episodes: int, rng: np.random.Generator) -> pd.DataFrame:
    wins = rng.random((len(p), episodes)) < p[:, None]
    return pd.DataFrame([{"scene": f"s{i:02d}", "episode": e, "outcome": "success" if wins[i, e] else "collision"}
                         for i in range(len(p)) for e in range(episodes)])  # fmt: skip


def test_the_split_half_ceiling_is_what_the_true_success_rate_reaches_against_the_count():
    # scenes that always or never succeed: every half agrees with the other, nothing is noise
    sure = pd.DataFrame([{"scene": f"s{i}", "episode": e, "outcome": "success" if i % 2 else "timeout"}
                         for i in range(6) for e in range(4)])  # fmt: skip
    assert split_half_ceiling(sure) == {"split_half": 1.0, "reliability": 1.0, "ceiling": 1.0}
    assert math.isnan(split_half_ceiling(sure[sure["episode"] == 0])["ceiling"])  # one episode cannot be halved
    # Monte Carlo: 50 scenes of known SR, counted from 8 or 40 episodes; the ceiling estimated from the counts alone
    # is, on average, the Spearman of the true SR with the counted one (to sampling error)
    rng = np.random.default_rng(7)
    p = np.linspace(0.05, 0.95, 50)
    for episodes in (8, 40):
        truth, estimate = [], []
        for _ in range(20):
            frame = _binomial_episodes(p, episodes, rng)
            sr = frame.assign(s=frame["outcome"] == "success").groupby("scene")["s"].mean()
            truth.append(scipy.stats.spearmanr(p, sr.to_numpy()).statistic)
            estimate.append(split_half_ceiling(frame, n_splits=20, seed=1)["ceiling"])
        assert np.mean(estimate) == pytest.approx(np.mean(truth), abs=0.04)
    assert np.mean(truth) > 0.9  # 40 episodes a scene: a near-perfect predictor is visible as one


def test_the_observation_gap_is_welchs_interval_over_agents_and_needs_two_agents_a_group():
    scenes = ["a", "b", "c", "d"]
    other = pd.DataFrame([[0.2, 0.4, 0.5, 0.9], [0.3, 0.5, 0.6, 0.8], [0.1, 0.2, 0.3, 0.4]], columns=scenes)
    ref = pd.DataFrame([[0.9, 0.9, 1.0, 1.0], [0.5, 0.6, 0.7, 0.8]], columns=scenes)
    gap = observation_gap(ref, other)
    # independent reference: scipy's Welch t-test on the agents' mean SRs (its interval, unequal variances)
    a, b = ref.mean(axis=1).to_numpy(), other.mean(axis=1).to_numpy()
    welch = scipy.stats.ttest_ind(a, b, equal_var=False)
    low, high = welch.confidence_interval(0.95)
    assert gap["gap"] == pytest.approx(a.mean() - b.mean())
    assert (gap["low"], gap["high"], gap["df"]) == pytest.approx((low, high, welch.df))
    assert (gap["n_scenes"], gap["n_reference"], gap["n_other"]) == (4, 2, 3)
    # agents that agree exactly: the gap is exact
    twins = other.iloc[[0, 0]].reset_index(drop=True)
    exact = observation_gap(twins + 0.1, twins)
    assert exact["low"] == exact["high"] == pytest.approx(exact["gap"]) == pytest.approx(0.1)
    # one agent in a group: a gap, no interval (a verdict needs replicates)
    single = observation_gap(ref.iloc[:1], other)
    assert single["gap"] == pytest.approx(ref.iloc[0].mean() - b.mean())
    assert math.isnan(single["low"]) and math.isnan(single["high"])
    with pytest.raises(ValueError, match="different scenes"):
        observation_gap(ref, other[["a", "b", "c"]])
    with pytest.raises(ValueError, match="every scene"):
        observation_gap(ref.iloc[:0], other)
    with pytest.raises(ValueError, match="every scene"):
        observation_gap(ref.where(ref > 0.5), other)


def test_a_local_map_agent_takes_another_lidar_at_deployment_and_a_vector_agent_refuses():
    policy = load_td3_policy(AGENT, beams=30, fov_deg=180.0)
    assert (policy.observation.lidar.beams, policy.observation.lidar.fov_deg) == (30, 180.0)
    assert load_dqn_policy(ROOT / "data" / "agents" / "dqn-local-map-a").observation.lidar.beams == 360
    with pytest.raises(AgentConfigError, match="must be an integer"):
        load_td3_policy(AGENT, beams=0)


def test_a_barn_slice_spans_the_numbering_and_the_full_study_takes_every_world():
    ids = tuple(f"world_{i:03d}" for i in range(300))
    assert barn_worlds(ids, None) == ids
    assert barn_worlds(ids, 300) == ids
    assert barn_worlds(ids, 3) == ("world_000", "world_150", "world_299")
    picked = barn_worlds(ids, 20)
    assert len(set(picked)) == 20 and picked[0] == "world_000" and picked[-1] == "world_299"
    gaps = np.diff([int(w[-3:]) for w in picked])
    assert gaps.min() >= 15 and gaps.max() <= 16


def test_the_quick_study_takes_the_first_agents_of_each_group_by_name():
    zoo = load_zoo(ROOT / "data" / "agents")
    assert first_per_group(zoo, None) == zoo
    picked = first_per_group(zoo, 2)
    groups = sorted({a.group for a in zoo})
    expected = [n for g in groups for n in sorted(a.name for a in zoo if a.group == g)[:2]]
    assert sorted(a.name for a in picked) == sorted(expected)
    assert {a.group for a in first_per_group(zoo, 1)} == set(groups) and len(first_per_group(zoo, 1)) == len(groups)
    assert StudySettings.quick().agents_per_group == 2 and StudySettings.full().agents_per_group is None
    with pytest.raises(StudyError, match="agents_per_group=0"):
        first_per_group(zoo, 0)


def test_an_empty_zoo_and_an_unknown_experiment_are_clear_errors(tmp_path):
    with pytest.raises(StudyError, match="no agent folder"):
        load_zoo(tmp_path)
    (tmp_path / "zoo").mkdir()
    (tmp_path / "zoo" / AGENT.name).symlink_to(AGENT)
    with pytest.raises(StudyError, match="unknown experiment 'ss_local'; use all or any of sslocal"):
        run_study(["ss_local"], StudySettings.quick(), tmp_path / "out", zoo=tmp_path / "zoo")


def committed_sr(agent: Path) -> pd.Series:
    """Per-scene SR of an agent's committed 100 episodes per scene, counted from its CSV."""
    committed = pd.read_csv(agent / "episodes.csv")
    return committed.assign(ok=committed["outcome"] == "success").groupby("scene")["ok"].mean()


def test_a_slice_of_the_study_on_a_one_agent_zoo_traces_every_number_to_an_independent_recount(tmp_path):
    zoo = tmp_path / "zoo"
    zoo.mkdir()
    (zoo / AGENT.name).symlink_to(AGENT)
    settings = StudySettings(ss_episodes=1, heldout_scenes=3, heldout_episodes=1, sensor_episodes=3, barn_worlds=3,
                             n_boot=50, workers=1, label="test")  # fmt: skip
    path = run_study(["all"], settings, tmp_path / "out", zoo=zoo, findings=tmp_path / "doc" / "findings.md",
                     progress=False, curricula=tmp_path / "no-arms")  # fmt: skip
    assert check_numbers(path) >= 10
    text = path.read_text()
    for name in EXPERIMENTS:
        assert f"### {name}" in text
    tables = tmp_path / "doc" / "findings" / "tables"
    points = pd.read_csv(tables / "paper12_points.csv")
    # SR per scene is the committed episodes' success share (all 100), recounted here from the CSV
    assert points.set_index("scene")["sr"].to_dict() == pytest.approx(committed_sr(AGENT).to_dict())
    # the Spearman quoted is scipy's over the same points
    corr = pd.read_csv(tables / "sslocal_correlations.csv").set_index("rule")
    keep = points["ss_local_skip"].notna()
    rho = scipy.stats.spearmanr(points.loc[keep, "ss_local_skip"], points.loc[keep, "sr"]).statistic
    assert corr.loc["skip", "spearman"] == pytest.approx(rho)
    # Table II: 7 settings x 1 agent, the pooled interval is Wilson's of the recounted episodes
    sensors = pd.read_csv(tables / "sensors.csv")
    assert sorted(zip(sensors["fov_deg"], sensors["beams"], strict=True)) == sorted(
        ((360, 360), (360, 260), (360, 160), (360, 60), (360, 30), (270, 270), (180, 180)))
    row = sensors[(sensors["fov_deg"] == 360) & (sensors["beams"] == 30)].iloc[0]
    runs = sorted((tmp_path / "out" / "runs" / "sensors").glob("*-fov360-b30"))
    episodes = pd.read_csv(runs[0] / "episodes.csv")
    assert len(episodes) == 3 and row["n"] == 3
    assert (row["sr_low"], row["sr_high"]) == pytest.approx(
        wilson_interval(int((episodes["outcome"] == "success").sum()), 3))
    # BARN: three worlds spread over the numbering, one episode each, driven as the agent's own robot; SR recounted
    barn_runs = tmp_path / "out" / "runs" / "barn" / AGENT.name
    barn_episodes = pd.read_csv(barn_runs / "episodes.csv")
    assert sorted(barn_episodes["scene"]) == ["world_000", "world_150", "world_299"]
    assert json.loads((barn_runs / "manifest.json").read_text())["config"]["robot"] == "paper"
    barn_sr = pd.read_csv(tables / "barn_sr.csv")
    assert barn_sr["sr"].tolist() == pytest.approx([(barn_episodes["outcome"] == "success").mean()])
    # the transfer goal is per scene: the agents' mean prediction against their mean SR, recounted with scipy
    test_points = pd.read_csv(tables / "transfer_test_points.csv")
    per_scene = test_points.groupby("scene")[["predicted_sr", "sr"]].mean()
    transfer_score = pd.read_csv(tables / "transfer_score.csv").iloc[0]
    assert transfer_score["n_scenes"] == len(per_scene) == 3
    scored = pd.read_csv(tables / "transfer_test_scenes.csv").set_index("scene")
    pd.testing.assert_frame_equal(scored[per_scene.columns], per_scene)
    if per_scene["sr"].nunique() > 1:  # one episode a scene may succeed everywhere: no rank correlation then
        assert transfer_score["test_scene_spearman"] == pytest.approx(
            scipy.stats.spearmanr(per_scene["predicted_sr"], per_scene["sr"]).statistic)
    else:
        assert math.isnan(transfer_score["test_scene_spearman"])
    # a second call reuses every run and cache and writes the same numbers
    again = run_study(["all"], settings, tmp_path / "out", zoo=zoo, findings=tmp_path / "doc2" / "findings.md",
                      progress=False, curricula=tmp_path / "no-arms")  # fmt: skip
    assert json.loads((again.parent / "findings" / "numbers.json").read_text()) == json.loads(
        (path.parent / "findings" / "numbers.json").read_text())


def test_the_committed_findings_quote_only_numbers_of_their_tables():
    assert FINDINGS.exists(), "docs/findings.md is generated by `scenebench study all` (README) and committed"
    assert check_numbers(FINDINGS) >= 20
    text = FINDINGS.read_text()
    for name in EXPERIMENTS:
        assert re.search(rf"^### {name}$", text, re.M), f"findings.md lacks the {name} experiment"
    assert "Generated by `scenebench study" in text


def test_a_dense_agent_is_compared_with_the_local_map_on_paper12_and_stays_out_of_the_held_out_runs(tmp_path):
    zoo = tmp_path / "zoo"
    zoo.mkdir()
    for agent in (LOCAL_DQN, DENSE_DQN):
        (zoo / agent.name).symlink_to(agent)
    settings = StudySettings(ss_episodes=1, heldout_scenes=2, heldout_episodes=1, n_boot=50, workers=1, label="test")
    path = run_study(["sslocal", "observations", "generalization", "heldout"], settings, tmp_path / "out", zoo=zoo,
                     findings=tmp_path / "doc" / "findings.md", progress=False)  # fmt: skip
    numbers = json.loads((path.parent / "findings" / "numbers.json").read_text())
    assert check_numbers(path) == len(numbers)
    for key in ("observations.gap.dqn.dense.low.gap", "generalization.dense.spearman", "sslocal.spearman"):
        assert key in numbers, key
    tables = tmp_path / "doc" / "findings" / "tables"
    # the gap in the lower-SS_global half of the 8 scenes is the plain SR difference there, recounted from the CSVs;
    # one agent a group gives no interval and so no verdict
    observed = pd.read_csv(tables / "observations.csv")
    low = observed.drop_duplicates("scene").sort_values("ss_global", kind="stable")["scene"].iloc[:4]
    gaps = pd.read_csv(tables / "observations_gap.csv").set_index("scenes")
    expected = committed_sr(LOCAL_DQN)[low].mean() - committed_sr(DENSE_DQN)[low].mean()
    assert gaps.loc["low", "gap"] == pytest.approx(expected)
    assert math.isnan(gaps.loc["low", "low"])
    text = path.read_text()
    assert re.search(r"### observations\n(?:.*\n)*?\*\*Verdict:\*\* not tested\.", text)
    assert "Too few agents for a verdict on dqn/dense" in text
    # Fig. "gener": the dense agent's Spearman of SR with SS_local is scipy's over its 12 points
    points = pd.read_csv(tmp_path / "out" / "tables" / "paper12_points.csv")
    dense = points[(points["observation"] == "dense") & points["ss_local_skip"].notna()]
    general = pd.read_csv(tables / "generalization.csv").set_index("observation")
    assert general.loc["dense", "spearman"] == pytest.approx(
        scipy.stats.spearmanr(dense["ss_local_skip"], dense["sr"]).statistic)
    # Fig. "simulation" pools the local-map agent only; heldout ran it alone
    corr = pd.read_csv(tables / "sslocal_correlations.csv").set_index("rule")
    local = points[(points["observation"] == "local_map") & points["ss_local_skip"].notna()]
    assert corr.loc["skip", "n"] == len(local) and len(local) < len(points)
    assert sorted(p.name for p in (tmp_path / "out" / "runs" / "heldout").iterdir()) == [LOCAL_DQN.name]
