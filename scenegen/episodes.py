"""Fixed episodes of a scene: start poses and goals every policy is judged on (DESIGN.md section 5).

Starts and goals are pixel centres of the main navigable region (robot-inflated grid, 8-connected) with at
least ``robot_radius + margin`` metres of clearance, at least ``min_distance`` metres apart. Start yaw is uniform.
"""

from __future__ import annotations

import json
import math
from collections.abc import Sequence
from dataclasses import dataclass

import cv2
import numpy as np

from scenegen.errors import SceneGenerationError, SuiteError
from scenegen.navigability import ROBOT_RADIUS, clearance_m, inflate, navigability
from scenegen.raster import DEFAULT_RESOLUTION, pixel_centers

__all__ = [
    "EPISODES_FORMAT_VERSION", "Episode", "check_episodes", "episodes_from_json", "episodes_to_json", "repeat_episodes",
    "sample_episodes",
]  # fmt: skip

EPISODES_FORMAT_VERSION = 1


@dataclass(frozen=True)
class Episode:
    """One fixed episode.

    Attributes:
        index: Episode number within its scene, from 0.
        start: (x, y, yaw) of the robot at reset: m, m, rad.
        goal: (x, y) of the goal, m.
        repeat_of: For a repeat of another episode of the scene (:func:`repeat_episodes`), that episode's index.
    """

    index: int
    start: tuple[float, float, float]
    goal: tuple[float, float]
    repeat_of: int | None = None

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


def check_episodes(
    grid: np.ndarray,
    episodes: Sequence[Episode],
    scene_id: str,
    *,
    height_m: float | None = None,
    resolution: float = DEFAULT_RESOLUTION,
    robot_radius: float = ROBOT_RADIUS,
    margin: float = 0.05,
) -> list[Episode]:
    """Checks fixed episodes on a (H, W) occupancy grid (1 = obstacle) and returns them renumbered 0..N-1.

    Each start and goal must be finite, inside the map, with clearance >= ``robot_radius + margin`` m, and the goal
    reachable from the start: in the same 8-connected component of the robot-inflated grid (the runner's
    shortest-path graph).

    Raises:
        SuiteError: the first bad episode, named with the failed check and its value.
    """
    height_m = grid.shape[0] * resolution if height_m is None else height_m
    width_m = grid.shape[1] * resolution
    clearance = clearance_m(grid, resolution)
    free = (inflate(grid, robot_radius, resolution) == 0).astype(np.uint8)
    _, labels = cv2.connectedComponents(free, connectivity=8)
    out = []
    if not episodes:
        raise SuiteError(f"scene {scene_id}: no episodes given; give at least one ((x, y, yaw), (x, y))")
    for k, e in enumerate(episodes):
        where = f"scene {scene_id} episode {k}"
        values = (*e.start, *e.goal)
        if len(e.start) != 3 or len(e.goal) != 2 or not all(np.isfinite(values)):
            raise SuiteError(f"{where}: start {e.start!r} / goal {e.goal!r} must be finite (x, y, yaw) / (x, y)")
        cells = []
        for name, (x, y) in (("start", e.start[:2]), ("goal", e.goal)):
            if (cell := _cell(x, y, grid.shape, height_m, resolution)) is None:
                raise SuiteError(
                    f"{where}: {name} ({x:.3f}, {y:.3f}) lies outside the {width_m:g} x {height_m:g} m scene"
                )
            r, c = cell
            need = robot_radius + margin
            if clearance[r, c] < need - 1e-9:
                raise SuiteError(
                    f"{where}: {name} ({x:.3f}, {y:.3f}) has clearance {clearance[r, c]:.3f} m < {need:.3f} m (robot"
                    f" radius + {margin} m); move it into free space"
                )
            cells.append(labels[r, c])
        if cells[0] != cells[1] or cells[0] == 0:
            raise SuiteError(
                f"{where}: goal {tuple(e.goal)} cannot be reached from start {tuple(e.start[:2])} by a robot of radius"
                f" {robot_radius} m (different free regions of the inflated map); choose a reachable pair"
            )
        out.append(Episode(k, tuple(float(v) for v in e.start), tuple(float(v) for v in e.goal)))  # type: ignore[arg-type]
    return out


