"""Pictures of what happened: one episode from its MCAP log, or every trajectory of one scene of a run.

:func:`plot_episode` draws one log (:func:`benchmark.log.read_episode`): the scene's occupancy map in metres, the
trajectory, start and goal, the success radius, the robot's footprint at the end, the collision and the last LiDAR
scan. :func:`plot_run` draws every logged trajectory of one scene of a ``scenebench run --out`` folder, coloured by
outcome. :func:`episode_figure` and :func:`run_figure` return the figures instead of writing them.

Figures are ``matplotlib.figure.Figure`` objects, never pyplot ones: nothing here picks a global backend or keeps
figures alive in pyplot's registry, so plotting from a notebook or a long process changes nothing around it. The
layout is fixed, not cropped on save: the map axes have the scene's aspect, the legend has its own column to the
right of them (it hides no data), so figure coordinates are PNG pixels and ``ax.transData`` maps world metres
(DESIGN.md section 2: origin lower-left, x right, y up) to pixels of the written file (y counted from the bottom).

Where the log does not say a figure (the success radius, the robot's radius), it comes from the run's
``manifest.json`` when the log sits in a run folder (``RUN/mcap/<scene>/episode_XXXX.mcap``); otherwise the success
radius is not drawn and the footprint is the default robot's, marked "assumed" in the legend.
"""

from __future__ import annotations

import json
import math
from collections import Counter
from collections.abc import Mapping
from dataclasses import dataclass
from os import PathLike
from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.axes import Axes
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.colors import ListedColormap
from matplotlib.figure import Figure
from matplotlib.lines import Line2D
from matplotlib.patches import Circle, Patch

from benchmark.errors import BenchmarkError
from benchmark.log import EpisodeLog, read_episode
from benchmark.results import JOURNAL, read_journal
from benchmark.robot import ROBOTS
from scenegen.raster import DEFAULT_RESOLUTION, rasterize
from scenegen.scene import Scene

__all__ = [
    "COLOURS",
    "DPI",
    "OUTCOME_COLOURS",
    "ProtocolFigures",
    "episode_figure",
    "plot_episode",
    "plot_run",
    "protocol_figures",
    "run_figure",
    "scan_points",
]

DPI = 120
"""Default resolution of the PNGs, dots per inch (a 10 m scene's map is 720 px wide)."""
COLOURS: Mapping[str, str] = {
    "free": "#ffffff",
    "obstacle": "#3a3a3a",
    "trajectory": "#1f77b4",
    "start": "#2ca02c",
    "goal": "#d62728",
    "scan": "#ff7f0e",
    "footprint": "#1f77b4",
    "collision": "#e815e8",
}
"""Colour of each element of the episode figure (starts green and goals red in every picture, as ``suite show``)."""
OUTCOME_COLOURS: Mapping[str, str] = {
    "success": "#1f77b4",
    "collision": "#ff7f0e",
    "timeout": "#9467bd",
    "error": "#7f7f7f",
}
"""Trajectory colour per outcome in :func:`plot_run` (none of them the start's green or the goal's red)."""

_MAP_IN = 6.0  # the scene's longer side, inches
_LEFT_IN, _BOTTOM_IN, _TOP_IN, _GAP_IN, _LEGEND_IN = 0.85, 0.65, 0.8, 0.15, 3.1


@dataclass(frozen=True)
class ProtocolFigures:
    """The figures of an episode's protocol that its log does not hold.

    Attributes:
        success_radius_m: Success radius, m, or None when unknown (then it is not drawn).
        robot_radius_m: Footprint radius, m.
        robot: Robot preset name.
        assumed: True when none of it came from a run manifest (the default robot, no success radius).
    """

    success_radius_m: float | None
    robot_radius_m: float
    robot: str
    assumed: bool


def protocol_figures(mcap_path: str | PathLike[str], log: EpisodeLog | None = None) -> ProtocolFigures:
    """The success radius and robot of a logged episode, from the ``manifest.json`` of the run holding the log.

    A log of ``scenebench run`` lies at ``RUN/mcap/<scene>/episode_XXXX.mcap``; ``RUN/manifest.json`` records the
    protocol in force (``identity``: ``success_radius_m``, ``robot``). Without such a manifest (a log written by a
    ``NavEnv`` of one's own), the default robot is assumed and the success radius is unknown.

    Args:
        mcap_path: The episode log.
        log: The log read back, to check that it is the manifest's scene (optional).
    """
    path = Path(mcap_path)
    manifest = path.parent.parent.parent / "manifest.json" if len(path.parts) >= 3 else None
    default = ProtocolFigures(None, ROBOTS["paper"].radius, "paper", True)
    if manifest is None or path.parent.parent.name != "mcap" or not manifest.is_file():
        return default
    if log is not None and log.metadata.get("scene", path.parent.name) != path.parent.name:
        return default
    try:
        identity = json.loads(manifest.read_text())["identity"]
        robot = str(identity.get("robot", "paper"))
        radius = float(identity["success_radius_m"])
    except (OSError, ValueError, KeyError, TypeError):
        return default
    if robot not in ROBOTS or not math.isfinite(radius):
        return default
    return ProtocolFigures(radius, ROBOTS[robot].radius, robot, False)


