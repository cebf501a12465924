"""Randomized check of a limit ``lim_{var -> point} expr = value``, by two steps toward the point.

The expression is evaluated at ``eps = 1e-8`` and ``1e-16`` from the point (``1/eps`` for a limit at
infinity), along a random direction: the variable may be ``omega``, ``s``, a primitive, a real
parameter, several variables jointly (each along its own direction), or a quantity (``Theta_c/Theta_o``),
reached by solving for the primitive ``via`` (linear-fractional in it).
"""

from __future__ import annotations

from dataclasses import dataclass

import mpmath
import sympy as sp

from hapticsym.checks.outcome import Counterexample, ShownValue
from hapticsym.checks.randomized.driver import _Degenerate, _search, randomized
from hapticsym.checks.randomized.helpers import (
    _finite,
    _fmt,
    _free_parameters,
    _LazyReport,
    _point_report,
    _strategy,
    _values,
)
from hapticsym.derivations.algebra.rational import as_exact, is_infinite
from hapticsym.derivations.errors import CheckError
from hapticsym.derivations.models.numeric_env import NumericEnv, mobius_fit, mobius_solve
from hapticsym.derivations.statements.forms import LimitClaim
from hapticsym.derivations.symbols import omega, s

__all__: list[str] = []


def _is_real_var(var, ctx) -> bool:
    if isinstance(var, tuple):
        return False
    return var == omega or (var.is_Symbol and not ctx.knows(var) and var != s)


def _num(x):
    x = as_exact(sp.sympify(x))
    return mpmath.mpc(complex(sp.N(x, 50))) if not x.is_real else mpmath.mpf(sp.N(x, 50))


@dataclass(frozen=True)
class _Approach:
    """How the variable of one limit moves toward its point (fixed for the whole search)."""

    form: LimitClaim
    ctx: object
    given: dict
    real_var: bool
    joint: bool
    quantity_var: bool
    dps: int


def _limit_env(ap: _Approach, plants: dict, vals: dict, eps, u, fit=None) -> NumericEnv:
    """The environment at distance ``eps`` from the limit point, along the direction ``u``."""
    form, ctx, given, var = ap.form, ap.ctx, ap.given, ap.form.var
    step = eps if ap.real_var else eps * u
    target = (1 / step) if form.point == sp.oo else (mpmath.mpf(0) + step + _num(form.point))
    vals = dict(vals)
    if var == omega:
        vals[omega] = target
        vals[s] = mpmath.mpc(0, target)
        vals.update({p: tf(vals[s]) for p, tf in plants.items()})
        return NumericEnv(ctx, vals, given)
    if var == s:
        vals[s] = target
        vals.update({p: tf(target) for p, tf in plants.items()})
        return NumericEnv(ctx, vals, given)
    if ap.joint:  # every variable moves, each along its own direction u_i (a different speed and phase)
        for i, x in enumerate(var):
            d = u ** (i + 1) * (1 + mpmath.mpf(i) / 3)
            vals[x] = (1 / (eps * d)) if form.point == sp.oo else (_num(form.point) + eps * d)
        return NumericEnv(ctx, vals, {k: v for k, v in given.items() if k not in var})
    if not ap.quantity_var:
        vals[var] = target
        return NumericEnv(ctx, vals, {k: v for k, v in given.items() if k != var})
    root = mobius_solve(fit, target)
    env = NumericEnv(ctx, {**vals, form.via: root}, given)
    if abs(env.evaluate(var) - target) > mpmath.mpf(10) ** (-(ap.dps // 2)) * (1 + abs(target)):
        raise _Degenerate(f"{var} is not linear-fractional in {form.via}")
    return env


@randomized.register
def _randomized_limit(form: LimitClaim, record, settings):
    ctx = record.model
    given = form.given_map
    var = form.var
    on_axis = var == omega
    real_var = _is_real_var(var, ctx)
    params = _free_parameters(form, record)
    strategy = _strategy(record, [("point",), ("frequency",), ("phase",)] + [("grid", 1 / 8, 8)] * len(params),
                         form=form)
    infinite = is_infinite(form.value)
    joint = isinstance(var, tuple)
    quantity_var = not (joint or var in ctx.primitives or var in (s, omega) or real_var)
    if quantity_var and form.via is None:
        raise CheckError(f"{record.key}: a limit in {var} needs via=")
    ap = _Approach(form, ctx, given, real_var, joint, quantity_var, settings.dps)

    def predicate(example):
        plants, point, w, u, *pv = example
        pvals = dict(zip(params, pv))
        pt = mpmath.mpc(0, w) if on_axis else point
        vals = _values(plants, pt)
        vals.update({p: mpmath.mpf(v.numerator) / v.denominator for p, v in pvals.items()})
        e1, e2 = mpmath.mpf(10) ** -8, mpmath.mpf(10) ** -16
        fit = None
        if quantity_var:
            base = NumericEnv(ctx, vals, given)

            def g(v):
                return NumericEnv(ctx, {**vals, form.via: v}, given).evaluate(var)

            fit = mobius_fit(g, base.value(form.via))
        env1, env2 = _limit_env(ap, plants, vals, e1, u, fit), _limit_env(ap, plants, vals, e2, u, fit)
        f1, f2 = env1.evaluate(form.expr), env2.evaluate(form.expr)
        if not (_finite(f1) and _finite(f2)):
            raise _Degenerate("infinite value")
        where = ("" if real_var and not on_axis else
                 (_point_report(pt, on_axis, w) + "; ")) + f"{var} -> {form.point}"
        if infinite:
            if abs(f2) >= 1e4 * max(1, abs(f1)) and abs(f2) > 1e6:
                return None
            report = _LazyReport(plants, given, {str(p): str(v) for p, v in pvals.items()})
            return Counterexample(report, where, {"expr at eps=1e-8": _fmt(f1), "expr at eps=1e-16": _fmt(f2),
                                                  "value": ShownValue("infinity", float("inf"))})
        v2 = env2.evaluate(form.value)
        if not _finite(v2):
            raise _Degenerate("infinite limit value")
        err2 = abs(f2 - v2)
        if err2 <= mpmath.mpf(10) ** -6 * (1 + abs(v2)):
            return None
        report = _LazyReport(plants, given, {str(p): str(v) for p, v in pvals.items()})
        return Counterexample(report, where, {"expr at eps=1e-16": _fmt(f2), "value": _fmt(v2)})

    n, cex, detail = _search(strategy, predicate, settings, record.key)
    return "randomized", n, cex, detail
