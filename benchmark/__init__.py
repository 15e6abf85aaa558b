"""PyBullet world, robot, LiDAR, observations, policies, runner and episode logs.

Importing the package registers the Gymnasium id ``scenebench/Nav-v0`` (see :mod:`benchmark.env`).
"""

import gymnasium

if "scenebench/Nav-v0" not in gymnasium.registry:
    gymnasium.register(id="scenebench/Nav-v0", entry_point="benchmark.env:NavEnv")
