"""Dynamic window approach (Fox, Burgard and Thrun 1997) on the LiDAR scan: the ``dwa`` baseline.

Each call:

1. Dynamic window: the (v, w) reachable within one control period ``dt`` from the current velocity (the
   observation's ``velocity``) under the acceleration limits, intersected with [0, v_max] x [-w_max, w_max].
2. A ``v_samples x w_samples`` grid over the window; each (v, w) is a circular arc held for ``horizon`` s.
3. Against every LiDAR endpoint (a point in the robot frame; max-range beams carry none), in closed form and
   vectorised over arcs x points: ``dist``, the distance travelled along the arc until the disc of radius
   ``r + margin`` first touches a point (Fox et al.'s "distance to the closest obstacle on the curvature").
4. Arcs that touch a point within the horizon, or cannot stop before it (``dist < v dt + v^2 / (2 accel_v)``,
   Fox et al.'s admissible velocities), are discarded.
5. Score = ``heading_weight * (1 - |goal bearing at the arc's end| / pi)``
   ``+ clearance_weight * min(dist, clearance_cap) / clearance_cap + speed_weight * v / v_max``;
   the best arc's (v, w) is the command. When no arc is admissible it brakes as hard as the window allows,
   turning with the w of the longest free arc.

Turning in place moves nothing, so its ``dist`` is that of the straight line in the heading it reaches after
the horizon: standing still in front of an obstacle then scores low, turning towards free space high.

DWA is a local method: it commits to the best arc of the next ``horizon`` seconds and can be trapped where all
arcs towards the goal are blocked (a dead end, a U-shaped obstacle), as the paper's comparison shows.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, ClassVar

import numpy as np

from benchmark.policies.base import EpisodeInfo
from benchmark.policies.errors import PolicyError, config_from_params
from benchmark.policies.scan_policy import ScanPolicy, ScanPolicyConfig, check_positive

__all__ = ["DWA", "DWAConfig", "Window", "make_dwa"]

TWO_PI = 2 * math.pi


@dataclass(frozen=True)
class DWAConfig(ScanPolicyConfig):
    """Parameters of the dynamic window.

    The paper's robot tracks commands instantly (no acceleration limits); ``accel_v`` and ``accel_w`` are then
    the planner's own limits, which keep its commands smooth and make the window (and its cost) small.

    Attributes:
        accel_v: Linear acceleration (and braking) limit, m/s^2; the window spans +-accel_v * dt around v.
        accel_w: Angular acceleration limit, rad/s^2; the window spans +-accel_w * dt around w.
        v_samples: Samples of v in the window.
        w_samples: Samples of w in the window.
        horizon: s; each arc is simulated this long.
        heading_weight: Weight of the goal-bearing term.
        clearance_weight: Weight of the clearance term (free distance along the arc).
        speed_weight: Weight of the forward-speed term.
        clearance_cap: m; free distances above this score as this (the term saturates); at least
            v_max * horizon in effect, so that every arc of the horizon is checked.
        margin: m added to the robot radius in the collision check.

    With the caps ``v_max``, ``w_max`` and the LiDAR ``beams``, ``range_max`` of :class:`ScanPolicyConfig`.
    """

    policy: ClassVar[str] = "dwa"

    accel_v: float = 1.0
    accel_w: float = 5.0
    v_samples: int = 11
    w_samples: int = 21
    horizon: float = 1.5
    heading_weight: float = 1.0
    clearance_weight: float = 0.4
    speed_weight: float = 0.3
    clearance_cap: float = 2.0
    margin: float = 0.03

    def __post_init__(self) -> None:
        super().__post_init__()
        check_positive(
            "dwa",
            accel_v=self.accel_v,
            accel_w=self.accel_w,
            horizon=self.horizon,
            clearance_cap=self.clearance_cap,
        )
        for name in ("v_samples", "w_samples"):
            value = getattr(self, name)
            if isinstance(value, bool) or not isinstance(value, int) or value < 1:
                raise PolicyError(f"dwa: parameter {name}={value!r} must be an integer >= 1")
        weights = (self.heading_weight, self.clearance_weight, self.speed_weight)
        if not all(math.isfinite(x) and x >= 0 for x in weights) or self.margin < 0:
            raise PolicyError(f"dwa: weights {weights} and margin {self.margin} must be finite and >= 0")


@dataclass(frozen=True)
class Window:
    """The dynamic window: velocities reachable within one control period.

    Attributes:
        v_lo: m/s.
        v_hi: m/s.
        w_lo: rad/s.
        w_hi: rad/s.
    """

    v_lo: float
    v_hi: float
    w_lo: float
    w_hi: float


class DWA(ScanPolicy):
    """Dynamic-window policy on the ``scan`` observation; see the module docstring for the algorithm."""

    config: DWAConfig

    def __init__(self, config: DWAConfig | None = None) -> None:
        super().__init__(config or DWAConfig())

    def reset(self, episode: EpisodeInfo) -> None:
        """Starts an episode: reads the robot's limits, radius and control period."""
        super().reset(episode)
        self._radius = float(episode.robot_radius)
        self._dt = float(episode.control_period)

    def window(self, velocity: tuple[float, float]) -> Window:
        """The dynamic window around the current (v m/s, w rad/s)."""
        cfg = self.config
        v0, w0 = (float(x) for x in velocity)
        v_hi = min(self._v_max, v0 + cfg.accel_v * self._dt)
        w_hi = min(self._w_max, w0 + cfg.accel_w * self._dt)
        w_lo = max(-self._w_max, w0 - cfg.accel_w * self._dt)
        # A current velocity outside the limits (limits changed) collapses the window onto the nearest limit.
        v_lo = min(max(0.0, v0 - cfg.accel_v * self._dt), max(v_hi, 0.0))
        return Window(v_lo, max(v_hi, 0.0), min(w_lo, w_hi), max(w_lo, w_hi))

    def evaluate(self, observation: dict[str, Any]) -> dict[str, np.ndarray]:
        """Every sampled arc and its terms, for inspection and plots.

        Returns:
            Arrays of shape (A,) for A = v_samples * w_samples arcs: ``v`` m/s, ``w`` rad/s, ``distance`` m
            travelled before first contact (inf: none within ``clearance_cap``), ``admissible`` bool,
            ``heading``, ``clear``, ``speed`` (terms in [0, 1]) and ``score``.
        """
        cfg = self.config
        win = self.window(observation["velocity"])
        v, w = (
            g.ravel()
            for g in np.meshgrid(
                np.linspace(win.v_lo, win.v_hi, cfg.v_samples),
                np.linspace(win.w_lo, win.w_hi, cfg.w_samples),
                indexing="ij",
            )
        )
        ranges = np.asarray(observation["ranges"], dtype=np.float64)
        angles = np.asarray(observation["angles"], dtype=np.float64)
        contact = self._radius + cfg.margin
        # A point farther than this cannot shorten a capped distance or make an arc of the horizon collide.
        reach = max(cfg.clearance_cap, win.v_hi * cfg.horizon) + contact
        keep = (ranges < cfg.range_max - 1e-3) & (ranges < reach)
        px, py = ranges[keep] * np.cos(angles[keep]), ranges[keep] * np.sin(angles[keep])
        distance = arc_distances(v, w, px, py, contact, cfg.horizon)
        stopping = v * self._dt + v**2 / (2 * cfg.accel_v)
        admissible = (distance >= v * cfg.horizon) & (distance >= stopping)
        d, alpha = (float(x) for x in observation["goal"])
        heading = 1.0 - np.abs(goal_bearing_after(v, w, cfg.horizon, d, alpha)) / math.pi
        clear = np.minimum(distance, cfg.clearance_cap) / cfg.clearance_cap
        speed = v / self._v_max if self._v_max > 0 else np.zeros_like(v)
        score = cfg.heading_weight * heading + cfg.clearance_weight * clear + cfg.speed_weight * speed
        return {
            "v": v,
            "w": w,
            "distance": distance,
            "admissible": admissible,
            "heading": heading,
            "clear": clear,
            "speed": speed,
            "score": score,
        }

    def act(self, observation: dict[str, Any]) -> tuple[float, float]:
        """(v m/s, w rad/s): the best admissible arc of the dynamic window."""
        arcs = self.evaluate(observation)
        if arcs["admissible"].any():
            best = int(np.argmax(np.where(arcs["admissible"], arcs["score"], -np.inf)))
            return float(arcs["v"][best]), float(arcs["w"][best])
        slowest = arcs["v"] == arcs["v"].min()
        best = int(np.argmax(np.where(slowest, arcs["distance"], -np.inf)))
        return float(arcs["v"][best]), float(arcs["w"][best])


