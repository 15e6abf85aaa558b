"""The registry of generator families (:data:`FAMILIES`, a :class:`metrics.registry.Registry`), in a module of its
own so that the family modules register themselves without importing their package.

A family is a short function ``build(config, rng) -> list[Obstacle]`` over a frozen config dataclass and a
``numpy.random.Generator``, registered with :func:`register_family` under a versioned id (``clutter-v0``). Bump a
family's ``-vN`` whenever its output for a given seed changes.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from metrics.registry import Registry
from scenegen.errors import ConfigError
from scenegen.families.base import FamilyConfig
from scenegen.scene import Obstacle

__all__ = ["FAMILIES", "BuildFn", "DrawRejected", "Family", "family_ids", "get_family", "register_family"]


class DrawRejected(Exception):
    """Raised by a family's ``build`` when a draw misses its config (e.g. a density it could not reach)."""


BuildFn = Callable[[Any, np.random.Generator], list[Obstacle]]
"""``build(config, rng) -> obstacles`` (boundary walls included)."""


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


FAMILIES: Registry[Family] = Registry("scene family", ConfigError)
"""Every generator family by versioned id (the built-in ones register when :mod:`scenegen.families` is imported)."""


def register_family(family_id: str, config_type: type[FamilyConfig], description: str) -> Callable[[BuildFn], BuildFn]:
    """Decorator that registers ``build`` under ``family_id`` (``name-vN``)."""

    def wrap(build: BuildFn) -> BuildFn:
        FAMILIES.register(family_id, Family(family_id, config_type, build, description), description=description)
        return build

    return wrap


def family_ids() -> list[str]:
    """Registered family ids, sorted."""
    return FAMILIES.ids()


def get_family(family_id: str) -> Family:
    """The family registered as ``family_id``; a bare name (``clutter``) means its newest version.

    Raises:
        ConfigError: unknown id, with the nearest registered id suggested.
    """
    return FAMILIES.get(family_id)
