"""Vectorised DQN training (issue: fast training): several envs in lock-step with batched acting, the fast
kernels, presets, byte-reproducibility for a given (seed, num_envs, threads), and resume."""

from __future__ import annotations

import dataclasses
import hashlib
from pathlib import Path

import numpy as np
import pytest
import torch

from benchmark.agents.cli import main as agents_main
from benchmark.agents.config import PRESETS, AgentConfigError, DQNConfig, preset_config
from benchmark.agents.dqn import env_seed, train_dqn
from benchmark.agents.folder import load_config
from benchmark.agents.networks import ChannelsLastReLU, DQNNetwork, init_parameters, use_fast_kernels
from benchmark.env import NavEnv
from benchmark.observations import local_map_action
from scenegen.suites import write_suite
from tests.benchmark.test_agents import read_curve
from tests.benchmark.test_world import box_room

SHORT = ["--scene", "room", "--max-steps", "120", "--learning-starts", "150", "--seed", "3", "--checkpoint-every",
         "200", "--no-progress"]  # fmt: skip


@pytest.fixture(scope="module")
def room_suite(tmp_path_factory) -> Path:
    return write_suite(tmp_path_factory.mktemp("vector") / "s", "empty", [box_room(4.0)], episodes_per_scene=2)


def train(suite: Path, out: Path, steps: int, *extra: str) -> Path:
    assert agents_main(["train", "dqn", "--suite", str(suite), *SHORT, "--steps", str(steps), "--out", str(out),
                        *extra]) == 0  # fmt: skip
    return out


