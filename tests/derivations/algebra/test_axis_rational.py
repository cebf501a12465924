"""Exact rational functions (flint) and their values on the jw axis from certified roots."""

from __future__ import annotations

import math
import random

import mpmath
import numpy as np
import pytest
import sympy as sp

from hapticsym.derivations.algebra.axis_rational import AxisRational, NotRational, ratfunc_of
from hapticsym.derivations.algebra.root_functionals import phase_on_axis, rational_parts
from hapticsym.derivations.errors import DerivationError
from hapticsym.derivations.symbols import P, s

W = sp.Symbol("w", real=True)


def _random_tf(rng: random.Random) -> sp.Basic:
    """A rational function with real, complex, repeated roots, a root at 0 now and then, and a signed gain."""
    def factor():
        kind = rng.choice(["real", "pair", "zero"])
        if kind == "real":
            return s - sp.Rational(rng.randint(-40, 40), rng.randint(1, 9))
        if kind == "pair":
            a, b = sp.Rational(rng.randint(-30, 30), 7), sp.Rational(rng.randint(1, 40), 5)
            return s**2 - 2 * a * s + a**2 + b**2
        return s
    num = sp.Mul(*[factor() for _ in range(rng.randint(0, 4))])
    den = sp.Mul(*[factor() for _ in range(rng.randint(1, 4))])
    k = sp.Rational(rng.choice([-1, 1]) * rng.randint(1, 50), rng.randint(1, 20))
    return k * num / den


def _direct(g: sp.Basic):
    return sp.lambdify(W, g.subs(s, sp.I * W), "mpmath")


def test_ratfunc_reduces_and_takes_exact_limits():
    g = ratfunc_of((s + 1) * (s - 2) / ((s + 1) ** 2 * (2 * s - 4)), {})
    assert sp.simplify(g.as_expr() - 1 / (2 * (s + 1))) == 0
    assert g.den.leading_coefficient() == 1
    assert ratfunc_of((3 * s**2 + 1) / (6 * s**2 - s), {}).limit_at_infinity() == sp.Rational(1, 2)
    assert ratfunc_of(s**2 / (s + 1), {}).limit_at_infinity() is None
    h = ratfunc_of(P / (1 + P), {P: ratfunc_of(1 / (s * (s + 1)), {})})
    assert sp.simplify(h.as_expr() - 1 / (s**2 + s + 1)) == 0
    nested = ratfunc_of(s * (P - sp.Limit(P, s, sp.oo)), {P: ratfunc_of((2 * s + 3) / (s + 1), {})})
    assert nested.limit_at_infinity() == 1


def test_ratfunc_rejects_what_is_not_rational():
    with pytest.raises(NotRational, match="not a rational function"):
        ratfunc_of(sp.pi * s, {})
    with pytest.raises(NotRational):
        ratfunc_of(sp.sqrt(s + 1), {})
    with pytest.raises(DerivationError, match="has no value"):
        ratfunc_of(P * s, {})
    with pytest.raises(ZeroDivisionError):
        ratfunc_of(1 / (P - s), {P: ratfunc_of(s, {})})
    with pytest.raises(DerivationError, match="zero function"):
        AxisRational(ratfunc_of(sp.Integer(0), {}))


@pytest.mark.parametrize("seed", range(12))
def test_values_on_the_axis_match_direct_evaluation(seed):
    """log|G|, arg G and G at float64 and at 40 digits match G(jw) evaluated directly at 60 digits."""
    rng = random.Random(seed)
    g = _random_tf(rng)
    a = AxisRational(ratfunc_of(g, {}))
    direct = _direct(g)
    num, den = rational_parts(g)
    ref_phase = phase_on_axis(num, den, "mp")
    for w in [10.0 ** rng.uniform(-3, 6) for _ in range(8)]:
        with mpmath.workdps(60):
            exact = direct(mpmath.mpf(w))
            if exact == 0 or not mpmath.isfinite(abs(exact)):
                continue
            la, ph = mpmath.log(abs(exact)), ref_phase(mpmath.mpf(w))
        assert a.logabs(w) == pytest.approx(float(la), rel=1e-10, abs=1e-10)
        assert a.phase(w) == pytest.approx(float(ph), abs=1e-10)
        assert abs(a.value(w) - complex(exact)) <= 1e-9 * abs(complex(exact))
        with mpmath.workdps(40):
            assert abs(a.logabs_mp(mpmath.mpf(w)) - la) < mpmath.mpf(10) ** -30 * (1 + abs(la))
            assert abs(a.phase_mp(mpmath.mpf(w)) - ph) < mpmath.mpf(10) ** -30
        grid = np.array([w, 2 * w])
        assert a.logabs_array(grid)[0] == pytest.approx(a.logabs(w), rel=1e-14, abs=1e-14)
        assert a.phase_array(grid)[0] == pytest.approx(a.phase(w), abs=1e-13)


def test_log_modulus_keeps_its_digits_where_g_tends_to_one():
    """At w = 1e7, log|1 + 1/(s + 1)^2| is about -1e-14: float64 keeps its relative accuracy (no log(1 + small))."""
    g = 1 + 1 / (s + 1) ** 2
    a = AxisRational(ratfunc_of(g, {}))
    with mpmath.workdps(50):
        exact = float(mpmath.log(abs(_direct(g)(mpmath.mpf(10) ** 7))))
    assert exact != 0 and a.logabs(1e7) == pytest.approx(exact, rel=1e-9)
    naive = math.log(abs(complex(g.subs(s, 1e7j))))
    assert abs(naive - exact) > 1e-6 * abs(exact)  # the cancellation the roots avoid


def test_a_root_at_zero_gives_infinite_log_at_zero():
    a = AxisRational(ratfunc_of(s / (s + 1), {}))
    assert a.logabs(0.0) == -math.inf and a.value(0.0) == 0
    b = AxisRational(ratfunc_of((s + 1) / s, {}))
    assert b.logabs(0.0) == math.inf
    assert a.phase(1.0) == pytest.approx(math.pi / 2 - math.pi / 4)
