"""Exact Hurwitz test by the Routh array, against numeric roots."""

from __future__ import annotations

from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from hapticsym.derivations.algebra.polynomials import is_hurwitz, routh_first_column
from hapticsym.derivations.errors import InvalidArgument


@pytest.mark.parametrize(("coeffs", "expected"), [
    ([1], True), ([1, 1], True), ([1, -1], False), ([1, 0], False),
    ([1, 3, 2], True), ([1, 0, 1], False), ([1, 1, -2], False),
    ([1, 6, 11, 6], True), ([1, 1, 1, 1], False), ([1, 2, 3, 4, 5], False),
    ([2, 5, 5, 2], True), ([-1, -3, -2], True),
], ids=[
    "1", "s+1", "s-1", "s", "s^2+3s+2", "s^2+1", "s^2+s-2", "s^3+6s^2+11s+6", "s^3+s^2+s+1", "s^4+2s^3+3s^2+4s+5",
    "2s^3+5s^2+5s+2", "-s^2-3s-2",
])
def test_is_hurwitz_known(coeffs, expected):
    assert is_hurwitz(coeffs) is expected


def test_zero_polynomial_rejected():
    with pytest.raises(InvalidArgument):
        routh_first_column([0, 0])


@given(st.lists(st.integers(-20, 20), min_size=2, max_size=7).filter(lambda c: c[0] != 0))
def test_is_hurwitz_agrees_with_roots(coeffs):
    roots = np.roots([float(c) for c in coeffs])
    margin = min(abs(r.real) for r in roots)
    if margin < 1e-6:  # numerically on the axis: the exact answer is False, numpy cannot tell
        return
    assert is_hurwitz(coeffs) == bool(all(r.real < 0 for r in roots))


def test_exact_on_axis_roots():
    # (s^2 + 1)(s + 1): roots on the axis, exactly not Hurwitz
    assert not is_hurwitz([1, 1, 1, 1])
    assert is_hurwitz([Fraction(1), Fraction(1, 1000), Fraction(1)])
