"""Pictures of what happened, from a real run (PyBullet, MCAP logs): markers where the axes put the world points,
LiDAR returns on the obstacles, trajectories coloured by their outcome, and errors that say what to do."""

from __future__ import annotations

import argparse
import json
import math
import subprocess
import sys
from pathlib import Path

import cv2
import numpy as np
import pytest
from matplotlib.colors import to_rgb
from shapely.geometry import Point
from shapely.ops import unary_union

from benchmark import plot_cli
from benchmark.errors import BenchmarkError
from benchmark.log import read_episode
from benchmark.results import COLUMNS, append_row, read_journal
from benchmark.runner import RunConfig, run
from benchmark.trajectory_plots import (
    COLOURS,
    OUTCOME_COLOURS,
    episode_figure,
    plot_episode,
    plot_run,
    protocol_figures,
    run_figure,
    scan_points,
)
from scenegen.scene import Obstacle, Scene
from scenegen.suites import write_suite
from tests.benchmark.test_world import box_room

POLICY = str(Path(__file__).with_name("policies_for_tests.py"))
# Scene "wall": a 4 m room split by a wall at x = 2 from y = 0.8 to 3.2, with a post at (3.2, 1.2) that makes it
# asymmetric (a flipped map shows). The goal-seeking test policy drives straight at its goal, so episode 0 hits the
# wall, episode 1 passes above it and episode 2 (facing away, 3 m to go) runs out of the 12 s time limit.
EPISODES = [((1.0, 2.0, 0.0), (3.0, 2.0)), ((1.0, 3.6, 0.0), (3.0, 3.6)), ((0.5, 0.5, math.pi), (3.5, 0.5))]
OUTCOMES = ["collision", "success", "timeout"]
POST = (3.2, 1.2)


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    room = box_room(4.0, extra=(Obstacle.box((2.0, 2.0), (0.2, 2.4), height=0.5), Obstacle.box(POST, (0.3, 0.3))))
    suite = write_suite(tmp_path_factory.mktemp("suite") / "walls", "walls", [Scene("wall", room.obstacles, 4.0, 4.0)],
                        episodes={"wall": EPISODES})  # fmt: skip
    out = tmp_path_factory.mktemp("run") / "run"
    run(RunConfig(suite=str(suite), policy=POLICY, out=out, time_limit_s=12.0, isolate=False), progress=False)
    assert [r["outcome"] for r in sorted(read_journal(out), key=lambda r: r["episode"])] == OUTCOMES
    return out


def png_pixel(image: np.ndarray, display_xy: np.ndarray) -> np.ndarray:
    """RGB (0..1) of the PNG pixel under a display point (matplotlib's display y counts from the bottom)."""
    x, y = display_xy
    return image[int(image.shape[0] - y), int(x), :3] / 255.0


def assert_colour(rgb: np.ndarray, name: str, what: str) -> None:
    assert np.abs(rgb - to_rgb(name)).max() < 0.04, f"{what}: pixel {rgb} is not {name}"


