"""DRL agents: network shapes and ranges, a TD step, short training runs and their artefacts, checkpoints,
visit counts, resume, and loading an agent as a runner policy."""

from __future__ import annotations

import csv
import dataclasses
import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import torch
import torch.nn.functional as F

from benchmark.agents.cli import main as agents_main
from benchmark.agents.config import AgentConfigError, DQNConfig, TD3Config, config_from_dict, config_to_dict
from benchmark.agents.dqn import train_dqn
from benchmark.agents.folder import prepare_folder
from benchmark.agents.networks import APRec, DQNNetwork, TD3Actor, TD3Critic, init_parameters
from benchmark.agents.policy import load_dqn_policy, load_td3_policy
from benchmark.agents.replay import ReplayBuffer
from benchmark.agents.select import _promote, select_checkpoint
from benchmark.agents.visits import VisitGrid
from benchmark.env import DQN_ACTIONS, NavEnv
from benchmark.observations import get_observation
from benchmark.policies import check_policy, load_policy
from scenegen.curriculum import CurriculumSchedule
from scenegen.mapio import OccupancyMap
from scenegen.suites import write_suite
from tests.benchmark.test_world import box_room

OBSERVATIONS = (
    "local_map", "dense", "sparse", "minpool", "ipaprec", "local_map_va", "local_map_op_vg_va", "local_map_o_vg",
)  # fmt: skip
SHORT = ["--suite", "", "--scene", "room", "--max-steps", "120", "--learning-starts", "150", "--seed", "3"]


def batch_of(space, n: int, seed: int = 0):
    space.seed(seed)
    samples = [space.sample() for _ in range(n)]
    if isinstance(samples[0], dict):
        return {k: torch.as_tensor(np.stack([s[k] for s in samples])) for k in samples[0]}
    return torch.as_tensor(np.stack(samples))


@pytest.fixture(scope="module")
def room_suite(tmp_path_factory) -> Path:
    return write_suite(tmp_path_factory.mktemp("agents") / "s", "empty", [box_room(4.0)], episodes_per_scene=2)


def train(suite: Path, algo: str, out: Path, steps: int, *extra: str) -> Path:
    args = [a if a else str(suite) for a in SHORT]
    rc = agents_main(["train", algo, *args, "--steps", str(steps), "--checkpoint-every", "200", "--out", str(out),
                      "--no-progress", *extra])  # fmt: skip
    assert rc == 0
    return out


def read_curve(folder: Path) -> list[dict[str, str]]:
    with (folder / "curve.csv").open(newline="") as f:
        return list(csv.DictReader(f))


@pytest.fixture(scope="module")
def dqn_dir(room_suite, tmp_path_factory) -> Path:
    return train(room_suite, "dqn", tmp_path_factory.mktemp("dqn") / "agent", 400, "--n-step", "3")


@pytest.mark.parametrize("name", OBSERVATIONS)
def test_networks_give_three_q_values_a_boxed_action_and_one_value_per_sample(name):
    space = get_observation(name).space()
    obs = batch_of(space, 5)
    q = DQNNetwork(name, space)(obs)
    actions = TD3Actor(name, space)(obs)
    value = TD3Critic(name, space)(obs, actions)
    assert q.shape == (5, 3) and actions.shape == (5, 2) and value.shape == (5,)


def test_td3_actor_keeps_v_in_0_to_025_and_w_in_minus1_to_1_even_when_saturated():
    space = get_observation("local_map").space()
    actor = TD3Actor("local_map", space)
    with torch.no_grad():
        for p in actor.head.parameters():
            p.mul_(1e3)  # drive Tanh into saturation
        actions = actor(batch_of(space, 64))
    v, w = actions[:, 0], actions[:, 1]
    assert float(v.min()) >= 0.0 and float(v.max()) <= 0.25
    assert float(w.min()) >= -1.0 and float(w.max()) <= 1.0
    with torch.no_grad():
        last = actor.head[-1]
        last.weight.zero_()
        last.bias.copy_(torch.tensor([100.0, -100.0]))
        high_v = actor(batch_of(space, 1))[0]
        last.bias.copy_(torch.tensor([-100.0, 100.0]))
        low_v = actor(batch_of(space, 1))[0]
    assert high_v.tolist() == [0.25, -1.0] and low_v.tolist() == [0.0, 1.0]  # both ends are reachable


