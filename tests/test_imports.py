"""The import rules of DESIGN.md section 1, read from the source with ``ast`` (imports inside functions included):
packages import only downwards (metrics <- scenegen <- benchmark <- leaderboard), so there is no cycle, and no
module imports a private name (``_x``, or a name of a ``_module``) of another package."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
LAYERS = ("metrics", "scenegen", "benchmark", "leaderboard")
"""Lowest first: a package may import the ones before it."""


def modules() -> list[tuple[str, Path]]:
    return [(pkg, path) for pkg in LAYERS for path in sorted((ROOT / pkg).rglob("*.py"))]


def imports(path: Path) -> list[tuple[int, str, str | None, ast.AST]]:
    """(line, module, imported name or None, node) of every absolute import of one of our packages."""
    found = []
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            found += [(node.lineno, node.module, a.name, node) for a in node.names]
        elif isinstance(node, ast.Import):
            found += [(node.lineno, a.name, None, node) for a in node.names]
    return [f for f in found if f[1].split(".")[0] in LAYERS]


def violations(package: str, path: Path) -> list[str]:
    """What in module ``path`` of ``package`` breaks the two rules, one line each."""
    allowed = set(LAYERS[: LAYERS.index(package) + 1])
    where = path.name if not path.is_relative_to(ROOT) else str(path.relative_to(ROOT))
    found, aliases = [], {}
    for line, module, name, _ in imports(path):
        top = module.split(".")[0]
        if top not in allowed:
            found.append(f"{where}:{line} imports {module}: {package} may import only {sorted(allowed)}")
        if top == package:
            continue
        private = [p for p in [*module.split(".")[1:], name or ""] if p.startswith("_") and not p.startswith("__")]
        if private:
            found.append(f"{where}:{line} takes the private {'.'.join(private)} of {module}; make it public there")
        aliases[name or module.split(".")[0]] = module
    for node in ast.walk(ast.parse(path.read_text(), str(path))):  # module._attribute of another package's module
        if (isinstance(node, ast.Attribute) and isinstance(node.value, ast.Name) and node.value.id in aliases
                and node.attr.startswith("_") and not node.attr.startswith("__")):  # fmt: skip
            found.append(f"{where}:{node.lineno} uses the private {node.value.id}.{node.attr}")
    return found


@pytest.mark.parametrize(("package", "path"), modules(), ids=lambda v: str(v.relative_to(ROOT)) if isinstance(v, Path)
                         else v)  # fmt: skip
def test_imports_flow_downwards_and_never_take_another_package_s_private_names(package: str, path: Path) -> None:
    assert violations(package, path) == []


def test_the_rules_catch_an_upward_import_and_each_kind_of_private_use(tmp_path: Path) -> None:
    bad = tmp_path / "bad.py"
    bad.write_text(
        "from leaderboard.storage import Store\n"  # upwards from benchmark
        "from metrics._matching import x\n"  # a private module
        "from scenegen.mapio import _positive_float\n"  # a private name
        "def f():\n    from benchmark.policies import process\n    return process._helper\n"  # own package: fine
        "from metrics import similarity\nsimilarity._windows\n"  # a private attribute of another package's module
    )
    found = violations("benchmark", bad)
    assert len(found) == 4, found
    assert "imports leaderboard.storage" in found[0] and "_matching" in found[1] and "_positive_float" in found[2]
    assert "similarity._windows" in found[3]


HEAVY = ("torch", "matplotlib", "scipy.stats", "statsmodels", "trimesh", "pandas", "uvicorn")
"""Modules of 0.3-2 s import time each that only the commands needing them may load (issue 22: start-up < 1.5 s)."""


def test_the_command_line_starts_without_heavy_modules() -> None:
    # A fresh interpreter, as the console script is: building the full parser and running a command that needs no
    # simulator (`suite list`) must leave torch, matplotlib, scipy.stats, ... unimported (PyBullet itself imports
    # in milliseconds).
    import subprocess
    import sys

    code = (
        "import sys, contextlib, io\n"
        "import scenebench_cli\n"
        "with contextlib.redirect_stdout(io.StringIO()):\n"
        "    scenebench_cli.main(['suite', 'list'])\n"
        f"print(','.join(m for m in {HEAVY!r} if m in sys.modules))\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, check=True)
    assert out.stdout.strip() == "", f"`scenebench suite list` imported {out.stdout.strip()}"
