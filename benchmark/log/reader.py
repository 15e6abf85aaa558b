"""Reading an episode log back (:func:`read_episode`): one sequential pass, arrays out.

Reading is ``mcap.stream_reader.StreamReader`` with CRC checks (the machinery behind
``make_reader(...).iter_messages()`` on unindexed files), protobuf messages decoded by
``mcap_protobuf.decoder.DecoderFactory`` from the schemas stored in the file, so any log that follows
:mod:`benchmark.log.contract` reads, whoever wrote it. A truncated or corrupt file raises
:class:`~benchmark.errors.LogFormatError` naming the path; ``read_episode(path, partial=True)`` instead returns
the steps before the damage with ``complete=False`` and the reason in ``damage``. Empty and non-MCAP files
always raise.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from os import PathLike
from pathlib import Path
from typing import Any

import numpy as np
from mcap.records import Channel, Footer, Message, Metadata, Schema
from mcap.stream_reader import StreamReader
from mcap_protobuf.decoder import DecoderFactory

from benchmark.errors import LogFormatError
from benchmark.log.contract import CELL_TYPES, LOG_METADATA, MAGIC, TOPICS, USER_METADATA
from scenegen.scene import Scene, scene_from_json

__all__ = ["EpisodeLog", "read_episode"]


@dataclass(frozen=True)
class EpisodeLog:
    """An episode read back from its MCAP file (arrays are read-only).

    Attributes:
        times: (T,) simulated step times, s, float64 (``log_time / 1e9``).
        poses: (T, 3) robot (x, y, yaw) in the world frame, m and rad; yaw in (-pi, pi].
        scans: (T, N) ranges, m, float32.
        angles: (N,) beam angles, rad, float64, exactly as given to the logger.
        commands: (T, 2) commands (v, w), m/s and rad/s, float64.
        goal: (2,) goal (x, y) in the world frame, m.
        local_maps: (M, C, H, W) (or (M, H, W) when 2-D maps were logged) in the logged dtype, or None when no
            map was logged; M <= T, since a map may be logged on every step or on some of them.
        local_map_steps: (M,) int64 index into the step arrays of each map (``times[local_map_steps]``), or None.
        outcome: The logged outcome dict, or None if none was logged.
        metadata: The caller's run metadata (the ``scenebench`` record).
        scene: The logged scene.
        range_max: LiDAR maximum range, m.
        local_map_resolution: Local-map cell size, m/px.
        complete: False when the file was damaged and this is the readable prefix (``read_episode(partial=True)``).
        damage: Why reading stopped early, or None for a complete file.
    """

    times: np.ndarray
    poses: np.ndarray
    scans: np.ndarray
    angles: np.ndarray
    commands: np.ndarray
    goal: np.ndarray
    local_maps: np.ndarray | None
    local_map_steps: np.ndarray | None
    outcome: dict[str, Any] | None
    metadata: dict[str, str]
    scene: Scene
    range_max: float
    local_map_resolution: float
    complete: bool = True
    damage: str | None = None

    @property
    def steps(self) -> int:
        """Number of logged steps T."""
        return len(self.times)


class _Collector:
    """Decodes records of one sequential pass into per-topic lists."""

    def __init__(self) -> None:
        self.schemas: dict[int, Schema] = {}
        self.channels: dict[int, Channel] = {}
        self.decoders: dict[int, Any] = {}
        self.factory = DecoderFactory()
        self.metadata: dict[str, dict[str, str]] = {}
        self.times: list[int] = []
        self.scans: list[np.ndarray] = []
        self.poses: list[tuple[float, float, float]] = []
        self.tf_count = 0
        self.commands: list[tuple[float, float]] = []
        self.maps: list[np.ndarray] = []
        self.map_steps: list[int] = []
        self.map_layout: tuple[tuple[int, ...], np.dtype] | None = None
        self.goal: tuple[float, float] | None = None
        self.outcome: dict[str, Any] | None = None
        self.footer = False

    def add(self, record: Any) -> None:
        if isinstance(record, Message):
            self.message(record)
        elif isinstance(record, Schema):
            self.schemas[record.id] = record
        elif isinstance(record, Channel):
            self.channels[record.id] = record
        elif isinstance(record, Metadata):
            self.metadata[record.name] = dict(record.metadata)
        elif isinstance(record, Footer):
            self.footer = True

    def decoded(self, record: Message, channel: Channel) -> Any:
        decode = self.decoders.get(channel.id)
        if decode is None:
            schema = self.schemas[channel.schema_id]
            expected = TOPICS[channel.topic]
            if schema.name != expected:
                raise LogFormatError(f"channel {channel.topic} has schema {schema.name!r}, expected {expected!r}")
            if channel.message_encoding == "json":
                decode = json.loads
            else:
                decode = self.factory.decoder_for(channel.message_encoding, schema)
                if decode is None:
                    raise LogFormatError(f"channel {channel.topic}: no decoder for {channel.message_encoding!r}")
            self.decoders[channel.id] = decode
        return decode(record.data)

    def message(self, record: Message) -> None:
        channel = self.channels[record.channel_id]
        topic = channel.topic
        if topic not in TOPICS:
            return  # a channel added by another tool: not ours to interpret
        msg = self.decoded(record, channel)
        if topic == "/scan":
            self.times.append(record.log_time)
            self.scans.append(np.array(msg.ranges, dtype=np.float32))
        elif topic == "/robot/pose":
            p, q = msg.pose.position, msg.pose.orientation
            yaw = math.atan2(2.0 * q.w * q.z, q.w * q.w - q.z * q.z)
            self.poses.append((p.x, p.y, yaw))
        elif topic == "/tf":
            self.tf_count += 1
        elif topic == "/cmd_vel":
            self.commands.append((float(msg["v"]), float(msg["w"])))
        elif topic == "/local_map":
            # A step's map follows its scan in the file, so it belongs to the latest scan.
            self.maps.append(self.local_map(msg, channel))
            self.map_steps.append(len(self.times) - 1)
        elif topic == "/goal":
            self.goal = (msg.pose.position.x, msg.pose.position.y)
        elif topic == "/outcome":
            self.outcome = msg

    def local_map(self, grid: Any, channel: Channel) -> np.ndarray:
        if self.map_layout is None:
            shape = tuple(json.loads(channel.metadata["shape"]))
            self.map_layout = (shape, np.dtype(channel.metadata["dtype"]))
        shape, dtype = self.map_layout
        c, h, w = shape if len(shape) == 3 else (1, *shape)
        cell = CELL_TYPES[grid.fields[0].type]
        if len(grid.fields) != c or grid.column_count != w or grid.cell_stride != c * cell.itemsize:
            raise LogFormatError(f"/local_map grid layout does not match the channel's shape {shape}")
        cells = np.frombuffer(grid.data, dtype=cell).reshape(h, w, c)
        return cells.transpose(2, 0, 1)[:, ::-1, :].astype(dtype).reshape(shape)


def read_episode(path: str | PathLike[str], *, partial: bool = False) -> EpisodeLog:
    """Reads an episode log written by :class:`EpisodeLogger`.

    Args:
        path: The ``.mcap`` file.
        partial: If True, a truncated or corrupt file returns the steps before the damage (``complete=False``,
            reason in ``damage``) instead of raising.

    Returns:
        The episode as arrays (see :class:`EpisodeLog`).

    Raises:
        LogFormatError: (naming the path) the file is missing, empty, not MCAP, not a scenebench log, or (unless
            ``partial``) truncated or corrupt.
    """
    path = Path(path)
    try:
        stream = open(path, "rb")
    except OSError as err:
        raise LogFormatError(f"{path}: cannot open the episode log ({err.strerror})") from None
    with stream:
        head = stream.read(len(MAGIC))
        if not head:
            raise LogFormatError(f"{path}: the file is empty, not an MCAP episode log; rerun the episode")
        if head != MAGIC:
            raise LogFormatError(f"{path}: not an MCAP file (no MCAP magic at the start)")
        stream.seek(0)
        collector = _Collector()
        damage: str | None = None
        try:
            for record in StreamReader(stream, validate_crcs=True).records:
                collector.add(record)
        except Exception as err:  # any failure to parse means the bytes from here on are damaged
            damage = f"{type(err).__name__}: {err}" if str(err) else type(err).__name__
    if damage is None and not collector.footer:
        damage = "no footer"
    log_meta = collector.metadata.get(LOG_METADATA)
    if log_meta is None:
        problem = f" ({damage})" if damage else ""
        raise LogFormatError(f"{path}: not a scenebench episode log, no {LOG_METADATA!r} metadata record{problem}")
    n = min(len(collector.times), len(collector.poses), len(collector.commands), collector.tf_count)
    counts = {len(collector.times), len(collector.poses), len(collector.commands), collector.tf_count}
    if damage is None and len(counts) > 1:
        damage = f"per-step topics hold different message counts {sorted(counts)}"
    if damage is not None and not partial:
        raise LogFormatError(
            f"{path}: truncated or corrupt episode log ({damage}); {n} complete steps precede the damage: "
            "read_episode(path, partial=True) returns them"
        )
    try:
        return _assemble(collector, log_meta, n, damage)
    except (KeyError, ValueError, TypeError) as err:
        raise LogFormatError(f"{path}: bad {LOG_METADATA!r} metadata ({type(err).__name__}: {err})") from None


def _assemble(collector: _Collector, log_meta: dict[str, str], n: int, damage: str | None) -> EpisodeLog:
    angles = np.array(json.loads(log_meta["lidar_angles"]), dtype=np.float64)
    goal = collector.goal if collector.goal is not None else tuple(json.loads(log_meta["goal"]))
    maps = map_steps = None
    if collector.map_layout is not None:
        shape, dtype = collector.map_layout
        keep = sum(1 for k in collector.map_steps if k < n)
        maps = np.stack(collector.maps[:keep]) if keep else np.zeros((0, *shape), dtype=dtype)
        map_steps = np.array(collector.map_steps[:keep], dtype=np.int64)
    fields = {
        "times": np.array(collector.times[:n], dtype=np.float64) / 1e9,
        "poses": np.array(collector.poses[:n], dtype=np.float64).reshape(n, 3),
        "scans": _scans(collector.scans[:n], angles.size, float(log_meta["range_max"])),
        "angles": angles,
        "commands": np.array(collector.commands[:n], dtype=np.float64).reshape(n, 2),
        "goal": np.array(goal, dtype=np.float64),
        "local_maps": maps,
        "local_map_steps": map_steps,
    }
    for values in fields.values():
        if values is not None:
            values.flags.writeable = False
    return EpisodeLog(
        **fields,
        outcome=collector.outcome,
        metadata=collector.metadata.get(USER_METADATA, {}),
        scene=scene_from_json(log_meta["scene_json"], source="scenebench.log scene_json"),
        range_max=float(log_meta["range_max"]),
        local_map_resolution=float(log_meta["local_map_resolution"]),
        complete=damage is None,
        damage=damage,
    )


def _scans(scans: list[np.ndarray], beams: int, range_max: float) -> np.ndarray:
    """(T, N) float32 ranges; the +inf of a beam without return reads back as ``range_max``, as the env gave it."""
    if not scans:
        return np.zeros((0, beams), dtype=np.float32)
    out = np.stack(scans)
    out[np.isposinf(out)] = np.float32(range_max)
    return out
