"""``clutter-v0``: boxes and cylinders scattered to a target density (the paper's training scene a)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from metrics.frozen_config import bounded
from scenegen.families.base import FamilyConfig, Layout, check_range
from scenegen.families.registry import DrawRejected, register_family
from scenegen.scene import Obstacle


@dataclass(frozen=True)
class ClutterConfig(FamilyConfig):
    """Attributes (besides FamilyConfig's):
    density: Target share of the area inside the walls covered by obstacles, in [0, 0.3]; a density the gap
        does not leave room for (about 0.12 at min_gap 0.5 m, 0.14 at 0.4 m) rejects the draw, and after
        ``max_tries`` draws raises SceneGenerationError.
    box_size: (min, max) box side length, m.
    cylinder_radius: (min, max) cylinder radius, m.
    cylinder_share: Probability that an obstacle is a cylinder rather than a box.
    rotated_share: Probability that a box is rotated by a random yaw (else axis-aligned).
    min_gap: Minimum distance between obstacles and to the walls, m (>= robot diameter + 0.1 m).
    """

    density: float = bounded(0.1, 0.0, 0.3)
    box_size: tuple[float, float] = bounded((0.3, 1.0), 0.05, 3.0, interval=True)
    cylinder_radius: tuple[float, float] = bounded((0.15, 0.4), 0.02, 1.5, interval=True)
    cylinder_share: float = bounded(0.4, 0.0, 1.0)
    rotated_share: float = bounded(0.3, 0.0, 1.0)
    min_gap: float = 0.5

    def validate(self) -> None:
        check_range(self, "min_gap", low=self.min_passage)


def random_obstacle(cfg: ClutterConfig, layout: Layout, rng: np.random.Generator) -> Obstacle:
    """One box or cylinder at a uniform position (shared with ``mixed-v0``)."""
    center = layout.random_point(rng)
    if rng.random() < cfg.cylinder_share:
        return Obstacle.cylinder(center, float(rng.uniform(*cfg.cylinder_radius)), cfg.height)
    yaw = float(rng.uniform(0, math.pi)) if rng.random() < cfg.rotated_share else 0.0
    return Obstacle.box(center, tuple(rng.uniform(*cfg.box_size, size=2)), yaw, cfg.height)


@register_family("clutter-v0", ClutterConfig, "boxes and cylinders scattered to a target density")
def build_clutter(cfg: ClutterConfig, rng: np.random.Generator) -> list[Obstacle]:
    layout = Layout(cfg)
    xmin, ymin, xmax, ymax = cfg.inner
    target = cfg.density * (xmax - xmin) * (ymax - ymin)
    covered, misses = 0.0, 0
    # Past ~400 misses in a row the free space is saturated at this gap; stop rather than spin.
    while covered < target and misses < 400:
        obstacle = random_obstacle(cfg, layout, rng)
        if layout.try_add(obstacle, cfg.min_gap):
            covered, misses = covered + obstacle.geometry.area, 0
        else:
            misses += 1
    if covered < 0.9 * target:
        raise DrawRejected(
            f"density {cfg.density} was not reached with min_gap {cfg.min_gap} m (random placement saturated at"
            f" {covered / (target / cfg.density):.3f}); lower density or min_gap (>= robot diameter + 0.1 m)"
        )
    return layout.obstacles
