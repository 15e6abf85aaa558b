"""Run a stranger's policy in a sandbox: its own process, no network, resource limits, its own folder and user.

:class:`SandboxedPolicy` is a :class:`benchmark.policies.process.PolicyProcess` whose ``spawn``ed child, before it
imports the submission, enters the sandbox (:func:`enter_sandbox`):

1. **No network**: ``os.unshare(CLONE_NEWNET)``, a new network namespace holding only a downed loopback (as root);
   unprivileged, ``CLONE_NEWUSER | CLONE_NEWNET`` is tried (needs a single-threaded child, hence one BLAS thread).
   Fallback when both are refused: a :func:`sys.addaudithook` hook that raises on every ``socket.*`` event. That
   is bypassable through ``ctypes`` and is reported as ``network: "audit-hook"``, never as isolation.
2. **Own folder, private temporary folders**: ``chdir`` into the unpacked submission, mounted read-only; the
   only writable places are a private ``/tmp``, ``/var/tmp`` and ``/dev/shm``, each a tmpfs capped by
   ``SandboxLimits.disk_bytes`` (the quota on everything it writes), empty at the start and gone at the end (as
   root: covered in a private mount namespace, with the code that lay inside them mounted back). ``HOME`` and
   ``TMPDIR`` point to ``/tmp``; the environment is replaced by a short whitelist (no operator secret).
3. **Own user** (when the evaluator runs as root): ``setgroups([])``, ``setgid``/``setuid`` to a fresh unprivileged
   uid per sandbox (:func:`sandbox_uid`: one no process runs as), so the child cannot read the database or the
   secret file (the storage creates them mode 0600), another submission's files or processes, and
   ``RLIMIT_NPROC`` counts only its own tasks. ``PR_SET_NO_NEW_PRIVS`` and ``PR_SET_DUMPABLE=0`` are set as well.
4. **Resource limits** (``resource.setrlimit``, soft = hard): address space, CPU seconds, open files, file size,
   processes (threads count), core dumps off.
5. **Per-step wall-clock limit**: the parent waits ``step_timeout`` per ``act`` and kills the child otherwise.

The child holds only its pipe (``spawn`` passes no other descriptor): no handle on the PyBullet simulator, which
runs in the evaluator, nor on the database. Messages from the child are unpickled by :class:`_SafeUnpickler`, which
admits plain data and the two dataclasses of the observation declaration only, so a hostile child cannot run code
in the evaluator through pickle. Killing the child also kills every process of its uid (forks included).

Why one module of ~850 lines: the isolation layers only hold in the order :func:`enter_sandbox` applies them, and a
reviewer of the security argument should find every layer, its fallback and its report in one file.
"""

from __future__ import annotations

import contextlib
import ctypes
import dataclasses
import io
import json
import math
import multiprocessing
import multiprocessing.context
import os
import pickle
import reprlib
import resource
import secrets
import shlex
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
from collections.abc import Mapping
from dataclasses import asdict, dataclass
from multiprocessing import popen_spawn_posix
from multiprocessing import spawn as mp_spawn
from multiprocessing.connection import Connection
from pathlib import Path
from typing import Any, ClassVar

from benchmark.lidar import LidarConfig
from benchmark.policies.base import EpisodeInfo, ObservationSpec
from benchmark.policies.process import PolicyFailure, PolicyProcess
from leaderboard.launcher import ENV_KEEP as _ENV_KEEP

__all__ = [
    "ISOLATIONS", "TEMP_DIRS", "SandboxLimits", "SandboxUnavailable", "SandboxedPolicy", "bwrap_works", "code_paths",
    "enter_sandbox", "expose_interpreter", "isolation", "probe_sandbox", "sandbox_uid",
]  # fmt: skip

MAX_MESSAGE_BYTES = 1 << 20
_CLONE_NEWUSER = getattr(os, "CLONE_NEWUSER", 0x10000000)
_CLONE_NEWNET = getattr(os, "CLONE_NEWNET", 0x40000000)
_CLONE_NEWNS = getattr(os, "CLONE_NEWNS", 0x00020000)
_MS_RDONLY, _MS_REMOUNT, _MS_BIND, _MS_REC, _MS_PRIVATE = 1, 32, 4096, 16384, 1 << 18
TEMP_DIRS = ("/tmp", "/var/tmp", "/dev/shm")
"""The host's shared temporary folders; each sandbox gets private, size-capped ones instead."""
_PR_SET_DUMPABLE, _PR_SET_NO_NEW_PRIVS = 4, 38


