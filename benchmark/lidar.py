"""2D LiDAR: exact 2D ray casting against the scene (:mod:`benchmark.raycast`, the default) or PyBullet's
``rayTestBatch``; numpy arrays in and out, no per-beam Python loop."""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass
from operator import itemgetter
from typing import Any

import numpy as np
import pybullet

from benchmark.errors import WorldError
from benchmark.raycast import SceneRaycaster
from metrics.frozen_config import config_from_mapping
from scenegen.scene import Scene

__all__ = ["LIDAR_BACKENDS", "Lidar", "LidarConfig"]

LIDAR_BACKENDS = ("geometry", "pybullet")
"""``geometry``: exact 2D rays against the scene's obstacles (:class:`~benchmark.raycast.SceneRaycaster`, several
times faster); ``pybullet``: ``rayTestBatch`` in the world's client (the reference the geometry is tested against)."""


@dataclass(frozen=True)
class LidarConfig:
    """A planar LiDAR (DESIGN.md section 3; Table II varies beams and FoV).

    Attributes:
        beams: Number of beams.
        fov_deg: Field of view, degrees, centred on the robot's forward axis. 360 gives beams at
            0, 360/N, ... (no duplicate at 360); a smaller FoV spans [-fov/2, fov/2] inclusive.
        range_max: Maximum range, m; a beam with no return reports ``range_max``.
        noise_std: Standard deviation of Gaussian range noise, m (0 = noiseless); drawn from the world's
            seeded generator and clipped to [0, range_max].
        backend: How rays are cast, one of :data:`LIDAR_BACKENDS`. They agree to ~1e-7 m on most beams; PyBullet
            may stop up to its 1 mm collision margin short of a surface (1 mm / cos(incidence) in range), sees
            polygons as convex hulls grown by that margin, and differs on beams grazing a corner or a circle
            (see :mod:`benchmark.raycast`). Noise is drawn alike in both.
    """

    beams: int = 360
    fov_deg: float = 360.0
    range_max: float = 3.5
    noise_std: float = 0.0
    backend: str = "geometry"

    def __post_init__(self) -> None:
        if not (isinstance(self.beams, int) and 1 <= self.beams <= 16384):
            raise WorldError(f"LiDAR beams {self.beams!r} must be an integer in [1, 16384]")
        if not 0 < self.fov_deg <= 360:
            raise WorldError(f"LiDAR fov_deg {self.fov_deg!r} must be in (0, 360]")
        if not self.range_max > 0:
            raise WorldError(f"LiDAR range_max {self.range_max!r} must be positive (metres)")
        if not self.noise_std >= 0:
            raise WorldError(f"LiDAR noise_std {self.noise_std!r} must be >= 0 (metres)")
        if self.backend not in LIDAR_BACKENDS:
            raise WorldError(f"LiDAR backend {self.backend!r} is unknown; use one of {', '.join(LIDAR_BACKENDS)}")

    @classmethod
    def from_mapping(cls, values: Mapping[str, Any] | None) -> LidarConfig:
        """The LiDAR of a mapping of its fields (e.g. parsed JSON); ``None`` is the default LiDAR.

        Raises:
            WorldError: a key that is not a field (named, with the fields), or a value the fields' checks refuse.
        """
        return config_from_mapping(cls, values, what="the LiDAR", error=WorldError)

    def angles(self) -> np.ndarray:
        """(beams,) float32 beam angles, rad, counter-clockwise from forward."""
        if self.fov_deg >= 360:
            angles = np.arange(self.beams) * (2 * math.pi / self.beams)
            angles = np.where(angles > math.pi, angles - 2 * math.pi, angles)
        elif self.beams == 1:
            angles = np.zeros(1)
        else:
            half = math.radians(self.fov_deg) / 2
            angles = np.linspace(-half, half, self.beams)
        return angles.astype(np.float32)


class Lidar:
    """Casts a LiDAR's rays, by exact 2D geometry against ``scene`` or by ``rayTestBatch`` in PyBullet ``client``.

    Rays start ``start_offset`` m from the scan centre (0: at the centre; the world keeps its robot and the floor
    out of the rays' collision mask, and the geometry backend never sees them) and the range reported is measured
    from the centre. The ``geometry`` backend needs ``scene``, the scene loaded into ``client``.
    """

    def __init__(self, config: LidarConfig, client: int, start_offset: float = 0.0, scene: Scene | None = None) -> None:
        if config.backend == "geometry" and scene is None:
            raise WorldError("the geometry LiDAR backend needs the scene: Lidar(config, client, scene=scene)")
        self.config = config
        self.angles = config.angles()
        self.scene = scene
        self._client = client
        self._offset = float(start_offset)
        self._cos = np.cos(self.angles.astype(np.float64))
        self._sin = np.sin(self.angles.astype(np.float64))
        self._fraction = itemgetter(2)
        self._raycasters: dict[float, SceneRaycaster] = {}

    def raycaster(self, z: float) -> SceneRaycaster:
        """The scene's obstacles as seen at height z m (built once per height)."""
        if self.scene is None:
            raise WorldError("this LiDAR was built without its scene; pass scene= to use the geometry backend")
        found = self._raycasters.get(z)
        if found is None:
            found = self._raycasters[z] = SceneRaycaster(self.scene, z)
        return found

    def scan(self, x: float, y: float, yaw: float, z: float, rng: np.random.Generator | None = None) -> np.ndarray:
        """Ranges from a pose (x, y m; yaw rad) at height z m: (beams,) float32, metres."""
        if self.config.backend == "geometry":
            ranges = self.raycaster(z).cast(
                x, y, self._cos, self._sin, self.config.range_max, yaw=yaw, t_min=self._offset
            )
            hit = ranges < self.config.range_max
        else:
            ranges, hit = self._pybullet_ranges(x, y, yaw, z)
        if self.config.noise_std > 0 and rng is not None:
            # Beams without a return keep reporting range_max: noise models the range of a real echo.
            noisy = np.clip(ranges + rng.normal(0.0, self.config.noise_std, ranges.shape), 0.0, self.config.range_max)
            ranges = np.where(hit, noisy, ranges)
        return ranges.astype(np.float32)

    def _pybullet_ranges(self, x: float, y: float, yaw: float, z: float) -> tuple[np.ndarray, np.ndarray]:
        """(ranges m, hit?) of ``rayTestBatch``, both (beams,)."""
        c, s = math.cos(yaw), math.sin(yaw)
        dx = c * self._cos - s * self._sin
        dy = s * self._cos + c * self._sin
        reach = self.config.range_max - self._offset
        start = np.empty((len(dx), 3))
        start[:, 0], start[:, 1], start[:, 2] = x + self._offset * dx, y + self._offset * dy, z
        end = start.copy()
        end[:, 0] += reach * dx
        end[:, 1] += reach * dy
        hits = pybullet.rayTestBatch(start, end, numThreads=1, physicsClientId=self._client)
        fraction = np.fromiter(map(self._fraction, hits), dtype=np.float64, count=len(hits))
        return self._offset + fraction * reach, fraction < 1.0
