"""``open-v0``: mostly open space with a few scattered boxes (the paper's scene j)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from metrics.frozen_config import bounded
from scenegen.families.base import FamilyConfig, Layout, check_range
from scenegen.families.registry import register_family
from scenegen.scene import Obstacle


@dataclass(frozen=True)
class OpenConfig(FamilyConfig):
    """Attributes (besides FamilyConfig's):
    n_obstacles: Number of boxes.
    box_size: (min, max) box side length, m.
    min_gap: Minimum distance between obstacles and to the walls, m.
    """

    n_obstacles: int = bounded(3, 0, 50)
    box_size: tuple[float, float] = bounded((0.3, 1.0), 0.05, 3.0, interval=True)
    min_gap: float = 1.0

    def validate(self) -> None:
        check_range(self, "min_gap", low=self.min_passage)


@register_family("open-v0", OpenConfig, "mostly open space with a few scattered boxes")
def build_open(cfg: OpenConfig, rng: np.random.Generator) -> list[Obstacle]:
    layout = Layout(cfg)
    for _ in range(cfg.n_obstacles * 50):
        if len(layout.obstacles) - (4 if cfg.walls else 0) >= cfg.n_obstacles:
            break
        size = tuple(rng.uniform(*cfg.box_size, size=2))
        yaw = float(rng.uniform(0, math.pi))
        layout.try_add(Obstacle.box(layout.random_point(rng), size, yaw, cfg.height), cfg.min_gap)
    return layout.obstacles