def test_aprec_starts_as_the_reciprocal_of_the_range():
    layer = APRec(3)
    assert torch.allclose(layer(torch.tensor([[0.5, 1.0, 2.0]])), torch.tensor([[2.0, 1.0, 0.5]]))
    assert torch.equal(layer.beta.detach(), torch.full((3,), -1.0))


def test_same_generator_seed_gives_the_same_weights_and_another_seed_does_not():
    space = get_observation("local_map").space()

    def weights(seed):
        net = init_parameters(DQNNetwork("local_map", space), torch.Generator().manual_seed(seed))
        return torch.cat([p.flatten() for p in net.parameters()])

    assert torch.equal(weights(1), weights(1)) and not torch.equal(weights(1), weights(2))


def test_one_adam_step_lowers_the_dqn_td_loss_on_a_fixed_batch():
    space = get_observation("local_map").space()
    q = init_parameters(DQNNetwork("local_map", space), torch.Generator().manual_seed(0))
    obs = batch_of(space, 32)
    actions = torch.arange(32) % 3
    target = torch.linspace(-1.0, 1.0, 32)
    optimizer = torch.optim.Adam(q.parameters(), lr=1e-3)

    def loss():
        return F.smooth_l1_loss(q(obs).gather(1, actions[:, None]).squeeze(1), target)

    before = loss()
    optimizer.zero_grad()
    before.backward()
    optimizer.step()
    assert loss().item() < before.item()


def test_one_adam_step_lowers_the_td3_critic_loss_on_a_fixed_batch():
    space = get_observation("local_map").space()
    critic = init_parameters(TD3Critic("local_map", space), torch.Generator().manual_seed(0))
    obs = batch_of(space, 32)
    actions = torch.stack([torch.linspace(0, 0.25, 32), torch.linspace(-1, 1, 32)], dim=1)
    target = torch.linspace(-5.0, 5.0, 32)
    optimizer = torch.optim.Adam(critic.parameters(), lr=1e-3)
    before = F.mse_loss(critic(obs, actions), target)
    optimizer.zero_grad()
    before.backward()
    optimizer.step()
    assert F.mse_loss(critic(obs, actions), target).item() < before.item()


def test_replay_buffer_returns_bit_packed_maps_exactly():
    space = get_observation("local_map_o_vg").space()
    buffer = ReplayBuffer(10, space, (), np.int64)
    obs = {"map": (np.arange(3600).reshape(1, 60, 60) % 7 == 0).astype(np.float32), "vector": np.array([0.3, -0.2])}
    buffer.add(obs, 2, 0.5, 0.99, obs)
    got = buffer.sample(4, np.random.default_rng(0))
    assert np.array_equal(got["obs"]["map"][0], obs["map"]) and np.allclose(got["next_obs"]["vector"][0], [0.3, -0.2])
    assert got["actions"].tolist() == [2] * 4 and np.allclose(got["discounts"], 0.99)


def test_a_full_replay_ring_loaded_into_a_bigger_buffer_keeps_every_transition_oldest_first(tmp_path):
    space = get_observation("sparse").space()
    small = ReplayBuffer(5, space, (), np.int64)
    for i in range(7):  # wraps: holds transitions 2..6, the oldest (2) at index 2
        small.add(np.full(space.shape, i, np.float32), i % 3, float(i), 0.99, np.full(space.shape, i, np.float32))
    small.save(tmp_path / "r.npz")
    big = ReplayBuffer(8, space, (), np.int64)
    big.load(tmp_path / "r.npz")
    assert big.size == 5 and big.rewards[:5].tolist() == [2.0, 3.0, 4.0, 5.0, 6.0]
    big.add(np.full(space.shape, 7, np.float32), 1, 7.0, 0.99, np.full(space.shape, 7, np.float32))
    assert big.size == 6 and big.rewards[:6].tolist() == [2.0, 3.0, 4.0, 5.0, 6.0, 7.0]
    same = ReplayBuffer(5, space, (), np.int64)
    same.load(tmp_path / "r.npz")  # same capacity: the ring as it was, next write over the oldest
    assert same.rewards.tolist() == small.rewards.tolist() and same.pos == small.pos == 2


