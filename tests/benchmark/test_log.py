"""MCAP episode logs: real files in tmp_path, read back by our reader and by the generic mcap readers."""

from __future__ import annotations

import io
import json
import math
import zlib
from pathlib import Path

import numpy as np
import pytest
import shapely
import zstandard
from mcap.reader import make_reader
from mcap.records import Channel, Chunk, DataEnd, Header, Message, MessageIndex, Metadata, Schema
from mcap.stream_reader import StreamReader
from mcap.writer import CompressionType, Writer
from mcap_protobuf.decoder import DecoderFactory

from benchmark.errors import LogFormatError, ObservationError
from benchmark.log import TOPICS, ZSTD_LEVEL, EpisodeLogger, read_episode
from scenegen.scene import Obstacle, Scene

BEAMS = 360
ANGLES = np.linspace(-np.pi, np.pi, BEAMS, endpoint=False)
GOAL = (8.25, 7.5)
META = {"scene": "s", "suite": "unit-v0", "seed": "7", "policy": "scripted", "package_version": "0.1.0"}
PROTOBUF_TOPICS = [topic for topic, schema in TOPICS.items() if schema.startswith("foxglove.")]


def _scene() -> Scene:
    return Scene(
        id="s",
        obstacles=(
            Obstacle.box((5.0, 5.0), (2.0, 0.4), yaw=0.6, height=0.8),
            Obstacle.cylinder((2.0, 7.0), 0.3, height=1.2),
            # concave, so a triangulation that ignores the edges would be visibly wrong
            Obstacle.polygon([(7.0, 1.0), (9.0, 1.0), (9.0, 3.0), (8.0, 2.0), (7.0, 3.0)], height=0.5),
        ),
    )


def _episode(steps: int, seed: int = 0) -> dict[str, np.ndarray]:
    """Synthetic steps: times, poses (yaw beyond pi included), float32 scans, commands, binary float32 maps."""
    rng = np.random.default_rng(seed)
    maps = (rng.random((steps, 3, 60, 60)) > 0.97).astype(np.float32)
    return {
        "times": 0.1 * np.arange(steps),
        "poses": np.column_stack([rng.uniform(0, 10, steps), rng.uniform(0, 10, steps), np.linspace(-4, 4, steps)]),
        "scans": rng.uniform(0.1, 3.5, (steps, BEAMS)).astype(np.float32),
        "commands": np.column_stack([np.full(steps, 0.15), rng.choice([-1.0, 0.0, 1.0], steps)]),
        "maps": maps,
    }


def _write(path: Path, ep: dict[str, np.ndarray], outcome: dict | None = None, **kwargs) -> None:
    with EpisodeLogger(
        path, scene=_scene(), metadata=META, lidar_angles=ANGLES, range_max=3.5, goal=GOAL, **kwargs
    ) as log:
        for k in range(len(ep["times"])):
            log.log_step(ep["times"][k], tuple(ep["poses"][k]), ep["scans"][k], tuple(ep["commands"][k]), ep["maps"][k])
        if outcome is not None:
            log.log_outcome(outcome, ep["times"][-1])


def _wrap(yaw: np.ndarray) -> np.ndarray:
    return np.arctan2(np.sin(yaw), np.cos(yaw))


def _assert_prefix(log, ep: dict[str, np.ndarray], n: int) -> None:
    np.testing.assert_allclose(log.times, ep["times"][:n], rtol=0, atol=1e-9)
    np.testing.assert_array_equal(log.poses[:, :2], ep["poses"][:n, :2])
    np.testing.assert_allclose(log.poses[:, 2], _wrap(ep["poses"][:n, 2]), rtol=0, atol=1e-12)
    assert log.scans.dtype == np.float32
    np.testing.assert_array_equal(log.scans, ep["scans"][:n])
    np.testing.assert_array_equal(log.commands, ep["commands"][:n])
    assert log.local_maps is not None and log.local_maps.dtype == np.float32
    np.testing.assert_array_equal(log.local_maps, ep["maps"][:n])


