"""One folder per scene: ``scene.json``, ``map.png`` + ``map.yaml`` (ROS map_server), ``scene.urdf``, ``meshes/``."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np

from scenegen.errors import SceneFormatError, ScenegenError
from scenegen.mapio import load_map, save_map
from scenegen.occupancy import OccupancyMap
from scenegen.raster import DEFAULT_RESOLUTION, rasterize
from scenegen.scene import Scene, scene_from_json, scene_to_json
from scenegen.urdf import write_urdf

__all__ = ["export_scene", "load_grid", "load_occupancy", "load_scene", "scene_json_path"]


def export_scene(scene: Scene, folder: str | os.PathLike[str], resolution: float = DEFAULT_RESOLUTION) -> Path:
    """Writes the scene's folder (created if needed; files already there are overwritten).

    Args:
        scene: The scene.
        folder: Output folder.
        resolution: Occupancy-map resolution, m/px.

    Returns:
        The folder.

    Raises:
        ScenegenError: the folder cannot be created or written.
    """
    out = Path(folder)
    try:
        out.mkdir(parents=True, exist_ok=True)
        (out / "scene.json").write_text(scene_to_json(scene))
        save_map(rasterize(scene, resolution), out, stem="map", resolution=resolution)
        write_urdf(scene, out)
    except OSError as err:
        raise ScenegenError(
            f"cannot write scene folder {str(out)!r} ({err.strerror}); choose a writable --out"
        ) from None
    return out


def scene_json_path(path: str | os.PathLike[str]) -> Path:
    """``path`` itself for a JSON file, ``path/scene.json`` for a scene folder."""
    p = Path(path)
    return p / "scene.json" if p.is_dir() else p


def load_scene(path: str | os.PathLike[str]) -> Scene:
    """Reads a scene from its folder or its ``scene.json``.

    Raises:
        SceneFormatError: missing, binary or corrupt file (the bad field is named).
    """
    p = scene_json_path(path)
    try:
        text = p.read_text(encoding="utf-8")
    except OSError as err:
        raise SceneFormatError(
            f"cannot read scene {str(p)!r} ({err.strerror}); give a scene folder or scene.json"
        ) from None
    except UnicodeDecodeError as err:  # an image or other binary file passed where a scene was expected
        raise SceneFormatError(
            f"scene {str(p)!r} is not a UTF-8 JSON text (byte {err.object[err.start]:#04x} at offset {err.start}); "
            "give a scene folder or scene.json (a map is a map_server .yaml, .png or .pgm)"
        ) from None
    return scene_from_json(text, source=str(p))


def load_occupancy(path: str | os.PathLike[str]) -> OccupancyMap:
    """The occupancy map (grid, resolution, origin) of a map_server YAML, a PNG/PGM image (0.05 m/px), a scene
    folder or a ``scene.json`` (rasterised at 0.05 m/px, origin 0, when no map file is next to it)."""
    p = Path(path)
    if p.suffix == ".json" or (p.is_dir() and not (p / "map.yaml").exists() and (p / "scene.json").exists()):
        return OccupancyMap(rasterize(load_scene(p)), DEFAULT_RESOLUTION, (0.0, 0.0, 0.0))
    return load_map(p)


def load_grid(path: str | os.PathLike[str]) -> np.ndarray:
    """The occupancy grid (H, W) uint8, 1 = obstacle, of :func:`load_occupancy` (resolution dropped)."""
    return np.asarray(load_occupancy(path).grid)
