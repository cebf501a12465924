"""The rational loops of freqresp: the fused numba loop, the careful blocked loop and the numpy chunks agree.

The fused loop (coefficients padded to one length, one vectorized pass) is used up to
``FUSED_MAX`` coefficients per part; the careful loop above that and wherever ``|D(jw)|^2`` leaves
the float range.  Every path is compared with direct evaluation in 50 digits and with python-control
to relative 1e-12.
"""

from __future__ import annotations

import control as ct
import mpmath
import numpy as np
import pytest
import sympy as sp

from hapticsym.derivations.errors import NumericalError, PoleOnAxisWarning
from hapticsym.derivations.examples.section_4_4 import F44, P44, RD1
from hapticsym.numeric import distortion, freqresp, use_backend
from hapticsym.numeric._horner import evaluate_rational, split_even_odd
from hapticsym.numeric._horner_numba import FUSED_MAX, fused_loop, rational_loop

W = np.logspace(-6, 7, 997)


def _mp_response(num, den, w):
    """``N(jw)/D(jw)`` in 50 digits from the float coefficients (the reference of every path)."""
    with mpmath.workdps(50):
        out = []
        for x in w:
            z = mpmath.mpc(0, mpmath.mpf(float(x)))
            out.append(complex(mpmath.polyval([mpmath.mpf(float(c)) for c in num], z)
                               / mpmath.polyval([mpmath.mpf(float(c)) for c in den], z)))
    return np.array(out)


def _random_pair(rng, deg_num, deg_den):
    """A stable-looking rational function: coefficients of both signs spread over decades."""
    num = rng.uniform(0.5, 2.0, deg_num + 1) * 10.0 ** rng.integers(-3, 4, deg_num + 1)
    den = rng.uniform(0.5, 2.0, deg_den + 1) * 10.0 ** rng.integers(-3, 4, deg_den + 1)
    num[rng.random(num.size) < 0.3] *= -1
    return num, den


def _padded(num, den):
    """The four parts as tuples of one length, leading zeros added (the fused loop's arguments)."""
    parts = [*split_even_odd(num), *split_even_odd(den)]
    size = max(c.size for c in parts)
    return [(0.0,) * (size - c.size) + tuple(c.tolist()) for c in parts]


def _rel(got, ref):
    return float(np.max(np.abs(got - ref) / np.abs(ref)))


@pytest.mark.parametrize("degree", [0, 1, 2, 3, 5, 8, 15, 4 * FUSED_MAX + 3])
def test_every_path_matches_50_digits_and_the_paths_agree(degree):
    """Orders below and above the fused loop's limit: numba (fused or careful) and numpy to 1e-12."""
    rng = np.random.default_rng(degree)
    num, den = _random_pair(rng, max(0, degree - 1), degree)
    w = np.logspace(-1, 1, 301)          # a band where the high orders stay in range
    ref = _mp_response(num, den, w)
    got = {}
    for backend in ("numba", "numpy"):
        with use_backend(backend):
            got[backend] = freqresp((num, den), w)
        assert _rel(got[backend], ref) <= 1e-12, backend
    np.testing.assert_allclose(got["numba"], got["numpy"], rtol=1e-13)


def test_fused_and_careful_loops_give_the_same_values_where_both_apply():
    num, den = np.array([2.0, -1.0, 3.0]), np.array([1.0, 0.4, 5.0, 2.0])
    (ne, no), (de, do) = split_even_odd(num), split_even_odd(den)
    padded = _padded(num, den)
    fused, careful = np.empty(W.size, complex), np.empty(W.size, complex)
    assert fused_loop(*padded, W, fused) == 0
    assert rational_loop(ne, no, de, do, W, careful) == (0, 0, 0)
    np.testing.assert_allclose(fused, careful, rtol=1e-15)
    np.testing.assert_allclose(fused, ct.tf(num, den)(1j * W), rtol=1e-12)


def test_fused_loop_reports_the_points_it_cannot_trust():
    """A pole (|D|^2 = 0), an overflow of |D|^2 and a NaN frequency are counted: the caller redoes them."""
    out = np.empty(4, complex)
    padded = _padded(np.array([1.0]), np.array([1.0, 0.0, 4.0]))
    assert fused_loop(*padded, np.array([1.0, 2.0, 1e160, np.nan]), out) == 3
    assert fused_loop(*padded, np.array([1.0, 3.0]), out[:2]) == 0
    np.testing.assert_allclose(out[:2], [1 / 3, -0.2])


@pytest.mark.parametrize("backend", ["numba", "numpy"])
def test_points_out_of_range_are_redone_carefully(backend):
    """|D|^2 overflows at 1e100 rad/s though D does not: Smith's algorithm gives the value, no error."""
    with use_backend(backend):
        got = freqresp(([1.0], [1.0, 1.0, 1.0]), [1e100, 1e160, 1.0])
        np.testing.assert_allclose(got[0], -1e-200 - 1e-300j, rtol=1e-12)
        assert got[1] == 0 and got[2] == -1j
        with pytest.raises(NumericalError, match=r"w = 1e\+160"):
            freqresp(([1.0, 0.0, 0.0], [1.0, 2.0, 3.0]), [1.0, 1e160])
        with pytest.warns(PoleOnAxisWarning, match=r"w = 2 rad/s"):
            assert np.isinf(freqresp(([1.0], [1.0, 0.0, 4.0]), np.linspace(0.5, 3.5, 7))[3])


@pytest.mark.parametrize("backend", ["numba", "numpy"])
def test_numpy_chunks_cover_long_arrays_and_shapes(backend):
    """More points than one chunk of the numpy path, odd length, a 2-D grid: the same values."""
    w = np.logspace(-3, 4, 70_001)
    num, den = np.array([3.0, 1.0]), np.array([1.0, 0.2, 9.0])
    ref = ct.tf(num, den)(1j * w)
    with use_backend(backend):
        got = freqresp((num, den), w)
        grid = freqresp((num, den), w[:70_000].reshape(7, 10_000))
    assert _rel(got, ref) <= 1e-12
    np.testing.assert_array_equal(grid.ravel(), got[:70_000])
    out = np.empty(w.size, complex)
    (ne, no), (de, do) = split_even_odd(num), split_even_odd(den)
    with use_backend(backend):
        evaluate_rational((ne, no), (de, do), w, out=out)
    np.testing.assert_array_equal(out, got)


@pytest.mark.parametrize("backend", ["numba", "numpy"])
def test_user_route_of_section_44_agrees_with_python_control_feedback(backend):
    """``distortion(freqresp(P), freqresp(C), freqresp(R_d))`` against ``feedback`` + ``sys(1j*w)`` to 1e-12."""
    C = sp.cancel(F44 / (1 + F44 * RD1))
    with use_backend(backend):
        got = distortion(freqresp(P44, W), freqresp(C, W), freqresp(RD1, W))

    def tf(expr):
        n, d = sp.fraction(sp.cancel(sp.together(expr)))
        s = sorted(expr.free_symbols, key=str)[0]
        return ct.tf([float(c) for c in sp.Poly(n, s).all_coeffs()], [float(c) for c in sp.Poly(d, s).all_coeffs()])

    Pt, Ct, Rt = tf(P44), tf(C), tf(RD1)
    ref = ((ct.feedback(Pt, Ct) - Rt) / Rt)(1j * W)
    assert _rel(got, ref) <= 1e-12
