"""The leaderboard database: SQLite (stdlib) in WAL mode with STRICT tables and numbered migrations.

Schema (version 1, ``PRAGMA user_version``)::

    submitters(id, name UNIQUE, token_hash UNIQUE, created_at)
    submissions(id, submitter_id -> submitters, name, authors JSON, contact, policy, observation, manifest JSON,
                archive BLOB, archive_sha256, protocol, status in queued|running|done|failed, reason,
                submitted_at, started_at, finished_at)
    evaluations(id, submission_id UNIQUE -> submissions, protocol, protocol_spec JSON, secret_fingerprint,
                sandbox JSON, reference_scene, sr, spl, barn, collision_rate, mean_time_s, transferability,
                sr_per_tier JSON, episodes, wall_s, created_at)
    scene_results(evaluation_id -> evaluations, scene, tier, ss_global, episodes, sr, spl, barn, collision_rate)
    episode_results(evaluation_id -> evaluations, scene, episode, seed, outcome, time_s, path_length_m,
                    optimal_length_m, spl, barn_score, min_clearance_m, steps, error)
    similarity_cache(reference, scene, params, ss_global)

Every call opens its own connection (safe from any thread or process); writes run in ``BEGIN IMMEDIATE``
transactions with a 30 s busy timeout, so concurrent submissions are serialised, never lost. Times are Unix
seconds. NaN scores are stored as NULL and read back as NaN. Tokens are random 256-bit strings stored as their
SHA-256 (no salt is needed for random keys of that length). The file and its WAL journals are mode 0600.
"""

from __future__ import annotations

import contextlib
import csv
import hashlib
import io
import json
import math
import os
import secrets
import sqlite3
import time
from collections.abc import Iterator, Mapping, Sequence
from pathlib import Path
from typing import Any

from leaderboard.claims import claimant, holder_gone
from leaderboard.errors import StorageError
from leaderboard.json_out import to_json
from leaderboard.schema import MIGRATIONS, SCHEMA_VERSION, STATUSES
from leaderboard.submission import SubmissionManifest
from metrics.leaderboard_scores import rank_key, sr_interval
from metrics.state_dirs import data_dir

__all__ = [
    "MIGRATIONS",
    "SCHEMA_VERSION",
    "STATUSES",
    "Store",
    "default_db_path",
    "hash_token",
    "to_json",
]

_SCORES = ("sr", "spl", "barn", "collision_rate", "mean_time_s", "transferability")


def default_db_path() -> Path:
    """``leaderboard.sqlite`` in :func:`metrics.state_dirs.data_dir`: ``$SCENEBENCH_HOME`` when set, else
    ``$XDG_DATA_HOME/scenebench`` (``~/.local/share/scenebench``)."""
    return data_dir() / "leaderboard.sqlite"


def hash_token(token: str) -> str:
    """SHA-256 hex digest of a bearer token."""
    return hashlib.sha256(token.encode()).hexdigest()


def _num(value: Any) -> float | None:
    if value is None:
        return None
    value = float(value)
    return None if math.isnan(value) else value


def _nan(value: Any) -> float:
    return math.nan if value is None else float(value)