def scan_points(pose: np.ndarray, ranges: np.ndarray, angles: np.ndarray, range_max: float) -> np.ndarray:
    """World-frame endpoints of the beams of one scan that returned (beams at ``range_max`` or +inf dropped).

    Args:
        pose: (3,) robot (x, y, yaw) in the world frame, m and rad (the LiDAR sits at the robot's centre).
        ranges: (N,) ranges, m (float32 as logged).
        angles: (N,) beam angles in the robot frame, rad, counter-clockwise from its forward axis.
        range_max: The LiDAR's maximum range, m; a beam without return reports it.

    Returns:
        (K, 2) float64 world (x, y) of the K <= N returns, m, in beam order.
    """
    ranges = np.asarray(ranges)
    limit = np.asarray(range_max, dtype=ranges.dtype) if np.issubdtype(ranges.dtype, np.floating) else range_max
    keep = np.isfinite(ranges) & (ranges < limit)  # compared in the ranges' dtype: float32(3.7) is not 3.7
    r = ranges[keep].astype(np.float64)
    heading = float(pose[2]) + np.asarray(angles, dtype=np.float64)[keep]
    return np.column_stack([pose[0] + r * np.cos(heading), pose[1] + r * np.sin(heading)])


def _map_figure(scene: Scene, title: str, dpi: float, resolution: float) -> tuple[Figure, Axes]:
    """A figure with one axes showing the scene's occupancy map in metres, a legend column to its right."""
    long_side = max(scene.width_m, scene.height_m)
    map_w, map_h = _MAP_IN * scene.width_m / long_side, _MAP_IN * scene.height_m / long_side
    fig_w = _LEFT_IN + map_w + _GAP_IN + _LEGEND_IN
    fig_h = _BOTTOM_IN + max(map_h, 2.5) + _TOP_IN
    fig = Figure(figsize=(fig_w, fig_h), dpi=dpi)
    FigureCanvasAgg(fig)
    ax = fig.add_axes((_LEFT_IN / fig_w, _BOTTOM_IN / fig_h, map_w / fig_w, map_h / fig_h))
    grid = rasterize(scene, resolution)
    rows, cols = grid.shape
    # Pixel (r, c) has its centre at ((c + 0.5) R, H - (r + 0.5) R): rows hang from the top edge (DESIGN.md 2).
    extent = (0.0, cols * resolution, scene.height_m - rows * resolution, scene.height_m)
    ax.imshow(grid, cmap=ListedColormap([COLOURS["free"], COLOURS["obstacle"]]), vmin=0, vmax=1, extent=extent,
              origin="upper", interpolation="nearest", zorder=0)  # fmt: skip
    ax.set_xlim(0.0, scene.width_m)
    ax.set_ylim(0.0, scene.height_m)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_title(title, fontsize=10)
    return fig, ax


def _legend(ax: Axes, handles: list[Any]) -> None:
    """The legend in the column right of the map: it hides no data."""
    gap = _GAP_IN / (ax.get_position().width * ax.figure.get_figwidth())  # in axes widths
    ax.legend(handles=handles, loc="upper left", bbox_to_anchor=(1.0 + gap, 1.0), borderaxespad=0.0, fontsize=8,
              frameon=False)  # fmt: skip


def _outcome_text(outcome: Mapping[str, Any] | None, log: EpisodeLog) -> str:
    if outcome is None:
        return "no outcome logged"
    t = outcome.get("time_s", log.times[-1] if log.steps else 0.0)
    try:
        return f"{outcome.get('outcome', '?')} at {float(t):.1f} s"
    except (TypeError, ValueError):
        return str(outcome.get("outcome", "?"))


