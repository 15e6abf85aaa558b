"""The Gymnasium environment ``scenebench/Nav-v0``: the paper's navigation task in a PyBullet world.

Reward (Eq. 8): r_t = r_step + r_succ if d_t < 0.25 m, else r_coll on collision, else r_nav if d_t > d_{t-1}.
The paper lists the three cases without saying which wins when two hold; here success wins over collision
(the goal was reached) and collision over moving away (the larger penalty). Each term is returned by name in
``info["reward_terms"]``. Constants (Sec. IV-A): DQN r_step 0, r_succ 1, r_nav -0.001, r_coll -1; TD3 r_step
-0.05, r_succ 5, r_nav -0.1, r_coll -5. Training presets may add a dense progress term
(``RewardConfig.progress``, :mod:`benchmark.shaping`); it is off in the paper's configuration and in evaluation.

Episodes end (DESIGN.md section 5) in ``success`` (d < 0.25 m) or ``collision`` (terminated), or ``timeout``
(truncated) after ``time_limit_s`` of simulated time (default 200 s) or ``max_steps`` steps; training uses the
paper's T_max (10,000 steps for DQN, 2,000 for TD3) through ``max_steps``.

Actions are named by type, with the paper's algorithm names as aliases: ``action="discrete-3"`` (alias ``dqn``) is
``Discrete(3)``: v = 0.15 m/s and w = -1, 0, +1 rad/s for actions 0, 1, 2. ``action="continuous"`` (alias ``td3``)
is ``Box([0, -w_max], [v_max, w_max])`` of the robot preset (the paper's robot: [0, 0.25] m/s x
[-1, 1] rad/s); values outside it are clipped to it (the documented behaviour RL libraries expect from
exploration noise), NaN or a wrong shape is an ActionError. DQN's three actions are the paper's for every preset.

For RL libraries (Stable-Baselines3, Gymnasium's wrappers): ``info`` never holds the key ``episode``, which by
convention carries the episode statistics that ``RecordEpisodeStatistics`` and SB3's ``Monitor`` add; the fixed
episode's number is ``info["episode_index"]`` and the outcome ``info["outcome"]``. ``image_dtype="uint8"`` gives image
observations (channel-first boxes such as ``local_map``'s (3, H, W)) as uint8 in {0, 255}, what SB3's
``CnnPolicy`` expects; the default is float32 in [0, 1].
"""

from __future__ import annotations

import functools
import importlib.metadata
import math
import os
from collections.abc import Mapping
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any, ClassVar, Literal

import cv2
import gymnasium
import numpy as np

from benchmark.errors import ActionError, WorldError
from benchmark.lidar import LidarConfig
from benchmark.observations import SensorFrame, get_observation
from benchmark.robot import wrap_angle
from benchmark.shaping import GoalDistance
from benchmark.world import World
from scenegen.episodes import Episode, sample_episodes
from scenegen.suites import load_suite

__all__ = ["ACTION_TYPES", "DQN_ACTIONS", "REWARDS", "NavEnv", "RewardConfig", "goal_in_agent_frame"]

DQN_ACTIONS: tuple[tuple[float, float], ...] = ((0.15, -1.0), (0.15, 0.0), (0.15, 1.0))
"""(v m/s, w rad/s) of the DQN agent's three discrete actions (Sec. IV-A)."""
TD3_LOW = np.array([0.0, -1.0], dtype=np.float32)
TD3_HIGH = np.array([0.25, 1.0], dtype=np.float32)
"""The paper's TD3 action box (Sec. IV-A); other robot presets use [0, v_max] x [-w_max, w_max]."""
ACTION_TYPES = {"discrete-3": "dqn", "continuous": "td3", "dqn": "dqn", "td3": "td3"}
"""Action ids by type and their aliases, the paper's algorithm names (-> the internal kind)."""


@dataclass(frozen=True)
class RewardConfig:
    """Constants of Eq. 8.

    Attributes:
        step: r_step, given every step.
        success: r_succ, when the distance to the goal drops below the goal tolerance.
        nav: r_nav, when the robot moved away from the goal this step.
        collision: r_coll, on contact with an obstacle.
        progress: k of the progress term, per metre of shortest-path progress (0: Eq. 8 as the paper has it).
    """

    step: float
    success: float
    nav: float
    collision: float
    progress: float = 0.0


