"""The PyBullet world against analytic answers: kinematics, LiDAR ranges in a box room, collisions, determinism."""

from __future__ import annotations

import math

import numpy as np
import pybullet
import pytest

from benchmark.errors import WorldError
from benchmark.lidar import LidarConfig
from benchmark.robot import unicycle_step
from benchmark.world import World
from scenegen.scene import Obstacle, Scene

ROOM = 4.0
WALL = 0.1


def box_room(size: float = ROOM, extra: tuple[Obstacle, ...] = (), h: float = 0.5) -> Scene:
    """A square room of ``size`` m with 0.1 m walls ``h`` m high on its edges: free interior [0.1, size - 0.1]^2."""
    walls = (
        Obstacle.box((size / 2, WALL / 2), (size, WALL), height=h, kind="wall"),
        Obstacle.box((size / 2, size - WALL / 2), (size, WALL), height=h, kind="wall"),
        Obstacle.box((WALL / 2, size / 2), (WALL, size - 2 * WALL), height=h, kind="wall"),
        Obstacle.box((size - WALL / 2, size / 2), (WALL, size - 2 * WALL), height=h, kind="wall"),
    )
    return Scene("room", walls + extra, width_m=size, height_m=size)


def analytic_ranges(
    x: float, y: float, yaw: float, angles: np.ndarray, lo: float, hi: float, rmax: float
) -> np.ndarray:
    """Distance from (x, y) along each beam to the inside of the square [lo, hi]^2, capped at ``rmax``."""
    out = []
    for a in angles.astype(np.float64):
        c, s = math.cos(yaw + a), math.sin(yaw + a)
        ts = []
        if abs(c) > 1e-12:
            ts.append(((hi if c > 0 else lo) - x) / c)
        if abs(s) > 1e-12:
            ts.append(((hi if s > 0 else lo) - y) / s)
        out.append(min(min(t for t in ts if t > 0), rmax))
    return np.array(out)


@pytest.fixture(scope="module")
def room_world():
    with World(box_room()) as world:
        yield world


def test_driving_straight_one_second_moves_fifteen_centimetres(room_world: World) -> None:
    room_world.reset((1.0, 2.0, 0.0))
    for _ in range(10):
        result = room_world.step(0.15, 0.0)
    x, y, _ = result.pose
    assert math.hypot(x - 1.0, y - 2.0) == pytest.approx(0.15, abs=0.01)
    assert result.time == pytest.approx(1.0)
    assert not result.collided


def test_turning_one_second_at_one_rad_per_second_turns_one_radian(room_world: World) -> None:
    room_world.reset((2.0, 2.0, 0.5))
    for _ in range(10):
        result = room_world.step(0.0, 1.0)
    assert result.pose[2] - 0.5 == pytest.approx(1.0, abs=0.02)
    assert result.pose[:2] == pytest.approx((2.0, 2.0), abs=1e-9)


def test_unicycle_arc_matches_the_closed_form_circle() -> None:
    # Driving v = 0.2, w = 0.5 for a quarter turn traces a quarter circle of radius 0.4 m.
    x, y, yaw = 0.0, 0.0, 0.0
    for _ in range(100):
        x, y, yaw = unicycle_step(x, y, yaw, 0.2, 0.5, math.pi / 100)
    assert (x, y, yaw) == pytest.approx((0.4, 0.4, math.pi / 2), abs=1e-9)


@pytest.mark.parametrize(
    ("beams", "fov"), [(360, 360.0), (60, 360.0), (30, 360.0), (181, 180.0), (271, 270.0), (30, 180.0)]
)
def test_lidar_ranges_in_a_box_room_equal_the_analytic_distances(beams: int, fov: float) -> None:
    cfg = LidarConfig(beams=beams, fov_deg=fov)
    pose = (1.3, 2.4, 0.7)
    with World(box_room(), lidar=cfg) as world:
        world.reset(pose)
        ranges = world.scan()
    angles = cfg.angles()
    assert ranges.shape == (beams,) and ranges.dtype == np.float32
    expected = analytic_ranges(*pose, angles, WALL, ROOM - WALL, cfg.range_max)
    np.testing.assert_allclose(ranges, expected, atol=0.01)


def test_lidar_angles_are_counter_clockwise_from_forward() -> None:
    cfg = LidarConfig(beams=4)
    np.testing.assert_allclose(cfg.angles(), [0.0, math.pi / 2, math.pi, -math.pi / 2], atol=1e-6)
    assert LidarConfig(beams=3, fov_deg=180).angles() == pytest.approx([-math.pi / 2, 0.0, math.pi / 2])
    # In a room with the wall 0.5 m to the robot's left (+90 deg beam) and far elsewhere:
    with World(box_room(8.0), lidar=cfg) as world:
        world.reset((4.0, 8.0 - WALL - 0.5, 0.0))
        ranges = world.scan()
    assert ranges[1] == pytest.approx(0.5, abs=0.01)
    assert ranges[0] == pytest.approx(3.5)  # no return within range_max reports range_max


