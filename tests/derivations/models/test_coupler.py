"""The virtual coupler: H <-> V maps, the cancellation coupler procedure, conversions."""

from __future__ import annotations

import control
import pytest
import sympy as sp
from hypothesis import given, settings

from hapticsym.checks.strategies import cases
from hapticsym.derivations.errors import (
    HypothesisViolation,
    ImproperTransferFunctionError,
    InvalidArgument,
    NonRationalError,
)
from hapticsym.derivations.models import coupler
from hapticsym.derivations.models.coupler import (
    cancellation_coupler,
    coupler_from_hybrid,
    from_control,
    hybrid_from_coupler,
    spring_damper_coupler,
    to_control,
)

s = sp.Symbol("s")
P = 1550 / (s**2 + sp.Rational(31, 40) * s)


def test_spring_damper_hybrid_is_4_20():
    F = sp.Symbol("F")
    V = sp.Matrix([[-F, F], [F, -F]])
    H = hybrid_from_coupler(V, 1 / (s + 1), parameters=(F,))
    Pv = 1 / (s + 1)
    expected = sp.Matrix([[Pv / (1 + Pv * F), Pv * F / (1 + Pv * F)], [Pv * F / (1 + Pv * F), -F / (1 + Pv * F)]])
    # F is a free parameter here, so the map is exercised symbolically
    assert (H - expected).applyfunc(sp.simplify) == sp.zeros(2, 2)


# slow (deselected by default); the faster equivalent in the default run: the round trip H <-> V of every
# spring-damper coupler, symbolically (test_symbolic_parameters_round_trip_and_are_required_by_name), and
# V -> H of a general coupler (test_cancellation_coupler_of_section_4_4)
@pytest.mark.slow
@settings(max_examples=15)
@given(cases(tuple(("tf", None) for _ in range(5)), 1))
def test_round_trip_on_random_plants(batch):
    (p, v11, v12, v21, v22), = batch
    Pv = p.to_sympy()
    V = sp.Matrix([[v11.to_sympy(), v12.to_sympy()], [v21.to_sympy(), v22.to_sympy()]])
    try:
        H = hybrid_from_coupler(V, Pv)
    except HypothesisViolation as exc:  # a singular loop 1 - V11 P = 0 is a legitimate refusal
        assert sp.cancel(1 - V[0, 0] * Pv) == 0 and "not well posed" in str(exc)
        return
    if sp.cancel(H[0, 0]) == 0:
        return
    back = coupler_from_hybrid(H, Pv)
    assert (back - V).applyfunc(lambda e: sp.cancel(sp.together(e))) == sp.zeros(2, 2)


def test_cancellation_coupler_of_section_4_4():
    tau = 1 / (2 * sp.pi * 185)
    F = (sp.Rational(203, 1000) * s + sp.Rational(171, 10)) / (tau * s + 1)
    Hc = (808500 * s + 127000000) / (s**3 + 1608 * s**2 + 808500 * s + 127000000)
    cc = cancellation_coupler(P, V11=-F, H12=Hc, H21=Hc)   # named as the hybrid entries of coupler_distortion
    assert sp.simplify(cc.H[1, 1]) == 0
    assert list(cc.relative_degrees) == ["P", "V11", "H12", "H21", "V12", "V21", "V22"]
    assert cc.relative_degrees["P"] == 2 and cc.relative_degrees["H12"] == 2
    assert cc.relative_degrees["V12"] >= 0 and cc.relative_degrees["V22"] >= 0
    assert sp.simplify(hybrid_from_coupler(cc.V, P)[1, 1]) == 0
    assert len(cc.checks) == 4


@pytest.mark.parametrize(("args", "error", "message"), [
    pytest.param((s / (s + 1), -10, 1 / (s + 1), 1 / (s + 1)), ImproperTransferFunctionError, "strictly proper",
                 id="P-biproper"),
    pytest.param((1 / (s**2 + s), s**2, 1 / (s + 1)**2, 1 / (s + 1)**2), ImproperTransferFunctionError, "V11",
                 id="V11-improper"),
    pytest.param((1 / (s**2 + s), 10, 1 / (s + 1)**2, 1 / (s + 1)**2), HypothesisViolation, "does not stabilize",
                 id="V11-destabilizing"),
    pytest.param((1 / (s**2 + s), -(10 * s + 40) / (s / 100 + 1), 1 / (s + 1), 1 / (s + 1)), HypothesisViolation,
                 "H12 = .* has relative degree 1, less than that of P", id="H12-relative-degree-1"),
    pytest.param((1 / (s**2 + s), -(10 * s + 40) / (s / 100 + 1), 1 / (s - 1)**2, 1 / (s + 1)**2),
                 HypothesisViolation, "H12 = .* is not stable", id="H12-unstable"),
    pytest.param((sp.exp(-s) / s, -1, 1, 1), NonRationalError, "exp", id="P-delay"),
])
def test_cancellation_coupler_bad_input(args, error, message):
    with pytest.raises(error, match=message):
        cancellation_coupler(*args)


def test_singular_and_misshapen_inputs():
    with pytest.raises(HypothesisViolation, match="H11"):
        coupler_from_hybrid([[0, 1], [1, 0]], P)
    with pytest.raises(InvalidArgument, match="2x2"):
        hybrid_from_coupler([[1, 2, 3]], P)
    with pytest.raises(InvalidArgument):
        hybrid_from_coupler(5, P)


def test_spring_damper_coupler_is_4_19():
    k, b, tau = sp.symbols("k b tau", positive=True)
    V = spring_damper_coupler(k, b, tau)
    F = (b * s + k) / (tau * s + 1)
    assert (V - sp.Matrix([[-F, F], [F, -F]])).applyfunc(sp.simplify) == sp.zeros(2, 2)


def test_control_conversions_round_trip_exactly():
    G = (3 * s + 1) / (s**2 + sp.Rational(1, 4) * s + 2)
    tf = to_control(G)
    assert isinstance(tf, control.TransferFunction)
    assert sp.simplify(from_control(tf) - G) == 0
    assert from_control(control.tf([1, 0.5], [1, 2, 0])) == (s + sp.Rational(1, 2)) / (s**2 + 2 * s)


def test_symbolic_parameters_round_trip_and_are_required_by_name():
    from hapticsym.derivations.errors import WrongSymbolError

    V = coupler.spring_damper_coupler(coupler.k, coupler.b, coupler.tau)
    params = (coupler.k, coupler.b, coupler.tau)
    H = coupler.hybrid_from_coupler(V, 1 / s**2, parameters=params)
    Fs = (coupler.b * s + coupler.k) / (coupler.tau * s + 1)
    assert sp.cancel(H[0, 0] - 1 / (s**2 + Fs)) == 0  # (4.20): P/(1 + P F)
    assert (coupler.coupler_from_hybrid(H, 1 / s**2, parameters=params) - V).applyfunc(sp.cancel) == sp.zeros(2, 2)
    with pytest.raises(WrongSymbolError, match=r"V11 = .*depends on"):
        coupler.hybrid_from_coupler(V, 1 / s**2)


def test_the_models_name_their_arguments_without_importing_python_control():
    """TransferFunctionLike is a string alias: importing the exact models imports no python-control."""
    import subprocess
    import sys

    code = ("import sys; import hapticsym.derivations.models.coupler, hapticsym.derivations.models.teleoperation; "
            "from hapticsym.derivations.validation import TransferFunctionLike, TransferMatrixLike; "
            "print('control' in sys.modules, type(TransferFunctionLike).__name__, type(TransferMatrixLike).__name__)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.split() == ["False", "str", "str"]
