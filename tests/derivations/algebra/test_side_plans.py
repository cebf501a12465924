"""The planned route of the integral relations agrees with the sympy reference route, and fails the same way."""

from __future__ import annotations

from dataclasses import replace

import pytest
import sympy as sp

from hapticsym.derivations import get
from hapticsym.derivations.algebra.integrals import ENGINES, evaluate_claim
from hapticsym.derivations.algebra.quadrature import DivergentSide
from hapticsym.derivations.errors import DerivationError, InvalidValue
from hapticsym.derivations.symbols import P, R_d, S, Theta, omega, s

#: records whose fixed cases cover log|.| over [0, oo) and finite ranges, limits in integrands, ORHP sums,
#: the weighted integrals of (8.3)/(8.12) with Phase, and suprema
KEYS = ("waterbed.bode_attenuation", "waterbed.bode_for_distortion", "waterbed.distortion_integral",
        "waterbed.high_band_area", "waterbed.middle_band_area", "waterbed.peak_bound", "passivity.gain_phase",
        "passivity.necessary_condition", "passivity.phase_s", "passivity.sensitivity_lower_bound",
        "waterbed.corollary_cases_bandwidth")


@pytest.mark.parametrize("key", KEYS)
def test_planned_and_reference_engines_agree_on_the_fixed_cases(key):
    rec = get(key)
    form = rec.printed
    for case in form.cases[:2]:
        got = evaluate_claim(form, rec.model, dict(case), "scipy", engine="planned")
        ref = evaluate_claim(form, rec.model, dict(case), "scipy", engine="reference")
        assert got[0] == ref[0]
        for a, b in zip(got[1:3], ref[1:3], strict=True):
            assert a.value == pytest.approx(b.value, rel=1e-7, abs=1e-7), (key, case)


def test_planned_and_reference_agree_at_30_digits():
    rec = get("passivity.gain_phase")
    case = dict(rec.printed.cases[0])
    got = evaluate_claim(rec.printed, rec.model, case, "mp", engine="planned")
    ref = evaluate_claim(rec.printed, rec.model, case, "mp", engine="reference")
    assert got[0] and ref[0]
    assert abs(got[1].value - ref[1].value) < 1e-12 and abs(got[2].value - ref[2].value) < 1e-12


@pytest.mark.parametrize("seed", range(6))
def test_planned_and_reference_agree_on_random_plants(seed):
    """Random stable P (relative degree 2), R_d and Youla Q: (7.6) and (7.3) by both engines."""
    import random

    rng = random.Random(seed)

    def stable(deg):
        return sp.Mul(*[s + sp.Rational(rng.randint(1, 40), rng.randint(1, 8)) for _ in range(deg)])

    case = {P: sp.Rational(rng.randint(1, 30), 7) / stable(2), R_d: sp.Integer(1) / stable(1),
            sp.Symbol("Q_youla"): stable(1) / stable(1) * sp.Rational(rng.choice([-3, -1, 1, 2]), 2)}
    for key in ("waterbed.distortion_area", "waterbed.distortion_integral"):
        rec = get(key)
        got = evaluate_claim(rec.printed, rec.model, case, "scipy", engine="planned")
        ref = evaluate_claim(rec.printed, rec.model, case, "scipy", engine="reference")
        assert got[0] == ref[0]
        assert got[1].value == pytest.approx(ref[1].value, rel=1e-8, abs=1e-8)
        assert got[2].value == pytest.approx(ref[2].value, rel=1e-8, abs=1e-8)


def test_a_case_that_is_not_rational_falls_back_to_the_reference():
    rec = get("waterbed.bode_attenuation")
    H = sp.Symbol("H")
    case = {H: (s - sp.pi) / (s + 2)}
    got = evaluate_claim(rec.derived, rec.model, case, "scipy")
    ref = evaluate_claim(rec.derived, rec.model, case, "scipy", engine="reference")
    assert got[0] and got[1].value == ref[1].value


def test_divergent_sides_are_detected_by_the_planned_engine():
    rec = get("waterbed.distortion_area")
    case = dict(rec.printed.cases[0])
    wrong = replace(rec.printed, lhs=sp.Limit(s * (Theta - 1), s, sp.oo))
    with pytest.raises(DivergentSide, match="is not finite"):
        evaluate_claim(wrong, rec.model, case)
    wrong = replace(rec.printed, lhs=sp.Integral(sp.log(sp.Abs(Theta + 3)), (omega, 0, sp.oo)))
    with pytest.raises(DivergentSide, match="does not converge"):
        evaluate_claim(wrong, rec.model, case)
    for f in (sp.log(sp.Abs(Theta - Theta)), sp.log(sp.Abs(P - case[P]))):  # zero: sympy's, and the case's
        wrong = replace(rec.printed, lhs=sp.Integral(f, (omega, 0, 1)))
        with pytest.raises(DivergentSide, match="undefined"):
            evaluate_claim(wrong, rec.model, case)


def test_bad_engine_and_missing_transfer_functions_raise_package_errors():
    rec = get("passivity.gain_phase")
    case = dict(rec.printed.cases[0])
    with pytest.raises(InvalidValue, match="engine must be one of"):
        evaluate_claim(rec.printed, rec.model, case, engine="fast")
    assert ENGINES == ("planned", "reference")
    with pytest.raises(DerivationError):
        evaluate_claim(replace(rec.printed, lhs=sp.Integral(sp.log(sp.Abs(S * sp.Symbol("X"))), (omega, 0, 1))),
                       rec.model, case)
