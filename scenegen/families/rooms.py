"""``rooms-v0``: a grid of rooms separated by walls, one doorway per wall segment, furniture boxes inside."""

from __future__ import annotations

import itertools
from dataclasses import dataclass

import numpy as np

from metrics.frozen_config import bounded
from scenegen.errors import ConfigError
from scenegen.families.base import FamilyConfig, Layout, check_range
from scenegen.families.registry import register_family
from scenegen.scene import Obstacle


@dataclass(frozen=True)
class RoomsConfig(FamilyConfig):
    """Attributes (besides FamilyConfig's):
    rows: Rooms along y.
    cols: Rooms along x.
    door_width: Width of each doorway, m (>= robot diameter + 0.1 m).
    jitter: Random shift of each partition line, as a share of a room's width.
    n_furniture: Boxes placed inside the rooms.
    furniture_size: (min, max) furniture side length, m.
    min_gap: Distance of furniture to walls and other furniture, m.
    """

    rows: int = bounded(2, 1, 6)
    cols: int = bounded(2, 1, 6)
    door_width: float = 0.9
    jitter: float = bounded(0.15, 0.0, 0.3)
    n_furniture: int = bounded(4, 0, 40)
    furniture_size: tuple[float, float] = bounded((0.3, 0.9), 0.05, 3.0, interval=True)
    min_gap: float = 0.5

    def validate(self) -> None:
        check_range(self, "door_width", low=self.min_passage, high=3.0)
        check_range(self, "min_gap", low=self.min_passage)
        xmin, _, xmax, _ = self.inner
        if (xmax - xmin) / max(self.rows, self.cols) < self.door_width + 2 * self.wall_thickness + 0.4:
            raise ConfigError(
                f"RoomsConfig rows={self.rows}, cols={self.cols}: rooms are too small for door_width="
                f"{self.door_width} m; use fewer rooms or a narrower door"
            )


def _cuts(lo: float, hi: float, n: int, jitter: float, rng: np.random.Generator) -> list[float]:
    """Positions of the n - 1 partition lines between lo and hi, each shifted by up to ``jitter`` of a room."""
    step = (hi - lo) / n
    return [lo + k * step + float(rng.uniform(-jitter, jitter)) * step for k in range(1, n)]


def _wall_with_door(
    fixed: float, lo: float, hi: float, vertical: bool, cfg: RoomsConfig, rng: np.random.Generator
) -> list[Obstacle]:
    """Wall along one partition line from ``lo`` to ``hi`` (m) with one doorway at a random position."""
    t = cfg.wall_thickness
    margin = t + 0.1
    door = float(rng.uniform(lo + margin + cfg.door_width / 2, hi - margin - cfg.door_width / 2))
    pieces = [(lo, door - cfg.door_width / 2), (door + cfg.door_width / 2, hi)]
    walls = []
    for a, b in pieces:
        if b - a <= 1e-6:
            continue
        mid, length = (a + b) / 2, b - a
        center, size = ((fixed, mid), (t, length)) if vertical else ((mid, fixed), (length, t))
        walls.append(Obstacle.box(center, size, height=cfg.height, kind="wall"))
    return walls


@register_family("rooms-v0", RoomsConfig, "a grid of rooms with one doorway per wall, furniture inside")
def build_rooms(cfg: RoomsConfig, rng: np.random.Generator) -> list[Obstacle]:
    layout = Layout(cfg)
    xmin, ymin, xmax, ymax = cfg.inner
    xs = [xmin, *_cuts(xmin, xmax, cfg.cols, cfg.jitter, rng), xmax]
    ys = [ymin, *_cuts(ymin, ymax, cfg.rows, cfg.jitter, rng), ymax]
    for x in xs[1:-1]:
        for y0, y1 in itertools.pairwise(ys):
            for wall in _wall_with_door(x, y0, y1, True, cfg, rng):
                layout.add(wall)
    for y in ys[1:-1]:
        for x0, x1 in itertools.pairwise(xs):
            for wall in _wall_with_door(y, x0, x1, False, cfg, rng):
                layout.add(wall)
    placed = 0
    for _ in range(cfg.n_furniture * 50):
        if placed >= cfg.n_furniture:
            break
        size = tuple(rng.uniform(*cfg.furniture_size, size=2))
        placed += layout.try_add(Obstacle.box(layout.random_point(rng), size, 0.0, cfg.height), cfg.min_gap)
    return layout.obstacles
