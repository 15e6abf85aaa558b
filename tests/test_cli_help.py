"""Every command of the ``scenebench`` parser tree prints its ``--help`` and exits 0.

argparse formats help strings with ``%``, so one unescaped ``%`` in any help text (``"95% CI"``) crashes ``--help``
of that command and of its parent; walking the whole tree finds every such string, including ones added later.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
from pathlib import Path

import pytest

from scenebench_cli import build_parser, main


def _commands(parser: argparse.ArgumentParser, prefix: tuple[str, ...] = ()) -> list[tuple[str, ...]]:
    """Every command path of the parser tree, the root first (``()``, ``("run",)``, ``("leaderboard", "submit")``)."""
    out = [prefix]
    for action in parser._actions:  # argparse keeps subcommands only on this private list
        if isinstance(action, argparse._SubParsersAction):
            for name, child in action.choices.items():
                out.extend(_commands(child, (*prefix, name)))
    return out


COMMANDS = _commands(build_parser())


def test_the_tree_holds_every_documented_command() -> None:
    # an independent list: the README's command table
    for path in [("demo",), ("run",), ("fit",), ("similarity", "run"), ("train", "select"), ("leaderboard", "serve")]:
        assert path in COMMANDS


@pytest.mark.parametrize("path", COMMANDS, ids=lambda p: " ".join(p) or "scenebench")
def test_help_exits_0_and_prints_usage(path: tuple[str, ...], capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as exit_:
        main([*path, "--help"])
    assert exit_.value.code == 0
    assert capsys.readouterr().out.startswith("usage: scenebench")


def test_installed_console_script_help_exits_0() -> None:
    script = Path(sys.executable).with_name("scenebench")
    done = subprocess.run([str(script), "--help"], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert "similarity" in done.stdout
