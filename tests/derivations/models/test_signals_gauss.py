"""The numeric solve of the signal equations: in acb to the working precision, else the mpmath elimination.

The mpmath elimination (the fallback) runs on raw mpmath tuples and is the mpc arithmetic bit for bit.
"""

import random

import flint
import mpmath
import pytest
import sympy as sp
from hypothesis import given
from hypothesis import strategies as st

from hapticsym.derivations.models import signals
from hapticsym.derivations.models.signals import SignalModel, _gauss, _gauss_mpmath


def _reference(rows, n, m):
    """Elimination with partial pivoting (max(key=abs), first of equals) on mpc objects."""
    rows = [list(r) for r in rows]
    for col in range(n):
        piv = max(range(col, n), key=lambda r: abs(rows[r][col]))
        if not rows[piv][col]:
            raise ZeroDivisionError
        rows[col], rows[piv] = rows[piv], rows[col]
        pr = rows[col]
        inv = 1 / pr[col]
        for r in range(col + 1, n):
            if rows[r][col]:
                fac = rows[r][col] * inv
                for c in range(col + 1, n + m):
                    if pr[c]:
                        rows[r][c] -= fac * pr[c]
                rows[r][col] = mpmath.mpc(0)
    x = [[mpmath.mpc(0)] * m for _ in range(n)]
    for r in range(n - 1, -1, -1):
        inv = 1 / rows[r][r]
        for j in range(m):
            acc = rows[r][n + j]
            for c in range(r + 1, n):
                if rows[r][c]:
                    acc -= rows[r][c] * x[c][j]
            x[r][j] = acc * inv
    return x


def _entry(rng):
    k = rng.random()
    if k < 0.01:  # a non-finite entry: the shortcuts of 1 and -1 must not apply (inf * 0 is nan)
        return mpmath.mpc(rng.choice([mpmath.inf, -mpmath.inf, mpmath.nan]), rng.choice([0, 1]))
    if k < 0.3:
        return mpmath.mpc(0)
    if k < 0.5:  # entries of equal modulus: the pivot must be the first of them
        return mpmath.mpc(rng.choice([1, -1, 1, -1, 2, 0.5]), rng.choice([0, 0, 1, -1]))
    return mpmath.mpc(rng.random() - 0.5, rng.random() - 0.5)


@pytest.mark.parametrize("dps", [30, 70])
def test_the_mpmath_elimination_is_bit_for_bit_the_mpc_elimination(dps):
    rng = random.Random(dps)
    singular = solved = 0
    with mpmath.workdps(dps):
        for _ in range(400):
            n, m = rng.randint(1, 7), rng.randint(1, 3)
            rows = [[_entry(rng) for _ in range(n + m)] for _ in range(n)]
            try:
                expected = _reference(rows, n, m)
            except ZeroDivisionError:
                singular += 1
                with pytest.raises(ZeroDivisionError):
                    _gauss_mpmath([list(r) for r in rows], n, m)
                with pytest.raises(ZeroDivisionError):  # the acb route leaves a singular system to it
                    _gauss([list(r) for r in rows], n, m)
                continue
            got = _gauss_mpmath([list(r) for r in rows], n, m)
            assert [[v._mpc_ for v in r] for r in got] == [[v._mpc_ for v in r] for r in expected]
            assert all(isinstance(v, mpmath.mpc) for r in got for v in r)
            solved += 1
    assert singular > 0 and solved > 300


def _close(got, expected, bits):
    """Entry by entry, within 2^-bits of the solution's largest entry (the mpmath route's accuracy)."""
    scale = max(abs(v) for r in expected for v in r)
    return all(abs(a - b) <= scale * mpmath.mpf(2) ** -bits for ra, rb in zip(got, expected) for a, b in zip(ra, rb))


_finite_entry = st.one_of(
    st.sampled_from([0, 0, 1, -1, 2, 0.5, 1j, -1j]),
    st.complex_numbers(max_magnitude=4, allow_nan=False, allow_infinity=False))