def test_resume_may_lengthen_the_episode_limit_and_lower_the_rate_and_records_both(room_suite, tmp_path):
    out = train(room_suite, "dqn", tmp_path / "agent", 300)
    step = torch.load(out / "checkpoints" / "latest.pt", weights_only=False)["global_step"]
    train(room_suite, "dqn", out, 500, "--resume", "--max-steps", "200", "--learning-rate", "2e-5")
    meta = json.loads((out / "config.json").read_text())
    assert meta["config"]["max_steps"] == 200 and meta["config"]["total_steps"] == 500
    assert meta["resumes"] == [
        {"global_step": step, "git_commit": meta["resumes"][0]["git_commit"],
         "changed": {"learning_rate": [1e-4, 2e-5], "max_steps": [120, 200], "total_steps": [300, 500]}}
    ]  # fmt: skip
    # The optimiser runs at the new rate (its saved state carried the old one).
    state = torch.load(out / "checkpoints" / "latest.pt", weights_only=False)
    assert [g["lr"] for g in state["optimizer"]["param_groups"]] == [2e-5]


def test_a_learning_rate_schedule_ends_at_its_end_rate_and_a_flat_one_changes_nothing(room_suite, tmp_path):
    # 300 steps, an update every 4 after step 150 (SHORT): the last update, at step 300, runs at the end rate exactly
    out = train(room_suite, "dqn", tmp_path / "decay", 300, "--learning-rate", "1e-3", "--learning-rate-end", "1e-4")
    state = torch.load(out / "checkpoints" / "latest.pt", weights_only=False)
    assert state["global_step"] == 300
    assert [g["lr"] for g in state["optimizer"]["param_groups"]] == [pytest.approx(1e-4, rel=1e-12)]
    # a schedule from a rate to itself is the constant rate, byte for byte; the decaying one learns differently
    flat = train(room_suite, "dqn", tmp_path / "flat", 300, "--learning-rate", "1e-3", "--learning-rate-end", "1e-3")
    const = train(room_suite, "dqn", tmp_path / "const", 300, "--learning-rate", "1e-3")
    assert (flat / "curve.csv").read_bytes() == (const / "curve.csv").read_bytes()
    assert (flat / "model.pt").read_bytes() == (const / "model.pt").read_bytes()
    assert (out / "model.pt").read_bytes() != (const / "model.pt").read_bytes()


def test_visit_grid_counts_the_robot_centre_pixel_with_row_zero_on_top():
    grid = VisitGrid(OccupancyMap(np.zeros((200, 200), np.uint8), 0.05, (0.0, 0.0, 0.0)))
    grid.add(0.01, 9.99)
    grid.add(5.0, 0.01)
    assert grid.counts[0, 0] == 1 and grid.counts[199, 100] == 1 and grid.counts.sum() == 2
    # At 0.1 m/px the same points fall in the cells of a 100 x 100 grid: the grid's resolution, not 0.05 m
    coarse = VisitGrid(OccupancyMap(np.zeros((100, 100), np.uint8), 0.1, (0.0, 0.0, 0.0)))
    coarse.add(0.01, 9.99)
    coarse.add(5.0, 0.01)
    assert coarse.counts[0, 0] == 1 and coarse.counts[99, 50] == 1


def test_config_round_trips_and_rejects_unknown_keys():
    config = DQNConfig(total_steps=10, n_step=3)
    assert config_from_dict(config_to_dict(config)) == config
    with pytest.raises(AgentConfigError, match="lerning_rate"):
        config_from_dict({"kind": "dqn", "lerning_rate": 1.0})


def test_short_dqn_run_writes_every_artefact(dqn_dir):
    for name in ("config.json", "model.pt", "curve.csv", "visits.npy", "checkpoints/latest.pt",
                 "checkpoints/latest_replay.npz"):  # fmt: skip
        assert (dqn_dir / name).is_file(), name
    assert list((dqn_dir / "checkpoints").glob("step_*.pt"))
    meta = json.loads((dqn_dir / "config.json").read_text())
    assert meta["config"]["kind"] == "dqn" and meta["config"]["n_step"] == 3 and "git_commit" in meta
    rows = read_curve(dqn_dir)
    assert rows and list(rows[0]) == ["episode", "steps", "total_steps", "return", "outcome", "rolling_sr",
                                      "exploration", "loss"]  # fmt: skip
    assert [int(r["episode"]) for r in rows] == list(range(len(rows)))
    assert {r["outcome"] for r in rows} <= {"success", "collision", "timeout"}


