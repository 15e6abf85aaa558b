"""Observations: what a policy sees of a :class:`SensorFrame`, chosen by name.

>>> from benchmark.observations import get_observation
>>> obs = get_observation("local_map")            # the paper's 3 x 60 x 60 local map
>>> obs = get_observation("local_map", kernel=3)  # settings are the observation's dataclass fields

Registered names: ``local_map`` (M, Eqs. 9-10), the comparison inputs of Sec. VI-A ``dense``, ``sparse``,
``minpool``, ``ipaprec``, the vector parts ``goal_vector`` (V_g) and ``velocity_vector`` (V_a), and the ablation
inputs of Sec. VI-B ``local_map_va``, ``local_map_op_vg_va``, ``local_map_o_vg``, and ``scan`` (the raw scan
in metres, for classic planners). The TD3 critic's fused input
(M, M_a) is :func:`local_map_action`.
"""

from __future__ import annotations

import difflib
from typing import Any

from benchmark.errors import ObservationError
from benchmark.observations.ablation import LocalMapOpVgVa, LocalMapOVg, LocalMapVa
from benchmark.observations.base import Observation, SensorFrame, setting_names
from benchmark.observations.dense import Dense
from benchmark.observations.local_map import LocalMap, local_map_action
from benchmark.observations.minpool import IpaPRec, Minpool
from benchmark.observations.scan import Scan
from benchmark.observations.sparse import Sparse
from benchmark.observations.vectors import GoalVector, VelocityVector

__all__ = [
    "Dense",
    "GoalVector",
    "IpaPRec",
    "LocalMap",
    "LocalMapOVg",
    "LocalMapOpVgVa",
    "LocalMapVa",
    "Minpool",
    "Observation",
    "Scan",
    "SensorFrame",
    "Sparse",
    "VelocityVector",
    "get_observation",
    "local_map_action",
    "observation_names",
]

_REGISTRY: dict[str, type] = {
    cls.__dataclass_fields__["name"].default: cls
    for cls in (
        LocalMap,
        Dense,
        Sparse,
        Minpool,
        IpaPRec,
        GoalVector,
        VelocityVector,
        LocalMapVa,
        LocalMapOpVgVa,
        LocalMapOVg,
        Scan,
    )
}


def observation_names() -> tuple[str, ...]:
    """The registered observation names, sorted."""
    return tuple(sorted(_REGISTRY))


def get_observation(name: str, /, **settings: Any) -> Observation:
    """Build a registered observation.

    Args:
        name: A name from :func:`observation_names`.
        **settings: The observation's settings (its dataclass fields, e.g. ``resolution``, ``kernel``).

    Returns:
        The observation, a frozen dataclass.

    Raises:
        ObservationError: an unknown name (the nearest registered names are suggested), an unknown setting
            (the valid ones are listed) or a bad setting value.
    """
    cls = _REGISTRY.get(name)
    if cls is None:
        close = difflib.get_close_matches(str(name), _REGISTRY, n=3, cutoff=0.5)
        hint = f"did you mean {' or '.join(repr(c) for c in close)}? " if close else ""
        raise ObservationError(f"unknown observation {name!r}; {hint}registered: {', '.join(observation_names())}.")
    valid = setting_names(cls)
    unknown = sorted(set(settings) - set(valid))
    if unknown:
        raise ObservationError(
            f"observation {name!r} has no setting {', '.join(repr(k) for k in unknown)}; "
            f"its settings are: {', '.join(valid) or '(none)'}."
        )
    return cls(**settings)
