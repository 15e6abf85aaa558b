"""Exported URDFs against PyBullet itself: every shipped and freshly generated scene loads in DIRECT mode, and a
vertical ray at a cell centre hits an obstacle exactly where the scene's map_server grid says so."""

from __future__ import annotations

import contextlib
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pybullet
import pytest
import shapely

from scenegen.export import export_scene, load_scene
from scenegen.families import family_ids, generate_scene
from scenegen.mapio import load_map
from scenegen.scene import CIRCLE_KINDS, RECT_KINDS
from tests.scenegen.conftest import SHIPPED_SUITES, boundary_cells

SHIPPED = sorted(SHIPPED_SUITES.glob("*/scenes/*/scene.urdf"))
# PyBullet rejects batches over MAX_RAY_INTERSECTION_BATCH_SIZE (16384) and answers a full batch of 16384 with only
# 16383 results, so batches stay well below it.
RAY_BATCH = 8192
CELLS_PER_SCENE = 2500


@contextlib.contextmanager
def direct_client() -> Iterator[int]:
    client = pybullet.connect(pybullet.DIRECT)
    try:
        yield client
    finally:
        pybullet.disconnect(client)


def vertical_rays(client: int, x: np.ndarray, y: np.ndarray, top: float) -> tuple[np.ndarray, np.ndarray]:
    """Casts rays from z = top down to z = 0.001 at (x, y); returns (hit?, hit z)."""
    hits, zs = [], []
    for i in range(0, len(x), RAY_BATCH):
        sx, sy = x[i : i + RAY_BATCH], y[i : i + RAY_BATCH]
        starts = np.c_[sx, sy, np.full(len(sx), top)].tolist()
        ends = np.c_[sx, sy, np.full(len(sx), 0.001)].tolist()
        results = pybullet.rayTestBatch(starts, ends, physicsClientId=client)
        assert len(results) == len(sx)
        hits += [r[0] >= 0 for r in results]
        zs += [r[3][2] for r in results]
    return np.array(hits), np.array(zs)


def check_urdf_against_grid(folder: Path, seed: int, flags: int = 0) -> None:
    scene = load_scene(folder)
    occupancy = load_map(folder / "map.yaml")
    grid = np.asarray(occupancy.grid)
    with direct_client() as client:
        body = pybullet.loadURDF(str(folder / "scene.urdf"), useFixedBase=True, flags=flags, physicsClientId=client)
        shapes = pybullet.getCollisionShapeData(body, -1, physicsClientId=client)
        assert len(shapes) == len(scene.obstacles)
        for obstacle, shape in zip(scene.obstacles, shapes, strict=True):
            if obstacle.kind in RECT_KINDS:
                assert shape[2] == pybullet.GEOM_BOX
                assert shape[3] == pytest.approx((*obstacle.size, obstacle.height), abs=1e-6)
            elif obstacle.kind in CIRCLE_KINDS and flags & pybullet.URDF_USE_IMPLICIT_CYLINDER:
                assert shape[2] == pybullet.GEOM_CYLINDER
            elif obstacle.kind == "polygon":
                assert shape[2] == pybullet.GEOM_MESH
        rows, cols = np.nonzero(~boundary_cells(grid))
        pick = np.random.default_rng(seed).choice(len(rows), size=min(CELLS_PER_SCENE, len(rows)), replace=False)
        rows, cols = rows[pick], cols[pick]
        x, y = occupancy.cell_centers()
        x, y = x[rows, cols], y[rows, cols]
        # Also skip centres within 2 mm of an outline: a post thinner than a pixel can sit between pixel centres and
        # vanish from the grid (so no dilation sees it), and PyBullet's convex-hull cylinders carry a 1 mm margin.
        keep = shapely.distance(scene.footprint.boundary, shapely.points(np.c_[x, y])) > 0.002
        rows, cols, x, y = rows[keep], cols[keep], x[keep], y[keep]
        top = max(o.height for o in scene.obstacles) + 1.0
        hit, z = vertical_rays(client, x, y, top)
    occupied = grid[rows, cols] == 1
    assert len(rows) >= 2000
    wrong = np.flatnonzero(hit != occupied)
    assert wrong.size == 0, (
        f"{wrong.size} of {len(rows)} rays disagree with the grid, e.g. cell (row, col) "
        f"{(int(rows[wrong[0]]), int(cols[wrong[0]]))}: grid {int(occupied[wrong[0]])}, ray hit {bool(hit[wrong[0]])}"
    )
    # Rays stop on the obstacles' top faces (PyBullet's convex-hull cylinders add a 1 mm collision margin).
    heights = np.array(sorted({o.height for o in scene.obstacles}))
    assert np.abs(z[hit][:, None] - heights[None, :]).min(axis=1).max() < 2e-3


def test_both_shipped_suites_have_urdfs() -> None:
    suites = {p.parents[2].name for p in SHIPPED}
    assert suites == {"paper12-v0", "procedural-v0"}
    assert sum(p.parents[2].name == "paper12-v0" for p in SHIPPED) == 12
    assert sum(p.parents[2].name == "procedural-v0" for p in SHIPPED) >= 300


@pytest.mark.parametrize("urdf", SHIPPED, ids=[f"{p.parents[2].name}/{p.parent.name}" for p in SHIPPED])
def test_shipped_urdf_rays_hit_where_the_grid_is_occupied(urdf: Path) -> None:
    check_urdf_against_grid(urdf.parent, seed=SHIPPED.index(urdf))


@pytest.mark.parametrize("flags", [0, pybullet.URDF_USE_IMPLICIT_CYLINDER], ids=["default", "implicit-cylinder"])
@pytest.mark.parametrize("family", family_ids())
def test_fresh_urdf_rays_hit_where_the_grid_is_occupied(family: str, flags: int, tmp_path: Path) -> None:
    for seed in (0, 1):
        folder = export_scene(generate_scene(family, seed=seed), tmp_path / f"s{seed}")
        check_urdf_against_grid(folder, seed=seed, flags=flags)


@pytest.mark.parametrize("family", family_ids())
def test_meshes_are_written_only_for_polygons(family: str, tmp_path: Path) -> None:
    scene = generate_scene(family, seed=0)
    folder = export_scene(scene, tmp_path / "s")
    polygons = [i for i, o in enumerate(scene.obstacles) if o.kind == "polygon"]
    meshes = sorted(p.name for p in (folder / "meshes").glob("*")) if (folder / "meshes").exists() else []
    assert meshes == [f"obstacle_{i:03d}.stl" for i in polygons]
    text = (folder / "scene.urdf").read_text()
    assert text.count("<collision ") == len(scene.obstacles) and text.count("<mesh ") == 2 * len(polygons)
    assert scene.content_hash in text


def test_shipped_suites_ship_meshes_only_for_polygons() -> None:
    for urdf in SHIPPED:
        scene = load_scene(urdf.parent)
        polygons = {f"obstacle_{i:03d}.stl" for i, o in enumerate(scene.obstacles) if o.kind == "polygon"}
        shipped = {p.name for p in (urdf.parent / "meshes").glob("*")}
        assert shipped == polygons, urdf.parent
