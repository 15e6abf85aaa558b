"""Protobuf wire encoding of the per-step messages, by hand where it pays, and the same bytes as the stock encoder.

A protobuf message is the concatenation of its fields, so the logger encodes the constant fields of a step's
messages once (:mod:`benchmark.log.logger`) and each step only adds the timestamp, the pose, the ranges or the
cells. The helpers here write those varying fields. Each writes what ``SerializeToString`` of the stock message
writes, field for field in field-number order, with proto3's rule that a scalar equal to its default (0.0) is
left out: a test compares the logged bytes with the stock encoder's on every message kind.
"""

from __future__ import annotations

import math
import struct
from collections.abc import Callable

from foxglove_schemas_protobuf.FrameTransform_pb2 import FrameTransform
from foxglove_schemas_protobuf.Grid_pb2 import Grid
from foxglove_schemas_protobuf.LaserScan_pb2 import LaserScan
from foxglove_schemas_protobuf.Pose_pb2 import Pose
from foxglove_schemas_protobuf.PoseInFrame_pb2 import PoseInFrame
from foxglove_schemas_protobuf.Quaternion_pb2 import Quaternion
from foxglove_schemas_protobuf.Vector3_pb2 import Vector3
from google.protobuf.timestamp_pb2 import Timestamp

__all__ = [
    "encode_pose_in_frame_pose",
    "encode_tf_pose",
    "pose_message",
    "quaternion_z",
    "stamp_field",
    "tag",
    "timestamp_message",
    "varint",
]


def quaternion_z(yaw: float) -> Quaternion:
    """The rotation by ``yaw`` rad about +z as a quaternion message."""
    return Quaternion(x=0.0, y=0.0, z=math.sin(0.5 * yaw), w=math.cos(0.5 * yaw))


def pose_message(x: float, y: float, z: float, yaw: float = 0.0) -> Pose:
    """A pose message at (x, y, z) m, rotated by ``yaw`` rad about +z."""
    return Pose(position=Vector3(x=x, y=y, z=z), orientation=quaternion_z(yaw))


def timestamp_message(ns: int) -> Timestamp:
    """``ns`` nanoseconds as a protobuf Timestamp."""
    return Timestamp(seconds=ns // 1_000_000_000, nanos=ns % 1_000_000_000)


def varint(value: int) -> bytes:
    """A non-negative integer as a protobuf base-128 varint."""
    out = bytearray()
    while value > 0x7F:
        out.append((value & 0x7F) | 0x80)
        value >>= 7
    out.append(value)
    return bytes(out)


def tag(field_number: int) -> bytes:
    """Protobuf key of a length-delimited field (wire type 2)."""
    return varint(field_number << 3 | 2)


_STAMP_TAG = tag(LaserScan.TIMESTAMP_FIELD_NUMBER)
# Every per-step message keeps its timestamp in field 1, so one encoded field serves all of them.
assert (
    Grid.TIMESTAMP_FIELD_NUMBER
    == LaserScan.TIMESTAMP_FIELD_NUMBER
    == FrameTransform.TIMESTAMP_FIELD_NUMBER
    == PoseInFrame.TIMESTAMP_FIELD_NUMBER
    == 1
)
_STAMP_FIELDS: dict[int, bytes] = {}


def stamp_field(ns: int) -> bytes:
    """The encoded ``timestamp`` field (key, length, Timestamp) of simulated time ``ns``: field 1 of every
    per-step message, so it comes first.

    Cached: every episode steps through the same simulated times (0, 0.1 s, ...), so a handful of entries serves
    a whole run. The cache is dropped when it grows large (e.g. very long episodes), which only costs re-encoding.
    """
    field = _STAMP_FIELDS.get(ns)
    if field is None:
        if len(_STAMP_FIELDS) >= 1 << 16:
            _STAMP_FIELDS.clear()
        body = timestamp_message(ns).SerializeToString()
        field = _STAMP_FIELDS[ns] = _STAMP_TAG + varint(len(body)) + body
    return field


# A planar pose as protobuf fields: Vector3 (x, y) and Quaternion (z, w), each component a double (wire type 1,
# key byte (field << 3) | 1), the others 0 and so left out by proto3 rules. With all four components non-zero the
# layout is fixed, so one struct.pack encodes a pose (~10x faster than setting and serialising a message); a zero
# component (a start yaw of exactly 0, a pose on an axis) is left out by the stock encoder, so that rare case
# goes through it.
_PLANAR_POSE = struct.Struct("<BBBdBdBBBdBd")
_PLANAR_SUB_LEN = 2 * 9  # two keyed doubles per sub-message
_VECTOR_KEYS = (Vector3.X_FIELD_NUMBER << 3 | 1, Vector3.Y_FIELD_NUMBER << 3 | 1)
_QUATERNION_KEYS = (Quaternion.Z_FIELD_NUMBER << 3 | 1, Quaternion.W_FIELD_NUMBER << 3 | 1)


def _planar_pose_encoder(
    position_field: int, orientation_field: int, stock: Callable[[float, float, float, float], bytes]
) -> Callable[[float, float, float, float], bytes]:
    """``encode(x, y, qz, qw) -> bytes``: the position and orientation fields (numbers given) of a message;
    ``stock`` encodes the same with the protobuf classes, for poses with a zero component."""
    pack, pos_key, rot_key = _PLANAR_POSE.pack, position_field << 3 | 2, orientation_field << 3 | 2
    (kx, ky), (kz, kw) = _VECTOR_KEYS, _QUATERNION_KEYS

    def encode(x: float, y: float, qz: float, qw: float) -> bytes:
        if x and y and qz and qw:  # -0.0 is falsy too: the stock encoder decides on its bits
            return pack(pos_key, _PLANAR_SUB_LEN, kx, x, ky, y, rot_key, _PLANAR_SUB_LEN, kz, qz, kw, qw)
        return stock(x, y, qz, qw)

    return encode


def _stock_tf_pose(x: float, y: float, qz: float, qw: float) -> bytes:
    return FrameTransform(translation=Vector3(x=x, y=y), rotation=Quaternion(z=qz, w=qw)).SerializeToString()


def _stock_pose(x: float, y: float, qz: float, qw: float) -> bytes:
    return Pose(position=Vector3(x=x, y=y), orientation=Quaternion(z=qz, w=qw)).SerializeToString()


encode_tf_pose = _planar_pose_encoder(
    FrameTransform.TRANSLATION_FIELD_NUMBER, FrameTransform.ROTATION_FIELD_NUMBER, _stock_tf_pose
)
"""``encode_tf_pose(x, y, qz, qw)``: the ``translation`` and ``rotation`` fields of a FrameTransform."""
_encode_pose = _planar_pose_encoder(Pose.POSITION_FIELD_NUMBER, Pose.ORIENTATION_FIELD_NUMBER, _stock_pose)
_POSE_KEY = tag(PoseInFrame.POSE_FIELD_NUMBER)
_FIXED_POSE_FIELD = _POSE_KEY + varint(_PLANAR_POSE.size)


def encode_pose_in_frame_pose(x: float, y: float, qz: float, qw: float) -> bytes:
    """The ``pose`` field (key, length, Pose) of a PoseInFrame at (x, y) with orientation (0, 0, qz, qw)."""
    body = _encode_pose(x, y, qz, qw)
    head = _FIXED_POSE_FIELD if len(body) == _PLANAR_POSE.size else _POSE_KEY + varint(len(body))
    return head + body
