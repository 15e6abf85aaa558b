"""The env with the tools the field already uses (issue 22): Stable-Baselines3 DQN and PPO train on it, alone and on a
``SubprocVecEnv``; Gymnasium's ``RecordEpisodeStatistics`` reports what the env returned; actions are named by type.
Before the fix ``DQN('MlpPolicy', env).learn(2000)`` died on ``info["episode"]`` being an int."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import gymnasium
import numpy as np
import pytest
import torch

import benchmark  # noqa: F401  - registers scenebench/Nav-v0
from benchmark.env import NavEnv
from benchmark.errors import ActionError

sb3 = pytest.importorskip("stable_baselines3")  # a dev dependency (pyproject's [dev]); CI installs it

REPO = Path(__file__).resolve().parents[2]
SCENE = {"suite": "paper12-v0", "scene": "a", "observation": "local_map"}


@pytest.fixture(autouse=True)
def one_torch_thread():
    threads = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(threads)


def test_the_registration_has_a_step_limit() -> None:
    assert gymnasium.spec("scenebench/Nav-v0").max_episode_steps == 2000


def test_sb3_dqn_learns_on_the_registered_env() -> None:
    env = gymnasium.make("scenebench/Nav-v0", **SCENE)
    model = sb3.DQN("MlpPolicy", env, learning_starts=200, buffer_size=5000, seed=0, device="cpu")
    model.learn(2000)
    assert model.num_timesteps == 2000
    # SB3's Monitor read the episode statistics of every finished episode (random DQN ends many in 2000 steps)
    assert len(model.ep_info_buffer) >= 1 and all({"r", "l"} <= set(e) for e in model.ep_info_buffer)
    assert sum(e["l"] for e in model.ep_info_buffer) <= 2000


def test_sb3_ppo_cnn_policy_on_a_subproc_vec_env() -> None:
    from stable_baselines3.common.env_util import make_vec_env
    from stable_baselines3.common.preprocessing import is_image_space
    from stable_baselines3.common.vec_env import SubprocVecEnv

    # "module:id" makes each worker process import benchmark (which registers the id) before it builds the env
    venv = make_vec_env("benchmark:scenebench/Nav-v0", n_envs=2, vec_env_cls=SubprocVecEnv, seed=0,
                        env_kwargs={**SCENE, "action": "continuous", "image_dtype": "uint8"})  # fmt: skip
    try:
        assert is_image_space(venv.observation_space) and venv.observation_space.shape == (3, 60, 60)
        model = sb3.PPO("CnnPolicy", venv, n_steps=64, batch_size=64, n_epochs=1, seed=0, device="cpu")
        model.learn(256)
        assert model.num_timesteps == 256
    finally:
        venv.close()


def test_record_episode_statistics_reports_the_envs_rewards_and_length() -> None:
    env = gymnasium.wrappers.RecordEpisodeStatistics(NavEnv(**SCENE, action="discrete-3"))
    try:
        _, info = env.reset(seed=0, options={"episode": 3})
        assert "episode" not in info and info["episode_index"] == 3
        total, steps, done = 0.0, 0, False
        while not done:
            _, reward, terminated, truncated, info = env.step(1)  # straight ahead until something happens
            total, steps, done = total + reward, steps + 1, terminated or truncated
        assert info["episode"]["l"] == steps and info["episode"]["r"] == pytest.approx(total)
        assert info["outcome"] in ("success", "collision", "timeout") and info["episode_index"] == 3
    finally:
        env.close()


def test_uint8_images_are_the_float_observation_times_255() -> None:
    floats, bytes_ = NavEnv(**SCENE), NavEnv(**SCENE, image_dtype="uint8")
    try:
        a, _ = floats.reset(options={"episode": 5})
        b, _ = bytes_.reset(options={"episode": 5})
        space = bytes_.observation_space
        assert b.dtype == np.uint8 and space.dtype == np.uint8 and space.high.max() == 255
        np.testing.assert_array_equal(b, (a * 255).astype(np.uint8))
        for action in (0, 1, 2, 1):
            a = floats.step(action)[0]
            b = bytes_.step(action)[0]
            np.testing.assert_array_equal(b, (a * 255).astype(np.uint8))
    finally:
        floats.close()
        bytes_.close()


def test_actions_are_named_by_type_with_the_papers_names_as_aliases() -> None:
    for name, space in (("discrete-3", gymnasium.spaces.Discrete), ("dqn", gymnasium.spaces.Discrete),
                        ("continuous", gymnasium.spaces.Box), ("td3", gymnasium.spaces.Box)):  # fmt: skip
        env = NavEnv(**SCENE, action=name)
        assert isinstance(env.action_space, space)
        env.close()
    with pytest.raises(ActionError, match="'discrete-3'"):
        NavEnv(**SCENE, action="discrete")


def _run(args: list[str]) -> subprocess.CompletedProcess[str]:
    env = {**os.environ, "OMP_NUM_THREADS": "1"}  # torch's thread count: two test workers share two cores
    return subprocess.run([sys.executable, *args], capture_output=True, text=True, timeout=600, cwd=REPO, env=env)


def test_the_sb3_example_runs_as_written() -> None:
    done = _run([str(REPO / "examples" / "sb3_dqn.py"), "--steps", "600", "--episodes", "1"])
    assert done.returncode == 0, done.stderr[-2000:]
    assert "trained 600 steps" in done.stdout


def test_the_readmes_sb3_snippet_runs_as_written(tmp_path: Path) -> None:
    readme = (REPO / "README.md").read_text()
    section = readme[readme.index("### Gymnasium and Stable-Baselines3"):]
    snippet = section.split("```python\n", 1)[1].split("```", 1)[0]
    (tmp_path / "snippet.py").write_text(snippet)
    done = _run([str(tmp_path / "snippet.py")])
    assert done.returncode == 0, done.stderr[-2000:]
