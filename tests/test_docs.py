"""Docstrings: examples run (doctests), modules say what they do, and public functions document their parameters.

The parameter test follows python-control's ``control/tests/docstrings_test.py``: every public function, and
every public method of a public class, of every module of :mod:`hapticsym.derivations`, :mod:`hapticsym.checks`,
:mod:`hapticsym.numeric` and :mod:`hapticsym.cli` documents each parameter of its signature in a numpydoc
``Parameters`` section, as ``name : type`` followed by an indented description.  Public means no leading
underscore in the module, the class or the function name; only what a module defines counts (not what it
imports).  The section is parsed here (:func:`documented_parameters`), so the test needs no Sphinx.
"""

from __future__ import annotations

import doctest
import importlib
import inspect
import pkgutil
import re
import sys
import types
from collections.abc import Callable, Iterator

import pytest

import hapticsym.checks
import hapticsym.cli
import hapticsym.derivations
import hapticsym.numeric

PACKAGES = (hapticsym.derivations, hapticsym.checks, hapticsym.numeric, hapticsym.cli)

#: Modules exempted from the parameter test (an entry covers the module and its submodules).  Empty: every
#: public function of the package is held to it.  Keep it empty; an entry is a debt, not a setting.
PENDING: set[str] = set()


def _walk(packages) -> Iterator[types.ModuleType]:
    for pkg in packages:
        yield pkg
        for info in pkgutil.walk_packages(pkg.__path__, pkg.__name__ + "."):
            if info.name.endswith("__main__"):
                continue
            yield importlib.import_module(info.name)


MODULES = list(_walk(PACKAGES))


@pytest.mark.parametrize("module", MODULES, ids=[m.__name__ for m in MODULES])
def test_doctests(module):
    result = doctest.testmod(module, optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE, verbose=False)
    assert result.failed == 0


@pytest.mark.parametrize("module", MODULES, ids=[m.__name__ for m in MODULES])
def test_every_module_has_a_docstring(module):
    assert module.__doc__ and module.__doc__.strip()


def _public_functions():
    for pkg in PACKAGES:
        for name in pkg.__all__:
            obj = getattr(pkg, name)
            if inspect.isfunction(obj):
                yield pkg.__name__ + "." + name, obj


@pytest.mark.parametrize(("name", "fn"), list(_public_functions()))
def test_public_functions_are_documented_and_typed(name, fn):
    doc = inspect.getdoc(fn)
    assert doc, name
    sig = inspect.signature(fn)
    assert sig.return_annotation is not inspect.Signature.empty, f"{name} has no return annotation"
    for p in sig.parameters.values():
        if p.kind in (p.VAR_POSITIONAL, p.VAR_KEYWORD):
            continue
        assert p.annotation is not inspect.Parameter.empty, f"{name}: parameter {p.name} has no annotation"


def test_haptic_functions_cite_the_dissertation():
    from hapticsym.derivations.models import haptic

    for name in ("rendered_environment", "distortion", "sensitivity", "complementary_sensitivity",
                 "open_loop_distortion", "tradeoff_severity", "cancellation_controller", "generalized_plant_haptic"):
        assert "(" in getattr(haptic, name).__doc__ and "." in getattr(haptic, name).__doc__


# ---------------------------------------------------------------------------------------------------------------
# Parameters sections (numpydoc)

_UNDERLINE = re.compile(r"^\s*-{3,}\s*$")
_PARAMETER_SECTIONS = ("Parameters", "Other Parameters")


def _sections(doc: str) -> dict[str, list[str]]:
    """The numpydoc sections of a docstring: header -> its lines (a header is a line underlined by dashes)."""
    lines = inspect.cleandoc(doc).splitlines()
    out: dict[str, list[str]] = {}
    current = None
    i = 0
    while i < len(lines):
        if i + 1 < len(lines) and lines[i].strip() and _UNDERLINE.match(lines[i + 1]) \
                and len(lines[i + 1].strip()) >= len(lines[i].strip()) - 1:
            current = lines[i].strip()
            out.setdefault(current, [])
            i += 2
            continue
        if current is not None:
            out[current].append(lines[i])
        i += 1
    return out


