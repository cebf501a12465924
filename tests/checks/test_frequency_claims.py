"""Frequency and step-response claims: each route rejects a wrong statement."""

from __future__ import annotations

from dataclasses import replace

import pytest
import sympy as sp

from hapticsym.checks.exact import check_exact
from hapticsym.checks.randomized import check_randomized
from hapticsym.derivations import get

CASES = [
    ("coupler.env2_above_device", dict(relation="<")),                      # flipped relation
    ("coupler.env2_gamma_crossing", dict(value=(sp.Integer(6), sp.Integer(7)))),  # wrong frequency
    ("coupler.spring_damper_loop_margin", dict(value=sp.Integer(45))),      # wrong margin
    ("coupler.spring_damper_crossover", dict(value=sp.Integer(40))),        # wrong crossover
    ("coupler.filter_double_zero", dict(value=sp.Integer(1))),              # wrong count
    ("coupler.env2_gamma_dip", dict(value=sp.Integer(5))),                  # wrong extremum
    ("teleop.sbw_phi_h_peak_raised", dict(relation="<")),                   # reversed peak comparison
]


@pytest.mark.parametrize(("key", "change"), CASES, ids=[c[0] for c in CASES])
def test_both_routes_reject_a_wrong_frequency_claim(key, change):
    r = get(key)
    wrong = replace(r.printed, **change)
    assert check_exact(r.printed, r).holds and check_randomized(r.printed, r).holds
    assert not check_exact(wrong, r).holds
    assert not check_randomized(wrong, r).holds


def test_printed_phase_margin_of_pv11_is_an_erratum():
    r = get("coupler.spring_damper_phase_margin")
    e, n = check_exact(r.printed, r), check_randomized(r.printed, r)
    assert not e.holds and not n.holds
    assert "-120" in e.detail or "-119.9" in e.detail


def test_step_claims_both_routes_and_a_reversed_one():
    r = get("coupler.sd_step_mismatch")
    assert check_exact(r.printed, r).holds and check_randomized(r.printed, r).holds
    wrong = replace(r.printed, relation=">")
    assert not check_exact(wrong, r).holds and not check_randomized(wrong, r).holds


def test_numeric_passivity_route_sees_axis_poles_and_infinity():
    """The sweep alone accepted -1/s^2 (sG = -1/s): poles on the jw axis and at infinity are checked too."""
    import sympy as sp

    from hapticsym.checks.frequency_numeric import NumericBackend
    from hapticsym.derivations.algebra.passivity import is_passive

    s = sp.Symbol("s")
    for G in (1 / s**2, -1 / s**2, 1 / (s**2 + 1), -1 / (s**2 + 4), 1 / (s * (s**2 + 1)), (s + 1) / s**2,
              1 / ((s + 1) * s**2)):
        assert NumericBackend(G).passive()[0] == bool(is_passive(G)), G
    assert not NumericBackend(s**2).passive()[0]  # improper: sG ~ s^3


def test_a_non_positive_level_is_never_crossed_nor_undercut():
    """|G| < -1/2 holds nowhere and |G| = -1/2 is never crossed (both routes; a squared level said otherwise)."""
    from hapticsym.checks.frequency_numeric import NumericBackend
    from hapticsym.derivations.algebra.frequency import analyze, crossings, level_set

    s = sp.Symbol("s")
    G = 1 / (s + 1)
    an = analyze(G)
    assert crossings(an, sp.Rational(1, 2))[0] and not crossings(an, -sp.Rational(1, 2))[0]
    assert level_set(an, "<", -sp.Rational(1, 2))[0] == []
    nb = NumericBackend(G)
    assert nb.crossings(0.5, 0, None) and nb.crossings(-0.5, 0, None) == []
    assert nb.level_set("<", -0.5, 0, None) == [] and nb.level_set(">", -0.5, 0, None) == [(0, float("inf"))]


def test_a_stated_margin_of_a_loop_without_crossover_is_false_on_both_routes():
    """|L| < 1 everywhere: no gain crossover, so 'the phase margin is 60 deg' is false (it was undecided)."""
    r = get("coupler.spring_damper_loop_margin")
    wrong = replace(r.printed, quantity=1 / (10 * (sp.Symbol("s") + 1)), given=())
    for out in (check_exact(wrong, r), check_randomized(wrong, r)):
        assert not out.holds, out.detail
        assert "never crosses 1" in out.detail, out.detail
