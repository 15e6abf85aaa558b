"""The paper's ``Minpool`` and ``IPAPRec`` comparison observations (Sec. VI-A, after its refs. b17 and IPAPRec).

Both reduce the scan to ``sectors`` (36) minima. Sector k covers the bearings
``[-180 + k * 360 / sectors, -180 + (k + 1) * 360 / sectors)`` degrees (k = 0 starts behind the robot and
the sectors go counter-clockwise, so 10-degree sectors of a 360-beam scan at -180, -179, ..., 179 degrees hold
ten consecutive beams each, as in b17). Beam angles are wrapped to [-180, 180) first; a beam within 1e-6 of a
sector's start belongs to that sector (float32 angles). Each sector's value is the minimum range of the beams
actually present in it; a sector with no beam (a FoV under 360 degrees, or fewer beams than sectors) reads as
no return, ``range_max``. Non-finite ranges count as no return.

* ``minpool``, (sectors + 2,) float32: ``[m_0 / range_max, ..., m_35 / range_max, d / goal_range, alpha / pi]``.
* ``ipaprec``, (sectors + 2,) float32: ``[m_0, ..., m_35, d / goal_range, alpha / pi]`` with the minima in
  metres, not normalised: the IPAPRec layer (the DRL agents' trainable adaptively parametric reciprocal
  preprocessing, beta initialised to -1, so it starts as 1 / m) consumes ranges in metres and learns its own
  scaling. The Box bound of the minima is the ``range_max`` setting (default 3.5 m, DESIGN.md section 3); a
  LiDAR with a longer range is an error.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import gymnasium
import numpy as np

from benchmark.errors import ObservationError
from benchmark.observations.base import DEFAULT_GOAL_RANGE, SensorFrame, check_positive, clean_ranges, goal_part
from benchmark.observations.vectors import GOAL_HIGH, GOAL_LOW

__all__ = ["IpaPRec", "Minpool", "sector_indices", "sector_minima"]


def sector_indices(angles: np.ndarray, sectors: int) -> np.ndarray:
    """The sector of each beam.

    Args:
        angles: (N,) rad, any range.
        sectors: Number of equal sectors of the full circle.

    Returns:
        (N,) intp in [0, sectors): sector k covers ``[-pi + k w, -pi + (k + 1) w)``, ``w = 2 pi / sectors``.
    """
    turns = (np.asarray(angles, dtype=np.float64) + math.pi) / (2 * math.pi)
    turns -= np.floor(turns)
    return np.floor(turns * sectors + 1e-6).astype(np.intp) % sectors


def sector_minima(frame: SensorFrame, sectors: int) -> np.ndarray:
    """Minimum range per sector.

    Args:
        frame: The sensor frame.
        sectors: Number of equal sectors (see :func:`sector_indices`).

    Returns:
        (sectors,) float64, m, in [0, range_max]; ``range_max`` where a sector holds no beam.
    """
    minima = np.full(sectors, frame.range_max, dtype=np.float64)
    np.minimum.at(minima, sector_indices(frame.angles, sectors), clean_ranges(frame))
    return minima


def _check_sectors(owner: str, sectors: object) -> None:
    if isinstance(sectors, bool) or not isinstance(sectors, int | np.integer) or sectors < 1:
        raise ObservationError(f"{owner}: setting sectors={sectors!r} must be an integer >= 1.")


@dataclass(frozen=True)
class Minpool:
    """Sector minima normalised by range_max plus goal, (sectors + 2,) float32 in [0, 1]^sectors x V_g bounds.

    Attributes:
        sectors: Number of equal sectors of the circle (the paper: 36, i.e. 10 degrees each).
        goal_range: m, goal distance that maps to 1.
    """

    sectors: int = 36
    goal_range: float = DEFAULT_GOAL_RANGE
    name: str = field(default="minpool", init=False)

    def __post_init__(self) -> None:
        _check_sectors(self.name, self.sectors)
        check_positive(self.name, goal_range=self.goal_range)

    def space(self) -> gymnasium.spaces.Box:
        """Box of shape (sectors + 2,), float32."""
        low = np.concatenate([np.zeros(self.sectors, dtype=np.float32), GOAL_LOW])
        high = np.concatenate([np.ones(self.sectors, dtype=np.float32), GOAL_HIGH])
        return gymnasium.spaces.Box(low, high, dtype=np.float32)

    def __call__(self, frame: SensorFrame) -> np.ndarray:
        """The minpool vector of one frame, (sectors + 2,) float32."""
        minima = sector_minima(frame, self.sectors) / frame.range_max
        return np.concatenate([minima, goal_part(frame, self.goal_range)]).astype(np.float32)


@dataclass(frozen=True)
class IpaPRec:
    """The IPAPRec layer's input: sector minima in metres plus goal, (sectors + 2,) float32.

    Attributes:
        sectors: Number of equal sectors of the circle (36).
        range_max: m, the upper Box bound of the minima; frames from a LiDAR with a longer range are refused.
        goal_range: m, goal distance that maps to 1.

    Raises:
        ObservationError: on call, a frame whose range_max exceeds the setting.
    """

    sectors: int = 36
    range_max: float = 3.5
    goal_range: float = DEFAULT_GOAL_RANGE
    name: str = field(default="ipaprec", init=False)

    def __post_init__(self) -> None:
        _check_sectors(self.name, self.sectors)
        check_positive(self.name, range_max=self.range_max, goal_range=self.goal_range)

    def space(self) -> gymnasium.spaces.Box:
        """Box [0, range_max]^sectors x [0, 1] x [-1, 1], float32."""
        low = np.concatenate([np.zeros(self.sectors, dtype=np.float32), GOAL_LOW])
        high = np.concatenate([np.full(self.sectors, self.range_max, dtype=np.float32), GOAL_HIGH])
        return gymnasium.spaces.Box(low, high, dtype=np.float32)

    def __call__(self, frame: SensorFrame) -> np.ndarray:
        """The ipaprec vector of one frame, (sectors + 2,) float32, minima in metres."""
        if frame.range_max > self.range_max:
            raise ObservationError(
                f"ipaprec was built for range_max={self.range_max} m, got a scan with range_max="
                f"{frame.range_max} m; build it with get_observation('ipaprec', range_max={frame.range_max})."
            )
        minima = sector_minima(frame, self.sectors)
        out = np.concatenate([minima, goal_part(frame, self.goal_range)]).astype(np.float32)
        out[: self.sectors] = np.minimum(out[: self.sectors], np.float32(self.range_max))
        return out
