"""Bad command-line input: one line on stderr, exit code 2, the value named, and nothing written (issue: crash paths).

Each case crashed with a traceback, or (an unknown policy) exited 0 after a run of ``error`` rows, before the fix.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from scenebench_cli import main

A = "data/suites/paper12-v0/scenes/a"
RUN = ["run", "--suite", "paper12-v0", "--scenes", "a", "--episodes", "1", "--policy"]

CASES = {
    "angle-step 0": (["similarity", "global", A, A, "--angle-step", "0"], "--angle-step 0"),
    "time limit nan": ([*RUN, "apf", "--time-limit", "nan"], "--time-limit nan"),
    "step timeout nan": ([*RUN, "apf", "--step-timeout", "nan"], "--step-timeout nan"),
    "negative seed": ([*RUN, "apf", "--seed", "-5"], "--seed -5"),
    "kwargs not json": ([*RUN, "apf", "--policy-kwargs", "{bad"], "'{bad'"),
    "kwargs a list": ([*RUN, "apf", "--policy-kwargs", "[1]"], "a list"),
    "unknown policy": ([*RUN, "nope"], "'nope'"),
    "missing policy file": ([*RUN, "missing_policy.py"], "missing_policy.py"),
    "huge id": (["leaderboard", "show", "99999999999999999999"], "99999999999999999999"),
    "huge scene": (["generate", "--family", "open", "--set", "width_m=1e12", "--count", "1", "--seed", "0"],
                   "width_m"),
    "garbage journal": (["summary", "{garbage_run}"], "no readable episode"),
    "unwritable export": (["leaderboard", "export", "--out", "/proc/nope/x.csv"], "/proc/nope/x.csv"),
    "curriculum a list": (["train", "dqn", "--suite", "paper12-v0", "--scene", "a", "--steps", "10", "--curriculum",
                           "{list_curriculum}"], "curriculum"),
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_bad_input_is_one_line_exit_2_and_leaves_nothing(case: str, tmp_path: Path, capsys, monkeypatch) -> None:
    monkeypatch.chdir(Path(__file__).resolve().parents[1])
    args, named = CASES[case]
    out = tmp_path / "out"
    (tmp_path / "garbage").mkdir()
    (tmp_path / "garbage" / "episodes.jsonl").write_text("{not json\n")
    (tmp_path / "list.json").write_text("[]")
    places = {"{garbage_run}": str(tmp_path / "garbage"), "{list_curriculum}": str(tmp_path / "list.json")}
    args = [places.get(a, a) for a in args]
    if args[0] in ("run", "generate", "train"):
        args = [*args, "--out", str(out)]
    if args[0] == "leaderboard":
        args = [*args, "--db", str(tmp_path / "lb.sqlite")]
    assert main(args) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("scenebench: error:") and "\n" not in err and named in err, err
    assert not out.exists()  # no manifest, no empty run folder
