"""Evaluation protocols: which scenes, which episodes, which seeds and which limits a submission is scored on.

Registered protocols (by versioned id, like suites):

* ``leaderboard-v1`` (the ranked one): suite ``procedural-v0``, split ``test``, scenes ``test-000`` ..
  ``test-023`` (every family at every difficulty tier once), 5 episodes per scene, 120 s of simulated time per
  episode, 1 s of wall-clock per policy step; transferability against the reference training scene
  ``train-001`` (clutter-v0, easy).
* ``leaderboard-dev-v1``: the same on the public ``dev`` split (``dev-000`` .. ``dev-023``), episodes 0..4 of
  each scene and seeds from :func:`benchmark.runner.episode_seed` (base 0): anyone can reproduce it locally.
* ``leaderboard-test-v0``: 2 open scenes of the dev split x 2 episodes, 15 s limit and a coarse SS_global; for the
  test-suite only (an evaluation takes seconds); ``leaderboard-smoke-v0`` is its 1 scene x 1 episode x 5 s cousin.

The test split's scenes are published geometry, but *which* of each scene's 20 fixed episodes (start, goal)
are run and the sensor-noise seed of each episode are drawn from an operator secret: HMAC-SHA256(secret,
``protocol|scene``) seeds a ``numpy`` generator that picks the episodes without replacement, and
HMAC-SHA256(secret, ``protocol|scene|episode``) gives each episode's seed. The secret comes from the
environment variable ``SCENEBENCH_LEADERBOARD_SECRET`` or from the file named by
``SCENEBENCH_LEADERBOARD_SECRET_FILE`` (mode 0600 recommended); an evaluation on the test split without one is
refused. Evaluations store a fingerprint of the secret (not the secret), so scores under different secrets are
never mixed silently. The policy process never sees the secret: its environment is replaced (sandbox.py).
"""

from __future__ import annotations

import hashlib
import hmac
import os
from dataclasses import asdict, dataclass, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from leaderboard.errors import ProtocolError
from metrics.registry import Registry
from scenegen.suites import PROCEDURAL_LEVELS, Suite, load_suite

if TYPE_CHECKING:
    from benchmark.runner import EpisodeTask

__all__ = [
    "PROTOCOLS",
    "SECRET_ENV",
    "SECRET_FILE_ENV",
    "TIERS",
    "Protocol",
    "get_protocol",
    "load_secret",
    "secret_fingerprint",
]

SECRET_ENV = "SCENEBENCH_LEADERBOARD_SECRET"
SECRET_FILE_ENV = "SCENEBENCH_LEADERBOARD_SECRET_FILE"
TIERS = ("easy", "medium", "hard")


@dataclass(frozen=True)
class Protocol:
    """One evaluation protocol.

    Attributes:
        name: Versioned id (``leaderboard-v1``).
        suite: Suite name.
        split: Split of the suite the scenes come from (``dev`` public, ``test`` secret episodes).
        scenes: Scene ids, in order.
        episodes_per_scene: Episodes run per scene.
        time_limit_s: Simulated-time limit per episode, s.
        step_timeout_s: Wall-clock limit per policy step, s.
        start_timeout_s: Wall-clock limit to load the policy (and per ``reset``), s.
        max_wall_s: Wall-clock limit of the whole evaluation, s.
        reference_scene: Training scene the transferability score is measured against (SS_global).
        ss_window: SS_global window, px.
        ss_stride: SS_global stride, px.
        ss_angle_step: SS_global angle step, degrees.
    """

    name: str
    suite: str
    split: str
    scenes: tuple[str, ...]
    episodes_per_scene: int
    time_limit_s: float
    step_timeout_s: float
    start_timeout_s: float
    max_wall_s: float
    reference_scene: str
    ss_window: int = 60
    ss_stride: int = 20
    ss_angle_step: int = 10

    @property
    def needs_secret(self) -> bool:
        """Whether episodes are drawn from the operator secret (the ``test`` split)."""
        return self.split == "test"

    def describe(self) -> str:
        """One line for people: what a submission runs under this protocol."""
        hidden = ("which episodes run is drawn from the operator's secret" if self.needs_secret
                  else "public episodes, reproducible locally")  # fmt: skip
        n, k = len(self.scenes), self.episodes_per_scene
        return (f"{self.suite} {self.split} split: {n} scene{'s' * (n != 1)} x {k} episode{'s' * (k != 1)}, "
                f"{self.time_limit_s:g} s per episode, {hidden}; transferability against {self.reference_scene}")

    def spec_dict(self) -> dict[str, Any]:
        """JSON form (stored with every evaluation)."""
        out = asdict(self)
        out["scenes"] = list(self.scenes)
        return out

    def load_suite(self) -> Suite:
        """The built suite, checked to hold every protocol scene in the protocol's split."""
        suite = load_suite(self.suite)
        for sid in (*self.scenes, self.reference_scene):
            suite.scene(sid)
        wrong = [s for s in self.scenes if suite.scene(s).spec.split != self.split]
        if wrong:
            raise ProtocolError(f"protocol {self.name}: scene(s) {wrong} are not in split {self.split!r}")
        return suite

    def tier(self, suite: Suite, scene_id: str) -> str:
        """Difficulty tier of a scene: its level in ``PROCEDURAL_LEVELS`` (easy/medium/hard), else ``all``."""
        spec = suite.scene(scene_id).spec
        levels = PROCEDURAL_LEVELS.get(spec.family)
        if levels is not None:
            for name, level in zip(TIERS, levels, strict=True):
                if _jsonish(level) == _jsonish(spec.overrides):
                    return name
        return "all"

    def episodes(self, suite: Suite, secret: bytes | None) -> list[tuple[str, int, int]]:
        """(scene, episode index, seed) of every protocol episode, in scene order.

        Raises:
            ProtocolError: the test split without a secret, or a scene with too few fixed episodes.
        """
        if self.needs_secret and not secret:
            raise ProtocolError(
                f"protocol {self.name} runs the test split, whose episodes come from the operator secret; set"
                f" {SECRET_ENV} or {SECRET_FILE_ENV}"
            )
        from benchmark.runner import episode_seed  # the runner pulls in PyBullet and torch: not at CLI start-up

        out = []
        for scene in self.scenes:
            count = len(suite.scene(scene).episodes())
            if count < self.episodes_per_scene:
                raise ProtocolError(f"scene {scene} has {count} episodes; {self.name} needs {self.episodes_per_scene}")
            if self.needs_secret:
                assert secret is not None
                rng = np.random.default_rng(_hmac_int(secret, f"{self.name}|{scene}"))
                picked = sorted(int(i) for i in rng.choice(count, self.episodes_per_scene, replace=False))
                out += [(scene, e, _hmac_int(secret, f"{self.name}|{scene}|{e}") % 2**63) for e in picked]
            else:
                out += [(scene, e, episode_seed(0, scene, e)) for e in range(self.episodes_per_scene)]
        return out

    def tasks(self, suite: Suite, secret: bytes | None, policy: str, run_dir: Path) -> list[EpisodeTask]:
        """Runner tasks of the protocol for a policy id (no MCAP logs, the policy isolated)."""
        from benchmark.runner import EpisodeTask

        return [
            EpisodeTask(
                str(suite.path),
                suite.name,
                scene,
                e,
                seed,
                policy,
                {},
                str(run_dir),
                False,
                self.time_limit_s,
                self.step_timeout_s,
                True,
                0,
            )
            for scene, e, seed in self.episodes(suite, secret)
        ]


