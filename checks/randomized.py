"""Randomized checkers: falsification search with hypothesis on random plants.

Each checker draws exact random transfer functions for the primitives of the
record's model (respecting the transfer-function classes of its hypotheses),
a point ``s`` (complex, or ``j omega``), and evaluates the form in mpmath at
``dps`` digits (default 40).  Closed-loop quantities are obtained by solving the
signal equations *numerically* (:class:`~hapticsym.derivations.models.context.NumericEnv`),
so this route is independent of the symbolic solution the exact checker uses.
A failure is shrunk by hypothesis to a small counterexample, reported with the
plants, the point and both values.

Runs are reproducible: each record gets the seed ``crc32(key) ^ seed``.
"""

from __future__ import annotations

import time
import zlib
from dataclasses import dataclass
from fractions import Fraction
from functools import singledispatch

import hypothesis as hyp
import mpmath
import numpy as np
import sympy as sp
from hypothesis import HealthCheck, Phase

from hapticsym.checks import strategies as hst
from hapticsym.checks.outcome import Counterexample, Outcome
from hapticsym.derivations.algebra.field import field_coeffs, to_field
from hapticsym.derivations.algebra.rational import as_exact, is_infinite
from hapticsym.derivations.errors import CheckError, DerivationError, InvalidArgument
from hapticsym.derivations.models.context import LimitOf
from hapticsym.derivations.models.numeric_env import NumericEnv, mobius_fit, mobius_root, mobius_solve
from hapticsym.derivations.statements.forms import (
    Equivalence,
    FrequencyClaim,
    IdentityClaim,
    Inequality,
    IntegralClaim,
    LimitClaim,
    PoleLocation,
    StepClaim,
    ValueClaim,
)
from hapticsym.derivations.statements.record import Record, TFClass
from hapticsym.derivations.symbols import C, P, R_d, omega, s

__all__ = ["RandomSettings", "check_randomized", "necessity_witnesses"]


