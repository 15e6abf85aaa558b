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
from metrics.frozen_config import config_from_mapping
from metrics.registry import Registry

__all__ = [
    "OBSERVATIONS",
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

OBSERVATIONS: Registry[type[Observation]] = Registry("observation", ObservationError)
"""Observation classes by versioned id (``local_map-v0``; the bare ``local_map`` that an ObservationSpec names
means its newest version). Bump an observation's version whenever its arrays change for the same frame."""
for _cls in (LocalMap, Dense, Sparse, Minpool, IpaPRec, GoalVector, VelocityVector, LocalMapVa, LocalMapOpVgVa,
             LocalMapOVg, Scan):  # fmt: skip
    OBSERVATIONS.register(f"{_cls.__dataclass_fields__['name'].default}-v0", _cls)
# Words people type for an observation whose spelling is near an unrelated one ("lidar" reads like "ipaprec").
for _word, _id in (("lidar", "scan-v0"), ("laser", "scan-v0"), ("laserscan", "scan-v0"), ("ranges", "scan-v0"),
                   ("map", "local_map-v0"), ("image", "local_map-v0"), ("costmap", "local_map-v0")):  # fmt: skip
    OBSERVATIONS.synonym(_word, _id)


def observation_names() -> tuple[str, ...]:
    """The registered observation names (without version: each means its newest), sorted."""
    return tuple(OBSERVATIONS.names())


def get_observation(name: str, /, **settings: Any) -> Observation:
    """Build a registered observation.

    Args:
        name: A name from :func:`observation_names`, or a versioned id (``local_map-v0``).
        **settings: The observation's settings (its dataclass fields, e.g. ``resolution``, ``kernel``).

    Returns:
        The observation, a frozen dataclass.

    Raises:
        ObservationError: an unknown name (the nearest registered names are suggested), an unknown setting
            (the valid ones are listed) or a bad setting value.
    """
    cls = OBSERVATIONS.get(name)
    return config_from_mapping(
        cls, settings, what=f"observation {name!r}", error=ObservationError, valid=setting_names(cls)
    )
