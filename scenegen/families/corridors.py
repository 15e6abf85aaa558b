"""``corridors-v0``: a grid of blocks separated by narrow passages (the paper's scene e).

The passage width goes down to the robot's diameter plus a 0.1 m margin, the narrowest gap that stays open on
the robot-inflated grid.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from metrics.frozen_config import bounded
from scenegen.errors import ConfigError
from scenegen.families.base import FamilyConfig, Layout, check_range
from scenegen.families.registry import register_family
from scenegen.scene import Obstacle


@dataclass(frozen=True)
class CorridorsConfig(FamilyConfig):
    """Attributes (besides FamilyConfig's):
    width: Nominal passage width, m (>= 2 * robot_radius + 0.1).
    width_jitter: Each passage is widened by a uniform draw in [0, width_jitter], m.
    blocks_x: Blocks along x.
    blocks_y: Blocks along y.
    drop_share: Probability that a block is left out, opening a larger space.
    """

    width: float = 0.6
    width_jitter: float = bounded(0.2, 0.0, 2.0)
    blocks_x: int = bounded(3, 1, 8)
    blocks_y: int = bounded(3, 1, 8)
    drop_share: float = bounded(0.1, 0.0, 0.9)

    def validate(self) -> None:
        check_range(self, "width", low=self.min_passage, high=3.0)
        xmin, ymin, xmax, ymax = self.inner
        for n, span, name in ((self.blocks_x, xmax - xmin, "blocks_x"), (self.blocks_y, ymax - ymin, "blocks_y")):
            if span - (n + 1) * (self.width + self.width_jitter) < 0.3 * n:
                raise ConfigError(
                    f"CorridorsConfig {name}={n} with width={self.width} m leaves no room for blocks; use fewer blocks"
                )


def _spans(lo: float, hi: float, n: int, cfg: CorridorsConfig, rng: np.random.Generator) -> list[tuple[float, float]]:
    """Extents (start, end) of n blocks along one axis with passages of width + jitter between them and the walls."""
    gaps = cfg.width + rng.uniform(0.0, cfg.width_jitter, size=n + 1)
    sizes = (hi - lo - gaps.sum()) * rng.dirichlet(np.full(n, 4.0))
    spans, pos = [], lo
    for gap, size in zip(gaps[:-1], sizes, strict=True):
        spans.append((pos + float(gap), pos + float(gap + size)))
        pos += float(gap + size)
    return spans


@register_family("corridors-v0", CorridorsConfig, "blocks separated by narrow passages")
def build_corridors(cfg: CorridorsConfig, rng: np.random.Generator) -> list[Obstacle]:
    layout = Layout(cfg)
    xmin, ymin, xmax, ymax = cfg.inner
    for x0, x1 in _spans(xmin, xmax, cfg.blocks_x, cfg, rng):
        for y0, y1 in _spans(ymin, ymax, cfg.blocks_y, cfg, rng):
            if rng.random() < cfg.drop_share:
                continue
            layout.add(Obstacle.box(((x0 + x1) / 2, (y0 + y1) / 2), (x1 - x0, y1 - y0), 0.0, cfg.height))
    return layout.obstacles
