"""Gazebo SDF worlds with static box and cylinder models -> :class:`~scenegen.scene.Scene`, losslessly.

What is read: every ``<model>`` directly under ``<world>`` (nested models too), each link's ``<collision>``
geometry, and the poses of model, link and collision composed in the plane (SDF's ``<pose>`` is ``x y z roll pitch
yaw`` in the parent's frame; SDF 1.6 semantics, the version of BARN's worlds). A box becomes a rotated
:class:`~scenegen.scene.Obstacle` box, a cylinder an obstacle cylinder, exactly (same centre, size, yaw, radius);
the obstacle's height is the top of the shape above the floor. Visuals, lights, GUI, physics and the ``<state>``
block (which only repeats the poses) are ignored; a ground plane (a model whose only geometry is ``<plane>``) is
skipped. Anything else is refused with one line naming the model and why: a non-static model, an ``<include>``
(inline it first), a tilted shape, a mesh/sphere/polyline/heightmap, a pose in another frame.

Frames: the Scene's origin is its lower-left corner (DESIGN.md section 2), so a world is cut to a rectangle
``bounds = (xmin, ymin, xmax, ymax)`` of the world frame (default: the obstacles' bounding box) and shifted by
``-(xmin, ymin)``; :class:`ImportedWorld` keeps that shift so poses in the world frame can be converted.
"""

from __future__ import annotations

import dataclasses
import math
import os
import xml.etree.ElementTree as ET
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

from scenegen.errors import ImportFormatError
from scenegen.scene import Obstacle, Scene

__all__ = ["MAX_SDF_BYTES", "MAX_SDF_MODELS", "ImportedWorld", "import_sdf", "parse_sdf", "sdf_obstacles"]

MAX_SDF_BYTES = 64 * 2**20
"""Largest world file read, bytes (BARN's are ~0.5 MB)."""
MAX_SDF_MODELS = 100_000
"""Most models in one world (a Scene with more would not be simulated at a useful speed)."""
_FLAT = 1e-9  # |roll|, |pitch| above this: the shape is tilted and is not an extruded footprint


@dataclass(frozen=True)
class ImportedWorld:
    """A world imported as a scene.

    Attributes:
        scene: The scene (origin at the lower-left corner of ``bounds``).
        origin: World-frame (x, y) of the scene's (0, 0), m: ``scene = world - origin``.
        source: Where the world came from.
    """

    scene: Scene
    origin: tuple[float, float]
    source: str

    def to_scene(self, x: float, y: float) -> tuple[float, float]:
        """World-frame (x, y) m -> scene frame."""
        return (x - self.origin[0], y - self.origin[1])


@dataclass(frozen=True)
class _Pose:
    x: float = 0.0
    y: float = 0.0
    z: float = 0.0
    roll: float = 0.0
    pitch: float = 0.0
    yaw: float = 0.0

    def then(self, child: _Pose) -> _Pose:
        """``child`` (given in this pose's frame) in the parent frame. Exact when every pose of the chain is flat
        (roll = pitch = 0); roll and pitch of the result only sum magnitudes, as a flag that some pose of the chain
        tilts (such a shape is refused)."""
        c, s = math.cos(self.yaw), math.sin(self.yaw)
        return _Pose(
            self.x + c * child.x - s * child.y,
            self.y + s * child.x + c * child.y,
            self.z + child.z,
            abs(self.roll) + abs(child.roll),
            abs(self.pitch) + abs(child.pitch),
            self.yaw + child.yaw,
        )


def parse_sdf(text: str | bytes, source: str = "world") -> ET.Element:
    """The ``<world>`` element of an SDF document.

    Raises:
        ImportFormatError: broken XML (with line and column), no ``<sdf>`` root, or not exactly one world.
    """
    if len(text) > MAX_SDF_BYTES:
        raise ImportFormatError(
            f"{source} is {len(text)} bytes, over the {MAX_SDF_BYTES} byte limit of an SDF world; split the world"
        )
    try:
        root = ET.fromstring(text)
    except ET.ParseError as err:
        line, col = err.position
        raise ImportFormatError(
            f"{source} is not well-formed XML (line {line}, column {col}): fix or re-export it"
        ) from None
    if root.tag != "sdf":
        raise ImportFormatError(f"{source}: root element is <{root.tag}>, not <sdf>; pass a Gazebo SDF .world file")
    worlds = root.findall("world")
    if len(worlds) != 1:
        raise ImportFormatError(f"{source} holds {len(worlds)} <world> elements; pass a file with exactly one")
    return worlds[0]


