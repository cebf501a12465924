"""Messages show numbers to 6 significant digits; the exact values stay in the exception's attributes.

Issue 16, item 13: the Section 4.4 filter carries ``tau = 1/(2 pi 185)`` with ``pi`` to 40 digits,
so a message that printed an expression with ``tau`` in it quoted a 40-digit rational.  Each row
below triggers one message of the algebra, the recipes or the context with an input carrying such
rationals, and asserts that the message has no run of more than 8 digits while the named attribute
keeps the exact value (its long digits included).
"""

from __future__ import annotations

import pickle
import re

import pytest
import sympy as sp

from hapticsym.derivations.errors import HapticsymError, format_value
from hapticsym.derivations.examples.section_4_4 import F44, PI40, TAU44
from hapticsym.derivations.symbols import omega, s

x, y, k = sp.symbols("x y k")
#: an identically zero polynomial that sympy leaves unexpanded (so the denominator stays "there")
ZERO = (s + 1) ** 2 - s**2 - 2 * s - 1
#: a run of more than 8 significant digits (leading zeros, as in 0.000860297, are not significant)
LONG = re.compile(r"[1-9]\d{8,}")


def _has_long_digits(value: object) -> bool:
    """True if ``value``, printed in full (``str``), has a run of more than 8 digits: it is unrounded."""
    return bool(LONG.search(str(value)))


def _call(fn, *args, **kwargs):
    return lambda: fn(*args, **kwargs)


