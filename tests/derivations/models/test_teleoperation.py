"""Teleoperation model (Chapters 5-6): parameterization, closed-loop maps, joint limits, bad input."""

from __future__ import annotations

import mpmath
import numpy as np
import pytest
import sympy as sp
from hypothesis import given
from hypothesis import strategies as st

from hapticsym.derivations.algebra.rational import is_identically_zero, joint_limit
from hapticsym.derivations.errors import DerivationError, HypothesisViolation, InvalidArgument, InvalidValue
from hapticsym.derivations.models.context_registry import get_context
from hapticsym.derivations.models.teleoperation import (
    S_FF,
    S_STAR,
    T_FF,
    A,
    B,
    P_e,
    P_h,
    P_m,
    P_s,
    T_m,
    T_s,
    Theta_h,
    Theta_h_limit,
    Theta_star,
    compose_controller,
    decompose_controller,
    free_free,
    output_sensitivity,
    theta_star,
    tracking,
    transparency,
)
from hapticsym.numeric import transparency as numeric_transparency
from hapticsym.numeric.teleoperation import sensitivity_lower_bound, transparency_diagram, worst_case_distortion

s = sp.Symbol("s")
small = st.integers(-4, 4).filter(lambda k: k != 0)


# slow (deselected by default); the faster equivalent in the default run: decompose and compose back the
# printed designs (test_printed_designs_of_section_55, test_decomposition_sign_branch_also_composes_back)
@pytest.mark.slow
@given(k1=small, k2=small, k3=small, k4=st.integers(1, 5), k5=st.integers(1, 5))
def test_decompose_inverts_compose(k1, k2, k3, k4, k5):
    Cm, Cs = k1 * s / 10, (k2 * s + 1) / (s + 3)
    Aa, Bb = sp.Rational(k3, k4) * (s + 1) / (s + 2), k5 * (s + 2) / (s + 7)
    C = compose_controller(Cm, Cs, Aa, Bb)
    back = decompose_controller(C, sign=1 if Bb.subs(s, 1) > 0 else -1)
    for got, want in zip(back, (Cm, Cs, Aa, Bb)):
        assert is_identically_zero(got - want)


def test_decomposition_sign_branch_also_composes_back():
    C = compose_controller(-3 * s / 10, -6 * s / 5, 1, 150)
    other = decompose_controller(C, sign=-1)
    assert other.B == -150 and other.A == -1
    assert (compose_controller(*other) - C).applyfunc(sp.cancel) == sp.zeros(2, 2)


def test_printed_designs_of_section_55():
    assert compose_controller(0, 0, 1, 150) == sp.Matrix([[-150, 150], [150, -150]])
    assert tuple(decompose_controller([[sp.Rational(3, 10) * s - 150, 150], [150, sp.Rational(6, 5) * s - 150]])) == (
        -3 * s / 10, -6 * s / 5, 1, 150)


def test_decomposition_needs_channel_controllers():
    with pytest.raises(HypothesisViolation, match="identically zero"):
        decompose_controller([[1, 0], [s, 2]])


def test_decomposition_needs_a_rational_square_root():
    with pytest.raises(HypothesisViolation, match="not the square of a real rational function"):
        decompose_controller([[1, s + 1], [1, 2]])
    with pytest.raises(HypothesisViolation, match="not the square"):
        decompose_controller([[1, -1], [1, 2]])  # B^2 = -1


def test_bad_controller_shapes_and_asymmetry():
    with pytest.raises(InvalidArgument, match="2x2"):
        decompose_controller([[1, 2, 3], [4, 5, 6]])
    with pytest.raises(InvalidArgument, match="2x2"):
        free_free(1 / s, 1 / s, [[1, 2]])
    with pytest.raises(HypothesisViolation, match="A is identically zero"):
        compose_controller(0, 0, 0, 150)
    with pytest.raises(InvalidValue, match="sign"):
        decompose_controller([[1, 1], [1, 1]], sign=2)


