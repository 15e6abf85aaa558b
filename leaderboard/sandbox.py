"""Run a stranger's policy in a sandbox: its own process, no network, resource limits, its own folder and user.

:class:`SandboxedPolicy` is a :class:`benchmark.policies.process.PolicyProcess` whose ``spawn``ed child, before it
imports the submission, enters the sandbox (:func:`enter_sandbox`):

1. **No network**: ``os.unshare(CLONE_NEWNET)``, a new network namespace holding only a downed loopback (as root);
   unprivileged, ``CLONE_NEWUSER | CLONE_NEWNET`` is tried (needs a single-threaded child, hence one BLAS thread).
   Fallback when both are refused: a :func:`sys.addaudithook` hook that raises on every ``socket.*`` event. That
   is bypassable through ``ctypes`` and is reported as ``network: "audit-hook"``, never as isolation.
2. **Own folder**: ``chdir`` into a fresh working directory holding the unpacked submission; ``HOME`` and
   ``TMPDIR`` point into it and the environment is replaced by a short whitelist (no operator secret).
3. **Own user** (when the evaluator runs as root): ``setgroups([])``, ``setgid``/``setuid`` to a dedicated
   unprivileged uid (``uid_base + pid % 100000``), so the child cannot read the database or the secret file (the
   storage creates them mode 0600), cannot signal other processes, and ``RLIMIT_NPROC`` counts only its own
   tasks. ``PR_SET_NO_NEW_PRIVS`` and ``PR_SET_DUMPABLE=0`` are set as well.
4. **Resource limits** (``resource.setrlimit``, soft = hard): address space, CPU seconds, open files, file size,
   processes (threads count), core dumps off.
5. **Per-step wall-clock limit**: the parent waits ``step_timeout`` per ``act`` and kills the child otherwise.

The child holds only its pipe (``spawn`` passes no other descriptor): no handle on the PyBullet simulator, which
runs in the evaluator, nor on the database. Messages from the child are unpickled by :class:`_SafeUnpickler`, which
admits plain data and the two dataclasses of the observation declaration only, so a hostile child cannot run code
in the evaluator through pickle. Killing the child also kills every process of its uid (forks included).
"""

from __future__ import annotations

import contextlib
import ctypes
import io
import multiprocessing
import os
import pickle
import resource
import signal
import sys
import time
from collections.abc import Mapping
from dataclasses import asdict, dataclass
from multiprocessing.connection import Connection
from pathlib import Path
from typing import Any, ClassVar

from benchmark.lidar import LidarConfig
from benchmark.policies.base import ObservationSpec
from benchmark.policies.process import PolicyFailure, PolicyProcess

__all__ = ["SandboxLimits", "SandboxedPolicy", "enter_sandbox", "probe_sandbox", "sandbox_uid"]

MAX_MESSAGE_BYTES = 1 << 20
_CLONE_NEWUSER = getattr(os, "CLONE_NEWUSER", 0x10000000)
_CLONE_NEWNET = getattr(os, "CLONE_NEWNET", 0x40000000)
_CLONE_NEWNS = getattr(os, "CLONE_NEWNS", 0x00020000)
_MS_BIND, _MS_REC, _MS_PRIVATE = 4096, 16384, 1 << 18
_PR_SET_DUMPABLE, _PR_SET_NO_NEW_PRIVS = 4, 38
_ENV_KEEP = ("PATH", "LANG", "LC_ALL", "PYTHONPATH", "VIRTUAL_ENV")


