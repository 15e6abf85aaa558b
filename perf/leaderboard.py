"""Leaderboard evaluation time and the sandbox's per-step overhead, side by side; prints one JSON line.

The same episodes of a protocol (default ``leaderboard-dev-v1``: 24 scenes x 5 episodes, 120 s limit) with APF,
each way in lock-step lanes of ``leaderboard.scoring.LANE_SLOTS`` episodes on one core:

* ``in_process``: the policy in the evaluating process (no isolation; the floor);
* ``process``: the policy in its own spawned process (what ``scenebench run`` does by default);
* ``sandbox``: the policy as a submission in the leaderboard's sandbox (own uid, namespaces, limits);
* ``evaluate_submission``: the whole evaluation of one stored submission in a fresh SQLite store: sandbox probe,
  start-up, episodes, SS_global of every scene against the reference (not cached yet) and the database writes.

Per-step overheads are (wall - in_process wall) / env steps, in microseconds. ``rows_equal`` checks that the three
ways gave the same outcome and step count in every episode.

    .venv/bin/python perf/leaderboard.py [--protocol leaderboard-dev-v1] [--scenes 24]
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path

# perf/scenegen.py is named like the package: keep this folder off the import path.
sys.path[:] = [p for p in sys.path if Path(p or ".").resolve() != Path(__file__).resolve().parent]

from benchmark.policies.process import InProcessPolicy, PolicyProcess
from benchmark.worker import run_lane
from leaderboard.protocol import get_protocol
from leaderboard.sandbox import SandboxedPolicy
from leaderboard.scoring import LANE_SLOTS, evaluate_submission
from leaderboard.storage import Store
from leaderboard.submission import pack_folder, parse_manifest

AGENT = """
from benchmark.policies import load_policy


def make_policy():
    return load_policy("apf")
"""

MANIFEST = """name = "perf-apf"
authors = ["perf"]
contact = "perf@example.org"
policy = "agent:make_policy"
observation = "scan"
"""


def timed_lane(tasks: list, policy) -> tuple[float, list[tuple[str, int, str, int]]]:
    start = time.perf_counter()
    try:
        rows = list(run_lane(tasks, LANE_SLOTS, policy=policy))
    finally:
        policy.close()
    wall = time.perf_counter() - start
    return wall, sorted((r["scene"], r["episode"], r["outcome"], r["steps"]) for r in rows)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--protocol", default="leaderboard-dev-v1")
    parser.add_argument("--scenes", type=int, default=None, help="first N scenes of the protocol (default: all)")
    args = parser.parse_args()
    protocol = get_protocol(args.protocol)
    if args.scenes is not None:
        protocol = replace(protocol, scenes=protocol.scenes[: args.scenes])
    suite = protocol.load_suite()
    with tempfile.TemporaryDirectory(prefix="perf-leaderboard-") as tmp:
        work = Path(tmp)
        work.chmod(0o711)  # the sandbox uid enters (not lists) it to reach its folder
        folder = work / "submission"
        folder.mkdir()
        (folder / "agent.py").write_text(AGENT)
        (folder / "submission.toml").write_text(MANIFEST)
        tasks = protocol.tasks(suite, None, "apf", work / "run")
        steps_rows: dict[str, list] = {}
        walls: dict[str, float] = {}
        walls["in_process"], steps_rows["in_process"] = timed_lane(tasks, InProcessPolicy("apf"))
        walls["process"], steps_rows["process"] = timed_lane(tasks, PolicyProcess("apf", step_timeout=5.0))
        sandboxed = SandboxedPolicy("agent:make_policy", folder, step_timeout=protocol.step_timeout_s)
        walls["sandbox"], steps_rows["sandbox"] = timed_lane(tasks, sandboxed)
        steps = sum(r[3] for r in steps_rows["in_process"])

        # The whole evaluation of one stored submission (its protocol may be narrowed by --scenes only above, so
        # this part always runs the registered protocol).
        store = Store(work / "leaderboard.sqlite")
        store.migrate()
        manifest = parse_manifest(MANIFEST, folder)
        submission_id = store.add_submission(manifest, pack_folder(folder), args.protocol)
        start = time.perf_counter()
        record = evaluate_submission(store, submission_id)
        evaluation_wall = time.perf_counter() - start
    if "failed" in record:
        raise SystemExit(f"evaluation failed: {record['failed']}")
    print(json.dumps({
        "protocol": args.protocol, "episodes": len(tasks), "steps": steps, "slots": LANE_SLOTS,
        "wall_s_in_process": round(walls["in_process"], 2), "wall_s_process": round(walls["process"], 2),
        "wall_s_sandbox": round(walls["sandbox"], 2),
        "process_overhead_us_per_step": round(1e6 * (walls["process"] - walls["in_process"]) / steps, 1),
        "sandbox_overhead_us_per_step": round(1e6 * (walls["sandbox"] - walls["in_process"]) / steps, 1),
        "sandbox_over_process": round(walls["sandbox"] / walls["process"], 3),
        "rows_equal": steps_rows["in_process"] == steps_rows["process"] == steps_rows["sandbox"],
        "evaluate_submission_wall_s": round(evaluation_wall, 2),
        "evaluate_submission_episodes": record["episodes"], "evaluate_submission_sr": round(record["sr"], 4),
    }))  # fmt: skip


if __name__ == "__main__":
    main()
