"""Records of one's own modules: loading them, selecting the records of a run, undoing registrations.

:func:`load_module` imports a user module (one that declares records with
:mod:`hapticsym.derivations.statements.authoring`) and returns the records it registers;
:func:`select_records` is the rule by which ``hapticsym check --module`` and the pytest plugin
(:mod:`hapticsym.checks.pytest_plugin`) choose the records of a run; :func:`scratch` undoes every
registration made inside a ``with`` block (notebooks, doctests, tests); :func:`missing_derivation`
says why a record would have no derived form.  All four are also reachable as
``hapticsym.derivations.authoring.<name>``.
"""

from __future__ import annotations

import importlib
import re
import sys
import traceback
from collections.abc import Iterable, Iterator
from contextlib import contextmanager

from hapticsym.derivations.errors import DuplicateRecordError, HapticsymError, InvalidArgument, RegistryError
from hapticsym.derivations.models import context_registry
from hapticsym.derivations.statements import registry
from hapticsym.derivations.statements.record import Record, default_recipe

__all__ = ["missing_derivation", "load_module", "select_records", "scratch"]

_MODULE = re.compile(r"[A-Za-z_][A-Za-z0-9_]*(\.[A-Za-z_][A-Za-z0-9_]*)*")


def missing_derivation(record: Record) -> str:
    """Say why ``record`` would have no derived form ("" if it has one); nothing is derived.

    Parameters
    ----------
    record : Record
        A record, registered or not.

    Returns
    -------
    str
        The reason (no printed form, a recipe without ``derive``, a form with no default recipe and
        none given, with a hint), or ``""``.

    Examples
    --------
    >>> import sympy as sp
    >>> from hapticsym.derivations.statements.forms import Inequality
    >>> from hapticsym.derivations.statements.record import Kind
    >>> from hapticsym.derivations.symbols import M_S, S
    >>> bad = Record("doc.x", "(D.5)", 0, Kind.INEQUALITY, "x", "haptic",
    ...              printed=Inequality(M_S, ">=", sp.Integer(1), specs=((M_S, S),)))
    >>> missing_derivation(bad)
    'an Inequality has no default derivation recipe; pass recipe=... (e.g. TriangleBound, TriangleAffine, BoxVertices)'
    """
    if record.is_definition:
        return ""
    if record.printed is None:
        return "a record that is not a definition needs a printed form (there is nothing to derive)"
    if record.recipe is not None:
        return "" if hasattr(record.recipe, "derive") else f"recipe {record.recipe!r} has no derive(record) method"
    if default_recipe(record.printed) is None:
        hint = {"Inequality": "TriangleBound, TriangleAffine, BoxVertices", "PoleLocation": "SolveLaw"}
        name = type(record.printed).__name__
        article = "an" if name[0] in "AEIOU" else "a"
        return (f"{article} {name} has no default derivation recipe; pass recipe=..."
                + (f" (e.g. {hint[name]})" if name in hint else ""))
    return ""


def load_module(name: str) -> list[Record]:
    """Import the user module ``name`` and return the records it registers.

    The built-in catalog is loaded first, so clashing keys or labels are
    reported against the user's module.  A module already imported is not
    imported again: its records are found by the registry's record of origins.

    Parameters
    ----------
    name : str
        Dotted module name (``"my_pkg.my_identities"``), importable from ``sys.path``.

    Returns
    -------
    list of Record
        In registration order.

    Raises
    ------
    RegistryError
        If the module cannot be imported (not found, or it raised: the message
        names the module, the exception and the line), registers no records, or
        registers a record with no derived form.
    DuplicateRecordError
        If a key or (label, part) pair of the module is already registered.

    Examples
    --------
    >>> load_module("no_such_module_xyz")
    Traceback (most recent call last):
    ...
    hapticsym.derivations.errors.RegistryError: cannot import user module 'no_such_module_xyz': \
no module named 'no_such_module_xyz' (is it installed, or on sys.path / PYTHONPATH?)
    """
    if not isinstance(name, str) or not _MODULE.fullmatch(name):
        raise InvalidArgument(f"--module {name!r} is not a dotted module name such as 'my_pkg.my_identities'")
    registry.records()  # the built-in catalog first
    before = set(registry._RECORDS)
    try:
        _import(name)
    except HapticsymError:
        _forget(set(registry._RECORDS) - before)  # a failed load leaves no records behind
        raise
    recs = registry.records_from(name)
    if not recs:
        raise RegistryError(f"user module {name!r} registers no records (declare them with "
                            f"hapticsym.derivations.authoring.identity() and friends, or registry.register())")
    for r in recs:
        problem = missing_derivation(r)
        if problem:
            _forget(set(registry._RECORDS) - before)
            sys.modules.pop(name, None)
            raise RegistryError(f"user module {name!r}: record {r.key!r} has no derived form: {problem}")
    return recs


