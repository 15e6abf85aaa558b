"""Exact 2D ray casting against a scene's obstacles: the LiDAR's default backend.

Every obstacle of a :class:`~scenegen.scene.Scene` is a vertical prism standing on the floor, so a horizontal ray at
height ``z`` meets exactly the obstacles taller than ``z``, and only their side walls: in the plane it is a 2D ray
against line segments (the edges of rectangles and polygon rings) and circles (cylinders and posts). PyBullet's
``rayTestBatch`` (:mod:`benchmark.lidar`, backend ``"pybullet"``) stays the independent reference; what follows is
what it was checked against (``tests/benchmark/test_raycast.py``).

* The scene is its obstacles and nothing else: boundary walls are ordinary ``wall`` obstacles of the scene, and the
  world keeps the ground plane and the robot out of every ray's collision mask.
* Height: an obstacle is seen iff ``height > z``. A ray exactly at the top of a box or implicit cylinder misses it
  in PyBullet, as here; just below the top it hits.
* Rays start at the scan centre, and a surface is seen only where a ray *enters* an obstacle. An origin inside an
  obstacle (the robot never starts in one; at a collision its centre is still a radius away from the surface)
  therefore does not see that obstacle's walls from inside, and sees what lies beyond. That is what PyBullet does
  for boxes, cylinders and convex meshes: rays from inside pass through (for boxes at a few points deep inside some
  beams also report 0). An origin exactly on an edge counts as inside.
* Ranges are exact (float64 closed forms). PyBullet computes in double precision too, but its ray test against
  convex shapes (btSubsimplexConvexCast, with the 1 mm collision margin its URDF importer gives every shape) may
  stop up to that margin in front of a box or cylinder (range error up to 1 mm / cos(incidence)) and rounds box
  corners by up to 0.3 mm; on most beams the two backends agree to ~1e-6 m.
* Polygons are exact here (every edge of every ring, interior rings too). PyBullet keeps a polygon's mesh as a
  triangle mesh (exact up to its float32 STL vertices) only when the ``<collision>`` element carries
  ``concave="yes"``; scenegen's URDF puts the attribute on the ``<link>``, where PyBullet ignores it, so there each
  polygon is its convex hull grown by the 1 mm margin: up to 2 mm closer along the normal, and concave notches
  filled.

A cast costs O(S + C) to cull the segments and circles that cannot be hit (too far for ``r_max``, or facing away
from the origin) and then O(R x (S' + C')) for the R rays against the S' segments and C' circles left, in a few
whole-array numpy operations and no per-beam Python loop.
"""

from __future__ import annotations

import math
from collections.abc import Iterable

import numpy as np
import shapely
from shapely.geometry import Polygon

from scenegen.scene import CIRCLE_KINDS, Obstacle, Scene

__all__ = ["SceneRaycaster"]


