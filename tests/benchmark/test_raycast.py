"""The exact 2D LiDAR backend (benchmark.raycast) against PyBullet's rayTestBatch, shapely and closed forms.

PyBullet computes in double precision, not float32, but its ray test against convex shapes (btSubsimplexConvexCast,
with the 1 mm collision margin its URDF importer gives every shape) may stop up to that margin in front of a box or
cylinder, and rounds box corners by up to 0.3 mm; polygons are static triangle meshes (scenegen marks their
<collision> elements concave), exact but for float32 STL vertices (GROW_POLYGON also covered the convex hull grown
by the margin that PyBullet built while the URDF put the attribute on <link>, where PyBullet ignores it). A fixed
bound on |pybullet - exact| is therefore wrong both ways: it is ~1e-7 m on most beams, up to 1 mm / cos(incidence)
on oblique hits, and up to the whole range on beams that graze a corner or a circle. The comparison is a sandwich
instead (test_pybullet_ranges_lie_between_grown_and_shrunk_exact_ranges): every PyBullet range lies between the exact
range to the obstacles grown by GROW (GROW_POLYGON for polygons) and to them shrunk by SHRINK, give or take TOL.
"""

from __future__ import annotations

import dataclasses
import math
import pickle
import tempfile
import zlib
from collections.abc import Iterator, Sequence
from pathlib import Path

import numpy as np
import pytest
import shapely
from shapely.ops import nearest_points

from benchmark.errors import WorldError
from benchmark.lidar import LIDAR_BACKENDS, Lidar, LidarConfig
from benchmark.raycast import SceneRaycaster
from benchmark.world import World
from scenegen.export import export_scene, load_scene
from scenegen.families import family_ids, generate_scene
from scenegen.scene import CIRCLE_KINDS, RECT_KINDS, Obstacle, Scene
from tests.benchmark.test_world import box_room

PAPER12 = Path(__file__).resolve().parents[2] / "data" / "suites" / "paper12-v0" / "scenes"
Z = 0.15  # the paper robot's LiDAR height
R_MAX = 3.5
# Measured on 8 families x 2 seeds and the 12 paper12 scenes (80 poses each): a grow of 1.0 mm (2.0 mm for polygons)
# and a shrink of 0.3 mm already hold every beam; the constants keep a margin.
GROW = 1.1e-3
GROW_POLYGON = 2.1e-3
SHRINK = 0.5e-3
TOL = 1e-5  # float error: PyBullet's answers on well-conditioned beams, the URDF's 1 um rounding, float32 STL meshes


# -- helpers ---------------------------------------------------------------------------------------------------
def room(size: float = 10.0, extra: Sequence[Obstacle] = (), h: float = 0.5) -> Scene:
    """A square room with 0.1 m walls on its edges, plus ``extra``."""
    return box_room(size, tuple(extra), h)


def resized(obstacles: Sequence[Obstacle], eps: float, eps_polygon: float | None = None) -> list[Obstacle]:
    """Obstacles grown (eps > 0) or shrunk (eps < 0) by eps m, with sharp (mitred) corners."""
    out = []
    for o in obstacles:
        if o.kind in RECT_KINDS:
            out.append(Obstacle.box(o.center, (o.size[0] + 2 * eps, o.size[1] + 2 * eps), o.yaw, o.height, o.kind))
        elif o.kind in CIRCLE_KINDS:
            out.append(Obstacle.cylinder(o.center, o.radius + eps, o.height, o.kind))
        else:
            grown = o.geometry.buffer(eps if eps_polygon is None else eps_polygon, join_style="mitre")
            out.append(Obstacle.polygon(list(grown.exterior.coords)[:-1], o.height))
    return out


