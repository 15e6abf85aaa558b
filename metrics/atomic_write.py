"""Writing a file so that a reader, or a run killed mid-write, sees either the old file or the whole new one:
:func:`write_atomic` (results tables, run manifests, similarity caches, agent records, maps all go through it)."""

from __future__ import annotations

import os
from collections.abc import Callable
from pathlib import Path

__all__ = ["write_atomic"]


def write_atomic(path: str | os.PathLike[str], data: bytes | str | Callable[[Path], None]) -> None:
    """Writes ``data`` to ``path`` through a temporary file in the same folder and ``os.replace``.

    Args:
        path: The file to (re)write; its folder must exist.
        data: The bytes, the text (UTF-8), or a function that writes the file it is given (``frame.to_parquet``).

    Raises:
        OSError: the write or the rename failed (``filename`` names the file); the old file is untouched and no
            temporary is left next to it.
    """
    path = Path(path)
    tmp = path.with_name(f".{path.name}.{os.getpid()}.tmp")  # same folder: os.replace is atomic only there
    try:
        if isinstance(data, bytes):
            tmp.write_bytes(data)
        elif isinstance(data, str):
            tmp.write_text(data, encoding="utf-8")
        else:
            data(tmp)
        os.replace(tmp, path)
    except OSError as err:
        try:
            tmp.unlink(missing_ok=True)
        except OSError:
            pass
        if err.filename is None:  # some writers (pyarrow) name the file in their message only
            err.filename = str(tmp)
        raise
