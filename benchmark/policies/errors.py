"""Errors of the policies, and the check that turns a factory's keyword parameters into a config."""

from __future__ import annotations

import dataclasses
import difflib
from collections.abc import Mapping
from typing import Any, TypeVar

from benchmark.errors import BenchmarkError

__all__ = ["PolicyError", "config_from_params"]

C = TypeVar("C")


class PolicyError(BenchmarkError, ValueError):
    """A policy built with an unknown parameter or a parameter value it cannot use."""


def config_from_params(policy: str, config_type: type[C], params: Mapping[str, Any]) -> C:
    """``config_type(**params)``, naming unknown parameters (with a suggestion) instead of a bare TypeError.

    Args:
        policy: Policy id for the message (``apf``).
        config_type: A dataclass of parameters.
        params: Keyword parameters given to the factory.

    Raises:
        PolicyError: a parameter that is not a field of ``config_type``.
    """
    names = [f.name for f in dataclasses.fields(config_type)]  # type: ignore[arg-type]
    unknown = sorted(set(params) - set(names))
    if unknown:
        hints = [
            f"{u!r} (did you mean {m[0]!r}?)" if (m := difflib.get_close_matches(u, names, 1)) else repr(u)
            for u in unknown
        ]
        raise PolicyError(f"{policy}: unknown parameter(s) {', '.join(hints)}; valid parameters: {names}")
    return config_type(**params)
