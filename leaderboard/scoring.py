"""Evaluate one stored submission on its protocol and store the scores: the glue of the leaderboard.

Steps: unpack the archive into a fresh folder; start the policy in :class:`~leaderboard.sandbox.SandboxedPolicy`;
run the protocol's episodes with :func:`benchmark.runner.run_episode` (the simulator stays in this process, the
policy in the sandbox); score with :func:`metrics.leaderboard_scores.aggregate`; store everything.

Failure rule: an evaluation stops at the first episode that ends ``error`` (the policy raised, hung past the
step limit, died, was killed by a resource limit or returned a bad action), or when the policy cannot load,
declares an observation other than its ``submission.toml`` says, or the whole evaluation passes the protocol's
``max_wall_s``; the submission then ends ``failed`` with that reason and no scores. Collisions and timeouts are
ordinary outcomes.

The transferability reference is the submission's ``training_scene`` when it names a scene of the protocol's
suite, else the protocol's ``reference_scene``. The optional visit map is kept with the archive (for SS_local
analyses) and not used by the ranking: SS_global is unweighted (paper Eqs. 16-17).
"""

from __future__ import annotations

import os
import shutil
import tempfile
import time
from pathlib import Path
from typing import Any

from benchmark import runner
from benchmark.policies.process import PolicyFailure
from benchmark.worker import run_lane
from leaderboard.errors import EvaluationFailed
from leaderboard.protocol import SECRET_ENV, SECRET_FILE_ENV, Protocol, get_protocol, secret_fingerprint
from leaderboard.sandbox import SandboxedPolicy, SandboxLimits, probe_sandbox
from leaderboard.storage import Store
from leaderboard.submission import SubmissionManifest, extract_archive
from metrics.errors import ScenebenchError
from metrics.leaderboard_scores import aggregate, collision_rate, nanmean, success_rate
from metrics.similarity import ss_global
from scenegen.suites import Suite

LANE_SLOTS = 8
"""Episodes evaluated at once against one sandboxed policy process (:func:`benchmark.worker.run_lane`)."""

__all__ = ["REASON_CHARS", "evaluate_submission", "public_reason", "scene_similarities", "work_prefix"]

_PROBES: dict[Any, dict[str, Any]] = {}
_SECRET_FILES: set[str] = set()
"""Secret files named by ``$SCENEBENCH_LEADERBOARD_SECRET_FILE`` in this process: hidden from every later sandbox
too (the variable itself is removed before the first one starts)."""


def scene_similarities(store: Store, protocol: Protocol, suite: Suite, reference: str) -> dict[str, float]:
    """SS_global(reference, scene) for every protocol scene, cached in the database."""
    params = f"{suite.suite_hash}:{protocol.ss_window}:{protocol.ss_stride}:{protocol.ss_angle_step}"
    out = {}
    train = None
    for scene in protocol.scenes:
        value = store.cached_similarity(reference, scene, params)
        if value is None:
            if train is None:
                train = suite.scene(reference).map().grid
            value = float(ss_global(train, suite.scene(scene).map().grid, window=protocol.ss_window,
                                    stride=protocol.ss_stride, angles=range(protocol.ss_angle_step, 361,
                                    protocol.ss_angle_step), progress=False).score)  # fmt: skip
            store.cache_similarity(reference, scene, params, value)
        out[scene] = value
    return out


REASON_CHARS = 2000
"""Longest failure reason published: a submission controls much of that text (its exceptions)."""


def public_reason(text: str, secret: bytes | None) -> str:
    """A failure reason fit for the public page: the operator secret redacted wherever it appears (raw, stripped, or
    hex-encoded), control characters replaced, at most :data:`REASON_CHARS` characters. The page escapes it."""
    if secret:
        raw = secret.decode("utf-8", errors="ignore")
        for form in sorted({raw, raw.strip(), secret.hex()}, key=len, reverse=True):
            if len(form) >= 4:
                text = text.replace(form, "[redacted]")
    text = "".join(c if c.isprintable() or c in "\n\t" else "?" for c in text)
    tail = " ... (truncated)"
    return text if len(text) <= REASON_CHARS else text[: REASON_CHARS - len(tail)] + tail


def work_prefix(submission_id: int, evaluator_pid: int | None = None) -> str:
    """Name prefix of a submission's evaluation folder in the temporary folder (its unpacked code, its run), so
    whoever outlives a killed evaluator can remove what it left (:meth:`leaderboard.worker.Evaluator.evaluate`).
    It holds the evaluating process's pid (default: this one's): submission ids repeat across databases, and one
    server's cleanup must never reach the live folder of an evaluation elsewhere on the machine."""
    pid = os.getpid() if evaluator_pid is None else int(evaluator_pid)
    return f"scenebench-eval-{int(submission_id)}-{pid}-"


def _scene_rows(rows: list[dict[str, Any]], tiers: dict[str, str], ss: dict[str, float]) -> list[dict[str, Any]]:
    out = []
    for scene in dict.fromkeys(r["scene"] for r in rows):
        mine = [r for r in rows if r["scene"] == scene]
        outcomes = [r["outcome"] for r in mine]
        out.append({
            "scene": scene, "tier": tiers[scene], "ss_global": ss[scene], "episodes": len(mine),
            "sr": success_rate(outcomes), "spl": nanmean([r["spl"] for r in mine]),
            "barn": nanmean([r["barn_score"] for r in mine]), "collision_rate": collision_rate(outcomes),
        })  # fmt: skip
    return out


