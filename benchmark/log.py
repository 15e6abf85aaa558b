"""MCAP episode logs: one file per episode that Foxglove opens as is and that :func:`read_episode` reads back.

Every message carries ``log_time == publish_time == round(t * 1e9)``, the *simulated* time in ns (DESIGN.md
section 5), and the ``timestamp`` field of the Foxglove messages holds the same instant. Static messages (scene,
goal) are logged at time 0. Topics (schema, when) and frames:

* ``/scene`` (``foxglove.SceneUpdate``, once at t = 0): one entity ``obstacle/<i>`` per obstacle in frame
  ``world``, holding one primitive: a ``CubePrimitive`` for a wall/box (centre, yaw as a quaternion about z,
  size (length, width, height)), a ``CylinderPrimitive`` for a cylinder/post (size (2r, 2r, height)), or a
  ``TriangleListPrimitive`` for a polygon (the prism over it: top, bottom and side faces); every primitive
  stands on z = 0 and reaches the obstacle's height. Plus entity ``bounds``: a line loop around the floor.
* ``/goal`` (``foxglove.PoseInFrame``, once at t = 0): the goal (x, y, 0) in ``world``.
* ``/tf`` (``foxglove.FrameTransform``, every step): ``world`` -> ``base_link``, translation (x, y, 0), yaw about z.
* ``/robot/pose`` (``foxglove.PoseInFrame``, every step): the same pose, in ``world``.
* ``/scan`` (``foxglove.LaserScan``, every step): ranges (m) in frame ``base_link``; ``start_angle`` and
  ``end_angle`` are the first and last beam angles (rad, counter-clockwise from the robot's forward axis).
* ``/local_map`` (``foxglove.Grid``, on the steps given a map): the local map in frame ``base_link``
  (DESIGN.md section 3), one field per layer (``obstacle``, ``position``, ``goal`` for the 3-layer map,
  ``layer<k>`` otherwise), layers interleaved per cell.
* ``/cmd_vel`` (JSON, schema ``scenebench.Command``, every step): ``{"v": m/s, "w": rad/s}`` applied at t.
* ``/outcome`` (JSON, schema ``scenebench.Outcome``, once at the episode end): the caller's outcome dict
  (``outcome``, ``steps``, ...).

Protobuf channels carry the FileDescriptorSet of their message as schema (encoding ``protobuf``); JSON channels
a JSON Schema (encoding ``jsonschema``, message encoding ``json``).

Two metadata records: ``scenebench`` holds the caller's run metadata verbatim (scene, suite, seed, policy,
package version, ...); ``scenebench.log`` holds what the reader needs: format version, the exact beam angles
(JSON, float64), ``range_max``, goal, local-map resolution and the scene JSON (``scenegen.scene.scene_to_json``).

Choices worth knowing:

* Foxglove draws a LaserScan's beams evenly spaced from ``start_angle`` to ``end_angle``. For evenly spaced beams
  (every sensor of DESIGN.md section 3) that is exact; for any other layout the display is approximate, while
  :func:`read_episode` always returns the exact angles from the metadata record.
* LaserScan ranges are protobuf ``double``: float32 ranges widen exactly, so they read back bit for bit.
* The local map is lossless. Grid rows run along +y of ``base_link``, so image row 0 (the agent's left, DESIGN.md
  section 3) is the grid's last row; the grid origin sits at (-W R / 2, -H R / 2) so every cell lies under the
  pixel it came from. Binary float maps (every value exactly 0.0 or 1.0, the paper's case) are stored as UINT8
  cells; graded float maps as FLOAT32/FLOAT64 cells; uint8/bool maps as UINT8. The ``/local_map`` channel
  metadata records the caller's dtype and shape, so the reader returns the same dtype and the same bits. All
  maps of one episode share one shape and dtype; a map may be logged on every step or on a subset of them
  (``EpisodeLog.local_map_steps`` says which).
* Poses are stored as double position plus a quaternion; the reader returns yaw = atan2 of the quaternion,
  wrapped to (-pi, pi] and equal to the logged yaw within 1e-12 rad. Times read back as ``log_time / 1e9``.
* Speed: the logger serialises the per-step messages by hand (constant fields encoded once) and writes chunks with
  its own :class:`_EpisodeWriter`, which lays the file out byte for byte as ``mcap.writer.Writer`` does (a test
  replays a log through the stock writer); ``perf/mcap_log.py`` measures it and keeps the history of what paid.
* Chunks are zstd-compressed (level ``zstd_level``, default :data:`ZSTD_LEVEL`; 1 MiB uncompressed by default) with a
  CRC-32 each. A finished file has the full MCAP
  summary (schemas, channels, statistics, chunk and metadata indexes, summary offsets) and message indexes. The
  logger always finishes the file (``close`` in ``__exit__``), so an episode that raised leaves a complete file;
  a process that was killed leaves a file without summary whose complete chunks are still readable.
* Reading is one sequential pass (``mcap.stream_reader.StreamReader`` with CRC checks, the machinery behind
  ``make_reader(...).iter_messages()`` on unindexed files), protobuf messages decoded by
  ``mcap_protobuf.decoder.DecoderFactory`` from the schemas stored in the file. A truncated or corrupt file raises
  :class:`~benchmark.errors.LogFormatError` naming the path; ``read_episode(path, partial=True)`` instead returns
  the steps before the damage with ``complete=False`` and the reason in ``damage``. Empty and non-MCAP files
  always raise.
"""