@dataclass(frozen=True)
class SandboxLimits:
    """Limits of one sandboxed policy process.

    Attributes:
        memory_bytes: Address space (``RLIMIT_AS``), bytes; the interpreter with numpy takes ~1 GiB of it.
        cpu_seconds: CPU time over the process's life (``RLIMIT_CPU``), s; exceeding it kills the child.
        open_files: Open file descriptors (``RLIMIT_NOFILE``).
        file_size_bytes: Largest file the child may write (``RLIMIT_FSIZE``), bytes.
        processes: Processes and threads of the sandbox uid (``RLIMIT_NPROC``).
        uid_base: First uid of the sandbox users (used when the evaluator is root): each sandbox gets a fresh one
            of ``uid_base .. uid_base + 99_999`` that no process uses (:func:`sandbox_uid`).
        disk_bytes: Everything the child may write, bytes: its submission folder is read-only and its only
            writable places are private, size-capped tmpfs (``/tmp`` half of it, ``/var/tmp`` and ``/dev/shm`` a
            quarter each), gone when the sandbox ends. Not enforced for ``trusted-code``.
        evaluator_memory_bytes: Address space of the evaluator process (``RLIMIT_AS``), bytes: the simulator and
            the parent side of the sandbox, so that no message a child sends can make it take the machine down.
    """

    memory_bytes: int = 4 * 2**30
    cpu_seconds: int = 900
    open_files: int = 64
    file_size_bytes: int = 16 * 2**20
    processes: int = 32
    uid_base: int = 200_000
    disk_bytes: int = 128 * 2**20
    evaluator_memory_bytes: int = 8 * 2**30

    def temp_sizes(self) -> dict[str, int]:
        """Bytes of each private temporary folder of the sandbox (their sum is ``disk_bytes``)."""
        quarter = max(self.disk_bytes // 4, 1 << 16)
        return {"/tmp": 2 * quarter, "/var/tmp": quarter, "/dev/shm": quarter}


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


def _new_mount_namespace(libc: Any) -> None:
    _unshare(_CLONE_NEWNS)
    _mount(libc, None, "/", None, _MS_REC | _MS_PRIVATE, None)


def _expose(libc: Any) -> list[str]:
    """Covers each folder others cannot enter on the way to the interpreter's prefixes (``/root`` of a pyenv) with an
    empty tmpfs into which the prefix is bind-mounted again; returns the covered folders."""
    covered: list[str] = []
    for need in dict.fromkeys([sys.base_prefix, sys.prefix]):
        blocked = _blocked_ancestor(need)
        if blocked is None or blocked in covered:
            continue
        stage = f"/tmp/.scenebench-stage-{os.getpid()}"
        os.makedirs(stage, exist_ok=True)
        _mount(libc, need, stage, None, _MS_BIND | _MS_REC, None)
        _mount(libc, "tmpfs", blocked, "tmpfs", 0, "size=1m,mode=0755")
        previous = os.umask(0o022)  # the folders made on the tmpfs must be enterable whatever the caller's umask
        try:
            os.makedirs(need, mode=0o755, exist_ok=True)
        finally:
            os.umask(previous)
        _mount(libc, stage, need, None, _MS_BIND | _MS_REC, None)
        libc.umount2(stage.encode(), 2)
        os.rmdir(stage)
        covered.append(blocked)
    return covered


def expose_interpreter() -> list[str]:
    """As root, in a new private mount namespace: make the interpreter reachable for an unprivileged uid
    (:func:`_expose`), which also hides everything else under the covered folders; returns them."""
    libc = ctypes.CDLL(None, use_errno=True)
    _new_mount_namespace(libc)
    return _expose(libc)


def _outermost(paths: list[str]) -> list[str]:
    """The resolved ``paths`` without those that lie inside another one of them."""
    resolved = sorted({str(Path(p).resolve()) for p in paths if p and os.path.exists(p)})
    return [p for p in resolved if not any(p != q and Path(p).is_relative_to(q) for q in resolved)]


def _private_temp(libc: Any, keep: list[str], read_only: str, sizes: Mapping[str, int]) -> list[str]:
    """Covers each of :data:`TEMP_DIRS` with an empty tmpfs of ``sizes[dir]`` bytes (mode 1777), then mounts the
    folders of ``keep`` that lay inside it (the code of a checkout or virtual environment under ``/tmp``, the
    submission) back at their places, ``read_only`` (the submission folder) read-only. Returns the kept folders.

    The folders are reached after the cover through descriptors opened before it (``/proc/self/fd/N``), so no
    staging place outside the covered folders is needed.
    """
    remounted: list[str] = []
    for top in TEMP_DIRS:
        if not os.path.isdir(top):
            continue
        inside = [p for p in _outermost(keep) if p != top and Path(p).is_relative_to(Path(top).resolve())]
        fds = {p: os.open(p, os.O_PATH | os.O_DIRECTORY) for p in inside}
        try:
            _mount(libc, "tmpfs", top, "tmpfs", 0, f"size={int(sizes[top])},mode=1777")
            previous = os.umask(0o022)  # the mount points must be enterable by the sandbox uid
            try:
                for path, fd in fds.items():
                    os.makedirs(path, mode=0o755, exist_ok=True)
                    _mount(libc, f"/proc/self/fd/{fd}", path, None, _MS_BIND | _MS_REC, None)
                    if path == str(Path(read_only).resolve()):
                        _mount(libc, None, path, None, _MS_REMOUNT | _MS_BIND | _MS_RDONLY, None)
                    remounted.append(path)
            finally:
                os.umask(previous)
        finally:
            for fd in fds.values():
                os.close(fd)
    return remounted


def _private_mounts(hide: tuple[str, ...], workdir: Path | None = None,
                    sizes: Mapping[str, int] | None = None) -> str:  # fmt: skip
    """In a new mount namespace: an empty mode-000 file over each file of ``hide``; the interpreter made
    reachable; private size-capped temporary folders and a read-only ``workdir`` (when given).

    An interpreter installed under a folder others cannot enter (``/root/.pyenv/...``) would be unreadable
    after the switch of uid; that folder is covered with an empty tmpfs into which the interpreter's prefix is
    bind-mounted again, which also hides everything else in it. Returns a short description.
    """
    libc = ctypes.CDLL(None, use_errno=True)
    _new_mount_namespace(libc)
    hidden = 0
    blank = f"/tmp/.scenebench-hidden-{os.getpid()}"
    os.close(os.open(blank, os.O_CREAT | os.O_WRONLY | os.O_TRUNC, 0o000))
    os.chmod(blank, 0o000)
    for path in hide:
        if os.path.isfile(path):
            _mount(libc, blank, path, None, _MS_BIND, None)
            hidden += 1
    os.unlink(blank)
    covered = _expose(libc)
    text = f"mountns (hid {hidden} file(s), tmpfs over {covered or 'nothing'}"
    if workdir is not None:
        real = str(Path(workdir).resolve())
        if not any(real == p or Path(real).is_relative_to(p) for p in (str(Path(t).resolve()) for t in TEMP_DIRS)):
            # a submission folder outside the temporary folders: made read-only in place
            _mount(libc, real, real, None, _MS_BIND | _MS_REC, None)
            _mount(libc, None, real, None, _MS_REMOUNT | _MS_BIND | _MS_RDONLY, None)
        kept = _private_temp(libc, [*code_paths(Path(workdir)), real], real, sizes or SandboxLimits().temp_sizes())
        text += f"; private {', '.join(TEMP_DIRS)}; kept {kept or 'nothing'}; submission folder read-only"
    return text + ")"


def enter_sandbox(workdir: Path, limits: SandboxLimits, uid: int | None, hide: tuple[str, ...] = (),
                  isolation: str = "root") -> dict[str, Any]:  # fmt: skip
    """Turns the calling process into a sandbox (irreversibly); returns which mechanisms took effect.

    Args:
        workdir: The folder the process works in (owned by ``uid`` when given).
        limits: Resource limits.
        uid: Unprivileged uid to switch to (only possible as root), or None.
        hide: Files (the database and its journals, the secret file) covered with an empty mode-000 file in a private
            mount namespace, as root.
        isolation: ``bwrap`` when the process already runs inside bubblewrap (:mod:`leaderboard.launcher`: its
            namespaces, mounts and uid are in place, only the limits and the environment are left to set), ``root``
            (namespaces and uid from here, as root) or ``trusted-code`` (no isolation: what an unprivileged process
            can do by itself, for code the operator trusts).

    Returns:
        ``isolation``, ``network`` (``bwrap``, ``netns``, ``userns+netns`` or ``audit-hook``), ``mounts`` (what
        the private mount namespace did, or why there is none), ``uid`` (the uid now in effect), ``rlimits`` (the
        limits set), ``no_new_privs`` (bool).
    """
    if isolation == "bwrap":
        report: dict[str, Any] = {
            "isolation": "bwrap", "network": "bwrap (own network namespace, loopback down)",
            "mounts": "bwrap (system, code and submission folder read-only, data/ and secrets hidden, private "
                      "size-capped /tmp /var/tmp /dev/shm, own /proc of its pid namespace)",
        }  # fmt: skip
        return _limit(workdir, limits, report)
    report = {"isolation": isolation, "mounts": "none (not root)"}
    if os.geteuid() == 0:
        try:
            report["mounts"] = _private_mounts(hide, workdir, limits.temp_sizes())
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
    return _limit(workdir, limits, report, uid)


def _limit(workdir: Path, limits: SandboxLimits, report: dict[str, Any], uid: int | None = None) -> dict[str, Any]:
    """The steps every sandbox takes last: working folder, environment, resource limits, uid, no new privileges."""
    os.chdir(workdir)
    env = {k: os.environ[k] for k in _ENV_KEEP if k in os.environ}
    if not os.access(workdir, os.W_OK) or report["isolation"] == "bwrap" or "read-only" in str(report["mounts"]):
        home = tmp = "/tmp"  # the submission folder is read-only: the private, size-capped /tmp is the place to write
    else:
        (Path(workdir) / ".tmp").mkdir(exist_ok=True)
        home, tmp = str(workdir), str(Path(workdir) / ".tmp")
    env.update(HOME=home, TMPDIR=tmp, OMP_NUM_THREADS="1", MKL_NUM_THREADS="1", OPENBLAS_NUM_THREADS="1",
               PYTHONDONTWRITEBYTECODE="1")  # fmt: skip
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
                  uid: int | None, hide: tuple[str, ...], isolation: str,
                  default_observation: str | None = None) -> None:  # fmt: skip
    """Child process: enter the sandbox, then serve the policy like PolicyProcess's child does."""
    from benchmark.policies import process

    _drop_tracker()
    _preload_codecs()
    enter_sandbox(Path(workdir), limits, uid, hide, isolation)
    process.serve_policy(conn, spec, kwargs, default_observation)


