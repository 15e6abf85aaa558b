"""Fixed episodes of a scene: start poses and goals every policy is judged on (DESIGN.md section 5).

Starts and goals are pixel centres of the main navigable region (robot-inflated grid, 8-connected) with at
least ``robot_radius + margin`` metres of clearance, at least ``min_distance`` metres apart. Start yaw is uniform.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from scenegen.errors import SceneGenerationError, SuiteError
from scenegen.navigability import ROBOT_RADIUS, clearance_m, navigability
from scenegen.raster import DEFAULT_RESOLUTION, pixel_centers

__all__ = ["EPISODES_FORMAT_VERSION", "Episode", "episodes_from_json", "episodes_to_json", "sample_episodes"]

EPISODES_FORMAT_VERSION = 1


@dataclass(frozen=True)
class Episode:
    """One fixed episode.

    Attributes:
        index: Episode number within its scene, from 0.
        start: (x, y, yaw) of the robot at reset: m, m, rad.
        goal: (x, y) of the goal, m.
    """

    index: int
    start: tuple[float, float, float]
    goal: tuple[float, float]

    @property
    def distance_m(self) -> float:
        """Straight-line start-goal distance, m."""
        return float(np.hypot(self.goal[0] - self.start[0], self.goal[1] - self.start[1]))


def sample_episodes(
    grid: np.ndarray,
    count: int,
    rng: np.random.Generator,
    *,
    height_m: float | None = None,
    resolution: float = DEFAULT_RESOLUTION,
    robot_radius: float = ROBOT_RADIUS,
    margin: float = 0.05,
    min_distance: float = 1.0,
    max_tries: int = 10_000,
) -> list[Episode]:
    """Draws ``count`` episodes on a (H, W) occupancy grid (1 = obstacle).

    Raises:
        SceneGenerationError: the grid has no cell with enough clearance, or no pair ``min_distance`` apart.
    """
    height_m = grid.shape[0] * resolution if height_m is None else height_m
    region = navigability(grid, robot_radius, resolution).region
    cells = np.argwhere(region & (clearance_m(grid, resolution) >= robot_radius + margin))
    if len(cells) == 0:
        raise SceneGenerationError(
            f"no free cell with clearance >= {robot_radius + margin} m in the main region; the scene is too cluttered"
        )
    xs, ys = pixel_centers(cells[:, 0], cells[:, 1], height_m, resolution)
    episodes: list[Episode] = []
    for _ in range(max_tries):
        if len(episodes) == count:
            return episodes
        i, j = rng.integers(len(cells), size=2)
        if np.hypot(xs[i] - xs[j], ys[i] - ys[j]) < min_distance:
            continue
        yaw = float(rng.uniform(-np.pi, np.pi))
        episodes.append(Episode(len(episodes), (float(xs[i]), float(ys[i]), yaw), (float(xs[j]), float(ys[j]))))
    if len(episodes) == count:
        return episodes
    raise SceneGenerationError(
        f"found {len(episodes)} of {count} episodes >= {min_distance} m apart in {max_tries} tries"
    )


def episodes_to_json(episodes: Sequence[Episode], scene_id: str, scene_hash: str, params: dict) -> str:
    """Byte-stable JSON of a scene's episodes with the sampling parameters and the scene's hash."""
    data = {
        "format_version": EPISODES_FORMAT_VERSION,
        "scene": scene_id,
        "scene_hash": scene_hash,
        "params": params,
        "episodes": [{"index": e.index, "start": list(e.start), "goal": list(e.goal)} for e in episodes],
    }
    return json.dumps(data, sort_keys=True, separators=(",", ":")) + "\n"


def episodes_from_json(text: str, source: str = "episodes.json") -> tuple[dict, list[Episode]]:
    """Parses :func:`episodes_to_json` output into (header, episodes)."""
    try:
        data = json.loads(text)
        episodes = [
            Episode(int(e["index"]), tuple(float(v) for v in e["start"]), tuple(float(v) for v in e["goal"]))
            for e in data["episodes"]
        ]
    except (json.JSONDecodeError, KeyError, TypeError, ValueError, RecursionError) as err:
        raise SuiteError(
            f"{source} is corrupt ({type(err).__name__}: {err}); rebuild with `scenebench suite build`"
        ) from None
    for e in episodes:
        if len(e.start) != 3 or len(e.goal) != 2:
            raise SuiteError(f"{source}: episode {e.index} needs start [x, y, yaw] and goal [x, y]")
    return {k: v for k, v in data.items() if k != "episodes"}, episodes