def test_free_free_is_sensitivity_times_plant():
    C = [[-2, 1], [1, -3]]
    Tff, S = free_free(1 / s, 1 / (s + 1), C), output_sensitivity(1 / s, 1 / (s + 1), C)
    assert (Tff - S * sp.diag(1 / s, 1 / (s + 1))).applyfunc(sp.cancel) == sp.zeros(2, 2)


def test_numeric_twin_agrees_with_symbolic():
    w = np.array([0.3, 2.0, 11.0])
    Tm, Ts, Pe, Bq = 1 / (s**2 + s), 1 / (2 * s**2 + s), 1 / (s**2 + s + 4), (10 * s + 150) / (s + 100)
    sym = transparency(Tm, Ts, Pe, Bq, 2)
    num = numeric_transparency(*(np.array([complex(x.subs(s, 1j * v)) for v in w]) for x in (Tm, Ts, Pe, Bq)), 2)
    for a_, b_ in zip(sym, num):
        ref = np.array([complex(a_.subs(s, 1j * v)) for v in w])
        np.testing.assert_allclose(b_, ref, rtol=1e-12)
    phi = tracking(Tm, Ts, Tm, Pe, Bq)[0]
    assert is_identically_zero(phi - sp.cancel(get_context("teleoperator").to_primitives(
        sp.Symbol("Phi_h"), {T_m: Tm, T_s: Ts, P_h: Tm, P_e: Pe, B: Bq, A: 1})))


def test_numeric_twin_bad_input():
    good = np.ones(3, dtype=complex)
    with pytest.raises(InvalidValue, match="do not broadcast"):
        numeric_transparency(good, np.ones(4, dtype=complex), good, good)
    with pytest.raises(InvalidValue, match="NaN"):
        numeric_transparency(good, np.array([1, np.nan, 1], dtype=complex), good, good)
    with pytest.raises(InvalidArgument, match="T_s is a real array"):       # a magnitude, the phase lost
        numeric_transparency(good, np.ones(3), good, good)
    with pytest.raises(InvalidValue, match="empty"):
        numeric_transparency(np.array([]), good, good, good)


@pytest.mark.parametrize(("call", "name"), [
    pytest.param(lambda: transparency(np.ones(3), 1 / s, 1, 10), "transparency", id="transparency-array-T_m"),
    pytest.param(lambda: tracking(1 / s, 1 / s, 1 / s, 1 / s, 150.0), "tracking", id="tracking-float-B"),
    pytest.param(lambda: theta_star(1 / s, 1 / s, 0.5 + 1j), "theta_star", id="theta_star-complex-P_e"),
    pytest.param(lambda: free_free(np.float64(1.0), 1 / s, [[-1, 1], [1, -1]]), "free_free", id="free_free-np-float"),
    pytest.param(lambda: output_sensitivity(1 / s, np.ones(2), [[0, 0], [0, 0]]), "output_sensitivity",
                 id="output_sensitivity-array-P_s"),
])
def test_exact_maps_refuse_frequency_response_values(call, name):
    """Arrays and float/complex values are frequency responses: the message points to the numeric twin."""
    with pytest.raises(InvalidArgument, match=rf"go to hapticsym\.numeric\.{name}\(\) \(the same parameters"):
        call()


def test_theta_star_is_the_high_gain_limit_of_theta_h():
    ctx = get_context("teleoperator")
    th = ctx.env({A: sp.Integer(1)}).resolve(Theta_h)
    assert is_identically_zero(sp.limit(th, B, sp.oo) - ctx.expr(Theta_star))
    assert theta_star(1 / s, 1 / s, 1) == -2 * s / (2 * s + 1)


def test_joint_limit_regular_and_irregular():
    x, y, b = sp.symbols("x y b")
    assert joint_limit((x + y + b * x * y) / (1 + x * y), (x, y), sp.oo) == b
    with pytest.raises(DerivationError, match="irregular"):
        joint_limit(x * y / (x**2 + y**2), (x, y), 0)