def test_episode_plot_draws_start_goal_and_collision_where_the_axes_put_them(run_dir: Path) -> None:
    mcap = run_dir / "mcap" / "wall" / "episode_0000.mcap"
    png = plot_episode(mcap, dpi=100)
    assert png == mcap.with_suffix(".png")  # default: next to the log
    log = read_episode(mcap)
    found = protocol_figures(mcap, log)
    assert (found.success_radius_m, found.robot, found.assumed) == (0.25, "paper", False)  # from manifest.json
    fig = episode_figure(log, success_radius_m=0.25, robot_radius_m=found.robot_radius_m, dpi=100)
    fig.canvas.draw()
    image = cv2.cvtColor(cv2.imread(str(png)), cv2.COLOR_BGR2RGB)
    width, height = fig.get_size_inches() * 100
    assert image.shape[:2] == (round(height), round(width))
    ax = fig.axes[0]
    assert_colour(png_pixel(image, ax.transData.transform(EPISODES[0][0][:2])), COLOURS["start"], "start")
    assert_colour(png_pixel(image, ax.transData.transform(EPISODES[0][1])), COLOURS["goal"], "goal")
    assert_colour(png_pixel(image, ax.transData.transform(log.poses[-1, :2])), COLOURS["collision"], "collision")
    assert log.poses[-1, 0] < 2.0 - 0.1  # the collision happened at the wall's left face, where the cross is
    # the map: obstacles dark where they are, free space white at their mirror images; the legend right of the map
    assert_colour(png_pixel(image, ax.transData.transform((2.0, 2.5))), COLOURS["obstacle"], "wall")
    assert_colour(png_pixel(image, ax.transData.transform(POST)), COLOURS["obstacle"], "post")
    for mirror in ((POST[0], 4.0 - POST[1]), (4.0 - POST[0], POST[1])):
        assert_colour(png_pixel(image, ax.transData.transform(mirror)), COLOURS["free"], "free space")
    assert ax.get_legend().get_window_extent().x0 >= ax.get_window_extent().x1
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert "collision (final pose)" in labels and "success radius (0.25 m)" in labels
    assert "collision at" in ax.get_title() and "scene wall" in ax.get_title()
    assert (ax.get_xlabel(), ax.get_ylabel()) == ("x (m)", "y (m)")
    fig.clear()


def test_scan_points_drop_beams_without_return_and_turn_with_the_robot() -> None:
    angles = np.array([0.0, math.pi / 2, math.pi, -math.pi / 2])
    ranges = np.array([1.0, 3.7, np.inf, 0.5], dtype=np.float32)
    pts = scan_points(np.array([1.0, 2.0, math.pi / 2]), ranges, angles, 3.7)  # float32(3.7) is no return either
    np.testing.assert_allclose(pts, [[1.0, 3.0], [1.5, 2.0]], atol=1e-7)


def test_the_last_scan_s_returns_lie_on_the_obstacles(run_dir: Path) -> None:
    log = read_episode(run_dir / "mcap" / "wall" / "episode_0001.mcap")
    pts = scan_points(log.poses[-1], log.scans[-1], log.angles, log.range_max)
    assert len(pts) > 100
    obstacles = unary_union([o.geometry for o in log.scene.obstacles])
    gaps = [obstacles.distance(Point(x, y)) for x, y in pts]
    assert max(gaps) < 0.01  # metres: every dot is on an obstacle's face


def test_every_decoded_scan_beam_ends_on_an_obstacle_where_foxglove_draws_it(run_dir: Path) -> None:
    # Only the stock reader and Foxglove's schemas: each /scan message with the /tf pose of its step, every beam
    # placed as Foxglove places it (start_angle + i (end_angle - start_angle) / (N - 1), in base_link), inf skipped.
    from mcap.reader import make_reader
    from mcap_protobuf.decoder import DecoderFactory

    obstacles = unary_union([o.geometry for o in read_episode(run_dir / "mcap" / "wall" / "episode_0001.mcap")
                             .scene.obstacles])  # fmt: skip
    with open(run_dir / "mcap" / "wall" / "episode_0001.mcap", "rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        poses, scans = {}, {}
        for _, channel, message, decoded in reader.iter_decoded_messages(topics=["/tf", "/scan"]):
            (poses if channel.topic == "/tf" else scans)[message.log_time] = decoded
    assert len(scans) > 20 and scans.keys() <= poses.keys()
    checked = 0
    for stamp, scan in scans.items():
        tf = poses[stamp]
        q = tf.rotation
        yaw = math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z))
        r = np.asarray(scan.ranges)
        beams = scan.start_angle + np.arange(r.size) * (scan.end_angle - scan.start_angle) / (r.size - 1)
        hit = np.isfinite(r)
        x = tf.translation.x + r[hit] * np.cos(yaw + beams[hit])
        y = tf.translation.y + r[hit] * np.sin(yaw + beams[hit])
        assert max(obstacles.distance(Point(a, b)) for a, b in zip(x, y, strict=True)) < 0.01, stamp
        assert scan.frame_id == "base_link" and np.all(r[~hit] == np.inf)
        checked += int(hit.sum())
    assert checked > 1000