def _drop_tracker() -> None:
    """Closes the resource tracker's pipe that ``spawn`` hands every child (the launcher already did under
    bubblewrap): through it, the child could make the evaluator's tracker unlink shared-memory files."""
    from multiprocessing import resource_tracker

    fd = resource_tracker._resource_tracker._fd
    if fd is not None:
        with contextlib.suppress(OSError):
            os.close(fd)
        resource_tracker._resource_tracker._fd = None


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


def _probe_main(conn: Any, workdir: str, limits: SandboxLimits, uid: int | None, hide: tuple[str, ...],
                isolation: str) -> None:  # fmt: skip
    _preload_codecs()
    report = enter_sandbox(Path(workdir), limits, uid, hide, isolation)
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


MAX_MESSAGE_ITEMS = 100_000
"""Most values (counted through every reference: a list held 400 times counts 400 times) and nesting levels a
sandboxed child's message may unpickle to, so a few kB of shared references cannot describe gigabytes."""
MAX_MESSAGE_DEPTH = 16


def _bounded(value: Any, budget: list[int], depth: int = 0) -> None:
    budget[0] -= 1
    if budget[0] < 0 or depth > MAX_MESSAGE_DEPTH:
        raise pickle.UnpicklingError(f"message holds more than {MAX_MESSAGE_ITEMS} values or {MAX_MESSAGE_DEPTH} "
                                     "levels")  # fmt: skip
    if isinstance(value, list | tuple | set | frozenset):
        for item in value:
            _bounded(item, budget, depth + 1)
    elif isinstance(value, dict):
        for key, item in value.items():
            _bounded(key, budget, depth + 1)
            _bounded(item, budget, depth + 1)
    elif dataclasses.is_dataclass(value) and not isinstance(value, type):
        for field in dataclasses.fields(value):
            _bounded(getattr(value, field.name), budget, depth + 1)


