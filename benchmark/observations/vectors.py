"""The ablation study's vector parts (paper Sec. VI-B): the goal vector V_g and the velocity vector V_a.

Both are normalised so that their Box bounds are finite (gymnasium's checker rejects infinite bounds):
V_g = ``[min(d, goal_range) / goal_range, alpha / pi]`` in [0, 1] x [-1, 1] and
V_a = ``[v / v_max, w / w_max]`` clipped to [-1, 1]^2. Every vector observation of this package uses these two
definitions (:func:`benchmark.observations.base.goal_part`, :func:`~benchmark.observations.base.velocity_part`).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import gymnasium
import numpy as np

from benchmark.observations.base import (
    DEFAULT_GOAL_RANGE,
    DEFAULT_V_MAX,
    DEFAULT_W_MAX,
    SensorFrame,
    check_positive,
    goal_part,
    velocity_part,
)

__all__ = ["GOAL_HIGH", "GOAL_LOW", "VELOCITY_HIGH", "VELOCITY_LOW", "GoalVector", "VelocityVector"]

GOAL_LOW = np.array([0.0, -1.0], dtype=np.float32)
"""Lower bounds of V_g = [d / goal_range, alpha / pi]."""
GOAL_HIGH = np.array([1.0, 1.0], dtype=np.float32)
"""Upper bounds of V_g."""
VELOCITY_LOW = np.array([-1.0, -1.0], dtype=np.float32)
"""Lower bounds of V_a = [v / v_max, w / w_max]."""
VELOCITY_HIGH = np.array([1.0, 1.0], dtype=np.float32)
"""Upper bounds of V_a."""


@dataclass(frozen=True)
class GoalVector:
    """V_g: (2,) float32 ``[min(d, goal_range) / goal_range, alpha / pi]`` in [0, 1] x [-1, 1].

    Attributes:
        goal_range: m, the distance that maps to 1 (farther goals are clipped to 1).
    """

    goal_range: float = DEFAULT_GOAL_RANGE
    name: str = field(default="goal_vector", init=False)

    def __post_init__(self) -> None:
        check_positive(self.name, goal_range=self.goal_range)

    def space(self) -> gymnasium.spaces.Box:
        """Box [0, 1] x [-1, 1], float32."""
        return gymnasium.spaces.Box(GOAL_LOW, GOAL_HIGH, dtype=np.float32)

    def __call__(self, frame: SensorFrame) -> np.ndarray:
        """V_g of one frame, (2,) float32."""
        return goal_part(frame, self.goal_range).astype(np.float32)


@dataclass(frozen=True)
class VelocityVector:
    """V_a: (2,) float32 ``[v / v_max, w / w_max]`` of the last command, clipped to [-1, 1]^2.

    Attributes:
        v_max: m/s, the linear velocity that maps to 1 (paper TD3: 0.25).
        w_max: rad/s, the angular velocity that maps to 1 (paper: 1.0).
    """

    v_max: float = DEFAULT_V_MAX
    w_max: float = DEFAULT_W_MAX
    name: str = field(default="velocity_vector", init=False)

    def __post_init__(self) -> None:
        check_positive(self.name, v_max=self.v_max, w_max=self.w_max)

    def space(self) -> gymnasium.spaces.Box:
        """Box [-1, 1]^2, float32."""
        return gymnasium.spaces.Box(VELOCITY_LOW, VELOCITY_HIGH, dtype=np.float32)

    def __call__(self, frame: SensorFrame) -> np.ndarray:
        """V_a of one frame, (2,) float32."""
        return velocity_part(frame, self.v_max, self.w_max).astype(np.float32)
