"""BARN's 300 worlds (Perille, Truong, Xiao and Stone, SSRR 2020) as scenes, with BARN's start, goal, paths and splits.

Source: the BARN Challenge's release of the worlds (Daffan/the-barn-challenge, ``jackal_helper/worlds/BARN/``, MIT
licence, copyright 2022 Zifan Xu): ``world_N.world`` (Gazebo SDF) and ``path_N.npy``, N = 0..299; pass the
unpacked folder or the ``.tar.xz`` itself. Cite BARN when you use these worlds.

Geometry, as measured on the 300 files (and asserted on every one by the importer): every obstacle is a static
cylinder of radius 0.075 m on a 0.15 m lattice, ``x = -4.425 + 0.15 i`` (i = 0..29), ``y = 0.075 + 0.15 j``. The
30 x 30 obstacle grid of BARN's generator is the block ``j = 34..63``: BARN's grid cell (r, c) is the lattice point
(i, j) = (r, c + 34); rows r = 0 and 29 are the side walls, and walls at i = 0 and 29 plus a row at j = 0 close a
5 m containment area below the field (BARN's ``world_writer``). Interior cells of filled blobs carry no cylinder
in the file (BARN leaves them out); :func:`barn_grid` restores them, as BARN's obstacle grid has them.

Protocol, from the challenge's ``run.py`` and its training config: the robot starts at (-2, 3) heading 1.57 rad,
the goal is (0, 10) from the start, an episode succeeds when the robot is within 1 m of the goal before a
collision and within 100 s; the score is BARN's (:func:`metrics.scores.barn_score`) with BARN's path length
(start, the path cells mapped as ``run.py`` maps them, goal) at 2 m/s. (``../shared/barn/README.md`` says
x = -2.25; the challenge's code says -2, which is used.) Splits are those of the challenge's ``end_to_end`` config:
``validation`` 10 worlds, ``test`` 40 worlds, ``train`` the other 250.

The scene is the world-frame rectangle x in [-6.25, 1.75], y in [0, 15] (8 x 15 m, centred on the field, with
room beyond the goal), so a scene point is the world point minus (-6.25, 0).
"""

from __future__ import annotations

import io
import os
import re
import tarfile
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from scenegen.episodes import Episode
from scenegen.errors import ImportFormatError
from scenegen.importers.sdf import ImportedWorld, parse_sdf, sdf_obstacles, world_scene

__all__ = [
    "BARN_BOUNDS",
    "BARN_GOAL_RADIUS_M",
    "BARN_ROBOT",
    "BARN_ROBOT_RADIUS",
    "BARN_SPLITS",
    "BARN_TIME_LIMIT_S",
    "BARN_V_MAX",
    "BarnWorld",
    "barn_grid",
    "barn_path_length",
    "read_barn",
]

BARN_WORLDS = 300
BARN_START = (-2.0, 3.0, 1.57)
"""World-frame start (x m, y m, yaw rad) of every BARN episode (the challenge's ``INIT_POSITION``)."""
BARN_GOAL = (BARN_START[0] + 0.0, BARN_START[1] + 10.0)
"""World-frame goal, m: (0, 10) relative to the start (``GOAL_POSITION``)."""
BARN_GOAL_RADIUS_M = 1.0
"""Success when the robot is closer than this to the goal, m (``run.py``: ``compute_distance(goal, pos) > 1``)."""
BARN_TIME_LIMIT_S = 100.0
"""Time limit of a BARN episode, s."""
BARN_V_MAX = 2.0
"""Speed of BARN's optimal time, m/s (``optimal_time = path_length / 2``)."""
BARN_ROBOT = "jackal"
"""Robot preset of BARN's protocol (``benchmark.robot.ROBOTS``)."""
BARN_ROBOT_RADIUS = 0.215
"""Radius of the Jackal-sized disc robot, m: half the width of the Clearpath Jackal's 0.508 x 0.430 m footprint,
so that BARN's narrowest passages (3 free cells, 0.45 m between cylinders), made for the Jackal, stay passable."""
BARN_BOUNDS = (-6.25, 0.0, 1.75, 15.0)
"""World-frame rectangle (xmin, ymin, xmax, ymax), m, that becomes the scene."""
CYLINDER_RADIUS = 0.075
LATTICE = 0.15
LATTICE_X0, LATTICE_Y0 = -4.425, 0.075
FIELD_J0 = 34  # lattice row of BARN's grid column 0
GRID_SIZE = 30

_VALIDATION = (227, 292, 97, 162, 219, 125, 142, 289, 1, 106)
_TEST = (250, 79, 132, 31, 151, 220, 91, 228, 160, 145, 224, 152, 10, 252, 69, 174, 244, 208, 158, 214, 211, 37, 120,
         271, 99, 21, 4, 5, 2, 32, 14, 96, 139, 212, 245, 84, 156, 128, 58, 48)  # fmt: skip