def poses(scene: Scene, n: int, rng: np.random.Generator, radius: float = 0.15, touching: bool = False) -> list:
    """Random (x, y, yaw) with a disc of ``radius`` free (or, ``touching``, exactly touching an obstacle)."""
    footprint = scene.footprint
    out: list[tuple[float, float, float]] = []
    while len(out) < n:
        p = shapely.Point(rng.uniform(0, scene.width_m), rng.uniform(0, scene.height_m))
        d = footprint.distance(p)
        if d <= 1e-3 or (not touching and d < radius):
            continue
        x, y = p.x, p.y
        if touching:
            q = nearest_points(footprint, p)[0]
            x, y = q.x + radius * (p.x - q.x) / d, q.y + radius * (p.y - q.y) / d
            if footprint.distance(shapely.Point(x, y)) < radius - 1e-9:
                continue
        if 0 < x < scene.width_m and 0 < y < scene.height_m:
            out.append((x, y, float(rng.uniform(-math.pi, math.pi))))
    return out


def lidars(world: World, **config) -> tuple[Lidar, Lidar]:
    """(geometry, pybullet) LiDARs of one world."""
    return tuple(Lidar(LidarConfig(backend=b, **config), world.client, scene=world.scene) for b in LIDAR_BACKENDS)


@pytest.fixture(scope="module")
def tmp_folder() -> Iterator[Path]:
    with tempfile.TemporaryDirectory(prefix="scenebench-raycast-") as tmp:
        yield Path(tmp)


def scenes_under_test() -> list:
    cases = [pytest.param(("family", f, s), id=f"{f}-s{s}") for f in family_ids() for s in (0, 1)]
    cases += [
        pytest.param(("paper12", p.name, 0), id=f"paper12-{p.name}") for p in sorted(PAPER12.iterdir()) if p.is_dir()
    ]
    return cases


# -- PyBullet as the reference ------------------------------------------------------------------------------------
@pytest.mark.parametrize("case", scenes_under_test())
def test_pybullet_ranges_lie_between_grown_and_shrunk_exact_ranges(case: tuple[str, str, int]) -> None:
    kind, name, seed = case
    scene = generate_scene(name, seed=seed) if kind == "family" else load_scene(PAPER12 / name)
    grown = SceneRaycaster(resized(scene.obstacles, GROW, GROW_POLYGON), Z)
    shrunk = SceneRaycaster(resized(scene.obstacles, -SHRINK), Z)
    rng = np.random.default_rng(zlib.crc32(f"{name}-{seed}".encode()))
    diffs, agree, total = [], 0, 0
    with World(scene, lidar=LidarConfig(backend="pybullet")) as world:
        geometry, bullet = lidars(world)
        assert world.robot.lidar_height == Z
        for touching in (False, True):
            for x, y, yaw in poses(scene, 40, rng, world.robot.radius, touching):
                ref = bullet.scan(x, y, yaw, Z).astype(np.float64)
                got = geometry.scan(x, y, yaw, Z).astype(np.float64)
                exact = geometry.raycaster(Z).cast(x, y, geometry._cos, geometry._sin, R_MAX, yaw=yaw)
                np.testing.assert_allclose(got, exact, rtol=0, atol=5e-7)  # scan() only rounds to float32
                lo = grown.cast(x, y, geometry._cos, geometry._sin, R_MAX, yaw=yaw)
                hi = shrunk.cast(x, y, geometry._cos, geometry._sin, R_MAX, yaw=yaw)
                bad = np.flatnonzero((ref < lo - TOL) | (ref > hi + TOL))
                assert bad.size == 0, (
                    f"pose {(x, y, yaw)} beam {bad[0]}: pybullet {ref[bad[0]]:.7f} m outside"
                    f" [{lo[bad[0]]:.7f}, {hi[bad[0]]:.7f}] (exact {exact[bad[0]]:.7f})"
                )
                diffs.append(np.abs(ref - exact))
                agree += int(np.sum((ref < R_MAX) == (exact < R_MAX)))
                total += len(ref)
    diffs = np.concatenate(diffs)
    # Half the beams or more agree to float error (boxes and walls mostly do; cylinders and polygon hulls are up to
    # the margins off); beyond 2.5 mm are oblique hits on cylinders and hulls, and beams grazing a corner or circle.
    assert np.median(diffs) <= TOL
    assert np.mean(diffs <= 2.5e-3) >= 0.98
    assert agree / total >= 0.99


