"""The tools of Chapters 7-8: waterbed bound (7.14), passivity condition (8.12), max passive bandwidth; bad input."""

from __future__ import annotations

import math

import pytest
import sympy as sp

from hapticsym.derivations.errors import HypothesisViolation, InvalidValue, QuadratureError
from hapticsym.numeric.tradeoffs import max_passive_bandwidth, passivity_phase_condition, waterbed_peak_bound

s = sp.Symbol("s")
P = 1 / (s * (s + 1))
RD = 1 / (s + 10)


def test_waterbed_example_721_parts():
    b = waterbed_peak_bound(P, RD, 6, 0.1, 10, 0.3, 2)
    assert b.A == 1
    assert b.area_term == pytest.approx(-math.pi / 2)
    assert b.performance_term == pytest.approx(-6 * math.log(0.1))
    assert b.B == pytest.approx(b.B_integral + 2.25)
    assert b.B_integral_error < 1e-7
    assert b.bound == pytest.approx((b.area_term + b.performance_term - b.B) / 4)
    assert b.bound == pytest.approx(2.2652, abs=1e-3)       # the text prints 2.64: erratum (not reproduced)


def test_waterbed_bound_grows_with_performance_bandwidth():
    """Fig. 7.2: the cost of a wider performance band is a higher peak."""
    vals = [waterbed_peak_bound(P, RD, w0, 0.1, 10, 0.3, 2).bound for w0 in (2, 4, 6, 8)]
    assert vals == sorted(vals)


def test_passivity_condition_line_a_violated_d_holds():
    assert not passivity_phase_condition(P, RD, 0.5, 10).holds
    assert passivity_phase_condition(P, RD, 0.5, 2.13).holds


def test_passivity_condition_inertia_rhs_zero():
    c = passivity_phase_condition(1 / s**2, RD, 0.5, 1)
    assert abs(c.rhs) < 1e-9


def test_max_passive_bandwidth_separates_a_from_bcd():
    w = max_passive_bandwidth(P, RD, 0.5, omega_max=100, points=30)
    assert 7.24 < w < 10                                      # B's bandwidth 7.233 < w < A's requirement 10
    assert passivity_phase_condition(P, RD, 0.5, w * 0.999).holds
    assert not passivity_phase_condition(P, RD, 0.5, w * 1.01).holds


def test_max_passive_bandwidth_scaled_environment_shrinks():
    """Section 8.3: scaling R_d up makes (8.12) fail earlier."""
    w1 = max_passive_bandwidth(P, RD, 0.5, omega_max=100, points=20)
    w5 = max_passive_bandwidth(P, 5 * RD, 0.5, omega_max=100, points=20)
    assert w5 < w1


@pytest.mark.parametrize(("call", "err", "match"), [
    (lambda: waterbed_peak_bound(P, (s - 1) / (s + 1)**2, 6, 0.1, 10, 0.3, 2), HypothesisViolation, "ORHP zero"),
    (lambda: waterbed_peak_bound(P, 1 / (s + 1)**3, 6, 0.1, 10, 0.3, 2), HypothesisViolation, "P/R_d"),
    (lambda: waterbed_peak_bound(s / (s + 1), RD, 6, 0.1, 10, 0.3, 2), HypothesisViolation, "strictly proper"),
    (lambda: waterbed_peak_bound(1 / (s - 1)**2, RD, 6, 0.1, 10, 0.3, 2), HypothesisViolation, "ORHP pole"),
    (lambda: waterbed_peak_bound(P, RD, 0, 0.1, 10, 0.3, 2), InvalidValue, "omega0"),
    (lambda: waterbed_peak_bound(P, RD, -1, 0.1, 10, 0.3, 2), InvalidValue, "omega0"),
    (lambda: waterbed_peak_bound(P, RD, 6, 1.0, 10, 0.3, 2), InvalidValue, "M_Theta"),
    (lambda: waterbed_peak_bound(P, RD, 6, 0.1, 5, 0.3, 2), InvalidValue, "omega1"),
    (lambda: waterbed_peak_bound(P, RD, 6, 0.1, 10, 0.6, 2), InvalidValue, "delta"),
    (lambda: waterbed_peak_bound(P, RD, 6, 0.1, 10, 0.3, 0), InvalidValue, "l = 0"),
    (lambda: waterbed_peak_bound(P, RD, float("nan"), 0.1, 10, 0.3, 2), InvalidValue, "not finite"),
    (lambda: passivity_phase_condition(1 / (s + 1), RD, 0.5, 1), HypothesisViolation, "relative degree"),
    (lambda: passivity_phase_condition(P, RD, 1.2, 1), InvalidValue, "M_Theta"),
    (lambda: passivity_phase_condition(P, RD, -0.1, 1), InvalidValue, "M_Theta"),
    (lambda: passivity_phase_condition(P, RD, 0.5, 0), InvalidValue, "omega0"),
    (lambda: max_passive_bandwidth(P, RD, 0.5, omega_max=-1), InvalidValue, "omega_max"),
], ids=[
    "waterbed-R_d-ORHP-zero", "waterbed-P/R_d-relative-degree", "waterbed-P-biproper", "waterbed-P-ORHP-pole",
    "waterbed-omega0-zero", "waterbed-omega0-negative", "waterbed-M_Theta-1", "waterbed-omega1-below-omega0",
    "waterbed-delta-0.6", "waterbed-l-0", "waterbed-omega0-nan", "phase-P-relative-degree-1", "phase-M_Theta-1.2",
    "phase-M_Theta-negative", "phase-omega0-zero", "bandwidth-omega_max-negative",
])
def test_tools_bad_input(call, err, match):
    with pytest.raises(err, match=match):
        call()


def test_waterbed_axis_pole_is_an_integrable_log_singularity():
    """P with a pole at 20j (above omega_1): log|P/R_d - 1| has an integrable log singularity; the
    quadrature (split at the break frequency) converges and reports its error estimate."""
    b = waterbed_peak_bound(1 / (s**2 + 400), RD, 6, 0.1, 10, 0.3, 2)
    assert math.isfinite(b.B_integral) and b.B_integral_error < 1e-7


def test_quadrature_error_carries_the_estimate():
    from hapticsym.derivations.algebra.integrals import evaluate_side
    from hapticsym.derivations.symbols import omega

    with pytest.raises(QuadratureError, match="converge"):
        evaluate_side(sp.Integral(sp.log(sp.Abs(s + 1)), (omega, 0, sp.oo)), lambda e: e)