def _safe_loads(data: bytes) -> Any:
    """Unpickles a child's message: plain data and the allowed dataclasses only, of bounded size and depth."""
    value = _SafeUnpickler(io.BytesIO(data)).load()
    _bounded(value, [MAX_MESSAGE_ITEMS])
    return value


MAX_OBSERVATION_VALUES = 1 << 17
"""Most numbers one observation of a sandboxed policy may hold (the paper's 60 x 60 x 3 local map holds 10,800,
a 360-beam scan 362): the evaluator builds and sends one per step, so a declaration cannot make it build huge ones."""
MAX_SETTINGS, MAX_NAME_CHARS = 32, 64
_SCALARS = (bool, int, float, str, type(None))


def _short(value: Any, chars: int = 80) -> str:
    text = reprlib.repr(value)
    return text if len(text) <= chars else text[: chars - 3] + "..."


def _clean_spec(spec: Any) -> ObservationSpec:
    """A fresh, validated ObservationSpec built from the child's declaration: a registered observation whose settings
    are at most :data:`MAX_SETTINGS` plain scalars its constructor accepts, a valid LiDAR, and observations of at most
    :data:`MAX_OBSERVATION_VALUES` numbers. Every message quotes the child's values through :func:`reprlib.repr`, so
    no declaration can make an error message large."""
    import gymnasium

    from benchmark.observations import get_observation

    if not isinstance(spec, ObservationSpec) or not isinstance(spec.lidar, LidarConfig):
        raise PolicyFailure(f"the policy declared {type(spec).__name__}, not an ObservationSpec")
    if not isinstance(spec.name, str) or not isinstance(spec.settings, Mapping):
        raise PolicyFailure("the policy's ObservationSpec has a non-string name or non-mapping settings")
    name, settings = spec.name[: MAX_NAME_CHARS + 1], spec.settings
    if len(name) > MAX_NAME_CHARS or len(settings) > MAX_SETTINGS:
        raise PolicyFailure(f"the policy's ObservationSpec has a name over {MAX_NAME_CHARS} characters or more than "
                            f"{MAX_SETTINGS} settings")  # fmt: skip
    for key, value in settings.items():
        if not (isinstance(key, str) and len(key) <= MAX_NAME_CHARS and type(value) in _SCALARS
                and (not isinstance(value, str) or len(value) <= 200)):  # fmt: skip
            raise PolicyFailure(f"observation setting {_short(key)}={_short(value)} is not allowed: settings are "
                                "short names with plain numbers, booleans or short strings")  # fmt: skip
    fields = asdict(spec.lidar)
    if not all(type(v) in _SCALARS for v in fields.values()):
        raise PolicyFailure(f"the policy's LiDAR {_short(fields, 200)} holds values that are not plain numbers")
    sizes = [abs(v) for v in settings.values() if isinstance(v, int) and not isinstance(v, bool)]
    if math.prod(sizes) > 16 * MAX_OBSERVATION_VALUES:
        # a cheap bound before any space is built (building one allocates arrays of its full shape): no registered
        # observation holds more than a few numbers per unit of the product of its integer settings
        raise PolicyFailure(f"the policy's observation {name!r} declares sizes {_short(sizes)} whose product is over "
                            f"{16 * MAX_OBSERVATION_VALUES}; declare smaller settings")  # fmt: skip
    try:
        lidar = LidarConfig(**fields)
        observation = get_observation(name, **settings)
        values = gymnasium.spaces.flatdim(observation.space())
    except Exception as err:  # the constructors' own checks (types, ranges) of values the child chose
        raise PolicyFailure(f"the policy's observation {_short(name)} is not valid: {_short(str(err), 300)}") from None
    if values > MAX_OBSERVATION_VALUES:
        raise PolicyFailure(f"the policy's observation {name!r} holds {values} numbers per step, more than the "
                            f"sandbox allows ({MAX_OBSERVATION_VALUES}); declare smaller settings")  # fmt: skip
    return ObservationSpec(name, dict(settings), lidar)


