"""One way to build a frozen config dataclass from a mapping: :func:`config_from_mapping`.

Every configurable part of scenebench (scene families, policies, observations, the LiDAR, agents) is a frozen
dataclass whose ``__post_init__`` checks its own bounds and units. What comes in from outside (``--set key=value``,
``--policy-kwargs`` JSON, a saved ``config.json``, a ``submission.toml``) goes through this one function, so
unknown keys, text values and their types are checked in one place and reported in one format::

    unknown setting(s) 'densty' of family clutter-v0 (did you mean 'density'?); valid settings: density, ...
    setting 'density' of family clutter-v0: 'lots' is not a valid float

Bounds live with the fields: ``density: float = bounded(0.2, 0.0, 0.6)`` declares a field, its default and its
closed range (an ``interval=True`` field is a ``(lo, hi)`` pair inside the range), and :func:`check_bounds` in the
config's ``__post_init__`` checks every such field at once; bounds that depend on other fields stay in code.

Each caller passes its package's error type (all rooted in :class:`metrics.errors.ScenebenchError`), so callers
keep catching what they caught before. It lives in ``metrics``, the lowest package, so every package can use it.
"""

from __future__ import annotations

import dataclasses
import difflib
import math
import types
import typing
from collections.abc import Callable, Iterable, Mapping
from typing import Any, TypeVar

__all__ = ["bounded", "check_bounds", "check_in_range", "config_from_mapping", "parse_text", "unknown_keys_message"]

C = TypeVar("C")

_TRUE, _FALSE = frozenset({"true", "1", "yes"}), frozenset({"false", "0", "no"})


def unknown_keys_message(unknown: Iterable[str], valid: Iterable[str], what: str) -> str:
    """The message for keys ``unknown``: ``unknown setting(s) 'k' of WHAT (did you mean 'key'?); valid settings:
    a, b``."""
    valid, unknown = list(valid), list(unknown)
    near = {k: m[0] for k in unknown if (m := difflib.get_close_matches(str(k), valid, n=1, cutoff=0.6))}
    if len(unknown) == 1 and near:
        hint = f" (did you mean {near[unknown[0]]!r}?)"
    else:
        hint = f" (did you mean {', '.join(f'{m!r} for {k!r}' for k, m in near.items())}?)" if near else ""
    keys = ", ".join(repr(k) for k in unknown)
    return f"unknown setting(s) {keys} of {what}{hint}; valid settings: {', '.join(valid) or '(none)'}"


def parse_text(text: str, hint: Any) -> Any:
    """A value written as text (``--set key=value``) as the annotated type ``hint``.

    ``int``, ``float``, ``bool`` (true/false/yes/no/1/0), ``str``, ``X | None`` (``none`` or ``null`` for None) and
    ``tuple[X, ...]`` of those with a fixed length (``"0.3,1.0"``).

    Raises:
        ValueError: the text is not a value of that type.
    """
    origin = typing.get_origin(hint)
    if origin in (typing.Union, types.UnionType):
        args = [a for a in typing.get_args(hint) if a is not type(None)]
        if text.strip().lower() in ("none", "null"):
            return None
        if len(args) != 1:
            raise ValueError(f"no text form for {hint}")
        return parse_text(text, args[0])
    if origin is tuple:
        kinds = typing.get_args(hint)
        parts = text.split(",")
        if len(parts) != len(kinds) or Ellipsis in kinds:
            raise ValueError(f"expected {len(kinds)} comma-separated values")
        return tuple(parse_text(p, k) for p, k in zip(parts, kinds, strict=True))
    value = text.strip()
    if hint is bool:
        if value.lower() in _TRUE | _FALSE:
            return value.lower() in _TRUE
        raise ValueError("expected true or false")
    if hint is int:
        return int(value)
    if hint is float:
        return float(value)
    if hint is str:
        return text
    raise ValueError(f"no text form for {hint}")


def _hint_name(hint: Any) -> str:
    return getattr(hint, "__name__", None) or str(hint).replace("typing.", "")