class Store:
    """The leaderboard database at ``path`` (created and migrated on first use).

    Args:
        path: SQLite file.

    Raises:
        StorageError: the file cannot be opened or has a newer schema than this code.
    """

    def __init__(self, path: str | os.PathLike[str]) -> None:
        self.path = Path(path)
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
        except OSError as err:
            raise StorageError(
                f"cannot create {str(self.path.parent)!r} ({err.strerror}); choose another --db"
            ) from None
        self.migrate()

    @property
    def private_files(self) -> tuple[str, ...]:
        """The database file and its journals (hidden from sandboxes)."""
        return tuple(str(self.path) + s for s in ("", "-wal", "-shm", "-journal"))

    @contextlib.contextmanager
    def connect(self, write: bool = False) -> Iterator[sqlite3.Connection]:
        """A connection; with ``write``, inside a ``BEGIN IMMEDIATE`` transaction committed on success."""
        old = os.umask(0o077)
        try:
            conn = sqlite3.connect(self.path, timeout=30.0, isolation_level=None)
        except sqlite3.Error as err:
            raise StorageError(f"cannot open the database {str(self.path)!r} ({err})") from None
        finally:
            os.umask(old)
        conn.row_factory = sqlite3.Row
        try:
            conn.execute("PRAGMA busy_timeout = 30000")
            conn.execute("PRAGMA foreign_keys = ON")
            if write:
                conn.execute("BEGIN IMMEDIATE")
            try:
                yield conn
            except BaseException:
                if write:
                    conn.execute("ROLLBACK")
                raise
            if write:
                conn.execute("COMMIT")
        except sqlite3.DatabaseError as err:
            raise StorageError(f"database {str(self.path)!r}: {err}") from None
        finally:
            conn.close()

    def migrate(self) -> int:
        """Applies pending migrations; returns the schema version."""
        with self.connect() as conn:
            if conn.execute("PRAGMA journal_mode = WAL").fetchone()[0].lower() != "wal":
                raise StorageError(f"{str(self.path)!r} cannot use WAL journaling (a network filesystem?)")
            conn.execute("BEGIN IMMEDIATE")
            version = conn.execute("PRAGMA user_version").fetchone()[0]
            if version > SCHEMA_VERSION:
                conn.execute("ROLLBACK")
                raise StorageError(
                    f"{str(self.path)!r} has schema version {version}, newer than this scenebench ({SCHEMA_VERSION});"
                    " upgrade scenebench"
                )
            for i in range(version, SCHEMA_VERSION):
                for statement in MIGRATIONS[i].split(";"):
                    if statement.strip():
                        conn.execute(statement)
                conn.execute(f"PRAGMA user_version = {i + 1}")
            conn.execute("COMMIT")
        for name in self.private_files:
            with contextlib.suppress(OSError):
                os.chmod(name, 0o600)
        return SCHEMA_VERSION

    # -- submitters ------------------------------------------------------------------------------------------
    def add_token(self, name: str) -> str:
        """Creates submitter ``name`` (or gives it a new token) and returns the token, shown only once."""
        if not name.strip() or len(name) > 64:
            raise StorageError("a submitter name must be 1-64 characters")
        token = secrets.token_urlsafe(32)
        with self.connect(write=True) as conn:
            conn.execute(
                "INSERT INTO submitters(name, token_hash, created_at) VALUES (?, ?, ?)"
                " ON CONFLICT(name) DO UPDATE SET token_hash = excluded.token_hash",
                (name.strip(), hash_token(token), time.time()),
            )
        return token

    def submitter_for_token(self, token: str) -> int | None:
        """Submitter id of a bearer token, or None."""
        with self.connect() as conn:
            row = conn.execute("SELECT id FROM submitters WHERE token_hash = ?", (hash_token(token),)).fetchone()
        return int(row["id"]) if row else None

    # -- submissions -----------------------------------------------------------------------------------------
    def add_submission(self, manifest: SubmissionManifest, archive: bytes, protocol: str,
                       submitter_id: int | None = None, claim: bool = False) -> int:  # fmt: skip
        """Stores a validated submission as ``queued``, or with ``claim`` as ``running`` and held by this process
        in the same statement (a CLI ``submit`` that evaluates it now: no server's worker can take it first);
        returns its id."""
        now = time.time()
        status, holder, heartbeat = ("running", claimant(), now) if claim else ("queued", "", None)
        with self.connect(write=True) as conn:
            cur = conn.execute(
                "INSERT INTO submissions(submitter_id, name, authors, contact, policy, observation, manifest, archive,"
                " archive_sha256, protocol, status, submitted_at, started_at, claimed_by, heartbeat_at)"
                " VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
                (submitter_id, manifest.name, json.dumps(list(manifest.authors)), manifest.contact, manifest.policy,
                 manifest.observation, json.dumps(manifest.as_dict()), archive, hashlib.sha256(archive).hexdigest(),
                 protocol, status, now, now if claim else None, holder, heartbeat),
            )  # fmt: skip
            return int(cur.lastrowid or 0)

    def claim_next(self, protocols: Sequence[str] | None = None) -> int | None:
        """Marks the oldest queued submission ``running`` and returns its id (atomic across processes); with
        ``protocols``, only one of those (a server without the operator secret leaves hidden protocols queued for
        one that has it)."""
        if protocols is None:
            return self._claim("(SELECT id FROM submissions WHERE status = 'queued' ORDER BY id LIMIT 1)", ())
        if not protocols:
            return None
        marks = ", ".join("?" * len(protocols))
        return self._claim(f"(SELECT id FROM submissions WHERE status = 'queued' AND protocol IN ({marks}) ORDER BY id"
                           " LIMIT 1)", tuple(protocols))  # fmt: skip

    def claim(self, submission_id: int) -> bool:
        """Marks submission ``submission_id`` ``running`` if it is still queued; whether this call claimed it (atomic
        across processes: of two callers, one gets True)."""
        return self._claim("?", (submission_id,)) is not None

    def _claim(self, which: str, params: tuple[Any, ...]) -> int | None:
        # The one statement that starts an evaluation: status, holder, lease and started_at change together.
        now = time.time()
        with self.connect(write=True) as conn:
            row = conn.execute(
                "UPDATE submissions SET status = 'running', started_at = ?, heartbeat_at = ?, claimed_by = ?"
                f" WHERE id = {which} AND status = 'queued' RETURNING id",
                (now, now, claimant(), *params),
            ).fetchone()
        return int(row["id"]) if row else None

    def heartbeat(self, submission_id: int) -> bool:
        """Renews this process's claim on a running submission; False if it no longer holds it."""
        with self.connect(write=True) as conn:
            return conn.execute(
                "UPDATE submissions SET heartbeat_at = ? WHERE id = ? AND status = 'running' AND claimed_by = ?",
                (time.time(), submission_id, claimant()),
            ).rowcount == 1

    def requeue_running(self) -> int:
        """Puts back in the queue the ``running`` submissions whose holder is gone (a process of this host that no
        longer exists, or a lease not renewed for :data:`LEASE_S`); live claims, such as a CLI ``submit`` still
        evaluating, are left alone. Returns how many were re-queued."""
        now = time.time()
        with self.connect(write=True) as conn:
            rows = conn.execute("SELECT id, claimed_by, heartbeat_at FROM submissions WHERE status = 'running'")
            gone = [r["id"] for r in rows if holder_gone(r["claimed_by"], r["heartbeat_at"], now)]
            conn.executemany(
                "UPDATE submissions SET status = 'queued', claimed_by = '', heartbeat_at = NULL"
                " WHERE id = ? AND status = 'running'",
                [(i,) for i in gone],
            )
        return len(gone)

    def archive(self, submission_id: int) -> tuple[bytes, dict[str, Any], str]:
        """(archive bytes, manifest dict, protocol) of a submission."""
        with self.connect() as conn:
            row = conn.execute("SELECT archive, manifest, protocol FROM submissions WHERE id = ?",
                               (submission_id,)).fetchone()  # fmt: skip
        if row is None:
            raise StorageError(f"no submission {submission_id}")
        return bytes(row["archive"]), json.loads(row["manifest"]), str(row["protocol"])

    def fail(self, submission_id: int, reason: str, holder: str | None = None) -> bool:
        """Marks a submission ``failed`` with its reason (never one already ``done``: a late duplicate evaluation
        cannot undo a finished one); with ``holder``, only while that :func:`~leaderboard.claims.claimant` still
        holds it running (a holder whose claim was re-queued and taken by another does not fail the other's
        evaluation). Whether it was marked."""
        query = "UPDATE submissions SET status = 'failed', reason = ?, finished_at = ? WHERE id = ?"
        query += " AND status != 'done'"
        params: tuple[Any, ...] = (reason[:4000], time.time(), submission_id)
        if holder is not None:
            query += " AND status = 'running' AND claimed_by = ?"
            params += (holder,)
        with self.connect(write=True) as conn:
            return conn.execute(query, params).rowcount == 1

    def finish(self, submission_id: int, evaluation: Mapping[str, Any], scenes: Sequence[Mapping[str, Any]],
               episodes: Sequence[Mapping[str, Any]]) -> int:  # fmt: skip
        """Stores an evaluation with its per-scene and per-episode rows and marks the submission ``done``; returns
        the evaluation id. A submission already evaluated keeps its first evaluation (that id is returned): a second
        evaluator that got it through an expired lease changes nothing."""
        with self.connect(write=True) as conn:
            first = conn.execute("SELECT id FROM evaluations WHERE submission_id = ?", (submission_id,)).fetchone()
            if first is not None:
                return int(first["id"])
            cur = conn.execute(
                "INSERT INTO evaluations(submission_id, protocol, protocol_spec, secret_fingerprint, sandbox,"
                " reference_scene, sr, spl, barn, collision_rate, mean_time_s, transferability, sr_per_tier, episodes,"
                " wall_s, created_at) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
                (submission_id, evaluation["protocol"], json.dumps(evaluation["protocol_spec"]),
                 evaluation["secret_fingerprint"], json.dumps(evaluation["sandbox"]), evaluation["reference_scene"],
                 *(_num(evaluation[k]) for k in _SCORES), json.dumps(evaluation["sr_per_tier"]),
                 int(evaluation["episodes"]), float(evaluation["wall_s"]), time.time()),
            )  # fmt: skip
            eid = int(cur.lastrowid or 0)
            conn.executemany(
                "INSERT INTO scene_results VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)",
                [(eid, s["scene"], s["tier"], _num(s["ss_global"]), int(s["episodes"]), _num(s["sr"]),
                  _num(s["spl"]), _num(s["barn"]), _num(s["collision_rate"])) for s in scenes],
            )  # fmt: skip
            conn.executemany(
                "INSERT INTO episode_results VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)",
                [(eid, r["scene"], int(r["episode"]), int(r["seed"]), r["outcome"], _num(r["time_s"]),
                  _num(r["path_length_m"]), _num(r["optimal_length_m"]), _num(r["spl"]), _num(r["barn_score"]),
                  _num(r["min_clearance_m"]), int(r["steps"]), str(r.get("error", ""))) for r in episodes],
            )  # fmt: skip
            conn.execute("UPDATE submissions SET status = 'done', reason = '', finished_at = ? WHERE id = ?",
                         (time.time(), submission_id))  # fmt: skip
        return eid

    # -- similarity cache -----------------------------------------------------------------------------------
    def cached_similarity(self, reference: str, scene: str, params: str) -> float | None:
        """A cached SS_global, or None."""
        with self.connect() as conn:
            row = conn.execute(
                "SELECT ss_global FROM similarity_cache WHERE reference = ? AND scene = ? AND params = ?",
                (reference, scene, params),
            ).fetchone()
        return float(row["ss_global"]) if row else None

    def cache_similarity(self, reference: str, scene: str, params: str, value: float) -> None:
        """Stores an SS_global value."""
        with self.connect(write=True) as conn:
            conn.execute(
                "INSERT OR REPLACE INTO similarity_cache VALUES (?, ?, ?, ?)", (reference, scene, params, value)
            )

    # -- reading -------------------------------------------------------------------------------------------------
    def submission(self, submission_id: int) -> dict[str, Any]:
        """A submission with its status, evaluation, per-scene and per-episode results (JSON-ready).

        Raises:
            StorageError: no such submission (also for an id no SQLite integer can hold).
        """
        if not (isinstance(submission_id, int) and 1 <= submission_id < 2**63):
            raise StorageError(f"no submission {submission_id!r}; ids are positive integers (see leaderboard list)")
        with self.connect() as conn:
            row = conn.execute(
                "SELECT s.id, s.name, s.authors, s.contact, s.policy, s.observation, s.protocol, s.status, s.reason,"
                " s.submitted_at, s.started_at, s.finished_at, s.archive_sha256, t.name AS submitter"
                " FROM submissions s LEFT JOIN submitters t ON t.id = s.submitter_id WHERE s.id = ?",
                (submission_id,),
            ).fetchone()
            if row is None:
                raise StorageError(f"no submission {submission_id}; `scenebench leaderboard list` shows the ids")
            out = dict(row)
            out["authors"] = json.loads(out["authors"])
            ev = conn.execute("SELECT * FROM evaluations WHERE submission_id = ?", (submission_id,)).fetchone()
            out["evaluation"] = None
            out["scenes"], out["episodes"] = [], []
            if ev is not None:
                evd = dict(ev)
                for key in ("protocol_spec", "sandbox", "sr_per_tier"):
                    evd[key] = json.loads(evd[key])
                for key in _SCORES:
                    evd[key] = _nan(evd[key])
                out["evaluation"] = evd
                out["scenes"] = [
                    {k: (_nan(v) if k in ("ss_global", "sr", "spl", "barn", "collision_rate") else v)
                     for k, v in dict(r).items() if k != "evaluation_id"}
                    for r in conn.execute("SELECT * FROM scene_results WHERE evaluation_id = ? ORDER BY rowid",
                                          (ev["id"],))
                ]  # fmt: skip
                out["episodes"] = [
                    {k: v for k, v in dict(r).items() if k != "evaluation_id"}
                    for r in conn.execute(
                        "SELECT * FROM episode_results WHERE evaluation_id = ? ORDER BY scene, episode", (ev["id"],)
                    )
                ]
        return out

    def submissions(self) -> list[dict[str, Any]]:
        """Every submission: id, name, protocol, status, reason, submitted_at (newest first)."""
        with self.connect() as conn:
            rows = conn.execute("SELECT id, name, protocol, status, reason, submitted_at FROM submissions"
                                " ORDER BY id DESC").fetchall()  # fmt: skip
        return [dict(r) for r in rows]

    def leaderboard(self, protocol: str | None = None) -> list[dict[str, Any]]:
        """Ranked ``done`` submissions (best first, :func:`metrics.leaderboard_scores.rank_key`), with rank (within
        the protocol), ``sr_low``/``sr_high`` (scene-bootstrap 95 % interval,
        :func:`~metrics.leaderboard_scores.sr_interval`) and ``isolation`` (:data:`leaderboard.sandbox.ISOLATIONS`:
        ``trusted-code`` means it ran without a sandbox)."""
        query = (
            "SELECT s.id, s.name, s.authors, s.protocol, s.submitted_at, e.id AS evaluation_id, e.sr, e.spl, e.barn,"
            " e.collision_rate,"
            " e.mean_time_s, e.transferability, e.sr_per_tier, e.episodes, e.secret_fingerprint, e.sandbox"
            " FROM submissions s"
            " JOIN evaluations e ON e.submission_id = s.id WHERE s.status = 'done'"
        )
        args: tuple[Any, ...] = ()
        if protocol:
            query += " AND s.protocol = ?"
            args = (protocol,)
        with self.connect() as conn:
            rows = [dict(r) for r in conn.execute(query, args)]
            scene_sr: dict[int, list[float]] = {}
            ids = [r["evaluation_id"] for r in rows]
            for start in range(0, len(ids), 500):  # only the boards shown; SQLite caps the parameters per statement
                chunk = ids[start : start + 500]
                for row in conn.execute(f"SELECT evaluation_id, sr FROM scene_results WHERE evaluation_id IN"
                                        f" ({', '.join('?' * len(chunk))}) ORDER BY evaluation_id, rowid", chunk):
                    scene_sr.setdefault(row["evaluation_id"], []).append(_nan(row["sr"]))  # fmt: skip
        for r in rows:
            r["sr_low"], r["sr_high"] = sr_interval(scene_sr.pop(r.pop("evaluation_id"), []))
            r["authors"] = json.loads(r["authors"])
            r["sr_per_tier"] = json.loads(r["sr_per_tier"])
            # how the policy was isolated; records from before isolations were named came from the root sandbox
            r["isolation"] = json.loads(r.pop("sandbox")).get("isolation", "root")
            for key in _SCORES:
                r[key] = _nan(r[key])
        rows.sort(key=lambda r: (r["protocol"], *rank_key(r, r["submitted_at"])))
        rank, last = 0, None
        for r in rows:
            rank = 1 if r["protocol"] != last else rank + 1
            last = r["protocol"]
            r["rank"] = rank
        return rows

    def export_json(self) -> str:
        """Every submission (without archives) with its evaluation and results, as one JSON document."""
        ids = [s["id"] for s in self.submissions()]
        doc = {"schema_version": SCHEMA_VERSION, "submissions": [self.submission(i) for i in sorted(ids)]}
        return to_json(doc)

    def export_csv(self, table: str = "leaderboard") -> str:
        """``leaderboard`` (one row per ranked submission) or ``episodes`` (one row per episode) as CSV."""
        buf = io.StringIO()
        if table == "leaderboard":
            cols = ["rank", "protocol", "id", "name", "authors", "sr", "spl", "barn", "collision_rate",
                    "mean_time_s", "transferability", "episodes", "submitted_at"]  # fmt: skip
            writer = csv.DictWriter(buf, cols, extrasaction="ignore", lineterminator="\n")
            writer.writeheader()
            for r in self.leaderboard():
                writer.writerow({**r, "authors": "; ".join(r["authors"])})
        elif table == "episodes":
            with self.connect() as conn:
                rows = conn.execute(
                    "SELECT e.submission_id, r.* FROM episode_results r JOIN evaluations e ON e.id = r.evaluation_id"
                    " ORDER BY e.submission_id, r.scene, r.episode"
                ).fetchall()
            cols = ["submission_id", "scene", "episode", "seed", "outcome", "time_s", "path_length_m",
                    "optimal_length_m", "spl", "barn_score", "min_clearance_m", "steps", "error"]  # fmt: skip
            writer = csv.DictWriter(buf, cols, extrasaction="ignore", lineterminator="\n")
            writer.writeheader()
            for r in rows:
                writer.writerow(dict(r))
        else:
            raise StorageError(f"unknown export table {table!r}; use leaderboard or episodes")
        return buf.getvalue()