def arc_distances(
    v: np.ndarray,
    w: np.ndarray,
    px: np.ndarray,
    py: np.ndarray,
    radius: float,
    horizon: float,
) -> np.ndarray:
    """Closed-form free distance of circular arcs against points, vectorised over A arcs x M points.

    The robot (a disc of ``radius``) starts at the origin facing +x and drives (v, w). Arcs with w < 0 are
    mirrored (y -> -y) onto w > 0, whose centre is (0, R), R = v / |w|; a point at distance rho from the centre
    and at angle phi around it (from the start, in the direction of motion) is touched on the arc angles
    phi +- half, with 1 - cos(half) = (radius^2 - (rho - R)^2) / (2 R rho) (law of cosines, written without the
    cancellation of R^2 + rho^2 at large R). A point already inside the disc blocks only arcs that move towards
    it (it lies ahead, x > 0). Turning in place (v = 0) moves nothing, so its free distance is that of the
    straight line in the heading reached after ``horizon`` s.

    Args:
        v: (A,) m/s, >= 0.
        w: (A,) rad/s.
        px: (M,) m, points ahead (+x) in the robot frame.
        py: (M,) m, points to the left (+y).
        radius: Disc radius for contact (robot radius plus any margin), m.
        horizon: s; only used for turning in place.

    Returns:
        (A,) m travelled along each arc (around its full circle) before first contact; inf when there is none.
    """
    distance = np.full(len(v), np.inf)
    if len(px) == 0:
        return distance
    # float32, masked trigonometry and no np.mod / np.hypot (several times slower) keep 231 arcs x 360 points
    # near a millisecond; float32 errors (~1e-5 m at R = 250 m) are far below the scan's resolution.
    f32 = np.float32
    re = f32(radius)
    x0, y0 = px.astype(f32), py.astype(f32)
    moving = v > 1e-9
    if (~moving).any():
        theta = (w[~moving] * horizon).astype(f32)[:, None]
        c, s = np.cos(theta), np.sin(theta)
        xr, yr = c * x0 + s * y0, c * y0 - s * x0
        ahead = (np.abs(yr) < re) & (xr > 0)
        reach = np.where(ahead, xr - np.sqrt(np.maximum(re * re - yr * yr, 0)), f32(np.inf))
        distance[~moving] = np.maximum(reach.min(axis=1), 0)
    if not moving.any():
        return distance
    sign = np.where(w[moving] < 0, f32(-1), f32(1))[:, None]
    wa = np.maximum(np.abs(w[moving]), 1e-3).astype(f32)  # R <= 250 m: within 0.5 mm of a line over 0.5 m
    big_r = (v[moving].astype(f32) / wa)[:, None]
    x = x0[None, :]
    dy = sign * y0[None, :] - big_r
    rho = np.sqrt(x * x + dy * dy)
    gap = rho - big_r
    rows, cols = np.nonzero(np.abs(gap) < re)
    if len(rows):
        g, rr = gap[rows, cols], big_r[rows, 0]
        # Angle around the centre from the start, in (0, 2 pi].
        ph = f32(math.pi) + np.arctan2(-x[0, cols], dy[rows, cols])
        half = f32(2) * np.arcsin(np.sqrt(np.clip((re * re - g * g) / (f32(4) * rr * rho[rows, cols]), 0, 1)))
        start = ph - half
        inside = (start <= 0) | (ph + half >= f32(TWO_PI))
        start = np.where(inside, np.where(x[0, cols] > 0, f32(0), f32(np.inf)), start)
        first = np.full(gap.shape, np.inf, f32)
        first[rows, cols] = start
        distance[moving] = big_r[:, 0] * first.min(axis=1)
    return distance


def goal_bearing_after(v: np.ndarray, w: np.ndarray, horizon: float, d: float, alpha: float) -> np.ndarray:
    """(A,) rad: bearing of the goal (d m, alpha rad in the robot frame) from the pose after each arc, in [-pi, pi]."""
    theta = w * horizon
    wa = np.where(np.abs(w) < 1e-6, 1e-6, w)
    ex = np.where(np.abs(w) < 1e-6, v * horizon, v / wa * np.sin(theta))
    ey = np.where(np.abs(w) < 1e-6, 0.0, v / wa * (1.0 - np.cos(theta)))
    bearing = np.arctan2(d * math.sin(alpha) - ey, d * math.cos(alpha) - ex) - theta
    return np.mod(bearing + math.pi, TWO_PI) - math.pi


def make_dwa(**params: Any) -> DWA:
    """A ``dwa`` policy; ``params`` are :class:`DWAConfig` fields.

    Raises:
        PolicyError: an unknown parameter or an invalid value.
    """
    return DWA(config_from_params("dwa", DWAConfig, params))