def test_concave_polygon_against_pybullet_triangle_mesh(tmp_folder: Path) -> None:
    # A U opening to -x: the notch (6..8) x (1.5..2.5) is free space that a convex hull would fill.
    u_shape = Obstacle.polygon([(6, 1), (9, 1), (9, 3), (6, 3), (6, 2.5), (8, 2.5), (8, 1.5), (6, 1.5)])
    scene = room(extra=(u_shape, Obstacle.polygon([(2, 6), (4, 6), (3, 8)])))
    folder = export_scene(scene, tmp_folder / "concave")  # concave="yes" on each polygon <collision>
    rng = np.random.default_rng(5)
    with World(folder, lidar=LidarConfig(backend="pybullet")) as world:
        geometry, bullet = lidars(world)
        assert geometry.scan(5.0, 2.0, 0.0, Z)[0] == pytest.approx(3.0, abs=1e-6)  # to the notch's end at x = 8
        assert bullet.scan(5.0, 2.0, 0.0, Z)[0] == pytest.approx(3.0, abs=TOL)
        for x, y, yaw in [(7.0, 2.0, 0.3), (5.5, 2.2, -0.1), *poses(scene, 40, rng)]:
            diff = np.abs(bullet.scan(x, y, yaw, Z) - geometry.scan(x, y, yaw, Z))
            # A triangle mesh has no margin: exact but for float32 STL vertices, and beams grazing a vertex.
            assert np.mean(diff <= TOL) >= 0.99


# -- shapely as the reference ------------------------------------------------------------------------------------
@pytest.mark.parametrize("family", ["mixed-v0", "cellular-v0", "small-obstacles-v0", "rooms-v0"])
def test_free_poses_match_a_shapely_reference_to_float_error(family: str) -> None:
    # Independent of PyBullet and of the raycaster's algebra and culling: each beam as a shapely segment cut with
    # the boundary of the union of the polygonal obstacles, and the textbook ray-circle root for the circles.
    scene = generate_scene(family, seed=3)
    raycaster = SceneRaycaster(scene, Z)
    polygonal = shapely.union_all([o.geometry for o in scene.obstacles if o.kind not in CIRCLE_KINDS]).boundary
    circles = np.array([(*o.center, o.radius) for o in scene.obstacles if o.kind in CIRCLE_KINDS]).reshape(-1, 3)
    angles = LidarConfig().angles().astype(np.float64)
    for x, y, yaw in poses(scene, 8, np.random.default_rng(3)):
        d = np.stack([np.cos(yaw + angles), np.sin(yaw + angles)], 1)
        rays = shapely.linestrings(np.stack([np.tile([x, y], (len(d), 1)), [x, y] + R_MAX * d], 1))
        expected = shapely.distance(shapely.Point(x, y), shapely.intersection(rays, polygonal))
        expected = np.where(np.isnan(expected), R_MAX, expected)
        for cx, cy, r in circles:
            b = d @ [x - cx, y - cy]
            disc = b * b - ((x - cx) ** 2 + (y - cy) ** 2 - r * r)
            with np.errstate(invalid="ignore"):
                t = np.where(disc >= 0, -b - np.sqrt(disc), np.inf)
            expected = np.minimum(expected, np.where(t >= 0, t, np.inf))
        got = raycaster.cast(x, y, np.cos(angles), np.sin(angles), R_MAX, yaw=yaw)
        np.testing.assert_allclose(got, np.minimum(expected, R_MAX), rtol=0, atol=1e-9)


