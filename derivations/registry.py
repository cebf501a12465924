"""The catalog: every record registered through one mechanism.

:func:`register` is the only way a record enters the catalog.  Keys are
unique, and so are ``(label, part)`` pairs: a numbered equation has one record,
while a section or example with several claims distinguishes them by ``part``.
The built-in chapters live in :mod:`hapticsym.derivations.catalog` and are
imported on first use.
"""

from __future__ import annotations

import fnmatch
import importlib
from collections.abc import Iterable

from .errors import DuplicateRecordError, InvalidArgument, PatternError, UnknownRecordError
from .record import Record

__all__ = ["register", "records", "get", "select", "CATALOG_MODULES"]

_RECORDS: dict[str, Record] = {}
_LABELS: dict[tuple[str, str | None], str] = {}

#: Modules of the built-in catalog, one per chapter.
CATALOG_MODULES = ("ch2", "ch3")
_loaded = False


def register(record: Record) -> Record:
    """Add ``record`` to the catalog and return it.

    Raises
    ------
    DuplicateRecordError
        If the key, or the (label, part) pair, is already registered.
    InvalidArgument
        If ``record`` is not a :class:`Record`.
    """
    if not isinstance(record, Record):
        raise InvalidArgument(f"register() takes a Record, got {type(record).__name__}")
    if record.key in _RECORDS:
        raise DuplicateRecordError(f"record key {record.key!r} is already registered")
    lp = (record.label, record.part)
    if lp in _LABELS:
        raise DuplicateRecordError(
            f"label {record.display_label!r} of {record.key!r} is already used by {_LABELS[lp]!r}"
        )
    _RECORDS[record.key] = record
    _LABELS[lp] = record.key
    return record


def _load() -> None:
    global _loaded
    if _loaded:
        return
    _loaded = True
    for mod in CATALOG_MODULES:
        importlib.import_module(f"{__package__}.catalog.{mod}")


def records(chapter: int | None = None) -> list[Record]:
    """All records, in registration order (optionally of one chapter)."""
    _load()
    out = list(_RECORDS.values())
    if chapter is not None:
        out = [r for r in out if r.chapter == chapter]
    return out


def get(key: str) -> Record:
    """The record with ``key``.

    Raises
    ------
    UnknownRecordError
        If no record has that key.
    """
    _load()
    try:
        return _RECORDS[key]
    except KeyError:
        close = fnmatch.filter(_RECORDS, f"*{key}*")[:5]
        hint = f"; did you mean {close}?" if close else ""
        raise UnknownRecordError(f"no record with key {key!r}{hint}") from None


def select(patterns: Iterable[str] | None = None) -> list[Record]:
    """Records whose key or label matches any of the glob ``patterns`` (all when None).

    Raises
    ------
    PatternError
        If a pattern matches no record.
    """
    recs = records()
    if not patterns:
        return recs
    chosen: dict[str, Record] = {}
    for pat in patterns:
        hit = [r for r in recs if fnmatch.fnmatchcase(r.key, pat) or fnmatch.fnmatchcase(r.label, pat)
               or fnmatch.fnmatchcase(r.display_label, pat)]
        if not hit:
            raise PatternError(f"--only pattern {pat!r} matches no record key or label")
        for r in hit:
            chosen[r.key] = r
    return [r for r in recs if r.key in chosen]
