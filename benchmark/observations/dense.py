"""The paper's ``Dense`` comparison observation (Sec. VI-A, after its ref. b11): every range, normalised.

Layout, (beams + 2,) float32: ``[r_0 / range_max, ..., r_{N-1} / range_max, d / goal_range, alpha / pi]``.
The ranges keep the sensor's beam order (the raw scan); non-finite ranges count as no return (1.0). The goal
vector V_g (:mod:`benchmark.observations.vectors`) is appended as for every vector observation: the paper feeds
the goal g to all its comparison networks (Fig. 8), and a navigation policy cannot reach a goal it is not given.
The first ``beams`` entries alone are the 360-vector of the paper.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import gymnasium
import numpy as np

from benchmark.errors import ObservationError
from benchmark.observations.base import DEFAULT_GOAL_RANGE, SensorFrame, check_positive, clean_ranges, goal_part
from benchmark.observations.vectors import GOAL_HIGH, GOAL_LOW

__all__ = ["Dense"]


@dataclass(frozen=True)
class Dense:
    """Dense LiDAR vector plus goal, (beams + 2,) float32 in [0, 1]^beams x [0, 1] x [-1, 1].

    Attributes:
        beams: Number of beams the scan must have (the paper: 360).
        goal_range: m, goal distance that maps to 1.

    Raises:
        ObservationError: on call, a frame with another number of beams.
    """

    beams: int = 360
    goal_range: float = DEFAULT_GOAL_RANGE
    name: str = field(default="dense", init=False)

    def __post_init__(self) -> None:
        if isinstance(self.beams, bool) or not isinstance(self.beams, int | np.integer) or self.beams < 1:
            raise ObservationError(f"dense: setting beams={self.beams!r} must be an integer >= 1.")
        check_positive(self.name, goal_range=self.goal_range)

    def space(self) -> gymnasium.spaces.Box:
        """Box of shape (beams + 2,), float32."""
        low = np.concatenate([np.zeros(self.beams, dtype=np.float32), GOAL_LOW])
        high = np.concatenate([np.ones(self.beams, dtype=np.float32), GOAL_HIGH])
        return gymnasium.spaces.Box(low, high, dtype=np.float32)

    def __call__(self, frame: SensorFrame) -> np.ndarray:
        """The dense vector of one frame, (beams + 2,) float32."""
        if frame.beams != self.beams:
            raise ObservationError(
                f"dense needs a LiDAR with beams={self.beams}, got a scan of {frame.beams} beams; configure the "
                f"LiDAR with {self.beams} beams, or build the observation with get_observation('dense', "
                f"beams={frame.beams}) (the policy's input size changes), or use 'local_map', which takes any scan."
            )
        ranges = clean_ranges(frame) / frame.range_max
        return np.concatenate([ranges, goal_part(frame, self.goal_range)]).astype(np.float32)
