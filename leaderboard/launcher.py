"""The trusted launcher between the evaluator and a sandboxed policy process: bubblewrap around ``spawn``'s child.

:class:`leaderboard.sandbox.SandboxedPolicy` starts its child with :mod:`multiprocessing`'s ``spawn``, whose
executable it points, for that one start, at a two-line script ``exec PYTHON -m leaderboard.launcher CONFIG ARGS``.
This module then runs outside the sandbox, with the evaluator's privileges, and turns ``spawn``'s command line into

    bwrap --unshare-all --unshare-user --uid 65534 --gid 65534 --die-with-parent --new-session --cap-drop ALL
          --ro-bind SYSTEM... --ro-bind CODE... --tmpfs DATA --ro-bind /dev/null HIDDEN_FILE...
          --proc /proc --dev /dev --size N --tmpfs /tmp --size N --tmpfs /var/tmp --size N --tmpfs /dev/shm
          --ro-bind WORKDIR WORKDIR
          --chdir WORKDIR -- PYTHON -c "from leaderboard.launcher import child_main; child_main(FD)"

* **What the child sees**: the system folders, the Python code it needs and its own submission folder, read-only;
  empty private ``/tmp``, ``/var/tmp`` and ``/dev/shm``, each a tmpfs capped by ``SandboxLimits.disk_bytes``
  (its only writable places, so the cap is a quota on all it writes; gone when it ends); a ``/proc`` of its own pid
  namespace (no other process, so no ``/proc/PID/environ`` of the evaluator and nothing to ``ptrace``); nothing of
  the operator's home, of the suites (``data/`` is an empty tmpfs: hidden episodes stay hidden) or of the database
  and secret files (each covered by ``/dev/null``).
* **What it can do**: no network (own network namespace with a downed loopback), no signal or ptrace outside its
  pid namespace, no capability; when the evaluator ends or kills it, the kernel kills every process of its pid
  namespace (``--die-with-parent`` and the namespace's init), forks and ``setsid`` daemons included.
* **Descriptors**: only the policy's own pipe and ``spawn``'s bootstrap pipe pass; the resource tracker's
  descriptor, which ``spawn`` hands every child, is closed here (a child holding it could make the evaluator's
  tracker unlink shared-memory files).

As root, the launcher first switches to the sandbox's dedicated unprivileged uid (in a private mount namespace
that keeps an interpreter under ``/root`` reachable, :func:`leaderboard.sandbox.expose_interpreter`), so bubblewrap
runs unprivileged and the child's files belong to that uid on the host; an ordinary operator's bubblewrap maps the
child to the operator's own uid, which the read-only, minimal view of the file system confines.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import sys
from pathlib import Path
from typing import Any

__all__ = ["bwrap_command", "child_main", "main"]

ENV_KEEP = ("PATH", "LANG", "LC_ALL", "PYTHONPATH", "VIRTUAL_ENV")
"""The only variables of the evaluator's environment that reach the sandbox."""
SANDBOX_UID = 65534
"""The uid and gid the child has inside its user namespace (``nobody``)."""


def _existing(paths: list[str]) -> list[str]:
    return [p for p in dict.fromkeys(paths) if p and os.path.exists(p)]


def bwrap_command(config: dict[str, Any], python: str, child_args: list[str]) -> list[str]:
    """The bubblewrap command line of a sandboxed child (module docstring).

    Args:
        config: ``workdir`` (the submission folder), ``code`` (folders the child's Python needs: prefixes, the
            package's source root), ``hide_dirs`` (folders to cover with an empty tmpfs), ``hide`` (files to cover
            with ``/dev/null``).
        python: The interpreter to run.
        child_args: Its arguments.
    """
    bwrap = shutil.which("bwrap") or "bwrap"
    cmd = [bwrap, "--unshare-all", "--unshare-user", "--uid", str(SANDBOX_UID), "--gid", str(SANDBOX_UID),
           "--die-with-parent", "--new-session", "--cap-drop", "ALL", "--hostname", "sandbox"]  # fmt: skip
    for top in ("/usr", "/etc", "/lib", "/lib32", "/lib64", "/bin", "/sbin"):
        if os.path.islink(top):
            cmd += ["--symlink", os.readlink(top), top]
        elif os.path.isdir(top):
            cmd += ["--ro-bind", top, top]
    # Later mounts cover earlier ones: the private temporary folders first, then the code (a checkout or virtual
    # environment may live under /tmp), then what must stay hidden inside the code, then the submission's folder.
    cmd += ["--proc", "/proc", "--dev", "/dev"]
    sizes = config.get("temp_sizes") or {}
    for top in ("/tmp", "/var/tmp", "/dev/shm"):
        # size-capped: what the child writes there is its whole quota (its submission folder is read-only)
        cmd += [*(["--size", str(int(sizes[top]))] if top in sizes else []), "--perms", "1777", "--tmpfs", top]
    for path in _existing(list(config["code"])):
        cmd += ["--ro-bind", path, path]
    for path in _existing(list(config.get("hide_dirs", ()))):
        cmd += ["--tmpfs", path]
    for path in _existing(list(config.get("hide", ()))):
        if os.path.isfile(path):
            cmd += ["--ro-bind", "/dev/null", path]
    workdir = str(config["workdir"])
    cmd += ["--ro-bind", workdir, workdir, "--chdir", workdir, "--", python, *child_args]
    return cmd


def child_main(pipe_handle: int) -> None:
    """Inside the sandbox: ``spawn``'s child, minus the steps that would reach outside it (the parent's working
    directory and ``__main__`` script are not mounted; the target lives in :mod:`leaderboard.sandbox`)."""
    from multiprocessing import spawn

    prepare = spawn.prepare

    def prepare_inside(data: dict[str, Any]) -> None:
        prepare({k: v for k, v in data.items() if k not in ("dir", "init_main_from_path", "init_main_from_name")})

    spawn.prepare = prepare_inside
    spawn.spawn_main(pipe_handle=pipe_handle)


def main(argv: list[str]) -> None:
    """``python -m leaderboard.launcher CONFIG.json SPAWN_ARGS...``: exec bubblewrap (never returns)."""
    os.umask(0o022)  # the mount points bubblewrap creates must be enterable by the child's uid
    config = json.loads(Path(argv[0]).read_text())
    args = argv[1:]
    prog_at = args.index("-c") + 1
    if "spawn_main" not in args[prog_at]:  # not a policy child (e.g. a resource tracker): run it unchanged
        os.execv(sys.executable, [sys.executable, *args])
    handles = dict(re.findall(r"(\w+)=(\d+)", args[prog_at]))
    if "tracker_fd" in handles:
        os.close(int(handles["tracker_fd"]))
    pipe = int(handles["pipe_handle"])
    if config.get("uid") is not None and os.geteuid() == 0:
        from leaderboard.sandbox import expose_interpreter

        expose_interpreter()
        os.setgroups([])
        os.setgid(int(config["uid"]))
        os.setuid(int(config["uid"]))
    inner = ["-c", f"from leaderboard.launcher import child_main; child_main({pipe})", "--multiprocessing-fork"]
    cmd = bwrap_command(config, sys.executable, [*args[: prog_at - 1], *inner])
    # A clean environment for bubblewrap itself, not only for the child: its init process stays in the sandbox's
    # pid namespace, where the child can read its /proc/1/environ (the evaluator's, with the operator secret).
    os.execve(cmd[0], cmd, {k: os.environ[k] for k in ENV_KEEP if k in os.environ})


if __name__ == "__main__":
    main(sys.argv[1:])
