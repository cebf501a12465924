"""Exact rational-function tools: the zero test, limits, real coordinates."""

from __future__ import annotations

import pytest
import sympy as sp
from hypothesis import given
from hypothesis import strategies as st

from hapticsym.checks.exact import identity_differences
from hapticsym.derivations.algebra.rational import (
    as_exact,
    is_identically_zero,
    is_rational,
    numerator,
    rational_limit,
    real_coordinates,
    require_rational,
)
from hapticsym.derivations.errors import DerivationError, NonRationalError

x, y, a = sp.symbols("x y a")
P, C, R_d = sp.symbols("P C R_d")


@pytest.mark.parametrize("method", ["flint", "symengine", "sympy"])
def test_zero_test_identities(method):
    assert is_identically_zero(1 / (1 + P * C) + P * C / (1 + P * C) - 1, method)
    assert is_identically_zero(1 / (1 + 1 / x) - x / (x + 1), method)
    assert is_identically_zero(sp.I * x / (1 + sp.I * x) + 1 / (1 + sp.I * x) - 1, method)


@pytest.mark.parametrize("method", ["flint", "symengine", "sympy"])
def test_zero_test_rejects_flipped_sign_and_swapped_symbol(method):
    assert not is_identically_zero(1 / (1 + P * C) - P * C / (1 + P * C) - 1, method)
    assert not is_identically_zero((P / (1 + P * C)) - (C / (1 + P * C)), method)


def test_zero_test_floats_are_exact():
    assert is_identically_zero(sp.Float("0.1") * x - x / 10)
    assert as_exact(sp.Float("0.1")) == sp.Rational(1, 10)


def test_zero_test_rejects_non_rational():
    with pytest.raises(NonRationalError, match="exp"):
        is_identically_zero(sp.exp(x) - 1)
    with pytest.raises(NonRationalError, match="Abs"):
        require_rational(sp.Abs(x))
    assert is_rational(sp.sqrt(2) * x)
    assert not is_rational(sp.sqrt(x))


def test_zero_denominator_is_an_error():
    with pytest.raises(DerivationError):
        numerator(x / (y - y))


_terms = st.sampled_from([x, y, a, x * y, 1 + x, 1 - y, 2 * a + 3, x - a])


@given(st.lists(_terms, min_size=2, max_size=5), st.lists(_terms, min_size=1, max_size=3))
def test_zero_test_routes_agree_on_random_rational_expressions(nums, dens):
    expr = sum(n / d for n, d in zip(nums, dens * 5))
    other = sp.together(expr)
    for method in ("flint", "symengine", "sympy"):
        assert is_identically_zero(expr - other, method)
        assert not is_identically_zero(expr - other + 1 / (1 + x**2), method)


def _decision(d, method):
    try:
        return is_identically_zero(d, method)
    except (DerivationError, NonRationalError) as exc:  # the same refusal on every route
        return type(exc).__name__


def test_zero_test_routes_agree_on_the_catalog():
    """Every identity difference of the catalog (matrix entries included): flint, symengine, sympy decide alike."""
    diffs = identity_differences()
    assert len(diffs) > 100
    decided = 0
    for key, d in diffs:
        ref = _decision(d, "sympy")
        assert _decision(d, "flint") == ref, key
        assert _decision(d, "symengine") == ref, key
        decided += ref is True
    assert decided > 80  # most printed identities hold; the errata among them do not


@pytest.mark.parametrize(("expr", "point", "value"), [
    ((a * x**2 + 1) / (x**2 + x), sp.oo, a),
    (x / (x**2 + 1), sp.oo, 0),
    (x**3 / (x + 1), sp.oo, sp.zoo),
    (1 / x, 0, sp.zoo),
    ((x**2 - 1) / (x - 1), 1, 2),
    ((1 + x) / (2 + a * x), 0, sp.Rational(1, 2)),
    (x**2 / (x**2 + x), 0, 0),
], ids=[
    "(ax^2+1)/(x^2+x)-at-oo", "x/(x^2+1)-at-oo", "x^3/(x+1)-at-oo", "1/x-at-0", "(x^2-1)/(x-1)-at-1",
    "(1+x)/(2+ax)-at-0", "x^2/(x^2+x)-at-0",
])
def test_rational_limit_known_values(expr, point, value):
    assert rational_limit(expr, x, point) == value


@given(st.lists(st.integers(-5, 5), min_size=1, max_size=4), st.lists(st.integers(-5, 5), min_size=1, max_size=4),
       st.sampled_from([0, 1, -2, sp.oo]))
def test_rational_limit_matches_sympy_limit(nc, dc, point):
    num = sum(c * x**k for k, c in enumerate(nc))
    den = sum(c * x**k for k, c in enumerate(dc))
    if den == 0 or num == 0:
        return
    expr = num / den
    ours = rational_limit(expr, x, point)
    ref = sp.limit(expr, x, point)
    if ours == sp.zoo:
        assert ref in (sp.oo, -sp.oo, sp.zoo)
    else:
        assert sp.simplify(ours - ref) == 0


def test_rational_limit_wrong_value_is_detected():
    assert rational_limit((x**2 - 1) / (x - 1), x, 1) != 1


def test_real_coordinates_of_re_and_abs():
    z = sp.Symbol("z")
    e, mapping = real_coordinates(sp.re(z) * 2 + sp.Abs(z) ** 2, [z])
    zr, zi = sp.Symbol("z_re", real=True), sp.Symbol("z_im", real=True)
    assert sp.expand(e - (2 * zr + zr**2 + zi**2)) == 0
    assert mapping[z] == zr + sp.I * zi
