"""Randomized check of an equivalence ``left <=> right`` of two conditions at a random point.

Sign conditions: both hold or both fail at every random case off their boundaries.  Equalities
(``Eq``/``Ne``): in the generic case both residuals are nonzero; at the boundaries, a primitive
(``via`` first) is moved until one condition holds, and the other is checked there, from two
distances (the boundary itself may be a singular point of the model).
"""

from __future__ import annotations

import mpmath
import sympy as sp

from hapticsym.checks.outcome import Counterexample
from hapticsym.checks.randomized.driver import _Degenerate, _search, randomized
from hapticsym.checks.randomized.helpers import (
    _fmt,
    _free_parameters,
    _LazyReport,
    _parameter_items,
    _parameter_values,
    _point_report,
    _strategy,
    _tol,
    _values,
)
from hapticsym.derivations.errors import CheckError, DerivationError
from hapticsym.derivations.models.numeric_env import NumericEnv, mobius_root
from hapticsym.derivations.statements.forms import Equivalence
from hapticsym.derivations.symbols import omega

__all__: list[str] = []


def _margin(cond, env: NumericEnv):
    """For ``A >= B`` (or ``<=``): the real margin that must be >= 0; for Eq/Ne: the residual."""
    a, b = env.evaluate(cond.lhs), env.evaluate(cond.rhs)
    if isinstance(cond, (sp.Eq, sp.Ne)):
        return a - b, max(mpmath.mpf(1), abs(a), abs(b))
    if isinstance(cond, (sp.GreaterThan, sp.StrictGreaterThan)):
        m = a - b
    else:
        m = b - a
    if abs(mpmath.im(m)) > mpmath.mpf(10) ** -10 * (1 + abs(m)):
        raise CheckError(f"condition {cond} is not real-valued")
    return mpmath.re(m), max(mpmath.mpf(1), abs(a), abs(b))


def _residual(cond, env: NumericEnv):
    """``lhs - rhs`` of an equality ``cond`` at ``env``: the residual of :func:`_margin`, without its scale."""
    return env.evaluate(cond.lhs) - env.evaluate(cond.rhs)


def _boundary_movers(form: Equivalence, cond: sp.Basic, record) -> list:
    """The primitives that may be moved to reach the boundary of ``cond`` (one side of ``form``).

    ``via`` first, then the other primitives ``cond`` depends on (tried when moving ``via`` does not
    reach it).
    """
    ctx = record.model
    syms = sp.sympify(cond.lhs - cond.rhs).free_symbols
    deps = set().union(*(ctx.dependencies(x) for x in syms)) & set(ctx.primitives) - set(form.given_map)
    return [form.via] + sorted(deps - {form.via}, key=sp.default_sort_key)


def _violates_nonzero(form: Equivalence, env: NumericEnv, tol) -> bool:
    """True when an expression the hypotheses assume nonzero vanishes in ``env``."""
    for expr in form.nonzero:
        try:
            v = env.evaluate(sp.sympify(expr))
        except (ZeroDivisionError, DerivationError):
            return True
        if abs(v) <= tol:
            return True
    return False


def _same_mpc(x) -> bool:
    """True when ``mpmath.mpc(x)`` is ``x`` itself, value for value (an mpc rounded to the working precision)."""
    return isinstance(x, mpmath.mpc) and mpmath.mpc(x)._mpc_ == x._mpc_