def test_visit_counts_sum_to_the_number_of_training_steps(dqn_dir, room_suite):
    visits = np.load(dqn_dir / "visits.npy")
    assert visits.shape == NavEnv(room_suite, "room").map.shape and visits.dtype == np.int64
    assert int(visits.sum()) == 400
    assert int(visits.sum()) >= sum(int(r["steps"]) for r in read_curve(dqn_dir))


def test_reloading_a_checkpoint_gives_identical_actions(dqn_dir):
    final = sorted((dqn_dir / "checkpoints").glob("step_*.pt"))[-1]
    a = load_dqn_policy(dqn_dir)
    b = load_dqn_policy(dqn_dir, checkpoint=str(final.relative_to(dqn_dir)))
    space = get_observation("local_map").space()
    space.seed(5)
    for _ in range(20):
        obs = space.sample()
        assert a.act(obs) == b.act(obs)
        assert a.act(obs) in DQN_ACTIONS
        assert torch.equal(a.network(torch.as_tensor(obs)[None]), b.network(torch.as_tensor(obs)[None]))


def test_a_trained_agent_is_a_runner_policy(dqn_dir):
    policy = load_policy(f"dqn:{dqn_dir}")
    check_policy(policy)
    assert policy.observation.name == "local_map"
    with pytest.raises(AgentConfigError, match="dqn agent"):
        load_td3_policy(dqn_dir)


def test_resume_continues_the_curve_and_the_visit_counts(room_suite, tmp_path):
    out = train(room_suite, "dqn", tmp_path / "agent", 300)
    first = read_curve(out)
    checkpoint_episode = torch.load(out / "checkpoints" / "latest.pt", weights_only=False)["episode"]
    train(room_suite, "dqn", out, 600, "--resume")
    rows = read_curve(out)
    assert rows[:checkpoint_episode] == first[:checkpoint_episode]
    assert [int(r["episode"]) for r in rows] == list(range(len(rows))) and len(rows) > len(first)
    assert int(rows[-1]["total_steps"]) > int(first[-1]["total_steps"])
    assert int(np.load(out / "visits.npy").sum()) == 600


def test_resume_refuses_a_changed_hyperparameter_in_one_line(room_suite, dqn_dir, capsys):
    args = [a if a else str(room_suite) for a in SHORT]
    rc = agents_main(["train", "dqn", *args, "--n-step", "3", "--gamma", "0.9", "--out", str(dqn_dir), "--resume"])
    assert rc == 2 and "gamma" in capsys.readouterr().err
    with pytest.raises(AgentConfigError, match="already holds an agent"):
        train_dqn(DQNConfig(suite=str(room_suite), scene="room"), dqn_dir)


def test_the_same_seed_gives_the_same_curve(room_suite, tmp_path):
    a = train(room_suite, "dqn", tmp_path / "a", 250)
    b = train(room_suite, "dqn", tmp_path / "b", 250)
    assert read_curve(a) == read_curve(b)
    assert np.array_equal(np.load(a / "visits.npy"), np.load(b / "visits.npy"))


def test_short_td3_run_gives_a_policy_acting_in_the_action_box(room_suite, tmp_path):
    out = train(room_suite, "td3", tmp_path / "td3", 300)
    assert all((out / n).is_file() for n in ("model.pt", "curve.csv", "visits.npy", "checkpoints/latest.pt"))
    assert int(np.load(out / "visits.npy").sum()) == 300
    policy = load_policy(f"td3:{out}")
    space = get_observation("local_map").space()
    space.seed(1)
    for _ in range(10):
        v, w = policy.act(space.sample())
        assert 0.0 <= v <= 0.25 and -1.0 <= w <= 1.0
    assert TD3Config().policy_delay == 2 and TD3Config().tau == 0.005


