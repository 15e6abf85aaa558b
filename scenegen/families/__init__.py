"""Registry of generator families by versioned id (``clutter-v0``), in the manner of Gymnasium's ``make``.

A family is a short function ``build(config, rng) -> list[Obstacle]`` over a frozen config dataclass and a
``numpy.random.Generator``. :func:`generate_scene` wraps it in bounded rejection sampling on navigability.
Bump a family's ``-vN`` whenever its output for a given seed changes.
"""

from __future__ import annotations

import dataclasses
import difflib
import typing
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np

from scenegen.errors import ConfigError, SceneGenerationError
from scenegen.families.base import FamilyConfig
from scenegen.navigability import navigability
from scenegen.raster import rasterize
from scenegen.scene import Obstacle, Scene

__all__ = [
    "GENERATOR_VERSION",
    "Family",
    "family_ids",
    "generate_scene",
    "get_family",
    "make_config",
    "register_family",
]

GENERATOR_VERSION = "scenegen-0.1"
"""Recorded in every generated scene; families carry their own ``-vN``."""


class DrawRejected(Exception):
    """Raised by a family's ``build`` when a draw misses its config (e.g. a density it could not reach)."""


BuildFn = Callable[[Any, np.random.Generator], list[Obstacle]]


@dataclass(frozen=True)
class Family:
    """A registered generator family.

    Attributes:
        id: Versioned id, e.g. ``"clutter-v0"``.
        config_type: Frozen dataclass of the family's parameters (a subclass of FamilyConfig).
        build: ``build(config, rng) -> obstacles`` (boundary walls included).
        description: One line for ``scenebench generate --help`` and docs.
    """

    id: str
    config_type: type[FamilyConfig]
    build: BuildFn
    description: str


_REGISTRY: dict[str, Family] = {}


def register_family(family_id: str, config_type: type[FamilyConfig], description: str) -> Callable[[BuildFn], BuildFn]:
    """Decorator that registers ``build`` under ``family_id``."""

    def wrap(build: BuildFn) -> BuildFn:
        if family_id in _REGISTRY:
            raise ValueError(f"family {family_id!r} registered twice")
        _REGISTRY[family_id] = Family(family_id, config_type, build, description)
        return build

    return wrap


def family_ids() -> list[str]:
    """Registered family ids, sorted."""
    return sorted(_REGISTRY)


def get_family(family_id: str) -> Family:
    """The family registered as ``family_id``; a bare name (``clutter``) means its newest version.

    Raises:
        ConfigError: unknown id, with the nearest registered id suggested.
    """
    if family_id in _REGISTRY:
        return _REGISTRY[family_id]
    versions = sorted(
        (k for k in _REGISTRY if k.rsplit("-v", 1)[0] == family_id), key=lambda k: int(k.rsplit("-v", 1)[1])
    )
    if versions:
        return _REGISTRY[versions[-1]]
    near = difflib.get_close_matches(
        family_id, list(_REGISTRY) + [k.rsplit("-v", 1)[0] for k in _REGISTRY], n=1, cutoff=0.4
    )
    hint = f"; did you mean {near[0]!r}?" if near else ""
    raise ConfigError(f"unknown scene family {family_id!r}{hint} (registered: {', '.join(family_ids())})")


def make_config(family_id: str, overrides: Mapping[str, Any] | None = None) -> FamilyConfig:
    """The family's config with ``overrides`` applied.

    Values may be given as strings (from ``--set key=value``) and are parsed by the field's type:
    ``int``, ``float``, ``bool`` (true/false/1/0), ``tuple[float, float]`` (``"0.3,1.0"``).

    Raises:
        ConfigError: unknown key (named, with the valid keys), ill-typed or out-of-range value.
    """
    family = get_family(family_id)
    cls = family.config_type
    hints = typing.get_type_hints(cls)
    fields = {f.name for f in dataclasses.fields(cls)}
    overrides = dict(overrides or {})
    unknown = sorted(set(overrides) - fields)
    if unknown:
        raise ConfigError(f"unknown config key(s) {unknown} for family {family.id}; valid keys: {sorted(fields)}")
    kwargs = {key: _coerce(family.id, key, value, hints[key]) for key, value in overrides.items()}
    return cls(**kwargs)


def _coerce(family_id: str, key: str, value: Any, hint: Any) -> Any:
    """Parses/validates one override against its annotated type."""
    where = f"{family_id} config key {key!r}"
    origin = typing.get_origin(hint)
    try:
        if origin is tuple:
            parts = value.split(",") if isinstance(value, str) else list(value)
            kinds = typing.get_args(hint)
            if len(parts) != len(kinds):
                raise ValueError
            return tuple(_scalar(p, k) for p, k in zip(parts, kinds, strict=True))
        return _scalar(value, hint)
    except (ValueError, TypeError):
        raise ConfigError(f"{where}: {value!r} is not a valid {getattr(hint, '__name__', hint)}") from None


def _scalar(value: Any, kind: type) -> Any:
    if kind is bool:
        if isinstance(value, bool):
            return value
        if isinstance(value, str) and value.lower() in {"true", "1", "yes", "false", "0", "no"}:
            return value.lower() in {"true", "1", "yes"}
        raise ValueError
    if kind is int:
        if isinstance(value, bool) or (isinstance(value, float) and not value.is_integer()):
            raise ValueError
        return int(value)
    if kind is float:
        if isinstance(value, bool):
            raise ValueError
        return float(value)
    if kind is str:
        if not isinstance(value, str):
            raise ValueError
        return value
    raise TypeError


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
