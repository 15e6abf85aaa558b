"""The immutable scene model: a rectangle of floor with obstacles, and its lossless JSON form.

Frames and units follow DESIGN.md section 2: metres, world origin at the scene's lower-left corner, x right,
y up, yaw counter-clockwise from +x in radians.

Obstacles keep the parameters of their primitive (centre, size, yaw, radius or vertices) rather than only a
shapely geometry, because the URDF exporter needs primitives (a box stays a box in PyBullet) and the
rasteriser needs exact circles. The shapely geometry is derived from them and cached.
"""

from __future__ import annotations

import hashlib
import json
import math
import sys
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from functools import cached_property
from types import MappingProxyType
from typing import Any, Literal, get_args

import shapely
from shapely.geometry import Point, Polygon
from shapely.geometry.base import BaseGeometry

from scenegen.errors import SceneFormatError

__all__ = ["SCENE_FORMAT_VERSION", "Obstacle", "ObstacleKind", "Scene", "scene_from_json", "scene_to_json"]

SCENE_FORMAT_VERSION = 1
"""Version of the ``scene.json`` layout; bump when a field changes meaning."""

ObstacleKind = Literal["wall", "box", "cylinder", "polygon", "post"]
RECT_KINDS = frozenset({"wall", "box"})
CIRCLE_KINDS = frozenset({"cylinder", "post"})
_KINDS = frozenset(get_args(ObstacleKind))
# 64 segments per circle keeps the shapely area within 0.2 % of pi r^2; only geometric queries use it.
_CIRCLE_QUAD_SEGS = 16