class SceneRaycaster:
    """The obstacles of a scene that a horizontal ray at height ``z`` can meet, and rays against them.

    Args:
        scene: The scene (or just its obstacles).
        z: Height of the rays above the floor, m; obstacles with ``height <= z`` are left out.

    Attributes:
        z: The ray height, m.
        segments: (S, 4) float64 edges (ax, ay, bx, by), m, each with the obstacle's interior on its left, so the
            outward normal of edge a -> b is (by - ay, -(bx - ax)).
        circles: (C, 3) float64 circles (cx, cy, r), m.
    """

    def __init__(self, scene: Scene | Iterable[Obstacle], z: float) -> None:
        self.z = float(z)
        obstacles = scene.obstacles if isinstance(scene, Scene) else tuple(scene)
        edges: list[np.ndarray] = []
        circles: list[tuple[float, float, float]] = []
        for obstacle in obstacles:
            if not obstacle.height > self.z:
                continue
            if obstacle.kind in CIRCLE_KINDS:
                circles.append((*obstacle.center, obstacle.radius))
                continue
            # Boxes and walls are the polygon of their corners; polygons may be concave and (in general) have holes.
            # orient(sign=1) makes exteriors counter-clockwise and interiors clockwise: the solid on every edge's left.
            geometry = obstacle.geometry
            parts = geometry.geoms if hasattr(geometry, "geoms") else (geometry,)
            for part in parts:
                if not isinstance(part, Polygon) or part.is_empty:
                    continue
                part = shapely.geometry.polygon.orient(part, sign=1.0)
                for ring in (part.exterior, *part.interiors):
                    xy = np.asarray(ring.coords, dtype=np.float64)  # closed: last point repeats the first
                    keep = np.any(xy[1:] != xy[:-1], axis=1)  # drop zero-length edges
                    edges.append(np.concatenate([xy[:-1], xy[1:]], axis=1)[keep])
        self.segments = np.concatenate(edges) if edges else np.zeros((0, 4))
        self.circles = np.array(circles, dtype=np.float64).reshape(-1, 3)
        a, b = self.segments[:, :2], self.segments[:, 2:]
        e = b - a
        n = len(self.segments)
        mid = (a + b) / 2
        # One matvec with (x, y, 1) gives every edge's side of the origin, n . (o - a) with n = (ey, -ex) the outward
        # normal (> 0: the origin is outside its line), and mid . o, which culls the edges out of reach.
        self._lin = np.zeros((2 * n, 3))
        self._lin[:n, 0], self._lin[:n, 1] = e[:, 1], -e[:, 0]
        self._lin[:n, 2] = -(a[:, 0] * e[:, 1] - a[:, 1] * e[:, 0])
        self._lin[n:, :2] = mid
        self._mid2 = np.sum(mid * mid, axis=1)
        self._half = np.hypot(e[:, 0], e[:, 1]) / 2
        # Per edge (one column each), the vectors (ay, -ax) and (-by, bx) of the ray test in cast().
        self._ends = np.stack([a[:, 1], -a[:, 0], -b[:, 1], b[:, 0]])
        self._reach: tuple[float, np.ndarray] = (math.nan, np.zeros(0))
        self._circ = self.circles.copy()

    def cast(
        self,
        x: float,
        y: float,
        cos: np.ndarray,
        sin: np.ndarray,
        r_max: float,
        yaw: float = 0.0,
        t_min: float = 0.0,
    ) -> np.ndarray:
        """Ranges of R rays from (x, y) m to the first obstacle surface they enter.

        Args:
            x, y: Origin of every ray, m.
            cos, sin: (R,) unit directions, in a frame rotated by ``yaw`` from the world frame (so the beam
                angles of a LiDAR can be passed once and its heading as ``yaw``).
            r_max: Maximum range, m.
            yaw: Rotation of the directions, rad, counter-clockwise.
            t_min: Surfaces entered closer than this, m, are ignored (rays that start ``t_min`` from the origin).

        Returns:
            (R,) float64 ranges, m: the distance to the first surface entered at ``t_min <= t < r_max``, else
            ``r_max``.
        """
        x, y, r_max = float(x), float(y), float(r_max)
        n_rays = len(cos)
        dirs = np.empty((2, n_rays))
        dirs[0], dirs[1] = cos, sin
        c, s = math.cos(yaw), math.sin(yaw)
        rot_dirs = np.array([[c, -s], [s, c]]) @ dirs  # rot_dirs[:, i] = direction i in the world frame
        inv = np.zeros(n_rays)  # inverse ranges; 0 = no hit

        n = len(self._half)
        if n:
            # For an edge a -> b whose outer side holds the origin o, with k = 1 / side > 0, a ray o + t d enters
            # it iff A = k cross(d, a - o) >= 0 and B = k cross(b - o, d) >= 0, and then 1 / t = A + B. Both are
            # dot products of d with per-edge vectors: one matmul gives them for every ray and edge.
            lin = self._lin @ np.array([x, y, 1.0])
            side = lin[:n]
            keep = np.flatnonzero((side > 0) & (lin[n:] >= self._cull_threshold(r_max) + (x * x + y * y) / 2))
            if len(keep):
                w = self._ends[:, keep]
                w -= np.array([[y], [-x], [-y], [x]])
                w *= 1.0 / side[keep]
                a_part, b_part = w[:2].T @ rot_dirs, w[2:].T @ rot_dirs  # (S', R) each
                total = a_part + b_part
                # Multiplying by a boolean mask beats a masked assignment here.
                total *= np.minimum(a_part, b_part) >= 0.0
                if t_min > 0:
                    total *= total <= 1.0 / t_min
                np.max(total, axis=0, out=inv)

        if len(self._circ):
            # A circle adds beta = d . (c - o) / sqrt(cc), cc = |o - c|^2 - r^2 > 0 (the origin outside): the ray
            # enters iff beta >= 1, at 1 / t = (beta + sqrt(beta^2 - 1)) / sqrt(cc) (the stable root).
            cir = self._circ
            fx, fy = cir[:, 0] - x, cir[:, 1] - y
            dist = np.hypot(fx, fy)
            near = np.flatnonzero((dist > cir[:, 2]) & (dist - cir[:, 2] < r_max))
            if len(near):
                dist, r = dist[near], cir[near, 2]
                root = np.sqrt((dist - r) * (dist + r))
                beta = (np.stack([fx[near], fy[near]], 1) / root[:, None]) @ rot_dirs
                # A circle covers few beams: finish only the (circle, ray) pairs that hit.
                which, ray = np.nonzero(beta >= 1.0)
                if len(ray):
                    bh = beta[which, ray]
                    circ = (bh + np.sqrt(np.maximum(bh * bh - 1.0, 0.0))) / root[which]
                    if t_min > 0:
                        circ *= circ <= 1.0 / t_min
                    np.maximum.at(inv, ray, circ)
        # No hit (0, or -0 from a masked negative) reads r_max; 1 / (1 / r_max) may round above r_max.
        np.maximum(inv, 1.0 / r_max, out=inv)
        ranges = np.divide(1.0, inv, out=inv)
        np.minimum(ranges, r_max, out=ranges)
        return ranges

    def _cull_threshold(self, r_max: float) -> np.ndarray:
        """(|mid|^2 - (r_max + half)^2) / 2 per edge: edge i can be within r_max of o only if
        mid_i . o >= this + |o|^2 / 2 (its midpoint within r_max + half its length)."""
        if self._reach[0] != r_max:
            reach = r_max + self._half + 1e-9
            self._reach = (r_max, (self._mid2 - reach * reach) / 2)
        return self._reach[1]
