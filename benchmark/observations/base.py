"""The sensor frame every observation reads and the protocol every observation follows.

The PyBullet env builds one :class:`SensorFrame` per control step (LiDAR scan, goal in the agent frame, last
command, robot radius) and hands it to an :class:`Observation`, which turns it into the policy's input. Agent
frame (DESIGN.md section 3): x forward, y left, angles counter-clockwise from the forward axis, SI units.

The helpers at the bottom are shared by the vector observations (``dense``, ``sparse``, ``minpool``, ...) so
that every one of them cleans ranges and normalises the goal and the velocity in exactly one way.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, fields
from typing import Protocol, runtime_checkable

import gymnasium
import numpy as np

from benchmark.errors import ObservationError

__all__ = [
    "DEFAULT_GOAL_RANGE",
    "DEFAULT_V_MAX",
    "DEFAULT_W_MAX",
    "Observation",
    "SensorFrame",
    "check_positive",
    "clean_ranges",
    "goal_part",
    "setting_names",
    "velocity_part",
]

DEFAULT_GOAL_RANGE = 10.0
"""m. Goal distances are divided by this and clipped to 1 in the vector observations (default scene 10 x 10 m)."""

DEFAULT_V_MAX = 0.25
"""m/s. Linear velocities are divided by this in the velocity vector (the paper's TD3 bound, DESIGN.md section 3)."""

DEFAULT_W_MAX = 1.0
"""rad/s. Angular velocities are divided by this in the velocity vector (the paper's DQN and TD3 bound)."""


@dataclass(frozen=True)
class SensorFrame:
    """What the robot knows at one control step, in the agent frame (x forward, y left).

    Attributes:
        ranges: (N,) float32, m. One range per beam; a beam with no return reports ``range_max``. Non-finite
            values (``inf`` from a real ROS driver, ``nan``) are treated as "no return" by every observation.
        angles: (N,) float32, rad. Beam directions, counter-clockwise from the robot's forward axis, in any
            order and any range (observations wrap them where it matters).
        range_max: m, > 0. The LiDAR's maximum range.
        goal_distance: d_t, m, >= 0. Robot centre to goal.
        goal_angle: alpha_t, rad. Goal bearing in the agent frame, counter-clockwise from forward, in (-pi, pi].
        velocity: (v m/s, w rad/s), the last command.
        robot_radius: m, >= 0. Radius of the disc footprint.

    Raises:
        ObservationError: ranges and angles that are not 1-D arrays of one length, or a non-positive range_max,
            a negative robot_radius, or a non-finite goal or velocity.
    """

    ranges: np.ndarray
    angles: np.ndarray
    range_max: float
    goal_distance: float
    goal_angle: float
    velocity: tuple[float, float]
    robot_radius: float

    def __post_init__(self) -> None:
        ranges = np.asarray(self.ranges, dtype=np.float32)
        angles = np.asarray(self.angles, dtype=np.float32)
        if ranges.ndim != 1 or angles.shape != ranges.shape:
            raise ObservationError(
                f"SensorFrame needs ranges and angles as 1-D arrays of one length (one entry per beam), got "
                f"ranges of shape {ranges.shape} and angles of shape {angles.shape}; pass the scan's (N,) arrays."
            )
        if not (math.isfinite(self.range_max) and self.range_max > 0):
            raise ObservationError(f"SensorFrame range_max={self.range_max!r} m must be a finite number > 0.")
        if not (math.isfinite(self.robot_radius) and self.robot_radius >= 0):
            raise ObservationError(f"SensorFrame robot_radius={self.robot_radius!r} m must be a finite number >= 0.")
        if not (math.isfinite(self.goal_distance) and self.goal_distance >= 0 and math.isfinite(self.goal_angle)):
            raise ObservationError(
                f"SensorFrame goal (goal_distance={self.goal_distance!r} m, goal_angle={self.goal_angle!r} rad) "
                "must be finite with goal_distance >= 0."
            )
        if len(self.velocity) != 2 or not all(math.isfinite(x) for x in self.velocity):
            raise ObservationError(
                f"SensorFrame velocity={self.velocity!r} must be two finite numbers (v m/s, w rad/s)."
            )
        object.__setattr__(self, "ranges", ranges)
        object.__setattr__(self, "angles", angles)
        object.__setattr__(self, "velocity", (float(self.velocity[0]), float(self.velocity[1])))

    @property
    def beams(self) -> int:
        """Number of beams N of the scan."""
        return int(self.ranges.shape[0])


@runtime_checkable
class Observation(Protocol):
    """Turns a :class:`SensorFrame` into a policy input.

    Implementations are small frozen dataclasses whose fields are their settings; ``space()`` depends on those
    settings only, never on a frame, and contains every output of ``__call__`` (dtype, shape and bounds).
    Every call returns freshly allocated arrays (replay buffers keep them).
    """

    name: str

    def space(self) -> gymnasium.spaces.Space:
        """The observation space (fixed for the observation's settings)."""
        ...

    def __call__(self, frame: SensorFrame) -> np.ndarray | dict[str, np.ndarray]:
        """The observation of one frame."""
        ...


def setting_names(cls: type) -> tuple[str, ...]:
    """The settings of an observation class: its dataclass fields that the constructor takes."""
    return tuple(f.name for f in fields(cls) if f.init)


def check_positive(owner: str, **values: float) -> None:
    """Raise :class:`ObservationError` unless every value is finite and > 0.

    Args:
        owner: Observation name used in the message.
        **values: Setting name -> value.
    """
    for key, value in values.items():
        try:
            ok = not isinstance(value, bool) and math.isfinite(float(value)) and float(value) > 0
        except (TypeError, ValueError):
            ok = False
        if not ok:
            raise ObservationError(f"{owner}: setting {key}={value!r} must be a finite number > 0.")


def clean_ranges(frame: SensorFrame) -> np.ndarray:
    """The frame's ranges with "no return" made explicit.

    Args:
        frame: The sensor frame.

    Returns:
        (N,) float64, m, in [0, range_max]: non-finite ranges become ``range_max``, the rest are clipped to
        [0, range_max].
    """
    ranges = frame.ranges.astype(np.float64)
    ranges[~np.isfinite(ranges)] = frame.range_max
    return np.clip(ranges, 0.0, frame.range_max)


def goal_part(frame: SensorFrame, goal_range: float) -> np.ndarray:
    """The normalised goal vector V_g = [d, alpha] used by every vector observation.

    Args:
        frame: The sensor frame.
        goal_range: m. Distances are divided by it and clipped to 1, so the Box bounds are finite.

    Returns:
        (2,) float64: ``[min(d, goal_range) / goal_range, alpha / pi]`` in [0, 1] x [-1, 1], alpha first
        wrapped to (-pi, pi].
    """
    alpha = math.atan2(math.sin(frame.goal_angle), math.cos(frame.goal_angle))
    if alpha <= -math.pi:
        alpha = math.pi
    return np.array([min(frame.goal_distance, goal_range) / goal_range, min(max(alpha / math.pi, -1.0), 1.0)])


def velocity_part(frame: SensorFrame, v_max: float, w_max: float) -> np.ndarray:
    """The normalised velocity vector V_a = [v, w] used by the ablation observations.

    Args:
        frame: The sensor frame.
        v_max: m/s. Linear velocity scale.
        w_max: rad/s. Angular velocity scale.

    Returns:
        (2,) float64: ``[v / v_max, w / w_max]``, each clipped to [-1, 1].
    """
    v, w = frame.velocity
    return np.clip(np.array([v / v_max, w / w_max]), -1.0, 1.0)