def _numbers(element: ET.Element | None, count: int, what: str, default: tuple[float, ...]) -> tuple[float, ...]:
    if element is None:
        return default
    fields = (element.text or "").split()
    try:
        values = tuple(float(v) for v in fields)
    except ValueError:
        values = ()
    if len(values) != count or not all(math.isfinite(v) for v in values):
        raise ImportFormatError(f"{what} {element.text!r} must be {count} finite numbers")
    return values


def _pose(parent: ET.Element, what: str) -> _Pose:
    element = parent.find("pose")
    if element is not None and (element.get("frame") or element.get("relative_to")):
        raise ImportFormatError(
            f"{what}: <pose> is given in frame {element.get('frame') or element.get('relative_to')!r}; only poses "
            "relative to the parent are supported: resolve the frame in the world first"
        )
    return _Pose(*_numbers(element, 6, f"{what} <pose>", (0.0,) * 6))


def _models(world: ET.Element, source: str) -> Iterator[tuple[str, ET.Element, _Pose]]:
    """(name, element, pose in the world frame) of every model, nested ones included."""
    for include in world.iter("include"):
        uri = include.findtext("uri", "").strip()
        raise ImportFormatError(
            f"{source}: <include> of {uri or 'a model'!r} cannot be imported (the model's files are not in the world);"
            " inline the model with `gz sdf -p` first"
        )
    stack = [(m, _Pose(), "") for m in reversed(world.findall("model"))]
    while stack:
        model, parent, prefix = stack.pop()
        name = prefix + model.get("name", "?")
        pose = parent.then(_pose(model, f"{source}: model {name!r}"))
        yield name, model, pose
        stack.extend((m, pose, name + "::") for m in reversed(model.findall("model")))


def sdf_obstacles(world: ET.Element, source: str = "world") -> list[Obstacle]:
    """Obstacles of a ``<world>``, in world-frame coordinates, in file order.

    Raises:
        ImportFormatError: a model that cannot be represented (named, with the reason and the fix).
    """
    obstacles: list[Obstacle] = []
    for name, model, model_pose in _models(world, source):
        collisions = [
            (link, collision) for link in model.findall("link") for collision in link.findall("collision")
        ]
        geometries = [c.find("geometry") for _, c in collisions]
        kinds = [next(iter(g), None) for g in geometries if g is not None]
        if kinds and all(k is not None and k.tag == "plane" for k in kinds):
            continue  # the ground plane: the Scene's floor
        if not collisions:
            continue  # a model without collision shapes (a light, a marker) is not an obstacle
        if model.findtext("static", "0").strip().lower() not in ("1", "true"):
            raise ImportFormatError(
                f"{source}: model {name!r} is not static; a Scene holds static obstacles only: set <static>1</static>"
                " or remove the model"
            )
        if len(obstacles) + len(collisions) > MAX_SDF_MODELS:
            raise ImportFormatError(f"{source} has more than {MAX_SDF_MODELS} collision shapes; simplify the world")
        for link, collision in collisions:
            where = f"{source}: model {name!r} link {link.get('name', '?')!r} collision {collision.get('name', '?')!r}"
            pose = model_pose.then(_pose(link, where)).then(_pose(collision, where))
            if abs(pose.roll) > _FLAT or abs(pose.pitch) > _FLAT:
                raise ImportFormatError(
                    f"{where} is tilted (roll {pose.roll}, pitch {pose.pitch}); a Scene holds upright extruded shapes"
                )
            obstacles.append(_shape(collision.find("geometry"), pose, where))
    return obstacles


