"""Scene model, procedural generator families, exporters (map_server, URDF, JSON) and suites.

The public API, imported on first use (:mod:`metrics.exports`).
"""

from metrics.exports import lazy_exports

_API = {
    **dict.fromkeys(("Obstacle", "Scene", "scene_from_json", "scene_to_json"), "scenegen.scene"),
    **dict.fromkeys(("family_ids", "generate_scene", "get_family", "register_family"), "scenegen.families"),
    **dict.fromkeys(("SUITES", "Suite", "build_suite", "load_suite", "write_suite"), "scenegen.suites"),
    **dict.fromkeys(("DEFAULT_RESOLUTION", "OccupancyMap", "load_map", "resample", "same_resolution", "save_map"),
                    "scenegen.mapio"),
    **dict.fromkeys(("export_scene", "load_grid", "load_occupancy", "load_scene"), "scenegen.export"),
    **dict.fromkeys(("Episode", "sample_episodes"), "scenegen.episodes"),
    "rasterize": "scenegen.raster",
    **dict.fromkeys(("build_curriculum", "cover", "load_curriculum"), "scenegen.curriculum"),
    "ScenegenError": "scenegen.errors",
}
__all__ = sorted(_API)
__getattr__, __dir__ = lazy_exports(__name__, _API)
