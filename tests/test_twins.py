"""One spelling: every symbolic function with a numeric twin takes the same parameters, in the same order.

A twin is a function of the front module :mod:`hapticsym.numeric` whose name is also a function of
:mod:`hapticsym.derivations` or of :mod:`hapticsym.derivations.models.teleoperation` (the exact
closed-loop maps of Chapters 5-6): the exact expression and its evaluation on frequency-response
arrays.  The table below names every pair; a new twin must be added to it (the discovery test fails
otherwise), and a renamed or reordered parameter on one side fails the signature test.
"""

from __future__ import annotations

import inspect

import pytest

import hapticsym.derivations
import hapticsym.numeric
from hapticsym.derivations.models import haptic, teleoperation

#: (symbolic, numeric) twins: Chapters 2-3 (haptic rendering) and 5-6 (teleoperation)
TWINS = [
    (haptic.rendered_environment, hapticsym.numeric.rendered_environment),
    (haptic.distortion, hapticsym.numeric.distortion),
    (haptic.open_loop_distortion, hapticsym.numeric.open_loop_distortion),
    (haptic.sensitivity, hapticsym.numeric.sensitivity),
    (haptic.complementary_sensitivity, hapticsym.numeric.complementary_sensitivity),
    (haptic.tradeoff_severity, hapticsym.numeric.tradeoff_severity),
    (teleoperation.free_free, hapticsym.numeric.free_free),
    (teleoperation.output_sensitivity, hapticsym.numeric.output_sensitivity),
    (teleoperation.transparency, hapticsym.numeric.transparency),
    (teleoperation.tracking, hapticsym.numeric.tracking),
    (teleoperation.theta_star, hapticsym.numeric.theta_star),
]


def _functions(module: object) -> dict[str, object]:
    """The public functions of ``module`` by name (its ``__all__``)."""
    return {name: getattr(module, name) for name in module.__all__ if inspect.isfunction(getattr(module, name))}


def _parameters(fn: object) -> list[tuple[str, object, object]]:
    """``(name, kind, default)`` of every parameter, in order; the numeric 2x2 kernels' keyword-only ``layout``
    (how an array holds the matrix, which a sympy Matrix does not need) is left out."""
    return [(p.name, p.kind, p.default) for p in inspect.signature(fn).parameters.values()
            if not (p.name == "layout" and p.kind is p.KEYWORD_ONLY)]


def test_the_table_lists_every_twin():
    symbolic = {**_functions(hapticsym.derivations), **_functions(teleoperation)}
    numeric = _functions(hapticsym.numeric)
    discovered = {name for name in symbolic if name in numeric}
    assert {sym.__name__ for sym, _ in TWINS} == discovered
    for sym, num in TWINS:
        assert sym is symbolic[sym.__name__] and num is numeric[sym.__name__]
        assert sym.__module__.startswith("hapticsym.derivations") and num.__module__.startswith("hapticsym.numeric")


@pytest.mark.parametrize(("symbolic", "numeric"), TWINS, ids=[sym.__name__ for sym, _ in TWINS])
def test_twins_take_the_same_parameters_in_the_same_order(symbolic, numeric):
    assert _parameters(symbolic) == _parameters(numeric)


def test_a_renamed_parameter_is_caught():
    """The comparison sees names, order and defaults (a test that could not fail would prove nothing)."""

    def renamed(P, C_):
        return None

    def swapped(C, P):
        return None

    def other_default(T_m, T_s, P_e, B, A=2):
        return None

    base = _parameters(hapticsym.numeric.sensitivity)
    assert _parameters(renamed) != base and _parameters(swapped) != base
    assert _parameters(other_default) != _parameters(hapticsym.numeric.transparency)
