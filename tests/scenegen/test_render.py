"""Pictures of scenes: the montage's tiles, and ``suite show --png`` marking every episode's start and goal where the
DESIGN.md pixel rule puts it."""

from __future__ import annotations

import math
from pathlib import Path

import cv2
import numpy as np
import pytest

import scenebench_cli
from scenegen.errors import ScenegenError
from scenegen.render import MARKER_COLOURS, montage
from scenegen.scene import Obstacle, Scene
from scenegen.suites import write_suite

GREEN, RED, WHITE, BLACK = (0, 170, 0), (0, 0, 230), (255, 255, 255), (0, 0, 0)
# The documented layout: tiles of scale * (H, W) px with a 24 px label band above each (the tile starts 20 px into
# its cell) and 4 px padding left of it.
TILE_TOP, TILE_LEFT, CELL_EXTRA_H, CELL_EXTRA_W = 20, 4, 24, 8


def test_montage_without_markers_is_the_grey_picture_of_before() -> None:
    grid = np.zeros((10, 12), np.uint8)
    grid[3, 5] = 1
    image = montage([grid, grid], ["a", "b"], columns=2, scale=2)
    assert image.shape == (20 + CELL_EXTRA_H, 2 * (24 + CELL_EXTRA_W)) and image.dtype == np.uint8
    assert image[TILE_TOP + 3 * 2, TILE_LEFT + 5 * 2] == 0 and image[TILE_TOP + 0, TILE_LEFT + 0] == 255


def test_montage_markers_are_discs_of_their_colour_on_the_cells_given() -> None:
    grid = np.zeros((10, 10), np.uint8)
    grid[:, 0] = 1
    image = montage([grid], ["x"], scale=3, markers=[{"start": np.array([[2, 7]]), "goal": [(8, 3)]}])
    assert image.ndim == 3 and image.shape[2] == 3
    start = (TILE_TOP + 2 * 3 + 1, TILE_LEFT + 7 * 3 + 1)  # centre pixel of the 3 x 3 block of cell (2, 7)
    goal = (TILE_TOP + 8 * 3 + 1, TILE_LEFT + 3 * 3 + 1)
    assert tuple(image[start]) == MARKER_COLOURS["start"] == GREEN
    assert tuple(image[goal]) == MARKER_COLOURS["goal"] == RED
    assert tuple(image[TILE_TOP + 5 * 3, TILE_LEFT + 1]) == BLACK  # the obstacle column stays black
    assert tuple(image[TILE_TOP + 5 * 3, TILE_LEFT + 5 * 3]) == WHITE  # free space far from the markers


@pytest.mark.parametrize(
    ("markers", "fragment"),
    [([{"begin": [(1, 1)]}], "unknown"), ([{"goal": [(10, 1)]}], "inside"), ([{"goal": [(-1, 1)]}], "inside"),
     ([{}, {}], "one per grid")],
)  # fmt: skip
def test_bad_markers_are_errors_that_say_what_to_give(markers, fragment: str) -> None:
    with pytest.raises(ScenegenError, match=fragment):
        montage([np.zeros((10, 10), np.uint8)], ["x"], markers=markers)


def _pixel(x: float, y: float, height_m: float, res: float, scale: int) -> tuple[int, int]:
    """Image (row, col) of the centre of the map cell holding world (x, y): DESIGN.md section 2 (row 0 at the top,
    cell (r, c) covers x in [c R, (c+1) R), y in (H - (r+1) R, H - r R]), then the montage's layout."""
    r, c = math.floor((height_m - y) / res), math.floor(x / res)
    return TILE_TOP + r * scale + scale // 2, TILE_LEFT + c * scale + scale // 2


def test_suite_show_png_marks_each_episode_start_green_and_goal_red(tmp_path: Path, capsys) -> None:
    size, wall = 4.0, 0.1
    walls = (Obstacle.box((size / 2, wall / 2), (size, wall), kind="wall"),
             Obstacle.box((size / 2, size - wall / 2), (size, wall), kind="wall"),
             Obstacle.box((wall / 2, size / 2), (wall, size), kind="wall"),
             Obstacle.box((size - wall / 2, size / 2), (wall, size), kind="wall"))  # fmt: skip
    post = Obstacle.box((2.0, 2.0), (0.4, 0.4), kind="box")
    episodes = [((0.8, 0.7, 0.0), (3.1, 3.3)), ((0.9, 3.2, 1.0), (3.2, 0.9))]
    folder = write_suite(tmp_path / "suite", "mine", [Scene("room", (*walls, post), size, size)],
                         episodes={"room": episodes})  # fmt: skip
    png = tmp_path / "show.png"
    assert scenebench_cli.main(["suite", "show", str(folder), "--png", str(png)]) == 0
    assert f"wrote {png}" in capsys.readouterr().out
    image = cv2.imread(str(png), cv2.IMREAD_COLOR)
    scale = 2  # suite show draws 2 px per map cell
    assert image.shape[:2] == (80 * scale + CELL_EXTRA_H + 22, 80 * scale + CELL_EXTRA_W)
    for start, goal in episodes:
        assert tuple(image[_pixel(*start[:2], size, 0.05, scale)]) == GREEN, start
        assert tuple(image[_pixel(*goal, size, 0.05, scale)]) == RED, goal
    assert tuple(image[_pixel(2.0, 2.0, size, 0.05, scale)]) == BLACK  # the post
    assert tuple(image[_pixel(2.0, 3.0, size, 0.05, scale)]) == WHITE  # free space, no marker
    # exactly two discs of each colour: no marker anywhere else
    for colour in (GREEN, RED):
        mask = np.all(image == colour, axis=2).astype(np.uint8)
        assert cv2.connectedComponents(mask)[0] - 1 == 2 + 1  # two episodes + the key's disc at the bottom
