"""The README runs as written: every command of its ```bash blocks, in order, in a fresh folder (issue 22).

Each block runs as one ``bash -euo pipefail`` script in an empty folder that holds only ``.venv`` (this
interpreter's environment) and ``data`` (the repository's), so the commands find what a fresh clone has. Sizes are
made small by the substitutions in :data:`SMALL` (more steps, episodes and scenes than CI can afford are the only
difference), and the few lines that cannot run here are in :data:`SKIP`, each with its reason. Both lists are
checked against the README: a substitution or skip that no longer matches anything fails the test, so the README
and this file cannot drift apart silently.
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
README = ROOT / "README.md"

SKIP = {
    r"^make (demo|test)\b": "the two set-up commands: .ci/run runs `make test`, tests/test_demo.py the demo",
    r"^\.venv/bin/scenebench run \.\.\. ": "the options of the run above (`...` stands for its arguments)",
    r"leaderboard serve\b": "serves until stopped; tests/leaderboard/test_server.py runs it",
    r"study all --out runs/study .*--findings docs/findings\.md": "the committed study (most of an hour on 2 cores); "
    "tests/benchmark/test_study.py runs every experiment on a slice and checks the committed findings",
}
"""Lines that are not run, by pattern, with the reason."""

# fmt: off
SMALL: list[tuple[str, str, str]] = [
    (r"(suite build procedural-v0 --root runs/suites)", r"\1 --scenes train-000,test-000", "2 of 300 scenes"),
    (r"(run --suite runs/suites/barn-v0 .*)$", r"\1 --scenes world_000,world_001", "2 of BARN's 300 worlds"),
    (r"(run --suite paper12-v0 --episodes) 10 (--policy apf)", r"\1 1 \2", "1 of 10 episodes per scene"),
    (r"(run --suite paper12-v0 --episodes) 10 (--policy dwa .*)$", r"\1 1 \2 --scenes a,e,j",
     "DWA is slow: 3 scenes x 1 episode"),
    (r"(similarity run runs/(apf|dwa) --train-scene paper12-v0/a)", r"\1 --angle-step 10", "36 of 360 rotations"),
    (r"(--policy dqn:data/agents/dqn-local-map-a --out runs/heldout)", r"\1 --episodes 2", "2 of 20 episodes"),
    (r"(train \w+ .*?)--steps 200000", r"\1--steps 300 --checkpoint-every 150", "300 steps, not 200,000"),
    (r"(train \w+ --preset fast --out runs/fast-\w+)", r"\1 --steps 300", "300 steps, not 600,000"),
    (r"(train dqn --preset fast --observation dense .*)--steps 400000", r"\1--steps 300 --checkpoint-every 150",
     "300 steps, not 400,000"),
    (r"(train td3 --preset fast) --checkpoint-every 25000", r"\1 --steps 300 --checkpoint-every 150", "300 steps"),
    (r"(train select runs/my-dqn --workers 2)", r"\1 --episodes 2", "2 validation episodes, not 300"),
    (r"--episodes 300 --seed 2000 --from-step 200000", "--episodes 2 --seed 2000 --from-step 0", "2 episodes"),
    (r"(--policy dqn:runs/my-dqn --out runs/my-dqn-eval .*)$", r"\1 --scenes a --episodes 1 --time-limit 20",
     "one short episode of an untrained agent"),
    (r"(leaderboard submit my_submission/) --protocol leaderboard-dev-v1", r"\1 --protocol leaderboard-smoke-v0",
     "the 1-episode smoke protocol, not 120 episodes"),
    (r"--pool procedural-v0:train", "--pool runs/clutter", "the 10 scenes made above, not 200"),
    (r"--cover procedural-v0:test --budget 8", "--cover runs/suites/procedural-v0/scenes --budget 2",
     "the 2 scenes built above: 10 x 2 values, not 200 x 50"),
    (r"(--target-similarity 0\.5:0\.6) --count 5", r"\1 --count 1", "1 scene, not 5"),
    (r"study all --quick (--out runs/study-quick)", r"study sensors --quick --sensor-episodes 1 \1",
     "Table II at 1 episode per setting: tests/benchmark/test_study.py runs every experiment on a slice"),
]
# fmt: on
"""(pattern, replacement, why) applied to every command line."""


def blocks() -> list[str]:
    """The README's ```bash blocks, in order."""
    return re.findall(r"```bash\n(.*?)```", README.read_text(), re.S)


def commands(block: str) -> list[str]:
    """The command lines of a block (comments and blank lines dropped)."""
    return [line.strip() for line in block.splitlines() if line.strip() and not line.strip().startswith("#")]


def script(block: str, used: set[str]) -> str:
    """The block as a bash script at small sizes, the skipped lines left out; records the patterns it used."""
    lines = []
    for line in commands(block):
        skip = [p for p in SKIP if re.search(p, line)]
        if skip:
            used.update(skip)
            continue
        for pattern, replacement, _ in SMALL:
            line, n = re.subn(pattern, replacement, line)
            if n:
                used.add(pattern)
        lines.append(line)
    return "\n".join(lines) + "\n"


def test_every_readme_command_runs_as_written(tmp_path: Path) -> None:
    work = tmp_path / "fresh"
    work.mkdir()
    (work / ".venv").symlink_to(Path(sys.prefix))  # the virtual environment running the tests
    (work / "data").symlink_to(ROOT / "data")
    env = {k: v for k, v in os.environ.items() if not k.startswith("SCENEBENCH_LEADERBOARD_SECRET")}
    env["SCENEBENCH_HOME"] = str(tmp_path / "home")  # the leaderboard database and caches of this test only
    used: set[str] = set()
    ran = 0
    for i, block in enumerate(blocks()):
        text = script(block, used)
        if not text.strip():
            continue
        done = subprocess.run(["bash", "-euo", "pipefail", "-c", text], cwd=work, env=env, capture_output=True,
                              text=True, timeout=900)  # fmt: skip
        assert done.returncode == 0, f"README block {i} failed:\n{text}\n--- stderr ---\n{done.stderr[-3000:]}"
        ran += len(text.strip().splitlines())
    assert ran >= 40, f"only {ran} README commands ran"
    stale = [p for p in (*SKIP, *(p for p, _, _ in SMALL)) if p not in used]
    assert not stale, f"patterns that match no README command any more: {stale}"
    for made in ("runs/paper12.png", "runs/apf-e0.png", "runs/report/report.html", "runs/world_0/scene.json",
                 "runs/local_maps.npz", "curriculum.json", "cover.json"):  # fmt: skip
        assert (work / made).stat().st_size > 0, made
    assert (tmp_path / "home" / "leaderboard.sqlite").is_file()
