"""The policy protocol: one method, ``act(observation) -> (v, w)``, and a declaration of what it observes.

A policy is any object with

* ``observation``: an :class:`ObservationSpec` (observation name, its settings, the LiDAR it needs);
* ``act(observation) -> (v, w)``: linear velocity in m/s and angular velocity in rad/s;
* optionally ``reset(episode: EpisodeInfo) -> None``, called before each episode.

The runner clips (v, w) to the robot's limits (v in [0, v_max], |w| <= w_max); a non-finite or wrongly shaped
action ends the episode as ``error``. Stable-Baselines3's evaluator accepts anything with ``predict``; ours
accepts anything with ``act``.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any, Protocol, runtime_checkable

from benchmark.lidar import LidarConfig
from scenegen.navigability import ROBOT_RADIUS

__all__ = ["EpisodeInfo", "ObservationSpec", "Policy"]


@dataclass(frozen=True)
class ObservationSpec:
    """What a policy observes.

    Attributes:
        name: Registered observation name (``local_map``, ``scan``, ``dense``, ...).
        settings: Keyword settings of that observation.
        lidar: The LiDAR the policy expects (beams, FoV, range).
    """

    name: str = "local_map"
    settings: Mapping[str, Any] = field(default_factory=dict)
    lidar: LidarConfig = field(default_factory=LidarConfig)


@dataclass(frozen=True)
class EpisodeInfo:
    """What a policy is told at the start of an episode.

    Attributes:
        suite: Suite name.
        scene: Scene id.
        episode: Episode index within the scene.
        seed: Seed for any randomness the policy uses in this episode.
        control_period: Seconds between two ``act`` calls.
        v_max: Largest forward speed the robot executes, m/s.
        w_max: Largest turn rate the robot executes, rad/s.
        robot_radius: Footprint radius, m.
    """

    suite: str
    scene: str
    episode: int
    seed: int
    control_period: float = 0.1
    v_max: float = 0.25
    w_max: float = 1.0
    robot_radius: float = ROBOT_RADIUS


@runtime_checkable
class Policy(Protocol):
    """Anything that drives the robot from observations."""

    observation: ObservationSpec

    def act(self, observation: Any) -> tuple[float, float]:
        """(v m/s, w rad/s) for one observation."""
        ...
