"""The tools of Chapters 7-8: waterbed bound (7.14), passivity condition (8.12), max passive bandwidth; bad input."""

from __future__ import annotations

import math

import pytest
import sympy as sp

from hapticsym.derivations.errors import HypothesisViolation, InvalidArgument, InvalidValue, QuadratureError
from hapticsym.numeric.tradeoffs import (
    PassiveBandwidth,
    max_passive_bandwidth,
    passivity_phase_condition,
    waterbed_peak_bound,
)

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
    assert not passivity_phase_condition(P, RD, omega0=10, M_Theta=0.5).holds
    assert passivity_phase_condition(P, RD, omega0=2.13, M_Theta=0.5).holds


def test_passivity_condition_inertia_rhs_zero():
    c = passivity_phase_condition(1 / s**2, RD, omega0=1, M_Theta=0.5)
    assert abs(c.rhs) < 1e-9


def test_max_passive_bandwidth_separates_a_from_bcd():
    r = max_passive_bandwidth(P, RD, 0.5, omega_max=100, points=30)
    w = r.omega_c
    assert r.limited_by == "violation" and r.found and r.omega_max == 100
    assert 7.24 < w < 10                                      # B's bandwidth 7.233 < w < A's requirement 10
    lo, hi = r.bracket
    assert lo == w and 0 < hi - lo <= 1e-6 * hi
    assert r.violation.omega0 == hi and not r.violation.holds
    assert passivity_phase_condition(P, RD, omega0=w * 0.999, M_Theta=0.5).holds
    assert not passivity_phase_condition(P, RD, omega0=w * 1.01, M_Theta=0.5).holds


def test_max_passive_bandwidth_scaled_environment_shrinks():
    """Section 8.3: scaling R_d up makes (8.12) fail earlier."""
    w1 = max_passive_bandwidth(P, RD, 0.5, omega_max=100, points=20)
    w5 = max_passive_bandwidth(P, 5 * RD, 0.5, omega_max=100, points=20)
    assert w1.found and w5.found and w5.omega_c < w1.omega_c


@pytest.mark.parametrize(("omega_max", "limited_by", "omega_c", "bracket"), [
    pytest.param(5.0, "omega_max", 5.0, (5.0, math.inf), id="search-ends-below-the-crossing-9.798"),
    pytest.param(1e6, "lowest_omega0", 0.0, (0.0, 100.0), id="first-scanned-omega0-100-already-fails"),
], )
def test_max_passive_bandwidth_says_which_bound_limited_it(omega_max, limited_by, omega_c, bracket):
    """Issue 16.4: the end of the search is not a result; the result says which bound limited omega_c."""
    r = max_passive_bandwidth(P, RD, 0.5, omega_max=omega_max, points=2)
    assert isinstance(r, PassiveBandwidth) and not r.found
    assert (r.limited_by, r.omega_c) == (limited_by, omega_c)
    assert r.bracket == pytest.approx(bracket)
    assert (r.violation is None) == (limited_by == "omega_max")
    if r.violation is not None:
        assert not r.violation.holds and r.violation.omega0 == pytest.approx(bracket[1])


def test_one_order_for_the_tradeoff_tools():
    """Issue 16.19: (P, R_d, omega0, M_Theta, ...) everywhere; the reordered pair is keyword-only, in any order."""
    import inspect

    names = [list(inspect.signature(f).parameters)[:4] for f in (waterbed_peak_bound, passivity_phase_condition)]
    assert names == [["P", "R_d", "omega0", "M_Theta"]] * 2
    a = passivity_phase_condition(P, RD, omega0=3, M_Theta=0.5)
    b = passivity_phase_condition(P, RD, M_Theta=0.5, omega0=3)
    assert a == b and a.omega0 == 3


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
    (lambda: passivity_phase_condition(1 / (s + 1), RD, omega0=1, M_Theta=0.5), HypothesisViolation,
     "relative degree"),
    (lambda: passivity_phase_condition(P, RD, omega0=1, M_Theta=1.2), InvalidValue, "M_Theta"),
    (lambda: passivity_phase_condition(P, RD, omega0=1, M_Theta=-0.1), InvalidValue, "M_Theta"),
    (lambda: passivity_phase_condition(P, RD, omega0=0, M_Theta=0.5), InvalidValue, "omega0"),
    (lambda: passivity_phase_condition(P, RD, 0.5, 0.9), InvalidArgument,
     r"omega0 and M_Theta by keyword only, got 4 positional.*was \(P, R_d, M_Theta, omega0\)"),
    (lambda: passivity_phase_condition(P, RD, 0.5, 10), InvalidArgument, "keyword only"),
    (lambda: passivity_phase_condition(P, RD, 10, M_Theta=0.5), InvalidArgument, "got 3 positional"),
    (lambda: passivity_phase_condition(P, RD, omega0=10), TypeError, "M_Theta"),
    (lambda: max_passive_bandwidth(P, RD, 0.5, omega_max=-1), InvalidValue, "omega_max"),
    (lambda: max_passive_bandwidth(P, RD, 0.5, points=1), InvalidValue, "points = 1 must be an integer >= 2"),
    (lambda: max_passive_bandwidth(P, RD, 0.5, points=0), InvalidValue, "points = 0"),
    (lambda: max_passive_bandwidth(P, RD, 0.5, points=2.5), InvalidValue, "points = 2.5"),
], ids=[
    "waterbed-R_d-ORHP-zero", "waterbed-P/R_d-relative-degree", "waterbed-P-biproper", "waterbed-P-ORHP-pole",
    "waterbed-omega0-zero", "waterbed-omega0-negative", "waterbed-M_Theta-1", "waterbed-omega1-below-omega0",
    "waterbed-delta-0.6", "waterbed-l-0", "waterbed-omega0-nan", "phase-P-relative-degree-1", "phase-M_Theta-1.2",
    "phase-M_Theta-negative", "phase-omega0-zero", "phase-old-positional-order-both-in-range",
    "phase-old-positional-order-10-as-M_Theta", "phase-omega0-positional", "phase-M_Theta-missing",
    "bandwidth-omega_max-negative", "bandwidth-points-1", "bandwidth-points-0-empty-scan", "bandwidth-points-float",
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
