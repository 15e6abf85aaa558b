"""Policies by id: the baselines (``apf-v0``, ``dwa-v0``, ``straight-v0``, ``random-v0``; a bare ``apf`` means the
newest version, :data:`POLICIES`), ``prefix:ARG`` loaders registered by
other modules (the DRL agents add ``dqn:AGENT_DIR`` and ``td3:AGENT_DIR``), ``module:factory``, or a Python file
``path/to/policy.py[:factory]`` (factory default ``make_policy``).

A factory is called with the keyword arguments given to :func:`load_policy` and returns an object satisfying
:class:`benchmark.policies.base.Policy`.
"""

from __future__ import annotations

import importlib
import importlib.util
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

from benchmark.errors import BenchmarkError
from benchmark.policies.base import EpisodeInfo, ObservationSpec, Policy
from metrics.registry import Registry

__all__ = [
    "POLICIES",
    "EpisodeInfo",
    "ObservationSpec",
    "Policy",
    "PolicyLoadError",
    "load_policy",
    "policy_ids",
    "register_policy",
    "register_policy_prefix",
    "resolve_policy",
]


class PolicyLoadError(BenchmarkError, ValueError):
    """A policy id, module, file or factory that cannot be loaded, or an object that is not a policy."""


POLICIES: Registry[str | Callable[..., Any]] = Registry("policy", PolicyLoadError)
"""Policy factories by versioned id (:class:`metrics.registry.Registry`; ``apf`` means the newest ``apf-vN``): a
callable or a ``module:factory`` string, imported on use. Bump a policy's version when its actions change."""
for _id, _factory_path, _description in (
    ("apf-v0", "benchmark.policies.apf:make_apf", "artificial potential field on the scan"),
    ("dwa-v0", "benchmark.policies.dwa:make_dwa", "dynamic window approach on the scan"),
    ("straight-v0", "benchmark.policies.simple:make_straight", "turn to the goal, drive straight (no avoidance)"),
    ("random-v0", "benchmark.policies.simple:make_random", "uniformly random commands"),
):
    POLICIES.register(_id, _factory_path, tags=("baseline",), description=_description)
_PREFIXES: dict[str, str | Callable[..., Any]] = {
    # Trained DRL agents: dqn:AGENT_DIR / td3:AGENT_DIR (benchmark.agents; loads weights, no training code).
    "dqn": "benchmark.agents.policy:load_dqn_policy",
    "td3": "benchmark.agents.policy:load_td3_policy",
}


def register_policy(policy_id: str, factory: str | Callable[..., Any]) -> None:
    """Registers a policy id ``name-vN`` for a factory (a callable or a ``module:factory`` string, imported on use).

    Raises:
        ValueError: the id breaks the grammar or is taken (register a new version instead).
    """
    POLICIES.register(policy_id, factory, tags=("user",))


def register_policy_prefix(prefix: str, loader: str | Callable[..., Any]) -> None:
    """Registers ``prefix:ARG`` ids; ``loader(ARG, **kwargs)`` returns the policy."""
    _PREFIXES[prefix] = loader


def policy_ids() -> list[str]:
    """Registered ids and ``prefix:`` forms."""
    return POLICIES.ids() + sorted(f"{p}:ARG" for p in _PREFIXES)


def _resolve(target: str | Callable[..., Any], what: str) -> Callable[..., Any]:
    if callable(target):
        return target
    module_name, _, attr = target.partition(":")
    try:
        module = importlib.import_module(module_name)
    except ImportError as err:
        raise PolicyLoadError(f"cannot import module {module_name!r} for {what} ({err})") from None
    try:
        return getattr(module, attr or "make_policy")
    except AttributeError:
        raise PolicyLoadError(f"module {module_name!r} has no factory {attr or 'make_policy'!r} ({what})") from None


def _from_file(path: Path, attr: str) -> Callable[..., Any]:
    name = f"scenebench_user_policy_{abs(hash(path.resolve()))}"
    spec = importlib.util.spec_from_file_location(name, path)
    if spec is None or spec.loader is None:
        raise PolicyLoadError(f"cannot load policy file {str(path)!r}; give a .py file")
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module  # lets dataclasses and pickling inside the file resolve their module
    try:
        spec.loader.exec_module(module)
    except Exception as err:
        raise PolicyLoadError(f"policy file {str(path)!r} raised on import: {type(err).__name__}: {err}") from None
    try:
        return getattr(module, attr)
    except AttributeError:
        raise PolicyLoadError(f"policy file {str(path)!r} defines no factory {attr!r}") from None


def resolve_policy(spec: str) -> None:
    """Checks that ``spec`` names a loadable factory (a registered id or prefix, an importable ``module:factory``,
    an existing ``.py`` file defining it) without building the policy, so a run can refuse a typo before any episode.

    Raises:
        PolicyLoadError: as :func:`load_policy` would for the same spec.
    """
    _factory(spec)


