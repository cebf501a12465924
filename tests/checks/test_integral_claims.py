"""Integral relations (Chapters 7-8), modulus identities and passivity claims: both checkers reject wrong forms."""

from __future__ import annotations

from dataclasses import replace

import pytest
import sympy as sp

from hapticsym.checks.exact import check_exact
from hapticsym.checks.randomized import RandomSettings, check_randomized
from hapticsym.derivations import get
from hapticsym.derivations.algebra.integrals import ORHPPoleSum, ORHPZeroSum, evaluate_side
from hapticsym.derivations.algebra.quadrature import DivergentSide, TimeBudgetExceeded, divergence, time_budget
from hapticsym.derivations.algebra.root_functionals import Phase
from hapticsym.derivations.errors import QuadratureError
from hapticsym.derivations.statements.forms import FrequencyClaim, IdentityClaim
from hapticsym.derivations.symbols import P, R, R_d, S, Theta, omega, s

FEW = RandomSettings(max_examples=6)
H = sp.Symbol("H")


def _both(form, record):
    return check_exact(form, record), check_randomized(form, record, FEW)


def test_bode_integral_with_pi_holds_both_ways():
    """The corrected (7.2) (factor pi on the sums) holds on fixed and random H, with ORHP zeros and poles."""
    rec = get("waterbed.bode_attenuation")
    derived = rec.derived
    assert derived.rhs.coeff(ORHPZeroSum(H)) == sp.pi and derived.rhs.coeff(ORHPPoleSum(H)) == -sp.pi
    ex, rnd = _both(derived, rec)
    assert ex.holds and ex.method == "closed-form", ex.detail
    assert rnd.holds and rnd.examples > 0, rnd.detail


def test_bode_integral_as_printed_rejected_both_ways():
    rec = get("waterbed.bode_attenuation")
    ex, rnd = _both(rec.printed, rec)
    assert not ex.holds and not rnd.holds
    assert rnd.counterexample is not None


@pytest.mark.parametrize(("key", "change"), [
    ("waterbed.distortion_integral", "flipped sign"),
    ("passivity.gain_phase", "flipped sign"),
    ("passivity.gain_phase", "swapped log|S| <-> arg S"),
])
def test_integral_mutants_rejected_both_ways(key, change):
    rec = get(key)
    form = rec.printed
    if change == "flipped sign":
        wrong = replace(form, rhs=-form.rhs) if key == "passivity.gain_phase" else replace(form, rel="<=")
    else:  # the magnitude and the phase trade places (S -> R made no valid random case: 140 s of search)
        ph, lg = next(iter(form.rhs.atoms(Phase))), sp.log(sp.Abs(S))
        wrong = replace(form, lhs=form.lhs.xreplace({lg: ph}), rhs=form.rhs.xreplace({ph: lg}))
    ex, rnd = _both(wrong, rec)
    assert not ex.holds, ex.detail
    assert not rnd.holds, rnd.detail


@pytest.mark.parametrize(("key", "wrong"), [
    ("passivity.magnitude_s", IdentityClaim(sp.Abs(S), sp.Abs(P) / sp.Abs(R))),          # swapped symbols
    ("passivity.magnitude_s", IdentityClaim(sp.Abs(S), -sp.Abs(R) / sp.Abs(P))),         # flipped sign: a modulus < 0
    ("passivity.log_sensitivity",
     IdentityClaim(sp.log(sp.Abs(S)), sp.log(sp.Abs(R_d / P)) - sp.log(sp.Abs(1 + Theta)))),  # flipped sign
], ids=[
    "magnitude_s-swapped-symbols", "magnitude_s-negative-modulus", "log_sensitivity-flipped-sign",
])
def test_modulus_identity_mutants_rejected(key, wrong):
    rec = get(key)
    ex, rnd = _both(wrong, rec)
    assert not ex.holds and not rnd.holds


def test_a_modulus_equal_to_minus_a_modulus_holds_only_if_both_vanish():
    from hapticsym.checks.exact import _modulus_identity

    ok, why = _modulus_identity(sp.Abs(S), -2 * sp.Abs(P))
    assert not ok and "non-positive" in why


def test_passive_claim_flipped_rejected_both_ways():
    rec = get("passivity.design_d_passive")
    wrong = replace(rec.printed, value=False)
    ex, rnd = _both(wrong, rec)
    assert not ex.holds and not rnd.holds
    assert isinstance(rec.printed, FrequencyClaim)