from __future__ import annotations

import json
import math
import struct
import sys
import threading
import zlib
from array import array
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from functools import cache
from importlib.metadata import PackageNotFoundError, version
from os import PathLike
from pathlib import Path
from typing import Any, BinaryIO

import lz4.frame
import mapbox_earcut
import numpy as np
import zstandard
from foxglove_schemas_protobuf.Color_pb2 import Color
from foxglove_schemas_protobuf.FrameTransform_pb2 import FrameTransform
from foxglove_schemas_protobuf.Grid_pb2 import Grid
from foxglove_schemas_protobuf.LaserScan_pb2 import LaserScan
from foxglove_schemas_protobuf.LinePrimitive_pb2 import LinePrimitive
from foxglove_schemas_protobuf.PackedElementField_pb2 import PackedElementField
from foxglove_schemas_protobuf.Point3_pb2 import Point3
from foxglove_schemas_protobuf.Pose_pb2 import Pose
from foxglove_schemas_protobuf.PoseInFrame_pb2 import PoseInFrame
from foxglove_schemas_protobuf.Quaternion_pb2 import Quaternion
from foxglove_schemas_protobuf.SceneEntity_pb2 import SceneEntity
from foxglove_schemas_protobuf.SceneUpdate_pb2 import SceneUpdate
from foxglove_schemas_protobuf.TriangleListPrimitive_pb2 import TriangleListPrimitive
from foxglove_schemas_protobuf.Vector2_pb2 import Vector2
from foxglove_schemas_protobuf.Vector3_pb2 import Vector3
from google.protobuf.timestamp_pb2 import Timestamp
from mcap.data_stream import RecordBuilder
from mcap.opcode import Opcode
from mcap.records import (
    Channel,
    Chunk,
    ChunkIndex,
    DataEnd,
    Footer,
    Header,
    McapRecord,
    Message,
    Metadata,
    MetadataIndex,
    Schema,
    Statistics,
    SummaryOffset,
)
from mcap.stream_reader import StreamReader
from mcap_protobuf.decoder import DecoderFactory
from mcap_protobuf.schema import build_file_descriptor_set

from benchmark.errors import LogFormatError, ObservationError
from scenegen.scene import CIRCLE_KINDS, RECT_KINDS, Obstacle, Scene, scene_from_json, scene_to_json

__all__ = [
    "BASE_FRAME",
    "LOG_FORMAT_VERSION",
    "TOPICS",
    "WORLD_FRAME",
    "ZSTD_LEVEL",
    "EpisodeLog",
    "EpisodeLogger",
    "read_episode",
]

LOG_FORMAT_VERSION = 1
"""Version of the layout described in the module docstring; bump when a topic or field changes meaning."""

WORLD_FRAME = "world"
"""Fixed frame: the scene's lower-left corner, x right, y up (DESIGN.md section 2)."""
BASE_FRAME = "base_link"
"""Robot frame: x forward, y left, origin at the robot centre (also the LiDAR origin)."""

TOPICS: Mapping[str, str] = {
    "/scene": "foxglove.SceneUpdate",
    "/goal": "foxglove.PoseInFrame",
    "/tf": "foxglove.FrameTransform",
    "/robot/pose": "foxglove.PoseInFrame",
    "/scan": "foxglove.LaserScan",
    "/cmd_vel": "scenebench.Command",
    "/local_map": "foxglove.Grid",
    "/outcome": "scenebench.Outcome",
}
"""Topic -> schema name of every channel a log may hold."""

