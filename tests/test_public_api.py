"""Each package's ``__init__`` declares its public API, and ``import PACKAGE`` stays cheap: the names are imported
from their modules on first use."""

from __future__ import annotations

import importlib
import subprocess
import sys

import pytest

PACKAGES = ("metrics", "scenegen", "benchmark", "leaderboard")


@pytest.mark.parametrize("name", PACKAGES)
def test_every_public_name_is_the_object_its_module_defines(name: str) -> None:
    package = importlib.import_module(name)
    assert package.__all__ and package.__all__ == sorted(package.__all__)
    for attr in package.__all__:
        module = importlib.import_module(package._API[attr])
        assert getattr(package, attr) is getattr(module, attr), attr
        assert attr in getattr(module, "__all__", ()), f"{attr} is exported by {name} but not public in its module"
        assert attr in dir(package)
    with pytest.raises(AttributeError, match="no attribute 'not_a_name'"):
        package.not_a_name  # noqa: B018


def test_importing_a_package_imports_none_of_its_heavy_modules() -> None:
    code = (
        "import sys, metrics, scenegen, leaderboard\n"
        "heavy = [m for m in ('torch', 'pybullet', 'metrics.similarity', 'scenegen.suites', 'leaderboard.storage')"
        " if m in sys.modules]\n"
        "print(heavy)\n"
        "from scenegen import load_suite\n"
        "print('scenegen.suites' in sys.modules)\n"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout.split("\n")
    assert out[0] == "[]" and out[1] == "True"


def test_every_errors_module_re_exports_the_one_exception_root() -> None:
    from metrics.scenebench_error import ScenebenchError

    for name in PACKAGES:
        errors = importlib.import_module(f"{name}.errors")
        assert errors.ScenebenchError is ScenebenchError and "ScenebenchError" in errors.__all__
        own = [getattr(errors, n) for n in errors.__all__ if n != "ScenebenchError"]
        assert own and all(issubclass(e, ScenebenchError) for e in own), name
