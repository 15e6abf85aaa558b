"""Two reference policies without obstacle avoidance: ``straight`` (turn to the goal, then drive) and ``random``.

``straight`` is the floor every planner must beat (it only succeeds when the straight line to the goal is free);
``random`` draws uniform commands from a seeded generator and is reproducible per episode.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from benchmark.lidar import LidarConfig
from benchmark.policies.base import EpisodeInfo, ObservationSpec
from benchmark.policies.errors import PolicyError, config_from_params

__all__ = [
    "DEFAULT_EPISODE",
    "Random",
    "RandomConfig",
    "Straight",
    "StraightConfig",
    "make_random",
    "make_straight",
    "robot_limits",
    "scan_spec",
]

DEFAULT_EPISODE = EpisodeInfo(suite="", scene="", episode=0, seed=0)
"""The episode a policy assumes before its first ``reset``: the paper's robot (0.25 m/s, 1 rad/s, r 0.15 m, 0.1 s)."""


def scan_spec(beams: int, range_max: float, fov_deg: float = 360.0) -> ObservationSpec:
    """The ``scan`` observation of a LiDAR with ``beams`` beams over ``fov_deg`` degrees reaching ``range_max`` m."""
    return ObservationSpec(
        "scan",
        {"beams": beams, "range_max": range_max},
        LidarConfig(beams=beams, fov_deg=fov_deg, range_max=range_max),
    )


def robot_limits(episode: EpisodeInfo, v_cap: float | None, w_cap: float | None) -> tuple[float, float]:
    """(v_max m/s, w_max rad/s): the episode's robot limits, lowered to a policy's own caps where it has them."""
    v_max = episode.v_max if v_cap is None else min(v_cap, episode.v_max)
    w_max = episode.w_max if w_cap is None else min(w_cap, episode.w_max)
    return float(v_max), float(w_max)


def check_positive(policy: str, **values: float | None) -> None:
    """Raises PolicyError for a value that is not None and not a finite number > 0."""
    for name, value in values.items():
        if value is not None and not (isinstance(value, int | float) and math.isfinite(value) and value > 0):
            raise PolicyError(f"{policy}: parameter {name}={value!r} must be a finite number > 0")


@dataclass(frozen=True)
class StraightConfig:
    """Parameters of ``straight``.

    Attributes:
        heading_tolerance: rad; turn in place until the goal bearing |alpha| is below this, then drive.
        resume_turn: rad; while driving, go back to turning in place when |alpha| exceeds this.
        k_w: 1/s; turn rate per radian of bearing (w = k_w * alpha, clipped to w_max).
        v_max: m/s cap on the driving speed; None drives at the robot's v_max.
        w_max: rad/s cap on the turn rate; None uses the robot's w_max.
        beams: LiDAR beams of the observation (the policy ignores the scan).
        range_max: LiDAR range of the observation, m.
    """

    heading_tolerance: float = 0.1
    resume_turn: float = 0.6
    k_w: float = 2.0
    v_max: float | None = None
    w_max: float | None = None
    beams: int = 360
    range_max: float = 3.5

    def __post_init__(self) -> None:
        check_positive(
            "straight",
            heading_tolerance=self.heading_tolerance,
            resume_turn=self.resume_turn,
            k_w=self.k_w,
            v_max=self.v_max,
            w_max=self.w_max,
            range_max=self.range_max,
        )


class Straight:
    """Turns in place towards the goal, then drives straight at full speed, steering onto the bearing.

    No obstacle avoidance: it collides with whatever lies on the straight line to the goal.
    """

    def __init__(self, config: StraightConfig | None = None) -> None:
        self.config = config or StraightConfig()
        self.observation = scan_spec(self.config.beams, self.config.range_max)
        self.reset(DEFAULT_EPISODE)

    def reset(self, episode: EpisodeInfo) -> None:
        """Starts an episode: reads the robot's limits and starts by turning."""
        self._v_max, self._w_max = robot_limits(episode, self.config.v_max, self.config.w_max)
        self._driving = False

    def act(self, observation: dict[str, Any]) -> tuple[float, float]:
        """(v m/s, w rad/s) from a ``scan`` observation (only its ``goal`` [d, alpha] is used)."""
        alpha = float(observation["goal"][1])
        cfg = self.config
        if self._driving and abs(alpha) > cfg.resume_turn:
            self._driving = False
        elif not self._driving and abs(alpha) < cfg.heading_tolerance:
            self._driving = True
        w = float(np.clip(cfg.k_w * alpha, -self._w_max, self._w_max))
        if not self._driving:
            # Turning at a rate proportional to the bearing alone would crawl to the tolerance; turn at least at
            # a fifth of w_max so the robot lines up in bounded time.
            w = math.copysign(max(abs(w), 0.2 * self._w_max), alpha)
            return 0.0, w
        return self._v_max, w


@dataclass(frozen=True)
class RandomConfig:
    """Parameters of ``random``.

    Attributes:
        seed: Seed of the generator used until the first ``reset`` (which reseeds from the episode's seed).
        v_max: m/s cap on the sampled speed; None samples up to the robot's v_max.
        w_max: rad/s cap on the sampled turn rate; None samples in the robot's [-w_max, w_max].
        beams: LiDAR beams of the observation (the policy ignores it).
        range_max: LiDAR range of the observation, m.
    """

    seed: int = 0
    v_max: float | None = None
    w_max: float | None = None
    beams: int = 360
    range_max: float = 3.5

    def __post_init__(self) -> None:
        if isinstance(self.seed, bool) or not isinstance(self.seed, int | np.integer):
            raise PolicyError(f"random: parameter seed={self.seed!r} must be an integer")
        check_positive("random", v_max=self.v_max, w_max=self.w_max, range_max=self.range_max)


class Random:
    """Uniform (v, w) in [0, v_max] x [-w_max, w_max] from ``numpy.random.default_rng``.

    ``reset(episode)`` reseeds from ``episode.seed``, so an episode's actions depend only on its seed.
    """

    def __init__(self, config: RandomConfig | None = None) -> None:
        self.config = config or RandomConfig()
        self.observation = scan_spec(self.config.beams, self.config.range_max)
        self._v_max, self._w_max = robot_limits(DEFAULT_EPISODE, self.config.v_max, self.config.w_max)
        self._rng = np.random.default_rng(self.config.seed)

    def reset(self, episode: EpisodeInfo) -> None:
        """Starts an episode: reads the robot's limits and reseeds from ``episode.seed``."""
        self._v_max, self._w_max = robot_limits(episode, self.config.v_max, self.config.w_max)
        self._rng = np.random.default_rng(episode.seed)

    def act(self, observation: Any) -> tuple[float, float]:
        """(v m/s, w rad/s) drawn uniformly; the observation is ignored."""
        v = self._rng.uniform(0.0, self._v_max)
        w = self._rng.uniform(-self._w_max, self._w_max)
        return float(v), float(w)


def make_straight(**params: Any) -> Straight:
    """A ``straight`` policy; ``params`` are :class:`StraightConfig` fields.

    Raises:
        PolicyError: an unknown parameter or an invalid value.
    """
    return Straight(config_from_params("straight", StraightConfig, params))


def make_random(seed: int = 0, **params: Any) -> Random:
    """A ``random`` policy seeded with ``seed`` until its first ``reset``; ``params`` are :class:`RandomConfig` fields.

    Raises:
        PolicyError: an unknown parameter or an invalid value.
    """
    return Random(config_from_params("random", RandomConfig, {"seed": seed, **params}))