def test_lidar_noise_is_seeded_and_spares_beams_without_return() -> None:
    cfg = LidarConfig(beams=90, noise_std=0.02)
    scans = []
    for _ in range(2):
        with World(box_room(8.0), lidar=cfg, seed=7) as world:
            world.reset((2.0, 2.0, 0.0))
            scans.append(world.scan())
    np.testing.assert_array_equal(scans[0], scans[1])
    with World(box_room(8.0), lidar=LidarConfig(beams=90), seed=7) as world:
        world.reset((2.0, 2.0, 0.0))
        clean = world.scan()
    hit = clean < 3.5
    assert np.any(scans[0][hit] != clean[hit])
    np.testing.assert_array_equal(scans[0][~hit], clean[~hit])


def test_driving_into_a_wall_ends_in_collision(room_world: World) -> None:
    room_world.reset((2.0, 2.0, 0.0))
    collided_at = None
    for step in range(200):
        if room_world.step(0.25, 0.0).collided:
            collided_at = step
            break
    assert collided_at is not None
    # The robot's edge reaches the wall at x = ROOM - WALL: centre at ROOM - WALL - radius.
    assert room_world.pose[0] == pytest.approx(ROOM - WALL - 0.15, abs=0.25 * 0.1 / 4 + 1e-6)


def test_driving_in_free_space_never_collides(room_world: World) -> None:
    room_world.reset((2.0, 2.0, 0.0))
    for _ in range(300):  # circles of radius 0.5 m around (2, 2.5) stay 1 m from every wall
        assert not room_world.step(0.25, 0.5).collided


def test_same_start_and_actions_give_bit_identical_trajectories() -> None:
    rng = np.random.default_rng(3)
    actions = rng.uniform([0.0, -1.0], [0.25, 1.0], size=(200, 2))
    runs = []
    for _ in range(2):
        with World(box_room(), seed=1, lidar=LidarConfig(noise_std=0.01)) as world:
            world.reset((2.0, 2.0, 0.3))
            runs.append([(world.step(*a).pose, world.scan().tobytes()) for a in actions])
    assert runs[0] == runs[1]


def test_each_world_owns_its_client() -> None:
    with World(box_room()) as a, World(box_room()) as b:
        assert a.client != b.client
        a.reset((1.0, 1.0, 0.0))
        b.reset((3.0, 3.0, 0.0))
        assert pybullet.getBasePositionAndOrientation(a.robot_body, physicsClientId=a.client)[0][:2] == (1.0, 1.0)
    assert not pybullet.isConnected(a.client if a.client >= 0 else 0) or a.client == -1


def test_clearance_is_the_distance_to_the_nearest_wall(room_world: World) -> None:
    room_world.reset((1.0, 2.0, 0.0))
    # Bullet keeps a 1 mm collision margin around convex shapes, hence the 2 mm tolerance.
    assert room_world.clearance() == pytest.approx(1.0 - WALL - 0.15, abs=2e-3)


def test_bad_settings_raise_world_errors() -> None:
    with pytest.raises(WorldError, match="beams"):
        LidarConfig(beams=0)
    with pytest.raises(WorldError, match="robot preset"):
        World(box_room(), robot="roomba")
    with World(box_room()) as world, pytest.raises(WorldError, match="outside"):
        world.reset((9.0, 1.0, 0.0))


def test_a_planted_robot_file_is_replaced_and_a_foreign_cache_folder_is_not_used(tmp_path, monkeypatch) -> None:
    import os

    from benchmark.robot import get_robot, robot_urdf
    from benchmark.world import _robot_file

    monkeypatch.setattr("tempfile.tempdir", str(tmp_path))
    preset = get_robot("paper")
    path = _robot_file(preset)
    planted = robot_urdf(preset).replace('radius="0.15"', 'radius="3.0"')
    assert planted != robot_urdf(preset)
    path.write_text(planted)  # what a hostile process left under the cached name
    assert _robot_file(preset) == path and path.read_text() == robot_urdf(preset)
    if os.geteuid() == 0:  # a cache folder made by another user is never trusted
        foreign = tmp_path / "other"
        foreign.mkdir()
        (path.parent).rename(foreign / "moved")
        path.parent.mkdir(mode=0o700)
        os.chown(path.parent, 12345, 12345)
        fresh = _robot_file(preset)
        assert fresh.parent != path.parent and fresh.read_text() == robot_urdf(preset)
