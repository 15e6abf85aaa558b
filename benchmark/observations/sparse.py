"""The paper's ``Sparse`` comparison observation (Sec. VI-A, after its ref. b16): 10 ranges from -90 to 90 deg.

Layout, (samples + 2,) float32: ``[r(phi_0) / range_max, ..., r(phi_9) / range_max, d / goal_range, alpha / pi]``
with ``phi_k = linspace(-90, 90, samples)`` degrees (-90, -70, ..., 90 for 10 samples: both ends included,
20 degrees apart), right to left. ``r(phi)`` is the range of the beam whose angle is nearest to phi (angles
compared modulo 360 degrees; a tie goes to the beam listed first). A scan with no beam within
``max_offset_deg`` of some phi (a FoV narrower than 180 degrees, or too few beams) is an error rather than
a silently shifted sample. The goal part is V_g of :mod:`benchmark.observations.vectors`.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import gymnasium
import numpy as np

from benchmark.errors import ObservationError
from benchmark.observations.base import DEFAULT_GOAL_RANGE, SensorFrame, check_positive, clean_ranges, goal_part
from benchmark.observations.vectors import GOAL_HIGH, GOAL_LOW

__all__ = ["Sparse"]


@dataclass(frozen=True)
class Sparse:
    """Sparse LiDAR vector plus goal, (samples + 2,) float32 in [0, 1]^samples x [0, 1] x [-1, 1].

    Attributes:
        samples: Number of sampled directions, evenly from -90 to 90 degrees inclusive (the paper: 10).
        max_offset_deg: Largest allowed angle, degrees, between a sampled direction and its nearest beam
            (default 10: half the 20-degree spacing of the samples).
        goal_range: m, goal distance that maps to 1.

    Raises:
        ObservationError: on call, a scan with no beam near one of the sampled directions.
    """

    samples: int = 10
    max_offset_deg: float = 10.0
    goal_range: float = DEFAULT_GOAL_RANGE
    name: str = field(default="sparse", init=False)

    def __post_init__(self) -> None:
        if isinstance(self.samples, bool) or not isinstance(self.samples, int | np.integer) or self.samples < 2:
            raise ObservationError(f"sparse: setting samples={self.samples!r} must be an integer >= 2.")
        check_positive(self.name, max_offset_deg=self.max_offset_deg, goal_range=self.goal_range)

    @property
    def sample_angles(self) -> np.ndarray:
        """(samples,) float64, rad: the sampled directions, -pi/2 to pi/2 inclusive."""
        return np.deg2rad(np.linspace(-90.0, 90.0, self.samples))

    def space(self) -> gymnasium.spaces.Box:
        """Box of shape (samples + 2,), float32."""
        low = np.concatenate([np.zeros(self.samples, dtype=np.float32), GOAL_LOW])
        high = np.concatenate([np.ones(self.samples, dtype=np.float32), GOAL_HIGH])
        return gymnasium.spaces.Box(low, high, dtype=np.float32)

    def beam_indices(self, frame: SensorFrame) -> np.ndarray:
        """(samples,) intp: the beam nearest to each sampled direction.

        Raises:
            ObservationError: a direction whose nearest beam is more than ``max_offset_deg`` away.
        """
        offset = self.sample_angles[:, None] - frame.angles.astype(np.float64)[None, :]
        offset = np.abs((offset + np.pi) % (2 * np.pi) - np.pi)
        nearest = np.argmin(offset, axis=1)
        worst = np.max(offset[np.arange(self.samples), nearest])
        if np.rad2deg(worst) > self.max_offset_deg:
            raise ObservationError(
                f"sparse samples {self.samples} directions from -90 to 90 deg, but a scan of {frame.beams} beams "
                f"has its nearest beam {np.rad2deg(worst):.1f} deg from one of them (max_offset_deg="
                f"{self.max_offset_deg}); use a LiDAR covering -90..90 deg with beams at most "
                f"{2 * self.max_offset_deg:g} deg apart, or raise max_offset_deg."
            )
        return nearest

    def __call__(self, frame: SensorFrame) -> np.ndarray:
        """The sparse vector of one frame, (samples + 2,) float32."""
        ranges = clean_ranges(frame)[self.beam_indices(frame)] / frame.range_max
        return np.concatenate([ranges, goal_part(frame, self.goal_range)]).astype(np.float32)
