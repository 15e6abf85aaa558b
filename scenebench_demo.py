"""``scenebench demo``: the whole pipeline on its embedded defaults, on this machine, with nothing of the user's.

1. the shipped ``paper12-v0`` suite (rebuilt from seeds if it is missing);
2. the shipped local-map agent, APF and DWA on all 12 scenes (``episodes`` fixed episodes each, 2 workers,
   every episode logged to MCAP);
3. SS_global and SS_local of every (policy, scene) against the training scene ``a`` (the agent's visit map
   weights its SS_local, Eq. 13);
4. success rate fitted against SS_global, SS_local, l1, l2 and the complexity measures, scenes ranked by
   difficulty, and the report (plots, tables, ``report.html``);
5. the agent submitted to the embedded leaderboard database and evaluated in the sandbox;
6. a short ranking table and where every output is.

``--quick`` runs the same pipeline with fewer episodes, fewer local maps per scene and the smoke protocol.
"""

from __future__ import annotations

import contextlib
import json
import shutil
import threading
import time
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import pandas as pd

from benchmark.analysis import fit_runs, similarity_for_run
from benchmark.results import format_summary, read_journal, summarize, to_frame
from benchmark.runner import RunConfig, run
from metrics.similarity import CoarseSearch
from scenegen.errors import ScenegenError
from scenegen.suites import DATA_DIR, build_suite, load_suite

__all__ = ["DemoSettings", "agent_policy", "find_agent", "run_demo"]

SUITE = "paper12-v0"
TRAIN_SCENE = "a"


@dataclass(frozen=True)
class DemoSettings:
    """What the demo does; ``quick()`` is the 3-minute variant.

    Attributes:
        episodes: Fixed episodes per scene and policy.
        workers: Parallel episodes.
        max_maps: Local maps sampled per (policy, scene) for SS_local.
        coarse: Use the approximate angle search for SS_local (documented error <= 0.001 on SS).
        protocol: Leaderboard protocol the agent is evaluated under.
    """

    episodes: int = 10
    workers: int = 2
    max_maps: int = 40
    coarse: bool = True
    protocol: str = "leaderboard-dev-v1"

    @classmethod
    def quick(cls) -> DemoSettings:
        return cls(episodes=2, workers=2, max_maps=10, coarse=True, protocol="leaderboard-smoke-v0")


def find_agent() -> Path:
    """The shipped local-map agent folder under ``data/agents`` (the first by name: ``dqn-local-map-a``); the zoo's
    agents of other observations are the study's comparisons, not the demo's agent."""
    agents = sorted(p for p in (DATA_DIR / "agents").glob("*") if (p / "config.json").exists())
    local = [p for p in agents if json.loads((p / "config.json").read_text())["config"]["observation"] == "local_map"]
    if not local:
        raise ScenegenError(f"no shipped local-map agent under {DATA_DIR / 'agents'}; train one with "
                            "`scenebench train dqn`")  # fmt: skip
    return local[0]


def agent_policy(agent: Path) -> str:
    """The policy spec (``dqn:DIR`` or ``td3:DIR``) of an agent folder, from its ``config.json``'s ``kind``."""
    kind = json.loads((agent / "config.json").read_text())["config"]["kind"]
    if kind not in ("dqn", "td3"):
        raise ScenegenError(f"{agent / 'config.json'} names kind {kind!r}; the demo runs dqn or td3 agents")
    return f"{kind}:{agent}"


def _submission(agent: Path, folder: Path) -> Path:
    """A leaderboard submission wrapping the shipped agent: its files plus a two-line factory."""
    if folder.exists():
        shutil.rmtree(folder)
    shutil.copytree(agent, folder / "agent", ignore=shutil.ignore_patterns("checkpoints", "*.csv", "runs"))
    kind = agent_policy(agent).split(":", 1)[0]
    (folder / "demo_agent.py").write_text(
        '"""The shipped scenebench agent as a leaderboard submission."""\n\n'
        "from pathlib import Path\n\n"
        f"from benchmark.agents.policy import load_{kind}_policy\n\n\n"
        "def make_policy():\n"
        f'    return load_{kind}_policy(Path(__file__).resolve().parent / "agent")\n'
    )
    (folder / "submission.toml").write_text(
        f'name = "scenebench-demo-{agent.name}"\nauthors = ["scenebench"]\ncontact = "demo@scenebench.invalid"\n'
        'policy = "demo_agent:make_policy"\nobservation = "local_map"\n'
    )
    return folder


