"""The leaderboard database's schema: SQLite STRICT tables, versioned by ``PRAGMA user_version`` and brought up to
date by :meth:`leaderboard.storage.Store.migrate` (migration i takes version i to i + 1; applied ones never change)."""

from __future__ import annotations

__all__ = ["MIGRATIONS", "SCHEMA_VERSION", "STATUSES"]

STATUSES = ("queued", "running", "done", "failed")
MIGRATIONS: tuple[str, ...] = (
    """
    CREATE TABLE submitters(
        id INTEGER PRIMARY KEY, name TEXT NOT NULL UNIQUE, token_hash TEXT NOT NULL UNIQUE, created_at REAL NOT NULL
    ) STRICT;
    CREATE TABLE submissions(
        id INTEGER PRIMARY KEY,
        submitter_id INTEGER REFERENCES submitters(id),
        name TEXT NOT NULL, authors TEXT NOT NULL, contact TEXT NOT NULL, policy TEXT NOT NULL,
        observation TEXT NOT NULL, manifest TEXT NOT NULL, archive BLOB NOT NULL, archive_sha256 TEXT NOT NULL,
        protocol TEXT NOT NULL,
        status TEXT NOT NULL CHECK (status IN ('queued', 'running', 'done', 'failed')),
        reason TEXT NOT NULL DEFAULT '',
        submitted_at REAL NOT NULL, started_at REAL, finished_at REAL
    ) STRICT;
    CREATE INDEX submissions_status ON submissions(status, id);
    CREATE TABLE evaluations(
        id INTEGER PRIMARY KEY,
        submission_id INTEGER NOT NULL UNIQUE REFERENCES submissions(id) ON DELETE CASCADE,
        protocol TEXT NOT NULL, protocol_spec TEXT NOT NULL, secret_fingerprint TEXT NOT NULL,
        sandbox TEXT NOT NULL, reference_scene TEXT NOT NULL,
        sr REAL, spl REAL, barn REAL, collision_rate REAL, mean_time_s REAL, transferability REAL,
        sr_per_tier TEXT NOT NULL, episodes INTEGER NOT NULL, wall_s REAL NOT NULL, created_at REAL NOT NULL
    ) STRICT;
    CREATE TABLE scene_results(
        evaluation_id INTEGER NOT NULL REFERENCES evaluations(id) ON DELETE CASCADE,
        scene TEXT NOT NULL, tier TEXT NOT NULL, ss_global REAL, episodes INTEGER NOT NULL,
        sr REAL, spl REAL, barn REAL, collision_rate REAL,
        PRIMARY KEY (evaluation_id, scene)
    ) STRICT;
    CREATE TABLE episode_results(
        evaluation_id INTEGER NOT NULL REFERENCES evaluations(id) ON DELETE CASCADE,
        scene TEXT NOT NULL, episode INTEGER NOT NULL, seed INTEGER NOT NULL, outcome TEXT NOT NULL,
        time_s REAL, path_length_m REAL, optimal_length_m REAL, spl REAL, barn_score REAL, min_clearance_m REAL,
        steps INTEGER NOT NULL, error TEXT NOT NULL DEFAULT '',
        PRIMARY KEY (evaluation_id, scene, episode)
    ) STRICT;
    CREATE TABLE similarity_cache(
        reference TEXT NOT NULL, scene TEXT NOT NULL, params TEXT NOT NULL, ss_global REAL NOT NULL,
        PRIMARY KEY (reference, scene, params)
    ) STRICT;
    """,
    # 2: claims name their holder (host:pid) and hold a lease renewed while the evaluation runs, so a second
    # process (a server started while a CLI submit evaluates) re-queues only claims whose holder is gone.
    """
    ALTER TABLE submissions ADD COLUMN claimed_by TEXT NOT NULL DEFAULT '';
    ALTER TABLE submissions ADD COLUMN heartbeat_at REAL;
    """,
)
"""Migration i brings the schema from version i to i + 1."""
SCHEMA_VERSION = len(MIGRATIONS)