# ----------------------------------------------------------------------------------------------------------------
# Which isolation this machine gives, and starting a child through the bubblewrap launcher.

ISOLATIONS = ("bwrap", "root", "trusted-code")
"""``bwrap``: bubblewrap (:mod:`leaderboard.launcher`), for any operator; ``root``: namespaces and a dedicated uid
set up by a root evaluator itself; ``trusted-code``: none, only for code the operator trusts (``--trusted-code``)."""
_ISOLATION: dict[str, str | None] = {}


class SandboxUnavailable(PolicyFailure):
    """No real isolation on this machine, and the code is not marked trusted."""


def bwrap_works() -> bool:
    """Whether bubblewrap is installed and can create its namespaces here (a 10 s probe, cached)."""
    if "bwrap" not in _ISOLATION:
        exe = shutil.which("bwrap")
        ok = False
        if exe:
            try:
                done = subprocess.run([exe, "--unshare-all", "--unshare-user", "--die-with-parent", "--ro-bind", "/",
                                       "/", "--proc", "/proc", "--dev", "/dev", "true"], capture_output=True,
                                      timeout=10)  # fmt: skip
                ok = done.returncode == 0
            except (OSError, subprocess.TimeoutExpired):
                ok = False
        _ISOLATION["bwrap"] = "bwrap" if ok else None
    return _ISOLATION["bwrap"] is not None