def episode_figure(
    log: EpisodeLog,
    *,
    success_radius_m: float | None = None,
    robot_radius_m: float | None = None,
    footprint_assumed: bool = False,
    resolution: float = DEFAULT_RESOLUTION,
    dpi: float = DPI,
) -> Figure:
    """The figure of one episode (see :func:`plot_episode`).

    Args:
        log: The episode read back.
        success_radius_m: Radius of the success circle around the goal, m; None draws none.
        robot_radius_m: Footprint radius, m (default: the default robot's).
        footprint_assumed: Say "assumed" beside the footprint in the legend (its radius is a guess).
        resolution: Cell size of the drawn occupancy map, m/px.
        dpi: Figure resolution, dots per inch.

    Returns:
        The figure; ``fig.axes[0]`` is the map, in metres.
    """
    meta = log.metadata
    episode = f"episode {meta['episode']}" if "episode" in meta else ""
    where = ", ".join(p for p in (meta.get("suite", ""), episode) if p)
    title = f"scene {log.scene.id}{f' ({where})' if where else ''}: {_outcome_text(log.outcome, log)}"
    if not log.complete:
        title += f"\ndamaged log: the first {log.steps} steps"
    elif "policy" in meta:
        title += f"\n{meta['policy']}"
    fig, ax = _map_figure(log.scene, title, dpi, resolution)
    radius = ROBOTS["paper"].radius if robot_radius_m is None else float(robot_radius_m)
    goal = log.goal
    handles: list[Any] = [Patch(facecolor=COLOURS["obstacle"], label="obstacle")]
    if log.steps:
        start = log.poses[0]
        heading = 2 * radius * np.array([math.cos(start[2]), math.sin(start[2])])
        ax.plot([start[0], start[0] + heading[0]], [start[1], start[1] + heading[1]], "-", color=COLOURS["start"],
                lw=2, zorder=6)  # fmt: skip
        ax.plot(start[0], start[1], "o", ms=10, color=COLOURS["start"], mec="white", mew=1.0, zorder=6)
        handles.append(Line2D([], [], ls="", marker="o", ms=8, color=COLOURS["start"], mec="white",
                              label="start (line: heading)"))  # fmt: skip
    ax.plot(goal[0], goal[1], "*", ms=15, color=COLOURS["goal"], mec="white", mew=0.8, zorder=7)
    handles.append(Line2D([], [], ls="", marker="*", ms=11, color=COLOURS["goal"], mec="white", label="goal"))
    if success_radius_m is not None:
        ax.add_patch(Circle((goal[0], goal[1]), success_radius_m, fill=False, ls="--", lw=1.2,
                            edgecolor=COLOURS["goal"], zorder=5))  # fmt: skip
        handles.append(Line2D([], [], ls="--", color=COLOURS["goal"], label=f"success radius ({success_radius_m:g} m)"))
    if log.steps:
        ax.plot(log.poses[:, 0], log.poses[:, 1], "-", lw=1.6, color=COLOURS["trajectory"], zorder=3)
        handles.append(Line2D([], [], color=COLOURS["trajectory"], lw=1.6, label="trajectory (robot centre)"))
        end = log.poses[-1]
        ax.add_patch(Circle((end[0], end[1]), radius, facecolor=COLOURS["footprint"], alpha=0.25,
                            edgecolor=COLOURS["footprint"], lw=1.2, zorder=4))  # fmt: skip
        ax.plot([end[0], end[0] + radius * math.cos(end[2])], [end[1], end[1] + radius * math.sin(end[2])], "-",
                color=COLOURS["footprint"], lw=1.2, zorder=4)  # fmt: skip
        note = ", assumed" if footprint_assumed else ""
        handles.append(Patch(facecolor=COLOURS["footprint"], alpha=0.4, edgecolor=COLOURS["footprint"],
                             label=f"footprint at the end (r = {radius:.2f} m{note})"))  # fmt: skip
        if log.outcome is not None and log.outcome.get("outcome") == "collision":
            ax.plot(end[0], end[1], "X", ms=8, color=COLOURS["collision"], mec="black", mew=0.8, zorder=8)
            handles.append(Line2D([], [], ls="", marker="X", ms=8, color=COLOURS["collision"], mec="black",
                                  label="collision (final pose)"))  # fmt: skip
        pts = scan_points(end, log.scans[-1], log.angles, log.range_max)
        ax.plot(pts[:, 0], pts[:, 1], ".", ms=3, color=COLOURS["scan"], zorder=2)
        handles.append(Line2D([], [], ls="", marker=".", color=COLOURS["scan"],
                              label=f"LiDAR returns, last step ({len(pts)} of {log.angles.size} beams)"))  # fmt: skip
    _legend(ax, handles)
    return fig