def test_register_adds_train_dqn_and_td3_with_every_hyperparameter():
    import argparse

    from benchmark.agents.cli import register

    parser = argparse.ArgumentParser()
    register(parser.add_subparsers(dest="command"))
    args = parser.parse_args(["train", "td3", "--out", "x", "--steps", "5", "--tau", "0.01", "--seed", "2"])
    assert (args.algorithm, args.total_steps, args.tau, args.seed, args.resume) == ("td3", 5, 0.01, 2, False)
    args = parser.parse_args(["train", "dqn", "--out", "x", "--episodes", "7", "--double-q", "true", "--resume"])
    assert (args.episodes, args.double_q, args.resume) == (7, True, True)


def test_the_trainer_advances_curriculum_stages_when_the_threshold_is_met(tmp_path):
    # Two one-scene stages; threshold 0 is met by any window of 2 episodes, so stage 1 starts at episode 2.
    suite = write_suite(
        tmp_path / "s", "two", [box_room(4.0), dataclasses.replace(box_room(4.0), id="room2")], episodes_per_scene=2
    )
    curriculum = {
        "format": "scenebench-curriculum",
        "version": 1,
        "reference": "",
        "order": "similarity",
        "params": {},
        "stages": [
            {"stage": 0, "scenes": [{"id": "room", "suite": str(suite)}]},
            {"stage": 1, "scenes": [{"id": "room2", "suite": str(suite)}]},
        ],
    }
    (tmp_path / "curriculum.json").write_text(json.dumps(curriculum))
    out = train(
        suite,
        "dqn",
        tmp_path / "agent",
        300,
        "--curriculum",
        str(tmp_path / "curriculum.json"),
        "--curriculum-window",
        "2",
        "--curriculum-threshold",
        "0.0",
        "--max-steps",
        "40",
    )
    with (out / "curriculum.csv").open(newline="") as f:
        rows = list(csv.DictReader(f))
    assert [int(r["stage"]) for r in rows[:3]] == [0, 1, 1]
    assert rows[1]["advanced"] == "1" and all(r["scene"] == "room2" for r in rows[1:])
    # Visits only count the config's own training scene ("room"), i.e. the first two episodes.
    curve = read_curve(out)
    assert int(np.load(out / "visits.npy").sum()) == sum(int(r["steps"]) for r in curve[:2])


def test_td3_follows_a_curriculum_with_several_envs_and_resumes_in_the_stage_it_reached(tmp_path):
    # Three one-scene stages, window 2, threshold 0: the stage advances after every second finished episode, in the
    # order the two lock-step envs finish them; the recorded stages must be the schedule's, also across a resume.
    rooms = [dataclasses.replace(box_room(4.0), id=name) for name in ("room", "room2", "room3")]
    suite = write_suite(tmp_path / "s", "three", rooms, episodes_per_scene=2)
    curriculum = {
        "format": "scenebench-curriculum", "version": 1, "reference": "", "order": "complexity", "params": {},
        "stages": [{"stage": k, "scenes": [{"id": r.id, "suite": str(suite)}]} for k, r in enumerate(rooms)],
    }  # fmt: skip
    (tmp_path / "curriculum.json").write_text(json.dumps(curriculum))
    extra = ["--curriculum", str(tmp_path / "curriculum.json"), "--curriculum-window", "2",
             "--curriculum-threshold", "0.0", "--max-steps", "30", "--num-envs", "2"]  # fmt: skip
    out = train(suite, "td3", tmp_path / "agent", 260, *extra)
    checkpoint_episode = torch.load(out / "checkpoints" / "latest.pt", weights_only=False)["episode"]
    with (out / "curriculum.csv").open(newline="") as f:
        before = list(csv.DictReader(f))
    assert int(before[-1]["stage"]) == 2 and checkpoint_episode >= 4  # the checkpoint lies in the last stage
    train(suite, "td3", out, 520, *extra, "--resume")
    with (out / "curriculum.csv").open(newline="") as f:
        rows = list(csv.DictReader(f))
    assert rows[:checkpoint_episode] == before[:checkpoint_episode]
    assert [int(r["episode"]) for r in rows] == list(range(1, len(rows) + 1)) and len(rows) > len(before)
    schedule = CurriculumSchedule(curriculum, window=2, threshold=0.0)
    for row in rows:
        advanced = schedule.record(row["success"] == "1")
        assert (int(row["stage"]), row["advanced"] == "1") == (schedule.stage, advanced)
        assert row["scene"] == rooms[schedule.stage].id
    assert [int(r["stage"]) for r in rows[:4]] == [0, 1, 1, 2]
    assert {r["slot"] for r in rows} == {"0", "1"}
    # Visits count only the config's own training scene ("room"): its steps are some, not all, of the 520.
    assert 0 < int(np.load(out / "visits.npy").sum()) < 520


