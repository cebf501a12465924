"""Randomized check of an inequality on the jw axis, for random admissible bounds.

A case draws a frequency, the plants, a slack above each specified magnitude (``|q| <= M``: any
``M`` from ``|q|`` up), the free bounds of their box, a fraction below each lower bound
(``|R_d| >= epsilon``, the class (4.14)), and the complex values of the free signals of the
compared quantities (``x_m``, ``x_s`` of ``u'_s`` (5.9)).  Often, a case is *aimed*: ``C`` near
the singular value ``1/R_d - 1/P``, or a specified quantity at ``r e^{j phi}`` and a compared
quantity at ``rho e^{j phi}`` (the phases 0 and pi, where the triangle-inequality bounds are
tight), by solving for one of their primitives.  A worst-case specification
(``sup_{|X| <= m} |Q| <= eps``, Proposition 6.2.1) gets its least ``eps``.
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

import mpmath
import sympy as sp

from hapticsym.checks.outcome import Counterexample
from hapticsym.checks.randomized.driver import _Degenerate, _search, randomized
from hapticsym.checks.randomized.helpers import (
    _fmt,
    _LazyReport,
    _needed_primitives,
    _point_report,
    _strategy,
    _tol,
    _values,
)
from hapticsym.derivations.errors import CheckError, DerivationError
from hapticsym.derivations.models.context import LimitOf
from hapticsym.derivations.models.numeric_env import NumericEnv, mobius_fit, mobius_root
from hapticsym.derivations.statements.forms import Inequality
from hapticsym.derivations.symbols import C, P, R_d, omega, s

__all__: list[str] = []


def _free_bounds(form: Inequality, record) -> list[sp.Symbol]:
    ctx = record.model
    syms = set()
    for e in form.expressions():
        syms |= sp.sympify(e).free_symbols
    given = form.given_map
    specs = form.spec_map
    return sorted((x for x in syms if x not in given and x not in specs and not ctx.knows(x)
                   and x not in (s, omega)), key=sp.default_sort_key)


def _bounded_by_one(sym: sp.Symbol, conditions) -> bool:
    return any(isinstance(c, (sp.StrictLessThan, sp.LessThan)) and c.lhs == sym and c.rhs == 1 for c in conditions)


def _numeric_condition(cond, env: NumericEnv) -> bool:
    """Numeric truth of a hypothesis condition (``M_Theta < 1``, ``Ne(P, R_d)``)."""
    a, b = env.evaluate(cond.lhs), env.evaluate(cond.rhs)
    if isinstance(cond, sp.Ne):
        return a != b
    if isinstance(cond, sp.Eq):
        return a == b
    a, b = mpmath.re(a), mpmath.re(b)
    return bool({sp.StrictLessThan: a < b, sp.LessThan: a <= b,
                 sp.StrictGreaterThan: a > b, sp.GreaterThan: a >= b}[type(cond)])


# ---------------------------------------------------------------- aims and the worst case
def _aim_at(ctx, vals: dict, given: dict, q, xs: tuple, target, report: dict) -> None:
    """Solve ``q = target``, in place, for the first primitive of ``xs`` that moves ``q``.

    A dependency may be formal only (Theta_e does not change with P_s); ``DerivationError`` if no
    primitive moves ``q``.
    """
    for i, x in enumerate(xs):
        try:
            vals[x] = mobius_root(lambda v, x=x: NumericEnv(ctx, {**vals, x: v}, given).value(q), vals[x], target,
                                  what=f"{q} = {target}")
        except DerivationError:
            if i == len(xs) - 1:
                raise
            continue
        report[str(x)] = f"solved for {q} = {_fmt(target)}, value {_fmt(vals[x])}"
        return


def _aimed_phase(u: Fraction) -> mpmath.mpc:
    """A unit phase ``e^{j phi}`` for ``u`` in [-1/2, 1/2].

    Exactly -1 (u < -1/4) or 1 (u > 1/4), the phases where the triangle-inequality bounds are tight, and any
    phase in between (``phi = 4 pi u``).
    """
    if u < Fraction(-1, 4):
        return mpmath.mpc(-1)
    if u > Fraction(1, 4):
        return mpmath.mpc(1)
    return mpmath.expjpi(4 * mpmath.mpf(u.numerator) / u.denominator)


def _aims(ctx, quantities: list, drawn: set, avoid: set = frozenset()) -> list[tuple]:
    """``[(q, (x, ...)), ...]``: each quantity (not a primitive) with the drawn primitives it depends on.

    To be solved for in this order: those outside ``avoid`` (the specified quantities' own, which the aim
    would move) first, each group last name first.
    """
    out = []
    for q in dict.fromkeys(quantities):
        if q in ctx.quantities:
            deps = sorted(ctx.dependencies(q) & drawn, key=lambda x: (x in avoid, sp.default_sort_key(x)))
            deps = [x for x in deps if x not in avoid][::-1] + [x for x in deps if x in avoid][::-1]
            if deps:
                out.append((q, tuple(deps)))
    return out


def _worst_case(env: NumericEnv, q, x, m) -> mpmath.mpf:
    """``sup |q|`` over ``|x| <= m`` for ``q`` linear-fractional in ``x`` (a closed-loop map in one block).

    ``q = (a x + b)/(c x + 1)`` is fitted from three evaluations and confirmed at a fourth; a
    pole ``x = -1/c`` in the closed disk makes the supremum infinite (``_Degenerate``: no finite
    ``eps`` meets the hypothesis).  Otherwise ``q`` maps the disk onto a disk (maximum modulus
    on the boundary circle), whose image is the circle through the images of three points of
    ``|x| = m``: the supremum is ``|center| + radius`` of that circle.
    """
    def val(v):
        return env.with_values({x: v}).evaluate(q)

    a, b, c = mobius_fit(val, m * mpmath.mpc("0.4", "0.3"))
    v4 = m * mpmath.mpc("-0.35", "0.55")
    ref = val(v4)
    if abs(ref - (a * v4 + b) / (c * v4 + 1)) > mpmath.mpf(10) ** (-(mpmath.mp.dps // 2)) * (1 + abs(ref)):
        raise CheckError(f"a worst-case specification needs {q} linear-fractional in {x}")
    if c != 0 and abs(-1 / c) <= m * (1 + mpmath.mpf(10) ** -9):
        raise _Degenerate("the class contains a pole of the worst-case quantity: no finite bound")
    w1, w2, w3 = (val(m * mpmath.expjpi(mpmath.mpf(2 * k) / 3)) for k in range(3))
    # circumcenter of three points in the complex plane
    d = 2 * mpmath.im(mpmath.conj(w2 - w1) * (w3 - w1))
    if abs(d) <= mpmath.mpf(10) ** (-(mpmath.mp.dps // 2)) * (1 + abs(w1) + abs(w2) + abs(w3)) ** 2:
        return max(abs(w1), abs(w2), abs(w3))  # a constant map (or a line: excluded, no pole on the circle)
    z2, z3 = w2 - w1, w3 - w1
    center = w1 + 1j * (z2 * abs(z3) ** 2 - z3 * abs(z2) ** 2) / d
    return abs(center) + abs(w1 - center)


# ---------------------------------------------------------------- the cases of one inequality
@dataclass(frozen=True)
class _InequalityPlan:
    """What every case of one inequality draws and aims at (fixed for the whole search)."""

    ctx: object
    given: dict
    conds: list
    equal: dict
    lowers: dict
    worst: tuple
    free: list
    near: bool
    signals: list
    spec_items: list
    aims: list
    side_aims: list


def _inequality_plan(form: Inequality, record) -> tuple[_InequalityPlan, list]:
    """The plan of the cases of ``form`` and the extras each case draws after the plants."""
    ctx = record.model
    given = form.given_map
    specs = form.spec_map
    conds = record.hypothesis_conditions()
    equal = form.equal_spec_map
    lowers = {m: q for m, q in form.lower_spec_map.items() if m not in equal}
    worst = form.worst_specs
    free = [m for m in _free_bounds(form, record) if m not in lowers and m not in {w[0] for w in worst}]
    free += [w[3] for w in worst if w[3] not in free and w[3] not in specs and w[3] not in lowers]
    near = {P, C, R_d} <= _needed_primitives(form, record)
    # the free signals of the quantities compared (x_m, x_s of u'_s (5.9)): complex values
    sides = sorted(set().union(*(sp.sympify(e).free_symbols for e in (form.lhs, form.rhs))), key=sp.default_sort_key)
    signals = sorted({d for x in sides if ctx.knows(x) and x not in given for d in ctx.dependencies(x)
                      if not ctx.knows(d) and d not in (s, omega) and d not in given and d not in specs
                      and d not in free}, key=sp.default_sort_key)
    extras = [("frequency",)] + [("slack",)] * len(specs) + [("often",), ("grid", -0.5, 0.5), ("grid", -0.5, 0.5)]
    extras += [("grid", 0, 0.999) if _bounded_by_one(m, conds) else ("grid", 0, 10) for m in free]
    extras += [("grid", 0, 0.999)] * len(lowers)
    extras += [("point",)] * len(signals)
    extras += [("grid", 0, 0.999), ("grid", -0.5, 0.5), ("grid", -0.5, 0.5)]  # a compared quantity's aim
    # the specified quantities first (half of the aimed cases), then the quantities the sides compare
    # a specified quantity is aimed at by one primitive; a quantity the sides compare by another one, which
    # the specified quantities do not depend on (both aims then hold together)
    spec_qs = list(specs.values()) + list(lowers.values())
    aims = _aims(ctx, spec_qs, _needed_primitives(form, record))[:1]
    avoid = set().union(*(ctx.dependencies(q) for q in spec_qs if ctx.knows(q)))
    # (not a limit: each of its values is a Richardson extrapolation, too slow to solve for)
    side_aims = [(q, tuple(x for x in xs if x not in avoid))
                 for q, xs in _aims(ctx, sides, _needed_primitives(form, record), avoid)
                 if xs[0] not in avoid and not isinstance(ctx.quantities[q], LimitOf)]
    plan = _InequalityPlan(ctx, given, conds, equal, lowers, worst, free, near, signals, list(specs.items()), aims,
                           side_aims)
    return plan, extras


def _inequality_values(plan: _InequalityPlan, plants: dict, w, rest: list) -> tuple:
    """The values of one case at ``s = j w`` (aimed or not) and its drawn bounds.

    Returns ``(point, vals, report, slacks, box_vals, lower_fracs)``; ``report`` says what was aimed.
    """
    ctx, given = plan.ctx, plan.given
    nspec = len(plan.spec_items)
    slacks = rest[:nspec]
    use_near, d_re, d_im = rest[nspec:nspec + 3]
    use_aim = use_near and not plan.near
    use_near = use_near and plan.near
    at = nspec + 3
    box_vals = dict(zip(plan.free, rest[at:at + len(plan.free)]))
    at += len(plan.free)
    lower_fracs = rest[at:at + len(plan.lowers)]
    at += len(plan.lowers)
    signal_vals = dict(zip(plan.signals, rest[at:at + len(plan.signals)]))
    pick, a_re, a_im = rest[-3:]
    point = mpmath.mpc(0, w)
    vals = _values(plants, point)
    vals[omega] = w
    vals.update(signal_vals)
    report = {str(x): _fmt(v) for x, v in signal_vals.items()}
    if use_near:
        c0 = 1 / vals[R_d] - 1 / vals[P]
        vals[C] = c0 * (1 + mpmath.mpc(float(d_re), float(d_im)))
        report[str(C)] = f"(1 + ({float(d_re)}) + ({float(d_im)})j) (1/R_d - 1/P), value {_fmt(vals[C])}"
    elif use_aim and plan.aims:
        # aim a specified quantity at r e^{j phi} (r in [0, 1]; the phases 0 and pi, where the
        # triangle-inequality bounds are tight, often) by solving for one of its primitives
        q, xs = plan.aims[0]
        r = mpmath.mpf(d_re.numerator) / d_re.denominator + mpmath.mpf(1) / 2
        _aim_at(ctx, vals, given, q, xs, r * _aimed_phase(d_im), report)
    if use_aim and plan.side_aims:
        # and a compared quantity at rho e^{j phi}, rho = r/(1 - r) in [0, 64] (below and above 1)
        side_aims = plan.side_aims
        q, xs = side_aims[min(int(pick * len(side_aims)), len(side_aims) - 1)]
        r = mpmath.mpf(a_re.numerator) / a_re.denominator + mpmath.mpf(1) / 2
        _aim_at(ctx, vals, given, q, xs, r / (1 - r + mpmath.mpf(1) / 64) * _aimed_phase(a_im), report)
    return point, vals, report, slacks, box_vals, lower_fracs


def _inequality_bounds(plan: _InequalityPlan, env: NumericEnv, vals: dict, slacks, box_vals: dict,
                       lower_fracs) -> dict:
    """The bounds of one case: specified, free (from their box), lower, and the worst cases."""
    bounds = {}
    for (m, q), sl in zip(plan.spec_items, slacks):  # |q| <= M: any M from |q| up; |q| = a: a = |q|
        bounds[m] = abs(env.value(q)) + (0 if m in plan.equal else mpmath.mpf(sl.numerator) / sl.denominator)
    for m, v in box_vals.items():
        bounds[m] = mpmath.mpf(v.numerator) / v.denominator
    for (m, q), fr in zip(plan.lowers.items(), lower_fracs):  # |q| >= eps: any eps up to |q|
        bounds[m] = abs(env.value(q)) * (1 - mpmath.mpf(fr.numerator) / fr.denominator)
    for eps, q, x, m in plan.worst:  # the least eps meeting sup_{|x| <= m} |q| <= eps
        bounds[eps] = _worst_case(NumericEnv(plan.ctx, {**vals, **bounds}, plan.given), q, x, bounds[m])
    return bounds


@randomized.register
def _randomized_inequality(form: Inequality, record, settings):
    plan, extras = _inequality_plan(form, record)
    strategy = _strategy(record, extras, form=form)
    tol = _tol(settings)
    ctx, given = plan.ctx, plan.given

    def predicate(example):
        plants, w, *rest = example
        point, vals, report, slacks, box_vals, lower_fracs = _inequality_values(plan, plants, w, rest)
        env = NumericEnv(ctx, vals, given)
        bounds = _inequality_bounds(plan, env, vals, slacks, box_vals, lower_fracs)
        env2 = NumericEnv(ctx, {**vals, **bounds}, given)
        for c in plan.conds:
            if c.free_symbols <= set(bounds) and not _numeric_condition(c, env2):
                raise _Degenerate("hypothesis not met")
        lhs, rhs = env2.evaluate(form.lhs), env2.evaluate(form.rhs)
        lhs, rhs = mpmath.re(lhs), mpmath.re(rhs)
        slack = lhs - rhs if form.rel == ">=" else rhs - lhs
        scale = max(mpmath.mpf(1), abs(lhs), abs(rhs))
        if slack >= -tol * scale:
            return None
        shown = {str(m): _fmt(v) for m, v in bounds.items()}
        report = _LazyReport(plants, given, report)
        return Counterexample(report, _point_report(point, True, w),
                              {**shown, "lhs": _fmt(lhs), "rhs": _fmt(rhs)})

    n, cex, detail = _search(strategy, predicate, settings, record.key)
    return "randomized", n, cex, detail