def test_quadrature_that_does_not_converge_raises():
    with pytest.raises(QuadratureError, match="converge"):
        evaluate_side(sp.Integral(sp.log(sp.Abs(s)), (omega, 0, sp.oo)), lambda e: e)


@pytest.mark.parametrize(("f", "lo", "hi", "diverges"), [
    (1 / sp.sqrt(omega**2 - 1), 1, sp.oo, True),                   # ~ 1/w at infinity
    (sp.log(sp.Abs(s + 1)), 0, sp.oo, True),                        # grows like log w
    (1 / (omega - 1), 1, 2, True),                                  # 1/(w - a) at the lower end
    (1 / sp.Abs(s**2 + 4), 0, 2, True),                             # 1/(4 |w - 2|) at the upper end
    (omega / sp.sqrt(omega**2 - 1) ** 3, 1, 2, True),               # (2 (w - 1))^(-3/2) at the lower end
    (omega / sp.sqrt(omega**2 - 1) ** 3, 2, sp.oo, False),          # ~ 1/w^2 at infinity
    (1 / sp.sqrt(1 - omega**2), 0, 1, False),                       # integrable 1/sqrt at the end
    (sp.log(sp.Abs(s)), 0, 1, False),                               # integrable log at 0
    (sp.log(sp.Abs(1 - 1 / (s + 1)**2)), 0, sp.oo, False),          # ~ 1/w^2 at infinity
], ids=[
    "diverges-1/sqrt(w^2-1)-to-oo", "diverges-log|s+1|-to-oo", "diverges-1/(w-1)-at-1", "diverges-1/|s^2+4|-at-2",
    "diverges-w/(w^2-1)^1.5-at-1", "converges-w/(w^2-1)^1.5-to-oo", "converges-1/sqrt(1-w^2)-at-1",
    "converges-log|s|-at-0", "converges-log|1-1/(s+1)^2|-to-oo",
])
def test_divergence_endpoint_test(f, lo, hi, diverges):
    assert (divergence(f, lo, hi, lambda e: e) is not None) is diverges


def test_divergent_sides_and_the_time_budget_raise_package_errors():
    with pytest.raises(DivergentSide, match="does not converge: the integrand decays like omega"):
        evaluate_side(sp.Integral(1 / sp.sqrt(omega**2 + 1), (omega, 0, sp.oo)), lambda e: e, route="mp")
    with pytest.raises(DivergentSide, match="is not finite"):
        evaluate_side(sp.Limit(s * P, s, sp.oo), lambda e: e.xreplace({P: 1 / (s + 1) * s}))
    with time_budget(0.0), pytest.raises(TimeBudgetExceeded, match="time budget of 0 s exceeded"):
        evaluate_side(sp.Integral(1 / (omega**2 + 1), (omega, 0, sp.oo)), lambda e: e)
    assert evaluate_side(sp.Integral(1 / (omega**2 + 1), (omega, 0, 1)), lambda e: e).value > 0  # budget lifted


def test_a_divergent_limit_is_a_counterexample_not_a_skipped_case():
    """The first hang of the audit: lim s(Theta - 1) is infinite for every plant; each random case was skipped
    as 'outside the hypotheses' and the search never ended.  It is now the counterexample it is."""
    rec = get("waterbed.limit_is_a")
    wrong = replace(rec.derived, lhs=sp.Limit(s * (Theta - 1), s, sp.oo))
    ex, rnd = check_exact(wrong, rec), check_randomized(wrong, rec, FEW)
    assert not ex.holds and "not a finite number" in ex.detail
    assert not rnd.holds and "is not finite" in rnd.counterexample.detail and rnd.examples == 1


def test_fixed_cases_of_the_distortion_integral_reach_its_bound():
    """(7.3) is tight when Theta has no ORHP zeros: on those fixed cases (A = 2 and A = -2) a bound off by a
    factor fails, so the exact route alone rejects -pi/2 (A dropped) and -11/20 pi A (constant perturbed)."""
    rec = get("waterbed.distortion_integral")
    A = next(iter(rec.derived.rhs.atoms(sp.Limit)))
    for wrong in (-sp.pi / 2, -sp.Rational(11, 20) * sp.pi * A):
        out = check_exact(replace(rec.derived, rhs=wrong), rec)
        assert not out.holds, out.detail
    assert check_exact(rec.derived, rec).holds
