"""The acb conversions and the certified solve of flint_backend."""

import flint
import mpmath
from hypothesis import given
from hypothesis import strategies as st

from hapticsym.derivations.algebra.flint_backend import (
    ACB_GUARD_BITS,
    acb_accurate,
    acb_solve,
    acb_to_mpc,
    mpc_to_acb,
)

_finite = st.floats(allow_nan=False, allow_infinity=False, width=64)


@given(_finite, _finite, st.sampled_from([15, 30, 70]))
def test_mpc_to_acb_is_exact_and_acb_to_mpc_rounds_to_the_working_precision(a, b, dps):
    with mpmath.workdps(dps):
        z = mpmath.mpc(a, b) / 3
        ball = mpc_to_acb(z)
        assert ball.is_exact()
        assert acb_to_mpc(ball)._mpc_ == z._mpc_  # exact both ways at the same precision
        with mpmath.workdps(dps // 2):
            assert acb_to_mpc(ball)._mpc_ == (+z)._mpc_  # rounded to nearest, as mpmath rounds


def test_accuracy_of_balls():
    flint.ctx.prec, saved = 200, flint.ctx.prec
    try:
        third = flint.acb(1) / 3
        assert acb_accurate(third, 150) and not acb_accurate(third, 250)
        assert acb_accurate(flint.acb(0), 10 ** 6)  # an exact zero
        assert not acb_accurate(third - third, 10)  # a ball about zero certifies nothing
        assert not acb_accurate(flint.acb(1) / 0, 1)  # nan
    finally:
        flint.ctx.prec = saved


def test_acb_solve_normwise_admits_a_zero_entry_that_entrywise_refuses():
    with mpmath.workdps(30):
        v = [mpmath.mpc("0.3", "0.2"), mpmath.mpc("1.33", "0.22"), mpmath.mpc("-0.4", "1.5")]
        h = [2 * x + 1 for x in v]  # affine: c = 0 in (a v + b)/(c v + 1)
        rows, rhs = [[x, 1, -x * y] for x, y in zip(v, h)], [[y] for y in h]
        assert acb_solve(rows, rhs) is None
        a, b, c = (r[0] for r in acb_solve(rows, rhs, normwise=True))
        assert abs(a - 2) < mpmath.mpf(10) ** -29 and abs(b - 1) < mpmath.mpf(10) ** -29
        assert abs(c) < mpmath.mpf(10) ** -29


def test_acb_solve_refuses_a_singular_system_and_restores_flint_precision():
    before = flint.ctx.prec
    with mpmath.workdps(30):
        assert acb_solve([[1, 2], [2, 4]], [[1], [1]]) is None
        assert acb_solve([[mpmath.mpc(mpmath.inf), 0], [0, 1]], [[1], [1]]) is None  # a non-finite entry
    assert flint.ctx.prec == before
    assert ACB_GUARD_BITS >= 32
