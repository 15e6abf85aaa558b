"""Lazy package-level APIs: ``from metrics import ss_global`` without importing every module when the package is.

Each package's ``__init__`` names its public API as ``{name: module}`` and hands it to :func:`lazy_exports`; a name
is imported from its module on first use (PEP 562 module ``__getattr__``), so ``import scenegen`` stays as cheap as
it was (no torch, no PyBullet) while ``scenegen.load_suite`` works.
"""

from __future__ import annotations

import importlib
import sys
from collections.abc import Callable, Mapping
from typing import Any

__all__ = ["lazy_exports"]


def lazy_exports(package: str, names: Mapping[str, str]) -> tuple[Callable[[str], Any], Callable[[], list[str]]]:
    """``(__getattr__, __dir__)`` for package ``package`` exporting each of ``names`` from its module.

    Args:
        package: The package's ``__name__``.
        names: Public name -> dotted module that defines it.
    """
    table = dict(names)

    def __getattr__(name: str) -> Any:
        module = table.get(name)
        if module is None:
            raise AttributeError(f"module {package!r} has no attribute {name!r}")
        return getattr(importlib.import_module(module), name)

    def __dir__() -> list[str]:
        return sorted(set(table) | set(vars(sys.modules[package])))

    return __getattr__, __dir__