def test_select_ships_the_best_checkpoint_on_validation_episodes_and_keeps_the_last(room_suite, tmp_path):
    out = train(room_suite, "dqn", tmp_path / "agent", 450)
    last = torch.load(out / "model.pt", weights_only=True)
    rc = agents_main(["train", "select", str(out), "--episodes", "3", "--seed", "7", "--no-progress"])
    assert rc == 0
    table = pd.read_csv(out / "validation" / "checkpoints.csv")
    steps = sorted(int(p.stem[5:]) for p in (out / "checkpoints").glob("step_*.pt"))
    assert table["step"].tolist() == steps and len(steps) >= 2
    # Each SR is the share of successes in that checkpoint's own run folder (3 validation episodes).
    for row in table.itertuples():
        run = pd.read_parquet(out / "validation" / "runs" / f"step_{row.step:08d}" / "episodes.parquet")
        assert len(run) == 3 and row.sr == pytest.approx((run["outcome"] == "success").mean(), abs=1e-4)
    best = table[table["sr"] == table["sr"].max()].iloc[-1]  # ties: the later checkpoint
    meta = json.loads((out / "config.json").read_text())
    assert meta["selected"]["global_step"] == best["step"] and meta["selected"]["validation_seed"] == 7
    shipped = torch.load(out / "model.pt", weights_only=True)["q"]
    chosen = torch.load(out / best["checkpoint"], weights_only=True)["q"]
    assert all(torch.equal(shipped[k], chosen[k]) for k in chosen)
    kept = torch.load(out / "model_last.pt", weights_only=True)["q"]
    assert all(torch.equal(kept[k], last["q"][k]) for k in kept)
    # The visit grid shipped is the chosen checkpoint's (every step up to it); the full one is kept.
    assert int(np.load(out / "visits.npy").sum()) == best["step"] == meta["selected"]["visits_up_to_step"]
    assert int(np.load(out / "visits_last.npy").sum()) == 450
    assert np.all(np.load(out / "visits_last.npy") >= np.load(out / "visits.npy"))
    # Selecting twice keeps the last weights; training on and selecting again refreshes them.
    assert agents_main(["train", "select", str(out), "--episodes", "3", "--seed", "7", "--no-progress"]) == 0
    assert all(torch.equal(torch.load(out / "model_last.pt", weights_only=True)["q"][k], last["q"][k]) for k in kept)
    # A training run resumed before a selection and ending after it leaves new last outputs under a config.json
    # that already says "selected": they are still kept as the last ones.
    late = {"q": {k: v + 1.0 for k, v in last["q"].items()}}
    torch.save(late, out / "model.pt")
    late_visits = np.load(out / "visits_last.npy") + 1
    np.save(out / "visits.npy", late_visits)
    assert agents_main(["train", "select", str(out), "--episodes", "3", "--seed", "7", "--no-progress"]) == 0
    assert all(torch.equal(torch.load(out / "model_last.pt", weights_only=True)["q"][k], late["q"][k]) for k in kept)
    assert np.array_equal(np.load(out / "visits_last.npy"), late_visits)
    train(room_suite, "dqn", out, 650, "--resume")
    newer = torch.load(out / "model.pt", weights_only=True)["q"]
    assert agents_main(["train", "select", str(out), "--episodes", "3", "--seed", "7", "--no-progress"]) == 0
    assert all(torch.equal(torch.load(out / "model_last.pt", weights_only=True)["q"][k], newer[k]) for k in newer)
    assert int(np.load(out / "visits_last.npy").sum()) == 650
    # The validation episodes are drawn afresh, not the suite's.
    validation = json.loads((out / "validation" / "suite" / "scenes" / "room" / "episodes.json").read_text())
    suite = json.loads((room_suite / "scenes" / "room" / "episodes.json").read_text())
    assert validation["episodes"][0]["start"] != suite["episodes"][0]["start"]
    # Other episodes than the cached runs': refused, and nothing cached is touched.
    before = (out / "validation" / "checkpoints.csv").read_bytes()
    for episodes, seed in ((3, 8), (4, 7)):
        with pytest.raises(AgentConfigError, match=f"--episodes {episodes} --seed {seed}") as refused:
            select_checkpoint(out, episodes=episodes, seed=seed, progress=False)
        assert "drawn with --episodes 3 --seed 7; pass those" in str(refused.value)
    assert (out / "validation" / "checkpoints.csv").read_bytes() == before


