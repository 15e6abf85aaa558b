"""Submissions, sandboxed evaluation, storage, scoring and the web leaderboard.

The public API, imported on first use (:mod:`metrics.exports`).
"""

from metrics.exports import lazy_exports

_API = {
    "Store": "leaderboard.storage",
    **dict.fromkeys(("PROTOCOLS", "Protocol", "get_protocol"), "leaderboard.protocol"),
    **dict.fromkeys(("SubmissionManifest", "pack_folder", "read_submission"), "leaderboard.submission"),
    "evaluate_submission": "leaderboard.scoring",
    "submit": "leaderboard.service",
}
__all__ = sorted(_API)
__getattr__, __dir__ = lazy_exports(__name__, _API)