@dataclass(frozen=True)
class Obstacle:
    """One static obstacle, extruded vertically from the floor.

    Attributes:
        kind: ``wall`` or ``box`` (rotated rectangle: ``center``, ``size``, ``yaw``), ``cylinder`` or ``post``
            (vertical cylinder: ``center``, ``radius``), ``polygon`` (simple polygon: ``vertices``).
        height: Height above the floor, m.
        center: (x, y) of the rectangle or circle centre, m.
        size: (length along ``yaw``, width across it) of a rectangle, m.
        yaw: Rotation of a rectangle, rad, counter-clockwise from +x.
        radius: Circle radius, m.
        vertices: Polygon vertices (x, y) in metres, counter-clockwise, not repeating the first.
    """

    kind: ObstacleKind
    height: float
    center: tuple[float, float] = (0.0, 0.0)
    size: tuple[float, float] = (0.0, 0.0)
    yaw: float = 0.0
    radius: float = 0.0
    vertices: tuple[tuple[float, float], ...] = ()

    def __post_init__(self) -> None:
        if self.kind not in _KINDS:
            raise SceneFormatError(f"obstacle kind {self.kind!r} is unknown; use one of {sorted(_KINDS)}")
        if not (math.isfinite(self.height) and self.height > 0):
            raise SceneFormatError(f"obstacle height {self.height!r} must be a positive number of metres")
        if self.kind in RECT_KINDS and not (self.size[0] > 0 and self.size[1] > 0):
            raise SceneFormatError(f"{self.kind} size {self.size!r} must be two positive lengths in metres")
        if self.kind in CIRCLE_KINDS and not self.radius > 0:
            raise SceneFormatError(f"{self.kind} radius {self.radius!r} must be a positive length in metres")
        if self.kind == "polygon":
            if len(self.vertices) < 3:
                raise SceneFormatError(f"polygon needs >= 3 vertices, got {len(self.vertices)}")
            if not self.geometry.is_valid or self.geometry.area <= 0:
                raise SceneFormatError(f"polygon vertices {self.vertices!r} do not form a simple polygon")

    @classmethod
    def box(
        cls,
        center: tuple[float, float],
        size: tuple[float, float],
        yaw: float = 0.0,
        height: float = 0.5,
        kind: Literal["box", "wall"] = "box",
    ) -> Obstacle:
        """A rotated rectangle (``box``, or ``wall`` for structural walls) of ``size`` m centred at ``center``."""
        return cls(kind=kind, height=float(height), center=_pair(center), size=_pair(size), yaw=float(yaw))

    @classmethod
    def cylinder(
        cls,
        center: tuple[float, float],
        radius: float,
        height: float = 0.5,
        kind: Literal["cylinder", "post"] = "cylinder",
    ) -> Obstacle:
        """A vertical cylinder (``post`` for the thin ones) of ``radius`` m centred at ``center``."""
        return cls(kind=kind, height=float(height), center=_pair(center), radius=float(radius))

    @classmethod
    def polygon(cls, vertices: Sequence[tuple[float, float]], height: float = 0.5) -> Obstacle:
        """A simple polygon; vertices are reordered counter-clockwise."""
        ring = Polygon(vertices)
        coords = list(shapely.geometry.polygon.orient(ring, sign=1.0).exterior.coords)[:-1]
        return cls(kind="polygon", height=float(height), vertices=tuple(_pair(p) for p in coords))

    @cached_property
    def geometry(self) -> BaseGeometry:
        """Footprint as a shapely Polygon, m (circles approximated by 64 segments)."""
        if self.kind in CIRCLE_KINDS:
            return Point(self.center).buffer(self.radius, quad_segs=_CIRCLE_QUAD_SEGS)
        if self.kind in RECT_KINDS:
            return Polygon(self.corners())
        return Polygon(self.vertices)

    @property
    def bounds(self) -> tuple[float, float, float, float]:
        """Exact (xmin, ymin, xmax, ymax) of the footprint, m (the analytic circle, not its 64-gon)."""
        if self.kind in CIRCLE_KINDS:
            (cx, cy), r = self.center, self.radius
            return (cx - r, cy - r, cx + r, cy + r)
        points = self.corners() if self.kind in RECT_KINDS else self.vertices
        xs, ys = [p[0] for p in points], [p[1] for p in points]
        return (min(xs), min(ys), max(xs), max(ys))

    def corners(self) -> tuple[tuple[float, float], ...]:
        """Four corners of a rectangle, counter-clockwise, m."""
        cx, cy = self.center
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        hx, hy = self.size[0] / 2, self.size[1] / 2
        return tuple(
            (cx + c * dx - s * dy, cy + s * dx + c * dy) for dx, dy in ((-hx, -hy), (hx, -hy), (hx, hy), (-hx, hy))
        )

    def to_dict(self) -> dict[str, Any]:
        """JSON form with only the fields this kind uses."""
        out: dict[str, Any] = {"kind": self.kind, "height": self.height}
        if self.kind in RECT_KINDS:
            out.update(center=list(self.center), size=list(self.size), yaw=self.yaw)
        elif self.kind in CIRCLE_KINDS:
            out.update(center=list(self.center), radius=self.radius)
        else:
            out["vertices"] = [list(v) for v in self.vertices]
        return out

    @classmethod
    def from_dict(cls, data: Mapping[str, Any], where: str = "obstacle") -> Obstacle:
        """Inverse of :meth:`to_dict`; ``where`` names the JSON location in error messages."""
        kind = _field(data, "kind", str, where)
        fields: dict[str, Any] = {"kind": kind, "height": _number(_field(data, "height", (int, float), where), where)}
        if kind in RECT_KINDS:
            fields["center"] = _point(_field(data, "center", list, where), f"{where}.center")
            fields["size"] = _point(_field(data, "size", list, where), f"{where}.size")
            fields["yaw"] = _number(_field(data, "yaw", (int, float), where), f"{where}.yaw")
            allowed = {"kind", "height", "center", "size", "yaw"}
        elif kind in CIRCLE_KINDS:
            fields["center"] = _point(_field(data, "center", list, where), f"{where}.center")
            fields["radius"] = _number(_field(data, "radius", (int, float), where), f"{where}.radius")
            allowed = {"kind", "height", "center", "radius"}
        elif kind == "polygon":
            raw = _field(data, "vertices", list, where)
            fields["vertices"] = tuple(_point(v, f"{where}.vertices[{i}]") for i, v in enumerate(raw))
            allowed = {"kind", "height", "vertices"}
        else:
            raise SceneFormatError(f"{where}.kind: {kind!r} is unknown; use one of {sorted(_KINDS)}")
        extra = set(data) - allowed
        if extra:
            raise SceneFormatError(f"{where}: unknown field(s) {sorted(extra)} for kind {kind!r}")
        try:
            return cls(**fields)
        except SceneFormatError as err:
            raise SceneFormatError(f"{where}: {err}") from None


