"""The episode-log contract: what an MCAP episode log holds, which :mod:`benchmark.log.logger` writes and
:mod:`benchmark.log.reader` reads, and the schemas of its channels.

Every message carries ``log_time == publish_time == round(t * 1e9)``, the *simulated* time in ns (DESIGN.md
section 5), and the ``timestamp`` field of the Foxglove messages holds the same instant. Static messages (scene,
goal) are logged at time 0. Topics (schema, when) and frames:

* ``/scene`` (``foxglove.SceneUpdate``, once at t = 0): one entity ``obstacle/<i>`` per obstacle in frame
  ``world``, holding one primitive: a ``CubePrimitive`` for a wall/box (centre, yaw as a quaternion about z,
  size (length, width, height)), a ``CylinderPrimitive`` for a cylinder/post (size (2r, 2r, height)), or a
  ``TriangleListPrimitive`` for a polygon (the prism over it: top, bottom and side faces); every primitive
  stands on z = 0 and reaches the obstacle's height. Plus entity ``bounds``: a line loop around the floor
  (:mod:`benchmark.log.entities`).
* ``/goal`` (``foxglove.PoseInFrame``, once at t = 0): the goal (x, y, 0) in ``world``.
* ``/tf`` (``foxglove.FrameTransform``, every step): ``world`` -> ``base_link``, translation (x, y, 0), yaw about z.
* ``/robot/pose`` (``foxglove.PoseInFrame``, every step): the same pose, in ``world``.
* ``/scan`` (``foxglove.LaserScan``, every step): ranges (m) in frame ``base_link``, +inf for a beam without
  return (a range at ``range_max``); ``start_angle`` is the first beam angle and ``end_angle`` the last one
  unwrapped (rad, counter-clockwise from the robot's forward axis), so Foxglove, which spaces beams evenly between
  the two, draws a 360-degree scan whose angles wrap at pi over the full circle.
* ``/local_map`` (``foxglove.Grid``, on the steps given a map): the local map in frame ``base_link``
  (DESIGN.md section 3), one field per layer (``obstacle``, ``position``, ``goal`` for the 3-layer map,
  ``layer<k>`` otherwise), layers interleaved per cell.
* ``/cmd_vel`` (JSON, schema ``scenebench.Command``, every step): ``{"v": m/s, "w": rad/s}`` applied at t.
* ``/outcome`` (JSON, schema ``scenebench.Outcome``, once at the episode end): the caller's outcome dict
  (``outcome``, ``steps``, ...).

Protobuf channels carry the FileDescriptorSet of their message as schema (encoding ``protobuf``); JSON channels
a JSON Schema (encoding ``jsonschema``, message encoding ``json``).

Two metadata records: ``scenebench`` (:data:`USER_METADATA`) holds the caller's run metadata verbatim (scene, suite,
seed, policy, package version, ...); ``scenebench.log`` (:data:`LOG_METADATA`) holds what the reader needs: format
version, the exact beam angles (JSON, float64), ``range_max``, goal, local-map resolution and the scene JSON
(``scenegen.scene.scene_to_json``).

Choices worth knowing:

* Foxglove draws a LaserScan's beams evenly spaced from ``start_angle`` to ``end_angle``. For evenly spaced beams
  (every sensor of DESIGN.md section 3) that is exact; for any other layout the display is approximate, while
  :func:`~benchmark.log.reader.read_episode` always returns the exact angles from the metadata record.
* LaserScan ranges are protobuf ``double``: float32 ranges widen exactly, so they read back bit for bit (a beam
  without return reads back as ``range_max``, the value the env gave it).
* The local map is lossless. Grid rows run along +y of ``base_link``, so image row 0 (the agent's left, DESIGN.md
  section 3) is the grid's last row; the grid origin sits at (-W R / 2, -H R / 2) so every cell lies under the
  pixel it came from. Binary float maps (every value exactly 0.0 or 1.0, the paper's case) are stored as UINT8
  cells; graded float maps as FLOAT32/FLOAT64 cells; uint8/bool maps as UINT8. The ``/local_map`` channel
  metadata records the caller's dtype and shape, so the reader returns the same dtype and the same bits. All
  maps of one episode share one shape and dtype; a map may be logged on every step or on a subset of them
  (``EpisodeLog.local_map_steps`` says which).
* Poses are stored as double position plus a quaternion; the reader returns yaw = atan2 of the quaternion,
  wrapped to (-pi, pi] and equal to the logged yaw within 1e-12 rad. Times read back as ``log_time / 1e9``.
* Chunks are zstd-compressed (level ``zstd_level``, default :data:`ZSTD_LEVEL`; 1 MiB uncompressed by default)
  with a CRC-32 each. A finished file has the full MCAP summary (schemas, channels, statistics, chunk and metadata
  indexes, summary offsets) and message indexes.
"""