def _boundary_counterexample(form: Equivalence, ctx, given: dict, env: NumericEnv, vals: dict, movers: tuple,
                             tol, report: _LazyReport, where: str) -> Counterexample | None:
    """Both directions at the boundaries of an equivalence of equalities.

    Move a primitive (``via`` first) until one condition holds and check the other there, approaching from
    two distances.

    ``env`` is the environment of ``vals`` (the case off the boundaries).  Raises ``DerivationError``
    when no primitive reaches either condition.
    """
    reached = 0
    for name, reach, other, order in (("right", form.right, form.left, movers[0]),
                                      ("left", form.left, form.right, movers[1])):
        # every primitive that reaches this condition is tried, `via` first: the boundary `via`
        # reaches may satisfy both conditions (P -> 0 zeroes H11 and H12) while another's does not
        for mover in order:
            def g(v, mover=mover, reach=reach):
                # env's cached values that do not depend on the mover are kept (the same numbers)
                # the residual alone: the scale of _margin (two complex absolute values) is not used here
                return _residual(reach, env.with_values({mover: v}))

            start = env.value(mover)
            # g at the start is the margin of the case itself, when the drawn value is already an mpc at
            # this precision (mobius_root's first point is then that very value): from env's cache
            g0 = _residual(reach, env) if _same_mpc(start) else None
            try:
                root = mobius_root(g, start, what=f"{name} condition", g0=g0)
            except DerivationError:
                continue  # this primitive cannot reach the condition from here
            if not mpmath.isfinite(root) or abs(root) > mpmath.mpf(10) ** 10 * (1 + abs(start)):
                continue  # reached only as the primitive goes to infinity (V11 -> oo zeroes H11)
            # at the boundary, env's cached values that do not depend on the mover are kept (a mover
            # replaced by a given expression keeps it, as in a fresh environment of these values)
            at_root = NumericEnv(ctx, {**vals, mover: root}, given) if mover in given \
                else env.with_values({mover: root})
            if _violates_nonzero(form, at_root, tol):
                continue  # the boundary lies where a hypothesis fails (K -> 0: no feedback)
            reached += 1
            res = []
            for k in (12, 24):
                v = root + mpmath.mpf(10) ** -k * (1 + abs(root))
                r1, s1 = _margin(other, env.with_values({mover: v}))
                res.append(abs(r1) / s1)
            if res[1] <= mpmath.mpf(10) ** -9 or res[1] <= res[0] * mpmath.mpf(10) ** -9:
                continue
            return Counterexample(report, where + f"; {mover} -> {_fmt(root)} ({name} condition holds)",
                                  {f"{'left' if name == 'right' else 'right'} residual near the boundary":
                                   _fmt(res[1])})
    if not reached:
        raise DerivationError("neither condition can be reached by moving a primitive")
    return None


@randomized.register
def _randomized_equivalence(form: Equivalence, record, settings):
    ctx = record.model
    given = form.given_map
    params = _free_parameters(form, record)
    strategy = _strategy(record, [("point",), ("frequency",)] + _parameter_items(params), form=form)
    tol = _tol(settings)
    equality = isinstance(form.left, (sp.Eq, sp.Ne))
    movers = (_boundary_movers(form, form.right, record), _boundary_movers(form, form.left, record)) \
        if equality and form.via is not None else ()

    def predicate(example):
        plants, point, w, *drawn = example
        pt = mpmath.mpc(0, w) if form.on_axis else point
        vals = _values(plants, pt)
        vals[omega] = w
        vals.update(_parameter_values(params, drawn))
        env = NumericEnv(ctx, vals, given)
        report = _LazyReport(plants, given)
        where = _point_report(pt, form.on_axis, w)
        m1, sc1 = _margin(form.left, env)
        m2, sc2 = _margin(form.right, env)
        if not equality:
            if abs(m1) <= tol * sc1 or abs(m2) <= tol * sc2:
                raise _Degenerate("on the boundary")
            if (m1 >= 0) == (m2 >= 0):
                return None
            return Counterexample(report, where, {"left holds": str(bool(m1 >= 0)), "right holds": str(bool(m2 >= 0)),
                                                  "left margin": _fmt(m1), "right margin": _fmt(m2)})
        # generic case: both residuals nonzero
        if (abs(m1) <= tol * sc1) != (abs(m2) <= tol * sc2):
            return Counterexample(report, where, {"left residual": _fmt(m1), "right residual": _fmt(m2)})
        # boundary cases, both directions: move a primitive (`via` first) until one condition
        # holds and check the other there, approaching from two distances (the boundary itself
        # may be a singular point of the model)
        if not movers:
            raise CheckError(f"{record.key}: an equivalence of equalities needs via=")
        return _boundary_counterexample(form, ctx, given, env, vals, movers, tol, report, where)

    n, cex, detail = _search(strategy, predicate, settings, record.key)
    return "randomized", n, cex, detail
