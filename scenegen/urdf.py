"""URDF export for PyBullet: one static link whose collision and visual elements are the obstacles.

Boxes and walls become ``<box>`` primitives and cylinders and posts ``<cylinder>`` primitives (exact in Bullet,
and no files to ship). Polygons are extruded with trimesh into binary STL meshes under ``meshes/``; their
``<collision>`` elements are marked ``concave="yes"`` (PyBullet reads the attribute there, not on ``<link>``) so
PyBullet keeps a static triangle mesh instead of a convex hull, which keeps non-convex polygons exact.
"""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING

from scenegen.scene import CIRCLE_KINDS, RECT_KINDS, Obstacle, Scene

if TYPE_CHECKING:
    import trimesh

__all__ = ["polygon_mesh", "scene_urdf"]

_COLORS = {
    "wall": "0.55 0.55 0.6 1",
    "box": "0.8 0.55 0.3 1",
    "cylinder": "0.3 0.55 0.8 1",
    "post": "0.85 0.2 0.2 1",
    "polygon": "0.4 0.7 0.4 1",
}


def _f(value: float) -> str:
    # Micrometre precision is far below a grid pixel and keeps the URDF short; the exact values live in scene.json.
    text = f"{float(value):.6f}".rstrip("0").rstrip(".")
    return "0" if text in ("", "-0") else text


def polygon_mesh(obstacle: Obstacle) -> trimesh.Trimesh:
    """Polygon footprint extruded from z = 0 to ``obstacle.height`` (m), as a watertight trimesh."""
    import trimesh  # imported here: trimesh takes ~1 s to import and only polygon obstacles need it

    return trimesh.creation.extrude_polygon(obstacle.geometry, obstacle.height)


def scene_urdf(scene: Scene, mesh_dir: str = "meshes") -> tuple[str, dict[str, bytes]]:
    """URDF text of a scene and the mesh files it references.

    Args:
        scene: The scene.
        mesh_dir: Folder of the meshes, relative to the URDF file.

    Returns:
        (urdf_text, meshes) where ``meshes`` maps a relative path (``meshes/obstacle_007.stl``) to STL bytes.
    """
    elements: list[str] = []
    meshes: dict[str, bytes] = {}
    for i, obstacle in enumerate(scene.obstacles):
        h = obstacle.height
        if obstacle.kind in RECT_KINDS:
            x, y = obstacle.center
            origin = f'<origin xyz="{_f(x)} {_f(y)} {_f(h / 2)}" rpy="0 0 {_f(obstacle.yaw)}"/>'
            geometry = f'<box size="{_f(obstacle.size[0])} {_f(obstacle.size[1])} {_f(h)}"/>'
        elif obstacle.kind in CIRCLE_KINDS:
            x, y = obstacle.center
            origin = f'<origin xyz="{_f(x)} {_f(y)} {_f(h / 2)}" rpy="0 0 0"/>'
            geometry = f'<cylinder radius="{_f(obstacle.radius)}" length="{_f(h)}"/>'
        else:
            name = f"{mesh_dir}/obstacle_{i:03d}.stl"
            from trimesh.exchange.stl import export_stl

            meshes[name] = export_stl(polygon_mesh(obstacle))
            origin = '<origin xyz="0 0 0" rpy="0 0 0"/>'
            geometry = f'<mesh filename="{name}" scale="1 1 1"/>'
        concave = ' concave="yes"' if obstacle.kind == "polygon" else ""
        elements.append(
            f'    <visual name="{obstacle.kind}_{i:03d}">{origin}<geometry>{geometry}</geometry>'
            f'<material name="{obstacle.kind}"/></visual>\n'
            f'    <collision name="{obstacle.kind}_{i:03d}"{concave}>{origin}<geometry>{geometry}</geometry>'
            "</collision>\n"
        )
    materials = "".join(
        f'  <material name="{kind}"><color rgba="{rgba}"/></material>\n' for kind, rgba in _COLORS.items()
    )
    text = (
        '<?xml version="1.0"?>\n'
        f"<!-- scenebench scene {scene.id} ({scene.family}, seed {scene.seed}, hash {scene.content_hash}) -->\n"
        f'<robot name="scene_{scene.id}">\n{materials}'
        '  <link name="obstacles">\n'
        '    <inertial><mass value="0"/><inertia ixx="0" ixy="0" ixz="0" iyy="0" iyz="0" izz="0"/></inertial>\n'
        f"{''.join(elements)}"
        "  </link>\n</robot>\n"
    )
    return text, meshes


def write_urdf(scene: Scene, folder: Path) -> Path:
    """Writes ``scene.urdf`` (and ``meshes/`` when the scene has polygons) into ``folder``; returns the URDF path."""
    text, meshes = scene_urdf(scene)
    for name, data in meshes.items():
        path = folder / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_bytes(data)
    path = folder / "scene.urdf"
    path.write_text(text)
    return path