from __future__ import annotations

import json
from collections.abc import Mapping
from functools import cache

import numpy as np
from foxglove_schemas_protobuf.FrameTransform_pb2 import FrameTransform
from foxglove_schemas_protobuf.Grid_pb2 import Grid
from foxglove_schemas_protobuf.LaserScan_pb2 import LaserScan
from foxglove_schemas_protobuf.PackedElementField_pb2 import PackedElementField
from foxglove_schemas_protobuf.PoseInFrame_pb2 import PoseInFrame
from foxglove_schemas_protobuf.SceneUpdate_pb2 import SceneUpdate
from mcap_protobuf.schema import build_file_descriptor_set

__all__ = [
    "BASE_FRAME",
    "CELL_TYPES",
    "COMPRESSIONS",
    "LAYER_NAMES_3",
    "LOG_FORMAT_VERSION",
    "LOG_METADATA",
    "MAGIC",
    "MAP_DTYPES",
    "TOPICS",
    "USER_METADATA",
    "WORLD_FRAME",
    "ZSTD_LEVEL",
    "schema_record",
]
LOG_FORMAT_VERSION = 1
"""Version of the layout described in this docstring; bump when a topic or field changes meaning."""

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

PROTO_CLASSES = {
    "foxglove.SceneUpdate": SceneUpdate,
    "foxglove.PoseInFrame": PoseInFrame,
    "foxglove.FrameTransform": FrameTransform,
    "foxglove.LaserScan": LaserScan,
    "foxglove.Grid": Grid,
}
"""Schema name -> protobuf message class of the Foxglove channels."""
MAGIC = b"\x89MCAP0\r\n"
"""The bytes every MCAP file starts and ends with."""
USER_METADATA = "scenebench"
"""Name of the metadata record holding the caller's run metadata verbatim."""
LOG_METADATA = "scenebench.log"
"""Name of the metadata record the reader needs (angles, range_max, goal, resolution, scene JSON)."""
COMPRESSIONS = ("zstd", "lz4", "none")
"""Chunk compressions a logger may use."""
ZSTD_LEVEL = -1
"""Default zstd level of the chunks. On log chunks (float64 ranges and near-empty maps) the fast level -1 compresses
~35 % faster than the default 3 into ~6 % more bytes, and beats level 1 on both."""
LAYER_NAMES_3 = ("obstacle", "position", "goal")
"""Grid field names of the paper's 3-layer local map (DESIGN.md section 3); other maps use ``layer<k>``."""
MAP_DTYPES = ("uint8", "bool", "float32", "float64")
"""dtypes a logged local map may have."""
CELL_TYPES = {
    PackedElementField.UINT8: np.dtype(np.uint8),
    PackedElementField.FLOAT32: np.dtype("<f4"),
    PackedElementField.FLOAT64: np.dtype("<f8"),
}
"""Grid cell type -> the numpy dtype of its cells."""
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


@cache
def schema_record(schema_name: str) -> tuple[str, bytes]:
    """(schema encoding, schema data) of a topic schema; building a FileDescriptorSet takes ~0.1 ms, so once."""
    if schema_name.startswith("scenebench."):
        body = _COMMAND_SCHEMA if schema_name == "scenebench.Command" else _OUTCOME_SCHEMA
        return "jsonschema", json.dumps(body).encode()
    return "protobuf", build_file_descriptor_set(PROTO_CLASSES[schema_name]).SerializeToString()