def _cases():
    from hapticsym.derivations.algebra import rational as R
    from hapticsym.derivations.algebra.axis_rational import ratfunc_of
    from hapticsym.derivations.algebra.field import QQ_S, to_field
    from hapticsym.derivations.algebra.frequency import magnitude_polynomials, phase_margin
    from hapticsym.derivations.algebra.integrals import evaluate_side
    from hapticsym.derivations.algebra.passivity import is_passive
    from hapticsym.derivations.algebra.polynomials import _real_sign, routh_first_column
    from hapticsym.derivations.algebra.quadrature import integrate, numeric_range
    from hapticsym.derivations.algebra.root_functionals import rational_parts
    from hapticsym.derivations.algebra.side_plans import SidePlan
    from hapticsym.derivations.algebra.suprema import axis_sup
    from hapticsym.derivations.algebra.timeresp import step_response
    from hapticsym.derivations.models.context import Context, Solution
    from hapticsym.derivations.models.context_registry import get_context
    from hapticsym.derivations.recipes import derive as D
    from hapticsym.derivations.recipes import triangle as T
    from hapticsym.derivations.recipes.bounds import box_minimum
    from hapticsym.derivations.recipes.measure import second_order_measures
    from hapticsym.derivations.statements import authoring
    from hapticsym.derivations.statements.specs import Spec, as_spec

    ident = lambda e: e  # noqa: E731 - the resolver of an expression that names no quantity
    zoo_f = F44 + sp.zoo * s
    P = sp.Symbol("P")
    on_f44 = {P: ratfunc_of(F44, {})}

    def side(expr, leaves=None):  # plan one side of an integral relation in P; evaluate it on P = F44 if asked
        plan = SidePlan(expr, ident, frozenset({P}), ())
        return plan if leaves is None else plan.evaluate(leaves, {}, "scipy", 1e-7)

    two_roots = Context("two_roots", (x,), {y: Solution(sp.Eq(y**2, TAU44), y, "(t)")})
    haptic = get_context("haptic")
    joint = (x - TAU44) * (y - TAU44) / ((x - TAU44) ** 2 + (y - TAU44) ** 2)
    return [
        # (id, call, attribute, exact value or None when only "unrounded" is asserted)
        ("require_rational-nonrational", _call(R.require_rational, F44 + sp.exp(TAU44 * s)), "expr", None),
        ("require_rational-offending", _call(R.require_rational, F44 + sp.exp(TAU44 * s)), "offending",
         sp.exp(TAU44 * s)),
        ("numerator-undefined", _call(R.numerator, zoo_f), "expr", None),
        ("numerator-zero-denominator-symengine", _call(R.numerator, F44 / ZERO, method="symengine"), "expr", None),
        ("numerator-zero-denominator-sympy", _call(R.numerator, F44 / ZERO, method="sympy"), "expr", None),
        ("polynomials-not-rational-in-var", _call(R.polynomials, F44 + sp.sqrt(s), s), "expr", None),
        ("is_identically_zero-undefined", _call(R.is_identically_zero, zoo_f, method="flint"), "expr", None),
        ("rational_limit-zero-denominator", _call(R.rational_limit, F44 / ZERO, s, sp.oo), "expr", None),
        ("joint_limit-irregular-point", _call(R.joint_limit, joint, [x, y], TAU44), "point", TAU44),
        ("evaluate_side-limit-not-at-infinity", _call(evaluate_side, sp.Limit(F44, s, 0), ident), "limit",
         sp.Limit(F44, s, 0)),
        ("evaluate_side-infinite-limit", _call(evaluate_side, sp.Limit(s * F44, s, sp.oo), ident), "limit",
         sp.Limit(s * F44, s, sp.oo)),
        ("evaluate_side-keeps-symbols", _call(evaluate_side, k * TAU44, ident), "expr", k * TAU44),
        ("side_plan-limit-not-at-infinity", _call(side, sp.Limit(F44 * P, s, 0)), "limit", sp.Limit(F44 * P, s, 0)),
        ("side_plan-integrand-keeps-symbols", _call(side, sp.Integral(TAU44 * k * omega + sp.Abs(P), (omega, 0, 1))),
         "integrand", TAU44 * k * omega + sp.Abs(P)),
        ("side_plan-infinite-limit", _call(side, sp.Limit(s * P + TAU44, s, sp.oo), on_f44), "limit",
         sp.Limit(s * P + TAU44, s, sp.oo)),
        ("side_plan-keeps-symbols", _call(side, TAU44 * k + sp.Limit(P, s, sp.oo), on_f44), "expr",
         TAU44 * k + sp.Limit(P, s, sp.oo)),
        ("side_plan-division-by-zero", _call(side, sp.Integral(sp.Abs(TAU44 * P / (P - F44)), (omega, 0, 1)), on_f44),
         "expr", None),
        ("side_plan-divergent-integral", _call(side, sp.Integral(TAU44 / omega, (omega, 0, 1)), on_f44), "integrand",
         TAU44 / omega),
        ("ratfunc_of-not-rational", _call(ratfunc_of, sp.exp(TAU44 * s), {}), "expr", sp.exp(TAU44 * s)),
        ("to_field-unsupported", _call(to_field, sp.exp(TAU44 * s), {s: QQ_S.gens[0]}), "expr",
         sp.exp(TAU44 * s)),
        ("magnitude_polynomials-symbolic-coefficient", _call(magnitude_polynomials, k * F44), "coefficient", None),
        ("phase_margin-no-crossover", _call(phase_margin, TAU44 / (s + 1)), "loop", TAU44 / (s + 1)),
        ("is_passive-irrational-coefficient", _call(is_passive, sp.pi * F44), "expr", sp.pi * F44),
        ("routh-irrational-coefficient", _call(routh_first_column, [1, sp.sqrt(2) * TAU44]), "coefficient",
         sp.sqrt(2) * TAU44),
        ("real_sign-undecidable", _call(_real_sign, sp.I * TAU44), "value", sp.I * TAU44),
        ("numeric_range-symbolic", _call(numeric_range, k + TAU44, 1, {}), "lower", k + TAU44),
        ("integrate-divergent", _call(integrate, TAU44 / omega, 0, 1, ident, {}, "scipy", 1e-7), "integrand",
         TAU44 / omega),
        ("integrate-keeps-symbols", _call(integrate, TAU44 * k * omega, 0, 1, ident, {}, "scipy", 1e-7),
         "integrand", TAU44 * k * omega),
        ("axis_sup-empty-range", _call(axis_sup, TAU44 * omega, 2 * TAU44, TAU44, ident, {}), "lower", 2 * TAU44),
        ("rational_parts-symbolic-coefficients", _call(rational_parts, k * F44), "transfer_function", k * F44),
        ("step_response-improper", _call(step_response, F44 * s, [0.1]), "transfer_function", F44 * s),
        ("step_response-pole-at-origin", _call(step_response, F44 / s, [0.1]), "transfer_function", F44 / s),
        ("upper_bound-no-magnitude-bound", _call(T.upper_bound, sp.exp(TAU44 * x), {k: x}), "expr",
         sp.exp(TAU44 * x)),
        ("lower_bound-no-magnitude-bound", _call(T.lower_bound, sp.exp(TAU44 * x), {k: x}), "expr",
         sp.exp(TAU44 * x)),
        ("relation_margin-not-an-inequality", _call(T._relation_margin, sp.Eq(x, TAU44)), "relation",
         sp.Eq(x, TAU44)),
        ("square_side-not-nonnegative", _call(D._square_side, x - TAU44), "expr", x - TAU44),
        ("condition_polynomial-unsupported", _call(D.condition_polynomial, haptic, sp.And(x > TAU44, y > 0), (), True),
         "condition", sp.And(x > TAU44, y > 0)),
        ("context-two-solutions", _call(lambda: two_roots.env().resolve(y)), "equation", sp.Eq(y**2, TAU44)),
        ("context-two-solutions-listed", _call(lambda: two_roots.env().resolve(y)), "solutions", None),
        ("box_minimum-not-multilinear", _call(box_minimum, TAU44 * x**2 - 1, [x], ()), "expr", None),
        ("box_minimum-factor-sign", _call(box_minimum, (k - TAU44) * x, [x], ()), "factor", None),
        ("second_order_measures-not-second-order", _call(second_order_measures, F44), "transfer_function", None),
        ("spec-radius-without-class", _call(Spec, TAU44, x, "upper", None, TAU44), "radius", TAU44),
        ("spec-entry-shape", _call(as_spec, (TAU44, x, "worst")), "entry", (TAU44, x, "worst")),
        ("spec-entry-not-a-tuple", _call(as_spec, [TAU44, x]), "entry", None),
        ("model-equation-free-term", _call(authoring.model, "m16", [sp.Eq(y, TAU44 * x + TAU44)], [y], [x]),
         "equation", sp.Eq(y, TAU44 * x + TAU44)),
        ("solution-not-an-equation", _call(authoring.solution, TAU44 * x, x, "o"), "equation", TAU44 * x),
    ]


