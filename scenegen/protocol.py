"""The episode protocol of a suite, stored with it: success radius, time limit, robot, the score's reference.

DESIGN.md section 5 gives the defaults (success within 0.25 m, 200 s of simulated time, the paper's robot). Suites
of other benchmarks carry their own (``barn-v0``: BARN's 1 m goal region, 100 s, a Jackal-sized robot), and
``scenebench run`` can override each field. The robot is named by preset (``benchmark.robot.ROBOTS``); scenegen
only stores the name, the benchmark resolves it, so imports keep flowing from benchmark to scenegen.

The LiDAR is not part of the protocol: each policy declares the sensor it was built or trained for
(``ObservationSpec.lidar``), and an agent cannot be handed another one.
"""

from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import asdict, dataclass
from typing import Any

from metrics.frozen_config import bounded, check_bounds, config_from_mapping
from scenegen.errors import SuiteError

__all__ = ["DEFAULT_PROTOCOL", "Protocol"]

_ROBOT = re.compile(r"[a-z][a-z0-9_]*")


@dataclass(frozen=True)
class Protocol:
    """How every episode of a suite is run and judged.

    Attributes:
        success_radius_m: An episode succeeds when the robot's centre comes closer than this to the goal, m.
        time_limit_s: Simulated-time limit of an episode, s.
        robot: Robot preset name (``paper``, ``turtlebot4``, ``jackal``).
        reference: Where the BARN score's optimal length comes from: ``grid`` (the shortest path on the
            robot-inflated grid, DESIGN.md section 5) or ``barn`` (BARN's own path length, from the scene's
            ``barn.json``, at BARN's 2 m/s).
    """

    success_radius_m: float = bounded(0.25, 0.01, 10.0)
    time_limit_s: float = bounded(200.0, 0.1, 86_400.0)
    robot: str = "paper"
    reference: str = "grid"

    def __post_init__(self) -> None:
        check_bounds(self, SuiteError)
        if not (isinstance(self.robot, str) and _ROBOT.fullmatch(self.robot)):
            raise SuiteError(f"Protocol.robot {self.robot!r} must be a preset name such as 'paper' or 'jackal'")
        if self.reference not in ("grid", "barn"):
            raise SuiteError(f"Protocol.reference {self.reference!r} must be 'grid' or 'barn'")

    def to_dict(self) -> dict[str, Any]:
        """JSON form (``suite.json``'s ``protocol``)."""
        return asdict(self)

    @classmethod
    def from_mapping(cls, values: Mapping[str, Any] | None, what: str = "suite protocol") -> Protocol:
        """Inverse of :meth:`to_dict`; unknown keys are an error that names them."""
        return config_from_mapping(cls, values, what=what, error=SuiteError)

    def override(self, **changes: Any) -> Protocol:
        """This protocol with the non-None ``changes`` applied (``scenebench run --time-limit ...``)."""
        return Protocol.from_mapping({**self.to_dict(), **{k: v for k, v in changes.items() if v is not None}},
                                     "protocol override")  # fmt: skip


DEFAULT_PROTOCOL = Protocol()
"""DESIGN.md section 5's protocol, the one of every suite that stores none."""
