"""Differential-drive robot presets, the robot's URDF, and how (v, w) commands become motion.

How commands become motion, and why: each control period (0.1 s) is split into ``substeps``; in each the
commanded (v, w), limited by the preset's acceleration limits when it has them, moves the base along the exact
unicycle arc, and the pose is written to PyBullet with ``resetBasePositionAndOrientation``; PyBullet then reports
contacts between the robot's disc and the scene. The paper's robot tracks velocity commands (a Gazebo
differential-drive plugin); wheel motors with friction would add slip and tuning that no result depends on, cost
solver iterations on every step, and make "drive 1 s at 0.15 m/s" only approximately 0.15 m. Exact kinematics
keep trajectories bit-identical for the same start and actions and make the known-answer tests exact.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from benchmark.errors import WorldError
from scenegen.importers.barn import BARN_ROBOT_RADIUS
from scenegen.navigability import ROBOT_RADIUS

__all__ = ["ROBOTS", "RobotPreset", "get_robot", "robot_urdf", "unicycle_step"]


@dataclass(frozen=True)
class RobotPreset:
    """A disc-shaped differential-drive robot.

    Attributes:
        name: Preset name.
        radius: Footprint radius, m.
        height: Body height, m (the LiDAR sits at ``lidar_height``, below the obstacles' tops).
        lidar_height: Height of the LiDAR's scan plane above the floor, m.
        v_max: Largest forward speed, m/s.
        w_max: Largest turn rate, rad/s.
        accel_v: Linear acceleration limit, m/s^2, or None for instantaneous velocity tracking (the paper).
        accel_w: Angular acceleration limit, rad/s^2, or None.
    """

    name: str
    radius: float = ROBOT_RADIUS
    height: float = 0.2
    lidar_height: float = 0.15
    v_max: float = 0.25
    w_max: float = 1.0
    accel_v: float | None = None
    accel_w: float | None = None


ROBOTS: dict[str, RobotPreset] = {
    # The paper's robot (Sec. IV, Table I): DQN drives at 0.15 m/s, TD3 up to 0.25 m/s, |w| <= 1 rad/s.
    "paper": RobotPreset("paper"),
    # TurtleBot 4: 0.17 m radius, 0.31 m/s, 1.90 rad/s (DESIGN.md section 3).
    "turtlebot4": RobotPreset(
        "turtlebot4", radius=0.17, height=0.35, lidar_height=0.2, v_max=0.31, w_max=1.90, accel_v=1.0, accel_w=4.0
    ),
    # A Clearpath Jackal as BARN runs it: a disc of half its 0.430 m width (scenegen.importers.barn explains why),
    # up to 2 m/s and 3.14 rad/s (the BARN Challenge's learning environments), velocity tracking as the paper's.
    "jackal": RobotPreset("jackal", radius=BARN_ROBOT_RADIUS, height=0.25, lidar_height=0.2, v_max=2.0, w_max=3.14),
}


def get_robot(robot: str | RobotPreset) -> RobotPreset:
    """A preset by name (``paper``, ``turtlebot4``, ``jackal``) or the preset itself."""
    if isinstance(robot, RobotPreset):
        return robot
    if robot not in ROBOTS:
        raise WorldError(f"unknown robot preset {robot!r}; use one of {sorted(ROBOTS)} or pass a RobotPreset")
    return ROBOTS[robot]


def robot_urdf(preset: RobotPreset) -> str:
    """URDF text of the robot: one cylinder link of the preset's radius and height, origin at its centre."""
    r, h = repr(preset.radius), repr(preset.height)
    return (
        '<?xml version="1.0"?>\n'
        f'<robot name="scenebench_{preset.name}">\n'
        '  <link name="base_link">\n'
        '    <inertial><mass value="1.0"/>'
        '<inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial>\n'
        f'    <visual><geometry><cylinder radius="{r}" length="{h}"/></geometry>'
        '<material name="robot"><color rgba="0.1 0.3 0.9 1"/></material></visual>\n'
        f'    <collision><geometry><cylinder radius="{r}" length="{h}"/></geometry></collision>\n'
        "  </link>\n</robot>\n"
    )


def unicycle_step(x: float, y: float, yaw: float, v: float, w: float, dt: float) -> tuple[float, float, float]:
    """Pose after driving (v m/s, w rad/s) for ``dt`` s along the exact arc; yaw wrapped to (-pi, pi]."""
    if abs(w) < 1e-9:
        x, y = x + v * dt * math.cos(yaw), y + v * dt * math.sin(yaw)
    else:
        radius = v / w
        x = x + radius * (math.sin(yaw + w * dt) - math.sin(yaw))
        y = y - radius * (math.cos(yaw + w * dt) - math.cos(yaw))
    return x, y, wrap_angle(yaw + w * dt)


def wrap_angle(angle: float) -> float:
    """Angle wrapped to (-pi, pi], rad."""
    wrapped = math.remainder(angle, 2 * math.pi)
    return math.pi if wrapped == -math.pi else wrapped
