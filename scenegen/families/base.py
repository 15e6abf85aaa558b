"""What every generator family shares: the base config, boundary walls and gap-checked placement."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import shapely

from metrics.frozen_config import bounded, check_bounds, check_in_range
from scenegen.errors import ConfigError
from scenegen.navigability import ROBOT_RADIUS
from scenegen.scene import Obstacle

__all__ = ["FamilyConfig", "Layout", "boundary_walls", "check_range"]


MAX_SIDE_M = 200.0
"""Largest scene side, m: 200 m at 0.05 m/px is a 4000 x 4000 grid; beyond, a typo (width_m=1e12) would allocate
petabytes."""


@dataclass(frozen=True)
class FamilyConfig:
    """Fields every family accepts (ranges declared with :func:`~metrics.frozen_config.bounded`).

    Attributes:
        width_m: Scene extent along x, m.
        height_m: Scene extent along y, m.
        walls: Surround the scene with walls.
        wall_thickness: Thickness of boundary and interior walls, m.
        height: Height of every obstacle, m (above any LiDAR mount).
        robot_radius: Radius of the disc robot the scene must admit, m (DESIGN.md section 3).
        min_free_share: Share of the robot-inflated free space that the main connected region must hold.
        max_tries: Rejection-sampling budget: scenes drawn before :class:`SceneGenerationError`.
    """

    width_m: float = bounded(10.0, 1.0, MAX_SIDE_M)
    height_m: float = bounded(10.0, 1.0, MAX_SIDE_M)
    walls: bool = True
    wall_thickness: float = bounded(0.1, 0.01, 1.0)
    height: float = bounded(0.5, 0.05)
    robot_radius: float = bounded(ROBOT_RADIUS, 0.01, 1.0)
    min_free_share: float = bounded(0.9, 0.01, 1.0)
    max_tries: int = bounded(100, 1)

    def __post_init__(self) -> None:
        check_bounds(self, ConfigError)
        self.validate()

    def validate(self) -> None:
        """Family-specific checks that depend on other fields (fixed ranges are :func:`bounded` fields, checked
        by :func:`metrics.frozen_config.check_bounds` before this); raise :class:`ConfigError` naming the field."""

    @property
    def inner(self) -> tuple[float, float, float, float]:
        """(xmin, ymin, xmax, ymax) of the area inside the boundary walls, m."""
        t = self.wall_thickness if self.walls else 0.0
        return (t, t, self.width_m - t, self.height_m - t)

    @property
    def min_passage(self) -> float:
        """Narrowest gap the robot passes on the inflated grid: its diameter plus a 0.1 m margin, m."""
        return 2 * self.robot_radius + 0.1


def check_range(cfg: object, name: str, low: float | None = None, high: float | None = None) -> None:
    """Raises ConfigError unless ``low <= cfg.name <= high``: for bounds that depend on other fields (fixed ones
    are :func:`~metrics.frozen_config.bounded` fields)."""
    check_in_range(f"{type(cfg).__name__}.{name}", getattr(cfg, name), low, high, ConfigError)


def boundary_walls(cfg: FamilyConfig) -> list[Obstacle]:
    """Four walls lining the scene's edges (empty when ``cfg.walls`` is False)."""
    if not cfg.walls:
        return []
    w, h, t = cfg.width_m, cfg.height_m, cfg.wall_thickness
    return [
        Obstacle.box((w / 2, t / 2), (w, t), height=cfg.height, kind="wall"),
        Obstacle.box((w / 2, h - t / 2), (w, t), height=cfg.height, kind="wall"),
        Obstacle.box((t / 2, h / 2), (t, h - 2 * t), height=cfg.height, kind="wall"),
        Obstacle.box((w - t / 2, h / 2), (t, h - 2 * t), height=cfg.height, kind="wall"),
    ]


class Layout:
    """Obstacles placed so far, with a gap check for new ones.

    ``try_add`` accepts an obstacle only when it lies inside the walls with at least ``gap`` metres to the walls
    and to every obstacle placed through ``try_add``; structural obstacles added with ``add`` (walls) are kept at
    ``gap`` too. Keeping gaps wider than the robot is what makes most draws navigable on the first try.
    """

    def __init__(self, cfg: FamilyConfig) -> None:
        self.cfg = cfg
        self.obstacles: list[Obstacle] = boundary_walls(cfg)
        self._geoms: list[shapely.Geometry] = []
        self._bounds = np.empty((0, 4))
        for wall in self.obstacles:
            self._remember(wall)
        xmin, ymin, xmax, ymax = cfg.inner
        self._inner = shapely.box(xmin, ymin, xmax, ymax)
        self._inner_cache: dict[float, shapely.Geometry] = {}

    def add(self, obstacle: Obstacle) -> None:
        """Adds an obstacle without checks (walls, partitions)."""
        self.obstacles.append(obstacle)
        self._remember(obstacle)

    def _remember(self, obstacle: Obstacle) -> None:
        self._geoms.append(obstacle.geometry)
        self._bounds = np.vstack([self._bounds, obstacle.geometry.bounds])

    def fits(self, obstacle: Obstacle, gap: float) -> bool:
        """True when ``obstacle`` lies ``gap`` m inside the walls and ``gap`` m from every placed obstacle."""
        geom = obstacle.geometry
        if not self._shrunk_inner(gap).covers(geom):
            return False
        # Bounding boxes first: only obstacles whose boxes come within ``gap`` need an exact distance.
        xmin, ymin, xmax, ymax = geom.bounds
        b = self._bounds
        near = np.flatnonzero(
            (b[:, 0] < xmax + gap) & (b[:, 2] > xmin - gap) & (b[:, 1] < ymax + gap) & (b[:, 3] > ymin - gap)
        )
        return not any(shapely.dwithin(self._geoms[i], geom, gap) for i in near)

    def _shrunk_inner(self, gap: float) -> shapely.Geometry:
        # Without walls obstacles may touch the scene edge; the robot is kept inside by the inflation border.
        if not self.cfg.walls:
            return self._inner
        if gap not in self._inner_cache:
            self._inner_cache[gap] = self._inner.buffer(-gap, join_style="mitre")
        return self._inner_cache[gap]

    def try_add(self, obstacle: Obstacle, gap: float) -> bool:
        """Adds ``obstacle`` when :meth:`fits`; returns whether it was added."""
        if self.fits(obstacle, gap):
            self.add(obstacle)
            return True
        return False

    def random_point(self, rng: np.random.Generator, margin: float = 0.0) -> tuple[float, float]:
        """Uniform point inside the walls, ``margin`` m from them."""
        xmin, ymin, xmax, ymax = self.cfg.inner
        return (float(rng.uniform(xmin + margin, xmax - margin)), float(rng.uniform(ymin + margin, ymax - margin)))
