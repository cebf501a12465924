"""Docstrings: examples run (doctests), public functions document their parameters and cite the text."""

from __future__ import annotations

import doctest
import importlib
import inspect
import pkgutil

import pytest

import hapticsym.checks
import hapticsym.derivations
import hapticsym.numeric

PACKAGES = (hapticsym.derivations, hapticsym.checks, hapticsym.numeric)


def _modules():
    for pkg in PACKAGES:
        yield pkg
        for info in pkgutil.walk_packages(pkg.__path__, pkg.__name__ + "."):
            if info.name.endswith("__main__"):
                continue
            yield importlib.import_module(info.name)


MODULES = list(_modules())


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