def plot_episode(
    mcap_path: str | PathLike[str],
    out_png: str | PathLike[str] | None = None,
    *,
    dpi: float = DPI,
    success_radius_m: float | None = None,
    robot_radius_m: float | None = None,
) -> Path:
    """Draws one episode log as a PNG: what happened, on the scene's map.

    The picture, in world metres (x right, y up): the scene's occupancy map (obstacles dark), the trajectory of the
    robot's centre, the start (with its heading) and the goal, the success circle around the goal, the footprint
    disc at the last pose, a cross on the final pose of a collision, and the last step's LiDAR returns as dots
    (beams without return dropped). The title gives the scene, the outcome and the time it ended. A damaged log
    (truncated by a killed run) is drawn up to the damage, and the title says so.

    Args:
        mcap_path: An episode log written by ``scenebench run`` or a ``NavEnv`` with ``log_dir``.
        out_png: The PNG to write (default: the log's path with suffix ``.png``).
        dpi: Resolution, dots per inch.
        success_radius_m: Success radius, m (default: the run manifest's; not drawn when unknown).
        robot_radius_m: Footprint radius, m (default: the run manifest's robot's, else the default robot's).

    Returns:
        The PNG written.

    Raises:
        LogFormatError: the file is not a readable episode log (named).
        BenchmarkError: the PNG cannot be written (named).
    """
    mcap_path = Path(mcap_path)
    log = read_episode(mcap_path, partial=True)
    found = protocol_figures(mcap_path, log)
    radius = found.success_radius_m if success_radius_m is None else success_radius_m
    robot = found.robot_radius_m if robot_radius_m is None else robot_radius_m
    fig = episode_figure(log, success_radius_m=radius, robot_radius_m=robot, dpi=dpi,
                         footprint_assumed=found.assumed and robot_radius_m is None)  # fmt: skip
    return _save(fig, mcap_path.with_suffix(".png") if out_png is None else Path(out_png), dpi)


def _save(fig: Figure, path: Path, dpi: float) -> Path:
    try:
        fig.savefig(path, dpi=dpi)
    except OSError as err:
        raise BenchmarkError(f"cannot write {str(path)!r} ({err.strerror}); choose a writable --out") from None
    return path


def _run_rows(run_dir: Path) -> list[dict[str, Any]]:
    if not (run_dir / JOURNAL).is_file():
        raise BenchmarkError(
            f"{str(run_dir)!r} is not a run folder (no {JOURNAL}); give the --out folder of `scenebench run`"
        )
    rows = read_journal(run_dir)
    if not rows:
        raise BenchmarkError(f"run {str(run_dir)!r} has no finished episodes yet; finish it with `scenebench run "
                             "--resume`")  # fmt: skip
    if not any(row.get("mcap") for row in rows):
        raise BenchmarkError(
            f"run {str(run_dir)!r} has no MCAP logs (it ran with --no-mcap): rerun `scenebench run` without --no-mcap "
            "into a new --out folder to plot its trajectories"
        )
    return rows