def test_round_trip_returns_the_logged_arrays(tmp_path: Path) -> None:
    ep = _episode(200)
    path = tmp_path / "episode.mcap"
    outcome = {"outcome": "success", "steps": 200, "time_s": 19.9, "spl": np.float64(0.8), "path": [1, 2]}
    _write(path, ep, outcome)

    log = read_episode(path)

    assert log.complete and log.damage is None and log.steps == 200
    _assert_prefix(log, ep, 200)
    np.testing.assert_array_equal(log.angles, ANGLES)
    np.testing.assert_array_equal(log.goal, GOAL)
    assert log.outcome == {"outcome": "success", "steps": 200, "time_s": 19.9, "spl": 0.8, "path": [1, 2]}
    assert log.metadata == META
    assert log.scene == _scene()
    assert (log.range_max, log.local_map_resolution) == (3.5, 0.05)
    assert not log.scans.flags.writeable
    print(f"\nMCAP episode log: {path.stat().st_size * 1000 / 200:.0f} bytes per 1,000 steps (360 beams, 3x60x60)")


@pytest.mark.parametrize(
    "local_map",
    [
        np.random.default_rng(1).random((3, 60, 60), dtype=np.float32),  # graded values stay float32
        np.array([[[-0.0, 1.0], [np.nan, 0.5]]], dtype=np.float32),  # -0.0 and NaN keep their bits
        np.random.default_rng(2).random((5, 8, 6)),  # float64, five layers
        (np.random.default_rng(3).random((3, 60, 60)) > 0.5).astype(np.uint8),
        np.random.default_rng(4).random((60, 60)) > 0.5,  # 2-D bool
    ],
    ids=["float32-graded", "float32-special", "float64-5-layers", "uint8", "bool-2d"],
)
def test_local_maps_round_trip_bit_for_bit(tmp_path: Path, local_map: np.ndarray) -> None:
    path = tmp_path / "maps.mcap"
    binary = np.zeros_like(local_map)  # the binary fast path in the same episode as the general one
    with EpisodeLogger(path, scene=_scene(), metadata={}, lidar_angles=ANGLES, range_max=3.5, goal=GOAL) as log:
        for k, m in enumerate([local_map, binary, local_map]):
            log.log_step(0.1 * k, (1.0, 1.0, 0.0), np.ones(BEAMS, np.float32), (0.0, 0.0), m)

    maps = read_episode(path).local_maps

    expected = np.stack([local_map, binary, local_map])
    assert maps is not None and maps.dtype == local_map.dtype and maps.shape == expected.shape
    assert maps.tobytes() == expected.tobytes()


def test_episode_without_local_maps_reads_none(tmp_path: Path) -> None:
    path = tmp_path / "nomap.mcap"
    with EpisodeLogger(path, scene=_scene(), metadata={}, lidar_angles=ANGLES, range_max=3.5, goal=GOAL) as log:
        log.log_step(0.0, (1.0, 1.0, 0.0), np.ones(BEAMS, np.float32), (0.1, 0.0))
    log = read_episode(path)
    assert log.local_maps is None and log.steps == 1 and log.outcome is None