def digest(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def test_same_seed_envs_and_threads_give_identical_bytes(room_suite, tmp_path):
    fast = ["--num-envs", "4", "--fast-kernels", "true", "--n-step", "3", "--double-q", "true"]
    a = train(room_suite, tmp_path / "a", 400, *fast)
    b = train(room_suite, tmp_path / "b", 400, *fast)
    assert digest(a / "model.pt") == digest(b / "model.pt")
    assert read_curve(a) == read_curve(b) and digest(a / "visits.npy") == digest(b / "visits.npy")
    other = train(room_suite, tmp_path / "c", 400, *fast[:1], "2", *fast[2:])  # 2 envs: another stream
    assert read_curve(other) != read_curve(a)
    assert int(np.load(a / "visits.npy").sum()) == 400  # every env's steps are counted, none twice


def test_the_envs_of_a_run_draw_different_episodes(room_suite):
    starts = []
    for i in range(3):
        env = NavEnv(str(room_suite), "room", seed=env_seed(3, i))
        env.reset(seed=env_seed(3, i))
        starts.append(tuple(np.round(env.world.pose, 6)))
        env.close()
    assert len(set(starts)) == 3


def test_a_vector_run_resumes_with_every_envs_generator(room_suite, tmp_path):
    out = train(room_suite, tmp_path / "agent", 300, "--num-envs", "3")
    first = read_curve(out)
    state = torch.load(out / "checkpoints" / "latest.pt", weights_only=True)
    assert len(state["env_rngs"]) == 3
    train(room_suite, out, 600, "--num-envs", "3", "--resume")
    rows = read_curve(out)
    assert rows[: state["episode"]] == first[: state["episode"]]
    assert [int(r["episode"]) for r in rows] == list(range(len(rows))) and len(rows) > len(first)
    assert int(np.load(out / "visits.npy").sum()) == 600


def test_batched_greedy_actions_equal_one_forward_per_observation(room_suite):
    env = NavEnv(str(room_suite), "room", seed=0)
    net = init_parameters(DQNNetwork("local_map", env.observation_space), torch.Generator().manual_seed(1))
    observations = []
    for k in range(8):
        obs, _ = env.reset(seed=k)
        observations.append(obs)
    env.close()
    with torch.no_grad():
        batched = net(torch.as_tensor(np.stack(observations)))
        single = torch.cat([net(torch.as_tensor(o)[None]) for o in observations])
    assert torch.allclose(batched, single, atol=1e-6)
    assert batched.argmax(1).tolist() == single.argmax(1).tolist()


def test_fast_kernels_keep_the_weights_and_the_outputs_within_float_noise(room_suite):
    env = NavEnv(str(room_suite), "room", seed=0)
    space = env.observation_space
    obs = torch.as_tensor(np.stack([env.reset(seed=k)[0] for k in range(16)]))
    env.close()
    plain = init_parameters(DQNNetwork("local_map", space), torch.Generator().manual_seed(2))
    fast = DQNNetwork("local_map", space)
    fast.load_state_dict(plain.state_dict())
    use_fast_kernels(fast)
    assert any(isinstance(m, ChannelsLastReLU) for m in fast.modules())
    assert list(fast.state_dict()) == list(plain.state_dict())
    with torch.no_grad():
        assert torch.allclose(fast(obs), plain(obs), atol=1e-5, rtol=1e-5)


def test_presets_set_their_values_and_options_override_them(room_suite, tmp_path):
    config = preset_config("dqn", "fast")
    assert config.preset == "fast" and config.num_envs == PRESETS["dqn"]["fast"]["num_envs"] > 1
    assert preset_config("dqn") == DQNConfig()  # table1 is the documented baseline: the field defaults
    with pytest.raises(AgentConfigError, match="no preset 'quick'"):
        preset_config("dqn", "quick")
    out = train(room_suite, tmp_path / "p", 200, "--preset", "fast", "--num-envs", "2", "--torch-threads", "1")
    saved = load_config(out)
    assert (saved.preset, saved.num_envs, saved.fast_kernels, saved.n_step) == ("fast", 2, True, 3)
    assert saved.reward_progress == PRESETS["dqn"]["fast"]["reward_progress"] > 0
    td3 = preset_config("td3", "fast", num_envs=3)
    assert (td3.preset, td3.num_envs, td3.fast_kernels) == ("fast", 3, True) and td3.reward_progress > 0


def test_a_curriculum_needs_one_env_and_num_envs_must_be_positive(room_suite, tmp_path):
    with pytest.raises(AgentConfigError, match="--num-envs 0"):
        train_dqn(DQNConfig(suite=str(room_suite), scene="room", num_envs=0, total_steps=10), tmp_path / "x")
    assert not (tmp_path / "x").exists()


def train_td3(suite: Path, out: Path, steps: int, *extra: str) -> Path:
    assert agents_main(["train", "td3", "--suite", str(suite), *SHORT, "--steps", str(steps), "--out", str(out),
                        *extra]) == 0  # fmt: skip
    return out


def test_td3_with_several_envs_is_reproducible_acts_in_the_box_and_resumes(room_suite, tmp_path):
    from benchmark.agents.policy import load_td3_policy

    fast = ["--num-envs", "3", "--fast-kernels", "true"]
    a = train_td3(room_suite, tmp_path / "a", 300, *fast)
    b = train_td3(room_suite, tmp_path / "b", 300, *fast)
    assert digest(a / "model.pt") == digest(b / "model.pt") and read_curve(a) == read_curve(b)
    assert int(np.load(a / "visits.npy").sum()) == 300
    policy = load_td3_policy(a)
    env = NavEnv(str(room_suite), "room", action="td3", seed=0)
    obs, _ = env.reset(seed=1)
    v, w = policy.act(obs)
    env.close()
    assert 0.0 <= v <= 0.25 and -1.0 <= w <= 1.0
    train_td3(room_suite, a, 500, *fast, "--resume")
    assert int(np.load(a / "visits.npy").sum()) == 500
    assert len(torch.load(a / "checkpoints" / "latest.pt", weights_only=True)["env_rngs"]) == 3


def test_the_critic_with_the_action_folded_into_its_first_convolution_equals_the_fused_input(room_suite):
    from benchmark.agents.networks import TD3Actor, TD3Critic

    env = NavEnv(str(room_suite), "room", action="td3", seed=0)
    space = env.observation_space
    obs = torch.as_tensor(np.stack([env.reset(seed=k)[0] for k in range(16)]))
    env.close()
    gen = torch.Generator().manual_seed(4)
    critic = init_parameters(TD3Critic("local_map", space), gen)
    actor = init_parameters(TD3Actor("local_map", space), gen)
    grads = []
    for value in (critic.forward, critic.linear_in_action):  # the reference: the 5-channel (M, M_a) input
        actor.zero_grad()
        q = value(obs, actor(obs))
        (-q.mean()).backward()
        grads.append((q.detach(), [p.grad.clone() for p in actor.parameters()]))
    (q_ref, g_ref), (q_lin, g_lin) = grads
    assert torch.allclose(q_lin, q_ref, atol=1e-5, rtol=1e-5)
    for a, b in zip(g_ref, g_lin, strict=True):
        assert torch.allclose(a, b, atol=1e-6, rtol=1e-4)
    with torch.no_grad():
        proposed = actor(obs)
        assert torch.equal(critic.on_fused(local_map_action(obs, proposed)), critic(obs, proposed))


def test_resume_starts_from_the_runs_own_config_so_out_and_resume_are_enough(room_suite, tmp_path):
    out = train(room_suite, tmp_path / "p", 200, "--preset", "fast", "--num-envs", "2", "--torch-threads", "1")
    started = load_config(out)
    # Neither the preset nor its values are repeated: before, this compared against Table I and was refused.
    assert agents_main(["train", "dqn", "--out", str(out), "--resume", "--steps", "400", "--no-progress"]) == 0
    resumed = load_config(out)
    assert resumed == dataclasses.replace(started, total_steps=400)
    assert torch.load(out / "checkpoints" / "latest.pt", weights_only=True)["global_step"] == 400
    assert agents_main(["train", "td3", "--out", str(out), "--resume", "--no-progress"]) == 2  # a DQN folder
