"""Reference (OpenCV loop) vs fast matcher scene similarity, side by side; prints one JSON line.

(a) one 60 x 60 local map x 360 rotations matched in a 200 x 200 map (Eq. 14 for one map), with the threads the
matcher picks (``fast_threads``: the cores free when it starts) and with one thread; (b) per map in a batch of 100
maps; (c) SS_global with defaults (60 px windows, stride 20, 36 angles) on two 200 x 200 maps; (d) (a) again while a
busy loop (another process) occupies a core, both sides measured under it; (e) as (a) in a 384 x 384 map (the size
of the real maps in tests/data/maps), with the backend the default chooses and, for comparison, the FFT forced.
Maps are seeded random boxes. Times are medians of a few runs after two warm-up runs (oneDNN builds and caches its
int8 kernels over the first calls), in seconds. The machine may be shared, so rerun when figures look noisy.
Run: ``.venv/bin/python perf/similarity.py``.
"""

from __future__ import annotations

import json
import os
import platform
import statistics
import subprocess
import sys
import time
from collections.abc import Callable

import numpy as np
import torch

from metrics import _matching
from metrics._corner_correlation import free_cores
from metrics._matching import corner_counts
from metrics.similarity import LOCAL_ANGLES, global_obstacle_map, ss_global, ss_score

SEED = 20240611


def box_map(rng: np.random.Generator, size: int = 200, n_boxes: int = 30) -> np.ndarray:
    """A walled ``size x size`` binary map with ``n_boxes`` random rectangles (1 = obstacle)."""
    grid = np.zeros((size, size), np.uint8)
    for _ in range(n_boxes):
        x, y = rng.integers(0, size, 2)
        w, h = rng.integers(4, 30, 2)
        grid[y : y + h, x : x + w] = 1
    grid[:3], grid[-3:], grid[:, :3], grid[:, -3:] = 1, 1, 1, 1
    return grid


def timed(fn: Callable[[], object], repeats: int) -> tuple[float, object]:
    out = fn()  # warm-up: caches, oneDNN kernels
    out = fn()
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - start)
    return statistics.median(times), out


def local_maps(rng: np.random.Generator, source: np.ndarray, n: int) -> np.ndarray:
    corners = rng.integers(0, source.shape[0] - 60, (n, 2))
    return np.stack([source[y : y + 60, x : x + 60] for y, x in corners])


