"""The progress term of the training reward: shortest-path distances checked against a hand-written Dijkstra and
the octile formula, and the term's telescoping sum over a real PyBullet episode."""

from __future__ import annotations

import heapq
import math

import numpy as np
import pytest

from benchmark.env import REWARDS, NavEnv
from benchmark.shaping import GoalDistance
from scenegen.mapio import OccupancyMap
from scenegen.navigability import inflate

RES = 0.05


def reference_distances(free: np.ndarray, goal: tuple[int, int]) -> np.ndarray:
    """Textbook Dijkstra with a heap: 8 neighbours, diagonal only when both orthogonal cells are free; pixels."""
    h, w = free.shape
    dist = np.full((h, w), np.inf)
    dist[goal] = 0.0
    heap = [(0.0, goal)]
    while heap:
        d, (r, c) = heapq.heappop(heap)
        if d > dist[r, c]:
            continue
        for dr in (-1, 0, 1):
            for dc in (-1, 0, 1):
                rr, cc = r + dr, c + dc
                if (dr, dc) == (0, 0) or not (0 <= rr < h and 0 <= cc < w) or not free[rr, cc]:
                    continue
                if dr and dc and not (free[r + dr, c] and free[r, c + dc]):
                    continue
                nd = d + (math.sqrt(2.0) if dr and dc else 1.0)
                if nd < dist[rr, cc]:
                    dist[rr, cc] = nd
                    heapq.heappush(heap, (nd, (rr, cc)))
    return dist


def centre(row: int, col: int, height_px: int) -> tuple[float, float]:
    return (col + 0.5) * RES, (height_px - row - 0.5) * RES


def test_on_an_open_grid_the_distance_is_the_octile_distance() -> None:
    grid = np.zeros((30, 40), np.uint8)
    field = GoalDistance(OccupancyMap(grid, RES, (0.0, 0.0, 0.0)), robot_radius=0.05)
    field.set_goal(centre(10, 12, 30))
    for row, col in [(10, 12), (10, 30), (25, 12), (20, 35), (2, 2)]:
        dr, dc = abs(row - 10), abs(col - 12)
        octile = max(dr, dc) + (math.sqrt(2.0) - 1.0) * min(dr, dc)
        assert field(*centre(row, col, 30)) == pytest.approx(octile * RES, abs=1e-9)


def test_obstacles_make_it_the_way_around_as_a_textbook_dijkstra_finds_it() -> None:
    rng = np.random.default_rng(4)
    grid = (rng.random((40, 40)) < 0.03).astype(np.uint8)
    grid[5:35, 20] = 1  # a wall between the two halves
    grid[15:26, 5:16] = 0
    grid[15:26, 25:36] = 0  # room around the goal and the point behind the wall
    field = GoalDistance(OccupancyMap(grid, RES, (0.0, 0.0, 0.0)), robot_radius=0.05)
    free = inflate(grid, 0.05, RES) == 0
    goal = (20, 30)
    assert free[goal]
    field.set_goal(centre(*goal, 40))
    expected = reference_distances(free, goal) * RES
    reachable = np.isfinite(expected)
    assert reachable.mean() > 0.5
    np.testing.assert_allclose(field.field[reachable], expected[reachable], atol=1e-9)
    # Behind the wall the way around is far longer than the straight line.
    assert field(*centre(20, 10, 40)) > 2.0 * 20 * RES
    # A blocked cell reads the nearest cell with a path, so the robot's centre touching a wall still has a value.
    assert np.isfinite(field(*centre(20, 20, 40)))


def test_the_progress_term_telescopes_over_a_pybullet_episode() -> None:
    k = 0.7
    reward = REWARDS["dqn"].__class__(**{**REWARDS["dqn"].__dict__, "progress": k})
    with NavEnv("paper12-v0", "a", reward=reward, max_steps=120, seed=0) as env:
        env.reset(seed=3)
        assert env._goal_distance is not None
        start = env._goal_distance(*env.world.pose[:2])
        total, actions = 0.0, [1, 1, 0, 1, 2, 1] * 20
        for action in actions:
            _, r, terminated, truncated, info = env.step(action)
            terms = info["reward_terms"]
            assert r == pytest.approx(sum(terms.values()))
            total += terms["progress"]
            if terminated or truncated:
                break
        end = env._goal_distance(*env.world.pose[:2])
    assert total == pytest.approx(k * (start - end), abs=1e-9)
    assert total != 0.0


def test_eq8_as_the_paper_has_it_has_no_progress_term() -> None:
    with NavEnv("paper12-v0", "a", max_steps=5, seed=0) as env:
        env.reset(seed=3)
        _, _, _, _, info = env.step(1)
    assert "progress" not in info["reward_terms"] and env._goal_distance is None