def _fake_agent(out: Path) -> dict[str, torch.Tensor]:
    """An agent folder without training: config.json, last weights and grid, one checkpoint with a visit grid
    (step 10) and one written before checkpoints carried it (step 20)."""
    prepare_folder(out, DQNConfig(total_steps=20), resume=False)
    torch.save({"global_step": 20}, out / "checkpoints" / "latest.pt")
    weights = {name: torch.full((2,), value) for name, value in (("last", 3.0), ("s10", 1.0), ("s20", 2.0))}
    torch.save({"q": {"w": weights["last"]}}, out / "model.pt")
    np.save(out / "visits.npy", np.full((4, 4), 2, np.int64))
    torch.save({"q": {"w": weights["s10"]}, "global_step": 10, "visits": torch.ones((4, 4), dtype=torch.int64)},
               out / "checkpoints" / "step_00000010.pt")  # fmt: skip
    torch.save({"q": {"w": weights["s20"]}, "global_step": 20}, out / "checkpoints" / "step_00000020.pt")
    return weights


def _pick(step: int) -> pd.Series:
    return pd.Series({"step": step, "checkpoint": f"checkpoints/step_{step:08d}.pt", "sr": 0.5})


def _w(path: Path) -> float:
    return float(torch.load(path, weights_only=True)["q"]["w"][0])


@pytest.mark.parametrize("killed_at", ["model.pt.tmp", "visits.npy.tmp", "config.json.tmp"])
def test_select_keeps_the_last_outputs_through_kills_crashed_resumes_and_old_checkpoints(
    tmp_path, monkeypatch, killed_at
):
    out = tmp_path / "agent"
    _fake_agent(out)
    # A kill while the selection writes its record or moves its copies in: the rerun keeps the last outputs.
    real_replace = Path.replace

    def killed(self: Path, target: Path) -> Path:
        if self.name == killed_at:
            raise KeyboardInterrupt
        return real_replace(self, target)

    monkeypatch.setattr(Path, "replace", killed)
    with pytest.raises(KeyboardInterrupt):
        _promote(out, _pick(10), 3, 7)
    monkeypatch.setattr(Path, "replace", real_replace)
    _promote(out, _pick(10), 3, 7)
    assert (_w(out / "model.pt"), _w(out / "model_last.pt")) == (1.0, 3.0)
    assert int(np.load(out / "visits.npy").sum()) == 16 and int(np.load(out / "visits_last.npy").sum()) == 32
    # A resume that dies before writing model.pt leaves the selection's copy under a config without "selected".
    prepare_folder(out, DQNConfig(total_steps=20), resume=True)
    assert "selected" not in json.loads((out / "config.json").read_text())
    _promote(out, _pick(10), 3, 7)
    assert _w(out / "model_last.pt") == 3.0 and int(np.load(out / "visits_last.npy").sum()) == 32
    # A checkpoint without a grid wins: visits.npy is the grid of all steps again, as config.json says.
    _promote(out, _pick(20), 3, 7)
    assert (_w(out / "model.pt"), _w(out / "model_last.pt")) == (2.0, 3.0)
    assert np.array_equal(np.load(out / "visits.npy"), np.load(out / "visits_last.npy"))
    assert json.loads((out / "config.json").read_text())["selected"]["visits_up_to_step"] is None
    # Training's new last outputs after all this are still recognised as such.
    torch.save({"q": {"w": torch.full((2,), 4.0)}}, out / "model.pt")
    _promote(out, _pick(10), 3, 7)
    assert (_w(out / "model.pt"), _w(out / "model_last.pt")) == (1.0, 4.0)