def documented_parameters(doc: str | None) -> dict[str, tuple[str, bool]] | None:
    """The parameters a numpydoc docstring documents: name -> (type, has a description).

    ``None`` when the docstring has no Parameters section.  An entry is a line at the indentation of the
    section, ``name : type`` (``a, b : int`` documents both; ``*args`` and ``**kwargs`` are read without
    their stars); the indented lines after it are its description.
    """
    if not doc:
        return None
    sections = _sections(doc)
    if not any(name in sections for name in _PARAMETER_SECTIONS):
        return None
    found: dict[str, tuple[str, bool]] = {}
    for header in _PARAMETER_SECTIONS:
        lines = sections.get(header, [])
        indents = [len(ln) - len(ln.lstrip()) for ln in lines if ln.strip()]
        base = min(indents, default=0)
        entries: list[tuple[list[str], str, list[str]]] = []
        for ln in lines:
            if not ln.strip():
                continue
            if len(ln) - len(ln.lstrip()) == base:
                head, sep, typ = ln.strip().partition(" :")
                names = [n.strip().lstrip("\\*").lstrip("*") for n in head.split(",")]
                entries.append((names, typ.strip() if sep else "", []))
            elif entries:
                entries[-1][2].append(ln.strip())
        for names, typ, desc in entries:
            for n in names:
                if n:
                    found[n] = (typ, bool(desc))
    return found


def parameter_problems(fn: Callable, *, skip_first: bool = False) -> list[str]:
    """What is wrong with the Parameters section of ``fn`` (empty when every parameter is documented).

    ``skip_first`` skips the first parameter (``self`` or ``cls`` of a method).
    """
    params = list(inspect.signature(fn).parameters.values())
    if skip_first and params:
        params = params[1:]
    if not params:
        return []
    documented = documented_parameters(inspect.getdoc(fn))
    if documented is None:
        return [f"no Parameters section (parameters: {', '.join(p.name for p in params)})"]
    problems = []
    for p in params:
        if p.name not in documented:
            problems.append(f"parameter {p.name!r} is not documented")
            continue
        typ, has_desc = documented[p.name]
        if not typ:
            problems.append(f"parameter {p.name!r} has no type ('{p.name} : type')")
        if not has_desc:
            problems.append(f"parameter {p.name!r} has no description")
    if not any(p.kind is p.VAR_KEYWORD for p in params):
        names = {p.name for p in params}
        problems += [f"documents {n!r}, which is not a parameter" for n in documented if n not in names]
    return problems


def _is_pending(module_name: str) -> bool:
    return any(module_name == p or module_name.startswith(p + ".") for p in PENDING)


def _is_public_module(module_name: str) -> bool:
    return not any(part.startswith("_") for part in module_name.split("."))


def _function_of(obj) -> Callable | None:
    """The plain function behind a module or class attribute (None for anything else).

    Decorated functions count (``functools.cache``, ``contextlib.contextmanager``, ``singledispatch``): their
    wrapper is unwrapped, so its signature and docstring are the function's own.
    """
    if isinstance(obj, staticmethod | classmethod):
        obj = obj.__func__
    if not inspect.isfunction(obj) and callable(obj) and inspect.isfunction(getattr(obj, "__wrapped__", None)):
        obj = inspect.unwrap(obj)
    return obj if inspect.isfunction(obj) else None


def public_callables(modules) -> Iterator[tuple[str, Callable, bool]]:
    """``(qualified name, function, is a method)`` of the public functions and methods the modules define."""
    for module in modules:
        if not _is_public_module(module.__name__):
            continue
        for name, obj in vars(module).items():
            if name.startswith("_") or getattr(obj, "__module__", None) != module.__name__:
                continue
            fn = _function_of(obj)
            if fn is not None:
                yield f"{module.__name__}.{name}", fn, False
            elif inspect.isclass(obj):
                for meth_name, member in vars(obj).items():
                    meth = _function_of(member)
                    if meth_name.startswith("_") or meth is None:
                        continue
                    is_method = not isinstance(member, staticmethod)
                    yield f"{module.__name__}.{name}.{meth_name}", meth, is_method


CALLABLES = [c for c in public_callables(MODULES) if not _is_pending(c[1].__module__)]


