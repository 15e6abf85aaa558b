"""PyBullet world, robot, LiDAR, observations, policies, runner and episode logs.

Importing the package registers the Gymnasium id ``scenebench/Nav-v0`` (see :mod:`benchmark.env`).
"""

import gymnasium

from benchmark import _quiet_pybullet  # noqa: F401  - before any pybullet import: silences its banner

if "scenebench/Nav-v0" not in gymnasium.registry:
    gymnasium.register(id="scenebench/Nav-v0", entry_point="benchmark.env:NavEnv")
