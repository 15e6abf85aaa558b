"""Defaults of the study commands (``similarity run``, ``similarity ss-train``, ``fit``), kept in a module light enough
for the command line to import at start-up: :mod:`benchmark.analysis`, which uses them, pulls in torch and PyBullet."""

from __future__ import annotations

__all__ = ["DEGENERATE_DEFAULT", "DEGENERATE_RULES", "SS_TRAIN_EPISODES", "SS_TRAIN_SEED"]

DEGENERATE_RULES = ("skip", "opencv")
DEGENERATE_DEFAULT = "skip"
"""SS_local leaves constant local maps out by default: under OpenCV's rule a constant template scores 1, so an empty
local map (nothing within range) would count as a perfect match and open scenes would look like the training scene
(paper12-v0 scene j: +0.205 under OpenCV's rule, -0.063 skipping its 221 empty maps of 493)."""
SS_TRAIN_EPISODES = 100
SS_TRAIN_SEED = 3000
"""Fresh validation episodes of the training scene for an agent's shipped SS_train (seed 3000: not the suite's
episodes and not the checkpoint selection's seeds 1000 and 2000)."""