def _factory(spec: str) -> tuple[Callable[..., Any], tuple[Any, ...]]:
    if not isinstance(spec, str) or not spec:
        raise PolicyLoadError(f"policy {spec!r} must be a non-empty string (an id, module:factory or file.py)")
    if spec in POLICIES:
        factory, args = _resolve(POLICIES.get(spec), f"policy {spec!r}"), ()
    elif ":" in spec and spec.split(":", 1)[0] in _PREFIXES:
        prefix, arg = spec.split(":", 1)
        factory, args = _resolve(_PREFIXES[prefix], f"policy prefix {prefix!r}"), (arg,)
    else:
        path_part, _, attr = spec.partition(".py:") if ".py:" in spec else (spec, "", "")
        path = Path(path_part + ".py" if attr else path_part)
        if path.suffix == ".py":
            if not path.is_file():
                raise PolicyLoadError(f"policy file {str(path)!r} does not exist")
            factory, args = _from_file(path, attr or "make_policy"), ()
        elif ":" in spec:
            factory, args = _resolve(spec, f"policy {spec!r}"), ()
        else:
            raise PolicyLoadError(
                f"{POLICIES.unknown_message(spec)}; prefixes {', '.join(f'{p}:ARG' for p in sorted(_PREFIXES))},"
                " or module:factory, or path/to/file.py"
            )
    return factory, args


def load_policy(spec: str, default_observation: str | None = None, **kwargs: Any) -> Policy:
    """The policy named by ``spec`` (see the module docstring), built with ``kwargs``.

    Args:
        spec: Policy id, ``module:factory``, ``file.py[:factory]`` or ``prefix:ARG``.
        default_observation: Observation id given to a policy that declares none (no ``observation`` attribute,
            or None): a leaderboard submission declares it once, in ``submission.toml``. Default: for a policy
            file, the ``observation`` of a ``submission.toml`` beside it.
        **kwargs: Arguments of the policy factory.

    Raises:
        PolicyLoadError: unknown id (the nearest is suggested), unimportable module or file, a factory that
            raises, or a result without ``observation`` and ``act``.
    """
    factory, args = _factory(spec)
    try:
        policy = factory(*args, **kwargs)
    except BenchmarkError:
        raise
    except Exception as err:
        raise PolicyLoadError(f"policy factory for {spec!r} raised {type(err).__name__}: {err}") from None
    if default_observation is None and getattr(policy, "observation", None) is None:
        default_observation = _manifest_observation(spec)
    if default_observation is not None and getattr(policy, "observation", None) is None:
        try:
            policy.observation = ObservationSpec(default_observation)
        except AttributeError:  # __slots__ or a read-only property: the policy must then declare it itself
            pass
    check_policy(policy, spec)
    return policy


def _manifest_observation(spec: str) -> str | None:
    """The ``observation`` of the ``submission.toml`` beside a policy's file (``path/agent.py[:factory]``, or the
    module of ``module:factory``), so a leaderboard submission runs locally as it is evaluated, declaring its
    observation once; None otherwise."""
    import tomllib

    path_part = spec.partition(".py:")[0] + ".py" if ".py:" in spec else spec
    if not path_part.endswith(".py") and ":" in spec and spec.split(":", 1)[0] not in _PREFIXES:
        try:  # module:factory, as a submission names its policy: the module's file, found without importing it
            found = importlib.util.find_spec(spec.split(":", 1)[0])
        except (ImportError, ValueError):
            found = None
        path_part = found.origin if found is not None and found.origin else ""
    manifest = Path(path_part).with_name("submission.toml") if path_part else Path()
    if not path_part.endswith(".py") or not manifest.is_file():
        return None
    try:
        value = tomllib.loads(manifest.read_text()).get("observation")
    except (OSError, UnicodeDecodeError, tomllib.TOMLDecodeError) as err:
        raise PolicyLoadError(f"{str(manifest)!r} beside the policy cannot be read ({err}); fix its TOML") from None
    return value if isinstance(value, str) and value else None


def check_policy(policy: Any, spec: str = "policy") -> None:
    """Raises PolicyLoadError unless ``policy`` has an ObservationSpec ``observation`` and a callable ``act``."""
    if not callable(getattr(policy, "act", None)):
        raise PolicyLoadError(f"{spec} built {type(policy).__name__}, which has no act(observation) -> (v, w) method")
    if not isinstance(getattr(policy, "observation", None), ObservationSpec):
        raise PolicyLoadError(
            f"{spec} built {type(policy).__name__}, whose .observation is not a benchmark.policies.ObservationSpec;"
            " declare e.g. observation = ObservationSpec('local_map')"
        )
