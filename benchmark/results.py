"""One row per episode: the results journal, its tables and the per-scene summary.

``episodes.jsonl`` is the journal: the runner appends one JSON line per finished episode with a single
``write`` + ``fsync`` (O_APPEND), so a killed run keeps every episode it finished and at worst leaves a torn last
line, which readers ignore. A write that fails (full disk, read-only folder) is undone, and the next append closes
any torn line first, so neither can swallow a later row. ``episodes.parquet`` and ``episodes.csv`` are snapshots of
the journal, rewritten atomically (temporary file + rename) as the run goes and at its end. Columns: DESIGN.md
section 5, plus ``error``.
"""

from __future__ import annotations

import errno
import json
import math
import os
from collections.abc import Iterable, Mapping
from pathlib import Path
from typing import Any

import pandas as pd

from metrics.atomic_write import write_atomic
from metrics.stats import wilson_interval

__all__ = ["COLUMNS", "append_row", "read_journal", "summarize", "write_tables"]

COLUMNS = (
    "suite", "scene", "episode", "policy", "seed", "outcome", "time_s", "path_length_m", "optimal_length_m",
    "spl", "barn_score", "min_clearance_m", "mean_abs_w", "steps", "mcap", "error",
)  # fmt: skip
JOURNAL = "episodes.jsonl"


def append_row(run_dir: Path, row: Mapping[str, Any]) -> None:
    """Appends one episode row to the journal atomically (one write of one line, then fsync).

    Raises:
        OSError: the journal cannot be opened or written (its ``filename`` is the journal); the journal then holds
            exactly what it held before the call.
    """
    line = (json.dumps({k: row[k] for k in COLUMNS}, allow_nan=True) + "\n").encode()
    path = run_dir / JOURNAL
    fd = os.open(path, os.O_RDWR | os.O_APPEND | os.O_CREAT, 0o644)
    try:
        size = os.fstat(fd).st_size
        if size and os.pread(fd, 1, size - 1) != b"\n":
            # A torn last line (a killed run, a full disk) would otherwise join this row into one unreadable line.
            line = b"\n" + line
        try:
            if os.write(fd, line) != len(line):  # a full disk takes part of the line without an error
                raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC), str(path))
            os.fsync(fd)
        except OSError as err:
            try:
                os.ftruncate(fd, size)  # no half row stays behind
            except OSError:
                pass
            if err.filename is None:
                err.filename = str(path)
            raise
    finally:
        os.close(fd)


def read_journal(run_dir: Path) -> list[dict[str, Any]]:
    """Rows of the journal in order, skipping a torn last line; the last row per (scene, episode) wins."""
    path = run_dir / JOURNAL
    if not path.exists():
        return []
    rows: dict[tuple[str, int], dict[str, Any]] = {}
    with open(path, "rb") as fh:
        for raw in fh:
            if not raw.endswith(b"\n"):
                break  # torn final write of a killed run
            try:
                row = json.loads(raw)
            except (json.JSONDecodeError, RecursionError):
                continue
            rows[(row["scene"], int(row["episode"]))] = row
    return list(rows.values())


def to_frame(rows: Iterable[Mapping[str, Any]]) -> pd.DataFrame:
    """Rows as a DataFrame with the fixed columns, sorted by (scene, episode)."""
    frame = pd.DataFrame(list(rows), columns=list(COLUMNS))
    if frame.empty:
        return frame
    frame = frame.astype({"episode": "int64", "seed": "int64", "steps": "int64"})
    for col in ("time_s", "path_length_m", "optimal_length_m", "spl", "barn_score", "min_clearance_m", "mean_abs_w"):
        frame[col] = frame[col].astype("float64")
    return frame.sort_values(["scene", "episode"], kind="stable").reset_index(drop=True)


def write_tables(run_dir: Path) -> pd.DataFrame:
    """Rewrites ``episodes.parquet`` and ``episodes.csv`` from the journal; returns the table."""
    frame = to_frame(read_journal(run_dir))
    write_atomic(run_dir / "episodes.parquet", lambda p: frame.to_parquet(p, index=False))
    write_atomic(run_dir / "episodes.csv", lambda p: frame.to_csv(p, index=False))
    return frame


def summarize(frame: pd.DataFrame) -> pd.DataFrame:
    """Per (policy, scene): episodes, SR with its Wilson 95% interval, SPL, BARN score, collision, timeout and
    error rates, and mean time of successful episodes (s)."""
    out = []
    for (policy, scene), group in frame.groupby(["policy", "scene"], sort=True):
        n = len(group)
        wins = int((group["outcome"] == "success").sum())
        low, high = wilson_interval(wins, n)
        success_time = group.loc[group["outcome"] == "success", "time_s"]
        out.append(
            {
                "policy": policy,
                "scene": scene,
                "episodes": n,
                "sr": wins / n,
                "sr_low": low,
                "sr_high": high,
                "spl": float(group["spl"].mean()),
                "barn": float(group["barn_score"].mean()),
                "collision": float((group["outcome"] == "collision").mean()),
                "timeout": float((group["outcome"] == "timeout").mean()),
                "error": float((group["outcome"] == "error").mean()),
                "mean_time_s": float(success_time.mean()) if len(success_time) else math.nan,
            }
        )
    return pd.DataFrame(out)


def format_summary(summary: pd.DataFrame) -> str:
    """The summary as a fixed-width text table."""
    lines = [
        f"{'policy':14s} {'scene':10s} {'n':>4s} {'SR':>6s} {'95% CI':>13s} {'SPL':>6s} {'BARN':>6s} "
        f"{'coll':>6s} {'tout':>6s} {'err':>5s} {'time_s':>7s}"
    ]
    for r in summary.itertuples(index=False):
        lines.append(
            f"{r.policy[:14]:14s} {str(r.scene)[:10]:10s} {r.episodes:4d} {r.sr:6.2f}"
            f" [{r.sr_low:4.2f}, {r.sr_high:4.2f}] {r.spl:6.3f} {r.barn:6.3f} {r.collision:6.2f}"
            f" {r.timeout:6.2f} {r.error:5.2f} {r.mean_time_s:7.1f}"
        )
    return "\n".join(lines)
