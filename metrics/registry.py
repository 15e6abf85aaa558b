"""One registry for everything scenebench names by id: scene families, suites, policies, observations and
leaderboard protocols, in the manner of Gymnasium's ``make`` ids.

One id grammar, ``name-vN``: a lower-case name (letters, digits, ``_``, words joined by ``-``) and a version
``N >= 0``; bump N whenever what the id produces changes (a family's scene for a seed, a suite's scenes, a policy's
actions, an observation's arrays, a protocol's episodes). A bare ``name`` means its newest version. An id that was
renamed stays resolvable as a deprecated alias: it warns (``DeprecationWarning``) and names the new id. An unknown
id is an error naming the nearest registered id or name ("did you mean"). Tags group ids (``ids(tag=...)``).

It lives in ``metrics``, the lowest package, so that every package can hold a registry without importing upwards.
Each registry raises its own package's error type, so callers keep catching what they caught before.
"""

from __future__ import annotations

import difflib
import re
import warnings
from collections.abc import Callable, Iterable, Iterator
from dataclasses import dataclass
from typing import Generic, TypeVar

__all__ = ["ID_PATTERN", "Registry", "RegistryEntry", "split_id"]

T = TypeVar("T")

ID_PATTERN = re.compile(r"(?P<name>[a-z][a-z0-9_]*(?:-[a-z][a-z0-9_]*)*)-v(?P<version>0|[1-9][0-9]*)")
"""``name-vN``: the one id grammar (full match)."""


def split_id(entry_id: str) -> tuple[str, int]:
    """``(name, version)`` of a versioned id: ``split_id("clutter-v0") == ("clutter", 0)``.

    Raises:
        ValueError: ``entry_id`` does not follow the ``name-vN`` grammar (the message says what does).
    """
    match = ID_PATTERN.fullmatch(entry_id) if isinstance(entry_id, str) else None
    if match is None:
        raise ValueError(
            f"id {entry_id!r} does not follow the grammar name-vN (lower-case words joined by '-', then -v and a"
            " version number, e.g. 'clutter-v0')"
        )
    return match["name"], int(match["version"])


@dataclass(frozen=True)
class RegistryEntry(Generic[T]):
    """A registered value.

    Attributes:
        id: Versioned id, ``name-vN``.
        value: What the id stands for (a family, a suite factory, a policy factory, ...).
        tags: Free-form labels for :meth:`Registry.ids`.
        description: One line for listings and ``--help``.
    """

    id: str
    value: T
    tags: frozenset[str] = frozenset()
    description: str = ""

    @property
    def name(self) -> str:
        """The id without its version."""
        return split_id(self.id)[0]

    @property
    def version(self) -> int:
        """The id's version N."""
        return split_id(self.id)[1]


class Registry(Generic[T]):
    """Values by versioned id (module docstring: grammar, bare names, deprecated aliases, "did you mean").

    Args:
        kind: What the ids name, for messages (``"scene family"``, ``"suite"``, ...).
        error: Builds the exception raised for an unknown id from its message (the package's own error type).
    """

    def __init__(self, kind: str, error: Callable[[str], Exception]) -> None:
        self.kind = kind
        self._error = error
        self._entries: dict[str, RegistryEntry[T]] = {}
        self._aliases: dict[str, str] = {}  # deprecated id -> the id that replaced it
        self._synonyms: dict[str, str] = {}  # a word users type -> the id it means (messages only)

    def register(self, entry_id: str, value: T, *, tags: Iterable[str] = (), description: str = "") -> T:
        """Registers ``value`` as ``entry_id`` and returns it.

        Raises:
            ValueError: ``entry_id`` breaks the grammar, or is registered (or a deprecated alias) already.
        """
        split_id(entry_id)
        if entry_id in self._entries or entry_id in self._aliases:
            raise ValueError(f"{self.kind} {entry_id!r} is registered already; bump its version for a new one")
        self._entries[entry_id] = RegistryEntry(entry_id, value, frozenset(tags), description)
        return value

    def deprecate(self, old_id: str, new_id: str) -> None:
        """Keeps ``old_id`` (any spelling: ids renamed to the grammar may not follow it) resolvable as ``new_id``,
        with a ``DeprecationWarning`` on each use.

        Raises:
            ValueError: ``new_id`` is not registered, or ``old_id`` is a registered id.
        """
        if new_id not in self._entries:
            raise ValueError(f"cannot alias {old_id!r} to {new_id!r}: {self.kind} {new_id!r} is not registered")
        if old_id in self._entries:
            raise ValueError(f"{self.kind} {old_id!r} is a registered id, not an alias")
        self._aliases[old_id] = new_id

    def synonym(self, word: str, entry_id: str) -> None:
        """Makes an unknown ``word`` suggest ``entry_id`` ("lidar" -> the scan observation) where spelling alone would
        suggest something unrelated; ``word`` still does not resolve (an id means one thing).

        Raises:
            ValueError: ``entry_id`` is not registered.
        """
        if entry_id not in self._entries:
            raise ValueError(f"cannot suggest {entry_id!r} for {word!r}: {self.kind} {entry_id!r} is not registered")
        self._synonyms[word] = entry_id

    def resolve(self, name: str) -> str:
        """The registered id that ``name`` means: itself, the newest version of a bare name, or the replacement of a
        deprecated id (with a ``DeprecationWarning``).

        Raises:
            The registry's error: an unknown id or name, naming the nearest one and the registered ids.
        """
        if name in self._entries:
            return name
        if name in self._aliases:
            new_id = self._aliases[name]
            warnings.warn(f"{self.kind} {name!r} is deprecated; use {new_id!r}", DeprecationWarning, stacklevel=3)
            return new_id
        versions = [e for e in self._entries.values() if e.name == name]
        if versions:
            return max(versions, key=lambda e: e.version).id
        raise self._error(self.unknown_message(name))

    def unknown_message(self, name: object) -> str:
        """The message for an unknown ``name``: the nearest id or name, if any is close, and the registered ids."""
        candidates = [*self._entries, *self.names()]
        if str(name) in self._synonyms:
            near = [self._synonyms[str(name)]]
        else:
            near = difflib.get_close_matches(str(name), candidates, n=1, cutoff=0.4)
        hint = f"; did you mean {near[0]!r}?" if near else ""
        return f"unknown {self.kind} {name!r}{hint} (registered: {', '.join(self.ids()) or 'none'})"

    def get(self, name: str) -> T:
        """The value registered as :meth:`resolve` ``(name)``."""
        return self._entries[self.resolve(name)].value

    def ids(self, tag: str | None = None) -> list[str]:
        """Registered ids (deprecated aliases left out), sorted; only those tagged ``tag`` when given."""
        return sorted(i for i, e in self._entries.items() if tag is None or tag in e.tags)

    def names(self) -> list[str]:
        """The bare names of the registered ids, sorted (each stands for its newest version)."""
        return sorted({e.name for e in self._entries.values()})

    def __contains__(self, name: object) -> bool:
        """Whether ``name`` resolves (an id, a bare name or a deprecated alias); never warns."""
        return isinstance(name, str) and (
            name in self._entries or name in self._aliases or any(e.name == name for e in self._entries.values())
        )

    def __iter__(self) -> Iterator[str]:
        return iter(self.ids())

    def __len__(self) -> int:
        return len(self._entries)

    def __repr__(self) -> str:
        return f"Registry({self.kind!r}, {self.ids()})"
