"""The readability rule of the architecture issue: a module of ours longer than 450 lines says in its docstring why
it stays whole (a paragraph starting "Why one module"), so a long file is a decision, not an accident."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
MAX_LINES = 450
MODULES = sorted(p for pkg in ("metrics", "scenegen", "benchmark", "leaderboard") for p in (ROOT / pkg).rglob("*.py"))


def long_modules_without_a_reason(paths: list[Path]) -> list[str]:
    found = []
    for path in paths:
        text = path.read_text()
        lines = text.count("\n") + (not text.endswith("\n"))
        if lines > MAX_LINES and "Why one module" not in (ast.get_docstring(ast.parse(text)) or ""):
            found.append(f"{path.relative_to(ROOT) if path.is_relative_to(ROOT) else path}: {lines} lines")
    return found


def test_every_module_over_450_lines_says_why_it_stays_whole() -> None:
    assert long_modules_without_a_reason(MODULES) == []


@pytest.mark.parametrize(("docstring", "caught"), [("A module.", True), ("A.\n\nWhy one module: it must.", False)])
def test_the_rule_catches_a_long_module_without_a_reason(tmp_path: Path, docstring: str, caught: bool) -> None:
    path = tmp_path / "long.py"
    path.write_text(f'"""{docstring}"""\n' + "x = 1\n" * MAX_LINES)
    assert bool(long_modules_without_a_reason([path])) is caught