def test_channels_are_foxglove_schemas_stamped_with_simulated_time(tmp_path: Path) -> None:
    ep = _episode(20)
    path = tmp_path / "episode.mcap"
    _write(path, ep, {"outcome": "timeout", "steps": 20})
    step_ns = {round(t * 1e9) for t in ep["times"]}

    with path.open("rb") as stream:
        reader = make_reader(stream, decoder_factories=[DecoderFactory()])
        summary = reader.get_summary()
        assert summary is not None
        schemas = {ch.topic: summary.schemas[ch.schema_id] for ch in summary.channels.values()}
        encodings = {ch.topic: ch.message_encoding for ch in summary.channels.values()}
        assert {t: s.name for t, s in schemas.items()} == dict(TOPICS)
        for topic in PROTOBUF_TOPICS:
            assert (schemas[topic].encoding, encodings[topic]) == ("protobuf", "protobuf")
        for topic in ("/cmd_vel", "/outcome"):
            assert (schemas[topic].encoding, encodings[topic]) == ("jsonschema", "json")
        assert {"scenebench", "scenebench.log"} <= {m.name for m in reader.iter_metadata()}

        seen: dict[str, int] = {}
        # The generic decoder, built from the schemas stored in the file, reads every protobuf message.
        for _, channel, message, decoded in reader.iter_decoded_messages(topics=PROTOBUF_TOPICS):
            seen[channel.topic] = seen.get(channel.topic, 0) + 1
            assert message.log_time == message.publish_time
            if channel.topic in ("/scene",):
                assert message.log_time == 0
                continue
            stamp = decoded.timestamp.seconds * 1_000_000_000 + decoded.timestamp.nanos
            assert stamp == message.log_time
            if channel.topic == "/goal":
                assert message.log_time == 0
                assert (decoded.frame_id, decoded.pose.position.x, decoded.pose.position.y) == ("world", *GOAL)
                continue
            assert message.log_time in step_ns
            k = round(message.log_time / 1e8)
            if channel.topic == "/scan":
                assert decoded.frame_id == "base_link"
                assert (decoded.start_angle, decoded.end_angle) == (ANGLES[0], ANGLES[-1])
                np.testing.assert_array_equal(np.array(decoded.ranges, dtype=np.float32), ep["scans"][k])
            elif channel.topic == "/tf":
                assert (decoded.parent_frame_id, decoded.child_frame_id) == ("world", "base_link")
                assert (decoded.translation.x, decoded.translation.y) == tuple(ep["poses"][k, :2])
                yaw = 2 * math.atan2(decoded.rotation.z, decoded.rotation.w)
                assert math.isclose(math.remainder(yaw - ep["poses"][k, 2], 2 * math.pi), 0, abs_tol=1e-12)
            elif channel.topic == "/local_map":
                assert decoded.frame_id == "base_link" and decoded.column_count == 60
                assert [f.name for f in decoded.fields] == ["obstacle", "position", "goal"]
                # the grid is centred on the robot: origin at (-W R / 2, -H R / 2)
                assert (decoded.pose.position.x, decoded.pose.position.y) == pytest.approx((-1.5, -1.5))
        assert seen == {"/scene": 1, "/goal": 1, "/tf": 20, "/robot/pose": 20, "/scan": 20, "/local_map": 20}

        stream.seek(0)
        cmd = [json.loads(m.data) for _, c, m in make_reader(stream).iter_messages(topics=["/cmd_vel"])]
        assert [(c["v"], c["w"]) for c in cmd] == [tuple(c) for c in ep["commands"]]


def test_local_map_grid_cells_lie_under_their_pixels(tmp_path: Path) -> None:
    """One obstacle pixel at image (row 10, col 50): agent-frame x > 0 (ahead), y > 0 (left), per Eq. 9."""
    local_map = np.zeros((3, 60, 60), dtype=np.float32)
    local_map[0, 10, 50] = 1.0
    path = tmp_path / "grid.mcap"
    with EpisodeLogger(path, scene=_scene(), metadata={}, lidar_angles=ANGLES, range_max=3.5, goal=GOAL) as log:
        log.log_step(0.0, (1.0, 1.0, 0.0), np.ones(BEAMS, np.float32), (0.0, 0.0), local_map)
    with path.open("rb") as stream:
        reader = make_reader(stream, decoder_factories=[DecoderFactory()])
        (_, _, _, grid), *_ = reader.iter_decoded_messages(topics=["/local_map"])
    cells = np.frombuffer(grid.data, dtype=np.uint8)
    (i,) = np.flatnonzero(cells)
    row, col, layer = i // grid.row_stride, (i % grid.row_stride) // grid.cell_stride, i % grid.cell_stride
    x = grid.pose.position.x + (col + 0.5) * grid.cell_size.x
    y = grid.pose.position.y + (row + 0.5) * grid.cell_size.y
    # Eq. 9 inverted for the pixel centre: x = (c + 0.5 - W/2) R, y = (H/2 - r - 0.5) R
    assert layer == 0
    assert (x, y) == pytest.approx(((50 + 0.5 - 30) * 0.05, (30 - 10 - 0.5) * 0.05))