def config_from_mapping(
    cls: type[C],
    values: Mapping[str, Any] | None,
    *,
    what: str,
    error: Callable[[str], Exception],
    valid: Iterable[str] | None = None,
    parse_strings: bool = False,
) -> C:
    """``cls(**values)`` after checking the keys, and the text values when ``parse_strings``.

    Args:
        cls: A (frozen) dataclass; its ``__post_init__`` checks bounds and units.
        values: Settings by field name; None means all defaults.
        what: What is configured, for messages (``"family clutter-v0"``, ``"policy 'apf'"``).
        error: The package's error type (called with the message).
        valid: The keys a caller may set (default: every init field of ``cls``), in the order to list them.
        parse_strings: Parse ``str`` values by the field's annotated type (:func:`parse_text`): for command-line
            ``--set key=value``; a non-text value is then checked to be of the field's type (``int`` for ``float``
            is fine, ``bool`` for a number is not).

    Raises:
        The ``error`` type: an unknown key (named, with a suggestion and the valid keys), or a value that is not of
        the field's type; whatever ``cls`` raises for a value out of its bounds.
    """
    init_fields = [f.name for f in dataclasses.fields(cls) if f.init]  # type: ignore[arg-type]
    allowed = list(valid) if valid is not None else init_fields
    values = dict(values or {})
    unknown = [k for k in values if k not in allowed]
    if unknown:
        raise error(unknown_keys_message(unknown, allowed, what))
    if parse_strings:
        hints = typing.get_type_hints(cls)
        values = {key: _parsed(key, value, hints[key], what, error) for key, value in values.items()}
    return cls(**values)


def _parsed(key: str, value: Any, hint: Any, what: str, error: Callable[[str], Exception]) -> Any:
    try:
        if isinstance(value, str):
            return parse_text(value, hint)
        return _checked_type(value, hint)
    except (ValueError, TypeError):
        raise error(f"setting {key!r} of {what}: {value!r} is not a valid {_hint_name(hint)}") from None


def _checked_type(value: Any, hint: Any) -> Any:
    """``value`` when it is of type ``hint`` (numbers widen int -> float; bools are not numbers)."""
    origin = typing.get_origin(hint)
    if origin in (typing.Union, types.UnionType):
        if value is None and type(None) in typing.get_args(hint):
            return None
        for arg in typing.get_args(hint):
            if arg is not type(None):
                try:
                    return _checked_type(value, arg)
                except (ValueError, TypeError):
                    continue
        raise ValueError
    if origin is tuple:
        kinds = typing.get_args(hint)
        parts = list(value)
        if len(parts) != len(kinds):
            raise ValueError
        return tuple(_checked_type(p, k) for p, k in zip(parts, kinds, strict=True))
    if hint is bool:
        if isinstance(value, bool):
            return value
        raise ValueError
    if hint is int:
        if isinstance(value, bool) or (isinstance(value, float) and not value.is_integer()):
            raise ValueError
        return int(value)
    if hint is float:
        if isinstance(value, bool):
            raise ValueError
        return float(value)
    if hint is str:
        if not isinstance(value, str):
            raise ValueError
        return value
    return value  # a type with no rule here (a nested config): its own __post_init__ checks it


def bounded(default: Any, low: float | None = None, high: float | None = None, *, interval: bool = False) -> Any:
    """A dataclass field with default ``default`` whose value must lie in ``[low, high]`` (None: unbounded), checked
    by :func:`check_bounds`; with ``interval`` the value is a pair ``(lo, hi)`` with ``low <= lo <= hi <= high``."""
    return dataclasses.field(default=default, metadata={"bounds": (low, high), "interval": interval})


def check_bounds(config: Any, error: Callable[[str], Exception]) -> None:
    """Checks every field of ``config`` declared with :func:`bounded`, in field order.

    Raises:
        The ``error`` type, naming the config type, the field, its value and the range to use.
    """
    for f in dataclasses.fields(config):
        if "bounds" not in f.metadata:
            continue
        low, high = f.metadata["bounds"]
        value = getattr(config, f.name)
        where = f"{type(config).__name__}.{f.name} = {value!r}"
        if f.metadata["interval"]:
            lo, hi = value
            if not ((low is None or low <= lo) and lo <= hi and (high is None or hi <= high)):
                raise error(f"{where} is not an interval lo <= hi within [{low}, {high or 'inf'}]")
            continue
        check_in_range(f"{type(config).__name__}.{f.name}", value, low, high, error)


def check_in_range(
    where: str, value: Any, low: float | None, high: float | None, error: Callable[[str], Exception]
) -> None:
    """Raises ``error`` unless ``value`` is a finite number in ``[low, high]`` (None: unbounded); ``where`` names it
    (``"ClutterConfig.density"``)."""
    finite = isinstance(value, int | float) and not isinstance(value, bool) and math.isfinite(value)
    if not finite or (low is not None and value < low) or (high is not None and value > high):
        bounds = f"[{low if low is not None else '-inf'}, {high if high is not None else 'inf'}]"
        raise error(f"{where} = {value!r} is out of range; use a value in {bounds}")
