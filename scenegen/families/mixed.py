"""``mixed-v0``: a divider wall with a doorway, boxes, cylinders, posts and convex polygons in one scene."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import shapely

from metrics.frozen_config import bounded
from scenegen.families.base import FamilyConfig, Layout, check_range
from scenegen.families.clutter import ClutterConfig, random_obstacle
from scenegen.families.registry import register_family
from scenegen.scene import Obstacle


@dataclass(frozen=True)
class MixedConfig(FamilyConfig):
    """Attributes (besides FamilyConfig's):
    divider: Add a wall across the scene with one doorway.
    door_width: Doorway width, m.
    n_clutter: Boxes and cylinders (as clutter-v0).
    n_posts: Thin posts (as small-obstacles-v0).
    n_polygons: Convex polygons (hulls of random points; exported as meshes).
    polygon_radius: (min, max) radius of the disc the hull's points are drawn in, m.
    min_gap: Minimum distance between obstacles, m.
    """

    divider: bool = True
    door_width: float = 1.0
    n_clutter: int = bounded(8, 0, 60)
    n_posts: int = bounded(8, 0, 200)
    n_polygons: int = bounded(3, 0, 30)
    polygon_radius: tuple[float, float] = bounded((0.3, 0.7), 0.05, 2.0, interval=True)
    min_gap: float = 0.5

    def validate(self) -> None:
        check_range(self, "door_width", low=self.min_passage, high=3.0)
        check_range(self, "min_gap", low=self.min_passage)


def random_polygon(center: tuple[float, float], radius: float, rng: np.random.Generator, height: float) -> Obstacle:
    """Convex hull of 6 points drawn uniformly in a disc of ``radius`` m around ``center``."""
    angles = rng.uniform(0, 2 * math.pi, 6)
    radii = radius * np.sqrt(rng.uniform(0.3, 1.0, 6))
    points = shapely.MultiPoint(np.c_[center[0] + radii * np.cos(angles), center[1] + radii * np.sin(angles)])
    return Obstacle.polygon(list(points.convex_hull.exterior.coords)[:-1], height)


@register_family("mixed-v0", MixedConfig, "divider wall, boxes, cylinders, posts and polygons together")
def build_mixed(cfg: MixedConfig, rng: np.random.Generator) -> list[Obstacle]:
    layout = Layout(cfg)
    xmin, ymin, xmax, ymax = cfg.inner
    if cfg.divider:
        vertical = bool(rng.random() < 0.5)
        lo, hi = (xmin, xmax) if vertical else (ymin, ymax)
        along_lo, along_hi = (ymin, ymax) if vertical else (xmin, xmax)
        at = float(rng.uniform(lo + 0.35 * (hi - lo), lo + 0.65 * (hi - lo)))
        door = float(rng.uniform(along_lo + cfg.door_width, along_hi - cfg.door_width))
        for a, b in ((along_lo, door - cfg.door_width / 2), (door + cfg.door_width / 2, along_hi)):
            mid, length = (a + b) / 2, b - a
            center, size = (
                ((at, mid), (cfg.wall_thickness, length)) if vertical else ((mid, at), (length, cfg.wall_thickness))
            )
            layout.add(Obstacle.box(center, size, 0.0, cfg.height, "wall"))
    clutter = ClutterConfig(
        height=cfg.height,
        robot_radius=cfg.robot_radius,
        wall_thickness=cfg.wall_thickness,
        width_m=cfg.width_m,
        height_m=cfg.height_m,
        walls=cfg.walls,
    )
    for count, make in (
        (
            cfg.n_polygons,
            lambda: random_polygon(layout.random_point(rng), float(rng.uniform(*cfg.polygon_radius)), rng, cfg.height),
        ),
        (cfg.n_clutter, lambda: random_obstacle(clutter, layout, rng)),
        (
            cfg.n_posts,
            lambda: Obstacle.cylinder(layout.random_point(rng), float(rng.uniform(0.025, 0.075)), cfg.height, "post"),
        ),
    ):
        placed = 0
        for _ in range(count * 50):
            if placed >= count:
                break
            placed += layout.try_add(make(), cfg.min_gap)
    return layout.obstacles
