"""Declarations refused when made (issue 16): the user's file and line first, the bad value named."""

from __future__ import annotations

import pytest
import sympy as sp

from hapticsym.derivations import authoring
from hapticsym.derivations.errors import HapticsymError, InvalidArgument, InvalidValue
from hapticsym.derivations.statements.declarations import equation_problem, form_problem, undeclared_symbols
from hapticsym.derivations.statements.registry import records

y, u, x, f, z, s = sp.symbols("y u x f z s")
P, E, k, b, R, Q = sp.symbols("P E k b R Q")
EQS = [sp.Eq(y, P*(f - u)), sp.Eq(u, (k + b*s)*(y - x)), sp.Eq(x, E*u)]


@pytest.fixture
def coupler():
    """A registered context ``t16.coupler`` (primitives E, P, b, k; quantity R), forgotten after the test."""
    with authoring.scratch():
        loop = authoring.model("t16_coupler", EQS, signals=[y, u, x], inputs=[f])
        authoring.context("t16.coupler", {R: authoring.response(loop, y, f)})
        yield


GOOD = 1/P + 1/(E + 1/(k + b*s))


@pytest.mark.parametrize(("declare", "error", "message"), [
    (lambda: authoring.identity("t16.q", "(T.1)", 1/R, GOOD + Q, context="t16.coupler"), InvalidValue,
     "Q is not declared by context 't16.coupler' (primitives: E, P, b, k; quantities: R)"),
    (lambda: authoring.identity("t16.qg", "(T.2)", 1/R, GOOD, context="t16.coupler", given={P: Q}), InvalidValue,
     "Q is not declared by context 't16.coupler'"),
    (lambda: authoring.identity("t16.none", "(T.3)", sp.Eq(R, P), None, context="t16.coupler"), InvalidArgument,
     "the left-hand side is Eq(R, P) (Equality); expected a sympy expression"),
    (lambda: authoring.identity("t16.none2", "(T.4)", R, None, context="t16.coupler"), InvalidArgument,
     "the right-hand side is None (NoneType); expected a sympy expression"),
    (lambda: authoring.limit("t16.inf", "(T.5)", R, P, "infinity", 0, context="t16.coupler"), InvalidValue,
     "the limit point is the string 'infinity'; expected a number, sympy.oo or -sympy.oo"),
    (lambda: authoring.limit("t16.sym", "(T.6)", R, P, sp.Symbol("infinity"), 0, context="t16.coupler"),
     InvalidArgument, "the limit point is infinity (Symbol); expected a number, sympy.oo or -sympy.oo"),
    (lambda: authoring.limit("t16.var", "(T.7)", R, Q, sp.oo, 0, context="t16.coupler"), InvalidValue,
     "Q is not declared by context 't16.coupler'"),
    (lambda: authoring.model("t16_bad", EQS[:2] + [sp.Eq(x, E*u + z)], signals=[y, u, x], inputs=[f]),
     InvalidValue, "model 't16_bad': equation 3 (x = E*u + z): the term z is free of the signals [y, u, x] and "
                   "inputs [f] (is z an undeclared signal or input?)"),
    (lambda: authoring.model("t16_const", EQS[:2] + [sp.Eq(x, E*u + 1)], signals=[y, u, x], inputs=[f]),
     InvalidValue, "equation 3 (x = E*u + 1): the term 1 is free of the signals [y, u, x] and inputs [f] "
                   "(a constant term)"),
], ids=["identity-undeclared-symbol-Q", "given-value-undeclared-Q", "identity-lhs-is-an-equation-rhs-None",
        "identity-rhs-None", "limit-point-string-infinity", "limit-point-symbol", "limit-var-undeclared",
        "model-undeclared-signal-z", "model-constant-term"])
def test_bad_declaration_is_refused_at_the_users_line(coupler, declare, error, message):
    with pytest.raises(error) as info:
        declare()
    text = str(info.value)
    assert message in text
    assert text.startswith(f"{__file__}:")  # the call in this file, not hapticsym's authoring module
    assert str(info.traceback[-1].path) == __file__  # the traceback ends at the user's line too


def test_a_declared_symbol_is_accepted(coupler):
    rec = authoring.identity("t16.good", "(T.8)", 1/R, GOOD, context="t16.coupler")
    assert rec.key == "t16.good"


def test_every_catalog_record_passes_the_declaration_checks():
    bad = {r.key: form_problem(r.printed) for r in records() if r.printed is not None and form_problem(r.printed)}
    assert bad == {}


def test_undeclared_symbols_lists_them_sorted(coupler):
    from hapticsym.derivations.models.context_registry import get_context
    from hapticsym.derivations.statements.forms import IdentityClaim

    assert undeclared_symbols(IdentityClaim(R + z, Q), get_context("t16.coupler")) == [Q, z]
    assert undeclared_symbols(IdentityClaim(R, GOOD), get_context("t16.coupler")) == []


def test_equation_problem_accepts_a_linear_equation():
    assert all(equation_problem(e, [y, u, x], [f]) == "" for e in EQS)


def test_errors_are_the_packages_own(coupler):
    with pytest.raises(HapticsymError):
        authoring.identity("t16.none3", "(T.9)", R, None, context="t16.coupler")