def run_figure(
    run_dir: str | PathLike[str],
    scene: str | None = None,
    *,
    dpi: float = DPI,
    resolution: float = DEFAULT_RESOLUTION,
) -> Figure:
    """The figure of every logged trajectory of one scene of a run (see :func:`plot_run`).

    Args:
        run_dir: A ``scenebench run --out`` folder.
        scene: Scene id (None: the run's only scene).
        dpi: Figure resolution, dots per inch.
        resolution: Cell size of the drawn occupancy map, m/px.

    Returns:
        The figure; ``fig.axes[0]`` is the map, in metres.

    Raises:
        BenchmarkError: not a run folder, a run without MCAP logs (it says to rerun without ``--no-mcap``), or a
            scene the run does not hold (the ones it holds are listed).
    """
    run_dir = Path(run_dir)
    rows = _run_rows(run_dir)
    scenes = sorted({str(row["scene"]) for row in rows})
    if scene is None:
        if len(scenes) != 1:
            raise BenchmarkError(f"run {str(run_dir)!r} holds {len(scenes)} scenes {scenes[:30]}; pick one with "
                                 "--scene")  # fmt: skip
        scene = scenes[0]
    if scene not in scenes:
        raise BenchmarkError(f"run {str(run_dir)!r} has no scene {scene!r}; its scenes: {scenes[:30]}")
    mine = sorted((row for row in rows if str(row["scene"]) == scene), key=lambda row: int(row["episode"]))
    logs: list[tuple[dict[str, Any], EpisodeLog]] = []
    for row in mine:
        path = run_dir / str(row["mcap"]) if row.get("mcap") else None
        if path is None or not path.is_file():
            continue
        logs.append((row, read_episode(path, partial=True)))
    if not logs:
        outcomes = dict(Counter(str(r["outcome"]) for r in mine))
        raise BenchmarkError(f"no episode of scene {scene!r} in run {str(run_dir)!r} has an MCAP log (its {len(mine)} "
                             f"rows: {outcomes}); rerun the scene with `scenebench run`")  # fmt: skip
    first = logs[0][1]
    policy = str(mine[0].get("policy", ""))
    suite = str(mine[0].get("suite", ""))
    counts = Counter(str(row["outcome"]) for row, _ in logs)
    wins = sum(row["outcome"] == "success" for row in mine)
    title = f"{suite} scene {scene}: {len(mine)} episodes, SR {wins / len(mine):.2f}\n{policy}"
    fig, ax = _map_figure(first.scene, title, dpi, resolution)
    for row, log in logs:
        if not log.steps:
            continue
        colour = OUTCOME_COLOURS.get(str(row["outcome"]), OUTCOME_COLOURS["error"])
        ax.plot(log.poses[:, 0], log.poses[:, 1], "-", lw=1.3, alpha=0.8, color=colour, zorder=3)
        if row["outcome"] == "collision":
            ax.plot(log.poses[-1, 0], log.poses[-1, 1], "x", ms=7, mew=2, color=colour, zorder=4)
    starts = np.array([log.poses[0, :2] for _, log in logs if log.steps]).reshape(-1, 2)
    goals = np.array([log.goal for _, log in logs])
    ax.plot(starts[:, 0], starts[:, 1], "o", ms=7, color=COLOURS["start"], mec="white", mew=0.8, zorder=6)
    ax.plot(goals[:, 0], goals[:, 1], "*", ms=11, color=COLOURS["goal"], mec="white", mew=0.6, zorder=7)
    handles: list[Any] = [Patch(facecolor=COLOURS["obstacle"], label="obstacle")]
    for outcome, colour in OUTCOME_COLOURS.items():
        if outcome != "error" or counts[outcome]:
            handles.append(Line2D([], [], color=colour, lw=2, label=f"{outcome} ({counts[outcome]})"))
    if any(row["outcome"] == "collision" for row, _ in logs):
        handles.append(Line2D([], [], ls="", marker="x", mew=2, color=OUTCOME_COLOURS["collision"],
                              label="collision pose"))  # fmt: skip
    handles.append(Line2D([], [], ls="", marker="o", ms=7, color=COLOURS["start"], mec="white", label="start"))
    handles.append(Line2D([], [], ls="", marker="*", ms=10, color=COLOURS["goal"], mec="white", label="goal"))
    if len(logs) < len(mine):
        handles.append(Patch(facecolor="none", edgecolor="none", label=f"{len(mine) - len(logs)} episode(s) not "
                             "drawn: no log"))  # fmt: skip
    _legend(ax, handles)
    return fig


def plot_run(
    run_dir: str | PathLike[str],
    scene: str | None = None,
    out_png: str | PathLike[str] | None = None,
    *,
    dpi: float = DPI,
) -> Path:
    """Draws every logged trajectory of one scene of a run as a PNG, coloured by outcome.

    Reads the run's journal (``episodes.jsonl``: one row per episode with its ``outcome`` and the path of its log,
    ``mcap/<scene>/episode_XXXX.mcap``) and each episode's log. The picture, in world metres: the scene's map, each
    trajectory in its outcome's colour (:data:`OUTCOME_COLOURS`; a cross where a collision ended), every start and
    goal, and a legend with the count of each outcome. Episodes whose row has no log (the policy never loaded) are
    counted in the legend as not drawn.

    Args:
        run_dir: A ``scenebench run --out`` folder, run with MCAP logs (the default).
        scene: Scene id (None: the run's only scene).
        out_png: The PNG to write (default: ``run_dir/trajectories_<scene>.png``).
        dpi: Resolution, dots per inch.

    Returns:
        The PNG written.

    Raises:
        BenchmarkError: see :func:`run_figure`; also a PNG that cannot be written.
    """
    fig = run_figure(run_dir, scene, dpi=dpi)
    if out_png is None:
        scene = scene if scene is not None else sorted({str(r["scene"]) for r in read_journal(Path(run_dir))})[0]
        out_png = Path(run_dir) / f"trajectories_{scene}.png"
    return _save(fig, Path(out_png), dpi)