# -- closed forms -------------------------------------------------------------------------------------------------
def test_a_box_and_a_cylinder_at_known_distances_give_the_exact_range() -> None:
    box = Obstacle.box((6.0, 5.0), (1.0, 2.0), 0.0)  # near face at x = 5.5
    cylinder = Obstacle.cylinder((5.0, 8.0), 0.4)  # near point at y = 7.6
    scene = room(extra=(box, cylinder))
    raycaster = SceneRaycaster(scene, Z)
    cos, sin = np.array([1.0, 0.0, -1.0]), np.array([0.0, 1.0, 0.0])
    ranges = raycaster.cast(3.0, 5.0, cos, sin, 10.0)
    assert ranges == pytest.approx([2.5, 4.9, 2.9], abs=1e-12)  # box face, north wall (y = 9.9), west wall
    assert raycaster.cast(5.0, 5.5, [0.0], [1.0], R_MAX)[0] == pytest.approx(2.1, abs=1e-12)  # cylinder
    # A beam at 80 degrees into the cylinder, off its centre: the distance to the circle, in closed form.
    a = math.radians(80)
    ox, oy = 4.8, 5.0
    fx, fy = ox - 5.0, oy - 8.0
    b = math.cos(a) * fx + math.sin(a) * fy
    expected = -b - math.sqrt(b * b - (fx * fx + fy * fy - 0.16))
    assert raycaster.cast(ox, oy, [math.cos(a)], [math.sin(a)], R_MAX)[0] == pytest.approx(expected, abs=1e-12)
    # A rotated box: yaw pi/4, a diamond whose vertex faces the ray.
    diamond = SceneRaycaster([Obstacle.box((5.0, 5.0), (1.0, 1.0), math.pi / 4)], Z)
    assert diamond.cast(3.0, 5.0, [1.0], [0.0], R_MAX)[0] == pytest.approx(2.0 - math.sqrt(0.5), abs=1e-12)
    with World(scene, lidar=LidarConfig(backend="pybullet")) as world:
        geometry, bullet = lidars(world, beams=4)
        for lidar in (geometry, bullet):
            # Beams at 0, 90, 180, 270 deg from (3, 5): box face, north wall, west wall, south wall (y = 0.1).
            assert lidar.scan(3.0, 5.0, 0.0, Z) == pytest.approx([2.5, 3.5, 2.9, 3.5], abs=TOL)
            assert lidar.scan(5.0, 5.5, math.pi / 2, Z)[0] == pytest.approx(2.1, abs=TOL)


def test_a_beam_without_a_hit_reports_range_max_in_both_backends() -> None:
    scene = room(size=10.0, extra=(Obstacle.box((2.0, 2.0), (0.5, 0.5)),))
    assert SceneRaycaster(scene, Z).cast(5.0, 5.0, [1.0, 0.0], [0.0, 1.0], 2.0).tolist() == [2.0, 2.0]
    assert SceneRaycaster([], Z).cast(1.0, 1.0, [1.0], [0.0], 3.5).tolist() == [3.5]
    with World(scene, lidar=LidarConfig(backend="pybullet")) as world:
        for lidar in lidars(world, beams=90):
            ranges = lidar.scan(5.0, 5.0, 0.3, Z)  # 4.9 m from every wall: nothing within 3.5 m
            assert ranges.dtype == np.float32 and np.all(ranges == np.float32(R_MAX))
    # Hits beyond range_max are no hits: the box's face at 1.75 m is out of a 1.5 m LiDAR's reach.
    assert SceneRaycaster(scene, Z).cast(4.0, 2.0, [-1.0], [0.0], 1.5)[0] == 1.5
    assert SceneRaycaster(scene, Z).cast(4.0, 2.0, [-1.0], [0.0], 1.76)[0] == pytest.approx(1.75, abs=1e-12)


def test_obstacles_no_taller_than_the_lidar_are_invisible_in_both_backends() -> None:
    low = (
        Obstacle.box((3.0, 5.0), (0.5, 0.5), height=0.1),
        Obstacle.cylinder((5.0, 3.0), 0.3, height=0.1),
        Obstacle.polygon([(6.5, 4.7), (7.3, 4.7), (7.0, 5.4)], height=0.1),
        # Exactly at the scan plane: PyBullet's boxes and implicit cylinders miss a ray along their top face.
        Obstacle.box((5.0, 7.0), (0.5, 0.5), height=Z),
        Obstacle.cylinder((3.0, 3.0), 0.2, height=Z),
    )
    tall = Obstacle.box((8.5, 5.0), (0.4, 0.4), height=0.5)  # its face at x = 8.3, 3.3 m east of the centre
    scene = room(extra=(*low, tall))
    raycaster = SceneRaycaster(scene, Z)
    assert len(raycaster.segments) == 4 * 4 + 4 and len(raycaster.circles) == 0  # walls + the tall box
    with World(scene, lidar=LidarConfig(backend="pybullet")) as world:
        for lidar in lidars(world, beams=360):
            ranges = lidar.scan(5.0, 5.0, 0.0, Z)
            assert ranges[0] == pytest.approx(3.3, abs=TOL)
            assert np.all(ranges[20:340] == np.float32(R_MAX))
    # A whole family drawn lower than the LiDAR is invisible, walls included; one drawn taller is not.
    flat = generate_scene("small-obstacles-v0", {"height": 0.1}, seed=0)
    assert len(SceneRaycaster(flat, Z).segments) == 0 and len(SceneRaycaster(flat, Z).circles) == 0
    with World(flat, lidar=LidarConfig(backend="pybullet")) as world:
        for lidar in lidars(world):
            assert np.all(lidar.scan(5.0, 5.0, 0.0, Z) == np.float32(R_MAX))


