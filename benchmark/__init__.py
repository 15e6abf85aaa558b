"""PyBullet world, robot, LiDAR, observations, policies, runner and episode logs.

Importing the package registers the Gymnasium id ``scenebench/Nav-v0`` (see :mod:`benchmark.env`). The public API
is imported on first use (:mod:`metrics.exports`).
"""

import gymnasium

from benchmark import _quiet_pybullet  # noqa: F401  - before any pybullet import: silences its banner
from metrics.exports import lazy_exports

_API = {
    **dict.fromkeys(("NavEnv", "RewardConfig"), "benchmark.env"),
    **dict.fromkeys(("RunConfig", "run"), "benchmark.runner"),
    **dict.fromkeys(("EpisodeInfo", "ObservationSpec", "Policy", "load_policy", "policy_ids", "register_policy"),
                    "benchmark.policies"),
    **dict.fromkeys(("EpisodeLog", "EpisodeLogger", "read_episode"), "benchmark.log"),
    **dict.fromkeys(("complexity_for_run", "fit_runs", "similarity_for_run"), "benchmark.analysis"),
    "BenchmarkError": "benchmark.errors",
}
__all__ = sorted(_API)
__getattr__, __dir__ = lazy_exports(__name__, _API)

if "scenebench/Nav-v0" not in gymnasium.registry:
    # 2,000 steps = DESIGN.md's 200 s at 0.1 s per step; the env also truncates at its own protocol's time limit.
    gymnasium.register(id="scenebench/Nav-v0", entry_point="benchmark.env:NavEnv", max_episode_steps=2000)
