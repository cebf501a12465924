"""The FLINT routes decide as the sympy reference routes do: the zero test and certified positive roots."""

from __future__ import annotations

import mpmath
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from hapticsym.derivations.algebra.flint_backend import flint_is_zero, flint_positive_roots, fmpz_poly_of
from hapticsym.derivations.algebra.rational import is_identically_zero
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
