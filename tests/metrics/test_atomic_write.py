"""metrics.atomic_write: the one atomic-write helper keeps the old file whole when a write fails."""

from __future__ import annotations

from pathlib import Path

import pytest

from metrics.atomic_write import write_atomic


def test_bytes_text_and_writer_functions_replace_the_file(tmp_path: Path) -> None:
    path = tmp_path / "f.txt"
    write_atomic(path, b"one")
    assert path.read_bytes() == b"one"
    write_atomic(path, "zwei \u00e9")
    assert path.read_text(encoding="utf-8") == "zwei \u00e9"
    write_atomic(path, lambda tmp: tmp.write_bytes(b"three"))
    assert path.read_bytes() == b"three" and sorted(p.name for p in tmp_path.iterdir()) == ["f.txt"]


def test_a_failed_write_keeps_the_old_file_and_leaves_no_temporary(tmp_path: Path) -> None:
    path = tmp_path / "table.csv"
    path.write_text("old")

    def half_then_fail(tmp: Path) -> None:
        tmp.write_text("half")
        raise OSError(28, "No space left on device")

    with pytest.raises(OSError, match="No space left") as err:
        write_atomic(path, half_then_fail)
    assert err.value.filename is not None  # the message names a file
    assert path.read_text() == "old" and sorted(p.name for p in tmp_path.iterdir()) == ["table.csv"]


def test_a_missing_folder_is_an_oserror_naming_the_file(tmp_path: Path) -> None:
    with pytest.raises(OSError) as err:
        write_atomic(tmp_path / "nope" / "x.json", "{}")
    assert "x.json" in str(err.value.filename)