def test_an_origin_inside_an_obstacle_sees_through_it_like_pybullet() -> None:
    # Rays see a surface only where they enter an obstacle; PyBullet's convex shapes are transparent from inside.
    scene = room(extra=(Obstacle.cylinder((3.0, 3.0), 0.5), Obstacle.box((7.0, 3.0), (1.0, 1.0), 0.2)))
    with World(scene, lidar=LidarConfig(backend="pybullet")) as world:
        geometry, bullet = lidars(world, beams=72)
        for x, y in [(3.1, 3.2), (7.2, 2.9)]:  # inside the cylinder; off the centre of the box
            got, ref = geometry.scan(x, y, 0.0, Z), bullet.scan(x, y, 0.0, Z)
            assert got.min() > 0.9  # the nearest other surface is the wall or the other obstacle
            assert np.abs(got - ref).max() <= 2.5e-3
    # The exit of a concave polygon is not seen from inside, but its other arm is, where the ray enters it.
    u_shape = Obstacle.polygon([(6, 1), (9, 1), (9, 3), (6, 3), (6, 2.5), (8, 2.5), (8, 1.5), (6, 1.5)])
    raycaster = SceneRaycaster([u_shape], Z)
    assert raycaster.cast(7.0, 1.25, [0.0], [1.0], R_MAX)[0] == pytest.approx(1.25, abs=1e-12)  # into the top arm
    assert raycaster.cast(7.0, 1.25, [1.0], [0.0], R_MAX)[0] == R_MAX


def test_yaw_t_min_and_geometry_edge_cases() -> None:
    scene = room(extra=(Obstacle.box((6.0, 5.0), (1.0, 2.0), 0.0),))
    raycaster = SceneRaycaster(scene, Z)
    a = np.linspace(-math.pi, math.pi, 37)
    for yaw in (0.0, 0.7, -2.5):
        rotated = raycaster.cast(4.0, 5.0, np.cos(a), np.sin(a), R_MAX, yaw=yaw)
        world_frame = raycaster.cast(4.0, 5.0, np.cos(a + yaw), np.sin(a + yaw), R_MAX)
        np.testing.assert_allclose(rotated, world_frame, rtol=0, atol=1e-12)
    # Rays that start 1.6 m out skip the box face at 1.5 m but not the east wall at 5.9 m... which is out of range.
    assert raycaster.cast(4.0, 5.0, [1.0], [0.0], R_MAX, t_min=1.6)[0] == R_MAX
    assert raycaster.cast(4.0, 5.0, [1.0], [0.0], 6.0, t_min=1.6)[0] == pytest.approx(5.9, abs=1e-12)
    # A ray through a vertex hits it, as does a ray along an edge's line, at the edge's corner (PyBullet, whose box
    # corners are rounded by its collision margin, misses that one: a measure-zero case random poses never meet).
    diagonal = raycaster.cast(4.0, 2.5, [1 / math.sqrt(2)], [1 / math.sqrt(2)], R_MAX)[0]
    assert diagonal == pytest.approx(math.sqrt(2) * 1.5, abs=1e-12)
    assert raycaster.cast(4.0, 6.0, [1.0], [0.0], R_MAX)[0] == pytest.approx(1.5, abs=1e-12)


