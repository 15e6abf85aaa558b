"""What the scan baselines (``apf``, ``dwa``, ``straight``, ``random``) share: a config that holds the LiDAR of their
``scan`` observation and caps on the robot's limits (:class:`ScanPolicyConfig`), and a policy skeleton that builds
the observation from it and reads the robot's limits at every episode start (:class:`ScanPolicy`)."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import ClassVar

from benchmark.lidar import LidarConfig
from benchmark.policies.base import EpisodeInfo, ObservationSpec
from benchmark.policies.errors import PolicyError

__all__ = ["DEFAULT_EPISODE", "ScanPolicy", "ScanPolicyConfig", "check_positive", "robot_limits", "scan_spec"]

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
class ScanPolicyConfig:
    """The parameters every scan policy has (a subclass adds its own and names its policy in ``policy``).

    Attributes:
        v_max: m/s cap on the forward speed; None uses the robot's v_max (from the episode, 0.25 by default).
        w_max: rad/s cap on the turn rate; None uses the robot's w_max (1.0 by default).
        beams: LiDAR beams of the observation.
        range_max: LiDAR range, m; beams at this range carry no return.
    """

    policy: ClassVar[str] = "scan policy"
    v_max: float | None = None
    w_max: float | None = None
    beams: int = 360
    range_max: float = 3.5

    def __post_init__(self) -> None:
        check_positive(self.policy, v_max=self.v_max, w_max=self.w_max, range_max=self.range_max)

    @property
    def lidar(self) -> LidarConfig:
        """The LiDAR of the policy's ``scan`` observation (360 degrees)."""
        return LidarConfig(beams=self.beams, range_max=self.range_max)


class ScanPolicy:
    """A policy on the ``scan`` observation of ``config.lidar``; ``reset`` reads the robot's limits (capped by the
    config) into ``self._v_max`` and ``self._w_max``. Subclasses extend ``reset`` and write ``act``."""

    def __init__(self, config: ScanPolicyConfig) -> None:
        self.config = config
        self.observation = scan_spec(config.beams, config.range_max)
        self.reset(DEFAULT_EPISODE)

    def reset(self, episode: EpisodeInfo) -> None:
        """Starts an episode: reads the robot's limits."""
        self._v_max, self._w_max = robot_limits(episode, self.config.v_max, self.config.w_max)
