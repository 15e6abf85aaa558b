"""Bad command-line input: one line on stderr, exit code 2, the value named, and nothing written (issue: crash paths).

Each case crashed with a traceback, exited 0 after a run of ``error`` rows (an unknown policy), or printed a
multi-megabyte error line (a YAML alias bomb) before the fix.
"""

from __future__ import annotations

import json
import shutil
import struct
import subprocess
import zlib
from collections.abc import Callable
from pathlib import Path

import pytest

from benchmark.results import read_journal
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
    "success radius negative": ([*RUN, "apf", "--success-radius", "-1"], "--success-radius -1"),
    "unknown robot": ([*RUN, "apf", "--robot", "rover"], "'rover'"),
    "sdf mesh model": (["import", "sdf", "{mesh_world}"], "'statue'"),
    "sdf broken xml": (["import", "sdf", "{broken_world}"], "line 3"),
    "sdf dynamic model": (["import", "sdf", "{dynamic_world}"], "not static"),
    "sdf include": (["import", "sdf", "{include_world}"], "model://cafe"),
    "map non-square pixels": (["import", "map", "{nonsquare_yaml}"], "non-square"),
    "map huge": (["import", "map", "{huge_pgm}"], "100000 x 100000"),
    "barn missing folder": (["import", "barn", "/nonexistent/barn"], "/nonexistent/barn"),
    "barn not barn": (["import", "barn", "{mesh_world}"], "mesh.world"),
    "curriculum a list": (["train", "dqn", "--suite", "paper12-v0", "--scene", "a", "--steps", "10", "--curriculum",
                           "{list_curriculum}"], "curriculum"),
    "pgm header of 100000 x 100000": (["scene", "show", "{huge_pgm}"], "100000 x 100000"),
    "pgm map of 100000 x 100000": (["similarity", "global", "{huge_pgm}", A], "100000 x 100000"),
    "png of 20000 x 20000": (["scene", "show", "{huge_png}"], "20000 x 20000"),
    "png map of 20000 x 20000": (["similarity", "global", A, "{huge_png}"], "20000 x 20000"),
    "tiff as a scene": (["scene", "show", "{tiff}"], "map.tiff"),
    "scene nested 100000 deep": (["scene", "show", "{deep_scene}"], "deep.json"),
    "scene map nested 100000 deep": (["similarity", "global", "{deep_scene}", A], "deep.json"),
    "yaml alias bomb": (["similarity", "global", "{alias_bomb}", A], "alias"),
    "yaml with a huge value": (["similarity", "global", "{huge_value_yaml}", A], "'image'"),
}
LONGEST_MESSAGE = 500
"""Characters of the longest error line, for the cases that quote a value read from a file."""
QUOTES_A_FILE = ("yaml alias bomb", "yaml with a huge value", "tiff as a scene", "scene nested 100000 deep")


def _png_chunk(kind: bytes, data: bytes) -> bytes:
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))