def repeat_episodes(
    grid: np.ndarray,
    episodes: Sequence[Episode],
    repeats: int,
    rng: np.random.Generator,
    *,
    height_m: float | None = None,
    resolution: float = DEFAULT_RESOLUTION,
    robot_radius: float = ROBOT_RADIUS,
    margin: float = 0.05,
    jitter_m: float = 0.05,
    jitter_yaw: float = 0.1,
    max_tries: int = 100,
) -> list[Episode]:
    """Each episode followed by ``repeats - 1`` perturbed copies, so that repeats are not bit-identical runs.

    Copy k of episode e keeps the goal and moves the start by (dx, dy) ~ uniform in the disc of radius ``jitter_m``
    m and the yaw by uniform(-``jitter_yaw``, ``jitter_yaw``) rad, drawn from ``rng`` in (e, k) order; a draw whose
    start lacks ``robot_radius + margin`` clearance is redrawn. Each run of an episode also gets its own seed (the
    runner's episode seed), which drives the LiDAR's noise where the sensor has any.

    Raises:
        SuiteError: ``repeats < 1``, or no clear jittered start in ``max_tries`` draws.
    """
    if not (isinstance(repeats, int) and repeats >= 1):
        raise SuiteError(f"repeats {repeats!r} must be an integer >= 1 (1: each episode once)")
    height_m = grid.shape[0] * resolution if height_m is None else height_m
    clearance = clearance_m(grid, resolution)
    out: list[Episode] = []
    for e in episodes:
        out.append(Episode(len(out), e.start, e.goal))
        first = out[-1].index
        for _ in range(repeats - 1):
            for _ in range(max_tries):
                radius, angle = jitter_m * math.sqrt(rng.uniform()), rng.uniform(-math.pi, math.pi)
                x, y = e.start[0] + radius * math.cos(angle), e.start[1] + radius * math.sin(angle)
                yaw = math.remainder(e.start[2] + rng.uniform(-jitter_yaw, jitter_yaw), 2 * math.pi)
                cell = _cell(x, y, grid.shape, height_m, resolution)
                if cell is not None and clearance[cell] >= robot_radius + margin:
                    out.append(Episode(len(out), (x, y, yaw), e.goal, first))
                    break
            else:
                raise SuiteError(f"episode {e.index}: no jittered start with clearance in {max_tries} draws")
    return out


def _cell(x: float, y: float, shape: tuple[int, ...], height_m: float, resolution: float) -> tuple[int, int] | None:
    """(row, col) of the pixel holding scene point (x, y) m (row 0 at the top), or None outside the grid."""
    if not (x >= 0.0 and y <= height_m):
        return None
    r, c = math.floor((height_m - y) / resolution), math.floor(x / resolution)
    if r == shape[0] and y == 0.0:  # the bottom edge belongs to the last row
        r -= 1
    return (r, c) if 0 <= r < shape[0] and 0 <= c < shape[1] else None


def episodes_to_json(episodes: Sequence[Episode], scene_id: str, scene_hash: str, params: dict) -> str:
    """Byte-stable JSON of a scene's episodes with the sampling parameters and the scene's hash."""
    data = {
        "format_version": EPISODES_FORMAT_VERSION,
        "scene": scene_id,
        "scene_hash": scene_hash,
        "params": params,
        "episodes": [
            {"index": e.index, "start": list(e.start), "goal": list(e.goal)}
            | ({} if e.repeat_of is None else {"repeat_of": e.repeat_of})
            for e in episodes
        ],
    }
    return json.dumps(data, sort_keys=True, separators=(",", ":")) + "\n"


def episodes_from_json(text: str, source: str = "episodes.json") -> tuple[dict, list[Episode]]:
    """Parses :func:`episodes_to_json` output into (header, episodes)."""
    try:
        data = json.loads(text)
        episodes = [
            Episode(
                int(e["index"]),
                tuple(float(v) for v in e["start"]),
                tuple(float(v) for v in e["goal"]),
                None if e.get("repeat_of") is None else int(e["repeat_of"]),
            )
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
