"""Cost of MCAP episode logging: microseconds per ``EpisodeLogger.log_step`` and bytes per 1,000 steps.

A synthetic episode with DESIGN.md's default sensor (360 beams over 360 degrees, 3.5 m) and a binary 3 x 60 x 60
float32 local map (a ring of obstacle pixels that moves with the robot, the position disc and a goal disc) is
logged with zstd chunk compression, in episodes of ``--episode-steps`` steps (one file each, as ``NavEnv`` writes
them), the map on every ``--log-map-every``-th step. The time covers opening each logger (schemas, metadata,
scene), ``log_step``, the outcome and ``close`` (compression of the last chunk and the summary), divided by the
number of steps; the step inputs are prepared beforehand. The file size is reported per 1,000 steps, and the cost
against the 0.5 ms env step that the 15 % budget of the benchmark issue refers to (``perf/sim.py`` measures that
budget on the env itself).

What the logger costs and what made it cheap (history moved here from ``benchmark/log.py``; issue 4 allowed logging
<= 15 % of env throughput, ``perf/sim.py`` measures that on the env): ~45 us per step with 360 beams and a
3 x 60 x 60 map on every step, open and close included (the stock-writer version took ~80 us and cost the env ~28 %).
Where it goes: chunk compression and CRC (~15 us), the map's binary check and cell interleave (~10 us), per-episode
open and close (~0.3 + ~0.8 ms). Each of these was measured:

- Messages are serialised by hand: a protobuf message is the concatenation of its fields, so constant fields are
  encoded once and each step adds timestamp (encoded once per simulated time), pose (one ``struct.pack``), packed
  ranges or cell bytes. Tests decode every message with the generic decoder built from the file's schema, and
  compare its bytes with the stock encoder's (``tests/benchmark/test_log_wire.py``).
- ``benchmark.log.mcap_writer.EpisodeWriter`` replaces ``mcap.writer.Writer`` (~5 us per message): it writes a
  step's records straight into a reused chunk buffer and lays the file out exactly as the stock writer does (a test
  replays a log through ``mcap.writer.Writer`` and gets the same bytes). Reusing the buffer matters most: a fresh
  1 MiB buffer per chunk cost ~25 us per env step in kernel page faults, invisible to Python profilers.
- What every episode of a run repeats is built once per process: FileDescriptorSets, Schema and Channel records, the
  SceneUpdate and scene JSON (by scene content hash), the beam-angle JSON, the package version.
- zstd level -1 (``benchmark.log.ZSTD_LEVEL``, ``EpisodeLogger(zstd_level=...)``) with a reused compressor.

    .venv/bin/python perf/mcap_log.py [--steps 2000] [--episode-steps 120] [--log-map-every 1] [--repeats 3]
"""

from __future__ import annotations

import argparse
import json
import platform
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent.parent))

from benchmark.log import ZSTD_LEVEL, EpisodeLogger, read_episode
from scenegen.scene import Obstacle, Scene

ENV_STEP_S = 0.5e-3
BUDGET = 0.15


def synthetic_inputs(steps: int, beams: int, rng: np.random.Generator) -> list[tuple]:
    """Per-step (t, pose, ranges, command, local_map) tuples resembling a driving robot."""
    angles = np.linspace(-np.pi, np.pi, beams, endpoint=False)
    yy, xx = np.mgrid[0:60, 0:60]
    disc = ((yy - 29.5) ** 2 + (xx - 29.5) ** 2 <= 3.0**2).astype(np.float32)
    inputs = []
    for k in range(steps):
        t = 0.1 * k
        pose = (1.0 + 0.015 * k, 1.0 + 0.01 * k, 0.01 * k)
        ranges = np.minimum(1.5 + 0.5 * np.sin(angles * 3 + 0.02 * k) + rng.normal(0, 0.01, beams), 3.5)
        ranges = ranges.astype(np.float32)
        m = np.zeros((3, 60, 60), dtype=np.float32)
        x = np.clip((ranges * np.cos(angles) / 0.05 + 30).astype(int), 0, 59)
        y = np.clip((-ranges * np.sin(angles) / 0.05 + 30).astype(int), 0, 59)
        m[0, y, x] = 1.0
        m[1] = disc
        gx, gy = 30 + int(20 * np.cos(0.01 * k)), 30 + int(20 * np.sin(0.01 * k))
        m[2] = ((yy - gy) ** 2 + (xx - gx) ** 2 <= 9).astype(np.float32)
        inputs.append((t, pose, ranges, (0.15, 0.1 * np.sin(0.05 * k)), m))
    return inputs


def measure(folder: Path, inputs: list[tuple], scene: Scene, beams: int, episode_steps: int, map_every: int) -> float:
    """Seconds per step for logging ``inputs`` as episodes of ``episode_steps`` steps, one file each in ``folder``."""
    angles = np.linspace(-np.pi, np.pi, beams, endpoint=False)
    start = time.perf_counter()
    for first in range(0, len(inputs), episode_steps):
        episode = inputs[first : first + episode_steps]
        with EpisodeLogger(
            folder / f"episode_{first // episode_steps:04d}.mcap",
            scene=scene,
            metadata={"policy": "perf", "episode": str(first // episode_steps)},
            lidar_angles=angles,
            range_max=3.5,
            goal=(8.0, 8.0),
        ) as log:
            for k, (t, pose, ranges, command, local_map) in enumerate(episode):
                with_map = map_every > 0 and k % map_every == 0
                log.log_step(t - episode[0][0], pose, ranges, command, local_map if with_map else None)
            log.log_outcome({"outcome": "timeout", "steps": len(episode)}, episode[-1][0] - episode[0][0])
    return (time.perf_counter() - start) / len(inputs)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=2000)
    parser.add_argument("--episode-steps", type=int, default=120, help="steps per episode file")
    parser.add_argument("--log-map-every", type=int, default=1, help="log the local map every k-th step (0: never)")
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    beams = 360
    scene = Scene(
        id="perf",
        obstacles=(Obstacle.box((5.0, 5.0), (2.0, 0.2), 0.3), Obstacle.cylinder((2.0, 7.0), 0.3)),
    )
    inputs = synthetic_inputs(args.steps, beams, np.random.default_rng(0))
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        measure(folder, inputs[:100], scene, beams, args.episode_steps, args.log_map_every)  # warm-up: imports, caches
        for path in folder.glob("*.mcap"):
            path.unlink()
        per_step = min(
            measure(folder, inputs, scene, beams, args.episode_steps, args.log_map_every) for _ in range(args.repeats)
        )
        paths = sorted(folder.glob("*.mcap"))
        size = sum(path.stat().st_size for path in paths)
        start = time.perf_counter()
        steps = sum(read_episode(path).steps for path in paths)
        read_s = time.perf_counter() - start
        assert steps == args.steps
    us = per_step * 1e6
    print(
        json.dumps(
            {
                "script": "perf/mcap_log.py",
                "python": platform.python_version(),
                "steps": args.steps,
                "beams": beams,
                "local_map": [3, 60, 60],
                "episode_steps": args.episode_steps,
                "log_map_every": args.log_map_every,
                "compression": f"zstd level {ZSTD_LEVEL}",
                "us_per_log_step": round(us, 1),
                "bytes_per_1000_steps": round(size * 1000 / args.steps),
                "overhead_vs_0_5ms_env_step": round(per_step / ENV_STEP_S, 3),
                "within_15_percent_budget": per_step <= BUDGET * ENV_STEP_S,
                "read_us_per_step": round(read_s / args.steps * 1e6, 1),
            }
        )
    )


if __name__ == "__main__":
    main()
