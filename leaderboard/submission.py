"""Submissions: a folder or ``.tar.gz`` with ``submission.toml`` and the policy's code, validated, unpacked safely.

``submission.toml`` (TOML, read with :mod:`tomllib`)::

    name = "my-planner"                  # 1-64 characters: letters, digits, space, . _ -
    authors = ["Ada Lovelace"]           # at least one
    contact = "ada@example.org"
    policy = "my_policy:make_policy"     # module:factory, the module relative to the submission root
    observation = "scan"                 # must equal the name of the ObservationSpec the policy declares
    weights = "weights.pt"               # optional, a file in the submission
    training_scene = "train-001"         # optional, a scene id of the protocol's suite (transferability reference)
    visit_map = "visits.npy"             # optional, a file in the submission

Unknown keys are an error that names the key. An archive may hold at most :data:`MAX_ARCHIVE_BYTES` compressed,
:data:`MAX_UNPACKED_BYTES` unpacked and :data:`MAX_MEMBERS` members; members with absolute paths, ``..``
components, links, devices or FIFOs are refused before anything is written. Extraction writes regular files
itself (never ``TarFile.extract``), so nothing outside the target folder can be created.
"""

from __future__ import annotations

import io
import os
import re
import stat
import tarfile
import tomllib
from dataclasses import dataclass
from pathlib import Path, PurePosixPath

from leaderboard.errors import SubmissionError

__all__ = [
    "MANIFEST_NAME",
    "MAX_ARCHIVE_BYTES",
    "MAX_MEMBERS",
    "MAX_UNPACKED_BYTES",
    "SubmissionManifest",
    "extract_archive",
    "pack_folder",
    "parse_manifest",
    "read_submission",
    "validate_archive",
]

MANIFEST_NAME = "submission.toml"
MAX_ARCHIVE_BYTES = 50 * 2**20
MAX_UNPACKED_BYTES = 200 * 2**20
MAX_MEMBERS = 2000
_NAME = re.compile(r"^[A-Za-z0-9][A-Za-z0-9 ._-]{0,63}$")
_ENTRY = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*(\.[A-Za-z_][A-Za-z0-9_]*)*:[A-Za-z_][A-Za-z0-9_]*$")
_KEYS = {"name", "authors", "contact", "policy", "observation", "weights", "training_scene", "visit_map"}


@dataclass(frozen=True)
class SubmissionManifest:
    """A validated ``submission.toml``.

    Attributes:
        name: Display name.
        authors: Author names.
        contact: Contact address.
        policy: Entry ``module:factory``.
        observation: Observation name the policy uses.
        weights: Relative path of a weights file, or None.
        training_scene: Scene id of the training scene, or None.
        visit_map: Relative path of a visit map, or None.
    """

    name: str
    authors: tuple[str, ...]
    contact: str
    policy: str
    observation: str
    weights: str | None = None
    training_scene: str | None = None
    visit_map: str | None = None

    def as_dict(self) -> dict[str, object]:
        """JSON form."""
        return {k: (list(v) if isinstance(v, tuple) else v) for k, v in self.__dict__.items()}


MAX_TEXT = 200
"""Longest manifest string (name, contact, author, path): every page of the leaderboard shows some of them."""
MAX_AUTHORS = 20
MAX_NAME_BYTES = 255
"""Longest archive member name component, bytes (the file system's own limit)."""


def _text(doc: dict, key: str, required: bool = True, limit: int = MAX_TEXT) -> str | None:
    value = doc.get(key)
    if value is None:
        if required:
            raise SubmissionError(f"{MANIFEST_NAME}: missing required key {key!r}")
        return None
    if not isinstance(value, str) or not value.strip() or len(value) > limit:
        raise SubmissionError(f"{MANIFEST_NAME}: {key!r} must be a non-empty string of <= {limit} characters")
    return value.strip()


def _relative_file(root: Path | None, key: str, value: str | None) -> str | None:
    if value is None:
        return None
    rel = PurePosixPath(value)
    if rel.is_absolute() or ".." in rel.parts:
        raise SubmissionError(f"{MANIFEST_NAME}: {key} {value!r} must be a relative path inside the submission")
    if root is not None and not (root / rel).is_file():
        raise SubmissionError(f"{MANIFEST_NAME}: {key} {value!r} is not a file of the submission")
    return str(rel)


