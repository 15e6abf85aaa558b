"""A PyBullet world: one scene, one differential-drive robot, one LiDAR, in a client of its own.

Each :class:`World` connects its own PyBullet client (DIRECT unless ``gui=True``) and passes its id to every
call, never touching PyBullet's implicit global connection, so many worlds can live in one process.
"""

from __future__ import annotations

import contextlib
import hashlib
import math
import os
import stat
import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pybullet
import pybullet_data

from benchmark.errors import WorldError
from benchmark.lidar import Lidar, LidarConfig
from benchmark.robot import RobotPreset, get_robot, robot_urdf, unicycle_step
from scenegen.export import export_scene, load_scene
from scenegen.scene import Scene

__all__ = ["StepResult", "World"]


@dataclass(frozen=True)
class StepResult:
    """State after one control period.

    Attributes:
        pose: (x m, y m, yaw rad) of the robot in the world frame.
        velocity: (v m/s, w rad/s) actually applied at the end of the period (after acceleration limits).
        collided: True when the robot touched an obstacle during the period.
        time: Simulated time since reset, s.
    """

    pose: tuple[float, float, float]
    velocity: tuple[float, float]
    collided: bool
    time: float


def _robot_file(preset: RobotPreset) -> Path:
    """The preset's URDF in a per-user cache folder, reused by every world only while its bytes are the preset's.

    The file is checked, not trusted: another process could have planted one under the same name (a 3 m collision
    radius would make every episode a collision). A cache folder that is not this user's own, or that others may
    write to, is not used at all; the file then goes to a fresh private folder.
    """
    text = robot_urdf(preset)
    name = f"robot-{preset.name}-{hashlib.sha256(text.encode()).hexdigest()[:12]}.urdf"
    folder = Path(tempfile.gettempdir()) / f"scenebench-{os.getuid() if hasattr(os, 'getuid') else 'user'}"
    with contextlib.suppress(FileExistsError):
        folder.mkdir(mode=0o700)
    info = folder.lstat()
    if not stat.S_ISDIR(info.st_mode) or info.st_uid != os.getuid() or info.st_mode & 0o022:
        folder = Path(tempfile.mkdtemp(prefix="scenebench-robot-"))
    path = folder / name
    try:
        current = path.read_text() if path.is_file() and not path.is_symlink() else None
    except OSError:
        current = None
    if current != text:
        partial = path.with_suffix(f".{os.getpid()}.tmp")
        partial.write_text(text)
        partial.replace(path)
    return path


