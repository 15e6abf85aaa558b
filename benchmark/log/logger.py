"""The episode logger: one episode, one MCAP file that Foxglove opens as is (layout in
:mod:`benchmark.log.contract`), written through :class:`benchmark.log.mcap_writer.EpisodeWriter`.

Speed: the per-step messages are serialised by hand (constant fields encoded once, :mod:`benchmark.log.wire`, the
stock encoder's bytes) and written as one batch per step; ``perf/mcap_log.py`` measures it. The logger always
finishes the file (``close`` in ``__exit__``), so an episode that raised leaves a complete file; a process that was
killed leaves a file without summary whose complete chunks are still readable.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping
from functools import cache
from importlib.metadata import PackageNotFoundError, version
from os import PathLike
from pathlib import Path
from typing import Any, BinaryIO

import numpy as np
import zstandard
from foxglove_schemas_protobuf.FrameTransform_pb2 import FrameTransform
from foxglove_schemas_protobuf.Grid_pb2 import Grid
from foxglove_schemas_protobuf.LaserScan_pb2 import LaserScan
from foxglove_schemas_protobuf.PackedElementField_pb2 import PackedElementField
from foxglove_schemas_protobuf.PoseInFrame_pb2 import PoseInFrame
from foxglove_schemas_protobuf.Vector2_pb2 import Vector2

from benchmark.errors import LogFormatError, ObservationError
from benchmark.log.contract import (
    BASE_FRAME,
    CELL_TYPES,
    COMPRESSIONS,
    LAYER_NAMES_3,
    LOG_FORMAT_VERSION,
    LOG_METADATA,
    MAP_DTYPES,
    TOPICS,
    USER_METADATA,
    WORLD_FRAME,
    ZSTD_LEVEL,
    schema_record,
)
from benchmark.log.entities import scene_update
from benchmark.log.mcap_writer import EpisodeWriter, bounded_put
from benchmark.log.wire import (
    encode_pose_in_frame_pose,
    encode_tf_pose,
    pose_message,
    stamp_field,
    tag,
    timestamp_message,
    varint,
)
from scenegen.scene import Scene, scene_to_json

__all__ = ["EpisodeLogger"]

# Bit patterns of 1.0: a float map whose words are all 0 or this is binary and packs into uint8 without loss
# (-0.0 and NaN are other words, so they keep the float path and their exact bits).
_ONE_BITS = {np.dtype(np.float32): (np.uint32, 0x3F800000), np.dtype(np.float64): (np.uint64, 0x3FF0000000000000)}


@cache  # importlib.metadata scans the installed distributions: ~0.5 ms a call
def _package_version() -> str:
    try:
        return version("scenebench")
    except PackageNotFoundError:
        return "unknown"


# Per-process caches of what every episode of a run repeats (bounded, see bounded_put).
_SCENE_RECORDS: dict[str, tuple[str, bytes]] = {}
_ANGLES_JSON: dict[bytes, str] = {}


def _scene_records(scene: Scene) -> tuple[str, bytes]:
    """(scene JSON, serialised SceneUpdate) of ``scene``, cached by its content hash (both depend on content only)."""
    key = scene.content_hash
    hit = _SCENE_RECORDS.get(key)
    if hit is None:
        hit = bounded_put(_SCENE_RECORDS, key, (scene_to_json(scene), scene_update(scene).SerializeToString()))
    return hit


def _angles_json(angles: np.ndarray) -> str:
    """The exact beam angles as JSON (float64 repr), cached: every episode of a run has the same sensor."""
    key = angles.tobytes()
    hit = _ANGLES_JSON.get(key)
    if hit is None:
        hit = bounded_put(_ANGLES_JSON, key, json.dumps(angles.tolist()))
    return hit


class EpisodeLogger:
    """Writes one episode to one MCAP file with Foxglove protobuf schemas (topics in :mod:`benchmark.log.contract`).

    Use as a context manager; the file is always finished (``close`` in ``__exit__``), even when the episode
    raised, so it stays readable::

        with EpisodeLogger(path, scene=scene, metadata=meta, lidar_angles=angles, range_max=3.5, goal=goal) as log:
            for ...:
                log.log_step(t, pose, ranges, (v, w), local_map)
            log.log_outcome({"outcome": "success", "steps": n}, t)

    Args:
        path: Output file (``.mcap``); an existing file there is replaced.
        scene: The static scene, logged once on ``/scene`` and as JSON in the ``scenebench.log`` record.
        metadata: Run metadata (scene, suite, seed, policy, package version, ...), str -> str, written verbatim
            as the ``scenebench`` metadata record.
        lidar_angles: (N,) beam angles, rad, counter-clockwise from the robot's forward axis.
        range_max: LiDAR maximum range, m (the range of a beam without return).
        goal: Goal (x, y) in the world frame, m.
        local_map_resolution: Local-map cell size R, m/px.
        compression: Chunk compression, ``"zstd"``, ``"lz4"`` or ``"none"``.
        chunk_size: Uncompressed chunk size, bytes; a killed process loses at most the last chunk.
        zstd_level: zstd level of the chunks (``compression="zstd"``): higher is smaller and slower.

    Raises:
        LogFormatError: A bad argument (named, with the value), or a metadata value that is not a str.
        OSError: The file cannot be created.
    """

    def __init__(
        self,
        path: str | PathLike[str],
        *,
        scene: Scene,
        metadata: Mapping[str, str],
        lidar_angles: np.ndarray,
        range_max: float,
        goal: tuple[float, float],
        local_map_resolution: float = 0.05,
        compression: str = "zstd",
        chunk_size: int = 1 << 20,
        zstd_level: int = ZSTD_LEVEL,
    ) -> None:
        self.path = Path(path)
        angles = np.asarray(lidar_angles, dtype=np.float64)
        if angles.ndim != 1 or angles.size == 0 or not np.isfinite(angles).all():
            raise LogFormatError(f"lidar_angles must be a non-empty 1-D array of finite radians, got {angles!r}")
        if not (math.isfinite(range_max) and range_max > 0):
            raise LogFormatError(f"range_max {range_max!r} must be a positive number of metres")
        if not (math.isfinite(local_map_resolution) and local_map_resolution > 0):
            raise LogFormatError(f"local_map_resolution {local_map_resolution!r} must be a positive m/px")
        if len(goal) != 2 or not all(math.isfinite(float(g)) for g in goal):
            raise LogFormatError(f"goal {goal!r} must be a finite (x, y) pair in metres")
        goal_xy = (float(goal[0]), float(goal[1]))
        if compression not in COMPRESSIONS:
            raise LogFormatError(f"compression {compression!r} is unknown; use one of {sorted(COMPRESSIONS)}")
        if not (isinstance(zstd_level, int) and -(1 << 17) <= zstd_level <= zstandard.MAX_COMPRESSION_LEVEL):
            raise LogFormatError(
                f"zstd_level {zstd_level!r} must be an integer in [-131072, {zstandard.MAX_COMPRESSION_LEVEL}] (default"
                f" {ZSTD_LEVEL}; negative is faster and larger)"
            )
        for key, value in metadata.items():
            if not isinstance(key, str) or not isinstance(value, str):
                raise LogFormatError(
                    f"metadata {key!r}: {value!r} must map str to str; pass str(value) (MCAP metadata is text)"
                )
        self._n_beams = angles.size
        # A beam at range_max has no return; it is logged as +inf (what Foxglove and ROS take for "no return":
        # a finite range_max draws a false ring). Compared in the ranges' own precision: float32 ranges hold
        # float32(range_max). Indexed by "ranges are float32".
        self._no_return = (float(range_max), float(np.float32(range_max)))
        self._resolution = float(local_map_resolution)
        self._map_layout: tuple[tuple[int, ...], np.dtype] | None = None
        self._closed = False

        if self.path.is_file() and not self.path.is_symlink():
            # A new file instead of truncating the old one: ext4 flushes a truncated-and-rewritten file on close
            # (auto_da_alloc), which made overwriting an episode log ~4x slower than writing a new one.
            self.path.unlink()
        self._file: BinaryIO = open(self.path, "wb")
        try:
            self._writer = EpisodeWriter(self._file, chunk_size=chunk_size, compression=compression,
                                          zstd_level=zstd_level)  # fmt: skip
            self._writer.start(library=f"scenebench/{_package_version()} mcap-python")
            self._schema_ids: dict[str, int] = {}
            self._channels = {topic: self._register(topic, schema) for topic, schema in TOPICS.items()}
            scene_json, scene_bytes = _scene_records(scene)
            self._writer.add_metadata(USER_METADATA, metadata)
            self._writer.add_metadata(
                LOG_METADATA,
                {
                    "format_version": str(LOG_FORMAT_VERSION),
                    "writer": f"scenebench {_package_version()}",
                    "lidar_angles": _angles_json(angles),
                    "range_max": repr(float(range_max)),
                    "goal": json.dumps(goal_xy),
                    "local_map_resolution": repr(self._resolution),
                    "scene_id": scene.id,
                    "scene_json": scene_json,
                    "time": "simulated, ns since episode start (log_time == publish_time)",
                },
            )
            goal_msg = PoseInFrame(
                timestamp=timestamp_message(0), frame_id=WORLD_FRAME, pose=pose_message(*goal_xy, 0.0)
            )
            self._writer.add_messages(
                0, ((self._channels["/scene"], scene_bytes), (self._channels["/goal"], goal_msg.SerializeToString()))
            )
            self._build_templates(angles)
        except BaseException:
            self.close()
            raise

    def _register(self, topic: str, schema_name: str, metadata: Mapping[str, str] | None = None) -> int:
        """Registers ``topic`` with its schema (each schema once) and returns the channel id."""
        if topic == "/local_map" and metadata is None:
            return 0  # registered with the first map, whose shape and dtype go into the channel metadata
        encoding, data = schema_record(schema_name)
        schema_id = self._schema_ids.get(schema_name)
        if schema_id is None:
            schema_id = self._schema_ids[schema_name] = self._writer.register_schema(schema_name, encoding, data)
        message_encoding = "json" if encoding == "jsonschema" else "protobuf"
        return self._writer.register_channel(topic, message_encoding, schema_id, metadata or {})

    def _build_templates(self, angles: np.ndarray) -> None:
        """The constant bytes of the hand-encoded per-step messages (a protobuf message is the concatenation of its
        fields, so constant fields are encoded once and each step adds timestamp, pose, ranges or cells)."""
        self._tf_frames = FrameTransform(parent_frame_id=WORLD_FRAME, child_frame_id=BASE_FRAME).SerializeToString()
        self._pose_frame = PoseInFrame(frame_id=WORLD_FRAME).SerializeToString()
        head = LaserScan(
            frame_id=BASE_FRAME,
            pose=pose_message(0.0, 0.0, 0.0),
            # Foxglove spaces the beams evenly from start_angle to end_angle: the last angle unwrapped, so a 360-degree
            # scan whose angles wrap at pi (0 .. 180, -179 .. -1 degrees) spans 0 .. 359 degrees, not one degree.
            start_angle=float(angles[0]),
            end_angle=float(np.unwrap(angles)[-1]),
        )
        # Per step: the timestamp field (1) before this head, the ranges (field 6, packed doubles) after it.
        self._scan_head = head.SerializeToString() + tag(LaserScan.RANGES_FIELD_NUMBER) + varint(8 * self._n_beams)
        channels = self._channels
        self._step_channels = (channels["/tf"], channels["/robot/pose"], channels["/scan"], channels["/cmd_vel"])

    def log_step(
        self,
        t: float,
        pose: tuple[float, float, float],
        ranges: np.ndarray,
        command: tuple[float, float],
        local_map: np.ndarray | None = None,
    ) -> None:
        """Logs one control step on ``/tf``, ``/robot/pose``, ``/scan``, ``/cmd_vel`` and ``/local_map``.

        Args:
            t: Simulated time, s (>= 0); messages get ``log_time = publish_time = round(t * 1e9)`` ns.
            pose: Robot (x, y, yaw) in the world frame, m and rad.
            ranges: (N,) ranges in m, N = len(lidar_angles); float32 reads back bit for bit. A range at or beyond
                ``range_max`` (no return) is logged as +inf and reads back as ``range_max``.
            command: (v, w) applied at this step, m/s and rad/s.
            local_map: (C, H, W) or (H, W) local map in the agent frame (DESIGN.md section 3), uint8, bool,
                float32 or float64; stored losslessly. Optional per step (e.g. every k-th step only).

        Raises:
            LogFormatError: The logger is closed, or t is negative or not finite.
            ObservationError: ``ranges`` or ``local_map`` has the wrong shape, or the map a different shape or
                dtype than the episode's first map.
        """
        ns = self._open_time("log_step", t)
        ranges = np.asarray(ranges)
        if ranges.shape != (self._n_beams,):
            raise ObservationError(
                f"ranges has shape {ranges.shape}, expected ({self._n_beams},) to match lidar_angles"
            )
        x, y, yaw = float(pose[0]), float(pose[1]), float(pose[2])
        qz, qw = math.sin(0.5 * yaw), math.cos(0.5 * yaw)
        stamp = stamp_field(ns)
        # The map is encoded (and checked) before anything is written, so a rejected step leaves no trace.
        grid = None if local_map is None else self._grid_bytes(local_map, stamp)

        v, w = float(command[0]), float(command[1])
        if math.isfinite(v) and math.isfinite(w):
            # json.dumps writes floats with repr; formatting directly is the same text, three times faster.
            cmd = f'{{"v": {v!r}, "w": {w!r}}}'.encode()
        else:
            cmd = json.dumps({"v": v, "w": w}).encode()
        scan = ranges.astype("<f8")
        scan[scan >= self._no_return[ranges.dtype == np.float32]] = np.inf
        tf_channel, pose_channel, scan_channel, cmd_channel = self._step_channels
        messages = [
            (tf_channel, b"".join((stamp, self._tf_frames, encode_tf_pose(x, y, qz, qw)))),
            (pose_channel, b"".join((stamp, self._pose_frame, encode_pose_in_frame_pose(x, y, qz, qw)))),
            # float32 ranges widen exactly to the schema's doubles; the array's buffer joins without a bytes copy.
            (scan_channel, b"".join((stamp, self._scan_head, scan))),
            (cmd_channel, cmd),
        ]
        if grid is not None:
            messages.append((self._channels["/local_map"], grid))
        self._writer.add_messages(ns, messages)

    def _open_time(self, call: str, t: float) -> int:
        """``t`` s as the message time in ns, after checking that the logger is open and ``t`` a time."""
        if self._closed:
            raise LogFormatError(f"{self.path}: {call} after close(); the episode log is already finished")
        try:
            ns = round(t * 1e9)
        except (ValueError, OverflowError):
            raise LogFormatError(f"t {t!r} must be a finite simulated time in seconds") from None
        if ns < 0:
            raise LogFormatError(f"t {t!r} must be >= 0 s (simulated time since the episode start)")
        return ns

    def _grid_bytes(self, local_map: np.ndarray, stamp: bytes) -> bytes:
        m = np.asarray(local_map)
        if not m.dtype.isnative:
            m = m.astype(m.dtype.newbyteorder("="))
        if self._map_layout is None:
            self._start_maps(m)
        elif (m.shape, m.dtype) != self._map_layout:
            shape, dtype = self._map_layout
            raise ObservationError(
                f"local_map has shape {m.shape} and dtype {m.dtype}; this episode's maps are {shape} {dtype}"
            )
        cube = np.ascontiguousarray(m).reshape(self._map_chw)
        if cube.dtype in _ONE_BITS:
            word, one = _ONE_BITS[cube.dtype]
            bits = cube.view(word)
            ones = bits == one
            if np.count_nonzero(bits) == np.count_nonzero(ones):
                cube = ones
        elif cube.dtype == np.bool_:
            cube = cube.view(np.uint8)
        cells = self._cells.get(cube.dtype)
        if cells is None:
            cells = self._cells[cube.dtype] = np.empty(self._map_hwc, dtype=cube.dtype.newbyteorder("<"))
        # Grid row j is image row H-1-j (+y up); layers interleaved per cell. One strided copy per layer is
        # several times faster than a transposed copy of the whole cube.
        for k in range(self._map_hwc[2]):
            cells[:, :, k] = cube[k, ::-1]
        head, data_key = self._grid_heads[cube.dtype]
        return b"".join((stamp, head, data_key, cells.data.cast("B")))

    def _start_maps(self, m: np.ndarray) -> None:
        if m.ndim not in (2, 3) or m.dtype.name not in MAP_DTYPES or 0 in m.shape:
            raise ObservationError(
                f"local_map has shape {m.shape} and dtype {m.dtype}; expected (C, H, W) or (H, W) of {MAP_DTYPES}"
            )
        self._map_layout = (m.shape, m.dtype)
        self._map_chw = m.shape if m.ndim == 3 else (1, *m.shape)
        c, h, w = self._map_chw
        self._map_hwc = (h, w, c)
        layers = LAYER_NAMES_3 if c == 3 else tuple(f"layer{k}" for k in range(c))
        channel_meta = {
            "dtype": m.dtype.name,
            "shape": json.dumps(list(m.shape)),
            "layers": ",".join(layers),
            "resolution": repr(self._resolution),
        }
        self._channels["/local_map"] = self._register("/local_map", TOPICS["/local_map"], channel_meta)
        self._cells: dict[np.dtype, np.ndarray] = {}
        # Per cell type, everything before the timestamp and the key and length of the cell data (constant: all
        # maps of an episode share a shape). Binary maps travel as UINT8 (bool and uint8 too).
        self._grid_heads: dict[np.dtype, tuple[bytes, bytes]] = {}
        for dtype, cell_type in (
            (np.dtype(np.bool_), PackedElementField.UINT8),
            (np.dtype(np.uint8), PackedElementField.UINT8),
            (np.dtype(np.float32), PackedElementField.FLOAT32),
            (np.dtype(np.float64), PackedElementField.FLOAT64),
        ):
            size = CELL_TYPES[cell_type].itemsize
            grid = Grid(
                frame_id=BASE_FRAME,
                pose=pose_message(-0.5 * w * self._resolution, -0.5 * h * self._resolution, 0.0),
                column_count=w,
                cell_size=Vector2(x=self._resolution, y=self._resolution),
                row_stride=w * c * size,
                cell_stride=c * size,
                fields=[PackedElementField(name=n, offset=k * size, type=cell_type) for k, n in enumerate(layers)],
            )
            data_key = tag(Grid.DATA_FIELD_NUMBER) + varint(h * w * c * size)
            self._grid_heads[dtype] = (grid.SerializeToString(), data_key)

    def log_outcome(self, outcome: Mapping[str, Any], t: float) -> None:
        """Logs the episode outcome as JSON on ``/outcome``.

        Args:
            outcome: JSON-compatible mapping, e.g. ``{"outcome": "success", "steps": 120, "time_s": 12.0}``;
                numpy scalars and arrays are converted. NaN and infinity are rejected (JSON has neither).
            t: Simulated time of the episode end, s.

        Raises:
            LogFormatError: The logger is closed, t is bad, or the outcome is not JSON-serialisable.
        """
        ns = self._open_time("log_outcome", t)
        try:
            text = json.dumps(dict(outcome), allow_nan=False, default=_json_default)
        except (TypeError, ValueError) as err:
            raise LogFormatError(
                f"outcome {outcome!r} is not JSON ({err}); use str, numbers, lists, dicts and None for missing values"
            ) from None
        self._writer.add_messages(ns, ((self._channels["/outcome"], text.encode()),))

    def close(self) -> None:
        """Finishes the file (chunks, summary, indexes, footer) and closes it; calling it again does nothing."""
        if self._closed:
            return
        self._closed = True
        try:
            if hasattr(self, "_writer"):
                self._writer.finish()
        finally:
            self._file.close()

    def __enter__(self) -> EpisodeLogger:
        return self

    def __exit__(self, *exc_info: object) -> None:
        self.close()


def _json_default(value: Any) -> Any:
    if isinstance(value, np.generic | np.ndarray):
        return value.tolist()
    raise TypeError(f"{type(value).__name__} {value!r} is not JSON-serialisable")

