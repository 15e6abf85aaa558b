"""Submissions, sandboxed evaluation, storage, scoring and the web leaderboard."""