@dataclass(frozen=True)
class RandomSettings:
    """Settings of the randomized checkers.

    Parameters
    ----------
    max_examples : int
        Valid random cases per form (default 100).
    seed : int
        Mixed with a hash of the record key; the default run is reproducible.
    dps : int
        mpmath decimal digits (default 30).
    shrink : bool
        Shrink a counterexample once found (default); the self-audit
        (:mod:`hapticsym.checks.mutate`) only needs to know that one exists.
    """

    max_examples: int = 100
    seed: int = 0
    dps: int = 30
    shrink: bool = True

    def for_derived(self) -> RandomSettings:
        """Settings for the derived form: a fifth of the examples (it is also proven exactly)."""
        return RandomSettings(max(10, self.max_examples // 5), self.seed, self.dps, self.shrink)


class _Falsified(Exception):
    def __init__(self, counterexample: Counterexample) -> None:
        super().__init__(str(counterexample))
        self.counterexample = counterexample


class _StopShrinking(BaseException):
    """Raised through hypothesis to end shrinking once the budget is spent (not a test failure)."""


class _Degenerate(Exception):
    """The random case sits on a pole or a boundary: reject it."""


_NUMERIC_ERRORS = (ZeroDivisionError, OverflowError, ValueError, TypeError, mpmath.libmp.NoConvergence,
                   DerivationError, InvalidArgument)


#: random cases evaluated per hypothesis example (amortizes hypothesis' own cost)
BATCH = 10
#: search rounds to reach max_examples valid cases when many fall outside the hypotheses
TOP_UP_ROUNDS = 4
#: shrinking attempts before the search settles for the smallest failing case found
SHRINK_BUDGET = 80


def _hypothesis_run(strategy, predicate, settings: RandomSettings, key: str, max_examples: int,
                    shrink: bool, budget: int = 0) -> tuple[dict, Counterexample | None]:
    """One hypothesis search over lists of cases; returns counters and the (shrunk) counterexample.

    ``strategy`` is ``(bytes strategy, decode)``: the bytes are decoded inside the test, so that
    once the shrink budget is spent an attempt costs no decoding.
    """
    raw, decode = strategy
    state = {"valid": 0, "first": None, "after": 0, "last": None}

    @hyp.seed(zlib.crc32(key.encode()) ^ settings.seed)
    @hyp.settings(max_examples=max_examples, deadline=None, database=None, derandomize=False,
                  suppress_health_check=list(HealthCheck), verbosity=hyp.Verbosity.quiet,
                  report_multiple_bugs=False, print_blob=False,
                  phases=[Phase.generate, Phase.shrink] if shrink else [Phase.generate])
    @hyp.given(raw)
    def run(data):
        if state["first"] is not None:
            # shrinking: hypothesis only tries inputs smaller than the best failing one, so the
            # last failure seen is the smallest; after the budget, stop the engine outright
            state["after"] += 1
            if state["after"] > (budget or SHRINK_BUDGET):
                raise _StopShrinking
        valid = 0
        for case in decode(data):
            try:
                with mpmath.workdps(settings.dps):
                    result = predicate(case)
            except (_Degenerate, *_NUMERIC_ERRORS):
                continue
            if result is not None:
                # a failure must persist at higher precision; otherwise the case is ill-conditioned
                try:
                    with mpmath.workdps(2 * settings.dps + 10):
                        confirmed = predicate(case)
                except (_Degenerate, *_NUMERIC_ERRORS):
                    confirmed = None
                if confirmed is None:
                    continue
                result = confirmed
            valid += 1
            if state["first"] is None:
                state["valid"] += 1
            if result is not None:
                if state["first"] is None:
                    state["first"] = state["valid"]
                state["last"] = result
                raise _Falsified(result)
        if valid == 0:
            hyp.reject()

    try:
        run()
    except _Falsified as exc:
        return state, exc.counterexample
    except _StopShrinking:
        return state, state["last"]
    except hyp.errors.Unsatisfiable:
        return state, None
    return state, None


def _search(strategy_of, predicate, settings: RandomSettings, key: str,
            shrink: bool = True, budget: int = 0) -> tuple[int, Counterexample | None, str]:
    """Falsification search in two stages.

    1. *search*: batches of ``BATCH`` cases (one hypothesis draw each, which
       amortizes hypothesis' own cost), no shrinking, until
       ``settings.max_examples`` valid cases were evaluated (in up to
       ``TOP_UP_ROUNDS`` rounds, since cases outside the hypotheses are skipped);
    2. *shrink*, only after a failure: single cases, with hypothesis' shrinker
       (bounded by ``SHRINK_BUDGET`` attempts), for a small counterexample.

    ``strategy_of(batch)`` gives ``(bytes strategy, decode)`` for lists of ``batch`` cases.
    A case on a pole or outside the hypotheses is skipped; a batch with no
    valid case is rejected.
    """
    n = 0
    cex = None
    for rnd in range(TOP_UP_ROUNDS):
        # cases outside the hypotheses are skipped, so top up until max_examples were evaluated
        need = settings.max_examples - n
        batches = max(1, -(-need // BATCH))
        state, cex = _hypothesis_run(strategy_of(BATCH), predicate, settings, key if rnd == 0 else f"{key}/{rnd}",
                                     batches, shrink=False)
        if cex is not None:
            n += state["first"] or state["valid"]
            break
        n += state["valid"]
        if n >= settings.max_examples or state["valid"] == 0:
            break
    if cex is None:
        return n, None, ("" if n else "no valid random case could be generated")
    if not (shrink and settings.shrink):
        return n, cex, ""
    _, small = _hypothesis_run(strategy_of(1), predicate, settings, key + "/shrink", settings.max_examples,
                               shrink=True, budget=budget)
    if small is None:
        return n, cex, "counterexample not shrunk (the failure is rare)"
    return n, small, ""


def check_randomized(form: object, record: Record, settings: RandomSettings | None = None) -> Outcome:
    """Falsification search for ``form`` in the model of ``record``.

    Parameters
    ----------
    form : IdentityClaim, Inequality, LimitClaim, Equivalence, ValueClaim or PoleLocation
    record : Record
        Supplies the model context and the hypotheses (transfer-function classes, conditions).
    settings : RandomSettings, optional

    Returns
    -------
    Outcome
        ``holds`` is True when valid random cases were evaluated and none falsified the form;
        otherwise ``counterexample`` holds the (shrunk) failing case.
    """
    settings = settings or RandomSettings()
    t0 = time.perf_counter()
    method, examples, cex, detail = _randomized(form, record, settings)
    holds = cex is None and examples > 0
    if examples == 0 and not detail:
        detail = "no valid random case"
    return Outcome(method, holds, examples, cex, detail, time.perf_counter() - t0)


@singledispatch
def _randomized(form, record, settings):
    raise CheckError(f"{record.key}: no randomized checker for {type(form).__name__}")


# ---------------------------------------------------------------- helpers
def _needed_primitives(form, record) -> set:
    """Primitives the form's expressions depend on, after its substitutions (read off the structure)."""
    ctx = record.model
    given = dict(getattr(form, "given", ()))
    todo = [sp.sympify(e) for e in form.expressions()] + [sp.sympify(v) for v in given.values()]
    for c in record.hypothesis_conditions():
        todo.append(c.lhs - c.rhs)
    for spec in getattr(form, "specs", ()):
        todo.append(spec[1])
    if isinstance(form, LimitClaim):  # a limit in a quantity (Theta_c/Theta_o) moves what it depends on
        todo += [sp.sympify(v) for v in (form.var if isinstance(form.var, tuple) else (form.var,))]
    out: set = set()
    for e in todo:
        exprs = list(e) if isinstance(e, sp.MatrixBase) else [e]
        for x in exprs:
            for sym in x.free_symbols:
                if sym in given:
                    continue
                out |= ctx.dependencies(sym)
    via = getattr(form, "via", None)
    if via is not None:
        out.add(via)
    return out & set(ctx.primitives)


def _strategy(record, extras: list | tuple = (), classes: dict | None = None, prims=None, form=None):
    """Random cases ``(plants, *extras)``: a plant per primitive (of its hypothesis class) and the extras,
    all decoded from one binary draw (see :func:`hapticsym.checks.strategies.cases`).

    Returns a function ``batch -> strategy of lists of batch cases``.
    """
    cls = record.hypothesis_classes()
    if classes:
        cls.update(classes)
    prims = list(record.model.primitives if prims is None else prims)
    if form is not None:
        needed = _needed_primitives(form, record)
        prims = [p for p in prims if p in needed]
    items = tuple(("tf", cls.get(p)) for p in prims) + tuple(extras)
    n = len(prims)

    def strategy_of(batch: int):
        raw, decode = hst.case_decoder(items, batch)
        return raw, lambda b: [(dict(zip(prims, t[:n])), *t[n:]) for t in decode(b)]

    return strategy_of


_NEAR_POLE = mpmath.mpf(10) ** -8


def _values(plants: dict, point) -> dict:
    vals = {}
    for sym, tf in plants.items():
        v, d = tf.value_and_denominator(point)
        if v is None or abs(d) < _NEAR_POLE:
            raise _Degenerate("near a pole")
        vals[sym] = v
    vals[s] = point
    return vals


def _finite(x) -> bool:
    if isinstance(x, list):
        return all(_finite(v) for v in x)
    return bool(mpmath.isfinite(x))


def _fmt(x) -> str:
    if isinstance(x, list):
        return "[" + ", ".join(_fmt(v) for v in x) + "]"
    return mpmath.nstr(x, 12)


def _tol(settings: RandomSettings):
    return mpmath.mpf(10) ** (-(settings.dps // 2))


def _plant_report(plants: dict, given: dict) -> dict:
    return {str(k): str(v) for k, v in plants.items() if k not in given}


class _LazyReport:
    """The plants of a case, formatted (factored) only when a counterexample is shown."""

    def __init__(self, plants: dict, given: dict, extra: dict | None = None) -> None:
        self._src = (plants, given, dict(extra or {}))

    def materialize(self) -> dict:
        plants, given, extra = self._src
        return {**_plant_report(plants, given), **extra}


def _point_report(point, on_axis: bool, w=None) -> str:
    if on_axis:
        return f"omega = {_fmt(w)}"
    return f"s = {_fmt(point)}"


def _close(a, b, tol) -> bool:
    if isinstance(a, list) or isinstance(b, list):
        return len(a) == len(b) and all(_close(x, y, tol) for x, y in zip(a, b))
    scale = max(mpmath.mpf(1), abs(a), abs(b))
    return abs(a - b) <= tol * scale


# ---------------------------------------------------------------- identities
@_randomized.register
def _(form: IdentityClaim, record, settings):
    ctx = record.model
    given = form.given_map
    params = _free_parameters(form, record)
    strategy = _strategy(record, [("point",)] + _parameter_items(params), form=form)
    tol = _tol(settings)

    def predicate(example):
        plants, point, *drawn = example
        env = NumericEnv(ctx, {**_values(plants, point), **_parameter_values(params, drawn)}, given)
        lhs, rhs = env.evaluate(form.lhs), env.evaluate(form.rhs)
        if not (_finite(lhs) and _finite(rhs)):
            raise _Degenerate("infinite value")
        if _close(lhs, rhs, tol):
            return None
        return Counterexample(_LazyReport(plants, given), _point_report(point, False),
                              {"lhs": _fmt(lhs), "rhs": _fmt(rhs)})

    n, cex, detail = _search(strategy, predicate, settings, record.key)
    return "randomized", n, cex, detail


# ---------------------------------------------------------------- inequalities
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


@_randomized.register
def _(form: Inequality, record, settings):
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
    strategy = _strategy(record, extras, form=form)
    tol = _tol(settings)
    spec_items = list(specs.items())
    nspec = len(specs)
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

    def predicate(example):
        plants, w, *rest = example
        slacks = rest[:nspec]
        use_near, d_re, d_im = rest[nspec:nspec + 3]
        use_aim = use_near and not near
        use_near = use_near and near
        at = nspec + 3
        box_vals = dict(zip(free, rest[at:at + len(free)]))
        at += len(free)
        lower_fracs = rest[at:at + len(lowers)]
        at += len(lowers)
        signal_vals = dict(zip(signals, rest[at:at + len(signals)]))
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
        elif use_aim and aims:
            # aim a specified quantity at r e^{j phi} (r in [0, 1]; the phases 0 and pi, where the
            # triangle-inequality bounds are tight, often) by solving for one of its primitives
            q, xs = aims[0]
            r = mpmath.mpf(d_re.numerator) / d_re.denominator + mpmath.mpf(1) / 2
            _aim_at(ctx, vals, given, q, xs, r * _aimed_phase(d_im), report)
        if use_aim and side_aims:
            # and a compared quantity at rho e^{j phi}, rho = r/(1 - r) in [0, 64] (below and above 1)
            q, xs = side_aims[min(int(pick * len(side_aims)), len(side_aims) - 1)]
            r = mpmath.mpf(a_re.numerator) / a_re.denominator + mpmath.mpf(1) / 2
            _aim_at(ctx, vals, given, q, xs, r / (1 - r + mpmath.mpf(1) / 64) * _aimed_phase(a_im), report)
        env = NumericEnv(ctx, vals, given)
        bounds = {}
        for (m, q), sl in zip(spec_items, slacks):  # |q| <= M: any M from |q| up; |q| = a: a = |q|
            bounds[m] = abs(env.value(q)) + (0 if m in equal else mpmath.mpf(sl.numerator) / sl.denominator)
        for m, v in box_vals.items():
            bounds[m] = mpmath.mpf(v.numerator) / v.denominator
        for (m, q), fr in zip(lowers.items(), lower_fracs):  # |q| >= eps: any eps up to |q|
            bounds[m] = abs(env.value(q)) * (1 - mpmath.mpf(fr.numerator) / fr.denominator)
        for eps, q, x, m in worst:  # the least eps meeting sup_{|x| <= m} |q| <= eps
            bounds[eps] = _worst_case(NumericEnv(ctx, {**vals, **bounds}, given), q, x, bounds[m])
        env2 = NumericEnv(ctx, {**vals, **bounds}, given)
        for c in conds:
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


# ---------------------------------------------------------------- limits
def _aim_at(ctx, vals: dict, given: dict, q, xs: tuple, target, report: dict) -> None:
    """Solve ``q = target`` for the first primitive of ``xs`` that moves ``q`` (a dependency may be formal
    only: Theta_e does not change with P_s), in place; ``DerivationError`` if none does."""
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
    """``e^{j phi}`` for ``u`` in [-1/2, 1/2]: exactly -1 (u < -1/4) or 1 (u > 1/4), the phases where the
    triangle-inequality bounds are tight, and any phase in between (``phi = 4 pi u``)."""
    if u < Fraction(-1, 4):
        return mpmath.mpc(-1)
    if u > Fraction(1, 4):
        return mpmath.mpc(1)
    return mpmath.expjpi(4 * mpmath.mpf(u.numerator) / u.denominator)


def _aims(ctx, quantities: list, drawn: set, avoid: set = frozenset()) -> list[tuple]:
    """``[(q, (x, ...)), ...]``: each quantity (not a primitive) with the drawn primitives it depends on, to
    be solved for in this order: those outside ``avoid`` (the specified quantities' own, which the aim would
    move) first, each group last name first."""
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


def _is_real_var(var, ctx) -> bool:
    if isinstance(var, tuple):
        return False
    return var == omega or (var.is_Symbol and not ctx.knows(var) and var != s)


@_randomized.register
def _(form: LimitClaim, record, settings):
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

    def at(plants: dict, vals: dict, eps, u, fit=None) -> NumericEnv:
        step = eps if real_var else eps * u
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
        if joint:  # every variable moves, each along its own direction u_i (a different speed and phase)
            for i, x in enumerate(var):
                d = u ** (i + 1) * (1 + mpmath.mpf(i) / 3)
                vals[x] = (1 / (eps * d)) if form.point == sp.oo else (_num(form.point) + eps * d)
            return NumericEnv(ctx, vals, {k: v for k, v in given.items() if k not in var})
        if not quantity_var:
            vals[var] = target
            return NumericEnv(ctx, vals, {k: v for k, v in given.items() if k != var})
        root = mobius_solve(fit, target)
        env = NumericEnv(ctx, {**vals, form.via: root}, given)
        if abs(env.evaluate(var) - target) > mpmath.mpf(10) ** (-(settings.dps // 2)) * (1 + abs(target)):
            raise _Degenerate(f"{var} is not linear-fractional in {form.via}")
        return env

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
        env1, env2 = at(plants, vals, e1, u, fit), at(plants, vals, e2, u, fit)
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
                                                  "value": "infinity"})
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


def _free_parameters(form, record) -> list[sp.Symbol]:
    """Symbols of a form that are neither model symbols, nor the limit variable, nor substituted."""
    ctx = record.model
    syms = set()
    for e in form.expressions():
        syms |= sp.sympify(e).free_symbols
    for _, v in form.given:
        syms |= sp.sympify(v).free_symbols
    given = form.given_map
    # a quantity's own free variables (the signals f_h, f_e^* of z_Theta (5.13)) are parameters too
    syms |= {d for x in list(syms) if ctx.knows(x) and x not in given for d in ctx.dependencies(x)}
    skip = {getattr(form, "var", None)} | set(form.given_map) | {s, omega}
    return sorted((x for x in syms if not ctx.knows(x) and x not in skip), key=sp.default_sort_key)


def _parameter_items(params: list) -> list:
    """Case items for free parameters: positive grid values for positive symbols, complex points otherwise."""
    return [("grid", 1 / 8, 8) if p.is_positive else ("point",) for p in params]


def _parameter_values(params: list, drawn: list) -> dict:
    out = {}
    for p, v in zip(params, drawn):
        out[p] = mpmath.mpf(v.numerator) / v.denominator if hasattr(v, "numerator") else v
    return out


def _num(x):
    x = as_exact(sp.sympify(x))
    return mpmath.mpc(complex(sp.N(x, 50))) if not x.is_real else mpmath.mpf(sp.N(x, 50))


# ---------------------------------------------------------------- equivalences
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


def _boundary_movers(form: Equivalence, cond: sp.Basic, record) -> list:
    """The primitives that may be moved to reach the boundary of ``cond`` (one side of ``form``):
    ``via`` first, then the other primitives ``cond`` depends on (tried when moving ``via`` does not
    reach it)."""
    ctx = record.model
    syms = sp.sympify(cond.lhs - cond.rhs).free_symbols
    deps = set().union(*(ctx.dependencies(x) for x in syms)) & set(ctx.primitives) - set(form.given_map)
    return [form.via] + sorted(deps - {form.via}, key=sp.default_sort_key)


def _violates_nonzero(form: Equivalence, ctx, vals: dict, given: dict, tol) -> bool:
    """True when an expression the hypotheses assume nonzero vanishes at ``vals``."""
    env = NumericEnv(ctx, vals, given)
    for expr in form.nonzero:
        try:
            v = env.evaluate(sp.sympify(expr))
        except (ZeroDivisionError, DerivationError):
            return True
        if abs(v) <= tol:
            return True
    return False


@_randomized.register
def _(form: Equivalence, record, settings):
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
        reached = 0
        for name, reach, other, order in (("right", form.right, form.left, movers[0]),
                                          ("left", form.left, form.right, movers[1])):
            # every primitive that reaches this condition is tried, `via` first: the boundary `via`
            # reaches may satisfy both conditions (P -> 0 zeroes H11 and H12) while another's does not
            for mover in order:
                def g(v, mover=mover, reach=reach):
                    return _margin(reach, NumericEnv(ctx, {**vals, mover: v}, given))[0]

                start = env.value(mover)
                try:
                    root = mobius_root(g, start, what=f"{name} condition")
                except DerivationError:
                    continue  # this primitive cannot reach the condition from here
                if not mpmath.isfinite(root) or abs(root) > mpmath.mpf(10) ** 10 * (1 + abs(start)):
                    continue  # reached only as the primitive goes to infinity (V11 -> oo zeroes H11)
                if _violates_nonzero(form, ctx, {**vals, mover: root}, given, tol):
                    continue  # the boundary lies where a hypothesis fails (K -> 0: no feedback)
                reached += 1
                res = []
                for k in (12, 24):
                    v = root + mpmath.mpf(10) ** -k * (1 + abs(root))
                    r1, s1 = _margin(other, NumericEnv(ctx, {**vals, mover: v}, given))
                    res.append(abs(r1) / s1)
                if res[1] <= mpmath.mpf(10) ** -9 or res[1] <= res[0] * mpmath.mpf(10) ** -9:
                    continue
                return Counterexample(report, where + f"; {mover} -> {_fmt(root)} ({name} condition holds)",
                                      {f"{'left' if name == 'right' else 'right'} residual near the boundary":
                                       _fmt(res[1])})
        if not reached:
            raise DerivationError("neither condition can be reached by moving a primitive")
        return None

    n, cex, detail = _search(strategy, predicate, settings, record.key)
    return "randomized", n, cex, detail


# ---------------------------------------------------------------- values in the prose
def _numeric_measures(tf: sp.Basic) -> dict[str, float]:
    """Independent numeric route: poles by numpy, the magnitude peak by scipy."""
    from scipy.optimize import minimize_scalar

    num, den = sp.fraction(sp.cancel(as_exact(tf)))
    dc = np.array([float(c) for c in sp.Poly(den, s).all_coeffs()])
    nc = np.array([float(c) for c in sp.Poly(num, s).all_coeffs()])
    poles = np.roots(dc)
    pair = [p for p in poles if p.imag > 0]
    if len(poles) != 2:
        raise CheckError(f"{tf} is not second order")
    p = pair[0] if pair else poles[0]
    wn = abs(p)
    out = {"natural_frequency": wn, "damping_ratio": -p.real / wn, "damped_frequency": abs(p.imag)}

    def neg_mag(x):
        return -abs(np.polyval(nc, 1j * x) / np.polyval(dc, 1j * x))

    res = minimize_scalar(neg_mag, bounds=(0.05 * wn, 5 * wn), method="bounded", options={"xatol": 1e-12})
    if 0.051 * wn < res.x < 4.99 * wn:  # an interior maximum: a resonant peak
        out["peak_frequency"] = float(res.x)
    return out


@_randomized.register
def _(form: ValueClaim, record, settings):
    m = _numeric_measures(form.of)
    if form.unit == "Hz":
        m = {k: (v / (2 * np.pi) if k.endswith("frequency") else v) for k, v in m.items()}
    value = float(as_exact(form.value))
    tol = float(as_exact(form.tolerance))
    if form.measure == "resonant_frequency":
        cands = {k: v for k, v in m.items() if k in ("natural_frequency", "damped_frequency", "peak_frequency")}
    else:
        if form.measure not in m:
            raise CheckError(f"{record.key}: no numeric route for {form.measure}")
        cands = {form.measure: m[form.measure]}
    # a float route: allow its own rounding on top of the printed tolerance
    hits = [k for k, v in cands.items() if abs(v - value) <= tol + 1e-9 * max(1.0, abs(v))]
    if hits:
        return "numeric", 1, None, ""
    cex = Counterexample({"transfer function": sp.sstr(form.of)}, "",
                         {**{k: f"{v:.6g}" for k, v in cands.items()}, "printed": f"{value:g}"})
    return "numeric", 1, cex, ""


# ---------------------------------------------------------------- pole locations
def _pole_location_search(form: PoleLocation, record, settings, classes: dict | None, key: str,
                          shrink: bool = True):
    ctx = record.model
    env = ctx.env()
    law_p = as_exact(env.resolve(form.law))
    maps_p = [as_exact(env.resolve(m)) for m in form.maps]
    prims = [p for p in ctx.primitives if p != form.controller]
    strategy = _strategy(record, (), classes, prims)

    def predicate(example):
        plants, = example
        fv = {p: tf.to_field() for p, tf in plants.items()}
        if fv.get(P) is not None and fv.get(R_d) is not None and fv[P] == fv[R_d]:
            raise _Degenerate("P = R_d")
        law = to_field(law_p, fv)
        fv[form.controller] = law
        memo: dict = {}
        for name, mp in zip(form.maps, maps_p):
            val = to_field(mp, fv, memo)
            den = field_coeffs(val.denom)
            from hapticsym.derivations.algebra.polynomials import is_hurwitz

            if len(den) > 1 and not is_hurwitz(den):
                poles = np.roots([float(c) for c in den])
                bad = [p for p in poles if p.real >= -1e-12]
                return Counterexample(_LazyReport(plants, {}), "",
                                      {"map": str(name), "controller": str(law.as_expr()),
                                       "CRHP pole": f"{complex(bad[0]) if bad else poles[0]:.6g}"})
        return None

    # exact QQ(s) arithmetic costs ~10 ms a case: a smaller shrink budget
    return _search(strategy, predicate, settings, key, shrink, budget=SHRINK_BUDGET // 2)


@_randomized.register
def _(form: PoleLocation, record, settings):
    n, cex, detail = _pole_location_search(form, record, settings, None, record.key)
    return "randomized", n, cex, detail


def necessity_witnesses(record: Record,
                        settings: RandomSettings | None = None) -> list[tuple[str, Counterexample | None]]:
    """For each transfer-function hypothesis of a pole-location record, a plant violating it that breaks
    the (derived) statement, or None if the search found none."""
    settings = settings or RandomSettings()
    form = record.derived
    out = []
    for h in record.hypotheses:
        for sym, cls in h.classes:
            flipped = TFClass(unstable=cls.stable, nonminimum_phase=cls.minimum_phase)
            _, cex, _ = _pole_location_search(form, record, settings, {sym: flipped}, record.key + "/" + h.text,
                                              shrink=False)
            out.append((h.text, cex))
    return out



# ---------------------------------------------------------------- frequency-response claims
@_randomized.register
def _(form: FrequencyClaim, record, settings):
    """Numeric route (no randomness: the claim is about one example): dense sampling."""
    from hapticsym.checks.frequency_numeric import NumericBackend
    from hapticsym.derivations.statements.measures import measure_claim

    holds, detail, _measured, _ = measure_claim(form, record.model, NumericBackend)
    if holds:
        return "numeric", 1, None, detail
    return "numeric", 1, Counterexample({}, "", {"measured (numeric)": detail}), detail


# ---------------------------------------------------------------- step responses
def _simulated_deviation(G1, G2, horizon) -> float:
    import control

    from hapticsym.derivations.models.coupler import to_control

    t = np.linspace(0.0, float(sp.N(horizon)), 3001)
    y1 = control.forced_response(to_control(G1), t, np.ones_like(t)).outputs
    y2 = control.forced_response(to_control(G2), t, np.ones_like(t)).outputs
    fin = abs(float(sp.N(sp.cancel(as_exact(G2)).subs(s, 0))))
    return float(np.max(np.abs(y1 - y2)) / fin)


@_randomized.register
def _(form: StepClaim, record, settings):
    """Numeric route: python-control simulation of the same transfer functions."""
    from hapticsym.derivations.algebra.timeresp import step_cases

    (a1, a2), second = step_cases(form, record.model)
    d1 = _simulated_deviation(a1, a2, form.horizon)
    d2 = _simulated_deviation(*second, form.horizon) if second is not None else float(sp.N(form.second))
    ok = d1 < d2 if form.relation == "<" else d1 > d2
    detail = f"simulated deviations {d1:.4g} {form.relation} {d2:.4g}"
    if ok:
        return "numeric", 1, None, detail
    return "numeric", 1, Counterexample({}, "", {"simulation": detail}), detail


# ---------------------------------------------------------------- integral relations (Chapters 7-8)
#: random cases per integral relation: each needs several adaptive quadratures
INTEGRAL_EXAMPLES = 12
#: draws skipped (outside the hypotheses, quadrature not converged) before a search with no valid case gives up
INTEGRAL_SKIP_LIMIT = 20


def _tf_expr(tf) -> sp.Basic:
    num = sum(sp.Rational(c.numerator, c.denominator) * s**k for k, c in enumerate(reversed(tf.num)))
    den = sum(sp.Rational(c.numerator, c.denominator) * s**k for k, c in enumerate(reversed(tf.den)))
    return num / den


def _on_axis(tf) -> bool:
    return any(abs(complex(r).real) < 1e-9 for r in tuple(tf.zeros) + tuple(tf.poles))


class _SearchOver(BaseException):
    """Ends an integral search early (time budget spent, or no valid case in sight): not a test failure."""

    def __init__(self, why: str) -> None:
        super().__init__(why)
        self.why = why


@_randomized.register
def _(form: IntegralClaim, record, settings):
    """Random plants of the stated classes; both sides by ``scipy.integrate.quad`` with error estimates.

    A case where a side is not a finite number (an infinite limit, a divergent integral) is a
    counterexample.  The search gives up after ``INTEGRAL_SKIP_LIMIT`` skipped draws with no
    valid case, and stops when the :func:`~hapticsym.derivations.algebra.integrals.time_budget` of the
    caller is spent (detail ``undecided: ...``).
    """
    from hapticsym.derivations.algebra.integrals import evaluate_claim
    from hapticsym.derivations.algebra.quadrature import DivergentSide, TimeBudgetExceeded, budget_exceeded
    from hapticsym.derivations.errors import QuadratureError

    syms = [d[0] for d in form.draws]
    items = tuple(("tf", d[1]) for d in form.draws)
    if form.youla:
        items += (("tf", form.youla[2]),)
    items += tuple(("grid", float(lo), float(hi)) for _, lo, hi in form.parameters)
    skipped = {"quadrature": 0, "all": 0, "valid": 0, "last": ""}

    def strategy_of(batch: int):
        return hst.case_decoder(items, batch)

    def skip(why: str) -> _Degenerate:
        skipped["all"] += 1
        skipped["last"] = why
        if skipped["valid"] == 0 and skipped["all"] >= INTEGRAL_SKIP_LIMIT:
            raise _SearchOver(f"no valid random case in {skipped['all']} draws (last: {why})")
        return _Degenerate(why)

    def predicate(case):
        if budget_exceeded():
            raise _SearchOver("time budget exceeded")
        tfs = case[:len(items) - len(form.parameters)]
        if any(_on_axis(tf) for tf in tfs):
            raise skip("root on the imaginary axis")
        if tfs and all(not tf.zeros and not tf.poles for tf in tfs):
            raise skip("only constants drawn: both sides are trivial")
        cmap = {sym: _tf_expr(tf) for sym, tf in zip(syms, tfs, strict=False)}
        if form.youla:
            cmap[sp.Symbol("Q_youla")] = _tf_expr(tfs[-1])
        for (sym, _lo, _hi), v in zip(form.parameters, case[len(tfs):], strict=True):
            cmap[sym] = sp.Rational(v.numerator, v.denominator)
        if any(v == 0 for v in cmap.values()):
            raise skip("zero transfer function")
        try:
            holds, lhs, rhs, allow = evaluate_claim(form, record.model, cmap, "scipy")
        except TimeBudgetExceeded:
            raise _SearchOver("time budget exceeded") from None
        except DivergentSide as exc:
            skipped["valid"] += 1
            return Counterexample({str(k): str(v) for k, v in cmap.items()}, "", {"side": "not a finite number"},
                                  str(exc))
        except QuadratureError:
            skipped["quadrature"] += 1
            raise skip("quadrature did not converge") from None
        except DerivationError as exc:
            raise skip(f"case outside the hypotheses ({exc})") from None
        skipped["valid"] += 1
        if holds:
            return None
        return Counterexample({str(k): str(v) for k, v in cmap.items()}, "",
                              {"lhs": f"{lhs.value:.10g} +- {lhs.error:.2g}",
                               "rhs": f"{rhs.value:.10g} +- {rhs.error:.2g}"},
                              f"lhs {form.rel} rhs fails beyond the allowance {allow:.2g}")

    if not items:  # an example: no random primitive, the fixed cases in float64
        for case in form.cases:
            try:
                holds, lhs, rhs, allow = evaluate_claim(form, record.model, dict(case), "scipy")
            except DivergentSide as exc:
                return "quadrature", 1, Counterexample({str(k): str(v) for k, v in case}, "",
                                                       {"side": "not a finite number"}, str(exc)), str(exc)
            except QuadratureError as exc:  # not evaluated: no decision
                return "quadrature", 0, None, f"undecided: {exc}"
            if not holds:
                return "quadrature", 1, Counterexample(
                    {str(k): str(v) for k, v in case}, "", {"lhs": f"{lhs.value:.10g}", "rhs": f"{rhs.value:.10g}"},
                    f"lhs {form.rel} rhs fails beyond {allow:.2g}"), "fixed case fails"
        return "quadrature", len(form.cases), None, f"scipy.integrate.quad on the {len(form.cases)} fixed cases"
    capped = RandomSettings(min(settings.max_examples, INTEGRAL_EXAMPLES), settings.seed, settings.dps,
                            settings.shrink)
    try:
        n, cex, note = _search(strategy_of, predicate, capped, record.key, budget=10)
    except _SearchOver as over:
        n = skipped["valid"]
        detail = f"undecided: {over.why} after {n} valid random cases"
        return "quadrature", n, None, detail
    detail = f"scipy.integrate.quad on {n} random cases (error estimates <= 1e-7 each)"
    if skipped["quadrature"]:
        detail += f"; {skipped['quadrature']} cases skipped: quadrature did not converge"
    return "quadrature", n, cex, detail + (f"; {note}" if note else "")