def main() -> None:
    rng = np.random.default_rng(SEED)
    train, test = box_map(rng), box_map(rng)
    image = global_obstacle_map(train)
    maps = local_maps(rng, global_obstacle_map(test), 100)
    # Drawn after (a) and (b)'s maps, so their figures stay comparable with earlier runs. 110 boxes keep the
    # obstacle density of 30 boxes in 200 x 200.
    image_c = global_obstacle_map(box_map(rng, 384, 110))
    map_c = local_maps(rng, global_obstacle_map(box_map(rng, 384, 110)), 1)

    def one(method: str, device: str = "cpu", batch: np.ndarray = maps[:1]):
        return ss_score(image, batch, angles=LOCAL_ANGLES, method=method, device=device, progress=False)

    angles = tuple(float(a) for a in LOCAL_ANGLES)
    threads_a = free_cores()
    ref_a, out_ref_a = timed(lambda: one("reference"), 3)
    fast_a, out_fast_a = timed(lambda: one("fast"), 5)
    fast_a1, out_fast_a1 = timed(lambda: _matching.match_fast(image, maps[:1], angles, threads=1), 5)
    ref_5, out_ref_5 = timed(lambda: one("reference", batch=maps[:5]), 1)
    fast_100, out_fast_100 = timed(lambda: one("fast", batch=maps), 1)
    ref_b, out_ref_b = timed(lambda: ss_global(train, test, method="reference", progress=False), 1)
    fast_b, out_fast_b = timed(lambda: ss_global(train, test, progress=False), 5)

    # (d): a busy loop in another process takes one core; both sides are measured while it runs.
    busy = subprocess.Popen([sys.executable, "-c", "while True: pass"])
    try:
        time.sleep(0.5)
        threads_d = free_cores()
        ref_d, out_ref_d = timed(lambda: one("reference"), 3)
        fast_d, out_fast_d = timed(lambda: one("fast"), 5)
    finally:
        busy.kill()
        busy.wait()

    def big(method: str):
        return ss_score(image_c, map_c, angles=LOCAL_ANGLES, method=method, progress=False)

    ref_c, out_ref_c = timed(lambda: big("reference"), 1)
    fast_c, out_fast_c = timed(lambda: big("fast"), 3)
    angles_c = tuple(float(a) for a in LOCAL_ANGLES)
    fft_c, out_fft_c = timed(lambda: _matching.match_fast(image_c, map_c, angles_c, backend="fft"), 3)

    cuda = None
    if torch.cuda.is_available():

        def on_cuda():
            result = one("fast", "cuda", maps)
            torch.cuda.synchronize()
            return result

        cuda_100, out_cuda = timed(on_cuda, 2)
        cuda = {
            "device": torch.cuda.get_device_name(0),
            "a_batch100_per_map_s": cuda_100 / len(maps),
            "a_batch100_ratio_vs_cpu_reference": ref_a / (cuda_100 / len(maps)),
            "a_batch100_max_abs_error_vs_cpu_fast": float(np.abs(out_cuda.scores - out_fast_100.scores).max()),
        }

    figures = {
        "benchmark": "similarity",
        "seed": SEED,
        "cpu": platform.processor() or platform.machine(),
        "cpu_count": os.cpu_count(),
        "torch_threads": torch.get_num_threads(),
        "a_one_map_360_rotations": {
            "reference_s": ref_a,
            "fast_s": fast_a,
            "ratio": ref_a / fast_a,
            "fast_threads": threads_a,
            "fast_1thread_s": fast_a1,
            "ratio_1thread": ref_a / fast_a1,
            "max_abs_error_1thread": float(np.abs(out_fast_a1.scores - out_ref_a.scores).max()),
            "backend": _matching.select_backend(torch.device("cpu"), image.shape, 60, 60,
                                                float(corner_counts(maps[:1]).mean())),
            "max_abs_error": float(np.abs(out_fast_a.scores - out_ref_a.scores).max()),
        },
        "b_batch100": {
            "reference_per_map_s": ref_5 / 5,
            "fast_per_map_s": fast_100 / len(maps),
            "ratio": (ref_5 / 5) / (fast_100 / len(maps)),
            "max_abs_error_first5": float(np.abs(out_fast_100.scores[:5] - out_ref_5.scores).max()),
        },
        "c_ss_global_defaults": {
            "reference_s": ref_b,
            "fast_s": fast_b,
            "ratio": ref_b / fast_b,
            "n_windows": out_fast_b.n_templates,
            "ss_global": out_fast_b.score,
            "max_abs_error": float(np.abs(out_fast_b.scores - out_ref_b.scores).max()),
        },
        "d_one_map_busy_core": {
            "reference_s": ref_d,
            "fast_s": fast_d,
            "ratio": ref_d / fast_d,
            "fast_threads": threads_d,
            "max_abs_error": float(np.abs(out_fast_d.scores - out_ref_d.scores).max()),
        },
        "e_one_map_360_rotations_384px": {
            "reference_s": ref_c,
            "fast_s": fast_c,
            "ratio": ref_c / fast_c,
            "fast_backend": _matching.select_backend(torch.device("cpu"), image_c.shape, 60, 60,
                                                     float(corner_counts(map_c).mean())),
            "fft_forced_s": fft_c,
            "fft_forced_ratio": ref_c / fft_c,
            "max_abs_error": float(np.abs(out_fast_c.scores - out_ref_c.scores).max()),
            "fft_vs_fast_identical": bool(np.array_equal(out_fft_c.scores, out_fast_c.scores)),
        },
        "cuda": cuda,
    }
    print(json.dumps(figures))


if __name__ == "__main__":
    main()