@dataclass(frozen=True)
class Scene:
    """An immutable generated (or hand-built) scene.

    Attributes:
        id: Scene identifier, unique within its suite (e.g. ``"a"`` or ``"clutter-v0-s42"``).
        obstacles: Obstacles, in generation order.
        width_m: Extent along x, m.
        height_m: Extent along y, m.
        family: Registry id of the generator family (``"clutter-v0"``), or ``"custom"``.
        params: The family config that produced the scene (read-only; JSON lists are tuples here).
        seed: Seed of the ``numpy.random.Generator`` that produced it, or None for hand-built scenes.
        generator_version: scenegen version string that produced it.
    """

    id: str
    obstacles: tuple[Obstacle, ...]
    width_m: float = 10.0
    height_m: float = 10.0
    family: str = "custom"
    params: Mapping[str, Any] = field(default_factory=dict)
    seed: int | None = None
    generator_version: str = ""

    def __post_init__(self) -> None:
        for name in ("width_m", "height_m"):
            value = getattr(self, name)
            if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
                raise SceneFormatError(f"scene {name} {value!r} must be a positive number of metres")
        object.__setattr__(self, "obstacles", tuple(self.obstacles))
        # A deep-frozen private copy: neither the caller's dict nor ``scene.params[...] = ...`` can change the scene.
        object.__setattr__(self, "params", _freeze(json.loads(json.dumps(dict(self.params), sort_keys=True))))
        tol = 1e-9
        for i, obstacle in enumerate(self.obstacles):
            xmin, ymin, xmax, ymax = obstacle.bounds
            if xmin < -tol or ymin < -tol or xmax > self.width_m + tol or ymax > self.height_m + tol:
                raise SceneFormatError(
                    f"obstacle {i} ({obstacle.kind}, bounds {tuple(round(b, 3) for b in obstacle.bounds)})"
                    f" lies outside the {self.width_m} x {self.height_m} m scene; move it inside or enlarge the scene"
                )

    def to_dict(self, with_hash: bool = True) -> dict[str, Any]:
        """JSON form (``scene.json``); ``content_hash`` covers every other field."""
        out: dict[str, Any] = {
            "format_version": SCENE_FORMAT_VERSION,
            "id": self.id,
            "width_m": self.width_m,
            "height_m": self.height_m,
            "family": self.family,
            "params": _thaw(self.params),
            "seed": self.seed,
            "generator_version": self.generator_version,
            "obstacles": [o.to_dict() for o in self.obstacles],
        }
        if with_hash:
            out["content_hash"] = self.content_hash
        return out

    @cached_property
    def content_hash(self) -> str:
        """SHA-256 (hex, 16 chars) of the canonical JSON of the scene without its hash."""
        text = json.dumps(self.to_dict(with_hash=False), sort_keys=True, separators=(",", ":"))
        return hashlib.sha256(text.encode()).hexdigest()[:16]

    @cached_property
    def footprint(self) -> BaseGeometry:
        """Union of all obstacle footprints (shapely geometry, m)."""
        return shapely.union_all([o.geometry for o in self.obstacles])


def scene_to_json(scene: Scene) -> str:
    """Canonical, byte-stable JSON text of a scene (floats written with ``repr``, so the round trip is exact)."""
    return json.dumps(scene.to_dict(), sort_keys=True, separators=(",", ":")) + "\n"