REWARDS: dict[str, RewardConfig] = {
    "dqn": RewardConfig(step=0.0, success=1.0, nav=-0.001, collision=-1.0),
    "td3": RewardConfig(step=-0.05, success=5.0, nav=-0.1, collision=-5.0),
}
T_MAX = {"dqn": 10_000, "td3": 2_000}
"""The paper's training step limits T_max per algorithm (Sec. IV-A)."""


@functools.cache
def package_version() -> str:
    """Installed version of scenebench ("unknown" when run from a source tree without installing)."""
    try:
        return importlib.metadata.version("scenebench")
    except importlib.metadata.PackageNotFoundError:
        return "unknown"


def goal_in_agent_frame(pose: tuple[float, float, float], goal: tuple[float, float]) -> tuple[float, float]:
    """(d m, alpha rad): distance to the goal and its bearing CCW from the robot's forward axis, in (-pi, pi]."""
    dx, dy = goal[0] - pose[0], goal[1] - pose[1]
    return math.hypot(dx, dy), wrap_angle(math.atan2(dy, dx) - pose[2])


class NavEnv(gymnasium.Env):
    """Point-goal navigation in one scene of a suite.

    Args:
        suite: Suite name or folder (``paper12-v0``).
        scene: Scene id within the suite (``a``).
        observation: Observation name (see :mod:`benchmark.observations`), e.g. ``local_map``.
        action: ``discrete-3`` (alias ``dqn``: 3 discrete actions) or ``continuous`` (alias ``td3``).
        lidar: LiDAR settings (a LidarConfig or a mapping of its fields).
        robot: Robot preset name (default: the suite protocol's, ``paper`` for DESIGN.md's suites).
        observation_settings: Keyword settings of the observation.
        reward: Reward constants; default the paper's for ``action``.
        time_limit_s: Simulated-time limit, s (default: the suite protocol's, 200 s for DESIGN.md's suites).
        goal_tolerance: Success radius, m (default: the suite protocol's, 0.25 m for DESIGN.md's suites).
        max_steps: Step limit (default ``time_limit_s / control_period``).
        control_period: Seconds per step.
        log_dir: When given, each episode is logged to ``log_dir/episode_XXXX.mcap`` (benchmark.log).
        log_metadata: Extra metadata for every log (e.g. ``{"policy": "apf"}``).
        log_map_every: Log the local map on every k-th step (0: never). The map is a function of the logged
            scan, pose and goal, so readers can rebuild the others; logging fewer of them makes logs cheaper.
        suite_root: Parent folder of named suites (default the shipped ``data/suites``).
        render_mode: ``rgb_array`` or None.
        seed: Seed of the world's sensor-noise generator.
        image_dtype: ``float32`` (default, values in [0, 1]) or ``uint8`` (values in {0, 255}, for SB3's
            ``CnnPolicy``) for image observations (3-D boxes); other observations are unchanged.
    """

    metadata: ClassVar[dict[str, Any]] = {"render_modes": ["rgb_array"], "render_fps": 10}

    def __init__(
        self,
        suite: str | os.PathLike[str] = "paper12-v0",
        scene: str = "a",
        observation: str = "local_map",
        action: Literal["discrete-3", "continuous", "dqn", "td3"] = "dqn",
        lidar: LidarConfig | Mapping[str, Any] | None = None,
        robot: str | None = None,
        observation_settings: Mapping[str, Any] | None = None,
        reward: RewardConfig | None = None,
        time_limit_s: float | None = None,
        goal_tolerance: float | None = None,
        max_steps: int | None = None,
        control_period: float = 0.1,
        log_dir: str | os.PathLike[str] | None = None,
        log_metadata: Mapping[str, str] | None = None,
        log_map_every: int = 1,
        suite_root: str | os.PathLike[str] | None = None,
        render_mode: str | None = None,
        seed: int | None = None,
        image_dtype: Literal["float32", "uint8"] = "float32",
    ) -> None:
        if action not in ACTION_TYPES:
            raise ActionError(
                f"action {action!r} is unknown; use 'discrete-3' (alias 'dqn') or 'continuous' (alias 'td3')"
            )
        action = ACTION_TYPES[action]  # type: ignore[assignment]
        if image_dtype not in ("float32", "uint8"):
            raise WorldError(f"image_dtype {image_dtype!r} must be 'float32' or 'uint8'")
        if render_mode not in (None, "rgb_array"):
            raise WorldError(f"render_mode {render_mode!r} is not supported; use 'rgb_array' or None")
        lidar_cfg = lidar if isinstance(lidar, LidarConfig) else LidarConfig.from_mapping(lidar)
        self.suite = load_suite(suite, suite_root)
        self.suite_scene = self.suite.scene(scene)
        self.protocol = self.suite.protocol.override(
            robot=robot, time_limit_s=time_limit_s, success_radius_m=goal_tolerance
        )
        """The episode protocol in force: the suite's, with this env's overrides."""
        self.goal_tolerance = self.protocol.success_radius_m
        robot, time_limit_s = self.protocol.robot, self.protocol.time_limit_s
        self.action_kind = action
        self.reward_config = reward or REWARDS[action]
        self.render_mode = render_mode
        self.world = World(
            self.suite_scene.path, robot=robot, lidar=lidar_cfg, control_period=control_period, seed=seed
        )
        self.observation_builder = get_observation(observation, **dict(observation_settings or {}))
        self.observation_space = self.observation_builder.space()
        self._to_uint8 = (
            image_dtype == "uint8"
            and isinstance(self.observation_space, gymnasium.spaces.Box)
            and len(self.observation_space.shape) == 3
        )
        if self._to_uint8:
            self.observation_space = gymnasium.spaces.Box(0, 255, self.observation_space.shape, dtype=np.uint8)
        if action == "dqn":
            self.action_space = gymnasium.spaces.Discrete(len(DQN_ACTIONS))
        else:
            robot_preset = self.world.robot
            self._low = np.array([0.0, -robot_preset.w_max], dtype=np.float32)
            self._high = np.array([robot_preset.v_max, robot_preset.w_max], dtype=np.float32)
            self.action_space = gymnasium.spaces.Box(self._low, self._high, dtype=np.float32)
        self.max_steps = max_steps if max_steps is not None else round(time_limit_s / control_period)
        if self.max_steps < 1:
            raise WorldError(f"max_steps {self.max_steps!r} must be >= 1")
        self.fixed_episodes = self.suite_scene.episodes()
        self.map = self.suite_scene.map()
        """The scene's occupancy map (grid, resolution, origin): what the optimal lengths, visit grids, the progress
        term and renders measure cells on."""
        self._goal_distance: GoalDistance | None = None
        if self.reward_config.progress:
            self._goal_distance = GoalDistance(self.map, self.world.robot.radius)
        self._geodesic = math.inf
        self.log_dir = Path(log_dir) if log_dir is not None else None
        self.log_metadata = {str(k): str(v) for k, v in (log_metadata or {}).items()}
        self._reset_seed: int | None = None
        if not (isinstance(log_map_every, int) and log_map_every >= 0):
            raise WorldError(f"log_map_every {log_map_every!r} must be an integer >= 0 (0 = no local maps in logs)")
        self.log_map_every = log_map_every
        self._logger = None
        self._episode: Episode | None = None
        self._steps = 0
        self._distance = 0.0
        self._resets = 0
        self._done = False

    # -- gymnasium API -----------------------------------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None) -> tuple[Any, dict[str, Any]]:
        """Starts an episode: the suite's fixed episode ``options["episode"]``, a custom one given as
        ``options={"start": (x, y, yaw), "goal": (x, y)}`` (m, rad), or a random one drawn from ``seed``."""
        super().reset(seed=seed)
        self._reset_seed = seed
        self._close_logger()
        options = options or {}
        if "start" in options or "goal" in options:
            try:
                start = tuple(float(v) for v in options["start"])
                goal = tuple(float(v) for v in options["goal"])
            except (KeyError, TypeError, ValueError):
                raise WorldError(
                    f"custom episode options {options!r} need start (x, y, yaw) and goal (x, y) in metres/radians"
                ) from None
            if len(start) != 3 or len(goal) != 2 or not all(math.isfinite(v) for v in start + goal):
                raise WorldError(f"custom episode start {start!r} / goal {goal!r} must be finite (x, y, yaw) / (x, y)")
            self._episode = Episode(-1, start, goal)  # type: ignore[arg-type]
        elif "episode" in options:
            k = options["episode"]
            if not (isinstance(k, (int, np.integer)) and 0 <= k < len(self.fixed_episodes)):
                raise WorldError(
                    f"episode {k!r} is not one of the scene's fixed episodes 0..{len(self.fixed_episodes) - 1}"
                )
            self._episode = self.fixed_episodes[int(k)]
        else:
            drawn = sample_episodes(self.map.grid, 1, self.np_random, resolution=self.map.resolution,
                                    robot_radius=self.world.robot.radius)[0]  # fmt: skip
            self._episode = replace(drawn, index=-1)
        self.world.reset(self._episode.start)
        if self.world.in_contact():
            raise WorldError(
                f"start pose {self._episode.start} touches an obstacle of scene {self.suite_scene.id}; choose a free"
                " start (clearance >= robot radius)"
            )
        self._done = False
        self._steps = 0
        self._resets += 1
        self._distance, _ = goal_in_agent_frame(self.world.pose, self._episode.goal)
        if self._goal_distance is not None:
            self._goal_distance.set_goal(self._episode.goal)
            self._geodesic = self._goal_distance(*self.world.pose[:2])
        ranges = self.world.scan()
        if self.log_dir is not None:
            self._open_logger()
        obs = self._observe(ranges)
        self._log(ranges, (0.0, 0.0), obs)
        return obs, self._info("running", {})

    def step(self, action: Any) -> tuple[Any, float, bool, bool, dict[str, Any]]:
        """One control period: parse the action, move, sense, score (Eq. 8)."""
        if self._episode is None:
            raise WorldError("step() called before reset()")
        if self._done:
            raise WorldError("step() called after the episode ended (success, collision or timeout); call reset()")
        v, w = self.parse_action(action)
        result = self.world.step(v, w)
        self._steps += 1
        ranges = self.world.scan()
        distance, _ = goal_in_agent_frame(result.pose, self._episode.goal)
        cfg = self.reward_config
        terms = {"step": cfg.step, "success": 0.0, "collision": 0.0, "nav": 0.0}
        if distance < self.goal_tolerance:
            terms["success"], outcome = cfg.success, "success"
        elif result.collided:
            terms["collision"], outcome = cfg.collision, "collision"
        else:
            outcome = "running"
            if distance > self._distance:
                terms["nav"] = cfg.nav
        self._distance = distance
        if self._goal_distance is not None:
            geodesic = self._goal_distance(*result.pose[:2])
            both = math.isfinite(geodesic) and math.isfinite(self._geodesic)
            terms["progress"] = cfg.progress * (self._geodesic - geodesic) if both else 0.0
            self._geodesic = geodesic
        terminated = outcome in ("success", "collision")
        truncated = not terminated and self._steps >= self.max_steps
        self._done = terminated or truncated
        if truncated:
            outcome = "timeout"
        obs = self._observe(ranges)
        self._log(ranges, (v, w), obs)
        info = self._info(outcome, terms)
        if (terminated or truncated) and self._logger is not None:
            self._logger.log_outcome(
                {"outcome": outcome, "steps": self._steps, "time_s": self.world.time}, self.world.time
            )
            self._close_logger()
        return obs, float(sum(terms.values())), terminated, truncated, info

    def end_episode(self, outcome: Mapping[str, Any]) -> None:
        """Ends the current episode from outside (e.g. the policy failed): logs ``outcome`` and finishes the log."""
        if self._logger is not None:
            self._logger.log_outcome(dict(outcome), self.world.time)
        self._close_logger()

    def parse_action(self, action: Any) -> tuple[float, float]:
        """(v m/s, w rad/s) from an action of this env's space; TD3 actions are clipped to the box."""
        if self.action_kind == "dqn":
            arr = np.asarray(action)
            if arr.shape not in ((), (1,)) or not np.issubdtype(arr.dtype, np.integer) or not 0 <= int(arr) < 3:
                raise ActionError(f"DQN action {action!r} must be an integer 0, 1 or 2 (w = -1, 0, +1 rad/s)")
            return DQN_ACTIONS[int(arr)]
        arr = np.asarray(action, dtype=np.float64)
        if arr.shape != (2,):
            raise ActionError(f"TD3 action {action!r} must have shape (2,) = (v m/s, w rad/s), got shape {arr.shape}")
        if not np.all(np.isfinite(arr)):
            raise ActionError(f"TD3 action {action!r} holds NaN or inf; the policy must output finite (v, w)")
        v, w = np.clip(arr, self._low, self._high)
        return float(v), float(w)

    def render(self) -> np.ndarray | None:
        """Top-down RGB image (H, W, 3) uint8 of the map, the robot (blue) and the goal (green)."""
        if self.render_mode != "rgb_array":
            return None
        res = self.map.resolution
        image = np.where(self.map.grid[..., None] > 0, 0, 255).astype(np.uint8).repeat(3, axis=2)

        def px(x: float, y: float) -> tuple[int, int]:
            row, col = self.map.world_to_cell(x, y)
            return col, row  # OpenCV points are (x, y) = (col, row)

        if self._episode is not None:
            cv2.circle(image, px(*self._episode.goal), int(self.goal_tolerance / res), (0, 170, 0), -1)
            x, y, yaw = self.world.pose
            cv2.circle(image, px(x, y), max(1, int(self.world.robot.radius / res)), (30, 60, 220), -1)
            tip = px(x + self.world.robot.radius * math.cos(yaw), y + self.world.robot.radius * math.sin(yaw))
            cv2.line(image, px(x, y), tip, (255, 255, 255), 1)
        return image

    def close(self) -> None:
        """Finishes any open log and disconnects the world."""
        self._close_logger()
        self.world.close()

    def __enter__(self) -> NavEnv:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # -- internals ---------------------------------------------------------------------------------------------
    def _frame(self, ranges: np.ndarray) -> SensorFrame:
        assert self._episode is not None
        d, alpha = goal_in_agent_frame(self.world.pose, self._episode.goal)
        return SensorFrame(
            ranges=ranges,
            angles=self.world.lidar.angles,
            range_max=self.world.lidar_config.range_max,
            goal_distance=d,
            goal_angle=alpha,
            velocity=self.world.velocity,
            robot_radius=self.world.robot.radius,
        )

    def _observe(self, ranges: np.ndarray) -> Any:
        obs = self.observation_builder(self._frame(ranges))
        if self._to_uint8:
            return np.rint(np.asarray(obs) * 255.0).astype(np.uint8)
        return obs

    def _info(self, outcome: str, terms: dict[str, float]) -> dict[str, Any]:
        assert self._episode is not None
        return {
            "outcome": outcome,
            "reward_terms": terms,
            "distance": self._distance,
            "pose": self.world.pose,
            "time": self.world.time,
            "steps": self._steps,
            "episode_index": self._episode.index,
            "goal": self._episode.goal,
        }

    def _open_logger(self) -> None:
        from benchmark.log import EpisodeLogger

        assert self.log_dir is not None and self._episode is not None
        self.log_dir.mkdir(parents=True, exist_ok=True)
        name = (
            f"episode_{self._episode.index:04d}.mcap" if self._episode.index >= 0 else f"random_{self._resets:05d}.mcap"
        )
        self._logger = EpisodeLogger(
            self.log_dir / name,
            scene=self.world.scene,
            metadata={
                "suite": self.suite.name,
                "suite_hash": self.suite.suite_hash,
                "scene": self.suite_scene.id,
                "episode": str(self._episode.index),
                "seed": "" if self._reset_seed is None else str(self._reset_seed),
                "package_version": package_version(),
                **self.log_metadata,
            },
            lidar_angles=self.world.lidar.angles,
            range_max=self.world.lidar_config.range_max,
            goal=self._episode.goal,
        )

    def _log(self, ranges: np.ndarray, command: tuple[float, float], obs: Any) -> None:
        if self._logger is None:
            return
        every = self.log_map_every
        with_map = every > 0 and self._steps % every == 0 and isinstance(obs, np.ndarray) and obs.ndim == 3
        local_map = obs if with_map else None
        if local_map is not None and self._to_uint8:  # logs keep the observation's float form
            local_map = local_map.astype(np.float32) / 255.0
        self._logger.log_step(self.world.time, self.world.pose, ranges, command, local_map)

    def _close_logger(self) -> None:
        if self._logger is not None:
            self._logger.close()
            self._logger = None