def isolation(trusted_code: bool = False) -> str:
    """The isolation sandboxed policies get here: ``bwrap`` when bubblewrap works, else ``root`` for a root
    evaluator, else ``trusted-code`` if the operator said the code is trusted.

    Raises:
        SandboxUnavailable: neither, and ``trusted_code`` is False; the message says what to install.
    """
    if bwrap_works():
        return "bwrap"
    if os.geteuid() == 0:
        return "root"
    if trusted_code:
        return "trusted-code"
    raise SandboxUnavailable(
        "no sandbox can isolate a submission here: bubblewrap is missing or cannot create user namespaces, and the "
        "evaluator is not root; install it (`apt-get install bubblewrap`; unprivileged user namespaces must be "
        "enabled) or run the evaluator as root, or pass --trusted-code to evaluate code you trust without isolation "
        "(the record and the page then say so)"
    )


def _threads_of_uid(uid: int) -> int:
    """Tasks (processes and threads) running under ``uid``: what ``RLIMIT_NPROC`` counts."""
    total = 0
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            with contextlib.suppress(OSError, StopIteration, ValueError):
                with open(f"/proc/{entry}/status") as fh:
                    lines = {k: v for k, _, v in (x.partition(":") for x in fh)}
                if int(lines["Uid"].split()[1]) == uid:
                    total += int(lines["Threads"])
    return total


class _LauncherPopen(popen_spawn_posix.Popen):
    """``spawn``'s Popen with the executable switched to the process's launcher script for the one fork-exec."""

    def _launch(self, process_obj: Any) -> None:
        before = mp_spawn.get_executable()
        with _LAUNCH_LOCK:
            mp_spawn.set_executable(process_obj.launcher)
            try:
                super()._launch(process_obj)
            finally:
                mp_spawn.set_executable(before)


class _LauncherProcess(multiprocessing.context.SpawnProcess):
    launcher: str = ""

    @staticmethod
    def _Popen(process_obj: Any) -> _LauncherPopen:
        return _LauncherPopen(process_obj)


_LAUNCH_LOCK = threading.Lock()


def _launcher_process(target: Any, args: tuple[Any, ...], folder: Path, config: dict[str, Any]) -> _LauncherProcess:
    """An unstarted spawn process that starts inside bubblewrap: ``folder`` gets the launcher's config and script."""
    from multiprocessing import resource_tracker

    resource_tracker.ensure_running()  # started now, by the plain interpreter, not through the launcher
    (folder / "config.json").write_text(json.dumps(config))
    script = folder / "launch.sh"
    script.write_text(f"#!/bin/sh\nexec {shlex.quote(sys.executable)} -m leaderboard.launcher "
                      f"{shlex.quote(str(folder / 'config.json'))} \"$@\"\n")  # fmt: skip
    script.chmod(0o700)
    proc = _LauncherProcess(target=target, args=args, daemon=True)
    proc.launcher = str(script)
    return proc