def _shape(geometry: ET.Element | None, pose: _Pose, where: str) -> Obstacle:
    shape = next(iter(geometry), None) if geometry is not None else None
    if shape is None:
        raise ImportFormatError(f"{where} has no geometry")
    if shape.tag == "box":
        sx, sy, sz = _numbers(shape.find("size"), 3, f"{where} box <size>", (1.0, 1.0, 1.0))
        top = pose.z + sz / 2
        _check_top(top, where)
        return Obstacle.box((pose.x, pose.y), (sx, sy), yaw=math.remainder(pose.yaw, 2 * math.pi), height=top)
    if shape.tag == "cylinder":
        (radius,) = _numbers(shape.find("radius"), 1, f"{where} cylinder <radius>", (0.5,))
        (length,) = _numbers(shape.find("length"), 1, f"{where} cylinder <length>", (1.0,))
        top = pose.z + length / 2
        _check_top(top, where)
        return Obstacle.cylinder((pose.x, pose.y), radius, height=top)
    raise ImportFormatError(
        f"{where}: <{shape.tag}> geometry cannot be represented (a Scene holds boxes and cylinders from SDF); replace"
        " it by boxes or cylinders, or remove the model"
    )


def _check_top(top: float, where: str) -> None:
    if not top > 0:
        raise ImportFormatError(f"{where} lies below the floor (top at z = {top} m); move it up or remove it")


def import_sdf(
    path: str | os.PathLike[str],
    *,
    scene_id: str | None = None,
    bounds: tuple[float, float, float, float] | None = None,
) -> ImportedWorld:
    """Reads a Gazebo SDF world file as a scene.

    Args:
        path: The ``.world`` / ``.sdf`` file.
        scene_id: Scene id (default: the file's stem).
        bounds: World-frame rectangle (xmin, ymin, xmax, ymax), m, that becomes the scene (default: the obstacles'
            bounding box). Every obstacle must lie inside it.

    Raises:
        ImportFormatError: unreadable or broken file, a model that cannot be represented, no obstacles, or
            obstacles outside ``bounds``.
    """
    p = Path(path)
    try:
        size = p.stat().st_size
        if size > MAX_SDF_BYTES:
            raise ImportFormatError(
                f"{p} is {size} bytes, over the {MAX_SDF_BYTES} byte limit of an SDF world; split the world"
            )
        data = p.read_bytes()
    except OSError as err:
        raise ImportFormatError(f"cannot read SDF world {str(p)!r} ({err.strerror}); check the path") from None
    return world_scene(sdf_obstacles(parse_sdf(data, str(p)), str(p)), scene_id or p.stem, bounds, str(p))


def world_scene(
    obstacles: list[Obstacle],
    scene_id: str,
    bounds: tuple[float, float, float, float] | None,
    source: str,
    params: dict | None = None,
) -> ImportedWorld:
    """World-frame obstacles cut to ``bounds`` and shifted into a Scene (see :func:`import_sdf`)."""
    if bounds is None:
        if not obstacles:
            raise ImportFormatError(f"{source} has no obstacles; pass bounds to import an empty world")
        boxes = [o.geometry.bounds for o in obstacles]
        bounds = (
            min(b[0] for b in boxes), min(b[1] for b in boxes), max(b[2] for b in boxes), max(b[3] for b in boxes)
        )  # fmt: skip
    xmin, ymin, xmax, ymax = (float(v) for v in bounds)
    if not (xmax > xmin and ymax > ymin):
        raise ImportFormatError(f"bounds {bounds!r} must be (xmin, ymin, xmax, ymax) with xmax > xmin, ymax > ymin")
    shifted = tuple(_shift(o, -xmin, -ymin) for o in obstacles)
    info = {"source": Path(source).name, "world_origin": [xmin, ymin], **(params or {})}
    scene = Scene(scene_id, shifted, width_m=xmax - xmin, height_m=ymax - ymin, family="imported", params=info)
    return ImportedWorld(scene, (xmin, ymin), source)


def _shift(o: Obstacle, dx: float, dy: float) -> Obstacle:
    # SDF gives boxes and cylinders only: both are placed by their centre.
    return dataclasses.replace(o, center=(o.center[0] + dx, o.center[1] + dy))
