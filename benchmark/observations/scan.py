"""``scan``: the raw scan in SI units, for classic planners (APF, DWA) that reason in metres and radians.

A Dict of float32 arrays: ``ranges`` (N,) m (non-finite values read as ``range_max``), ``angles`` (N,) rad CCW
from forward, ``goal`` [d m, alpha rad] and ``velocity`` [v m/s, w rad/s], the last command.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import gymnasium
import numpy as np

from benchmark.errors import ObservationError
from benchmark.observations.base import SensorFrame, check_positive, clean_ranges

__all__ = ["Scan"]


@dataclass(frozen=True)
class Scan:
    """The scan, goal and velocity unnormalised.

    Attributes:
        beams: Number of beams the scan must have.
        range_max: m, the LiDAR's maximum range (the space's bound).
        goal_range: m, largest goal distance the space admits (distances beyond read as this).
        v_max: m/s, speed bound of the space.
        w_max: rad/s, turn-rate bound of the space.
    """

    beams: int = 360
    range_max: float = 3.5
    goal_range: float = 20.0
    v_max: float = 2.0
    w_max: float = 5.0
    name: str = field(default="scan", init=False)

    def __post_init__(self) -> None:
        if isinstance(self.beams, bool) or not isinstance(self.beams, int | np.integer) or self.beams < 1:
            raise ObservationError(f"scan: setting beams={self.beams!r} must be an integer >= 1.")
        check_positive(
            self.name, range_max=self.range_max, goal_range=self.goal_range, v_max=self.v_max, w_max=self.w_max
        )

    def space(self) -> gymnasium.spaces.Dict:
        """Dict of Boxes ``ranges``, ``angles``, ``goal``, ``velocity`` (float32)."""
        f32 = np.float32
        return gymnasium.spaces.Dict(
            {
                "ranges": gymnasium.spaces.Box(0.0, self.range_max, (self.beams,), f32),
                "angles": gymnasium.spaces.Box(-math.pi, math.pi, (self.beams,), f32),
                "goal": gymnasium.spaces.Box(np.array([0.0, -math.pi], f32), np.array([self.goal_range, math.pi], f32)),
                "velocity": gymnasium.spaces.Box(
                    np.array([-self.v_max, -self.w_max], f32), np.array([self.v_max, self.w_max], f32)
                ),
            }
        )

    def __call__(self, frame: SensorFrame) -> dict[str, np.ndarray]:
        """The scan of one frame."""
        if frame.beams != self.beams:
            raise ObservationError(
                f"scan expects {self.beams} beams, got {frame.beams}; build it with get_observation('scan',"
                f" beams={frame.beams})"
            )
        if frame.range_max > self.range_max + 1e-6:
            raise ObservationError(
                f"scan has range_max={self.range_max} m but the LiDAR reaches {frame.range_max} m; build it with"
                f" get_observation('scan', range_max={frame.range_max})"
            )
        angles = np.remainder(frame.angles.astype(np.float64) + math.pi, 2 * math.pi) - math.pi
        return {
            "ranges": np.minimum(clean_ranges(frame), self.range_max).astype(np.float32),
            "angles": np.clip(angles, -math.pi, math.pi).astype(np.float32),
            "goal": np.clip(
                np.array([frame.goal_distance, frame.goal_angle], np.float32),
                np.array([0.0, -math.pi], np.float32),
                np.array([self.goal_range, math.pi], np.float32),
            ),
            "velocity": np.clip(
                np.array(frame.velocity, np.float32), [-self.v_max, -self.w_max], [self.v_max, self.w_max]
            ).astype(np.float32),
        }