@given(st.integers(1, 6), st.integers(1, 3), st.data(), st.sampled_from([30, 50]))
def test_the_acb_route_agrees_with_the_mpmath_elimination_to_the_working_precision(n, m, data, dps):
    entries = data.draw(st.lists(_finite_entry, min_size=n * (n + m), max_size=n * (n + m)))
    with mpmath.workdps(dps):
        rows = [[mpmath.mpc(entries[r * (n + m) + c]) + (3 if c == r else 0) for c in range(n + m)]
                for r in range(n)]
        expected = _gauss_mpmath([list(r) for r in rows], n, m)
        got = signals.acb_solve([r[:n] for r in rows], [r[n:] for r in rows])
        if got is not None:  # certified: every entry to the working precision, as an mpc at that precision
            assert _close(got, expected, mpmath.mp.prec - 8)
            assert all(isinstance(v, mpmath.mpc) and v.real.man.bit_length() <= mpmath.mp.prec
                       for r in got for v in r)
        assert _close(_gauss([list(r) for r in rows], n, m), expected, mpmath.mp.prec - 8)


def test_the_acb_route_solves_the_well_conditioned_systems():
    rng = random.Random(5)
    with mpmath.workdps(30):
        for _ in range(50):
            n = rng.randint(1, 6)
            rows = [[mpmath.mpc(rng.random() - 0.5, rng.random() - 0.5) + (4 if c == r else 0)
                     for c in range(n + 2)] for r in range(n)]
            assert signals.acb_solve([r[:n] for r in rows], [r[n:] for r in rows]) is not None


def test_a_singular_model_raises_zero_division_as_before():
    y, u, f, P, C = sp.symbols("y u f P C")
    loop = SignalModel("loop", [sp.Eq(y, P * (f + u)), sp.Eq(u, -C * y)], [y, u], [f])
    with mpmath.workdps(30):
        assert loop.numeric_response(y, f, {P: 2, C: 3}) == mpmath.mpf(2) / 7
        with pytest.raises(ZeroDivisionError):  # 1 + C P = 0
            loop.numeric_solution({P: mpmath.mpc(0, 1), C: mpmath.mpc(0, 1)})


def test_the_precision_follows_workdps():
    # x + 3 y = 1, i x + 7 y = 2:  y = (2 - i)/(7 - 3 i), x = 1 - 3 y
    rows = [[mpmath.mpc(1), mpmath.mpc(3), mpmath.mpc(1)], [mpmath.mpc(0, 1), mpmath.mpc(7), mpmath.mpc(2)]]
    before = flint.ctx.prec
    ys = {}
    for dps in (15, 30, 80):
        with mpmath.workdps(dps):
            x = _gauss([list(r) for r in rows], 2, 1)
            with mpmath.workdps(2 * dps):
                y = (2 - mpmath.mpc(0, 1)) / (7 - 3 * mpmath.mpc(0, 1))
                exact_values = [1 - 3 * y, y]
            for got, exact in zip(x, exact_values):
                assert abs(got[0] - exact) <= abs(exact) * mpmath.mpf(2) ** (3 - mpmath.mp.prec)
                assert max(got[0].real.man.bit_length(), got[0].imag.man.bit_length()) <= mpmath.mp.prec
            ys[dps] = x[1][0]
        assert flint.ctx.prec == before  # the global precision of FLINT is restored
    assert abs(ys[80] - ys[30]) < mpmath.mpf(10) ** -28 and ys[80] != ys[30]  # 80 digits are not 30


def test_an_uncertified_ball_falls_back_to_the_mpmath_elimination(monkeypatch):
    # an ill-conditioned system (condition number about 10^25 > 2^(guard bits)): the ball is too wide
    with mpmath.workdps(30):
        a, b = mpmath.mpc(1, 1) / 3, mpmath.mpc(2, -1) / 7
        rows = [[a, b, mpmath.mpc(1)], [a * (1 + mpmath.mpf(10) ** -25), b, mpmath.mpc(2)]]
        assert signals.acb_solve([r[:2] for r in rows], [r[2:] for r in rows]) is None
        calls = []
        real = signals._gauss_mpmath
        monkeypatch.setattr(signals, "_gauss_mpmath", lambda *a: calls.append(a) or real(*a))
        got = _gauss([list(r) for r in rows], 2, 1)
        assert calls and [[v._mpc_ for v in r] for r in got] == [[v._mpc_ for v in r] for r in real(rows, 2, 1)]
        # a well-conditioned system is not left to it
        calls.clear()
        _gauss([[mpmath.mpc(2), mpmath.mpc(1)]], 1, 1)
        assert not calls