class World:
    """A scene loaded into PyBullet with a robot and its LiDAR.

    Args:
        scene: A scene folder (with ``scene.urdf``), a ``scene.json`` path, or a :class:`Scene` (exported to a
            temporary folder that lives as long as the world).
        robot: Robot preset name or :class:`RobotPreset`.
        lidar: LiDAR settings.
        control_period: Seconds per :meth:`step`.
        substeps: Integration and contact-check sub-steps per control period.
        gui: Open PyBullet's GUI instead of DIRECT.
        seed: Seed of the generator for sensor noise.
    """

    def __init__(
        self,
        scene: Scene | str | os.PathLike[str],
        robot: str | RobotPreset = "paper",
        lidar: LidarConfig | None = None,
        control_period: float = 0.1,
        substeps: int = 4,
        gui: bool = False,
        seed: int | None = None,
    ) -> None:
        if not control_period > 0 or not (isinstance(substeps, int) and substeps >= 1):
            raise WorldError(
                f"control_period {control_period!r} must be > 0 s and substeps {substeps!r} an integer >= 1"
            )
        self.robot = get_robot(robot)
        self.lidar_config = lidar or LidarConfig()
        self.control_period = float(control_period)
        self.substeps = substeps
        self.rng = np.random.default_rng(seed)
        self._tmp: tempfile.TemporaryDirectory[str] | None = None
        self.scene, scene_dir = self._resolve_scene(scene)
        self.client = pybullet.connect(pybullet.GUI if gui else pybullet.DIRECT)
        if self.client < 0:
            raise WorldError("PyBullet could not connect (GUI needs a display; use gui=False)")
        try:
            self.plane = pybullet.loadURDF(
                os.path.join(pybullet_data.getDataPath(), "plane.urdf"), physicsClientId=self.client
            )
            # Without URDF_USE_IMPLICIT_CYLINDER PyBullet turns URDF cylinders into convex hulls with a margin.
            self.scene_body = pybullet.loadURDF(
                str(scene_dir / "scene.urdf"),
                useFixedBase=True,
                flags=pybullet.URDF_USE_IMPLICIT_CYLINDER,
                physicsClientId=self.client,
            )
            robot_file = _robot_file(self.robot)
            self._z = self.robot.height / 2 + 1e-3  # floats 1 mm above the plane: no floor contact
            self.robot_body = pybullet.loadURDF(
                str(robot_file), [0, 0, self._z], flags=pybullet.URDF_USE_IMPLICIT_CYLINDER, physicsClientId=self.client
            )
            # A zero collision mask keeps the robot and the floor out of every LiDAR ray's broadphase (rays start
            # at the robot's centre, and testing 360 rays against its own cylinder tripled the scan time);
            # getClosestPoints on the (robot, scene) pair ignores masks, so contacts are still reported.
            for body in (self.robot_body, self.plane):
                pybullet.setCollisionFilterGroupMask(body, -1, 0, 0, physicsClientId=self.client)
        except pybullet.error as err:
            self.close()
            raise WorldError(f"PyBullet could not load scene {scene_dir} ({err}); re-export the scene") from None
        self.lidar = Lidar(self.lidar_config, self.client, scene=self.scene)
        self.pose = (0.0, 0.0, 0.0)
        self.velocity = (0.0, 0.0)
        self.time = 0.0

    def _resolve_scene(self, scene: Scene | str | os.PathLike[str]) -> tuple[Scene, Path]:
        if isinstance(scene, Scene):
            self._tmp = tempfile.TemporaryDirectory(prefix="scenebench-world-")
            return scene, export_scene(scene, Path(self._tmp.name) / "scene")
        path = Path(scene)
        folder = path if path.is_dir() else path.parent
        if not (folder / "scene.urdf").exists():
            raise WorldError(f"{str(folder)!r} has no scene.urdf; export the scene with `scenebench generate` first")
        return load_scene(folder), folder

    # -- lifecycle ---------------------------------------------------------------------------------------------
    def close(self) -> None:
        """Disconnects the client and removes temporary files; safe to call twice."""
        if getattr(self, "client", -1) >= 0:
            try:
                pybullet.disconnect(physicsClientId=self.client)
            except pybullet.error:
                pass
            self.client = -1
        if self._tmp is not None:
            self._tmp.cleanup()
            self._tmp = None

    def __enter__(self) -> World:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def __del__(self) -> None:
        if getattr(self, "client", -1) >= 0:
            self.close()

    # -- simulation --------------------------------------------------------------------------------------------
    def reset(self, pose: tuple[float, float, float]) -> None:
        """Places the robot at (x m, y m, yaw rad) at rest and sets the clock to 0."""
        x, y, yaw = (float(v) for v in pose)
        if not all(math.isfinite(v) for v in (x, y, yaw)):
            raise WorldError(f"reset pose {pose!r} must be finite (x m, y m, yaw rad)")
        if not (0 <= x <= self.scene.width_m and 0 <= y <= self.scene.height_m):
            raise WorldError(
                f"reset pose {pose!r} lies outside the {self.scene.width_m} x {self.scene.height_m} m scene"
            )
        self._place(x, y, yaw)
        self.velocity = (0.0, 0.0)
        self.time = 0.0

    def _place(self, x: float, y: float, yaw: float) -> None:
        self.pose = (x, y, yaw)
        orientation = (0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2))
        pybullet.resetBasePositionAndOrientation(
            self.robot_body, (x, y, self._z), orientation, physicsClientId=self.client
        )

    def in_contact(self) -> bool:
        """True when the robot touches or penetrates an obstacle (PyBullet closest points at distance <= 0)."""
        return bool(pybullet.getClosestPoints(self.robot_body, self.scene_body, 0.0, physicsClientId=self.client))

    def clearance(self, limit: float = 3.5) -> float:
        """Distance from the robot's surface to the nearest obstacle, m (``limit`` when none is closer)."""
        points = pybullet.getClosestPoints(self.robot_body, self.scene_body, limit, physicsClientId=self.client)
        return min((p[8] for p in points), default=limit)

    def step(self, v: float, w: float) -> StepResult:
        """Drives (v m/s, w rad/s) for one control period; see :mod:`benchmark.robot` for how.

        Stops at the first sub-step in contact, so the pose of a collision is where it happened.
        """
        dt = self.control_period / self.substeps
        x, y, yaw = self.pose
        cv, cw = self.velocity
        collided = False
        for _ in range(self.substeps):
            cv, cw = self._limited(cv, v, self.robot.accel_v, dt), self._limited(cw, w, self.robot.accel_w, dt)
            x, y, yaw = unicycle_step(x, y, yaw, cv, cw, dt)
            self._place(x, y, yaw)
            if self.in_contact():
                collided = True
                break
        self.velocity = (cv, cw)
        self.time = round(self.time + self.control_period, 9)
        return StepResult(self.pose, self.velocity, collided, self.time)

    @staticmethod
    def _limited(current: float, target: float, accel: float | None, dt: float) -> float:
        if accel is None:
            return target
        return current + max(-accel * dt, min(accel * dt, target - current))

    def scan(self) -> np.ndarray:
        """LiDAR ranges at the current pose: (beams,) float32, m; angles in ``self.lidar.angles``."""
        x, y, yaw = self.pose
        return self.lidar.scan(x, y, yaw, self.robot.lidar_height, self.rng)