def _forget(keys: set) -> None:
    """Unregister the records with these keys (a module that failed to load)."""
    for key in keys:
        rec = registry._RECORDS.pop(key)
        registry._LABELS.pop((rec.label, rec.part), None)
        registry._ORIGINS.pop(key, None)


def _import(name: str) -> None:
    try:
        importlib.import_module(name)
    except DuplicateRecordError as exc:
        raise DuplicateRecordError(f"user module {name!r}: {exc}") from None
    except HapticsymError as exc:
        raise type(exc)(f"user module {name!r}: {type(exc).__name__}: {exc}{_where(exc)}") from None
    except ModuleNotFoundError as exc:
        if exc.name and (name == exc.name or name.startswith(exc.name + ".")):
            raise RegistryError(f"cannot import user module {name!r}: no module named {exc.name!r} "
                                f"(is it installed, or on sys.path / PYTHONPATH?)") from None
        raise RegistryError(f"user module {name!r} failed to import: {type(exc).__name__}: {exc}{_where(exc)}") \
            from None
    except Exception as exc:  # the user's code raised: say which module and where
        raise RegistryError(f"user module {name!r} failed to import: {type(exc).__name__}: {exc}{_where(exc)}") \
            from None


def select_records(modules: Iterable[str] = (), with_catalog: bool = False,
                   only: Iterable[str] | None = None) -> list[Record]:
    """Choose the records a run works on: the built-in catalog, or the modules' records (and the catalog).

    The rule of ``hapticsym check --module`` and of the pytest plugin: without
    modules, the built-in catalog; with modules, their records only, unless
    ``with_catalog`` (then the catalog first).

    Parameters
    ----------
    modules : iterable of str
        User modules to load (:func:`load_module`).
    with_catalog : bool
        With modules: also the built-in catalog (first).
    only : iterable of str or str, optional
        Glob patterns: keep the records whose key or label matches one of them.

    Returns
    -------
    list of Record
        The records, catalog first, then each module's in registration order.

    Raises
    ------
    RegistryError, DuplicateRecordError
        From :func:`load_module`.
    PatternError
        If a glob matches no record.

    Examples
    --------
    >>> [r.key for r in select_records(only=["(3.1)"])]
    ['haptic.s_plus_t']
    """
    builtin = [r for r in registry.records() if registry.is_builtin(r)]
    modules = list(modules)
    chosen = builtin if not modules or with_catalog else []
    for name in modules:
        chosen += [r for r in load_module(name) if r not in chosen]
    only = [only] if isinstance(only, str) else list(only or ())
    return registry.select(only, among=chosen) if only else chosen


def _where(exc: BaseException) -> str:
    """`` (at FILE:LINE)`` of the user's code that raised; empty when the message already starts with it."""
    if getattr(exc, "located", False):      # a declaration error names the user's call itself (declarations.located)
        return ""
    if isinstance(exc, SyntaxError) and exc.filename:
        return f" (at {exc.filename}:{exc.lineno})"
    frames = traceback.extract_tb(exc.__traceback__)
    frames = [f for f in frames if "importlib" not in f.filename and "<frozen" not in f.filename]
    if not frames:
        return ""
    f = frames[-1]
    return f" (at {f.filename}:{f.lineno})"


@contextmanager
def scratch() -> Iterator[None]:
    """Undo, on leaving the block, every record and context registered inside it.

    Modules imported inside the block that registered records are removed from
    ``sys.modules`` too, so a later :func:`load_module` imports them afresh.  For
    notebooks, doctests and tests; the built-in catalog is loaded on entry and kept.

    Yields
    ------
    None
        The block runs with the registry as it was on entry; on leaving, records, contexts and
        user modules registered inside are forgotten (also when the block raises).

    Examples
    --------
    >>> from hapticsym.derivations import records
    >>> from hapticsym.derivations.statements.authoring import identity
    >>> n = len(records())
    >>> with scratch():
    ...     _ = identity("doc.tmp", "(D.6)", 1, 1, context="haptic")
    ...     len(records()) == n + 1
    True
    >>> len(records()) == n
    True
    """
    registry.records()
    context_registry.context_names()
    saved = (dict(registry._RECORDS), dict(registry._LABELS), dict(registry._ORIGINS),
             dict(context_registry._BUILDERS))
    modules = set(sys.modules)
    try:
        yield
    finally:
        new_keys = set(registry._RECORDS) - set(saved[0])
        tops = {registry._ORIGINS[k][0].split(".")[0] for k in new_keys if registry._ORIGINS.get(k)}
        tops.discard("hapticsym")
        for target, old in zip((registry._RECORDS, registry._LABELS, registry._ORIGINS,
                                context_registry._BUILDERS), saved):
            target.clear()
            target.update(old)
        context_registry.get_context.cache_clear()
        for mod in set(sys.modules) - modules:
            if mod.split(".")[0] in tops:
                del sys.modules[mod]