def code_paths(workdir: Path) -> list[str]:
    """The folders a sandboxed child's Python needs (interpreter prefixes, the package's source root, ``sys.path``),
    never one that holds others' files (the temporary folders, a home: a ``python -m`` started there puts it on
    ``sys.path``) nor one that holds or lies inside the submission folder ``workdir``."""
    import benchmark

    root = Path(benchmark.__file__).resolve().parents[1]  # the source tree of an editable install, or site-packages
    code = [sys.base_prefix, sys.prefix, str(root), *(p for p in sys.path if p and os.path.isdir(p))]
    work = workdir.resolve()
    shared = {Path(p) for p in ("/", *TEMP_DIRS, "/home", "/root")} | {Path.home()}
    return [p for p in dict.fromkeys(code)
            if Path(p).resolve() not in shared and not work.is_relative_to(Path(p).resolve())
            and not Path(p).resolve().is_relative_to(work)]  # fmt: skip


def _launcher_config(workdir: Path, uid: int | None, hide: tuple[str, ...], limits: SandboxLimits) -> dict[str, Any]:
    from scenegen.suites import DATA_DIR

    return {"workdir": str(workdir), "uid": uid, "hide": list(hide), "hide_dirs": [str(DATA_DIR)],
            "code": code_paths(workdir), "temp_sizes": limits.temp_sizes()}  # fmt: skip


def _shared_uid_limits(limits: SandboxLimits, uid: int | None) -> SandboxLimits:
    """The limits as the child must set them. ``RLIMIT_NPROC`` counts every task of the child's host uid; when that
    uid is the operator's own (bubblewrap or trusted code without root), the limit is raised by the tasks the
    operator already runs, so it still allows the child ``limits.processes`` of its own."""
    if uid is not None:
        return limits
    return dataclasses.replace(limits, processes=limits.processes + _threads_of_uid(os.getuid()))