BARN_SPLITS: dict[str, tuple[int, ...]] = {
    "train": tuple(i for i in range(BARN_WORLDS) if i not in set(_VALIDATION) | set(_TEST)),
    "validation": _VALIDATION,
    "test": _TEST,
}
"""World indices per split (the BARN Challenge's ``end_to_end/data/config.yaml``: 10 validation, 40 test worlds)."""
_WORLD_RE = re.compile(r"(?:^|/)world_(\d+)\.world$")
_PATH_RE = re.compile(r"(?:^|/)path_(\d+)\.npy$")


@dataclass(frozen=True)
class BarnWorld:
    """One BARN world, imported.

    Attributes:
        index: World number N.
        imported: The scene and its world-frame origin.
        grid: (30, 30) uint8 BARN obstacle grid, 1 = occupied, indexed (r, c) as BARN's path.
        path: (N, 2) int64 BARN A* path cells (r, c), as in ``path_N.npy`` (repeats kept).
        split: ``train``, ``validation`` or ``test``.
    """

    index: int
    imported: ImportedWorld
    grid: np.ndarray
    path: np.ndarray
    split: str

    @property
    def episode(self) -> Episode:
        """BARN's one episode, in the scene frame."""
        sx, sy = self.imported.to_scene(*BARN_START[:2])
        gx, gy = self.imported.to_scene(*BARN_GOAL)
        return Episode(0, (sx, sy, BARN_START[2]), (gx, gy))

    @property
    def path_length_m(self) -> float:
        """BARN's path length, m (:func:`barn_path_length`)."""
        return barn_path_length(self.path)

    def cell_center(self, r: int, c: int) -> tuple[float, float]:
        """Scene-frame (x, y), m, of BARN grid cell (r, c)."""
        return self.imported.to_scene(LATTICE_X0 + LATTICE * r, LATTICE_Y0 + LATTICE * (c + FIELD_J0))


def barn_path_length(path: np.ndarray) -> float:
    """BARN's path length, m, as the challenge's ``run.py`` computes it for the optimal time.

    The path cells are mapped with ``run.py``'s ``path_coord_to_gazebo_coord`` (x = 0.15 r - 4.575,
    y = 0.15 c + 5.075), the start is put before them and the goal after, and the straight segments are summed.
    """
    cells = np.asarray(path, dtype=np.float64)
    points = np.vstack([
        BARN_START[:2], np.column_stack([cells[:, 0] * LATTICE - 4.575, cells[:, 1] * LATTICE + 5.075]), BARN_GOAL,
    ])  # fmt: skip
    return float(np.hypot(*np.diff(points, axis=0).T).sum())


def barn_grid(obstacles_xy: np.ndarray, source: str) -> np.ndarray:
    """BARN's (30, 30) obstacle grid from the field's cylinder centres (world frame, m), interiors restored.

    A free cell of the field whose 8 neighbours are all in the grid and occupied is a blob interior that BARN wrote
    without a cylinder: it is occupied in BARN's grid.
    """
    i = np.rint((obstacles_xy[:, 0] - LATTICE_X0) / LATTICE).astype(np.int64)
    j = np.rint((obstacles_xy[:, 1] - LATTICE_Y0) / LATTICE).astype(np.int64) - FIELD_J0
    field = (j >= 0) & (j < GRID_SIZE) & (i >= 0) & (i < GRID_SIZE)
    grid = np.zeros((GRID_SIZE, GRID_SIZE), np.uint8)
    grid[i[field], j[field]] = 1
    # Interiors: BARN omits a cylinder exactly where all 8 neighbours (inside the grid) are occupied in its grid;
    # restoring them is a fixed point, since an omitted cell's neighbours may themselves be omitted.
    while True:
        pad = np.zeros((GRID_SIZE + 2, GRID_SIZE + 2), np.uint8)
        pad[1:-1, 1:-1] = grid
        full = np.ones_like(grid, dtype=bool)
        for dr in (-1, 0, 1):
            for dc in (-1, 0, 1):
                if dr or dc:
                    full &= pad[1 + dr : 1 + dr + GRID_SIZE, 1 + dc : 1 + dc + GRID_SIZE] == 1
        grown = grid | full.astype(np.uint8)
        if np.array_equal(grown, grid):
            return grid
        grid = grown


def _check_lattice(obstacles: list, source: str) -> np.ndarray:
    xy = np.array([o.center for o in obstacles], dtype=np.float64).reshape(-1, 2)
    bad = [o for o in obstacles if o.kind != "cylinder" or abs(o.radius - CYLINDER_RADIUS) > 1e-9]
    if bad:
        raise ImportFormatError(
            f"{source}: {len(bad)} obstacle(s) are not BARN's radius-{CYLINDER_RADIUS} cylinders (first: {bad[0].kind}"
            f" at {bad[0].center}); this is not a BARN world: import it with `scenebench import sdf`"
        )
    off = np.abs(((xy - (LATTICE_X0, LATTICE_Y0)) / LATTICE) - np.rint((xy - (LATTICE_X0, LATTICE_Y0)) / LATTICE))
    if len(xy) and off.max() > 1e-6:
        k = int(np.argmax(off.max(axis=1)))
        raise ImportFormatError(
            f"{source}: cylinder at {tuple(xy[k])} is off BARN's 0.15 m lattice; this is not a BARN world"
        )
    return xy