def test_run_plot_colours_each_trajectory_by_its_outcome_and_counts_them(run_dir: Path) -> None:
    png = plot_run(run_dir, "wall", dpi=80)
    assert png == run_dir / "trajectories_wall.png"
    fig = run_figure(run_dir, "wall", dpi=80)
    fig.canvas.draw()
    ax = fig.axes[0]
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert {"success (1)", "collision (1)", "timeout (1)", "start", "goal"} <= set(labels)
    for k, outcome in enumerate(OUTCOMES):
        poses = read_episode(run_dir / "mcap" / "wall" / f"episode_{k:04d}.mcap").poses
        line = next(li for li in ax.lines if len(li.get_xdata()) == len(poses) and li.get_xdata()[0] == poses[0, 0])
        assert line.get_color() == OUTCOME_COLOURS[outcome], k
    image = cv2.cvtColor(cv2.imread(str(png)), cv2.COLOR_BGR2RGB)
    for start, goal in EPISODES:
        assert_colour(png_pixel(image, ax.transData.transform(start[:2])), COLOURS["start"], "start")
        assert_colour(png_pixel(image, ax.transData.transform(goal)), COLOURS["goal"], "goal")
    fig.clear()


def test_run_plot_errors_name_the_value_and_the_fix(run_dir: Path, tmp_path: Path) -> None:
    with pytest.raises(BenchmarkError, match=r"no scene 'hall'; its scenes: \['wall'\]"):
        plot_run(run_dir, "hall")
    with pytest.raises(BenchmarkError, match="not a run folder"):
        plot_run(tmp_path, "wall")
    blind = tmp_path / "blind"
    blind.mkdir()
    row = dict(read_journal(run_dir)[0], mcap="")  # what `scenebench run --no-mcap` journals
    append_row(blind, {k: row[k] for k in COLUMNS})
    with pytest.raises(BenchmarkError, match=r"no MCAP logs.*without --no-mcap"):
        plot_run(blind, "wall")


def test_a_damaged_log_is_drawn_up_to_the_damage(run_dir: Path, tmp_path: Path) -> None:
    data = (run_dir / "mcap" / "wall" / "episode_0001.mcap").read_bytes()
    torn = tmp_path / "torn.mcap"
    torn.write_bytes(data[: len(data) // 2])
    png = plot_episode(torn, tmp_path / "torn.png", dpi=50)
    assert png.stat().st_size > 1000
    assert not protocol_figures(torn).success_radius_m  # outside a run folder: unknown, not drawn
    fig = episode_figure(read_episode(torn, partial=True), dpi=50)
    assert "damaged log" in fig.axes[0].get_title()
    fig.clear()


def test_plot_commands_write_next_to_their_input_and_import_matplotlib_only_when_run(run_dir: Path, capsys) -> None:
    parser = argparse.ArgumentParser(prog="scenebench")
    plot_cli.register(parser.add_subparsers(dest="command", required=True))
    mcap = run_dir / "mcap" / "wall" / "episode_0002.mcap"
    args = parser.parse_args(["plot", "episode", str(mcap), "--dpi", "40"])
    assert args.func(args) == 0 and mcap.with_suffix(".png").is_file()
    args = parser.parse_args(["plot", "run", str(run_dir), "--dpi", "40"])  # the run's only scene
    assert args.func(args) == 0
    assert f"wrote {run_dir / 'trajectories_wall.png'}" in capsys.readouterr().out
    code = "import json, sys, benchmark.plot_cli; print(json.dumps([m in sys.modules for m in ('matplotlib', 'mcap')]))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert json.loads(out.stdout) == [False, False]
