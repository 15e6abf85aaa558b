"""Generator families by versioned id (``clutter-v0``, registry in :mod:`scenegen.families.registry`) and
:func:`generate_scene`, which wraps a family's ``build`` in bounded rejection sampling on navigability.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Mapping
from typing import Any

import numpy as np

from metrics.frozen_config import config_from_mapping
from scenegen.errors import ConfigError, SceneGenerationError
from scenegen.families.base import FamilyConfig
from scenegen.families.registry import FAMILIES, DrawRejected, Family, family_ids, get_family, register_family
from scenegen.navigability import navigability
from scenegen.raster import rasterize
from scenegen.scene import Scene

__all__ = [
    "FAMILIES",
    "GENERATOR_VERSION",
    "DrawRejected",
    "Family",
    "family_ids",
    "generate_scene",
    "get_family",
    "make_config",
    "register_family",
]

GENERATOR_VERSION = "scenegen-0.1"
"""Recorded in every generated scene; families carry their own ``-vN``."""


def make_config(family_id: str, overrides: Mapping[str, Any] | None = None) -> FamilyConfig:
    """The family's config with ``overrides`` applied (:func:`metrics.frozen_config.config_from_mapping`).

    Values may be given as strings (from ``--set key=value``) and are parsed by the field's type:
    ``int``, ``float``, ``bool`` (true/false/1/0), ``tuple[float, float]`` (``"0.3,1.0"``).

    Raises:
        ConfigError: unknown key (named, with the valid keys), ill-typed or out-of-range value.
    """
    family = get_family(family_id)
    return config_from_mapping(
        family.config_type, overrides, what=f"family {family.id}", error=ConfigError, parse_strings=True
    )


def generate_scene(
    family_id: str,
    config: FamilyConfig | Mapping[str, Any] | None = None,
    seed: int = 0,
    scene_id: str | None = None,
) -> Scene:
    """Draws a navigable scene of a family from ``numpy.random.default_rng(seed)``.

    Draws repeat from the same generator until the robot-inflated free space has one main connected region
    holding ``config.min_free_share`` of it, at most ``config.max_tries`` times.

    Args:
        family_id: Registered id (``"clutter-v0"``) or bare name (``"clutter"``).
        config: The family's config, or overrides for its defaults.
        seed: Non-negative integer seed.
        scene_id: Id of the scene; default ``"{family}-s{seed}"``.

    Raises:
        ConfigError: bad family, key or value.
        SceneGenerationError: no navigable draw within ``max_tries``; names family, parameters and tries.
    """
    family = get_family(family_id)
    cfg = config if isinstance(config, FamilyConfig) else make_config(family.id, config)
    if not isinstance(cfg, family.config_type):
        raise ConfigError(
            f"config of type {type(cfg).__name__} given for family {family.id}; use {family.config_type.__name__}"
        )
    if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
        raise ConfigError(f"seed {seed!r} must be a non-negative integer")
    rng = np.random.default_rng(int(seed))
    params = dataclasses.asdict(cfg)
    best_share, rejected = 0.0, ""
    for _ in range(cfg.max_tries):
        try:
            obstacles = tuple(family.build(cfg, rng))
        except DrawRejected as why:
            rejected = str(why)
            continue
        scene = Scene(
            id=scene_id or f"{family.id}-s{seed}",
            obstacles=obstacles,
            width_m=cfg.width_m,
            height_m=cfg.height_m,
            family=family.id,
            params=params,
            seed=int(seed),
            generator_version=GENERATOR_VERSION,
        )
        nav = navigability(rasterize(scene), cfg.robot_radius)
        if nav.ok(cfg.min_free_share):
            return scene
        best_share = max(best_share, nav.share)
    reason = (
        f"last rejected draw: {rejected}"
        if rejected and best_share == 0.0
        else f"best main-region share {best_share:.2f} < min_free_share {cfg.min_free_share}; lower the obstacle"
        " density, widen passages, lower min_free_share or raise max_tries"
    )
    raise SceneGenerationError(
        f"family {family.id} with parameters {params} and seed {seed}: no navigable scene in {cfg.max_tries}"
        f" tries ({reason})"
    )


def _register_builtin() -> None:
    # Importing the modules runs their @register_family decorators.
    from scenegen.families import (  # noqa: F401
        cellular,
        clutter,
        corridors,
        maze,
        mixed,
        open_space,
        rooms,
        small_obstacles,
    )


_register_builtin()
