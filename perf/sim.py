"""Simulator throughput: env steps/s (360 beams, local-map observation) with MCAP logging off and on, beside the
raw ``rayTestBatch`` scan rate of the same scene and the per-scan time of both LiDAR backends (``geometry``, the
default, and ``pybullet``) side by side, all measured in this run on one core.

Prints one JSON line. Targets (issue 4): env step >= 0.75x the raw scan rate without logging; logging costs
<= 15% more. The geometry backend should take <= 120 us per 360-beam scan of scene a.

    .venv/bin/python perf/sim.py [--steps 3000] [--scene a]
"""

from __future__ import annotations

import argparse
import json
import math
import os
import sys
import tempfile
import time
from pathlib import Path

# perf/scenegen.py is named like the package: keep this folder off the import path.
sys.path[:] = [p for p in sys.path if Path(p or ".").resolve() != Path(__file__).resolve().parent]

import numpy as np
import pybullet

from benchmark.env import NavEnv
from benchmark.lidar import LIDAR_BACKENDS, Lidar, LidarConfig


def raw_scan_rate(env: NavEnv, scans: int) -> float:
    """Scans/s of one bare rayTestBatch call of 360 beams from the episode starts (no env, no numpy post-processing)."""
    world = env.world
    angles = world.lidar.angles.astype(np.float64)
    starts = [e.start for e in env.fixed_episodes[:20]]
    batches = []
    for x, y, yaw in starts:
        origin = np.tile([x, y, world.robot.lidar_height], (len(angles), 1))
        end = origin.copy()
        end[:, 0] += 3.5 * np.cos(yaw + angles)
        end[:, 1] += 3.5 * np.sin(yaw + angles)
        batches.append((origin, end))
    begin = time.perf_counter()
    for i in range(scans):
        origin, end = batches[i % len(batches)]
        pybullet.rayTestBatch(origin, end, numThreads=1, physicsClientId=world.client)
    return scans / (time.perf_counter() - begin)


def scan_us(env: NavEnv, scans: int) -> dict[str, float]:
    """Microseconds per ``Lidar.scan`` (360 beams, noiseless) of each backend, alternating backends pose by pose
    over the episode starts so that both see the same poses and the same machine load."""
    world = env.world
    lidars = {b: Lidar(LidarConfig(backend=b), world.client, scene=world.scene) for b in LIDAR_BACKENDS}
    starts = [e.start for e in env.fixed_episodes[:20]]
    z = world.robot.lidar_height
    spent = dict.fromkeys(lidars, 0.0)
    for i in range(scans):
        x, y, yaw = starts[i % len(starts)]
        for backend, lidar in lidars.items():
            begin = time.perf_counter()
            lidar.scan(x, y, yaw, z)
            spent[backend] += time.perf_counter() - begin
    return {b: spent[b] / scans * 1e6 for b in lidars}


EPISODES: list[int] = []


def goal_seeking_action(info: dict) -> int:
    """The DQN action turning towards the goal: a typical, goal-reaching driver (episodes of ~100-400 steps)."""
    (x, y, yaw), (gx, gy) = info["pose"], info["goal"]
    alpha = math.remainder(math.atan2(gy - y, gx - x) - yaw, 2 * math.pi)
    return 1 if abs(alpha) < 0.1 else (2 if alpha > 0 else 0)


def env_rate(env: NavEnv, steps: int) -> float:
    """Env steps/s driving towards the goal with DQN actions, resetting to the next fixed episode when one ends."""
    episode = 0
    episodes = EPISODES
    _, info = env.reset(options={"episode": episode})
    begin = time.perf_counter()
    for _ in range(steps):
        _, _, terminated, truncated, info = env.step(goal_seeking_action(info))
        if terminated or truncated:
            episode = (episode + 1) % len(env.fixed_episodes)
            _, info = env.reset(options={"episode": episode})
            episodes.append(1)
    return steps / (time.perf_counter() - begin)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--steps", type=int, default=6000, help="steps per mode, split into --rounds")
    parser.add_argument("--rounds", type=int, default=6)
    parser.add_argument("--scene", default="a")
    parser.add_argument("--log-map-every", type=int, default=1, help="log the local map every k-th step")
    args = parser.parse_args()
    if hasattr(os, "sched_setaffinity"):
        os.sched_setaffinity(0, {sorted(os.sched_getaffinity(0))[0]})
    with tempfile.TemporaryDirectory() as tmp:
        plain = NavEnv("paper12-v0", args.scene, observation="local_map")
        logged = NavEnv(
            "paper12-v0", args.scene, observation="local_map", log_dir=Path(tmp), log_map_every=args.log_map_every
        )
        env_rate(plain, 200)  # warm-up
        rows = {"raw": [], "off": [], "on": []}
        scan_rows: dict[str, list[float]] = {b: [] for b in LIDAR_BACKENDS}
        # Interleave short rounds so load changes on a shared machine hit all of them alike.
        for _ in range(args.rounds):
            rows["raw"].append(raw_scan_rate(plain, args.steps // args.rounds))
            for backend, us in scan_us(plain, args.steps // args.rounds).items():
                scan_rows[backend].append(us)
            rows["off"].append(env_rate(plain, args.steps // args.rounds))
            rows["on"].append(env_rate(logged, args.steps // args.rounds))
        plain.close()
        logged.close()
        logs = list(Path(tmp).glob("*.mcap"))
        total_bytes = sum(p.stat().st_size for p in logs)
    raw, off, on = (float(np.median(v)) for v in rows.values())
    geometry_us, pybullet_us = (float(np.median(scan_rows[b])) for b in ("geometry", "pybullet"))
    print(
        json.dumps(
            {
                "bench": "sim",
                "scene": f"paper12-v0/{args.scene}",
                "beams": 360,
                "observation": "local_map",
                "raw_scans_per_s": round(raw, 1),
                "env_steps_per_s_log_off": round(off, 1),
                "env_steps_per_s_log_on": round(on, 1),
                "env_over_raw": round(off / raw, 3),
                "logging_cost": round(off / on - 1.0, 3),
                "lidar_backend": plain.world.lidar_config.backend,
                "scan_us_geometry": round(geometry_us, 1),
                "scan_us_pybullet": round(pybullet_us, 1),
                "scan_pybullet_over_geometry": round(pybullet_us / geometry_us, 2),
                "log_map_every": args.log_map_every,
                "mean_episode_steps": round(2 * args.steps / max(len(EPISODES), 1)),
                # Every round replays the same episodes into the same files, so the files hold one round's steps.
                "mcap_bytes_per_1000_steps": round(total_bytes / (args.steps // args.rounds) * 1000),
                "targets": {"env_over_raw": 0.75, "logging_cost": 0.15, "scan_us_geometry": 120},
            }
        )
    )


if __name__ == "__main__":
    main()
