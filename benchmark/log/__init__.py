"""MCAP episode logs: one file per episode that Foxglove opens as is and that :func:`read_episode` reads back.

The package in the order a reader meets it:

* :mod:`benchmark.log.contract`: what a log holds (topics, schemas, frames, metadata records, the map layout), the
  one module that writer and reader both import;
* :mod:`benchmark.log.wire`: the per-step protobuf fields encoded by hand, byte for byte the stock encoder's;
* :mod:`benchmark.log.entities`: the scene as Foxglove scene entities;
* :mod:`benchmark.log.mcap_writer`: a generic chunked, indexed MCAP writer (the stock writer's file, faster);
* :mod:`benchmark.log.logger`: :class:`EpisodeLogger`, one episode to one file;
* :mod:`benchmark.log.reader`: :func:`read_episode` and :class:`EpisodeLog`.
"""

from benchmark.log.contract import BASE_FRAME, LOG_FORMAT_VERSION, TOPICS, WORLD_FRAME, ZSTD_LEVEL
from benchmark.log.logger import EpisodeLogger
from benchmark.log.reader import EpisodeLog, read_episode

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
