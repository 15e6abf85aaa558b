"""The hand-written protobuf encoding of the episode logger (benchmark.log.wire) against the stock encoder: every
message kind a log holds, rebuilt from the logger's inputs with the protobuf classes and serialised by
``SerializeToString``, must be the logged bytes exactly (including poses with a zero component, which proto3
leaves out, and every local-map cell type)."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
from foxglove_schemas_protobuf.FrameTransform_pb2 import FrameTransform
from foxglove_schemas_protobuf.Grid_pb2 import Grid
from foxglove_schemas_protobuf.LaserScan_pb2 import LaserScan
from foxglove_schemas_protobuf.PackedElementField_pb2 import PackedElementField
from foxglove_schemas_protobuf.Pose_pb2 import Pose
from foxglove_schemas_protobuf.PoseInFrame_pb2 import PoseInFrame
from foxglove_schemas_protobuf.Quaternion_pb2 import Quaternion
from foxglove_schemas_protobuf.Vector2_pb2 import Vector2
from foxglove_schemas_protobuf.Vector3_pb2 import Vector3
from google.protobuf.timestamp_pb2 import Timestamp
from mcap.reader import make_reader

from benchmark.log import EpisodeLogger
from scenegen.scene import Obstacle, Scene

ANGLES = np.linspace(-np.pi, np.pi, 90, endpoint=False)
GOAL = (8.25, 7.5)
RES = 0.05
# (x, y, yaw): generic, yaw exactly 0 (qz = 0), x exactly 0, y exactly 0, yaw -0.0 (qz = -0.0), yaw pi.
POSES = [(1.3, 2.7, 0.4), (4.0, 5.0, 0.0), (0.0, 3.0, 1.0), (2.0, 0.0, -2.0), (3.5, 3.5, -0.0), (6.0, 1.0, math.pi)]


def _stamp(ns: int) -> Timestamp:
    return Timestamp(seconds=ns // 1_000_000_000, nanos=ns % 1_000_000_000)


def _quaternion(yaw: float) -> Quaternion:
    return Quaternion(z=math.sin(0.5 * yaw), w=math.cos(0.5 * yaw))


def _grid(local_map: np.ndarray, ns: int) -> bytes:
    """The Grid message of one local map, built from the documented layout (contract: rows along +y, so image
    row 0 is the last grid row; layers interleaved per cell; binary float maps as UINT8 cells)."""
    m = local_map if local_map.ndim == 3 else local_map[None]
    c, h, w = m.shape
    if m.dtype.kind == "f" and np.array_equal(m, m.astype(bool)) and not np.signbit(m).any():
        m = m.astype(np.uint8)  # every cell exactly +0.0 or 1.0
    u8, f4, f8 = PackedElementField.UINT8, PackedElementField.FLOAT32, PackedElementField.FLOAT64
    types = {"bool": (np.uint8, u8), "uint8": (np.uint8, u8), "float32": ("<f4", f4), "float64": ("<f8", f8)}
    cell = types[m.dtype.name]
    cells = np.ascontiguousarray(m.transpose(1, 2, 0)[::-1].astype(cell[0]))
    size = cells.itemsize
    names = ("obstacle", "position", "goal") if c == 3 else [f"layer{k}" for k in range(c)]
    return Grid(
        timestamp=_stamp(ns),
        frame_id="base_link",
        pose=Pose(position=Vector3(x=-0.5 * w * RES, y=-0.5 * h * RES), orientation=Quaternion(w=1.0)),
        column_count=w,
        cell_size=Vector2(x=RES, y=RES),
        row_stride=w * c * size,
        cell_stride=c * size,
        fields=[PackedElementField(name=n, offset=k * size, type=cell[1]) for k, n in enumerate(names)],
        data=cells.tobytes(),
    ).SerializeToString()


def _logged(path: Path) -> dict[str, list[tuple[int, bytes]]]:
    """topic -> [(log_time, raw message bytes)] in file order, read by the stock reader."""
    out: dict[str, list[tuple[int, bytes]]] = {}
    with open(path, "rb") as f:
        for _, channel, message in make_reader(f).iter_messages(log_time_order=False):
            out.setdefault(channel.topic, []).append((message.log_time, message.data))
    return out


@pytest.mark.parametrize(
    "local_map",
    [
        (np.random.default_rng(0).random((3, 60, 60)) > 0.95).astype(np.float32),  # the paper's binary maps: UINT8
        np.random.default_rng(1).random((3, 8, 6), dtype=np.float32),
        np.random.default_rng(2).random((5, 8, 6)),  # float64, five layers
        (np.random.default_rng(3).random((3, 8, 6)) > 0.5).astype(np.uint8),
        np.random.default_rng(4).random((7, 9)) > 0.5,  # 2-D bool
    ],
    ids=["float32-binary", "float32-graded", "float64-5-layers", "uint8", "bool-2d"],
)
def test_every_logged_message_is_the_stock_encoder_s_bytes(tmp_path: Path, local_map: np.ndarray) -> None:
    rng = np.random.default_rng(5)
    scans = rng.uniform(0.1, 3.5, (len(POSES), ANGLES.size)).astype(np.float32)
    scans[1, :10] = 0.0  # zeros inside a packed field are still written
    scans[2, 20:25] = 3.5  # no return: logged as +inf
    commands = [(0.25, -1.0), (0.0, 0.0), (0.1, 0.5), (-0.0, 1e-300), (0.3, 0.0), (0.2, -0.7)]
    scene = Scene(id="w", obstacles=(Obstacle.box((5.0, 5.0), (2.0, 0.4), yaw=0.6),))
    path = tmp_path / "episode.mcap"
    with EpisodeLogger(path, scene=scene, metadata={}, lidar_angles=ANGLES, range_max=3.5, goal=GOAL) as log:
        for k, pose in enumerate(POSES):
            log.log_step(0.1 * k, pose, scans[k], commands[k], local_map)

    logged = _logged(path)

    times = [round(0.1 * k * 1e9) for k in range(len(POSES))]
    assert [t for t, _ in logged["/tf"]] == times
    expected = {
        "/tf": [
            FrameTransform(
                timestamp=_stamp(ns), parent_frame_id="world", child_frame_id="base_link",
                translation=Vector3(x=x, y=y), rotation=_quaternion(yaw),
            ).SerializeToString()
            for ns, (x, y, yaw) in zip(times, POSES, strict=True)
        ],
        "/robot/pose": [
            PoseInFrame(
                timestamp=_stamp(ns), frame_id="world",
                pose=Pose(position=Vector3(x=x, y=y), orientation=_quaternion(yaw)),
            ).SerializeToString()
            for ns, (x, y, yaw) in zip(times, POSES, strict=True)
        ],
        "/scan": [
            LaserScan(
                timestamp=_stamp(ns), frame_id="base_link",
                pose=Pose(position=Vector3(), orientation=Quaternion(w=1.0)),
                start_angle=ANGLES[0], end_angle=np.unwrap(ANGLES)[-1],
                ranges=np.where(scan >= np.float32(3.5), np.inf, scan.astype(np.float64)).tolist(),
            ).SerializeToString()
            for ns, scan in zip(times, scans, strict=True)
        ],
        "/cmd_vel": [json.dumps({"v": v, "w": w}).encode() for v, w in commands],
        "/local_map": [_grid(local_map, ns) for ns in times],
        "/goal": [
            PoseInFrame(
                timestamp=_stamp(0), frame_id="world",
                pose=Pose(position=Vector3(x=GOAL[0], y=GOAL[1]), orientation=Quaternion(w=1.0)),
            ).SerializeToString()
        ],
    }  # fmt: skip
    for topic, messages in expected.items():
        got = [data for _, data in logged[topic]]
        for k, (mine, stock) in enumerate(zip(got, messages, strict=True)):
            assert mine == stock, f"{topic} message {k}: hand-encoded bytes differ from the stock encoder's"


def test_a_wrapped_360_degree_scan_spans_the_circle_and_no_return_is_inf(tmp_path: Path) -> None:
    """Foxglove draws beam i at start_angle + i (end_angle - start_angle) / (N - 1): with the env's 360 beams
    (0 .. 180 degrees, then -179 .. -1) that must be the full circle, and a beam at range_max must be +inf (no
    return) in the message, while read_episode still returns range_max."""
    from mcap_protobuf.decoder import DecoderFactory

    from benchmark.lidar import LidarConfig
    from benchmark.log import read_episode

    angles = LidarConfig().angles().astype(np.float64)  # the default sensor: 360 beams, wrapped at pi
    assert angles[0] == 0.0 and angles[-1] < 0  # wrapped, as the env gives them
    ranges = np.full(angles.size, 3.5, dtype=np.float32)  # range_max everywhere ...
    ranges[:90] = 1.25  # ... but the first quarter
    scene = Scene(id="w", obstacles=(Obstacle.box((5.0, 5.0), (2.0, 0.4)),))
    path = tmp_path / "scan.mcap"
    with EpisodeLogger(path, scene=scene, metadata={}, lidar_angles=angles, range_max=3.5, goal=GOAL) as log:
        log.log_step(0.0, (1.0, 1.0, 0.5), ranges, (0.1, 0.0))

    with open(path, "rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        (_, _, _, scan), = list(reader.iter_decoded_messages(topics=["/scan"]))
    drawn = scan.start_angle + np.arange(angles.size) * (scan.end_angle - scan.start_angle) / (angles.size - 1)
    np.testing.assert_allclose(np.angle(np.exp(1j * drawn)), np.angle(np.exp(1j * angles)), atol=1e-9)
    assert np.isposinf(scan.ranges[90:]).all() and np.all(np.array(scan.ranges[:90]) == 1.25)
    np.testing.assert_array_equal(read_episode(path).scans[0], ranges)