@pytest.mark.parametrize(("name", "fn", "is_method"), CALLABLES, ids=[c[0] for c in CALLABLES])
def test_every_parameter_is_documented(name, fn, is_method):
    problems = parameter_problems(fn, skip_first=is_method)
    assert not problems, f"{name}: " + "; ".join(problems)


def test_no_module_is_exempted():
    # the exemption list was the plan while issue 14 documented the package: it is spent
    assert PENDING == set()


# the parameter test itself: it must flag what it is meant to flag

def _documented(a: int, b: str = "", *args: int, **kwargs: int) -> None:
    """Do nothing.

    Parameters
    ----------
    a, b : int and str
        Two parameters on one line.
    *args : int
        Positional rest.
    **kwargs : int
        Keyword rest.

    Returns
    -------
    None
    """


def _missing_one(a: int, b: int) -> int:
    """Add.

    Parameters
    ----------
    a : int
        The first term.

    Returns
    -------
    int
        ``a + b``.
    """
    return a + b


def _no_section(a: int) -> int:
    """Return ``a``; the parameter is described in prose only."""
    return a


def _untyped_and_undescribed(a: int, b: int) -> int:
    """Add.

    Parameters
    ----------
    a
        No type.
    b : int

    Returns
    -------
    int
    """
    return a + b


def _stale(a: int) -> int:
    """Return ``a``.

    Parameters
    ----------
    a : int
        The value.
    gone : float
        A parameter the function no longer has.
    """
    return a


class _Thing:
    def method(self, x: int) -> int:
        """Return ``x``.

        Parameters
        ----------
        x : int
            The value.
        """
        return x


def test_a_fully_documented_function_passes():
    assert parameter_problems(_documented) == []
    assert set(documented_parameters(_documented.__doc__)) == {"a", "b", "args", "kwargs"}


def test_a_missing_parameter_is_flagged():
    assert parameter_problems(_missing_one) == ["parameter 'b' is not documented"]


def test_a_function_without_a_parameters_section_is_flagged():
    assert documented_parameters(_no_section.__doc__) is None
    assert parameter_problems(_no_section) == ["no Parameters section (parameters: a)"]


def test_an_entry_without_type_or_description_is_flagged():
    assert parameter_problems(_untyped_and_undescribed) == ["parameter 'a' has no type ('a : type')",
                                                             "parameter 'b' has no description"]


def test_a_documented_parameter_the_function_does_not_have_is_flagged():
    assert parameter_problems(_stale) == ["documents 'gone', which is not a parameter"]


def test_self_is_not_a_parameter_to_document():
    assert parameter_problems(_Thing.method, skip_first=True) == []
    assert parameter_problems(_Thing.method) == ["parameter 'self' is not documented"]


def test_the_collector_sees_functions_methods_and_skips_imports_and_private_names():
    from hapticsym.derivations.algebra import passivity
    from hapticsym.derivations.statements import record

    names = {n for n, _, _ in public_callables([passivity, record])}
    assert "hapticsym.derivations.algebra.passivity.is_passive" in names
    assert not any(n.rsplit(".", 1)[-1].startswith("_") for n in names)
    assert "hapticsym.derivations.algebra.passivity.as_transfer_function" not in names  # imported there
    methods = [(n, m) for n, _, m in public_callables([record]) if m]
    assert methods and all(n.count(".") == 5 for n, _ in methods)  # module.Class.method


def test_the_collector_sees_decorated_functions():
    from hapticsym.derivations.algebra import quadrature, roots

    names = {n: fn for n, fn, _ in public_callables([quadrature, roots])}
    for name in ("hapticsym.derivations.algebra.roots.positive_roots",         # functools.lru_cache
                 "hapticsym.derivations.algebra.quadrature.time_budget"):      # contextlib.contextmanager
        assert name in names
        assert "poly" in inspect.signature(names[name]).parameters or "seconds" in inspect.signature(
            names[name]).parameters


def test_the_pending_list_exempts_its_modules_only(monkeypatch):
    # a set of its own, so the test does not depend on which modules are still pending
    monkeypatch.setattr(sys.modules[__name__], "PENDING", {"hapticsym.numeric", "hapticsym.checks.mutate"})
    assert _is_pending("hapticsym.numeric.kernels") and _is_pending("hapticsym.checks.mutate")
    assert not _is_pending("hapticsym.checks.verdict") and not _is_pending("hapticsym.numericx")