def parse_manifest(text: str, root: Path | None = None) -> SubmissionManifest:
    """Parses and validates ``submission.toml``; with ``root``, also checks that the files it names exist.

    Raises:
        SubmissionError: invalid TOML, a missing or unknown key, a bad value.
    """
    try:
        doc = tomllib.loads(text)
    except tomllib.TOMLDecodeError as err:
        raise SubmissionError(f"{MANIFEST_NAME} is not valid TOML: {err}") from None
    unknown = sorted(set(doc) - _KEYS)
    if unknown:
        raise SubmissionError(f"{MANIFEST_NAME}: unknown key(s) {unknown}; valid keys: {sorted(_KEYS)}")
    name = _text(doc, "name")
    assert name is not None
    if not _NAME.match(name):
        raise SubmissionError(f"{MANIFEST_NAME}: name {name!r} must be 1-64 letters, digits, spaces, '.', '_' or '-'")
    authors = doc.get("authors")
    if not (isinstance(authors, list) and authors and all(isinstance(a, str) and a.strip() for a in authors)):
        raise SubmissionError(f"{MANIFEST_NAME}: 'authors' must be a non-empty list of names")
    if len(authors) > MAX_AUTHORS or any(len(a) > MAX_TEXT for a in authors):
        raise SubmissionError(f"{MANIFEST_NAME}: 'authors' may list at most {MAX_AUTHORS} names of at most "
                              f"{MAX_TEXT} characters each")  # fmt: skip
    policy = _text(doc, "policy")
    assert policy is not None
    if not _ENTRY.match(policy):
        raise SubmissionError(f"{MANIFEST_NAME}: policy {policy!r} must be 'module:factory' (e.g. 'agent:make_policy')")
    if root is not None:
        module = policy.split(":")[0].replace(".", "/")
        if not ((root / f"{module}.py").is_file() or (root / module / "__init__.py").is_file()):
            raise SubmissionError(f"{MANIFEST_NAME}: policy module {module}.py is not in the submission")
    return SubmissionManifest(
        name=name,
        authors=tuple(a.strip() for a in authors),
        contact=_text(doc, "contact") or "",
        policy=policy,
        observation=_text(doc, "observation", limit=64) or "",
        weights=_relative_file(root, "weights", _text(doc, "weights", required=False)),
        training_scene=_text(doc, "training_scene", required=False, limit=64),
        visit_map=_relative_file(root, "visit_map", _text(doc, "visit_map", required=False)),
    )


def _check_member(member: tarfile.TarInfo) -> PurePosixPath:
    name = member.name
    path = PurePosixPath(name)
    if name.startswith("/") or path.is_absolute() or re.match(r"^[A-Za-z]:", name):
        raise SubmissionError(f"archive member {name!r} has an absolute path; members must be relative")
    if ".." in path.parts:
        raise SubmissionError(f"archive member {name!r} contains '..'; members must stay inside the submission")
    if member.issym() or member.islnk():
        raise SubmissionError(f"archive member {name!r} is a link; links are refused")
    if member.ischr() or member.isblk() or member.isfifo() or member.isdev():
        raise SubmissionError(f"archive member {name!r} is a device or FIFO; only files and folders are allowed")
    if not (member.isfile() or member.isdir()):
        raise SubmissionError(f"archive member {name!r} is not a regular file or folder")
    if len(name) > 1024 or any(len(part.encode()) > MAX_NAME_BYTES for part in path.parts):
        raise SubmissionError(f"archive member {name[:80]!r}... has a name longer than {MAX_NAME_BYTES} bytes per "
                              "folder or file (1024 in all); shorten it")  # fmt: skip
    return path


def _open_archive(data: bytes) -> tarfile.TarFile:
    if len(data) > MAX_ARCHIVE_BYTES:
        raise SubmissionError(f"archive is {len(data)} bytes; the limit is {MAX_ARCHIVE_BYTES} bytes")
    try:
        return tarfile.open(fileobj=io.BytesIO(data), mode="r:gz")
    except (tarfile.TarError, OSError, EOFError) as err:
        raise SubmissionError(f"not a .tar.gz archive ({type(err).__name__}: {err})") from None


def _members(tar: tarfile.TarFile) -> list[tuple[tarfile.TarInfo, PurePosixPath]]:
    out, total = [], 0
    try:
        members = tar.getmembers()
    except (tarfile.TarError, OSError, EOFError) as err:
        raise SubmissionError(f"corrupt archive ({type(err).__name__}: {err})") from None
    if len(members) > MAX_MEMBERS:
        raise SubmissionError(f"archive has {len(members)} members; the limit is {MAX_MEMBERS}")
    for member in members:
        path = _check_member(member)
        total += max(member.size, 0)
        if total > MAX_UNPACKED_BYTES:
            raise SubmissionError(f"archive unpacks to more than {MAX_UNPACKED_BYTES} bytes")
        out.append((member, path))
    return out


def _strip_root(paths: list[PurePosixPath]) -> int:
    """1 when every member lies under one top folder that holds submission.toml (``tar czf x.tgz folder/``)."""
    parts = [p.parts for p in paths if p.parts and p.parts != (".",)]
    if any(p == (MANIFEST_NAME,) or p[:2] == (".", MANIFEST_NAME) for p in parts):
        return 0
    tops = {p[0] for p in parts}
    return 1 if len(tops) == 1 else 0