def test_lidar_start_offset_matches_in_both_backends() -> None:
    scene = room(extra=(Obstacle.cylinder((5.45, 5.0), 0.05, kind="post"),))
    with World(scene) as world:
        geometry, bullet = (
            Lidar(LidarConfig(beams=8, range_max=5.0, backend=b), world.client, start_offset=0.2, scene=scene)
            for b in LIDAR_BACKENDS
        )
        got, ref = geometry.scan(5.35, 5.0, 0.0, Z), bullet.scan(5.35, 5.0, 0.0, Z)
        # The post (5.4 .. 5.5 m) lies before the rays' start 0.2 m out: beam 0 reaches the east wall at 9.9 m.
        assert got[0] == pytest.approx(4.55, abs=1e-6)
        assert got.tolist() == pytest.approx([4.55, 5.0, 4.9, 5.0, 5.0, 5.0, 4.9, 5.0], abs=1e-6)
        np.testing.assert_allclose(got, ref, rtol=0, atol=TOL)


# -- the LiDAR API ------------------------------------------------------------------------------------------------
def test_noise_is_the_same_draw_in_both_backends() -> None:
    scene = room(size=10.0, extra=(Obstacle.box((6.0, 5.0), (1.0, 2.0), 0.0),))
    pose = (3.0, 5.0, 0.4)
    scans = {}
    for backend in LIDAR_BACKENDS:
        with World(scene, lidar=LidarConfig(noise_std=0.02, backend=backend), seed=11) as world:
            world.reset(pose)
            clean = world.lidar.scan(*pose, Z)
            scans[backend] = (clean, world.scan(), world.scan())
    (g_clean, g1, g2), (p_clean, p1, p2) = scans["geometry"], scans["pybullet"]
    assert np.array_equal(g_clean == R_MAX, p_clean == R_MAX) and (g_clean == R_MAX).any()
    for g, p in ((g1, p1), (g2, p2)):
        assert np.all(g[g_clean == R_MAX] == R_MAX) and np.all(p[p_clean == R_MAX] == R_MAX)
        unclipped = (g > 0) & (g < R_MAX) & (p > 0) & (p < R_MAX)
        np.testing.assert_allclose((g - g_clean)[unclipped], (p - p_clean)[unclipped], rtol=0, atol=1e-6)
    assert not np.array_equal(g1, g2)


def test_world_uses_the_geometry_backend_by_default_and_pybullet_on_request() -> None:
    scene = room(extra=(Obstacle.cylinder((6.0, 5.0), 0.5),))
    with (
        World(scene, lidar=LidarConfig(beams=8)) as geometry,
        World(scene, lidar=LidarConfig(beams=8, backend="pybullet")) as bullet,
    ):
        assert geometry.lidar.config.backend == "geometry" and bullet.lidar.config.backend == "pybullet"
        for world in (geometry, bullet):
            world.reset((3.0, 5.0, 0.0))
        assert geometry.scan()[0] == pytest.approx(2.5, abs=1e-6)
        np.testing.assert_allclose(geometry.scan(), bullet.scan(), rtol=0, atol=2.5e-3)


def test_a_bad_backend_raises_a_clear_error() -> None:
    with pytest.raises(WorldError, match=r"backend 'bullet' is unknown; use one of geometry, pybullet"):
        LidarConfig(backend="bullet")
    with pytest.raises(WorldError, match="backend"):
        LidarConfig(**{"backend": None})
    with World(room()) as world, pytest.raises(WorldError, match="needs the scene"):
        Lidar(LidarConfig(), world.client)


def test_configs_without_a_backend_still_load() -> None:
    saved = {"beams": 180, "fov_deg": 270.0, "range_max": 3.5, "noise_std": 0.0}  # written before the field existed
    config = LidarConfig(**saved)
    assert config.backend == "geometry"
    assert LidarConfig(**dataclasses.asdict(config)) == config
    # An object pickled before the field existed has no 'backend' in its state: the class default answers.
    old = object.__new__(LidarConfig)
    old.__dict__.update(saved)
    restored = pickle.loads(pickle.dumps(old))
    assert restored.backend == "geometry" and restored.beams == 180
