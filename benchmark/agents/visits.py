"""Visit-count grid of the training scene: how often the robot centre was in each map pixel (input of Eq. 13).

Pixel convention of DESIGN.md section 2: row 0 is the top row, pixel (r, c) covers x in [c R, (c + 1) R) and
y in [H_m - (r + 1) R, H_m - r R). Saved as ``visits.npy``, int64 of the scene map's shape (200 x 200 for a
10 m scene at 0.05 m/px); it sums to the number of training steps (to the chosen checkpoint's step after
``train select``).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from scenegen.occupancy import OccupancyMap

__all__ = ["VisitGrid"]


class VisitGrid:
    """Counts of robot-centre positions per map pixel.

    Args:
        occupancy: The scene's map; the counts have its grid's shape and its cells
            (:meth:`OccupancyMap.world_to_cell`).
    """

    def __init__(self, occupancy: OccupancyMap) -> None:
        self.map = occupancy
        self.counts = np.zeros(occupancy.shape, dtype=np.int64)

    def add(self, x: float, y: float) -> None:
        """Counts one step at world position (x, y) m (clamped to the grid)."""
        self.counts[self.map.world_to_cell(x, y)] += 1

    def save(self, path: Path) -> None:
        """Writes ``counts`` as ``.npy``."""
        np.save(path, self.counts)