_PROTO_CLASSES = {
    "foxglove.SceneUpdate": SceneUpdate,
    "foxglove.PoseInFrame": PoseInFrame,
    "foxglove.FrameTransform": FrameTransform,
    "foxglove.LaserScan": LaserScan,
    "foxglove.Grid": Grid,
}
_MAGIC = b"\x89MCAP0\r\n"
_USER_METADATA = "scenebench"
_LOG_METADATA = "scenebench.log"
_STEP_TOPICS = ("/scan", "/tf", "/robot/pose", "/cmd_vel")
_COMPRESSIONS = ("zstd", "lz4", "none")
ZSTD_LEVEL = -1
"""Default zstd level of the chunks. On log chunks (float64 ranges and near-empty maps) the fast level -1 compresses
~35 % faster than the default 3 into ~6 % more bytes, and beats level 1 on both."""
_LAYER_NAMES_3 = ("obstacle", "position", "goal")
_MAP_DTYPES = ("uint8", "bool", "float32", "float64")
# Bit patterns of 1.0: a float map whose words are all 0 or this is binary and packs into uint8 without loss
# (-0.0 and NaN are other words, so they keep the float path and their exact bits).
_ONE_BITS = {np.dtype(np.float32): (np.uint32, 0x3F800000), np.dtype(np.float64): (np.uint64, 0x3FF0000000000000)}
_CELL_TYPES = {
    PackedElementField.UINT8: np.dtype(np.uint8),
    PackedElementField.FLOAT32: np.dtype("<f4"),
    PackedElementField.FLOAT64: np.dtype("<f8"),
}
_COLORS = {
    "wall": (0.55, 0.55, 0.6, 1.0),
    "box": (0.72, 0.53, 0.34, 1.0),
    "cylinder": (0.3, 0.5, 0.8, 1.0),
    "post": (0.3, 0.5, 0.8, 1.0),
    "polygon": (0.45, 0.7, 0.45, 1.0),
}
_COMMAND_SCHEMA = {
    "title": "scenebench.Command",
    "description": "Velocity command of the differential-drive robot applied at this step",
    "type": "object",
    "properties": {
        "v": {"type": "number", "description": "linear velocity, m/s"},
        "w": {"type": "number", "description": "angular velocity, rad/s, counter-clockwise"},
    },
    "required": ["v", "w"],
}
_OUTCOME_SCHEMA = {
    "title": "scenebench.Outcome",
    "description": "Episode outcome (success, collision, timeout or error) and its figures",
    "type": "object",
    "properties": {"outcome": {"type": "string", "enum": ["success", "collision", "timeout", "error"]}},
    "additionalProperties": True,
}


@cache  # importlib.metadata scans the installed distributions: ~0.5 ms a call
def _package_version() -> str:
    try:
        return version("scenebench")
    except PackageNotFoundError:
        return "unknown"


def _quaternion_z(yaw: float) -> Quaternion:
    return Quaternion(x=0.0, y=0.0, z=math.sin(0.5 * yaw), w=math.cos(0.5 * yaw))


def _pose(x: float, y: float, z: float, yaw: float = 0.0) -> Pose:
    return Pose(position=Vector3(x=x, y=y, z=z), orientation=_quaternion_z(yaw))