@dataclass(frozen=True)
class SandboxLimits:
    """Limits of one sandboxed policy process.

    Attributes:
        memory_bytes: Address space (``RLIMIT_AS``), bytes; the interpreter with numpy takes ~1 GiB of it.
        cpu_seconds: CPU time over the process's life (``RLIMIT_CPU``), s; exceeding it kills the child.
        open_files: Open file descriptors (``RLIMIT_NOFILE``).
        file_size_bytes: Largest file the child may write (``RLIMIT_FSIZE``), bytes.
        processes: Processes and threads of the sandbox uid (``RLIMIT_NPROC``).
        uid_base: First uid of the sandbox users (used when the evaluator is root).
    """

    memory_bytes: int = 4 * 2**30
    cpu_seconds: int = 900
    open_files: int = 64
    file_size_bytes: int = 16 * 2**20
    processes: int = 32
    uid_base: int = 200_000


def _prctl(option: int, value: int) -> bool:
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        return libc.prctl(option, value, 0, 0, 0) == 0
    except (OSError, AttributeError):
        return False


def _block_sockets(event: str, args: tuple) -> None:
    if event.startswith("socket."):
        raise PermissionError(f"network access is disabled in the leaderboard sandbox ({event})")


def _unshare(flags: int) -> None:
    """``unshare(2)`` (``os.unshare`` exists only from Python 3.12)."""
    unshare = getattr(os, "unshare", None)
    if unshare is not None:
        unshare(flags)
        return
    libc = ctypes.CDLL(None, use_errno=True)
    if libc.unshare(flags) != 0:
        err = ctypes.get_errno()
        raise OSError(err, f"unshare({flags:#x}): {os.strerror(err)}")


def _mount(libc: Any, source: str | None, target: str, fstype: str | None, flags: int, data: str | None) -> None:
    enc = lambda s: s.encode() if s is not None else None  # noqa: E731
    if libc.mount(enc(source), enc(target), enc(fstype), flags, enc(data)) != 0:
        err = ctypes.get_errno()
        raise OSError(err, f"mount {source} on {target}: {os.strerror(err)}")


def _blocked_ancestor(path: str) -> str | None:
    """The topmost ancestor of ``path`` that others cannot traverse (mode without o+x), or None."""
    parts = Path(path).resolve().parts
    for i in range(2, len(parts)):
        folder = str(Path(*parts[:i]))
        try:
            if not os.stat(folder).st_mode & 0o001:
                return folder
        except OSError:
            return None
    return None


def _private_mounts(hide: tuple[str, ...]) -> str:
    """In a new mount namespace: an empty mode-000 file over each file of ``hide``; the interpreter made reachable.

    An interpreter installed under a folder others cannot enter (``/root/.pyenv/...``) would be unreadable
    after the switch of uid; that folder is covered with an empty tmpfs into which the interpreter's prefix is
    bind-mounted again, which also hides everything else in it. Returns a short description.
    """
    libc = ctypes.CDLL(None, use_errno=True)
    _unshare(_CLONE_NEWNS)
    _mount(libc, None, "/", None, _MS_REC | _MS_PRIVATE, None)
    hidden = 0
    blank = f"/tmp/.scenebench-hidden-{os.getpid()}"
    os.close(os.open(blank, os.O_CREAT | os.O_WRONLY | os.O_TRUNC, 0o000))
    os.chmod(blank, 0o000)
    for path in hide:
        if os.path.isfile(path):
            _mount(libc, blank, path, None, _MS_BIND, None)
            hidden += 1
    os.unlink(blank)
    covered = []
    for need in dict.fromkeys([sys.base_prefix, sys.prefix]):
        blocked = _blocked_ancestor(need)
        if blocked is None or blocked in covered:
            continue
        stage = f"/tmp/.scenebench-stage-{os.getpid()}"
        os.makedirs(stage, exist_ok=True)
        _mount(libc, need, stage, None, _MS_BIND | _MS_REC, None)
        _mount(libc, "tmpfs", blocked, "tmpfs", 0, "size=1m,mode=0755")
        os.makedirs(need, mode=0o755, exist_ok=True)
        _mount(libc, stage, need, None, _MS_BIND | _MS_REC, None)
        libc.umount2(stage.encode(), 2)
        os.rmdir(stage)
        covered.append(blocked)
    return f"mountns (hid {hidden} file(s), tmpfs over {covered or 'nothing'})"