def _run_episodes(policy: SandboxedPolicy, tasks: list[runner.EpisodeTask], deadline: float) -> list[dict[str, Any]]:
    rows = []
    try:
        # Lock-step lanes: one sandbox round trip serves LANE_SLOTS episodes (rows as run_episode gives them).
        for row in run_lane(tasks, LANE_SLOTS, policy=policy):
            if row["outcome"] == "error":
                raise EvaluationFailed(f"episode {row['scene']}/{row['episode']}: {row['error']}")
            rows.append(row)
            if time.monotonic() > deadline:
                raise EvaluationFailed("the evaluation exceeded the protocol's wall-clock limit")
    finally:
        policy.close()  # the scenes' envs stay cached for the next submission of this evaluator
    return rows


def evaluate_submission(
    store: Store,
    submission_id: int,
    secret: bytes | None = None,
    limits: SandboxLimits | None = None,
    *,
    trusted_code: bool = False,
) -> dict[str, Any]:
    """Evaluates a stored submission and stores the result (``done``) or the reason (``failed``).

    Args:
        store: The database.
        submission_id: Submission to evaluate (normally claimed ``running`` by the worker).
        secret: Operator secret of the test split (see :mod:`leaderboard.protocol`).
        limits: Sandbox limits (default :class:`SandboxLimits`).
        trusted_code: Evaluate even where no sandbox isolates the policy (:func:`leaderboard.sandbox.isolation`;
            the record's ``sandbox.isolation`` is then ``trusted-code``); otherwise such a machine fails the
            evaluation with the reason.

    Returns:
        The evaluation record (scores, protocol, sandbox report, wall time), or ``{"failed": reason}``.
    """
    start = time.monotonic()
    if os.environ.get(SECRET_FILE_ENV):
        _SECRET_FILES.add(str(Path(os.environ[SECRET_FILE_ENV]).resolve()))
    hide = (*store.private_files, *sorted(_SECRET_FILES))
    for name in (SECRET_ENV, SECRET_FILE_ENV):
        os.environ.pop(name, None)  # the sandboxed child inherits this process's environment
    work = Path(tempfile.mkdtemp(prefix=work_prefix(submission_id)))
    work.chmod(0o711)  # the sandbox uid may enter (not list) it to reach its own folder
    try:
        archive, _, protocol_name = store.archive(submission_id)
        protocol = get_protocol(protocol_name)
        suite = protocol.load_suite()
        folder = work / "submission"
        manifest: SubmissionManifest = extract_archive(archive, folder)
        key = (limits, hide, trusted_code)
        if key not in _PROBES:  # what the sandbox achieves here does not change between submissions
            _PROBES[key] = probe_sandbox(work / "probe", limits, hide, trusted_code)
        sandbox = _PROBES[key]
        tasks = protocol.tasks(suite, secret, manifest.policy, work / "run")
        reference = protocol.reference_scene
        if manifest.training_scene and manifest.training_scene in {s.id for s in suite.scenes}:
            reference = manifest.training_scene
        # before the episodes: it does not depend on the policy, and after them it would eat into max_wall_s
        ss = scene_similarities(store, protocol, suite, reference)
        try:
            policy = SandboxedPolicy(manifest.policy, folder, limits, protocol.step_timeout_s,
                                     protocol.start_timeout_s, hide, trusted_code,
                                     hide_episodes=protocol.needs_secret,
                                     deadline=start + protocol.max_wall_s, scratch=work,
                                     observation=manifest.observation)  # fmt: skip
        except PolicyFailure as err:
            raise EvaluationFailed(str(err)) from None
        if policy.observation.name != manifest.observation:
            policy.close()
            raise EvaluationFailed(
                f"the policy declares observation {policy.observation.name!r} but submission.toml says"
                f" {manifest.observation!r}"
            )
        rows = _run_episodes(policy, tasks, start + protocol.max_wall_s)
        tiers = {s: protocol.tier(suite, s) for s in protocol.scenes}
        scores = aggregate(rows, tiers, ss)
        record = {
            **{k: scores[k] for k in ("sr", "spl", "barn", "collision_rate", "mean_time_s", "transferability")},
            "sr_per_tier": scores["sr_per_tier"], "episodes": scores["episodes"], "protocol": protocol.name,
            "protocol_spec": protocol.spec_dict(), "secret_fingerprint": secret_fingerprint(secret),
            "sandbox": sandbox, "reference_scene": reference, "wall_s": time.monotonic() - start,
        }  # fmt: skip
        store.finish(submission_id, record, _scene_rows(rows, tiers, ss), rows)
        return record
    except (EvaluationFailed, ScenebenchError) as err:
        reason = str(err) if isinstance(err, EvaluationFailed) else f"{type(err).__name__}: {err}"
        reason = public_reason(reason, secret)
        store.fail(submission_id, reason)
        return {"failed": reason}
    finally:
        shutil.rmtree(work, ignore_errors=True)
