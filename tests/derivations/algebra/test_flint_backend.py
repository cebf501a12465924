"""The FLINT routes decide as the sympy reference routes do: the zero test and certified positive roots."""

from __future__ import annotations

import mpmath
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from hapticsym.derivations.algebra.flint_backend import (
    flint_cancel,
    flint_complex_roots,
    flint_is_zero,
    flint_positive_roots,
    fmpz_poly_of,
)
from hapticsym.derivations.algebra.rational import cancel, is_identically_zero
from hapticsym.derivations.algebra.roots import DPS, certified_positive_roots
from hapticsym.derivations.errors import DerivationError

x, y, a = sp.symbols("x y a")

_terms = st.sampled_from([x, y, a, x * y, 1 + x, 1 - y, 2 * a + 3, x - a, sp.I * x + 1, x**2 + sp.I * y])


@given(st.lists(_terms, min_size=2, max_size=5), st.lists(_terms, min_size=1, max_size=3), st.integers(-3, 3))
def test_flint_zero_test_agrees_with_sympy_on_random_rational_expressions(nums, dens, k):
    expr = sum(n / d for n, d in zip(nums, dens * 5))
    other = sp.together(expr)
    assert flint_is_zero(expr - other) is True
    wrong = expr - other + sp.Integer(k) / (1 + x**2) + sp.I * (k % 2) * y
    assert flint_is_zero(wrong) is is_identically_zero(wrong, "sympy")


def test_flint_zero_test_reduces_i_squared():
    assert flint_is_zero(sp.Mul(sp.I, sp.I, x, evaluate=False) + x)
    assert flint_is_zero((x + sp.I) * (x - sp.I) - x**2 - 1)
    assert not flint_is_zero((x + sp.I) ** 3 - x**3)


def test_flint_zero_test_leaves_radicals_to_the_other_routes():
    assert flint_is_zero(sp.sqrt(2) * x - sp.sqrt(2) * x + sp.sqrt(3) * y) is None
    assert is_identically_zero(sp.sqrt(2) / (1 + x) - sp.sqrt(2) * (1 + x) ** -1, "flint")


def test_flint_zero_test_undefined_expression_is_an_error():
    # the denominator vanishes only modulo i^2 + 1
    with pytest.raises(DerivationError, match="identically zero"):
        flint_is_zero(x / ((x + sp.I) * (x - sp.I) - x**2 - 1))


def test_unknown_zero_test_route_is_rejected():
    from hapticsym.derivations.errors import InvalidValue

    with pytest.raises(InvalidValue, match="'cas'"):
        is_identically_zero(x - x + y, "cas")


def test_fmpz_poly_clears_denominators_and_rejects_irrational_coefficients():
    assert fmpz_poly_of(sp.Poly(x**2 / 6 - sp.Rational(1, 4), x)).coeffs() == [-3, 0, 2]
    with pytest.raises(DerivationError, match="not rational"):
        fmpz_poly_of(sp.Poly(x - sp.pi, x))


@settings(max_examples=40)
@given(st.lists(st.fractions(min_value=-20, max_value=20, max_denominator=50), min_size=1, max_size=7),
       st.integers(0, 3), st.integers(1, 3))
def test_flint_roots_agree_with_the_reference_route_and_exact_isolation(roots, n_complex, mult):
    from hapticsym.derivations.algebra.roots import X

    poly = sp.Poly(sp.prod([X - sp.Rational(r.numerator, r.denominator) for r in roots]) ** mult
                   * sp.prod([X**2 + k + 1 for k in range(n_complex)]), X)
    sqf = poly.sqf_part()
    exact = sorted(float((lo + hi) / 2) for (lo, hi), _ in sqf.intervals(eps=sp.Rational(1, 10**12)) if lo + hi > 0)
    got = flint_positive_roots(poly, DPS)  # multiple roots are counted once
    ref = certified_positive_roots(sqf, "mpmath")
    assert got is not None and ref is not None
    assert len(got) == len(ref) == len(exact)
    assert all(abs(g - r) <= mpmath.mpf(10) ** -70 * (1 + abs(r)) for g, r in zip(got, ref))


def test_flint_roots_separate_a_cluster_the_reference_route_cannot():
    from hapticsym.derivations.algebra.roots import X

    poly = sp.Poly((X - 3) * (X - 3 - sp.Rational(1, 10**40)) * (X + 1), X)
    assert certified_positive_roots(poly, "mpmath") is None
    got = certified_positive_roots(poly, "flint")
    assert got is not None and len(got) == 2
    assert abs(got[1] - got[0] - mpmath.mpf(10) ** -40) < mpmath.mpf(10) ** -70