def sandbox_uid(limits: SandboxLimits) -> int | None:
    """A fresh uid for the next sandbox (None unless running as root): drawn from ``limits.uid_base`` ..
    ``uid_base + 99_999`` until one no process runs as, so two evaluations (of one evaluator or of several side
    by side) never share a uid, and nothing one left behind belongs to the next."""
    if os.geteuid() != 0:
        return None
    for _ in range(100):
        uid = limits.uid_base + secrets.randbelow(100_000)
        if _threads_of_uid(uid) == 0:
            return uid
    raise SandboxUnavailable(f"no free sandbox uid in {limits.uid_base}..{limits.uid_base + 99_999} after 100 tries")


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
        trusted_code: Run the policy even where no isolation is available (:func:`isolation`); only for code the
            operator trusts.
        hide_episodes: Tell the policy nothing of which episode it runs (a hidden protocol's secret selection):
            ``reset`` gets the suite and the robot's limits, with scene ``""``, episode ``-1`` and seed ``0``.
        deadline: ``time.monotonic()`` instant by which the whole evaluation must end (a protocol's
            ``max_wall_s`` from its start), or None: every wait for the child ends there, and the child is
            killed with a PolicyFailure that says so, however much of its per-step limit is left.
        scratch: Folder for the launcher's own files (bubblewrap mode), or None for the system's temporary folder;
            the leaderboard passes the evaluation's folder, so a killed evaluator leaves nothing elsewhere.
        observation: Observation id given to a policy that declares none (the submission's ``submission.toml``
            declares it once).

    Raises:
        SandboxUnavailable: no isolation here and ``trusted_code`` is False.
    """

    def __init__(self, spec: str, workdir: Path, limits: SandboxLimits | None = None, step_timeout: float = 1.0,
                 start_timeout: float = 60.0, hide: tuple[str, ...] = (), trusted_code: bool = False,
                 hide_episodes: bool = False, deadline: float | None = None,
                 scratch: Path | None = None, observation: str | None = None) -> None:  # fmt: skip
        self.hide_episodes = hide_episodes
        self.default_observation = observation
        self.deadline = deadline
        self.scratch = scratch
        self.workdir = Path(workdir)
        self.hide = tuple(hide)
        self.limits = limits or SandboxLimits()
        self.isolation = isolation(trusted_code)
        self.uid = sandbox_uid(self.limits)
        _prepare_workdir(self.workdir, self.uid)
        self._launch_dir: Path | None = None
        super().__init__(spec, {}, step_timeout=step_timeout, start_timeout=start_timeout)

    def _child(self, conn: Connection) -> tuple[Any, tuple[Any, ...]]:
        limits = _shared_uid_limits(self.limits, self.uid)
        return _sandbox_main, (conn, self.spec, {}, str(self.workdir), limits, self.uid, self.hide, self.isolation,
                               self.default_observation)  # fmt: skip

    def _process(self, target: Any, args: tuple[Any, ...]) -> multiprocessing.process.BaseProcess:
        if self.isolation != "bwrap":
            return super()._process(target, args)
        if self._launch_dir is None:
            self._launch_dir = Path(tempfile.mkdtemp(prefix="scenebench-launch-", dir=self.scratch))
        config = _launcher_config(self.workdir, self.uid, self.hide, self.limits)
        return _launcher_process(target, args, self._launch_dir, config)

    def _episode(self, episode: EpisodeInfo) -> EpisodeInfo:
        return dataclasses.replace(episode, scene="", episode=-1, seed=0) if self.hide_episodes else episode

    def reset(self, episode: EpisodeInfo) -> None:
        super().reset(self._episode(episode))

    def reset_slot(self, slot: int, episode: EpisodeInfo) -> None:
        super().reset_slot(slot, self._episode(episode))

    def close(self) -> None:
        super().close()
        if self._launch_dir is not None:
            shutil.rmtree(self._launch_dir, ignore_errors=True)
            self._launch_dir = None

    def _accept(self, spec: Any) -> ObservationSpec:
        return _clean_spec(spec)  # the child is untrusted: rebuild its announced spec from plain values

    def start(self) -> ObservationSpec:
        if self.deadline is not None and time.monotonic() >= self.deadline:
            raise PolicyFailure(f"policy {self.spec!r} is not (re)started: the evaluation's deadline has passed")
        return super().start()

    def _await(self, timeout: float, what: str) -> None:
        if self.deadline is not None and (left := self.deadline - time.monotonic()) < timeout:
            assert self._conn is not None
            if not self._conn.poll(max(left, 0.0)):
                self._kill()
                raise PolicyFailure(f"policy {self.spec!r} was still running at the evaluation's deadline, during "
                                    f"{what} (killed)")  # fmt: skip
            return
        super()._await(timeout, what)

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


def probe_sandbox(workdir: Path, limits: SandboxLimits | None = None, hide: tuple[str, ...] = (),
                  trusted_code: bool = False) -> dict[str, Any]:  # fmt: skip
    """Starts a sandboxed child, the way :class:`SandboxedPolicy` starts one, that only reports what took effect
    and tries a TCP connection.

    Returns:
        :func:`enter_sandbox`'s report plus ``connect`` (the outcome of connecting to 192.0.2.1:80).

    Raises:
        SandboxUnavailable: no isolation here and ``trusted_code`` is False (:func:`isolation`).
    """
    limits = limits or SandboxLimits()
    mode = isolation(trusted_code)
    uid = sandbox_uid(limits)
    workdir.mkdir(parents=True, exist_ok=True)
    _prepare_workdir(workdir, uid)
    ctx = multiprocessing.get_context("spawn")
    parent, child = ctx.Pipe()
    args = (child, str(workdir), _shared_uid_limits(limits, uid), uid, tuple(hide), mode)
    with tempfile.TemporaryDirectory(prefix="scenebench-launch-", dir=workdir.parent) as launch:
        if mode == "bwrap":
            config = _launcher_config(workdir, uid, tuple(hide), limits)
            proc = _launcher_process(_probe_main, args, Path(launch), config)
        else:
            proc = ctx.Process(target=_probe_main, args=args, daemon=True)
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
