"""Cost of MCAP episode logging: microseconds per ``EpisodeLogger.log_step`` and bytes per 1,000 steps.

A synthetic episode with DESIGN.md's default sensor (360 beams over 360 degrees, 3.5 m) and a binary 3 x 60 x 60
float32 local map (a ring of obstacle pixels that moves with the robot, the position disc and a goal disc) is
logged with zstd chunk compression. The time covers ``log_step`` and the final ``close`` (compression of the last
chunk and the summary), divided by the number of steps; the step inputs are prepared beforehand. The file size
is reported per 1,000 steps, and the cost against the 0.5 ms env step that the 15 % budget of the benchmark issue
refers to.

    .venv/bin/python perf/mcap_log.py [--steps 2000] [--repeats 3]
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

from benchmark.log import EpisodeLogger, read_episode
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


def measure(path: Path, inputs: list[tuple], scene: Scene, beams: int) -> float:
    """Seconds per step for logging ``inputs`` into ``path``."""
    angles = np.linspace(-np.pi, np.pi, beams, endpoint=False)
    start = time.perf_counter()
    with EpisodeLogger(
        path, scene=scene, metadata={"policy": "perf"}, lidar_angles=angles, range_max=3.5, goal=(8.0, 8.0)
    ) as log:
        for t, pose, ranges, command, local_map in inputs:
            log.log_step(t, pose, ranges, command, local_map)
        log.log_outcome({"outcome": "timeout", "steps": len(inputs)}, inputs[-1][0])
    return (time.perf_counter() - start) / len(inputs)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=2000)
    parser.add_argument("--repeats", type=int, default=3)
    args = parser.parse_args()
    beams = 360
    scene = Scene(
        id="perf",
        obstacles=(Obstacle.box((5.0, 5.0), (2.0, 0.2), 0.3), Obstacle.cylinder((2.0, 7.0), 0.3)),
    )
    inputs = synthetic_inputs(args.steps, beams, np.random.default_rng(0))
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "episode.mcap"
        measure(path, inputs[:100], scene, beams)  # warm-up: imports, protobuf classes
        per_step = min(measure(path, inputs, scene, beams) for _ in range(args.repeats))
        size = path.stat().st_size
        start = time.perf_counter()
        log = read_episode(path)
        read_s = time.perf_counter() - start
        assert log.steps == args.steps
    us = per_step * 1e6
    print(
        json.dumps(
            {
                "script": "perf/mcap_log.py",
                "python": platform.python_version(),
                "steps": args.steps,
                "beams": beams,
                "local_map": [3, 60, 60],
                "compression": "zstd",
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
