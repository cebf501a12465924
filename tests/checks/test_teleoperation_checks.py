"""The checker mechanisms added for Chapters 5-6 reject wrong forms: joint limits, exact-magnitude
and worst-case specifications, interval bounds, and the unprinted-data verdict."""

from __future__ import annotations

import dataclasses

import sympy as sp

from hapticsym.checks import judge
from hapticsym.checks.exact import check_exact
from hapticsym.checks.randomized import RandomSettings, check_randomized
from hapticsym.derivations import get
from hapticsym.derivations.models.teleoperation import S_STAR, Z_E, A, B, P_e, P_h, P_m, P_s, T_m, T_ms, T_s, Theta_h
from hapticsym.derivations.models.teleoperation import Theta_star as Q
from hapticsym.derivations.recipes.bounds import IntervalBound, TriangleBound, WorstCaseBound
from hapticsym.derivations.statements.forms import Inequality, LimitClaim
from hapticsym.derivations.statements.record import Hypothesis, Kind, Record

SETTINGS = RandomSettings(max_examples=40)
a, a_l, a_u, m, eps = sp.symbols("a a_l a_u m epsilon", positive=True)


def _record(form, recipe=None, hypotheses=()) -> Record:
    return Record(key="test.teleop", label="test", chapter=5, kind=Kind.CLAIM, statement="a wrong form",
                  context="teleoperator", printed=form, recipe=recipe, hypotheses=hypotheses, section="test",
                  source="test")


def _both_reject(form, record) -> None:
    ex, rnd = check_exact(form, record), check_randomized(form, record, SETTINGS)
    assert not ex.holds, ex.detail
    assert not rnd.holds and rnd.counterexample is not None


def test_joint_limit_flipped_sign_and_swapped_symbol_are_rejected():
    right = LimitClaim(Theta_h, (T_m, T_s), sp.oo, 1 / (B * P_e))
    rec = _record(right)
    assert check_exact(right, rec).holds and check_randomized(right, rec, SETTINGS).holds
    _both_reject(dataclasses.replace(right, value=-1 / (B * P_e)), rec)
    _both_reject(dataclasses.replace(right, value=1 / (B * P_h)), rec)


def test_joint_limit_in_one_variable_only_is_not_the_joint_limit():
    """Theta_h -> 1/(B P_e) needs both T_m and T_s large: moving T_m alone leaves T_se, not P_e."""
    form = LimitClaim(Theta_h, T_m, sp.oo, 1 / (B * P_e))
    _both_reject(form, _record(form))


def test_exact_magnitude_specification_rejects_a_wrong_bound():
    spec = ((a, Z_E, "equal"),)
    wrong = Inequality(sp.Abs(Q), "<=", a / (1 + a), specs=spec)  # the lower bound of (5.25) used as upper
    _both_reject(wrong, _record(wrong, TriangleBound(Q, (Z_E,), "upper", anchor="(5.21)")))


def test_interval_bound_rejects_the_wrong_end_of_the_interval():
    hyp = (Hypothesis("a_u < 1", conditions=(sp.StrictLessThan(a_u, 1),)),)
    specs = ((a_l, Z_E, "lower"), (a_u, Z_E, "upper"))
    wrong = Inequality(sp.Abs(Q), "<=", a_l / (1 - a_l), specs=specs)  # a_l for a_u
    rec = _record(wrong, IntervalBound(Q, (Z_E,), "upper", Z_E, (a_l, a_u), anchor="(5.21)"), hyp)
    assert rec.derived.rhs == a_u / (1 - a_u) or sp.simplify(rec.derived.rhs - a_u / (1 - a_u)) == 0
    _both_reject(wrong, rec)


def test_worst_case_specification_rejects_a_doubled_bound():
    spec = ((eps, Q, "worst", P_e, m),)
    wrong = Inequality(sp.Abs(S_STAR[0, 0]), ">=", 2 * m * (1 + eps) / eps * sp.Abs(1 / P_m), specs=spec,
                       given=((A, sp.Integer(1)),))
    rec = _record(wrong, WorstCaseBound(S_STAR[0, 0], (P_m, P_s), Z_E, T_ms, anchor="(6.7)"))
    assert sp.simplify(rec.derived.rhs - m * (1 + eps) / eps / sp.Abs(P_m)) == 0
    _both_reject(wrong, rec)


def test_unprinted_data_claims_are_reported_not_verified():
    rec = get("teleop.sbw_unity_a")
    v = judge(rec, SETTINGS)
    assert v.status == "unprinted-data" and v.note.startswith("reproduced with the chosen data")
    moved = dataclasses.replace(rec, printed=dataclasses.replace(rec.printed, value=sp.Float("3.0")))
    v2 = judge(moved, SETTINGS)
    assert v2.status == "unprinted-data" and v2.note.startswith("not reproduced with the chosen data")


def _lhs_swapped(rec, name: str, reciprocal: bool = False) -> Inequality:
    q = next(x for x in rec.model.symbols if str(x) == name)
    return dataclasses.replace(rec.derived, lhs=sp.Abs(1 / q if reciprocal else q))


def test_inequality_search_aims_the_compared_quantity_and_draws_free_signals():
    """Mutants of Proposition 5.4.1 the search missed: a quantity outside the specification (Theta_e, and the
    signal u_s, whose x_m and x_s are now drawn) or 1/|Theta^*| (large only near Z_E = -1: the aimed phases
    0 and pi are drawn exactly) must be small somewhere; solving for a primitive makes it so."""
    rec = get("teleop.prop541_lower")
    for name, recip in (("Theta_e", False), ("u_s", False), ("Theta^*", True)):
        out = check_randomized(_lhs_swapped(rec, name, recip), rec, SETTINGS)
        assert not out.holds and out.counterexample is not None, (name, out.detail)
    assert check_randomized(rec.derived, rec, SETTINGS).holds


def test_a_mutant_implied_by_the_specification_is_equivalent():
    """|Z_E| >= a_l/(1 + a_l) holds for every Z_E of class E (|Z_E| >= a_l): equivalent, decided exactly."""
    from hapticsym.checks.mutate import Mutant, mutant_holds

    rec = get("teleop.prop541_lower")
    ok, why = mutant_holds(Mutant(rec.key, "test", "by hand", _lhs_swapped(rec, "P_e/T_ms")), rec)
    assert ok and "specification" in why
    ok, _ = mutant_holds(Mutant(rec.key, "test", "by hand", _lhs_swapped(rec, "Theta_e")), rec)
    assert not ok
