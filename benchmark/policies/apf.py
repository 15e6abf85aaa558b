"""Artificial potential field (Khatib 1986) on the LiDAR scan: the ``apf`` baseline.

Forces live in the robot frame (x forward, y left). The goal pulls with a conic-saturated attractive force
``F_att = k_att * min(d, d_sat) * u_goal``; every LiDAR endpoint whose surface distance ``s = range - r`` (r the
robot radius) is below the influence distance ``d0`` pushes with Khatib's repulsive force
``k_rep * (1/s - 1/d0) / s^2`` along the direction from the point to the robot. Each endpoint's force is weighted
by its beam's angular width (rad), so the total approximates an integral over the scan and does not change with
the beam count. The resultant's direction is the desired heading ``phi`` (rad, CCW from forward) and

    w = clip(k_w * phi, -w_max, w_max)
    v = v_max * max(0, cos phi) * clip((s_front - stop_distance) / (slow_distance - stop_distance), 0, 1)

with ``s_front`` the smallest surface distance to an endpoint in the swept corridor ahead (|y| < r + margin,
x > 0). Like every potential field it has local minima where attraction and repulsion cancel (a U-shaped
obstacle opening towards the robot with the goal behind it): there it stops or oscillates until the episode
times out, which is the failure the paper's Fig. "sampled trajectories" shows.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, ClassVar

import numpy as np

from benchmark.policies.base import EpisodeInfo
from benchmark.policies.errors import PolicyError, config_from_params
from benchmark.policies.scan_policy import ScanPolicy, ScanPolicyConfig, check_positive

__all__ = ["APF", "APFConfig", "make_apf"]


@dataclass(frozen=True)
class APFConfig(ScanPolicyConfig):
    """Parameters of the potential field.

    Attributes:
        k_att: Attractive gain, 1/m (force per metre of goal distance).
        d_sat: m; the attraction grows with distance up to ``d_sat`` and stays constant beyond (conic well).
        k_rep: Repulsive gain, m^2 (force units x m^3 per radian of scan).
        d0: Influence distance, m, from the robot's surface; endpoints farther away do not repel.
        k_w: 1/s; turn rate per radian of heading error.
        slow_distance: m; forward speed is reduced when an endpoint in the corridor ahead is closer than this.
        stop_distance: m; forward speed is zero when an endpoint in the corridor ahead is this close (surface).
        margin: m added to the robot radius for the width of the corridor ahead.

    With the caps ``v_max``, ``w_max`` and the LiDAR ``beams``, ``range_max`` of :class:`ScanPolicyConfig`; beams at
    ``range_max`` carry no return and do not repel.
    """

    policy: ClassVar[str] = "apf"

    k_att: float = 1.0
    d_sat: float = 1.0
    k_rep: float = 0.02
    d0: float = 0.6
    k_w: float = 2.5
    slow_distance: float = 0.5
    stop_distance: float = 0.05
    margin: float = 0.05

    def __post_init__(self) -> None:
        super().__post_init__()
        check_positive(
            "apf",
            k_att=self.k_att,
            d_sat=self.d_sat,
            k_rep=self.k_rep,
            d0=self.d0,
            k_w=self.k_w,
            slow_distance=self.slow_distance,
        )
        if not 0 <= self.stop_distance < self.slow_distance or not self.margin >= 0:
            raise PolicyError(
                f"apf: need 0 <= stop_distance ({self.stop_distance}) < slow_distance ({self.slow_distance}) m"
                f" and margin ({self.margin}) >= 0 m"
            )


class APF(ScanPolicy):
    """Potential-field policy on the ``scan`` observation; see the module docstring for the equations."""

    config: APFConfig

    def __init__(self, config: APFConfig | None = None) -> None:
        super().__init__(config or APFConfig())

    def reset(self, episode: EpisodeInfo) -> None:
        """Starts an episode: reads the robot's limits and radius."""
        super().reset(episode)
        self._radius = float(episode.robot_radius)

    def force(self, observation: dict[str, Any]) -> np.ndarray:
        """Resultant force (2,) in the robot frame (x forward, y left) for a ``scan`` observation."""
        cfg = self.config
        d, alpha = (float(x) for x in observation["goal"])
        attraction = cfg.k_att * min(d, cfg.d_sat) * np.array([math.cos(alpha), math.sin(alpha)])
        ranges = np.asarray(observation["ranges"], dtype=np.float64)
        angles = np.asarray(observation["angles"], dtype=np.float64)
        surface = np.maximum(ranges - self._radius, 0.01)
        near = (surface < cfg.d0) & (ranges < cfg.range_max - 1e-3)
        if not near.any():
            return attraction
        s, a = surface[near], angles[near]
        magnitude = cfg.k_rep * (1.0 / s - 1.0 / cfg.d0) / s**2 * beam_width(angles)
        repulsion = -np.array([np.dot(magnitude, np.cos(a)), np.dot(magnitude, np.sin(a))])
        return attraction + repulsion

    def act(self, observation: dict[str, Any]) -> tuple[float, float]:
        """(v m/s, w rad/s) from a ``scan`` observation."""
        cfg = self.config
        fx, fy = self.force(observation)
        heading = math.atan2(fy, fx)
        w = float(np.clip(cfg.k_w * heading, -self._w_max, self._w_max))
        ranges = np.asarray(observation["ranges"], dtype=np.float64)
        angles = np.asarray(observation["angles"], dtype=np.float64)
        x, y = ranges * np.cos(angles), ranges * np.sin(angles)
        ahead = (x > 0) & (np.abs(y) < self._radius + cfg.margin) & (ranges < cfg.range_max - 1e-3)
        front = float(np.min(x[ahead] - self._radius, initial=np.inf))
        slow = min(1.0, max(0.0, (front - cfg.stop_distance) / (cfg.slow_distance - cfg.stop_distance)))
        v = self._v_max * max(0.0, math.cos(heading)) * slow
        return float(v), w


def beam_width(angles: np.ndarray) -> float:
    """Angular spacing of a scan's beams, rad (2 pi / N for a full circle, the span / (N - 1) otherwise)."""
    n = len(angles)
    if n < 2:
        return 2 * math.pi
    span = float(np.max(angles) - np.min(angles))
    return 2 * math.pi / n if span > 2 * math.pi * (1 - 1.5 / n) else span / (n - 1)


def make_apf(**params: Any) -> APF:
    """An ``apf`` policy; ``params`` are :class:`APFConfig` fields.

    Raises:
        PolicyError: an unknown parameter or an invalid value.
    """
    return APF(config_from_params("apf", APFConfig, params))
