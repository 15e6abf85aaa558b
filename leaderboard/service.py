"""The leaderboard's services, callable from Python as from the CLI: :func:`submit` (validate, store and
optionally evaluate a submission). The CLI (:mod:`leaderboard.cli`) and the web page are thin layers over them."""

from __future__ import annotations

import tempfile
from pathlib import Path

from leaderboard.claims import claimant
from leaderboard.errors import ProtocolError
from leaderboard.protocol import SECRET_ENV, SECRET_FILE_ENV, get_protocol, load_secret
from leaderboard.sandbox import isolation
from leaderboard.storage import Store
from leaderboard.submission import read_submission
from leaderboard.worker import evaluate_in_process

__all__ = ["submit"]


def submit(db: Path, path: Path, protocol: str | None = None, evaluate: bool = True,
           trusted_code: bool = False) -> dict:  # fmt: skip
    """Validates and stores a submission; with ``evaluate``, evaluates it now. Returns the stored submission.

    Args:
        db: The database.
        path: Submission folder or ``.tar.gz``.
        protocol: Protocol to evaluate it under; default ``leaderboard-v1`` when queued or where the operator secret
            is set, else (evaluating here without a secret) the public ``leaderboard-dev-v1``.
        evaluate: Evaluate now (else only queue it).
        trusted_code: Evaluate even where no sandbox isolates the policy (code you trust; the record says so).

    Raises:
        SubmissionError: the submission is refused (the reason is in the message).
        ProtocolError: ``evaluate`` under a protocol of hidden episodes without the operator secret.
        SandboxUnavailable: ``evaluate`` where no sandbox isolates, without ``trusted_code`` (nothing is stored).
    """
    secret = load_secret() if evaluate else None  # a queued submission is evaluated by a server, with its secret
    chosen = get_protocol(protocol or ("leaderboard-v1" if secret or not evaluate else "leaderboard-dev-v1"))
    protocol = chosen.name  # the registered id, whatever spelling was given
    if evaluate and chosen.needs_secret and not secret:  # refused before anything is stored or run
        raise ProtocolError(
            f"protocol {protocol} draws its episodes from the operator secret, which is not set here: set "
            f"{SECRET_ENV} or {SECRET_FILE_ENV}, --queue it for a server that has the secret, or evaluate it locally "
            "on the public --protocol leaderboard-dev-v1"
        )
    if evaluate:
        isolation(trusted_code)
    store = Store(db)
    with tempfile.TemporaryDirectory(prefix="scenebench-submit-") as scratch:
        data, manifest = read_submission(path, Path(scratch))
    # stored already claimed by this process when evaluating now, so a running server's worker cannot take it first
    sid = store.add_submission(manifest, data, protocol, claim=evaluate)
    if evaluate:
        try:
            evaluate_in_process(store, sid, secret, trusted_code=trusted_code)
        except BaseException as err:  # Ctrl-C or a crash: end it failed now rather than leave it running
            store.fail(sid, f"the evaluation was interrupted ({type(err).__name__})", holder=claimant())
            raise
    return store.submission(sid)
