"""Tests of the leaderboard package."""
