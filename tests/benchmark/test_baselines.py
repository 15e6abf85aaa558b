"""The baseline policies (straight, random, APF, DWA) driving the real PyBullet world through NavEnv.

Scenes are hand-built rooms written as a suite into a temporary folder; every episode is a custom
start/goal pair, so the tests say exactly what each planner faces.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from benchmark.env import NavEnv
from benchmark.errors import BenchmarkError
from benchmark.policies.apf import make_apf
from benchmark.policies.base import EpisodeInfo, Policy
from benchmark.policies.dwa import arc_distances, make_dwa
from benchmark.policies.errors import PolicyError
from benchmark.policies.simple import make_random, make_straight
from scenegen.scene import Obstacle, Scene
from scenegen.suites import write_suite

WALL = 0.1
FACTORIES: dict[str, Callable[..., Any]] = {
    "straight": make_straight,
    "random": make_random,
    "apf": make_apf,
    "dwa": make_dwa,
}


def room(scene_id: str, width: float = 4.0, height: float = 4.0, extra: tuple[Obstacle, ...] = ()) -> Scene:
    """A ``width x height`` m room with 0.1 m walls on its edges and ``extra`` obstacles inside."""
    walls = (
        Obstacle.box((width / 2, WALL / 2), (width, WALL), kind="wall"),
        Obstacle.box((width / 2, height - WALL / 2), (width, WALL), kind="wall"),
        Obstacle.box((WALL / 2, height / 2), (WALL, height - 2 * WALL), kind="wall"),
        Obstacle.box((width - WALL / 2, height / 2), (WALL, height - 2 * WALL), kind="wall"),
    )
    return Scene(scene_id, walls + extra, width_m=width, height_m=height)


def scenes() -> list[Scene]:
    # U-shaped trap open towards -x, centred on y = 2: a robot at (1, 2) heading for (3.5, 2) drives into it.
    trap = (
        Obstacle.box((2.6, 2.0), (0.1, 1.4)),
        Obstacle.box((2.2, 2.65), (0.8, 0.1)),
        Obstacle.box((2.2, 1.35), (0.8, 0.1)),
    )
    # Two 4 m walls leaving a 0.8 m corridor along y = 1.5 in a 6 x 3 m room.
    corridor = (Obstacle.box((3.0, 1.95), (4.0, 0.1)), Obstacle.box((3.0, 1.05), (4.0, 0.1)))
    return [
        room("empty"),
        room("box", extra=(Obstacle.box((2.0, 2.0), (0.5, 0.5)),)),
        room("wall", extra=(Obstacle.box((2.0, 2.0), (0.1, 2.0), kind="wall"),)),
        room("trap", extra=trap),
        room("corridor", width=6.0, height=3.0, extra=corridor),
    ]


@pytest.fixture(scope="module")
def suite(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return write_suite(tmp_path_factory.mktemp("baselines"), "baselines-test", scenes(), episodes_per_scene=1)


@pytest.fixture(scope="module")
def envs(suite: Path) -> Iterator[dict[str, NavEnv]]:
    made = {
        sc.id: NavEnv(suite, sc.id, observation="scan", action="td3", max_steps=400 if sc.id == "trap" else 700)
        for sc in scenes()
    }
    yield made
    for env in made.values():
        env.close()


def run_episode(
    env: NavEnv, policy: Any, start: tuple[float, float, float], goal: tuple[float, float], seed: int = 0
) -> dict[str, Any]:
    """Drives ``policy`` from ``start`` to ``goal``; the last info plus ``min_goal_distance`` (m)."""
    obs, info = env.reset(options={"start": start, "goal": goal})
    policy.reset(EpisodeInfo("baselines-test", "scene", 0, seed))
    closest = info["distance"]
    while True:
        obs, _, terminated, truncated, info = env.step(np.asarray(policy.act(obs), dtype=np.float32))
        closest = min(closest, info["distance"])
        if terminated or truncated:
            return {**info, "min_goal_distance": closest}


def fake_scan(ranges: np.ndarray, goal: tuple[float, float], velocity: tuple[float, float]) -> dict[str, np.ndarray]:
    """A ``scan`` observation of a 360-beam LiDAR with the given ranges (m), goal (d, alpha) and velocity."""
    angles = np.arange(360) * (2 * math.pi / 360)
    angles = np.where(angles > math.pi, angles - 2 * math.pi, angles)
    return {
        "ranges": np.asarray(ranges, dtype=np.float32),
        "angles": angles.astype(np.float32),
        "goal": np.array(goal, dtype=np.float32),
        "velocity": np.array(velocity, dtype=np.float32),
    }


# -- every policy -------------------------------------------------------------------------------------------------
@pytest.mark.parametrize("name", sorted(FACTORIES))
def test_policy_satisfies_the_protocol_and_its_observation_is_producible(name: str, suite: Path) -> None:
    policy = FACTORIES[name]()
    assert isinstance(policy, Policy)
    spec = policy.observation
    with NavEnv(
        suite, "empty", observation=spec.name, observation_settings=dict(spec.settings), lidar=spec.lidar, action="td3"
    ) as env:
        obs, _ = env.reset(options={"start": (1.0, 1.0, 0.0), "goal": (3.0, 3.0)})
        assert env.observation_space.contains(obs)
        policy.reset(EpisodeInfo("baselines-test", "empty", 0, 0))
        v, w = policy.act(obs)
    assert isinstance(v, float) and isinstance(w, float)
    assert 0.0 <= v <= 0.25 and -1.0 <= w <= 1.0


@pytest.mark.parametrize("name", sorted(FACTORIES))
def test_unknown_parameter_is_named_in_a_policy_error(name: str) -> None:
    with pytest.raises(PolicyError, match="bogus_gain") as err:
        FACTORIES[name](bogus_gain=1.0)
    assert isinstance(err.value, ValueError) and isinstance(err.value, BenchmarkError)


@pytest.mark.parametrize(
    ("name", "params"),
    [("apf", {"d0": -1.0}), ("dwa", {"v_samples": 0}), ("straight", {"k_w": math.nan}), ("random", {"seed": 1.5})],
)
def test_invalid_parameter_value_is_a_policy_error(name: str, params: dict[str, Any]) -> None:
    with pytest.raises(PolicyError, match=next(iter(params))):
        FACTORIES[name](**params)


@pytest.mark.parametrize("name", sorted(FACTORIES))
def test_policy_respects_the_episode_limits(name: str) -> None:
    policy = FACTORIES[name]()
    policy.reset(EpisodeInfo("s", "a", 0, 3, v_max=0.1, w_max=0.3, robot_radius=0.2))
    rng = np.random.default_rng(0)
    for _ in range(20):
        obs = fake_scan(rng.uniform(0.5, 3.5, 360), (rng.uniform(0.5, 5), rng.uniform(-3, 3)), (0.05, 0.0))
        v, w = policy.act(obs)
        assert 0.0 <= v <= 0.1 + 1e-9 and abs(w) <= 0.3 + 1e-9


# -- straight -----------------------------------------------------------------------------------------------------
def test_straight_driving_into_a_wall_collides(envs: dict[str, NavEnv]) -> None:
    info = run_episode(envs["wall"], make_straight(), (1.0, 2.0, 1.0), (3.0, 2.0))
    assert info["outcome"] == "collision"
    assert info["pose"][0] < 2.0


def test_straight_reaches_the_goal_in_an_empty_room(envs: dict[str, NavEnv]) -> None:
    info = run_episode(envs["empty"], make_straight(), (0.6, 0.6, -2.5), (3.4, 3.0))
    assert info["outcome"] == "success"


# -- random -------------------------------------------------------------------------------------------------------
def actions(policy: Any, n: int = 50) -> list[tuple[float, float]]:
    obs = fake_scan(np.full(360, 3.5), (2.0, 0.0), (0.0, 0.0))
    return [policy.act(obs) for _ in range(n)]


def test_random_same_seed_gives_the_same_actions() -> None:
    assert actions(make_random(seed=7)) == actions(make_random(seed=7))


def test_random_different_seeds_give_different_actions() -> None:
    assert actions(make_random(seed=7)) != actions(make_random(seed=8))


def test_random_reset_reseeds_from_the_episode_seed() -> None:
    a, b = make_random(seed=1), make_random(seed=2)
    a.reset(EpisodeInfo("s", "a", 0, 42))
    b.reset(EpisodeInfo("s", "a", 5, 42))
    first = actions(a)
    assert first == actions(b)
    a.reset(EpisodeInfo("s", "a", 0, 42))
    assert actions(a) == first


def test_random_actions_stay_within_the_limits() -> None:
    got = np.array(actions(make_random(seed=3), 2000))
    assert got[:, 0].min() >= 0.0 and got[:, 0].max() <= 0.25
    assert np.abs(got[:, 1]).max() <= 1.0
    assert got[:, 1].min() < -0.9 and got[:, 1].max() > 0.9  # it covers the whole range


# -- APF ----------------------------------------------------------------------------------------------------------
@pytest.mark.parametrize(
    ("start", "goal"),
    [
        ((0.6, 0.6, 0.0), (3.4, 3.4)),
        ((3.4, 0.6, 3.0), (0.6, 3.0)),
        ((2.0, 0.5, -1.57), (2.0, 3.5)),
        ((0.5, 2.0, -1.0), (3.5, 2.2)),
    ],
)
def test_apf_reaches_goals_in_an_empty_room(
    envs: dict[str, NavEnv], start: tuple[float, float, float], goal: tuple[float, float]
) -> None:
    assert math.dist(start[:2], goal) >= 2.0
    assert run_episode(envs["empty"], make_apf(), start, goal)["outcome"] == "success"


@pytest.mark.parametrize(("start", "goal"), [((0.6, 2.0, 0.0), (3.4, 2.0)), ((2.1, 0.6, 1.57), (1.9, 3.4))])
def test_apf_goes_around_a_box_between_start_and_goal(
    envs: dict[str, NavEnv], start: tuple[float, float, float], goal: tuple[float, float]
) -> None:
    assert run_episode(envs["box"], make_apf(), start, goal)["outcome"] == "success"


def test_apf_is_trapped_in_the_local_minimum_of_a_u_shaped_obstacle(envs: dict[str, NavEnv]) -> None:
    # The paper's local-optimum failure: attraction through the trap's back wall balances its repulsion.
    info = run_episode(envs["trap"], make_apf(), (1.0, 2.0, 0.0), (3.5, 2.0))
    assert info["outcome"] == "timeout"
    x, y, _ = info["pose"]
    assert 1.6 < x < 2.6 and 1.4 < y < 2.6  # inside the U, never around it
    assert info["min_goal_distance"] > 0.9


def test_apf_force_points_away_from_a_near_obstacle() -> None:
    apf = make_apf()
    ranges = np.full(360, 3.5)
    ranges[85:96] = 0.3  # an obstacle on the left
    fx, fy = apf.force(fake_scan(ranges, (2.0, 0.0), (0.0, 0.0)))
    assert fy < 0 < fx


# -- DWA ----------------------------------------------------------------------------------------------------------
def test_dwa_passes_a_corridor(envs: dict[str, NavEnv]) -> None:
    info = run_episode(envs["corridor"], make_dwa(), (0.5, 1.5, 0.0), (5.6, 1.6))
    assert info["outcome"] == "success"


def test_dwa_avoids_a_box_in_its_path(envs: dict[str, NavEnv]) -> None:
    info = run_episode(envs["box"], make_dwa(), (0.6, 1.95, 0.0), (3.4, 2.05))
    assert info["outcome"] == "success"


@pytest.mark.parametrize("front", [3.5, 0.6, 0.35])
def test_dwa_never_leaves_the_dynamic_window(front: float) -> None:
    dwa = make_dwa(accel_v=0.5, accel_w=2.0)
    dwa.reset(EpisodeInfo("s", "a", 0, 0, control_period=0.1))
    rng = np.random.default_rng(1)
    for _ in range(30):
        ranges = np.full(360, 3.5)
        ranges[rng.integers(0, 360, 40)] = rng.uniform(0.3, 3.5, 40)
        ranges[350:] = ranges[:10] = front
        alpha = float(rng.uniform(-math.pi, math.pi))
        v, w = dwa.act(fake_scan(ranges, (2.0, alpha), (0.1, 0.0)))
        assert 0.05 - 1e-6 <= v <= 0.15 + 1e-6
        assert -0.2 - 1e-6 <= w <= 0.2 + 1e-6


def test_dwa_discards_arcs_that_collide_within_the_horizon() -> None:
    dwa = make_dwa()
    ranges = np.full(360, 3.5)
    ranges[340:] = ranges[:21] = 0.4  # a wall segment 0.4 m ahead
    arcs = dwa.evaluate(fake_scan(ranges, (3.0, 0.0), (0.2, 0.0)))
    straight = (np.abs(arcs["w"]) < 1e-6) & (arcs["v"] > 0.15)
    assert straight.any() and not arcs["admissible"][straight].any()
    v, w = dwa.act(fake_scan(ranges, (3.0, 0.0), (0.2, 0.0)))
    assert v < 0.2 or abs(w) > 0.3


def test_arc_distance_matches_closed_forms() -> None:
    # Straight line to a point 1 m ahead: contact after 1 - r.
    d = arc_distances(np.array([0.2]), np.array([0.0]), np.array([1.0]), np.array([0.0]), 0.18, 1.5)
    assert d[0] == pytest.approx(0.82, abs=1e-4)
    # Circle of R = 0.4 m through a point at (0.4, 0.4) (90 degrees round): contact an angle acos(.) earlier.
    d = arc_distances(np.array([0.2]), np.array([0.5]), np.array([0.4]), np.array([0.4]), 0.18, 1.5)
    assert d[0] == pytest.approx(0.4 * (math.pi / 2 - math.acos(1 - 0.18**2 / (2 * 0.4 * 0.4))), abs=1e-4)
    # Mirrored: turning right towards (0.4, -0.4) is the same; turning left away from it never touches it.
    right = arc_distances(np.array([0.2, 0.2]), np.array([-0.5, 0.5]), np.array([0.4]), np.array([-0.4]), 0.18, 1.5)
    assert right[0] == pytest.approx(d[0], abs=1e-4) and math.isinf(right[1])
    # A point inside the disc behind the robot does not block driving forward; turning in place never collides.
    d = arc_distances(np.array([0.2, 0.0]), np.array([0.0, 1.0]), np.array([-0.16]), np.array([0.0]), 0.18, 1.5)
    assert math.isinf(d[0]) and math.isinf(d[1])