def scene_from_json(text: str, source: str = "scene.json") -> Scene:
    """Parses :func:`scene_to_json` output.

    Raises:
        SceneFormatError: corrupt JSON, JSON nested deeper than Python's recursion limit, a missing or ill-typed
            field (named, e.g. ``obstacles[3].radius``), or a ``content_hash`` that does not match the content.
    """
    try:
        return _scene_from_json(text, source)
    except RecursionError:
        # json.loads, and the freezing, hashing and repr of what it returns, recurse once per nesting level; a
        # scene.json nests a handful of levels, so this is a hostile or broken file, not a scene.
        raise SceneFormatError(
            f"{source} nests its JSON too deeply (past Python's recursion limit of {sys.getrecursionlimit()}); a "
            "scene.json nests a few levels: regenerate it with `scenebench generate`"
        ) from None


def _scene_from_json(text: str, source: str) -> Scene:
    try:
        data = json.loads(text)
    except json.JSONDecodeError as err:
        raise SceneFormatError(
            f"{source} is not valid JSON ({err}); regenerate it with `scenebench generate`"
        ) from None
    if not isinstance(data, dict):
        raise SceneFormatError(f"{source}: top level must be an object, got {type(data).__name__}")
    version = _field(data, "format_version", int, source)
    if version != SCENE_FORMAT_VERSION:
        raise SceneFormatError(
            f"{source}: format_version {version} is not supported (this scenegen reads {SCENE_FORMAT_VERSION})"
        )
    obstacles = _field(data, "obstacles", list, source)
    seed = data.get("seed")
    if seed is not None and not isinstance(seed, int):
        raise SceneFormatError(f"{source}: field 'seed' must be an integer or null, got {seed!r}")
    scene = Scene(
        id=_field(data, "id", str, source),
        width_m=_number(_field(data, "width_m", (int, float), source), "width_m"),
        height_m=_number(_field(data, "height_m", (int, float), source), "height_m"),
        family=_field(data, "family", str, source),
        params=_field(data, "params", dict, source),
        seed=seed,
        generator_version=_field(data, "generator_version", str, source),
        obstacles=tuple(
            Obstacle.from_dict(o if isinstance(o, dict) else {}, f"{source}: obstacles[{i}]")
            for i, o in enumerate(obstacles)
        ),
    )
    stored = data.get("content_hash")
    if stored is not None and stored != scene.content_hash:
        raise SceneFormatError(
            f"{source}: content_hash {stored!r} does not match the content ({scene.content_hash}); the file was edited"
            " or corrupted: regenerate it, or delete the content_hash field to accept the edit"
        )
    return scene


def _freeze(value: Any) -> Any:
    """JSON value -> read-only equivalent (dicts become MappingProxyType, lists tuples)."""
    if isinstance(value, dict):
        return MappingProxyType({k: _freeze(v) for k, v in value.items()})
    if isinstance(value, list):
        return tuple(_freeze(v) for v in value)
    return value


def _thaw(value: Any) -> Any:
    """Inverse of :func:`_freeze`, for JSON output."""
    if isinstance(value, Mapping):
        return {k: _thaw(v) for k, v in value.items()}
    if isinstance(value, tuple):
        return [_thaw(v) for v in value]
    return value


def _field(data: Mapping[str, Any], name: str, types: type | tuple[type, ...], where: str) -> Any:
    if name not in data:
        raise SceneFormatError(f"{where}: missing field {name!r}")
    value = data[name]
    if not isinstance(value, types) or isinstance(value, bool):
        expected = types.__name__ if isinstance(types, type) else " or ".join(t.__name__ for t in types)
        raise SceneFormatError(f"{where}: field {name!r} must be {expected}, got {value!r}")
    return value


def _number(value: Any, where: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise SceneFormatError(f"{where}: {value!r} is not a finite number")
    return float(value)


def _point(value: Any, where: str) -> tuple[float, float]:
    if not isinstance(value, (list, tuple)) or len(value) != 2:
        raise SceneFormatError(f"{where}: {value!r} must be a pair of numbers")
    return (_number(value[0], where), _number(value[1], where))


def _pair(value: Sequence[float]) -> tuple[float, float]:
    return (float(value[0]), float(value[1]))
