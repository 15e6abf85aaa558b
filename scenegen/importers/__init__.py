"""Importers of the field's own worlds: Gazebo SDF worlds, BARN's 300 worlds, occupancy maps (map_server).

Each turns another tool's world into a :class:`~scenegen.scene.Scene` (plus the world-frame origin it was shifted
by), so that it runs in PyBullet, rasterises, and measures like a generated scene.
"""

from scenegen.importers.barn import BARN_SPLITS, BarnWorld, barn_path_length, read_barn
from scenegen.importers.grid import grid_rectangles, import_map, occupancy_scene
from scenegen.importers.sdf import ImportedWorld, import_sdf

__all__ = [
    "BARN_SPLITS", "BarnWorld", "ImportedWorld", "barn_path_length", "grid_rectangles", "import_map", "import_sdf",
    "occupancy_scene", "read_barn",
]  # fmt: skip