def _unpack(tar: tarfile.TarFile, member: tarfile.TarInfo, target: Path) -> None:
    if member.isdir():
        target.mkdir(parents=True, exist_ok=True)
        return
    target.parent.mkdir(parents=True, exist_ok=True)
    source = tar.extractfile(member)
    if source is None:
        raise SubmissionError(f"archive member {member.name!r} cannot be read")
    fd = os.open(target, os.O_WRONLY | os.O_CREAT | os.O_TRUNC | os.O_NOFOLLOW, 0o644)
    with os.fdopen(fd, "wb") as out:
        while chunk := source.read(1 << 20):
            out.write(chunk)


def extract_archive(data: bytes, dest: Path) -> SubmissionManifest:
    """Validates a ``.tar.gz`` submission and unpacks it into the empty-or-new folder ``dest``.

    Raises:
        SubmissionError: too large, not a gzip tar, a refused member, or an invalid ``submission.toml``.
    """
    with _open_archive(data) as tar:
        members = _members(tar)
        strip = _strip_root([p for _, p in members])
        dest.mkdir(parents=True, exist_ok=True)
        root = dest.resolve()
        for member, path in members:
            parts = [p for p in path.parts if p != "."][strip:]
            if not parts:
                continue
            target = root.joinpath(*parts)
            if root not in target.resolve().parents:
                raise SubmissionError(f"archive member {member.name!r} resolves outside the submission")
            try:
                _unpack(tar, member, target)
            except OSError as err:  # a file where a folder must go, a folder where a file must go, ...
                raise SubmissionError(f"archive member {member.name!r} cannot be unpacked ({err.strerror}): a file "
                                      "and a folder of one name, or a file under a file; fix the archive") from None
    manifest = root / MANIFEST_NAME
    if not manifest.is_file():
        raise SubmissionError(f"the archive holds no {MANIFEST_NAME} at its root")
    return parse_manifest(manifest.read_text(encoding="utf-8", errors="replace"), root)


def validate_archive(data: bytes, scratch: Path) -> SubmissionManifest:
    """:func:`extract_archive` into ``scratch`` (a throwaway folder), returning the manifest."""
    return extract_archive(data, scratch)


def pack_folder(folder: Path) -> bytes:
    """A folder submission as ``.tar.gz`` bytes; links, devices and files over the limits are refused.

    Raises:
        SubmissionError: a link or special file in the folder, or a folder over the size limits.
    """
    folder = Path(folder)
    if not (folder / MANIFEST_NAME).is_file():
        raise SubmissionError(f"{str(folder)!r} holds no {MANIFEST_NAME}")
    buf = io.BytesIO()
    total, count = 0, 0
    with tarfile.open(fileobj=buf, mode="w:gz") as tar:
        for dirpath, dirnames, filenames in os.walk(folder):
            dirnames[:] = sorted(d for d in dirnames if d not in ("__pycache__", ".git"))
            for name in sorted(dirnames) + sorted(filenames):
                path = Path(dirpath) / name
                mode = os.lstat(path).st_mode
                if stat.S_ISLNK(mode):
                    raise SubmissionError(f"{str(path)!r} is a link; submissions may not hold links")
                if not (stat.S_ISREG(mode) or stat.S_ISDIR(mode)):
                    raise SubmissionError(f"{str(path)!r} is not a regular file or folder")
                count += 1
                total += os.lstat(path).st_size if stat.S_ISREG(mode) else 0
                if count > MAX_MEMBERS or total > MAX_UNPACKED_BYTES:
                    raise SubmissionError(f"{str(folder)!r} exceeds {MAX_MEMBERS} files or {MAX_UNPACKED_BYTES} bytes")
                if stat.S_ISREG(mode):
                    try:
                        tar.add(path, arcname=str(path.relative_to(folder)), recursive=False)
                    except OSError as err:
                        raise SubmissionError(f"cannot read {str(path)!r} ({err.strerror}); make the submission's "
                                              "files readable") from None
    return buf.getvalue()


def read_submission(path: Path, scratch: Path) -> tuple[bytes, SubmissionManifest]:
    """The archive bytes and manifest of a folder or ``.tar.gz`` at ``path``, validated by unpacking into ``scratch``.

    Raises:
        SubmissionError: a missing path or any validation failure.
    """
    path = Path(path)
    if path.is_dir():
        data = pack_folder(path)
    elif path.is_file():
        if path.stat().st_size > MAX_ARCHIVE_BYTES:
            raise SubmissionError(f"{str(path)!r} is larger than {MAX_ARCHIVE_BYTES} bytes")
        data = path.read_bytes()
    else:
        raise SubmissionError(f"{str(path)!r} is neither a folder nor a .tar.gz file")
    return data, validate_archive(data, scratch)