def enter_sandbox(workdir: Path, limits: SandboxLimits, uid: int | None, hide: tuple[str, ...] = ()) -> dict[str, Any]:
    """Turns the calling process into a sandbox (irreversibly); returns which mechanisms took effect.

    Args:
        workdir: The folder the process works in (owned by ``uid`` when given).
        limits: Resource limits.
        uid: Unprivileged uid to switch to (only possible as root), or None.
        hide: Files (the database and its journals, the secret file) covered with an empty mode-000 file in a private
            mount namespace, as root.

    Returns:
        ``network`` (``netns``, ``userns+netns`` or ``audit-hook``), ``mounts`` (what the private mount
        namespace did, or why there is none), ``uid`` (the uid now in effect), ``rlimits`` (the limits set),
        ``no_new_privs`` (bool).
    """
    report: dict[str, Any] = {"mounts": "none (not root)"}
    if os.geteuid() == 0:
        try:
            report["mounts"] = _private_mounts(hide)
        except OSError as err:
            report["mounts"] = f"none ({err})"
            if _blocked_ancestor(sys.base_prefix):
                uid = None  # the interpreter would become unreadable: stay root, reported as uid 0
    try:
        _unshare(_CLONE_NEWNET)
        report["network"] = "netns"
    except (OSError, AttributeError):
        try:
            _unshare(_CLONE_NEWUSER | _CLONE_NEWNET)
            report["network"] = "userns+netns"
        except (OSError, AttributeError):
            sys.addaudithook(_block_sockets)
            report["network"] = "audit-hook"
    with contextlib.suppress(OSError):
        os.setsid()  # its own process group, so a kill of the group reaches forks when no uid is available
    os.chdir(workdir)
    env = {k: os.environ[k] for k in _ENV_KEEP if k in os.environ}
    (Path(workdir) / ".tmp").mkdir(exist_ok=True)
    env.update(HOME=str(workdir), TMPDIR=str(Path(workdir) / ".tmp"), OMP_NUM_THREADS="1", MKL_NUM_THREADS="1",
               OPENBLAS_NUM_THREADS="1", PYTHONDONTWRITEBYTECODE="1")  # fmt: skip
    os.environ.clear()
    os.environ.update(env)
    sys.path.insert(0, str(workdir))
    rl = {
        "RLIMIT_AS": limits.memory_bytes,
        "RLIMIT_CPU": limits.cpu_seconds,
        "RLIMIT_NOFILE": limits.open_files,
        "RLIMIT_FSIZE": limits.file_size_bytes,
        "RLIMIT_NPROC": limits.processes,
        "RLIMIT_CORE": 0,
    }
    report["rlimits"] = {}
    for name, value in rl.items():
        try:
            resource.setrlimit(getattr(resource, name), (value, value))
            report["rlimits"][name] = value
        except (ValueError, OSError):
            report["rlimits"][name] = None
    if uid is not None and os.geteuid() == 0:
        os.setgroups([])
        os.setgid(uid)
        os.setuid(uid)
    report["uid"] = os.getuid()
    report["no_new_privs"] = _prctl(_PR_SET_NO_NEW_PRIVS, 1)
    _prctl(_PR_SET_DUMPABLE, 0)
    return report


def _sandbox_main(conn: Any, spec: str, kwargs: Mapping[str, Any], workdir: str, limits: SandboxLimits,
                  uid: int | None, hide: tuple[str, ...]) -> None:  # fmt: skip
    """Child process: enter the sandbox, then serve the policy like PolicyProcess's child does."""
    from benchmark.policies import process

    _preload_codecs()
    enter_sandbox(Path(workdir), limits, uid, hide)
    process._serve(conn, spec, kwargs)