def _timestamp(ns: int) -> Timestamp:
    return Timestamp(seconds=ns // 1_000_000_000, nanos=ns % 1_000_000_000)


def _varint(value: int) -> bytes:
    out = bytearray()
    while value > 0x7F:
        out.append((value & 0x7F) | 0x80)
        value >>= 7
    out.append(value)
    return bytes(out)


def _tag(field_number: int) -> bytes:
    """Protobuf key of a length-delimited field (wire type 2)."""
    return _varint(field_number << 3 | 2)


_STAMP_TAG = _tag(LaserScan.TIMESTAMP_FIELD_NUMBER)
# Every per-step message keeps its timestamp in field 1, so one encoded field serves all of them.
assert (
    Grid.TIMESTAMP_FIELD_NUMBER
    == LaserScan.TIMESTAMP_FIELD_NUMBER
    == FrameTransform.TIMESTAMP_FIELD_NUMBER
    == PoseInFrame.TIMESTAMP_FIELD_NUMBER
)
_STAMP_FIELDS: dict[int, bytes] = {}


def _stamp_field(ns: int) -> bytes:
    """The encoded ``timestamp`` field (key, length, Timestamp) of simulated time ``ns``.

    Cached: every episode steps through the same simulated times (0, 0.1 s, ...), so a handful of entries serves
    a whole run. The cache is dropped when it grows large (e.g. very long episodes), which only costs re-encoding.
    """
    field = _STAMP_FIELDS.get(ns)
    if field is None:
        if len(_STAMP_FIELDS) >= 1 << 16:
            _STAMP_FIELDS.clear()
        body = _timestamp(ns).SerializeToString()
        field = _STAMP_FIELDS[ns] = _STAMP_TAG + _varint(len(body)) + body
    return field


# A planar pose as protobuf fields: Vector3 (x, y) and Quaternion (z, w), each component an explicit double (wire
# type 1, key byte (field << 3) | 1) and the omitted ones 0 by proto3 rules. The layout is fixed, so one
# struct.pack encodes a pose (~10x faster than setting and serialising a protobuf message); tests decode the
# result with the generic decoder built from the file's schemas.
_PLANAR_POSE = struct.Struct("<BBBdBdBBBdBd")
_PLANAR_SUB_LEN = 2 * 9  # two keyed doubles per sub-message
_PLANAR_POSE_LEN = _PLANAR_POSE.size
_VECTOR_KEYS = (Vector3.X_FIELD_NUMBER << 3 | 1, Vector3.Y_FIELD_NUMBER << 3 | 1)
_QUATERNION_KEYS = (Quaternion.Z_FIELD_NUMBER << 3 | 1, Quaternion.W_FIELD_NUMBER << 3 | 1)


def _planar_pose_encoder(position_field: int, orientation_field: int) -> Callable[[float, float, float, float], bytes]:
    """``encode(x, y, qz, qw) -> bytes``: the position and orientation fields (numbers given) of a message."""
    pack, pos_key, rot_key = _PLANAR_POSE.pack, position_field << 3 | 2, orientation_field << 3 | 2
    (kx, ky), (kz, kw) = _VECTOR_KEYS, _QUATERNION_KEYS

    def encode(x: float, y: float, qz: float, qw: float) -> bytes:
        return pack(pos_key, _PLANAR_SUB_LEN, kx, x, ky, y, rot_key, _PLANAR_SUB_LEN, kz, qz, kw, qw)

    return encode


_TF_POSE = _planar_pose_encoder(FrameTransform.TRANSLATION_FIELD_NUMBER, FrameTransform.ROTATION_FIELD_NUMBER)
_POSE_FIELDS = _planar_pose_encoder(Pose.POSITION_FIELD_NUMBER, Pose.ORIENTATION_FIELD_NUMBER)
# PoseInFrame.pose wraps the Pose fields: key and length are constant.
_POSE_IN_FRAME_POSE = _tag(PoseInFrame.POSE_FIELD_NUMBER) + _varint(_PLANAR_POSE_LEN)


def _obstacle_entity(index: int, obstacle: Obstacle) -> SceneEntity:
    """One obstacle as a SceneEntity in ``world``, extruded from z = 0 to its height (m)."""
    color = Color(r=_COLORS[obstacle.kind][0], g=_COLORS[obstacle.kind][1], b=_COLORS[obstacle.kind][2], a=1.0)
    h = obstacle.height
    entity = SceneEntity(frame_id=WORLD_FRAME, id=f"obstacle/{index}")
    entity.metadata.add(key="kind", value=obstacle.kind)
    if obstacle.kind in RECT_KINDS:
        cx, cy = obstacle.center
        entity.cubes.add(
            pose=_pose(cx, cy, 0.5 * h, obstacle.yaw),
            size=Vector3(x=obstacle.size[0], y=obstacle.size[1], z=h),
            color=color,
        )
    elif obstacle.kind in CIRCLE_KINDS:
        cx, cy = obstacle.center
        d = 2.0 * obstacle.radius
        entity.cylinders.add(
            pose=_pose(cx, cy, 0.5 * h), size=Vector3(x=d, y=d, z=h), bottom_scale=1.0, top_scale=1.0, color=color
        )
    else:
        entity.triangles.append(_extruded_polygon(obstacle.vertices, h, color))
    return entity


def _extruded_polygon(vertices: tuple[tuple[float, float], ...], height: float, color: Color) -> TriangleListPrimitive:
    """A prism over a simple counter-clockwise polygon: points are the bottom ring then the top ring."""
    ring = np.asarray(vertices, dtype=np.float64)
    n = len(ring)
    top = mapbox_earcut.triangulate_float64(ring, np.array([n], dtype=np.uint32)).reshape(-1, 3).astype(np.int64)
    # Faces wind counter-clockwise seen from outside, so the default back-face culling shows them.
    a, b, c = ring[top[:, 0]], ring[top[:, 1]], ring[top[:, 2]]
    ccw = (b[:, 0] - a[:, 0]) * (c[:, 1] - a[:, 1]) - (b[:, 1] - a[:, 1]) * (c[:, 0] - a[:, 0]) > 0
    top[~ccw] = top[~ccw][:, ::-1]
    indices: list[int] = (top + n).ravel().tolist() + top[:, ::-1].ravel().tolist()
    for i in range(n):
        j = (i + 1) % n
        indices += [i, j, j + n, i, j + n, i + n]
    points = [Point3(x=x, y=y, z=z) for z in (0.0, height) for x, y in vertices]
    return TriangleListPrimitive(pose=_pose(0.0, 0.0, 0.0), points=points, color=color, indices=indices)


def _scene_update(scene: Scene) -> SceneUpdate:
    """The static scene: entity ``obstacle/<i>`` for obstacle i, and ``bounds`` around the floor."""
    update = SceneUpdate(entities=[_obstacle_entity(i, o) for i, o in enumerate(scene.obstacles)])
    corners = [(0.0, 0.0), (scene.width_m, 0.0), (scene.width_m, scene.height_m), (0.0, scene.height_m)]
    bounds = update.entities.add(frame_id=WORLD_FRAME, id="bounds")
    bounds.lines.add(
        type=LinePrimitive.LINE_LOOP,
        pose=_pose(0.0, 0.0, 0.0),
        thickness=0.02,
        scale_invariant=False,
        points=[Point3(x=x, y=y, z=0.0) for x, y in corners],
        color=Color(r=0.2, g=0.2, b=0.2, a=1.0),
    )
    return update


# Per-process caches of what every episode of a run repeats. Bounded: a run over many generated scenes would
# otherwise keep every scene; a miss only costs rebuilding.
_CACHE_SIZE = 64
_SCENE_RECORDS: dict[str, tuple[str, bytes]] = {}
_ANGLES_JSON: dict[bytes, str] = {}


def _bounded_put(cache_dict: dict[Any, Any], key: Any, value: Any) -> Any:
    if len(cache_dict) >= _CACHE_SIZE:
        cache_dict.pop(next(iter(cache_dict)))  # the oldest entry
    cache_dict[key] = value
    return value


def _scene_records(scene: Scene) -> tuple[str, bytes]:
    """(scene JSON, serialised SceneUpdate) of ``scene``, cached by its content hash (both depend on content only)."""
    key = scene.content_hash
    hit = _SCENE_RECORDS.get(key)
    if hit is None:
        hit = _bounded_put(_SCENE_RECORDS, key, (scene_to_json(scene), _scene_update(scene).SerializeToString()))
    return hit


def _angles_json(angles: np.ndarray) -> str:
    """The exact beam angles as JSON (float64 repr), cached: every episode of a run has the same sensor."""
    key = angles.tobytes()
    hit = _ANGLES_JSON.get(key)
    if hit is None:
        hit = _bounded_put(_ANGLES_JSON, key, json.dumps(angles.tolist()))
    return hit


@cache
def _schema(schema_name: str) -> tuple[str, bytes]:
    """(schema encoding, schema data) of a topic schema; building a FileDescriptorSet takes ~0.1 ms, so once."""
    if schema_name.startswith("scenebench."):
        body = _COMMAND_SCHEMA if schema_name == "scenebench.Command" else _OUTCOME_SCHEMA
        return "jsonschema", json.dumps(body).encode()
    return "protobuf", build_file_descriptor_set(_PROTO_CLASSES[schema_name]).SerializeToString()


_COMPRESSORS = threading.local()


def _zstd_compress(level: int) -> Callable[[bytes], bytes]:
    # One compressor per thread and level (they are not thread-safe), reused across episodes: a fresh one allocates
    # its context on first use, ~35 us.
    by_level = getattr(_COMPRESSORS, "zstd", None)
    if by_level is None:
        by_level = _COMPRESSORS.zstd = {}
    if level not in by_level:
        by_level[level] = zstandard.ZstdCompressor(level=level)
    return by_level[level].compress

# Record layouts packed by hand on the hot path (MCAP spec, "Message" and "Message Index"); the record length
# counts the bytes after opcode and length. Pinned by the test that replays a log through mcap.writer.Writer.
_MESSAGE_HEAD = struct.Struct("<BQHIQQ")  # opcode, record length, channel id, sequence, log_time, publish_time
_MESSAGE_INDEX_HEAD = struct.Struct("<BQHI")  # opcode, record length, channel id, byte length of the entries
_MESSAGE_OPCODE = int(Opcode.MESSAGE)
_MESSAGE_LENGTH = _MESSAGE_HEAD.size - 9  # the record length of an empty message: 9 = opcode + record length


def _record_bytes(record: McapRecord) -> bytes:
    builder = RecordBuilder()
    record.write(builder)
    return builder.end()


_RECORDS: dict[tuple[Any, ...], bytes] = {}
_CHUNK_BUFFERS: list[bytearray] = []  # idle chunk buffers of finished writers (see _EpisodeWriter)


def _cached_record(kind: type[Schema | Channel], **fields: Any) -> bytes:
    """The bytes of a Schema or Channel record: every episode registers the same ones (same ids too), and each
    is written twice (chunk and summary), so they are serialised once per process (metadata as an items tuple)."""
    key = (kind, *fields.values())
    data = _RECORDS.get(key)
    if data is None:
        if kind is Channel:
            fields["metadata"] = dict(fields["metadata"])
        data = _bounded_put(_RECORDS, key, _record_bytes(kind(**fields)))
    return data


class _EpisodeWriter:
    """A chunked, indexed MCAP writer for one episode: the file ``mcap.writer.Writer`` writes, at a fraction of
    its per-message cost.

    The stock writer spends ~5 us per message (a Message dataclass, a BytesIO that seeks back to patch each record
    length, per-message statistics and index tuples); a step here is 4-5 messages sharing one timestamp. So
    :meth:`add_messages` takes a step's messages at once, packs each record header straight into the chunk buffer
    (``struct.pack_into``) followed by the data, and keeps the message index as ints in arrays.

    The chunk buffer is a bytearray reused from chunk to chunk and from episode to episode (a small pool): a fresh
    1 MiB buffer per chunk, as the stock writer's BytesIO and a join of parts both are, costs the kernel a page
    fault and a page clear per 4 KiB, which measured ~25 us per env step, more than all the encoding. Every other
    record (header, schemas, channels, metadata, chunks, indexes, statistics, summary offsets,
    footer) is written by mcap's own record classes, in the order and layout of ``mcap.writer.Writer`` (all
    indexes, repeated schemas and channels, statistics, summary offsets, CRCs of chunks and summary): replaying
    a log through the stock writer reproduces it byte for byte (a test does, with compression ``"none"``).
    """

    def __init__(self, stream: BinaryIO, *, chunk_size: int, compression: str, zstd_level: int = ZSTD_LEVEL) -> None:
        self._stream = stream
        self._buffer = _CHUNK_BUFFERS.pop() if _CHUNK_BUFFERS else bytearray()
        self._position = 0  # bytes written so far: the offset of the next record
        self._chunk_size = chunk_size
        self._compression = "" if compression == "none" else compression
        self._compress = {"zstd": _zstd_compress(zstd_level), "lz4": lz4.frame.compress, "none": None}[compression]
        self._schemas: list[bytes] = []  # Schema and Channel records, as written into the chunk and the summary
        self._channels: list[bytes] = []
        self._metadata_indexes: list[MetadataIndex] = []
        self._chunk_indexes: list[ChunkIndex] = []
        self._message_counts: dict[int, int] = {}  # channel id -> count, in order of each channel's first message
        self._message_count = 0
        self._start_time = self._end_time = 0
        self._new_chunk()

    def _new_chunk(self) -> None:
        self._chunk_length = 0  # bytes of the chunk in progress, at the start of self._buffer
        self._chunk_messages = 0
        self._chunk_start_time = self._chunk_end_time = 0
        # channel id -> flat (log_time, offset in the chunk) pairs; uint64 arrays hold them without objects.
        self._index: dict[int, array[int]] = {}

    def _write(self, data: bytes) -> None:
        self._stream.write(data)
        self._position += len(data)

    def _add_to_chunk(self, data: bytes) -> None:
        end = self._chunk_length + len(data)
        self._buffer[self._chunk_length : end] = data  # grows the buffer when it is too short
        self._chunk_length = end
        if self._chunk_length > self._chunk_size:
            self._finalize_chunk()

    def start(self, library: str) -> None:
        self._write(_MAGIC)
        self._write(_record_bytes(Header(profile="", library=library)))

    def register_schema(self, name: str, encoding: str, data: bytes) -> int:
        schema_id = len(self._schemas) + 1
        record = _cached_record(Schema, id=schema_id, name=name, encoding=encoding, data=data)
        self._schemas.append(record)
        self._add_to_chunk(record)
        return schema_id

    def register_channel(self, topic: str, message_encoding: str, schema_id: int, metadata: Mapping[str, str]) -> int:
        channel_id = len(self._channels) + 1
        record = _cached_record(
            Channel,
            id=channel_id,
            topic=topic,
            message_encoding=message_encoding,
            schema_id=schema_id,
            metadata=tuple(metadata.items()),
        )
        self._channels.append(record)
        self._add_to_chunk(record)
        return channel_id

    def add_metadata(self, name: str, data: Mapping[str, str]) -> None:
        record = _record_bytes(Metadata(name=name, metadata=dict(data)))
        self._metadata_indexes.append(MetadataIndex(offset=self._position, length=len(record), name=name))
        self._write(record)

    def add_messages(self, log_time: int, messages: Sequence[tuple[int, bytes]]) -> None:
        """Appends messages (channel id, data) with ``log_time == publish_time`` to the chunk in progress."""
        if self._chunk_messages == 0:
            self._chunk_start_time = log_time
        elif log_time < self._chunk_start_time:
            self._chunk_start_time = log_time
        if log_time > self._chunk_end_time:
            self._chunk_end_time = log_time
        if self._message_count == 0:
            self._start_time = log_time
        elif log_time < self._start_time:
            self._start_time = log_time
        if log_time > self._end_time:
            self._end_time = log_time
        buffer, index, offset, pack_into = self._buffer, self._index, self._chunk_length, _MESSAGE_HEAD.pack_into
        for channel_id, data in messages:
            entries = index.get(channel_id)
            if entries is None:
                entries = index[channel_id] = array("Q")
            entries.append(log_time)
            entries.append(offset)
            size = len(data)
            end = offset + _MESSAGE_HEAD.size + size
            if end > len(buffer):  # only while the pooled buffer is shorter than the chunks it has held
                buffer.extend(bytes(max(end - len(buffer), self._chunk_size)))
            pack_into(buffer, offset, _MESSAGE_OPCODE, _MESSAGE_LENGTH + size, channel_id, 0, log_time, log_time)
            buffer[end - size : end] = data
            offset = end
        self._chunk_length = offset
        self._chunk_messages += len(messages)
        self._message_count += len(messages)
        if offset > self._chunk_size:
            self._finalize_chunk()

    def _finalize_chunk(self) -> None:
        if self._chunk_messages == 0:
            return
        size = self._chunk_length
        with memoryview(self._buffer) as view, view[:size] as data:  # released before the buffer may grow
            crc = zlib.crc32(data)
            compressed = data.tobytes() if self._compress is None else self._compress(data)
        chunk_start = self._position
        self._write(
            _record_bytes(
                Chunk(
                    message_start_time=self._chunk_start_time,
                    message_end_time=self._chunk_end_time,
                    uncompressed_size=size,
                    uncompressed_crc=crc,
                    compression=self._compression,
                    data=compressed,
                )
            )
        )
        index_start = self._position
        offsets: dict[int, int] = {}
        records: list[bytes] = []
        position = index_start
        counts = self._message_counts
        for channel_id, entries in self._index.items():
            counts[channel_id] = counts.get(channel_id, 0) + len(entries) // 2  # (log_time, offset) per message
            if sys.byteorder != "little":
                entries.byteswap()
            body = entries.tobytes()
            records += (_MESSAGE_INDEX_HEAD.pack(Opcode.MESSAGE_INDEX, 6 + len(body), channel_id, len(body)), body)
            offsets[channel_id] = position
            position += _MESSAGE_INDEX_HEAD.size + len(body)
        self._write(b"".join(records))
        self._chunk_indexes.append(
            ChunkIndex(
                message_start_time=self._chunk_start_time,
                message_end_time=self._chunk_end_time,
                chunk_start_offset=chunk_start,
                chunk_length=index_start - chunk_start,
                message_index_offsets=offsets,
                message_index_length=position - index_start,
                compression=self._compression,
                compressed_size=len(compressed),
                uncompressed_size=size,
            )
        )
        self._new_chunk()

    def finish(self) -> None:
        """Writes the last chunk, the data end, the summary (schemas, channels, statistics, chunk and metadata
        indexes, summary offsets), the footer and the closing magic. Does not close the stream."""
        self._finalize_chunk()
        self._write(_record_bytes(DataEnd(data_section_crc=0)))
        summary_start = self._position
        summary = RecordBuilder()
        groups: list[SummaryOffset] = []
        statistics = Statistics(
            attachment_count=0,
            channel_count=len(self._channels),
            channel_message_counts=self._message_counts,
            chunk_count=len(self._chunk_indexes),
            message_count=self._message_count,
            message_end_time=self._end_time,
            message_start_time=self._start_time,
            metadata_count=len(self._metadata_indexes),
            schema_count=len(self._schemas),
        )
        for opcode, records in (
            (Opcode.SCHEMA, self._schemas),
            (Opcode.CHANNEL, self._channels),
            (Opcode.STATISTICS, [statistics]),
            (Opcode.CHUNK_INDEX, self._chunk_indexes),
            (Opcode.ATTACHMENT_INDEX, []),
            (Opcode.METADATA_INDEX, self._metadata_indexes),
        ):
            group_start = summary.count
            for record in records:
                if isinstance(record, bytes):
                    summary.write(record)
                else:
                    record.write(summary)
            groups.append(SummaryOffset(opcode, summary_start + group_start, summary.count - group_start))
        summary_offset_start = summary_start + summary.count
        for group in groups:
            group.write(summary)
        data = summary.end()
        # The footer CRC covers the summary and the footer up to the CRC field (its last 4 bytes).
        footer = Footer(
            summary_start=summary_start if data else 0, summary_offset_start=summary_offset_start, summary_crc=0
        )
        footer.summary_crc = zlib.crc32(_record_bytes(footer)[:-4], zlib.crc32(data))
        self._write(data)
        self._write(_record_bytes(footer))
        self._write(_MAGIC)
        self._release_buffer()

    def _release_buffer(self) -> None:
        """Returns the chunk buffer to the pool (a few, of bounded size: enough for loggers open side by side)."""
        buffer, self._buffer = self._buffer, bytearray()
        if len(_CHUNK_BUFFERS) < 4 and len(buffer) <= 4 * max(self._chunk_size, 1 << 20):
            _CHUNK_BUFFERS.append(buffer)


class EpisodeLogger:
    """Writes one episode to one MCAP file with Foxglove protobuf schemas (topics in the module docstring).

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
        if compression not in _COMPRESSIONS:
            raise LogFormatError(f"compression {compression!r} is unknown; use one of {sorted(_COMPRESSIONS)}")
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
        self._resolution = float(local_map_resolution)
        self._map_layout: tuple[tuple[int, ...], np.dtype] | None = None
        self._closed = False

        if self.path.is_file() and not self.path.is_symlink():
            # A new file instead of truncating the old one: ext4 flushes a truncated-and-rewritten file on close
            # (auto_da_alloc), which made overwriting an episode log ~4x slower than writing a new one.
            self.path.unlink()
        self._file: BinaryIO = open(self.path, "wb")
        try:
            self._writer = _EpisodeWriter(self._file, chunk_size=chunk_size, compression=compression,
                                          zstd_level=zstd_level)  # fmt: skip
            self._writer.start(library=f"scenebench/{_package_version()} mcap-python")
            self._schema_ids: dict[str, int] = {}
            self._channels = {topic: self._register(topic, schema) for topic, schema in TOPICS.items()}
            scene_json, scene_update = _scene_records(scene)
            self._writer.add_metadata(_USER_METADATA, metadata)
            self._writer.add_metadata(
                _LOG_METADATA,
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
            goal_msg = PoseInFrame(timestamp=_timestamp(0), frame_id=WORLD_FRAME, pose=_pose(*goal_xy, 0.0))
            self._writer.add_messages(
                0, ((self._channels["/scene"], scene_update), (self._channels["/goal"], goal_msg.SerializeToString()))
            )
            self._build_templates(angles)
        except BaseException:
            self.close()
            raise

    def _register(self, topic: str, schema_name: str, metadata: Mapping[str, str] | None = None) -> int:
        """Registers ``topic`` with its schema (each schema once) and returns the channel id."""
        if topic == "/local_map" and metadata is None:
            return 0  # registered with the first map, whose shape and dtype go into the channel metadata
        encoding, data = _schema(schema_name)
        schema_id = self._schema_ids.get(schema_name)
        if schema_id is None:
            schema_id = self._schema_ids[schema_name] = self._writer.register_schema(schema_name, encoding, data)
        message_encoding = "json" if encoding == "jsonschema" else "protobuf"
        return self._writer.register_channel(topic, message_encoding, schema_id, metadata or {})

    def _build_templates(self, angles: np.ndarray) -> None:
        """The constant bytes of the hand-encoded per-step messages (a protobuf message is the concatenation of its
        fields, so constant fields are encoded once and each step adds timestamp, pose, ranges or cells)."""
        self._tf_frames = FrameTransform(parent_frame_id=WORLD_FRAME, child_frame_id=BASE_FRAME).SerializeToString()
        self._pose_frame = PoseInFrame(frame_id=WORLD_FRAME).SerializeToString() + _POSE_IN_FRAME_POSE
        head = LaserScan(
            frame_id=BASE_FRAME,
            pose=_pose(0.0, 0.0, 0.0),
            start_angle=float(angles[0]),
            end_angle=float(angles[-1]),
        )
        # The ranges field (packed doubles) and the timestamp field are appended per step.
        self._scan_head = head.SerializeToString() + _tag(LaserScan.RANGES_FIELD_NUMBER) + _varint(8 * self._n_beams)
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
            ranges: (N,) ranges in m, N = len(lidar_angles); float32 reads back bit for bit.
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
        stamp = _stamp_field(ns)
        # The map is encoded (and checked) before anything is written, so a rejected step leaves no trace.
        grid = None if local_map is None else self._grid_bytes(local_map, stamp)

        v, w = float(command[0]), float(command[1])
        if math.isfinite(v) and math.isfinite(w):
            # json.dumps writes floats with repr; formatting directly is the same text, three times faster.
            cmd = f'{{"v": {v!r}, "w": {w!r}}}'.encode()
        else:
            cmd = json.dumps({"v": v, "w": w}).encode()
        tf_channel, pose_channel, scan_channel, cmd_channel = self._step_channels
        messages = [
            (tf_channel, b"".join((stamp, self._tf_frames, _TF_POSE(x, y, qz, qw)))),
            (pose_channel, b"".join((stamp, self._pose_frame, _POSE_FIELDS(x, y, qz, qw)))),
            # float32 ranges widen exactly to the schema's doubles; the array's buffer joins without a bytes copy.
            (scan_channel, b"".join((self._scan_head, ranges.astype("<f8"), stamp))),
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
        return b"".join((head, stamp, data_key, cells.data.cast("B")))

    def _start_maps(self, m: np.ndarray) -> None:
        if m.ndim not in (2, 3) or m.dtype.name not in _MAP_DTYPES or 0 in m.shape:
            raise ObservationError(
                f"local_map has shape {m.shape} and dtype {m.dtype}; expected (C, H, W) or (H, W) of {_MAP_DTYPES}"
            )
        self._map_layout = (m.shape, m.dtype)
        self._map_chw = m.shape if m.ndim == 3 else (1, *m.shape)
        c, h, w = self._map_chw
        self._map_hwc = (h, w, c)
        layers = _LAYER_NAMES_3 if c == 3 else tuple(f"layer{k}" for k in range(c))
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
            size = _CELL_TYPES[cell_type].itemsize
            grid = Grid(
                frame_id=BASE_FRAME,
                pose=_pose(-0.5 * w * self._resolution, -0.5 * h * self._resolution, 0.0),
                column_count=w,
                cell_size=Vector2(x=self._resolution, y=self._resolution),
                row_stride=w * c * size,
                cell_stride=c * size,
                fields=[PackedElementField(name=n, offset=k * size, type=cell_type) for k, n in enumerate(layers)],
            )
            data_key = _tag(Grid.DATA_FIELD_NUMBER) + _varint(h * w * c * size)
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
        cell = _CELL_TYPES[grid.fields[0].type]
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
        head = stream.read(len(_MAGIC))
        if not head:
            raise LogFormatError(f"{path}: the file is empty, not an MCAP episode log; rerun the episode")
        if head != _MAGIC:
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
    log_meta = collector.metadata.get(_LOG_METADATA)
    if log_meta is None:
        problem = f" ({damage})" if damage else ""
        raise LogFormatError(f"{path}: not a scenebench episode log, no {_LOG_METADATA!r} metadata record{problem}")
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
        raise LogFormatError(f"{path}: bad {_LOG_METADATA!r} metadata ({type(err).__name__}: {err})") from None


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
        "scans": np.stack(collector.scans[:n]) if n else np.zeros((0, angles.size), dtype=np.float32),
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
        metadata=collector.metadata.get(_USER_METADATA, {}),
        scene=scene_from_json(log_meta["scene_json"], source="scenebench.log scene_json"),
        range_max=float(log_meta["range_max"]),
        local_map_resolution=float(log_meta["local_map_resolution"]),
        complete=damage is None,
        damage=damage,
    )
