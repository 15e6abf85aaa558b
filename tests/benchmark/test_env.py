"""The Gymnasium env: the checker on every observation, Eq. 8 rewards, terminations, episodes, bad actions."""

from __future__ import annotations

import math
import warnings

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import benchmark  # noqa: F401 - registers scenebench/Nav-v0
from benchmark.env import DQN_ACTIONS, REWARDS, NavEnv, goal_in_agent_frame
from benchmark.errors import ActionError, ObservationError, WorldError
from benchmark.observations import observation_names


@pytest.fixture(scope="module")
def env_a():
    env = NavEnv("paper12-v0", "a", action="td3")
    yield env
    env.close()


@pytest.mark.parametrize("observation", observation_names())
@pytest.mark.parametrize("action", ["dqn", "td3"])
def test_env_checker_passes_with_warnings_as_errors(observation: str, action: str) -> None:
    env = gymnasium.make("scenebench/Nav-v0", suite="paper12-v0", scene="a", observation=observation, action=action)
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            check_env(env.unwrapped, skip_render_check=True)
    finally:
        env.close()


def steer(env: NavEnv, gain: float = 2.0) -> np.ndarray:
    """A TD3 action that turns towards the goal and drives when facing it (a reference controller)."""
    _, alpha = goal_in_agent_frame(env.world.pose, env._episode.goal)
    return np.array([0.25 if abs(alpha) < 0.3 else 0.0, np.clip(gain * alpha, -1, 1)], dtype=np.float32)


def test_fixed_episode_starts_at_the_suite_pose(env_a: NavEnv) -> None:
    episode = env_a.fixed_episodes[7]
    _, info = env_a.reset(options={"episode": 7})
    assert env_a.world.pose == pytest.approx(episode.start)
    assert info["goal"] == episode.goal and info["episode_index"] == 7 and "episode" not in info


def test_random_episodes_follow_the_seed(env_a: NavEnv) -> None:
    a = env_a.reset(seed=11)[1]["pose"]
    b = env_a.reset(seed=12)[1]["pose"]
    c = env_a.reset(seed=11)[1]["pose"]
    assert a == c and a != b


def test_driving_to_the_goal_ends_in_success_with_the_success_reward() -> None:
    with NavEnv("paper12-v0", "j", action="td3") as env:
        env.reset(options={"episode": 0})
        for _ in range(env.max_steps):
            _, reward, terminated, truncated, info = env.step(steer(env))
            if terminated or truncated:
                break
        assert info["outcome"] == "success" and terminated and not truncated
        assert info["reward_terms"]["success"] == REWARDS["td3"].success
        assert reward == pytest.approx(REWARDS["td3"].success + REWARDS["td3"].step)
        assert info["distance"] < 0.25


def test_driving_into_an_obstacle_ends_in_collision_with_the_collision_reward() -> None:
    with NavEnv("paper12-v0", "e", action="dqn") as env:  # narrow corridors: straight ahead hits a block
        env.reset(options={"episode": 0})
        for _ in range(env.max_steps):
            _, reward, terminated, _, info = env.step(1)
            if terminated:
                break
        assert info["outcome"] == "collision"
        assert reward == REWARDS["dqn"].collision and info["reward_terms"]["collision"] == -1.0


def test_moving_away_from_the_goal_costs_r_nav(env_a: NavEnv) -> None:
    env_a.reset(options={"episode": 3})
    d0 = env_a._distance
    # Face away from the goal, then drive: the distance grows and r_nav applies.
    _, alpha = goal_in_agent_frame(env_a.world.pose, env_a._episode.goal)
    env_a.world.reset((*env_a.world.pose[:2], env_a.world.pose[2] + alpha + math.pi))
    _, reward, terminated, _, info = env_a.step(np.array([0.25, 0.0], np.float32))
    if not terminated:
        assert info["distance"] > d0
        assert info["reward_terms"]["nav"] == REWARDS["td3"].nav
        assert reward == pytest.approx(REWARDS["td3"].step + REWARDS["td3"].nav)


def test_step_limit_truncates_with_timeout() -> None:
    with NavEnv("paper12-v0", "j", action="dqn", max_steps=5) as env:
        env.reset(options={"episode": 0})
        env.world.reset((5.0, 5.0, 0.0))  # spin in place in the open: no success, no collision
        results = [env.step(2) for _ in range(5)]
    assert [r[3] for r in results] == [False] * 4 + [True]
    assert results[-1][4]["outcome"] == "timeout"


