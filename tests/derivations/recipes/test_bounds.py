"""The triangle-inequality calculus and the comparison of inequalities."""

from __future__ import annotations

import pytest
import sympy as sp

from hapticsym.derivations import get
from hapticsym.derivations.errors import InvalidArgument, InvalidValue
from hapticsym.derivations.recipes.bounds import box_minimum
from hapticsym.derivations.recipes.triangle import (
    canonical_abs,
    lower_bound,
    requirements_met,
    same_inequality,
    upper_bound,
)
from hapticsym.derivations.statements.forms import Inequality
from hapticsym.derivations.statements.specs import Spec, SpecKind, as_spec, equal, lower, upper, worst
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


# ---------------------------------------------------------------- specifications
eps, a, m, Q, X = sp.symbols("epsilon a m Q X")


@pytest.mark.parametrize(("entry", "expected"), [
    pytest.param((M_S, S), Spec(M_S, S, SpecKind.UPPER), id="pair-is-upper"),
    pytest.param((M_S, S, "upper"), upper(M_S, S), id="upper"),
    pytest.param((eps, R_d, "lower"), Spec(eps, R_d, SpecKind.LOWER), id="lower"),
    pytest.param((a, S, "equal"), Spec(a, S, SpecKind.EQUAL), id="equal"),
    pytest.param((eps, Q, "worst", X, m), Spec(eps, Q, SpecKind.WORST, over=X, radius=m), id="worst"),
    pytest.param(lower(eps, R_d), Spec(eps, R_d, SpecKind.LOWER), id="spec-stays"),
])
def test_tagged_tuples_become_specs(entry, expected):
    assert as_spec(entry) == expected
    form = Inequality(M_S, ">=", sp.Integer(1), specs=(entry,))
    assert form.specs == (expected,) and all(isinstance(x, Spec) for x in form.specs)


@pytest.mark.parametrize("entry", [
    pytest.param((M_S,), id="one-element"),
    pytest.param((M_S, S, "above"), id="unknown-kind"),
    pytest.param((M_S, S, "upper", X), id="four-elements"),
    pytest.param((eps, Q, "worst"), id="worst-without-class"),
    pytest.param((eps, Q, "worst", X), id="worst-without-radius"),
    pytest.param((eps, Q, "lower", X, m), id="lower-with-class"),
    pytest.param((M_S, S, sp.Symbol("upper")), id="kind-a-symbol"),
])
def test_bad_specification_tuples_are_refused_by_name(entry):
    with pytest.raises(InvalidValue, match="a specification is") as exc:
        Inequality(M_S, ">=", sp.Integer(1), specs=(entry,))
    assert repr(entry) in str(exc.value)


def test_a_specification_is_a_spec_or_a_tuple():
    with pytest.raises(InvalidArgument, match="got Symbol M_S"):
        Inequality(M_S, ">=", sp.Integer(1), specs=(M_S,))


@pytest.mark.parametrize("build", [
    pytest.param(lambda: Spec(eps, Q, SpecKind.WORST), id="worst-without-over"),
    pytest.param(lambda: Spec(eps, Q, "worst", over=X), id="worst-without-radius"),
    pytest.param(lambda: Spec(M_S, S, SpecKind.UPPER, over=X, radius=m), id="upper-with-class"),
    pytest.param(lambda: Spec(M_S, S, "sideways"), id="unknown-kind"),
])
def test_spec_validation(build):
    with pytest.raises(InvalidValue):
        build()


def test_constructors_and_the_spec_maps():
    form = Inequality(M_S, ">=", sp.Integer(1),
                      specs=(upper(M_S, S), lower(eps, R_d), equal(a, T), worst(m, Q, X, M_T)))
    assert [x.kind for x in form.specs] == ["upper", "lower", "equal", "worst"]
    assert form.spec_map == {M_S: S, a: T}
    assert form.lower_spec_map == {eps: R_d, a: T}
    assert form.equal_spec_map == {a: T}
    assert form.worst_specs == ((m, Q, X, M_T),)
    assert Spec(eps, Q, "worst", X, m).kind is SpecKind.WORST  # a kind's name is converted


def test_catalog_specifications_are_specs():
    """The catalog writes its specifications with the constructors; the recipes read them typed."""
    assert get("haptic.theta_s_feasibility").printed.specs == (upper(M_Theta, Theta), upper(M_S, S))
    (spec,) = get("tradeoff.prop621_11").printed.specs
    assert spec.kind is SpecKind.WORST and str(spec.over) == "P_e" and str(spec.radius) == "m"
