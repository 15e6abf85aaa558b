"""Start-up time of the ``scenebench`` command line, for commands that need no simulator.

Prints one JSON line: the median wall time of ``scenebench suite list`` and ``scenebench --help`` in fresh
interpreters, next to the bare interpreter with numpy (the floor) and the time of importing everything the
commands defer (torch, PyBullet, the analysis), measured side by side in this run. Target: < 1.5 s (issue 22).

    .venv/bin/python perf/startup.py [--repeats 5]
"""

from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
CASES = {
    "suite_list": ["-c", "import scenebench_cli, sys; sys.exit(scenebench_cli.main(['suite', 'list']))"],
    "help": ["-c", "import scenebench_cli, sys; scenebench_cli.build_parser().format_help()"],
    "floor_numpy": ["-c", "import numpy"],
    "deferred_imports": ["-c", "import benchmark.analysis, benchmark.runner, leaderboard.service"],
}


def _wall(args: list[str]) -> float:
    start = time.perf_counter()
    subprocess.run([sys.executable, *args], cwd=ROOT, check=True, stdout=subprocess.DEVNULL)
    return time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    args = parser.parse_args()
    times: dict[str, list[float]] = {name: [] for name in CASES}
    for _ in range(args.repeats):  # interleaved, so load on the machine hits every case alike
        for name, case in CASES.items():
            times[name].append(_wall(case))
    med = {name: round(statistics.median(t), 3) for name, t in times.items()}
    print(json.dumps({"median_s": med, "repeats": args.repeats, "target_s": 1.5,
                      "suite_list_under_target": med["suite_list"] < 1.5,
                      "deferred_over_suite_list": round(med["deferred_imports"] / med["suite_list"], 2)}))


if __name__ == "__main__":
    main()
