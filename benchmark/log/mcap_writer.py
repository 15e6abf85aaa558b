"""A chunked, indexed MCAP writer for one episode: the file ``mcap.writer.Writer`` writes, at a fraction of its
per-message cost (:class:`EpisodeWriter`). Generic MCAP: it knows records, not topics.

What made it cheap (measured and kept in ``perf/mcap_log.py``): a step's messages added at once with their record
headers packed straight into a reused chunk buffer, the message index kept as ints in arrays, Schema and Channel
records serialised once per process, one zstd compressor per thread and level.
"""

from __future__ import annotations

import struct
import sys
import threading
import zlib
from array import array
from collections.abc import Callable, Mapping, Sequence
from typing import Any, BinaryIO

import lz4.frame
import zstandard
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
    Metadata,
    MetadataIndex,
    Schema,
    Statistics,
    SummaryOffset,
)

from benchmark.log.contract import MAGIC, ZSTD_LEVEL

__all__ = ["EpisodeWriter", "bounded_put", "record_bytes"]

_CACHE_SIZE = 64


def bounded_put(cache_dict: dict[Any, Any], key: Any, value: Any) -> Any:
    """Stores ``value`` under ``key`` in a per-process cache of at most 64 entries (the oldest goes first) and
    returns it. Bounded: a run over many generated scenes would otherwise keep every scene; a miss only costs
    rebuilding."""
    if len(cache_dict) >= _CACHE_SIZE:
        cache_dict.pop(next(iter(cache_dict)))  # the oldest entry
    cache_dict[key] = value
    return value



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


def record_bytes(record: McapRecord) -> bytes:
    """The serialised bytes of one MCAP record (opcode, length, body), as ``mcap.writer.Writer`` writes it."""
    builder = RecordBuilder()
    record.write(builder)
    return builder.end()


_RECORDS: dict[tuple[Any, ...], bytes] = {}
_CHUNK_BUFFERS: list[bytearray] = []  # idle chunk buffers of finished writers (see EpisodeWriter)


def _cached_record(kind: type[Schema | Channel], **fields: Any) -> bytes:
    """The bytes of a Schema or Channel record: every episode registers the same ones (same ids too), and each
    is written twice (chunk and summary), so they are serialised once per process (metadata as an items tuple)."""
    key = (kind, *fields.values())
    data = _RECORDS.get(key)
    if data is None:
        if kind is Channel:
            fields["metadata"] = dict(fields["metadata"])
        data = bounded_put(_RECORDS, key, record_bytes(kind(**fields)))
    return data


class EpisodeWriter:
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
        self._write(MAGIC)
        self._write(record_bytes(Header(profile="", library=library)))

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
        record = record_bytes(Metadata(name=name, metadata=dict(data)))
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
            record_bytes(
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
        self._write(record_bytes(DataEnd(data_section_crc=0)))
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
        footer.summary_crc = zlib.crc32(record_bytes(footer)[:-4], zlib.crc32(data))
        self._write(data)
        self._write(record_bytes(footer))
        self._write(MAGIC)
        self._release_buffer()

    def _release_buffer(self) -> None:
        """Returns the chunk buffer to the pool (a few, of bounded size: enough for loggers open side by side)."""
        buffer, self._buffer = self._buffer, bytearray()
        if len(_CHUNK_BUFFERS) < 4 and len(buffer) <= 4 * max(self._chunk_size, 1 << 20):
            _CHUNK_BUFFERS.append(buffer)
