"""PyBullet world, robot, LiDAR, observations, policies, runner and episode logs."""
