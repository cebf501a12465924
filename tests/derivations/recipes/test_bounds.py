"""The triangle-inequality calculus and the comparison of inequalities."""

from __future__ import annotations

import sympy as sp

from hapticsym.derivations import get
from hapticsym.derivations.recipes.bounds import box_minimum
from hapticsym.derivations.recipes.triangle import (
    canonical_abs,
    lower_bound,
    requirements_met,
    same_inequality,
    upper_bound,
)
from hapticsym.derivations.statements.forms import Inequality
from hapticsym.derivations.symbols import M_S, M_T, M_Theta, P, R_d, S, T, Theta

SPECS = {M_Theta: Theta, M_S: S, M_T: T}


def test_upper_and_lower_bounds_of_3_7_and_3_9():
    ub = upper_bound(P * S / (1 + Theta), SPECS)
    assert sp.simplify(ub.value - sp.Abs(P) * M_S / (1 - M_Theta)) == 0
    assert any(isinstance(r, sp.StrictGreaterThan) for r in ub.requirements)
    lb = lower_bound(P * (1 - T) / (1 + Theta), SPECS)
    assert sp.simplify(lb.value - sp.Abs(P) * (1 - M_T) / (1 + M_Theta)) == 0


def test_requirements_are_checked_against_hypotheses():
    req = [sp.StrictGreaterThan(1 - M_Theta, 0)]
    assert requirements_met(req, [sp.StrictLessThan(M_Theta, 1)]) == []
    assert requirements_met(req, []) == req
    assert requirements_met([sp.StrictGreaterThan(1 - M_Theta, 0)], [sp.LessThan(M_Theta, 1)]) != []


def test_canonical_abs_identifies_equal_magnitudes():
    assert sp.simplify(canonical_abs(sp.Abs(P / R_d - 1)) - canonical_abs(sp.Abs(P - R_d) / sp.Abs(R_d))) == 0


def test_same_inequality_rejects_flipped_sign_and_swapped_symbol():
    good = Inequality(M_Theta + sp.Abs(P / R_d) * M_S, ">=", sp.Integer(1))
    same = Inequality(M_Theta + sp.Abs(P) * M_S / sp.Abs(R_d), ">=", sp.Integer(1))
    flipped = Inequality(M_Theta - sp.Abs(P / R_d) * M_S, ">=", sp.Integer(1))
    swapped = Inequality(M_Theta + sp.Abs(R_d / P) * M_S, ">=", sp.Integer(1))
    reversed_ = Inequality(M_Theta + sp.Abs(P / R_d) * M_S, "<=", sp.Integer(1))
    assert same_inequality(good, same)
    assert not same_inequality(good, flipped)
    assert not same_inequality(good, swapped)
    assert not same_inequality(good, reversed_)


def test_box_minimum_of_example_3_2_1():
    rec = get("example.3_2_1.feasible_band")
    _core, m = box_minimum(rec.printed.slack().xreplace(rec.printed.given_map), (M_Theta, M_T),
                          rec.hypothesis_conditions())
    assert m == 2
    # a band that is empty somewhere is detected
    bad = Inequality(sp.Abs(P) * (1 - M_T), ">=", sp.Abs(P) * M_Theta * 5)
    _, m2 = box_minimum(bad.slack(), (M_Theta, M_T), [sp.StrictLessThan(M_Theta, 1), sp.StrictLessThan(M_T, 1)])
    assert m2 < 0


def test_triangle_recipes_reproduce_the_printed_bounds():
    for key in ("haptic.s_t_feasibility", "haptic.theta_s_feasibility", "haptic.theta_t_feasibility",
                "haptic.environment_upper_bound_s", "haptic.environment_upper_bound_t",
                "haptic.environment_lower_bound_t"):
        r = get(key)
        assert same_inequality(r.printed, r.derived, r.hypothesis_conditions()), key


def test_note_of_example_3_2_1_ratio_of_3_10_to_3_8():
    """The note on Example 3.2.1 states (3.10)/(3.8) = (1 + M_T)/M_S; derive it from the two bounds."""
    b38 = get("haptic.environment_upper_bound_s").derived.rhs
    b310 = get("haptic.environment_upper_bound_t").derived.rhs
    assert sp.simplify(b310 / b38 - (1 + M_T) / M_S) == 0
