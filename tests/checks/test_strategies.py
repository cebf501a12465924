"""The strategy module: classes are exact, zero bytes decode to the simplest plant."""

from __future__ import annotations

import mpmath
import sympy as sp
from hypothesis import given

from hapticsym.checks.strategies import ByteSource, build_transfer_function, cases, transfer_functions
from hapticsym.derivations.validation import relative_degree


def _degree(c):
    return len(c) - 1


@given(transfer_functions(stable=True, minimum_phase=True))
def test_stable_minimum_phase(tf):
    assert all(p.real < 0 for p in tf.poles)
    assert all(z.real < 0 for z in tf.zeros)


@given(transfer_functions(unstable=True, nonminimum_phase=True))
def test_unstable_nonminimum_phase(tf):
    assert any(p.real > 0 for p in tf.poles)
    assert any(z.real > 0 for z in tf.zeros)


@given(transfer_functions(strictly_proper=True))
def test_strictly_proper(tf):
    assert _degree(tf.num) < _degree(tf.den)


@given(transfer_functions(relative_degree=2))
def test_relative_degree(tf):
    assert relative_degree(tf.to_sympy()) == 2


@given(transfer_functions())
def test_evaluation_matches_sympy(tf):
    s = sp.Symbol("s")
    with mpmath.workdps(30):
        x = mpmath.mpc("0.37", "1.21")
        try:
            got = tf(x)
        except ZeroDivisionError:
            return
        ref = sp.N(tf.to_sympy(s).subs(s, sp.Rational("0.37") + sp.I * sp.Rational("1.21")), 40)
        ref = mpmath.mpc(str(sp.re(ref)), str(sp.im(ref)))
        assert abs(got - ref) <= mpmath.mpf(10) ** -20 * (1 + abs(ref))


def test_zero_bytes_decode_to_the_simplest_plant():
    assert str(build_transfer_function(ByteSource(b""))) == "1"
    assert str(build_transfer_function(ByteSource(b"\0" * 40), stable=True)) == "1"
    tf = build_transfer_function(ByteSource(b"\x01"))
    assert _degree(tf.den) == 1


@given(cases((("tf", None), ("frequency",), ("slack",)), 3))
def test_cases_batches(batch):
    assert len(batch) == 3
    for _tf, w, sl in batch:
        assert 1e-3 <= w <= 1e3
        assert 0 <= sl <= 2