CASES = _cases()


@pytest.mark.parametrize("call, attribute, exact", [c[1:] for c in CASES], ids=[c[0] for c in CASES])
def test_message_is_short_and_the_value_exact(call, attribute, exact):
    with pytest.raises(HapticsymError) as info:
        call()
    err = info.value
    assert not LONG.search(str(err)), str(err)
    value = getattr(err, attribute)
    assert err.values[attribute] is value
    assert _has_long_digits(value), value  # the unrounded 40-digit rational is kept
    if exact is not None:
        assert value == exact or sp.simplify(value - exact) == 0, (value, exact)


def test_the_value_survives_pickling():
    from hapticsym.derivations.algebra.rational import require_rational

    with pytest.raises(HapticsymError) as info:
        require_rational(F44 + sp.exp(TAU44 * s))
    back = pickle.loads(pickle.dumps(info.value))
    assert str(back) == str(info.value) and back.offending == sp.exp(TAU44 * s)


def test_messages_show_the_tau_of_section_4_4_to_6_digits():
    from hapticsym.derivations.algebra.frequency import phase_margin
    from hapticsym.derivations.errors import NoGainCrossover

    with pytest.raises(NoGainCrossover) as info:
        phase_margin(TAU44 / (s + 1))
    assert format_value(TAU44) in str(info.value) and format_value(TAU44).startswith("0.000860")
    assert _has_long_digits(PI40)


def test_lists_in_messages_are_shortened_entry_by_entry():
    assert format_value([TAU44, sp.Rational(1, 2)]) == f"[{format_value(TAU44)}, 1/2]"
    assert format_value((TAU44,)) == f"({format_value(TAU44)},)"
    assert not LONG.search(format_value([sp.Eq(x, TAU44), F44]))
