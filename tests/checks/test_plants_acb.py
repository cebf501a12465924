"""The random plants evaluate in acb to the working precision, else by Horner's rule in mpmath as before."""

from fractions import Fraction

import flint
import mpmath
from hypothesis import given
from hypothesis import strategies as st

from hapticsym.checks import strategies as hst
from hapticsym.checks.plants import RationalTF


def _mpmath_route(tf, x):
    num, den = tf._mp_coeffs()
    d = tf._horner(den, x)
    return (tf._horner(num, x) / d if d else None), d


_points = st.builds(lambda a, b: mpmath.mpc(a, b), st.floats(-3, 3), st.floats(-3, 3))


@given(hst.transfer_functions(max_degree=4), _points, st.sampled_from([30, 50]))
def test_the_acb_value_agrees_with_horner_in_mpmath(tf, x, dps):
    with mpmath.workdps(dps):
        got = tf._acb_value(x)
        v, d = tf.value_and_denominator(x)
        with mpmath.workdps(2 * dps + 10):
            exact_v, exact_d = _mpmath_route(tf, x)
        if got is not None:
            assert (v, d) == got  # the acb route answered
            assert abs(d - exact_d) <= abs(exact_d) * mpmath.mpf(2) ** (1 - mpmath.mp.prec)
            assert abs(v - exact_v) <= abs(exact_v) * mpmath.mpf(2) ** (1 - mpmath.mp.prec)
            assert isinstance(v, mpmath.mpc) and v.real.man.bit_length() <= mpmath.mp.prec
        else:
            assert (v, d) == _mpmath_route(tf, x)  # the fallback: bit for bit the mpmath route


def test_the_precision_follows_workdps_and_flint_is_restored():
    tf = RationalTF((Fraction(1),), (Fraction(1), Fraction(1, 3)))  # 1/(s + 1/3): no binary shifts
    x = mpmath.mpc(0, 1)
    before = flint.ctx.prec
    vals = {}
    for dps in (15, 30, 60):
        with mpmath.workdps(dps):
            vals[dps] = tf(x)
            exact = 1 / (x + mpmath.mpf(1) / 3)
            assert abs(vals[dps] - exact) <= abs(exact) * mpmath.mpf(2) ** (2 - mpmath.mp.prec)
        assert flint.ctx.prec == before
    assert vals[60] != vals[30] and abs(vals[60] - vals[30]) < mpmath.mpf(10) ** -28


def test_at_a_pole_and_at_a_real_point_the_mpmath_route_answers():
    tf = RationalTF((Fraction(1),), (Fraction(1), Fraction(0), Fraction(1)))  # 1/(s^2 + 1)
    with mpmath.workdps(30):
        j = mpmath.mpc(0, 1)
        assert tf._acb_value(j) is None  # the denominator is exactly 0: the value's ball is nan
        assert tf.value_and_denominator(j) == (None, 0)
        near = j * (1 + mpmath.mpf(10) ** -25)
        assert tf._acb_value(near) is None  # the denominator is lost to cancellation
        assert tf.value_and_denominator(near) == _mpmath_route(tf, near)
        real = tf.value_and_denominator(mpmath.mpf(2))
        assert isinstance(real[0], mpmath.mpf) and real[0] == mpmath.mpf(1) / 5