@contextlib.contextmanager
def _ticker(what: str, every_s: float = 15.0) -> Iterator[None]:
    """Prints ``what: N s`` every ``every_s`` while the block runs (a stage without its own progress bar), so the
    demo never sits silent for minutes."""
    done = threading.Event()
    start = time.perf_counter()

    def tick() -> None:
        while not done.wait(every_s):
            print(f"{what}: {time.perf_counter() - start:.0f} s", flush=True)

    thread = threading.Thread(target=tick, daemon=True)
    thread.start()
    try:
        yield
    finally:
        done.set()
        thread.join()
        print(f"{what}: finished in {time.perf_counter() - start:.0f} s", flush=True)


def run_demo(out: Path, settings: DemoSettings | None = None, db: Path | None = None) -> dict[str, Path]:
    """Runs the whole pipeline into ``out``; returns the paths of its outputs."""
    settings = settings or DemoSettings()
    out.mkdir(parents=True, exist_ok=True)
    started = time.perf_counter()
    try:
        suite = load_suite(SUITE)
    except ScenegenError:
        suite = load_suite(build_suite(SUITE, out / "suites"))
    agent = find_agent()
    policies = {"agent": agent_policy(agent), "apf": "apf", "dwa": "dwa"}
    runs: dict[str, Path] = {}
    for label, policy in policies.items():
        print(f"[demo] running {label} ({policy}) on {suite.name}: 12 scenes x {settings.episodes} episodes")
        cfg = RunConfig(
            suite=str(suite.path),
            policy=policy,
            out=out / "runs" / label,
            episodes=settings.episodes,
            workers=settings.workers,
            resume=(out / "runs" / label / "manifest.json").exists(),
        )
        runs[label] = run(cfg)
    coarse = CoarseSearch() if settings.coarse else None
    for label, path in runs.items():
        print(f"[demo] SS_global and SS_local of {label} against {SUITE}/{TRAIN_SCENE}")
        similarity_for_run(
            path,
            f"{SUITE}/{TRAIN_SCENE}",
            agent if label == "agent" else None,
            coarse=coarse,
            max_maps=settings.max_maps,
            progress=True,
        )
    print("[demo] fitting success rate against similarity and complexity, ranking scenes, writing the report")
    with _ticker("[demo] fitting"):
        report_html = fit_runs(list(runs.values()), out=out / "report")
    from leaderboard.sandbox import isolation
    from leaderboard.service import submit

    # The shipped agent is scenebench's own code, so the demo marks it trusted: it runs in the sandbox where one
    # isolates (bubblewrap, or a root evaluator), and elsewhere unsandboxed, which the record and the page show.
    mode = isolation(trusted_code=True)
    how = "sandboxed by " + mode if mode != "trusted-code" else "as trusted code without a sandbox (none available)"
    print(f"[demo] submitting the agent to the leaderboard ({settings.protocol}); the shipped agent is trusted "
          f"code, evaluated {how}")  # fmt: skip
    db = db or out / "leaderboard.sqlite"  # the demo's own: a demo never shows up in another checkout's board
    with _ticker(f"[demo] evaluating on {settings.protocol}"):
        submitted = submit(db, _submission(agent, out / "submission"), settings.protocol, trusted_code=True)
    table = summarize(pd.concat([to_frame(read_journal(p)) for p in runs.values()], ignore_index=True))
    table["policy"] = table["policy"].map({v: k for k, v in policies.items()})
    pooled = table.groupby("policy")[["sr", "spl", "barn", "collision"]].mean().sort_values("sr", ascending=False)
    print("\nper-policy means over the 12 scenes:")
    print(pooled.round(3).to_string())
    ranking_csv = report_html.parent / "tables" / "ranking.csv"
    ranking = pd.read_csv(ranking_csv) if ranking_csv.exists() else None
    if ranking is not None:
        print("\nscenes by difficulty:")
        print(ranking[["rank", "scene", "sr", "sr_low", "sr_high", "tier"]].round(3).to_string(index=False))
    print(f"\nleaderboard: submission {submitted['id']} {submitted['status']} in {db}")
    print(f"\ndemo finished in {time.perf_counter() - started:.0f} s; outputs:")
    outputs = {
        **{f"run:{k}": v for k, v in runs.items()},
        "report": report_html,
        "tables": ranking_csv.parent,
        "leaderboard_db": db,
    }
    for name, path in outputs.items():
        print(f"  {name:16s} {path}")
    return outputs


def print_table(run_dir: Path) -> None:
    """Per-scene summary of one run (used by the CLI after each run)."""
    print(format_summary(summarize(to_frame(read_journal(run_dir)))))