def test_limit_quantities_numeric_route_matches_symbolic():
    ctx = get_context("teleoperator")
    from hapticsym.derivations.models.numeric_env import NumericEnv

    vals = {T_m: mpmath.mpc(0.3, 1.1), T_s: mpmath.mpc(-0.7, 0.2), A: mpmath.mpc(1.3, -0.4),
            B: mpmath.mpc(2, 1), P_m: mpmath.mpc(0.5, 0.5), P_s: mpmath.mpc(1, -2), P_e: mpmath.mpc(0.2, 0.9),
            P_h: mpmath.mpc(1, 1)}
    with mpmath.workdps(30):  # the checkers' precision: Richardson at t = 1e10, error ~1e-20
        env = NumericEnv(ctx, vals)
        for q in (Theta_h_limit, S_STAR[0, 1], S_STAR[1, 0]):
            exact = complex(ctx.expr(q).xreplace({k: sp.sympify(complex(v)) for k, v in vals.items()}))
            assert abs(complex(env.value(q)) - exact) < 1e-14 * max(1, abs(exact))


def test_free_free_asymmetry_entries():
    """(6.5) as printed interchanges A and 1/A; the model puts A B on the (1,2) entry."""
    ctx = get_context("teleoperator")
    assert is_identically_zero(ctx.expr(T_FF[0, 1]) - A * B * T_m * T_s / (1 + B * (T_m + T_s)))
    assert not is_identically_zero(ctx.expr(T_FF[0, 1]) - B * T_m * T_s / (A * (1 + B * (T_m + T_s))))
    assert is_identically_zero(ctx.expr(S_FF[1, 0]) - B * T_m * T_s / (A * P_m * (1 + B * (T_m + T_s))))


def test_worst_case_distortion_meets_the_proposition_541_bound():
    """With B huge, the worst |Theta_h| over the phase of P_e at |P_e| = a |T_ms| is a/(1 - a) (5.25)."""
    Tm, Ts = np.array([0.2 + 1.0j]), np.array([-0.5 + 0.3j])
    Tms = abs(Tm * Ts / (Tm + Ts))[0]
    for a_ in (0.2, 0.5, 0.8):
        worst = worst_case_distortion(Tm, Ts, np.array([1e9 + 0j]), np.array([a_ * Tms]), phases=2000)[0, 0]
        assert worst == pytest.approx(a_ / (1 - a_), rel=1e-4)


def test_transparency_diagram_and_its_bad_input():
    w = np.logspace(-1, 2, 30)
    d = transparency_diagram(1 / (s**2 + s), 1 / (s**2 + 2 * s), 150, 1 / (s**2 + s + 8), w)
    assert d.worst.shape == (30, d.magnitudes.size)
    np.testing.assert_allclose(d.inverse_B, 1 / 150)
    with pytest.raises(InvalidValue, match="must match"):
        transparency_diagram(np.ones(3), 1 / s, 150, None, w)
    with pytest.raises(InvalidValue, match="positive frequencies"):
        transparency_diagram(1 / s, 1 / s, 150, None, np.array([-1.0, 1.0]))
    with pytest.raises(InvalidValue, match="pole on the jw axis"):
        transparency_diagram(1 / (s**2 + 1), 1 / s, 150, None, np.array([1.0]))


def test_sensitivity_lower_bound_is_tight_for_the_worst_environment():
    """At |T_ms| = m (1 + eps)/eps the worst |Theta^*| over |P_e| <= m is exactly eps (Proposition 6.2.1)."""
    eps, m = 0.5, 2.0
    Pm, Ps = np.array([0.4 + 0.1j]), np.array([1.0 - 0.5j])
    bound = sensitivity_lower_bound(Pm, Ps, m, eps, np.array([1.0]))
    Tms = m * (1 + eps) / eps
    Pe = -m  # on the negative real axis relative to T_ms
    assert abs(-Pe / (Tms + Pe)) == pytest.approx(eps)
    assert bound[0, 0, 0] == pytest.approx(Tms / abs(Pm[0]))
    with pytest.raises(InvalidValue, match="epsilon"):
        sensitivity_lower_bound(Pm, Ps, m, 0, np.array([1.0]))