def _write_huge_png(path: Path, width: int = 20000, height: int = 20000) -> None:
    """A valid 1-bit grey PNG of ``width`` x ``height`` white pixels (75 kB on disk, 400 MB once decoded)."""
    row = b"\x00" + b"\xff" * ((width + 7) // 8)  # filter byte "none", then the packed pixels
    packer = zlib.compressobj(9)
    idat = b"".join(packer.compress(row * 500) for _ in range(height // 500)) + packer.flush()
    ihdr = struct.pack(">IIBBBBB", width, height, 1, 0, 0, 0, 0)  # bit depth 1, grey, deflate, no filter/interlace
    path.write_bytes(b"\x89PNG\r\n\x1a\n" + _png_chunk(b"IHDR", ihdr) + _png_chunk(b"IDAT", idat)
                     + _png_chunk(b"IEND", b""))  # fmt: skip


def _write_alias_bomb(path: Path, levels: int = 9) -> None:
    """The "billion laughs": each level is a list of 9 aliases of the one before, 9**9 strings once expanded."""
    lines = ["a0: &a0 [" + ", ".join(["x"] * 9) + "]"]
    lines += [f"a{i}: &a{i} [" + ", ".join([f"*a{i - 1}"] * 9) + "]" for i in range(1, levels)]
    lines += [f"image: *a{levels - 1}", "resolution: 0.05", "origin: [0.0, 0.0, 0.0]", "negate: 0",
              "occupied_thresh: 0.65", "free_thresh: 0.196"]  # fmt: skip
    path.write_text("\n".join(lines) + "\n")


def _write_tiff(path: Path) -> None:
    import cv2
    import numpy as np

    image = np.full((8, 8), 254, np.uint8)
    image[2:5, 2:5] = 0
    path.write_bytes(cv2.imencode(".tiff", image)[1].tobytes())


def _world(models: str) -> str:
    return f"<sdf version='1.6'><world name='default'>{models}</world></sdf>"


# Files a case names by placeholder; each is written only for the cases that use it.
BAD_FILES: dict[str, tuple[str, Callable[[Path], object]]] = {
    "{huge_pgm}": ("huge.pgm", lambda p: p.write_bytes(b"P5\n100000 100000\n255\n")),  # the header alone
    "{huge_png}": ("huge.png", _write_huge_png),
    "{mesh_world}": ("mesh.world", lambda p: p.write_text(_world(
        "<model name='statue'><static>1</static><link name='l'><collision name='c'><geometry><mesh><uri>a.dae</uri>"
        "</mesh></geometry></collision></link></model>"))),
    "{broken_world}": ("broken.world", lambda p: p.write_text("<sdf version='1.6'>\n<world name='w'>\n<model <\n")),
    "{dynamic_world}": ("dynamic.world", lambda p: p.write_text(_world(
        "<model name='crate'><link name='l'><collision name='c'><geometry><box><size>1 1 1</size></box></geometry>"
        "</collision></link></model>"))),
    "{include_world}": ("include.world", lambda p: p.write_text(_world("<include><uri>model://cafe</uri></include>"))),
    "{nonsquare_yaml}": ("nonsquare.yaml", lambda p: p.write_text(
        "image: m.pgm\nresolution: [0.05, 0.1]\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\n"
        "free_thresh: 0.196\n")),
    "{tiff}": ("map.tiff", _write_tiff),
    "{deep_scene}": ("deep.json", lambda p: p.write_text("[" * 100_000 + "]" * 100_000)),
    "{alias_bomb}": ("bomb.yaml", _write_alias_bomb),
    "{huge_value_yaml}": ("value.yaml", lambda p: p.write_text("image: [" + ", ".join(["x" * 20] * 10_000) + "]\n"
                                                               "resolution: 0.05\norigin: [0, 0, 0]\nnegate: 0\n"
                                                               "occupied_thresh: 0.65\nfree_thresh: 0.196\n")),
}  # fmt: skip


@pytest.mark.parametrize("case", sorted(CASES))
def test_bad_input_is_one_line_exit_2_and_leaves_nothing(case: str, tmp_path: Path, capsys, monkeypatch) -> None:
    monkeypatch.chdir(Path(__file__).resolve().parents[1])
    args, named = CASES[case]
    out = tmp_path / "out"
    (tmp_path / "garbage").mkdir()
    (tmp_path / "garbage" / "episodes.jsonl").write_text("{not json\n")
    (tmp_path / "list.json").write_text("[]")
    places = {"{garbage_run}": str(tmp_path / "garbage"), "{list_curriculum}": str(tmp_path / "list.json")}
    for placeholder in set(args) & set(BAD_FILES):
        name, write = BAD_FILES[placeholder]
        write(tmp_path / name)
        places[placeholder] = str(tmp_path / name)
    args = [places.get(a, a) for a in args]
    if args[0] in ("run", "generate", "train", "import"):
        args = [*args, "--out", str(out)]
    if args[0] == "leaderboard":
        args = [*args, "--db", str(tmp_path / "lb.sqlite")]
    assert main(args) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("scenebench: error:") and "\n" not in err and named in err, err[:2000]
    if case in QUOTES_A_FILE:
        assert len(err) < LONGEST_MESSAGE, err[:2000]
    assert not out.exists()  # no manifest, no empty run folder


FREEZING_POLICY = """
import subprocess
from pathlib import Path

from benchmark.policies.base import ObservationSpec


class FreezeOnce:
    \"\"\"Drives ahead; as episode 2 starts (0 and 1 are journaled) it makes the run folder immutable, once.\"\"\"

    observation = ObservationSpec("scan")

    def __init__(self, run_dir: str, mark: str) -> None:
        self.run_dir, self.mark = run_dir, Path(mark)

    def reset(self, episode) -> None:
        if episode.episode == 2 and not self.mark.exists():
            self.mark.touch()
            subprocess.run(["chattr", "-R", "+i", self.run_dir], check=True)

    def act(self, obs):
        return (0.25, 0.0)


def make_policy(run_dir: str, mark: str) -> FreezeOnce:
    return FreezeOnce(run_dir, mark)
"""


def _chattr_works(probe: Path) -> bool:
    """Whether this process may set the immutable flag here (root with CAP_LINUX_IMMUTABLE on ext4/xfs/btrfs...)."""
    if shutil.which("chattr") is None:
        return False
    probe.touch()
    done = subprocess.run(["chattr", "+i", str(probe)], capture_output=True).returncode == 0
    subprocess.run(["chattr", "-i", str(probe)], capture_output=True)
    return done


@pytest.mark.parametrize("mcap", [True, False], ids=["mcap-log-refused", "journal-refused"])
def test_run_folder_unwritable_mid_run_is_one_line_keeps_rows_and_resumes(
    mcap: bool, tmp_path: Path, capsys, monkeypatch
) -> None:
    # Tests run as root, which ignores permission bits; the immutable flag binds root too, so the folder really
    # refuses writes (EPERM) from the moment the policy sets it. With MCAP on, the next episode's log is refused
    # first; without, the journal's next row.
    if not _chattr_works(tmp_path / "probe"):
        pytest.skip("needs chattr +i (root with CAP_LINUX_IMMUTABLE on a filesystem with the immutable flag)")
    monkeypatch.chdir(Path(__file__).resolve().parents[1])
    run_dir = tmp_path / "run"
    policy = tmp_path / "freeze_once.py"
    policy.write_text(FREEZING_POLICY)
    kwargs = json.dumps({"run_dir": str(run_dir), "mark": str(tmp_path / "frozen")})
    args = [*RUN, str(policy), "--policy-kwargs", kwargs, "--episodes", "4", "--slots", "1", "--in-process",
            "--time-limit", "1", "--out", str(run_dir), *([] if mcap else ["--no-mcap"])]  # fmt: skip
    try:
        assert main(args) == 2
        err = capsys.readouterr().err
        lines = [line for line in err.strip().splitlines() if line.strip()]  # before it, tqdm's bar (\r updates)
        assert "Traceback" not in err and lines[-1].startswith("scenebench: error:"), err[-2000:]
        assert sum(line.startswith("scenebench:") for line in lines) == 1, err[-2000:]
        assert str(run_dir) in lines[-1] and "--resume" in lines[-1] and "2 of 4 episodes" in lines[-1], lines[-1]
        kept = (run_dir / "episodes.jsonl").read_bytes()
        assert [(r["scene"], r["episode"]) for r in read_journal(run_dir)] == [("a", 0), ("a", 1)]
        assert not [p.name for p in run_dir.iterdir() if p.name.endswith(".tmp")]
    finally:
        subprocess.run(["chattr", "-R", "-i", str(run_dir)], check=True)  # "permissions restored"
    assert main([*args, "--resume"]) == 0
    journal = (run_dir / "episodes.jsonl").read_bytes()
    assert journal.startswith(kept)  # the rows of the first attempt are untouched
    assert [(r["scene"], r["episode"]) for r in read_journal(run_dir)] == [("a", e) for e in range(4)]
    assert json.loads((run_dir / "manifest.json").read_text())["status"] == "finished"