def _preload_codecs() -> None:
    # Imports after the sandbox has switched uid and remounted the interpreter's prefix fail intermittently on a
    # clean CI clone ("unknown encoding: idna", "No module named 'glob'"; root cause not found yet). What policies
    # commonly need is therefore imported before entering: the codecs getaddrinfo uses, the stdlib modules torch
    # imports lazily, numpy, torch and our own policy code. The submission's own modules still load inside.
    import encodings.idna  # noqa: F401
    import glob  # noqa: F401
    import socket  # noqa: F401

    import numpy  # noqa: F401

    import benchmark.observations

    try:
        import torch  # noqa: F401

        import benchmark.agents.policy  # noqa: F401
    except ImportError:  # pragma: no cover - torch is a dependency
        pass


def _probe_main(conn: Any, workdir: str, limits: SandboxLimits, uid: int | None, hide: tuple[str, ...]) -> None:
    _preload_codecs()
    report = enter_sandbox(Path(workdir), limits, uid, hide)
    import socket

    try:
        socket.create_connection(("192.0.2.1", 80), timeout=1).close()
        report["connect"] = "connected"
    except OSError as err:
        report["connect"] = f"{type(err).__name__}: {err}"
    conn.send(report)


class _SafeUnpickler(pickle.Unpickler):
    _ALLOWED: ClassVar[frozenset[tuple[str, str]]] = frozenset(
        {("benchmark.policies.base", "ObservationSpec"), ("benchmark.lidar", "LidarConfig")}
    )

    def find_class(self, module: str, name: str) -> Any:
        if (module, name) in self._ALLOWED:
            return super().find_class(module, name)
        raise pickle.UnpicklingError(f"global {module}.{name} is not allowed from a sandboxed policy")


def _safe_loads(data: bytes) -> Any:
    return _SafeUnpickler(io.BytesIO(data)).load()


def _clean_spec(spec: Any) -> ObservationSpec:
    """A fresh, validated ObservationSpec built from the child's declaration."""
    if not isinstance(spec, ObservationSpec) or not isinstance(spec.lidar, LidarConfig):
        raise PolicyFailure(f"the policy declared {type(spec).__name__}, not an ObservationSpec")
    if not isinstance(spec.name, str) or not isinstance(spec.settings, Mapping):
        raise PolicyFailure("the policy's ObservationSpec has a non-string name or non-mapping settings")
    lidar = LidarConfig(**{k: v for k, v in asdict(spec.lidar).items()})
    return ObservationSpec(str(spec.name), dict(spec.settings), lidar)


def sandbox_uid(limits: SandboxLimits) -> int | None:
    """The uid the next sandbox of this process runs as (None unless running as root)."""
    return limits.uid_base + os.getpid() % 100_000 if os.geteuid() == 0 else None


def _kill_uid(uid: int) -> int:
    """SIGKILLs every process whose real uid is ``uid`` until none is left; returns how many were killed."""
    killed = 0
    for _ in range(50):
        found = False
        for entry in os.listdir("/proc"):
            if not entry.isdigit():
                continue
            try:
                with open(f"/proc/{entry}/status") as fh:
                    line = next(x for x in fh if x.startswith("Uid:"))
                if int(line.split()[1]) == uid:
                    os.kill(int(entry), signal.SIGKILL)
                    found, killed = True, killed + 1
            except (OSError, StopIteration, ValueError):
                continue
        if not found:
            return killed
        time.sleep(0.02)
    return killed


def _prepare_workdir(workdir: Path, uid: int | None) -> None:
    workdir.chmod(0o700)
    if uid is None:
        return
    for dirpath, dirnames, filenames in os.walk(workdir):
        for name in [dirpath, *(os.path.join(dirpath, n) for n in dirnames + filenames)]:
            os.lchown(name, uid, uid)


