"""Imports PyBullet once with its build-time banner silenced.

PyBullet's C extension prints "pybullet build time: ..." to stderr when imported; every CLI command imports it,
and the banner would break the contract that an error is exactly one line on stderr. Later ``import pybullet``
statements get the already-imported module.
"""

from __future__ import annotations

import os
import sys


def _import_quietly() -> None:
    if "pybullet" in sys.modules:
        return
    try:
        sys.stderr.flush()
        saved = os.dup(2)
    except (OSError, ValueError):  # no real stderr (embedded interpreters): import as is
        import pybullet

        return
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, 2)
        import pybullet  # noqa: F401
    finally:
        os.dup2(saved, 2)
        os.close(saved)
        os.close(devnull)


_import_quietly()
