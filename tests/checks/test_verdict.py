"""Verdicts are computed, never declared: the rules of hapticsym.checks.verdict."""

from __future__ import annotations

import sympy as sp

from hapticsym.checks.randomized import RandomSettings
from hapticsym.checks.verdict import judge
from hapticsym.derivations import IdentityClaim, Inequality, Kind, KnownErratum, Record, get
from hapticsym.derivations.recipes.derive import Express
from hapticsym.derivations.symbols import M_S, M_Theta, P, R_d, S, T, Theta

SETTINGS = RandomSettings(max_examples=30)


def _rec(printed, **kw):
    base = dict(key="test.record", label="(0.0)", chapter=3, kind=Kind.IDENTITY, statement="test",
                context="haptic", printed=printed, section="test")
    base.update(kw)
    return Record(**base)


def test_true_identity_is_verified():
    v = judge(_rec(IdentityClaim(S + T, sp.Integer(1))), SETTINGS)
    assert v.status == "verified"
    assert v.methods == ["exact", "randomized"]


def test_declared_erratum_that_holds_is_failed():
    v = judge(_rec(IdentityClaim(S + T, sp.Integer(1)), erratum=KnownErratum("wrong claim", "none")), SETTINGS)
    assert v.status == "failed"
    assert "declared an erratum" in v.note


def test_undeclared_mismatch_is_failed_with_counterexample():
    v = judge(_rec(IdentityClaim(S - T, sp.Integer(1))), SETTINGS)
    assert v.status == "failed"
    assert v.counterexample is not None


def test_declared_mismatch_is_an_erratum_with_the_corrected_form():
    rec = _rec(IdentityClaim(Theta, P * S / R_d + 1), erratum=KnownErratum("sign of the 1", "none"))
    v = judge(rec, SETTINGS)
    assert v.status == "erratum"
    assert v.counterexample is not None
    assert sp.simplify(rec.derived.rhs - (P * S / R_d - 1)) == 0


class _WrongRecipe(Express):
    def derive(self, record):
        return IdentityClaim(record.printed.lhs, record.printed.rhs + 1)


def test_a_broken_derivation_is_failed():
    v = judge(_rec(IdentityClaim(S + T, sp.Integer(1)), recipe=_WrongRecipe()), SETTINGS)
    assert v.status == "failed"
    assert "derived form does not hold" in v.note


def test_inconsistent_definition_is_failed():
    rec = _rec(IdentityClaim(S, 1 / (1 - P)), kind=Kind.DEFINITION, consistency=IdentityClaim(S, 1 / (1 - P)))
    assert judge(rec, SETTINGS).status == "failed"
    ok = _rec(IdentityClaim(S, 1 / (1 + P)), kind=Kind.DEFINITION)
    assert judge(ok, SETTINGS).status == "definition"


def test_checkers_disagreeing_is_failed():
    # weaker than (3.4) and true, but not the inequality the triangle calculus derives:
    # the exact checker cannot confirm it, the randomized one cannot refute it.
    base = get("haptic.theta_s_feasibility")
    weak = Inequality(M_Theta + sp.Abs(P / R_d) * M_S, ">=", sp.Rational(1, 2), specs=base.printed.specs)
    rec = _rec(weak, kind=Kind.INEQUALITY, recipe=base.recipe, hypotheses=base.hypotheses)
    v = judge(rec, SETTINGS)
    assert v.status == "failed"
    assert "disagree" in v.note