def test_episode_that_raised_leaves_a_readable_file(tmp_path: Path) -> None:
    ep = _episode(30)
    path = tmp_path / "crashed.mcap"
    with pytest.raises(RuntimeError, match="policy blew up"):
        with EpisodeLogger(path, scene=_scene(), metadata=META, lidar_angles=ANGLES, range_max=3.5, goal=GOAL) as log:
            for k in range(30):
                if k == 17:
                    raise RuntimeError("policy blew up")
                log.log_step(
                    ep["times"][k], tuple(ep["poses"][k]), ep["scans"][k], tuple(ep["commands"][k]), ep["maps"][k]
                )

    log = read_episode(path)

    assert log.complete and log.steps == 17 and log.outcome is None
    _assert_prefix(log, ep, 17)


def test_truncated_file_raises_or_returns_the_readable_prefix(tmp_path: Path) -> None:
    ep = _episode(200)
    path = tmp_path / "cut.mcap"
    _write(path, ep, {"outcome": "success"}, chunk_size=64 * 1024)
    data = path.read_bytes()
    path.write_bytes(data[: len(data) // 2])

    with pytest.raises(LogFormatError, match=r"cut\.mcap.*truncated or corrupt.*partial=True"):
        read_episode(path)
    log = read_episode(path, partial=True)

    assert not log.complete and log.damage
    assert 0 < log.steps < 200
    _assert_prefix(log, ep, log.steps)
    assert log.metadata == META and log.outcome is None


def test_corrupt_chunk_is_detected(tmp_path: Path) -> None:
    ep = _episode(50)
    path = tmp_path / "flipped.mcap"
    _write(path, ep, chunk_size=64 * 1024)
    data = bytearray(path.read_bytes())
    data[len(data) // 3] ^= 0xFF
    path.write_bytes(bytes(data))

    with pytest.raises(LogFormatError, match=r"flipped\.mcap"):
        read_episode(path)
    log = read_episode(path, partial=True)
    assert not log.complete and log.steps < 50
    _assert_prefix(log, ep, log.steps)


@pytest.mark.parametrize(
    ("content", "message"),
    [
        (b"", "empty"),
        (b"not an mcap file, just text\n" * 10, "not an MCAP file"),
        (b"\x89MCAP0\r\n", "not a scenebench"),
    ],
    ids=["empty", "text", "magic-only"],
)
def test_unreadable_files_raise_naming_the_path(tmp_path: Path, content: bytes, message: str) -> None:
    path = tmp_path / "bad.mcap"
    path.write_bytes(content)
    for partial in (False, True):
        with pytest.raises(LogFormatError, match=rf"bad\.mcap.*{message}"):
            read_episode(path, partial=partial)


def test_missing_file_raises_log_format_error(tmp_path: Path) -> None:
    with pytest.raises(LogFormatError, match=r"missing\.mcap"):
        read_episode(tmp_path / "missing.mcap")


def test_scene_update_holds_one_primitive_per_obstacle(tmp_path: Path) -> None:
    scene = _scene()
    path = tmp_path / "scene.mcap"
    with EpisodeLogger(path, scene=scene, metadata={}, lidar_angles=ANGLES, range_max=3.5, goal=GOAL):
        pass
    with path.open("rb") as stream:
        reader = make_reader(stream, decoder_factories=[DecoderFactory()])
        ((_, _, _, update),) = list(reader.iter_decoded_messages(topics=["/scene"]))
    entities = {e.id: e for e in update.entities}
    assert set(entities) == {"obstacle/0", "obstacle/1", "obstacle/2", "bounds"}
    for entity in entities.values():
        assert entity.frame_id == "world"
    count = [len(e.cubes) + len(e.cylinders) + len(e.triangles) for k, e in entities.items() if k != "bounds"]
    assert count == [1, 1, 1]

    (cube,) = entities["obstacle/0"].cubes
    assert (cube.pose.position.x, cube.pose.position.y, cube.pose.position.z) == pytest.approx((5.0, 5.0, 0.4))
    q = cube.pose.orientation
    assert (q.x, q.y, q.z, q.w) == pytest.approx((0.0, 0.0, math.sin(0.3), math.cos(0.3)))
    assert (cube.size.x, cube.size.y, cube.size.z) == pytest.approx((2.0, 0.4, 0.8))

    (cyl,) = entities["obstacle/1"].cylinders
    assert (cyl.pose.position.x, cyl.pose.position.y, cyl.pose.position.z) == pytest.approx((2.0, 7.0, 0.6))
    assert (cyl.size.x, cyl.size.y, cyl.size.z) == pytest.approx((0.6, 0.6, 1.2))
    assert (cyl.bottom_scale, cyl.top_scale) == (1.0, 1.0)

    (tri,) = entities["obstacle/2"].triangles
    points = np.array([(p.x, p.y, p.z) for p in tri.points])
    vertices = np.array(scene.obstacles[2].vertices)
    np.testing.assert_array_equal(points[:5, :2], vertices)
    np.testing.assert_array_equal(points[5:, :2], vertices)
    assert set(points[:5, 2]) == {0.0} and set(points[5:, 2]) == {0.5}
    triangles = points[np.array(tri.indices).reshape(-1, 3)]
    top = triangles[(triangles[:, :, 2] == 0.5).all(axis=1)]
    # The top faces tile the concave polygon exactly: their union is the polygon, their areas add up to it.
    polygons = [shapely.Polygon(t[:, :2]) for t in top]
    footprint = scene.obstacles[2].geometry
    assert sum(p.area for p in polygons) == pytest.approx(footprint.area)
    assert shapely.union_all(polygons).symmetric_difference(footprint).area == pytest.approx(0.0, abs=1e-12)
    # counter-clockwise seen from above: the top faces point up
    assert all(shapely.is_ccw(shapely.LinearRing(t[:, :2])) for t in top)
    assert len(tri.indices) == 3 * (2 * 3 + 2 * 5)  # top and bottom (n - 2 each) plus two per side


def test_bad_step_inputs_raise_clear_errors(tmp_path: Path) -> None:
    ok = np.ones(BEAMS, np.float32)
    with EpisodeLogger(
        tmp_path / "bad.mcap", scene=_scene(), metadata={}, lidar_angles=ANGLES, range_max=3.5, goal=GOAL
    ) as log:
        with pytest.raises(ObservationError, match=r"ranges has shape \(10,\)"):
            log.log_step(0.0, (1.0, 1.0, 0.0), np.ones(10), (0.0, 0.0))
        with pytest.raises(LogFormatError, match="t -1"):
            log.log_step(-1.0, (1.0, 1.0, 0.0), ok, (0.0, 0.0))
        with pytest.raises(LogFormatError, match="t nan"):
            log.log_step(math.nan, (1.0, 1.0, 0.0), ok, (0.0, 0.0))
        log.log_step(0.0, (1.0, 1.0, 0.0), ok, (0.0, 0.0), np.zeros((3, 60, 60), np.float32))
        with pytest.raises(ObservationError, match="this episode's maps"):
            log.log_step(0.1, (1.0, 1.0, 0.0), ok, (0.0, 0.0), np.zeros((3, 60, 60), np.uint8))
        with pytest.raises(LogFormatError, match="not JSON"):
            log.log_outcome({"outcome": "error", "spl": math.nan}, 0.1)
    with pytest.raises(LogFormatError, match="after close"):
        log.log_step(0.2, (1.0, 1.0, 0.0), ok, (0.0, 0.0))
    assert read_episode(tmp_path / "bad.mcap").steps == 1


def test_metadata_must_be_text(tmp_path: Path) -> None:
    with pytest.raises(LogFormatError, match=r"'seed': 7.*str"):
        EpisodeLogger(
            tmp_path / "m.mcap", scene=_scene(), metadata={"seed": 7}, lidar_angles=ANGLES, range_max=3.5, goal=GOAL
        )


def test_maps_on_some_steps_read_back_with_their_step_indices(tmp_path: Path) -> None:
    path = tmp_path / "sparse_maps.mcap"
    rng = np.random.default_rng(4)
    maps = {k: (rng.random((3, 60, 60)) < 0.1).astype(np.float32) for k in (0, 3, 7)}
    with EpisodeLogger(path, scene=_scene(), metadata={}, lidar_angles=ANGLES, range_max=3.5, goal=GOAL) as log:
        for k in range(10):
            log.log_step(0.1 * k, (1.0 + 0.01 * k, 1.0, 0.0), np.ones(BEAMS, np.float32), (0.1, 0.0), maps.get(k))
    episode = read_episode(path)
    assert episode.steps == 10
    np.testing.assert_array_equal(episode.local_map_steps, [0, 3, 7])
    np.testing.assert_array_equal(episode.local_maps, np.stack([maps[0], maps[3], maps[7]]))


def _replay_through_stock_writer(path: Path, **writer_kwargs) -> bytes:
    """The file mcap.writer.Writer writes from the records of ``path`` (up to the data end), in file order."""
    out = io.BytesIO()
    writer = Writer(out, **writer_kwargs)
    with path.open("rb") as stream:
        for record in StreamReader(stream, validate_crcs=True).records:
            if isinstance(record, Header):
                writer.start(record.profile, record.library)
            elif isinstance(record, Schema):
                assert writer.register_schema(record.name, record.encoding, record.data) == record.id
            elif isinstance(record, Channel):
                channel_id = writer.register_channel(
                    record.topic, record.message_encoding, record.schema_id, record.metadata
                )
                assert channel_id == record.id
            elif isinstance(record, Metadata):
                writer.add_metadata(record.name, record.metadata)
            elif isinstance(record, Message):
                writer.add_message(
                    record.channel_id, record.log_time, record.data, record.publish_time, record.sequence
                )
            elif isinstance(record, DataEnd):
                break
    writer.finish()
    return out.getvalue()


def test_file_is_byte_for_byte_what_the_stock_mcap_writer_writes(tmp_path: Path) -> None:
    """The lean writer lays the file out as mcap.writer.Writer does: chunk, message indexes, summary, footer."""
    ep = _episode(40)
    path = tmp_path / "episode.mcap"
    _write(path, ep, {"outcome": "success", "steps": 40}, compression="none")

    assert _replay_through_stock_writer(path, compression=CompressionType.NONE) == path.read_bytes()


def test_every_index_of_a_multi_chunk_file_points_at_its_record(tmp_path: Path) -> None:
    ep = _episode(120)
    path = tmp_path / "chunks.mcap"
    _write(path, ep, {"outcome": "success"}, chunk_size=128 * 1024)
    data = path.read_bytes()

    def record_at(buffer: bytes, offset: int):
        return next(iter(StreamReader(io.BytesIO(buffer[offset:]), skip_magic=True, emit_chunks=True).records))

    with path.open("rb") as stream:
        summary = make_reader(stream).get_summary()
    assert summary is not None and len(summary.chunk_indexes) > 3
    stats = summary.statistics
    messages = [m for m in StreamReader(io.BytesIO(data), validate_crcs=True).records if isinstance(m, Message)]
    counts: dict[int, int] = {}
    for m in messages:
        counts[m.channel_id] = counts.get(m.channel_id, 0) + 1
    assert (stats.message_count, stats.chunk_count, stats.channel_message_counts) == (
        len(messages),
        len(summary.chunk_indexes),
        counts,
    )
    assert (stats.message_start_time, stats.message_end_time) == (0, max(m.log_time for m in messages))
    seen = 0
    for chunk_index in summary.chunk_indexes:
        chunk = record_at(data, chunk_index.chunk_start_offset)
        assert isinstance(chunk, Chunk) and chunk.compression == "zstd"
        assert len(chunk.data) == chunk_index.compressed_size
        assert (chunk.message_start_time, chunk.message_end_time) == (
            chunk_index.message_start_time,
            chunk_index.message_end_time,
        )
        content = zstandard.decompress(chunk.data, chunk.uncompressed_size)
        assert len(content) == chunk_index.uncompressed_size and zlib.crc32(content) == chunk.uncompressed_crc
        index_end = chunk_index.chunk_start_offset + chunk_index.chunk_length + chunk_index.message_index_length
        for channel_id, offset in chunk_index.message_index_offsets.items():
            assert chunk_index.chunk_start_offset + chunk_index.chunk_length <= offset < index_end
            index = record_at(data, offset)
            assert isinstance(index, MessageIndex) and index.channel_id == channel_id
            for log_time, message_offset in index.records:
                message = record_at(content, message_offset)
                assert isinstance(message, Message)
                assert (message.channel_id, message.log_time, message.publish_time) == (channel_id, log_time, log_time)
                seen += 1
    assert seen == len(messages)


@pytest.mark.parametrize("compression", ["lz4", "none"])
def test_other_chunk_compressions_round_trip(tmp_path: Path, compression: str) -> None:
    ep = _episode(30)
    path = tmp_path / f"{compression}.mcap"
    _write(path, ep, {"outcome": "success"}, compression=compression, chunk_size=64 * 1024)
    log = read_episode(path)
    assert log.complete and log.steps == 30
    _assert_prefix(log, ep, 30)


def test_loggers_open_side_by_side_and_overwritten_files_read_back(tmp_path: Path) -> None:
    """Several envs log at once (chunk buffers are pooled per process); an existing log is replaced."""
    eps = [_episode(60, seed) for seed in range(3)]
    paths = [tmp_path / f"ep{k}.mcap" for k in range(3)]
    paths[1].write_bytes(b"an older, longer file" * 100_000)
    logs = [
        EpisodeLogger(
            p, scene=_scene(), metadata=META, lidar_angles=ANGLES, range_max=3.5, goal=GOAL, chunk_size=50_000
        )
        for p in paths
    ]
    for k in range(60):
        for log, ep in zip(logs, eps, strict=True):
            log.log_step(ep["times"][k], tuple(ep["poses"][k]), ep["scans"][k], tuple(ep["commands"][k]), ep["maps"][k])
    for log in logs:
        log.close()
    for path, ep in zip(paths, eps, strict=True):
        log = read_episode(path)
        assert log.complete and log.steps == 60
        _assert_prefix(log, ep, 60)


def test_the_zstd_level_is_a_parameter_and_every_level_reads_back_the_same(tmp_path: Path) -> None:
    ep = _episode(200, seed=4)
    sizes = {}
    for level in (-5, ZSTD_LEVEL, 9):
        path = tmp_path / f"level{level}.mcap"
        _write(path, ep, zstd_level=level)
        sizes[level] = path.stat().st_size
        _assert_prefix(read_episode(path), ep, 200)
    assert sizes[9] < sizes[ZSTD_LEVEL] < sizes[-5]  # higher levels compress more
    with pytest.raises(LogFormatError, match="zstd_level 99"):
        _write(tmp_path / "bad.mcap", ep, zstd_level=99)
