"""Public haptic-rendering functions on user plants, and their bad-input errors."""

from __future__ import annotations

import control
import pytest
import sympy as sp

from hapticsym.derivations import (
    cancellation_controller,
    complementary_sensitivity,
    distortion,
    from_control,
    generalized_plant_haptic,
    open_loop_distortion,
    rendered_environment,
    sensitivity,
    tradeoff_severity,
)
from hapticsym.derivations.errors import (
    HapticsymError,
    ImproperControllerWarning,
    InvalidArgument,
    NonRationalError,
    WrongSymbolError,
)

s = sp.Symbol("s")
P = 1550 / (s**2 + sp.Rational(775, 1000) * s)
R_d = 474 / (s**2 + sp.Rational(503, 100) * s + 158)


def test_closed_loop_functions():
    C = 3 + s / 10
    R = rendered_environment(P, C)
    assert sp.simplify(R - P / (1 + P * C)) == 0
    assert sp.simplify(sensitivity(P, C) + complementary_sensitivity(P, C) - 1) == 0
    assert sp.simplify(distortion(P, C, R_d) - (R - R_d) / R_d) == 0
    assert sp.simplify(open_loop_distortion(P, R_d) - (P - R_d) / R_d) == 0


def test_tradeoff_severity_of_example_3_3_1():
    assert sp.simplify(tradeoff_severity(1 / s**2, 1) - 1 / (1 - s**2)) == 0
    g = tradeoff_severity(1 / s**2, 1 / (s**2 + sp.Rational(1, 10) * s + 1))
    assert sp.simplify(g - (s**2 + s / 10 + 1) / (s / 10 + 1)) == 0


def test_cancellation_controller_renders_r_d_exactly():
    with pytest.warns(ImproperControllerWarning, match="relative degree -2"):   # P, R_d of relative degree 2
        C = cancellation_controller(P, R_d)
    assert sp.simplify(distortion(P, C, R_d)) == 0
    assert sp.simplify(C - (1 / R_d - 1 / P)) == 0


def test_generalized_plant_haptic():
    G = generalized_plant_haptic(1 / s**2, 1)
    assert sp.simplify(G[0, 0] - (1 / s**2 - 1)) == 0


def test_python_control_transfer_functions_are_accepted():
    Pc = control.tf([1550], [1, 0.775, 0])
    Cc = control.tf([1, 30], [1])
    R = rendered_environment(Pc, Cc)                       # python-control in, python-control out
    assert isinstance(R, control.TransferFunction)
    expected = rendered_environment(1550 / (s**2 + sp.Rational(31, 40) * s), s + 30)   # 0.775 read as 31/40
    assert sp.cancel(from_control(R) - expected) == 0


@pytest.mark.parametrize(("args", "error", "message"), [
    ((sp.exp(-s) / s, 1), NonRationalError, "exp"),
    ((1 / sp.Symbol("z"), 1), WrongSymbolError, "z"),
    (("1/(s", 1), InvalidArgument, "cannot be read"),
    ((None, 1), InvalidArgument, "None"),
    ((1 / s, sp.Matrix([1])), InvalidArgument, "scalar"),
], ids=[
    "P-delay-exp(-s)", "P-in-z-not-s", "P-unparsable-string", "P-None", "C-matrix-not-scalar",
])
def test_bad_input_table(args, error, message):
    with pytest.raises(error, match=message):
        tradeoff_severity(*args)


def test_undefined_result_is_an_error():
    with pytest.raises(HapticsymError, match="undefined"):
        distortion(1 / s, 1, s - s)