class SandboxedPolicy(PolicyProcess):
    """A PolicyProcess whose child runs in the sandbox of this module.

    Args:
        spec: Policy entry (``module:factory``), importable from ``workdir``.
        workdir: The unpacked submission; becomes the child's working directory (and is handed to its uid).
        limits: Resource limits.
        step_timeout: Wall-clock seconds per ``act``.
        start_timeout: Wall-clock seconds to load the policy and per ``reset``.
        hide: Files the child must not see (database, secret file), covered in its mount namespace.
    """

    def __init__(self, spec: str, workdir: Path, limits: SandboxLimits | None = None, step_timeout: float = 1.0,
                 start_timeout: float = 60.0, hide: tuple[str, ...] = ()) -> None:  # fmt: skip
        self.workdir = Path(workdir)
        self.hide = tuple(hide)
        self.limits = limits or SandboxLimits()
        self.uid = sandbox_uid(self.limits)
        _prepare_workdir(self.workdir, self.uid)
        super().__init__(spec, {}, step_timeout=step_timeout, start_timeout=start_timeout)

    def _child(self, conn: Connection) -> tuple[Any, tuple[Any, ...]]:
        return _sandbox_main, (conn, self.spec, {}, str(self.workdir), self.limits, self.uid, self.hide)

    def _accept(self, spec: Any) -> ObservationSpec:
        return _clean_spec(spec)  # the child is untrusted: rebuild its announced spec from plain values

    def _receive(self, timeout: float, what: str) -> tuple[str, Any]:
        self._await(timeout, what)
        assert self._conn is not None and self._proc is not None
        try:
            data = self._conn.recv_bytes(MAX_MESSAGE_BYTES)
        except (EOFError, OSError):
            time.sleep(0.05)
            code = self._proc.exitcode
            self._kill()
            why = f"killed by signal {-code}" if code is not None and code < 0 else f"exit code {code}"
            raise PolicyFailure(f"policy {self.spec!r} process died during {what} ({why})") from None
        try:
            message = _safe_loads(data)
        except Exception as err:
            self._kill()
            raise PolicyFailure(f"policy {self.spec!r} sent a message that is not allowed ({err})") from None
        if not (isinstance(message, tuple) and len(message) == 2 and message[0] in ("ready", "ok", "error")):
            self._kill()
            raise PolicyFailure(f"policy {self.spec!r} sent a malformed message")
        status, payload = message
        if status == "error":
            payload = str(payload)[:2000]
        return status, payload

    def _kill(self) -> None:
        proc = self._proc
        super()._kill()
        if proc is not None and proc.pid is not None:
            try:
                os.killpg(proc.pid, signal.SIGKILL)
            except (ProcessLookupError, PermissionError):
                pass
        if self.uid is not None:
            with contextlib.suppress(Exception):  # at interpreter exit (__del__) builtins may be gone
                _kill_uid(self.uid)


def probe_sandbox(workdir: Path, limits: SandboxLimits | None = None, hide: tuple[str, ...] = ()) -> dict[str, Any]:
    """Starts a sandboxed child that only reports what took effect and tries a TCP connection.

    Returns:
        :func:`enter_sandbox`'s report plus ``connect`` (the outcome of connecting to 192.0.2.1:80).
    """
    limits = limits or SandboxLimits()
    uid = sandbox_uid(limits)
    workdir.mkdir(parents=True, exist_ok=True)
    _prepare_workdir(workdir, uid)
    ctx = multiprocessing.get_context("spawn")
    parent, child = ctx.Pipe()
    proc = ctx.Process(target=_probe_main, args=(child, str(workdir), limits, uid, tuple(hide)), daemon=True)
    proc.start()
    child.close()
    try:
        if not parent.poll(60):
            raise PolicyFailure("the sandbox probe did not answer within 60 s")
        return _safe_loads(parent.recv_bytes(MAX_MESSAGE_BYTES))
    finally:
        proc.join(5)
        if proc.is_alive():
            proc.kill()
        if uid is not None:
            _kill_uid(uid)
