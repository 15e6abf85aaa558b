"""Errors of the policies, and the check that turns a factory's keyword parameters into a config."""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any, TypeVar

from benchmark.errors import BenchmarkError
from metrics.frozen_config import config_from_mapping

__all__ = ["PolicyError", "config_from_params"]

C = TypeVar("C")


class PolicyError(BenchmarkError, ValueError):
    """A policy built with an unknown parameter or a parameter value it cannot use."""


def config_from_params(policy: str, config_type: type[C], params: Mapping[str, Any]) -> C:
    """``config_type(**params)``, naming unknown parameters (with a suggestion) instead of a bare TypeError
    (:func:`metrics.frozen_config.config_from_mapping`).

    Args:
        policy: Policy id for the message (``apf``).
        config_type: A dataclass of parameters.
        params: Keyword parameters given to the factory.

    Raises:
        PolicyError: a parameter that is not a field of ``config_type``.
    """
    return config_from_mapping(config_type, params, what=f"policy {policy!r}", error=PolicyError)