def test_unknown_root_route_is_rejected():
    from hapticsym.derivations.algebra.roots import X
    from hapticsym.derivations.errors import InvalidValue

    with pytest.raises(InvalidValue, match="'numpy'"):
        certified_positive_roots(sp.Poly(X - 1, X), "numpy")


# names chosen so that sympy's generator order (a..z first, then by name) differs from the alphabetical one
_cs, _ck, _cb, _c2, _c10, _cz = sp.symbols("s K_m b x_2 x_10 Z")
_cancel_terms = st.sampled_from([_cs, _ck, _cb, _c2, _c10, _cz, 1 + _cs, 2 * _ck - 3, sp.Rational(1, 3) * _cb,
                                 _c2 - _c10, _cz**2 + 1, -_cs * _cz + sp.Rational(5, 2)])


@settings(max_examples=150, deadline=None)
@given(st.lists(_cancel_terms, min_size=1, max_size=4), st.lists(_cancel_terms, min_size=1, max_size=3),
       st.lists(_cancel_terms, min_size=0, max_size=2), st.integers(-2, 2))
def test_flint_cancel_is_the_very_expression_sympy_cancel_gives(nums, dens, common, k):
    factor = sp.Mul(*common) if common else sp.Integer(1)
    expr = sum(n * factor / (d * factor) for n, d in zip(nums, dens * 4)) + sp.Integer(k) / (3 + _cs**2)
    expr = -expr if k < 0 else expr
    got, want = flint_cancel(expr), sp.cancel(expr)
    if got is None:  # only a number (the sum evaluated to one) is left to sympy
        assert not expr.free_symbols
        return
    assert got == want
    assert sp.srepr(got) == sp.srepr(want) and sp.latex(got) == sp.latex(want)
    assert cancel(sp.Mul(expr, 1 / factor, factor, evaluate=False), together=True) == sp.cancel(sp.together(expr))


def test_flint_cancel_fixes_the_sign_and_the_contents():
    x_, y_ = sp.symbols("x y")
    e = (4 * x_**2 - 4 * y_**2) / (-6 * x_ + 6 * y_)
    assert flint_cancel(e) == sp.cancel(e) == (-2 * x_ - 2 * y_) / 3
    assert flint_cancel((x_ / 2 + y_ / 3) / (x_ / 4)) == sp.cancel((x_ / 2 + y_ / 3) / (x_ / 4))
    assert flint_cancel(1 / (y_ + 1) - y_ / (y_**2 + y_)) == sp.cancel(1 / (y_ + 1) - y_ / (y_**2 + y_)) == 0


def test_flint_cancel_leaves_what_it_does_not_represent_to_sympy():
    x_ = sp.Symbol("x")
    same_name = [sp.Symbol("x"), sp.Symbol("x", positive=True)]
    for e in (sp.sqrt(2) * x_, sp.I * x_ + 1, 0.5 * x_, sp.exp(x_) / x_, sp.Integer(3) / 4, sp.Matrix([x_]),
              same_name[0] / same_name[1]):
        assert flint_cancel(e) is None
    assert cancel(sp.sqrt(2) * (x_**2 - 1) / (x_ + 1)) == sp.cancel(sp.sqrt(2) * (x_**2 - 1) / (x_ + 1))
    assert cancel(sp.Integer(6) / 4) == sp.Rational(3, 2)


@given(st.lists(st.fractions(min_value=-5, max_value=5, max_denominator=7), min_size=1, max_size=6, unique=True),
       st.lists(st.tuples(st.integers(-3, 3), st.integers(1, 4)), min_size=0, max_size=2, unique=True))
def test_flint_complex_roots_are_the_roots_mpmath_finds(reals, pairs):
    poly = sp.Poly(sp.Mul(*[x - sp.Rational(r.numerator, r.denominator) for r in reals])
                   * sp.Mul(*[(x - re) ** 2 + im**2 for re, im in pairs]), x)
    roots = flint_complex_roots(poly, 40)
    with mpmath.workdps(40):
        ref = mpmath.polyroots([mpmath.mpf(c.p) / c.q for c in poly.all_coeffs()], maxsteps=500, extraprec=200)
        assert len(roots) == len(ref) == poly.degree()
        for r in ref:
            assert min(abs(r - z) for z in roots) <= mpmath.mpf(10) ** -35 * (1 + abs(r))
