"""The static scene as Foxglove scene entities (the ``/scene`` topic of :mod:`benchmark.log.contract`)."""

from __future__ import annotations

import mapbox_earcut
import numpy as np
from foxglove_schemas_protobuf.Color_pb2 import Color
from foxglove_schemas_protobuf.LinePrimitive_pb2 import LinePrimitive
from foxglove_schemas_protobuf.Point3_pb2 import Point3
from foxglove_schemas_protobuf.SceneEntity_pb2 import SceneEntity
from foxglove_schemas_protobuf.SceneUpdate_pb2 import SceneUpdate
from foxglove_schemas_protobuf.TriangleListPrimitive_pb2 import TriangleListPrimitive
from foxglove_schemas_protobuf.Vector3_pb2 import Vector3

from benchmark.log.contract import WORLD_FRAME
from benchmark.log.wire import pose_message
from scenegen.scene import CIRCLE_KINDS, RECT_KINDS, Obstacle, Scene

__all__ = ["extruded_polygon", "obstacle_entity", "scene_update"]

_COLORS = {
    "wall": (0.55, 0.55, 0.6, 1.0),
    "box": (0.72, 0.53, 0.34, 1.0),
    "cylinder": (0.3, 0.5, 0.8, 1.0),
    "post": (0.3, 0.5, 0.8, 1.0),
    "polygon": (0.45, 0.7, 0.45, 1.0),
}


def obstacle_entity(index: int, obstacle: Obstacle) -> SceneEntity:
    """One obstacle as a SceneEntity in ``world``, extruded from z = 0 to its height (m)."""
    color = Color(r=_COLORS[obstacle.kind][0], g=_COLORS[obstacle.kind][1], b=_COLORS[obstacle.kind][2], a=1.0)
    h = obstacle.height
    entity = SceneEntity(frame_id=WORLD_FRAME, id=f"obstacle/{index}")
    entity.metadata.add(key="kind", value=obstacle.kind)
    if obstacle.kind in RECT_KINDS:
        cx, cy = obstacle.center
        entity.cubes.add(
            pose=pose_message(cx, cy, 0.5 * h, obstacle.yaw),
            size=Vector3(x=obstacle.size[0], y=obstacle.size[1], z=h),
            color=color,
        )
    elif obstacle.kind in CIRCLE_KINDS:
        cx, cy = obstacle.center
        d = 2.0 * obstacle.radius
        entity.cylinders.add(
            pose=pose_message(cx, cy, 0.5 * h),
            size=Vector3(x=d, y=d, z=h),
            bottom_scale=1.0,
            top_scale=1.0,
            color=color,
        )
    else:
        entity.triangles.append(extruded_polygon(obstacle.vertices, h, color))
    return entity


def extruded_polygon(vertices: tuple[tuple[float, float], ...], height: float, color: Color) -> TriangleListPrimitive:
    """A prism over a simple counter-clockwise polygon: points are the bottom ring then the top ring."""
    ring = np.asarray(vertices, dtype=np.float64)
    n = len(ring)
    top = mapbox_earcut.triangulate_float64(ring, np.array([n], dtype=np.uint32)).reshape(-1, 3).astype(np.int64)
    # Faces wind counter-clockwise seen from outside, so the default back-face culling shows them.
    a, b, c = ring[top[:, 0]], ring[top[:, 1]], ring[top[:, 2]]
    ccw = (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0]) > 0
    top[~ccw] = top[~ccw][:, ::-1]
    indices: list[int] = (top + n).ravel().tolist() + top[:, ::-1].ravel().tolist()
    for i in range(n):
        j = (i + 1) % n
        indices += [i, j, j + n, i, j + n, i + n]
    points = [Point3(x=x, y=y, z=z) for z in (0.0, height) for x, y in vertices]
    return TriangleListPrimitive(pose=pose_message(0.0, 0.0, 0.0), points=points, color=color, indices=indices)


def scene_update(scene: Scene) -> SceneUpdate:
    """The static scene: entity ``obstacle/<i>`` for obstacle i, and ``bounds`` around the floor."""
    update = SceneUpdate(entities=[obstacle_entity(i, o) for i, o in enumerate(scene.obstacles)])
    corners = [(0.0, 0.0), (scene.width_m, 0.0), (scene.width_m, scene.height_m), (0.0, scene.height_m)]
    bounds = update.entities.add(frame_id=WORLD_FRAME, id="bounds")
    bounds.lines.add(
        type=LinePrimitive.LINE_LOOP,
        pose=pose_message(0.0, 0.0, 0.0),
        thickness=0.02,
        scale_invariant=False,
        points=[Point3(x=x, y=y, z=0.0) for x, y in corners],
        color=Color(r=0.2, g=0.2, b=0.2, a=1.0),
    )
    return update


