"""``scenebench leaderboard ...``: init, submit, list, show, export, token add, serve (thin layers over the package;
``submit`` is :func:`leaderboard.service.submit`).

Every subcommand takes ``--db PATH`` (default :func:`leaderboard.storage.default_db_path`). A refused
submission raises :class:`~leaderboard.errors.SubmissionError`, which the entry point prints as one line on
stderr with exit code 2.
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

from leaderboard.errors import EvaluationFailed, LeaderboardError
from leaderboard.protocol import PROTOCOLS, SECRET_FILE_ENV, load_secret
from leaderboard.storage import Store, default_db_path, to_json

__all__ = ["register"]

TRUSTED_HELP = ("evaluate even where no sandbox isolates the policy (bubblewrap missing and not root): only for code "
                "you trust; the record and the page say so")  # fmt: skip


def _store(args: argparse.Namespace) -> Store:
    return Store(args.db)


def _cmd_submit(args: argparse.Namespace) -> int:
    from leaderboard.service import submit  # the evaluator pulls in the runner (torch, PyBullet): not at start-up

    s = submit(Path(args.db), Path(args.path), args.protocol, evaluate=not args.queue, trusted_code=args.trusted_code)
    if s["status"] == "failed":  # one line on stderr, exit code 2, like every refusal
        reason = " ".join(str(s["reason"]).split())
        raise EvaluationFailed(f"submission {s['id']} {s['name']} ({s['protocol']}) failed: {reason}")
    ev = s["evaluation"]
    line = f"submission {s['id']} {s['name']} ({s['protocol']}): {s['status']}"
    if ev:
        line += f" (SR {ev['sr']:.3f}, SPL {ev['spl']:.3f}, transferability {ev['transferability']:.3f})"
    print(line)
    return 0


def _cmd_init(args: argparse.Namespace) -> int:
    from leaderboard.template import init_submission

    files = init_submission(args.folder, args.name)
    print(f"wrote {', '.join(str(f) for f in files)}")
    print(f"next: edit agent.py, then `scenebench leaderboard submit {args.folder} --protocol leaderboard-dev-v1`")
    return 0


def _cmd_list(args: argparse.Namespace) -> int:
    store = _store(args)
    rows = store.leaderboard(args.protocol)
    print(f"{'rank':>4}  {'id':>4}  {'protocol':<20} {'SR':>6} {'95% CI':>12} {'SPL':>6} {'BARN':>6} {'transf':>6}"
          "  name")  # fmt: skip
    for r in rows:
        ci = f"[{r['sr_low']:.2f}, {r['sr_high']:.2f}]"
        print(f"{r['rank']:>4}  {r['id']:>4}  {r['protocol']:<20} {r['sr']:6.3f} {ci:>12} {r['spl']:6.3f}"
              f" {r['barn']:6.3f} {r['transferability']:6.3f}  {r['name']}")  # fmt: skip
    pending = [s for s in store.submissions() if s["status"] != "done"]
    for s in pending:
        print(f"   -  {s['id']:>4}  {s['protocol']:<20} {s['status']:>6}  {s['name']}  {s['reason'][:80]}")
    return 0


def _cmd_show(args: argparse.Namespace) -> int:
    print(to_json(_store(args).submission(args.id)))
    return 0


def _cmd_export(args: argparse.Namespace) -> int:
    store = _store(args)
    text = store.export_json() if args.format == "json" else store.export_csv(args.table)
    if args.out:
        try:
            Path(args.out).write_text(text)
        except OSError as err:
            raise LeaderboardError(f"cannot write --out {args.out!r} ({err.strerror}); give a writable path") from None
    else:
        sys.stdout.write(text)
    return 0


def _cmd_token_add(args: argparse.Namespace) -> int:
    token = _store(args).add_token(args.name)
    print(token)
    print(f"token for {args.name!r} created; it is shown only once (the database keeps its SHA-256)", file=sys.stderr)
    return 0


def _cmd_serve(args: argparse.Namespace) -> int:
    import uvicorn

    from leaderboard.web import create_app

    if args.secret_file:
        # the evaluator hides the file named by this variable from every sandbox (and reads the secret from it)
        os.environ[SECRET_FILE_ENV] = str(Path(args.secret_file).resolve())
    secret = load_secret(args.secret_file)
    if args.protocol is None and secret is None:
        print("no operator secret: serving the public protocols (default leaderboard-dev-v1); give --secret-file to "
              "evaluate leaderboard-v1's hidden episodes", file=sys.stderr)  # fmt: skip
    app = create_app(args.db, secret, default_protocol=args.protocol,
                     trusted_code=args.trusted_code, evaluators=args.evaluators)  # fmt: skip
    uvicorn.run(app, host=args.host, port=args.port, log_level="info")
    return 0


def register(sub: argparse._SubParsersAction) -> None:
    """Adds ``leaderboard`` and its subcommands to the ``scenebench`` parser."""
    lb = sub.add_parser("leaderboard", help="submit policies, evaluate them in a sandbox, serve the leaderboard")
    cmds = lb.add_subparsers(dest="leaderboard_cmd", required=True)

    def add(name: str, help_: str) -> argparse.ArgumentParser:
        p = cmds.add_parser(name, help=help_)
        p.add_argument("--db", default=str(default_db_path()), help=f"SQLite file (default: {default_db_path()})")
        return p

    p = add("submit", "validate, store and evaluate a submission folder or .tar.gz")
    p.add_argument("path")
    p.add_argument("--protocol", default=None,
                   help=f"protocol id ({', '.join(PROTOCOLS.ids())}); default leaderboard-v1 where the operator secret "
                        "is set, else the public leaderboard-dev-v1")  # fmt: skip
    p.add_argument("--queue", action="store_true", help="only queue it (a running server evaluates it)")
    p.add_argument("--trusted-code", action="store_true", help=TRUSTED_HELP)
    p.set_defaults(func=_cmd_submit)
    p = cmds.add_parser("init", help="write a working submission template (submission.toml, agent.py) into FOLDER")
    p.add_argument("folder")
    p.add_argument("--name", default=None, help="submission name (default: the folder's name)")
    p.set_defaults(func=_cmd_init)
    p = add("list", "the ranked leaderboard and pending submissions")
    p.add_argument("--protocol", default=None)
    p.set_defaults(func=_cmd_list)
    p = add("show", "one submission with its results, as JSON")
    p.add_argument("id", type=int)
    p.set_defaults(func=_cmd_show)
    p = add("export", "export the leaderboard (CSV) or everything (JSON)")
    p.add_argument("--format", choices=("csv", "json"), default="csv")
    p.add_argument("--table", choices=("leaderboard", "episodes"), default="leaderboard", help="CSV table")
    p.add_argument("--out", default=None, help="file (default: stdout)")
    p.set_defaults(func=_cmd_export)
    token = cmds.add_parser("token", help="submitter tokens").add_subparsers(dest="token_cmd", required=True)
    p = token.add_parser("add", help="create a submitter token (printed once)")
    p.add_argument("name")
    p.add_argument("--db", default=str(default_db_path()), help=f"SQLite file (default: {default_db_path()})")
    p.set_defaults(func=_cmd_token_add)
    p = add("serve", "run the web leaderboard and its evaluation worker")
    p.add_argument("--host", default="127.0.0.1")
    p.add_argument("--port", type=int, default=8000)
    p.add_argument("--protocol", default=None,
                   help=f"default upload protocol ({', '.join(PROTOCOLS.ids())}); default leaderboard-v1 with a "
                        "secret, else leaderboard-dev-v1; a hidden protocol without a secret is refused")  # fmt: skip
    p.add_argument("--secret-file", default=None, help="operator secret of the test split (else the env vars)")
    p.add_argument("--trusted-code", action="store_true", help=TRUSTED_HELP)
    p.add_argument("--evaluators", type=int, default=1,
                   help="submissions evaluated side by side, each in its own evaluator process (default 1)")
    p.set_defaults(func=_cmd_serve)