def test_default_step_limit_is_the_time_limit_over_the_control_period() -> None:
    with NavEnv("paper12-v0", "a", time_limit_s=12.0) as env:
        assert env.max_steps == 120


def test_dqn_actions_are_the_papers() -> None:
    assert DQN_ACTIONS == ((0.15, -1.0), (0.15, 0.0), (0.15, 1.0))


def test_td3_actions_outside_the_box_are_clipped(env_a: NavEnv) -> None:
    assert env_a.parse_action([1.0, -3.0]) == (0.25, -1.0)
    assert env_a.parse_action(np.array([-0.1, 0.5])) == (0.0, 0.5)


@pytest.mark.parametrize("bad", [[np.nan, 0.0], [0.1], [[0.1, 0.2]], [0.1, np.inf]])
def test_bad_td3_actions_raise_action_error(env_a: NavEnv, bad: list) -> None:
    env_a.reset(options={"episode": 0})
    with pytest.raises(ActionError):
        env_a.step(np.array(bad, dtype=np.float64))


@pytest.mark.parametrize("bad", [3, -1, 0.5, [0, 1]])
def test_bad_dqn_actions_raise_action_error(bad: object) -> None:
    with NavEnv("paper12-v0", "a", action="dqn") as env:
        env.reset(options={"episode": 0})
        with pytest.raises(ActionError):
            env.step(bad)


def test_bad_settings_raise_clear_errors() -> None:
    with pytest.raises(ActionError, match="dqn"):
        NavEnv("paper12-v0", "a", action="ppo")
    with pytest.raises(ObservationError, match="local_map"):
        NavEnv("paper12-v0", "a", observation="local_mapp")
    # a misspelt LiDAR setting is named with the real ones (it was a bare TypeError from the dataclass)
    with pytest.raises(WorldError, match=r"unknown setting\(s\) 'beam'.*beams"):
        NavEnv("paper12-v0", "a", lidar={"beam": 720})
    with NavEnv("paper12-v0", "a") as env, pytest.raises(WorldError, match="episode"):
        env.reset(options={"episode": 100})


def test_same_seed_and_actions_give_identical_observations() -> None:
    runs = []
    for _ in range(2):
        with NavEnv("paper12-v0", "b", action="dqn") as env:
            obs, _ = env.reset(options={"episode": 2})
            trace = [obs.tobytes()]
            for k in range(60):
                obs, _, terminated, truncated, _ = env.step(k % 3)
                trace.append(obs.tobytes())
                if terminated or truncated:
                    break
            runs.append(trace)
    assert runs[0] == runs[1]


def test_render_shows_robot_and_goal() -> None:
    with NavEnv("paper12-v0", "a", render_mode="rgb_array") as env:
        env.reset(options={"episode": 0})
        image = env.render()
    assert image.shape == (200, 200, 3) and image.dtype == np.uint8
    gx, gy = env.fixed_episodes[0].goal
    assert tuple(image[int((10 - gy) / 0.05), int(gx / 0.05)]) == (0, 170, 0)


def test_a_start_inside_an_obstacle_is_refused() -> None:
    with NavEnv("paper12-v0", "a", action="td3") as env, pytest.raises(WorldError, match="touches an obstacle"):
        env.reset(options={"start": (0.05, 5.0, 0.0), "goal": (5.0, 5.0)})  # on the boundary wall


def test_stepping_after_the_episode_ended_is_refused() -> None:
    with NavEnv("paper12-v0", "j", action="dqn", max_steps=2) as env:
        env.reset(options={"start": (5.0, 5.0, 0.0), "goal": (8.0, 8.0)})
        env.step(1)
        assert env.step(1)[3] is True
        with pytest.raises(WorldError, match="after the episode ended"):
            env.step(1)


def test_td3_action_box_follows_the_robot_preset() -> None:
    with NavEnv("paper12-v0", "j", action="td3", robot="turtlebot4") as env:
        np.testing.assert_allclose(env.action_space.high, [0.31, 1.90], rtol=1e-6)
        assert env.parse_action([1.0, -5.0]) == pytest.approx((0.31, -1.90))
