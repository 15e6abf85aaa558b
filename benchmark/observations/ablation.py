"""The paper's ablation inputs (Sec. VI-B): local-map channels with the goal and/or velocity as vectors.

Each is a gymnasium Dict ``{"map": Box (C, H, W) float32 in {0, 1}, "vector": Box (K,) float32}``:

* ``local_map_va`` (M, V_a): map = [M_o, M_p, M_g], vector = V_a = [v / v_max, w / w_max].
* ``local_map_op_vg_va`` (M_o,p, V_g, V_a): map = [M_o, M_p], vector = [d / goal_range, alpha / pi, v / v_max,
  w / w_max].
* ``local_map_o_vg`` (M_o, V_g): map = [M_o], vector = [d / goal_range, alpha / pi].

The channels are exactly those of :class:`benchmark.observations.local_map.LocalMap` with the same settings;
the vectors are those of :mod:`benchmark.observations.vectors`. The paper's proposed input (M, M_a) is the
``local_map`` observation plus :func:`benchmark.observations.local_map.local_map_action` in the critic.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass, field
from typing import ClassVar

import gymnasium
import numpy as np

from benchmark.observations.base import (
    DEFAULT_GOAL_RANGE,
    DEFAULT_V_MAX,
    DEFAULT_W_MAX,
    SensorFrame,
    check_positive,
    goal_part,
    velocity_part,
)
from benchmark.observations.local_map import LocalMap
from benchmark.observations.vectors import GOAL_HIGH, GOAL_LOW, VELOCITY_HIGH, VELOCITY_LOW

__all__ = ["LocalMapOVg", "LocalMapOpVgVa", "LocalMapVa"]

_CHANNEL = {"o": 0, "p": 1, "g": 2}


@dataclass(frozen=True)
class _MapAndVectors:
    """Local-map channels plus goal/velocity vectors; subclasses fix which (class variables, not settings).

    Attributes:
        resolution: R, m/px, as :class:`LocalMap`.
        width: W, px.
        height: H, px.
        kernel: M_o's dilation kernel, odd px.
        goal_range: m, goal distance that maps to 1 in V_g.
        v_max: m/s, linear velocity that maps to 1 in V_a.
        w_max: rad/s, angular velocity that maps to 1 in V_a.
    """

    channels: ClassVar[str] = "opg"
    vectors: ClassVar[tuple[str, ...]] = ()

    resolution: float = 0.05
    width: int = 60
    height: int = 60
    kernel: int = 5
    goal_range: float = DEFAULT_GOAL_RANGE
    v_max: float = DEFAULT_V_MAX
    w_max: float = DEFAULT_W_MAX
    name: str = field(default="", init=False)

    def __post_init__(self) -> None:
        self.local_map  # noqa: B018  (builds it, which validates the map settings)
        check_positive(self.name, goal_range=self.goal_range, v_max=self.v_max, w_max=self.w_max)

    @functools.cached_property
    def local_map(self) -> LocalMap:
        """The :class:`LocalMap` with the same map settings that draws the channels."""
        return LocalMap(resolution=self.resolution, width=self.width, height=self.height, kernel=self.kernel)

    def space(self) -> gymnasium.spaces.Dict:
        """Dict {"map": Box [0, 1]^(C, H, W), "vector": Box of the V_g / V_a bounds}, float32."""
        lows = [GOAL_LOW if part == "goal" else VELOCITY_LOW for part in self.vectors]
        highs = [GOAL_HIGH if part == "goal" else VELOCITY_HIGH for part in self.vectors]
        return gymnasium.spaces.Dict(
            {
                "map": gymnasium.spaces.Box(
                    0.0, 1.0, shape=(len(self.channels), self.height, self.width), dtype=np.float32
                ),
                "vector": gymnasium.spaces.Box(np.concatenate(lows), np.concatenate(highs), dtype=np.float32),
            }
        )

    def __call__(self, frame: SensorFrame) -> dict[str, np.ndarray]:
        """The observation of one frame: {"map": (C, H, W) float32, "vector": (K,) float32}."""
        full = self.local_map(frame)
        parts = [
            goal_part(frame, self.goal_range) if part == "goal" else velocity_part(frame, self.v_max, self.w_max)
            for part in self.vectors
        ]
        return {
            "map": full[[_CHANNEL[c] for c in self.channels]],
            "vector": np.concatenate(parts).astype(np.float32),
        }


@dataclass(frozen=True)
class LocalMapVa(_MapAndVectors):
    """(M, V_a): map [M_o, M_p, M_g] (3, H, W), vector [v / v_max, w / w_max] (2,)."""

    channels: ClassVar[str] = "opg"
    vectors: ClassVar[tuple[str, ...]] = ("velocity",)
    name: str = field(default="local_map_va", init=False)


@dataclass(frozen=True)
class LocalMapOpVgVa(_MapAndVectors):
    """(M_o,p, V_g, V_a): map [M_o, M_p] (2, H, W), vector [d / goal_range, alpha / pi, v / v_max, w / w_max] (4,)."""

    channels: ClassVar[str] = "op"
    vectors: ClassVar[tuple[str, ...]] = ("goal", "velocity")
    name: str = field(default="local_map_op_vg_va", init=False)


@dataclass(frozen=True)
class LocalMapOVg(_MapAndVectors):
    """(M_o, V_g): map [M_o] (1, H, W), vector [d / goal_range, alpha / pi] (2,)."""

    channels: ClassVar[str] = "o"
    vectors: ClassVar[tuple[str, ...]] = ("goal",)
    name: str = field(default="local_map_o_vg", init=False)
