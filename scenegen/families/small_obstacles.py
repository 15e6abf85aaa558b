"""``small-obstacles-v0``: many thin posts (0.05-0.15 m wide) among a few boxes (the paper's scenes h, k, l).

Thin posts are what a 1-degree LiDAR barely resolves and a local map dilates into visible blobs.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from metrics.frozen_config import bounded
from scenegen.families.base import FamilyConfig, Layout, check_range
from scenegen.families.registry import register_family
from scenegen.scene import Obstacle


@dataclass(frozen=True)
class SmallObstaclesConfig(FamilyConfig):
    """Attributes (besides FamilyConfig's):
    n_posts: Number of posts.
    post_width: (min, max) post diameter, m.
    n_boxes: Number of larger boxes placed first.
    box_size: (min, max) box side length, m.
    min_gap: Minimum distance between obstacles and to the walls, m.
    """

    n_posts: int = bounded(40, 0, 300)
    post_width: tuple[float, float] = bounded((0.05, 0.15), 0.02, 0.3, interval=True)
    n_boxes: int = bounded(2, 0, 30)
    box_size: tuple[float, float] = bounded((0.4, 1.0), 0.05, 3.0, interval=True)
    min_gap: float = 0.45

    def validate(self) -> None:
        check_range(self, "min_gap", low=self.min_passage)


@register_family("small-obstacles-v0", SmallObstaclesConfig, "many thin posts among a few boxes")
def build_small_obstacles(cfg: SmallObstaclesConfig, rng: np.random.Generator) -> list[Obstacle]:
    layout = Layout(cfg)
    placed = 0
    for _ in range(cfg.n_boxes * 50):
        if placed >= cfg.n_boxes:
            break
        box = Obstacle.box(
            layout.random_point(rng),
            tuple(rng.uniform(*cfg.box_size, size=2)),
            float(rng.uniform(0, math.pi)),
            cfg.height,
        )
        placed += layout.try_add(box, cfg.min_gap)
    placed = 0
    for _ in range(cfg.n_posts * 50):
        if placed >= cfg.n_posts:
            break
        post = Obstacle.cylinder(layout.random_point(rng), float(rng.uniform(*cfg.post_width)) / 2, cfg.height, "post")
        placed += layout.try_add(post, cfg.min_gap)
    return layout.obstacles