def _jsonish(value: Any) -> Any:
    if isinstance(value, dict):
        return {str(k): _jsonish(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_jsonish(v) for v in value]
    return value


def _hmac_int(secret: bytes, message: str) -> int:
    return int.from_bytes(hmac.new(secret, message.encode(), hashlib.sha256).digest()[:8], "little")


def load_secret(path: str | os.PathLike[str] | None = None) -> bytes | None:
    """The operator secret: the file ``path``, else ``$SCENEBENCH_LEADERBOARD_SECRET_FILE``, else the variable
    ``$SCENEBENCH_LEADERBOARD_SECRET``; None when none is set.

    Raises:
        ProtocolError: a secret file that cannot be read or is empty.
    """
    path = path or os.environ.get(SECRET_FILE_ENV)
    if path:
        try:
            data = Path(path).read_bytes().strip()
        except OSError as err:
            raise ProtocolError(f"cannot read the secret file {str(path)!r} ({err.strerror})") from None
        if not data:
            raise ProtocolError(f"the secret file {str(path)!r} is empty")
        return data
    value = os.environ.get(SECRET_ENV, "")
    return value.encode() if value else None


def secret_fingerprint(secret: bytes | None) -> str:
    """First 12 hex digits of HMAC(secret, ``fingerprint``); empty for no secret."""
    return hmac.new(secret, b"fingerprint", hashlib.sha256).hexdigest()[:12] if secret else ""


def _v1(split: str, name: str) -> Protocol:
    return Protocol(
        name=name,
        suite="procedural-v0",
        split=split,
        scenes=tuple(f"{split}-{i:03d}" for i in range(24)),
        episodes_per_scene=5,
        time_limit_s=120.0,
        step_timeout_s=1.0,
        start_timeout_s=60.0,
        max_wall_s=3600.0,
        reference_scene="train-001",
    )


_TEST = Protocol(
    name="leaderboard-test-v0",
    suite="procedural-v0",
    split="dev",
    scenes=("dev-000", "dev-008"),
    episodes_per_scene=2,
    time_limit_s=15.0,
    step_timeout_s=1.0,
    start_timeout_s=30.0,
    max_wall_s=120.0,
    reference_scene="train-001",
    ss_window=60,
    ss_stride=70,
    ss_angle_step=45,
)

PROTOCOLS: Registry[Protocol] = Registry("protocol", ProtocolError)
"""Registered protocols by versioned id (:class:`metrics.registry.Registry`; a bare name means the newest version).
The ids before the one id grammar stay readable as deprecated aliases."""
for _protocol, _tags in (
    (_v1("test", "leaderboard-v1"), ("public",)),
    (_v1("dev", "leaderboard-dev-v1"), ("public",)),
    (_TEST, ("test",)),
    (replace(_TEST, name="leaderboard-smoke-v0", scenes=("dev-000",), episodes_per_scene=1, time_limit_s=5.0),
     ("test",)),
):
    PROTOCOLS.register(_protocol.name, _protocol, tags=_tags)
for _old, _new in (("leaderboard-v1-dev", "leaderboard-dev-v1"), ("leaderboard-test", "leaderboard-test-v0"),
                   ("leaderboard-smoke", "leaderboard-smoke-v0")):  # fmt: skip
    PROTOCOLS.deprecate(_old, _new)


def get_protocol(name: str) -> Protocol:
    """The protocol ``name`` (an id, a bare name for its newest version, or a deprecated id, which warns); an
    unknown id suggests the nearest. Its ``.name`` is the registered id, the one to store.

    Raises:
        ProtocolError: unknown protocol.
    """
    return PROTOCOLS.get(name)
