"""Two reference policies without obstacle avoidance: ``straight`` (turn to the goal, then drive) and ``random``.

``straight`` is the floor every planner must beat (it only succeeds when the straight line to the goal is free);
``random`` draws uniform commands from a seeded generator and is reproducible per episode.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, ClassVar

import numpy as np

from benchmark.policies.base import EpisodeInfo
from benchmark.policies.errors import PolicyError, config_from_params
from benchmark.policies.scan_policy import (
    DEFAULT_EPISODE,
    ScanPolicy,
    ScanPolicyConfig,
    check_positive,
    robot_limits,
    scan_spec,
)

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


@dataclass(frozen=True)
class StraightConfig(ScanPolicyConfig):
    """Parameters of ``straight``.

    Attributes:
        heading_tolerance: rad; turn in place until the goal bearing |alpha| is below this, then drive.
        resume_turn: rad; while driving, go back to turning in place when |alpha| exceeds this.
        k_w: 1/s; turn rate per radian of bearing (w = k_w * alpha, clipped to w_max).

    With the caps ``v_max``, ``w_max`` and the LiDAR ``beams``, ``range_max`` of :class:`ScanPolicyConfig` (the
    policy ignores the scan).
    """

    policy: ClassVar[str] = "straight"

    heading_tolerance: float = 0.1
    resume_turn: float = 0.6
    k_w: float = 2.0

    def __post_init__(self) -> None:
        super().__post_init__()
        check_positive("straight", heading_tolerance=self.heading_tolerance, resume_turn=self.resume_turn, k_w=self.k_w)


class Straight(ScanPolicy):
    """Turns in place towards the goal, then drives straight at full speed, steering onto the bearing.

    No obstacle avoidance: it collides with whatever lies on the straight line to the goal.
    """

    config: StraightConfig

    def __init__(self, config: StraightConfig | None = None) -> None:
        super().__init__(config or StraightConfig())

    def reset(self, episode: EpisodeInfo) -> None:
        """Starts an episode: reads the robot's limits and starts by turning."""
        super().reset(episode)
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
class RandomConfig(ScanPolicyConfig):
    """Parameters of ``random``.

    Attributes:
        seed: Seed of the generator used until the first ``reset`` (which reseeds from the episode's seed).

    With the caps ``v_max``, ``w_max`` (speeds are sampled up to them, or up to the robot's) and the LiDAR ``beams``,
    ``range_max`` of :class:`ScanPolicyConfig` (the policy ignores the scan).
    """

    policy: ClassVar[str] = "random"
    seed: int = 0

    def __post_init__(self) -> None:
        if isinstance(self.seed, bool) or not isinstance(self.seed, int | np.integer):
            raise PolicyError(f"random: parameter seed={self.seed!r} must be an integer")
        super().__post_init__()


class Random(ScanPolicy):
    """Uniform (v, w) in [0, v_max] x [-w_max, w_max] from ``numpy.random.default_rng``.

    ``reset(episode)`` reseeds from ``episode.seed``, so an episode's actions depend only on its seed.
    """

    config: RandomConfig

    def __init__(self, config: RandomConfig | None = None) -> None:
        super().__init__(config or RandomConfig())
        self._rng = np.random.default_rng(self.config.seed)  # until the first reset

    def reset(self, episode: EpisodeInfo) -> None:
        """Starts an episode: reads the robot's limits and reseeds from ``episode.seed``."""
        super().reset(episode)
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