def _split_of(index: int) -> str:
    for name, members in BARN_SPLITS.items():
        if index in members:
            return name
    raise ImportFormatError(f"BARN world index {index} is outside 0..{BARN_WORLDS - 1}")


def barn_world(index: int, world_text: bytes, path: np.ndarray, source: str) -> BarnWorld:
    """One BARN world from its file contents (see the module docstring for the frames)."""
    obstacles = sdf_obstacles(parse_sdf(world_text, source), source)
    xy = _check_lattice(obstacles, source)
    cells = np.asarray(path)
    if cells.ndim != 2 or cells.shape[1] != 2 or len(cells) < 2 or not np.issubdtype(cells.dtype, np.integer):
        raise ImportFormatError(f"{source}: path_{index}.npy must be an (N >= 2, 2) int array, got {cells.shape}")
    if cells.min() < 0 or cells.max() >= GRID_SIZE:
        raise ImportFormatError(f"{source}: path_{index}.npy leaves BARN's 30 x 30 grid")
    imported = world_scene(obstacles, f"world_{index:03d}", BARN_BOUNDS, source, params={"barn_world": index})
    return BarnWorld(index, imported, barn_grid(xy, source), cells.astype(np.int64), _split_of(index))


def _members(source: Path) -> Iterator[tuple[str, bytes]]:
    """(name, bytes) of the world and path files of a BARN folder or tarball."""
    if source.is_dir():
        for p in sorted(source.rglob("*")):
            if p.is_file() and (_WORLD_RE.search(p.as_posix()) or _PATH_RE.search(p.as_posix())):
                yield p.as_posix(), p.read_bytes()
        return
    try:
        with tarfile.open(source) as tar:
            for member in tar:
                if member.isfile() and (_WORLD_RE.search(member.name) or _PATH_RE.search(member.name)):
                    handle = tar.extractfile(member)
                    if handle is not None:
                        yield member.name, handle.read()
    except (tarfile.TarError, OSError, EOFError) as err:
        reason = str(err).splitlines()[0].rstrip(":")  # tarfile lists every compression it tried, one per line
        raise ImportFormatError(
            f"cannot read BARN archive {str(source)!r} ({reason}); pass the unpacked folder or BARN's .tar.xz"
        ) from None


def read_barn(source: str | os.PathLike[str], indices: list[int] | None = None) -> list[BarnWorld]:
    """BARN's worlds from a folder (``BARN/world_N.world`` + ``path_N.npy`` anywhere below it) or its tarball.

    Args:
        source: The folder or ``.tar.xz``.
        indices: World numbers to import (default: all 300).

    Raises:
        ImportFormatError: a missing folder, a world without its path (or the reverse), fewer worlds than asked
            for, or a file that is not a BARN world.
    """
    src = Path(source)
    if not src.exists():
        raise ImportFormatError(
            f"BARN source {str(src)!r} does not exist; unpack BARN with `tar xJf barn300.tar.xz -C DIR` and pass DIR"
        )
    worlds: dict[int, tuple[str, bytes]] = {}
    paths: dict[int, np.ndarray] = {}
    for name, data in _members(src):
        if m := _WORLD_RE.search(name):
            worlds[int(m.group(1))] = (name, data)
        elif m := _PATH_RE.search(name):
            try:
                paths[int(m.group(1))] = np.load(io.BytesIO(data), allow_pickle=False)
            except (ValueError, OSError) as err:
                raise ImportFormatError(f"{name} is not a numpy array file ({err}); re-extract BARN") from None
    wanted = sorted(worlds) if indices is None else sorted(set(indices))
    if not wanted:
        raise ImportFormatError(f"no BARN world_N.world files under {str(src)!r}; pass the folder holding BARN/")
    missing = [i for i in wanted if i not in worlds or i not in paths]
    if missing:
        raise ImportFormatError(
            f"{str(src)!r} lacks the world or path file of BARN world(s) {missing[:10]}; re-extract BARN"
        )
    if indices is None and len(wanted) != BARN_WORLDS:
        raise ImportFormatError(f"{str(src)!r} holds {len(wanted)} BARN worlds, not {BARN_WORLDS}; re-extract BARN")
    out = []
    for i in wanted:
        name, data = worlds[i]
        out.append(barn_world(i, data, paths[i], name))
    return out


def barn_info(world: BarnWorld) -> dict:
    """The ``barn.json`` of a scene folder: BARN's grid, path and path length, for ``barn_measures`` and the score."""
    return {
        "world": world.index,
        "split": world.split,
        "grid": ["".join(str(int(v)) for v in row) for row in world.grid],
        "path": world.path.tolist(),
        "path_length_m": world.path_length_m,
        "v_max": BARN_V_MAX,
        "source": "BARN (Perille et al. 2020), the BARN Challenge release, MIT licence",
    }

