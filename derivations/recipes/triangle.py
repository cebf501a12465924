"""The triangle-inequality calculus on magnitudes at ``s = j w``.

Bounds on ``|e(jw)|`` built from specifications ``|q(jw)| <= M_q`` (and lower bounds
``|q(jw)| >= epsilon``):

* ``|a + b| <= |a| + |b|`` (triangle inequality),
* ``|k + b| >= |k| - |b|`` (reverse triangle inequality),
* ``|a b| = |a| |b|``, ``|1/a| <= 1/lower(|a|)`` (requires ``lower(|a|) > 0``).

:func:`upper_bound` and :func:`lower_bound` record every requirement they need (``1 - M_Theta > 0``);
:func:`requirements_met` decides whether the hypotheses supply them.  The recipes that use this
calculus are in :mod:`.bounds`.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass

import sympy as sp

from hapticsym.derivations.algebra.rational import cancel, is_identically_zero
from hapticsym.derivations.errors import DerivationError, format_value
from hapticsym.derivations.statements.forms import Inequality

__all__ = [
    "upper_bound", "lower_bound", "canonical_abs", "same_inequality", "requirements_met", "positive_under", "Bound",
]


@dataclass(frozen=True)
class Bound:
    """A bound on a magnitude: its value, the requirements it needs (``1 - M_Theta > 0``) and its proof steps.

    Attributes
    ----------
    value : sympy expression
        The bound, in the specification bounds (``M_Theta``) and the magnitudes of unbounded terms.
    requirements : tuple of sympy relationals
        Conditions the bound needs to be valid (``1 - M_Theta > 0`` where a reciprocal was bounded).
    steps : tuple of str
        The inequalities used, in order (for ``hapticsym show``).
    """

    value: sp.Basic
    requirements: tuple = ()
    steps: tuple = ()


def _spec_quantities(specs: Mapping) -> dict:
    return {q: m for m, q in specs.items()}


def _bounded(specs: Mapping, lower: Mapping | None) -> set:
    return set(specs.values()) | set((lower or {}).values())


def _split_add(e: sp.Add, qs) -> tuple[sp.Basic, list]:
    known = [t for t in e.args if not (t.free_symbols & set(qs))]
    rest = [t for t in e.args if t.free_symbols & set(qs)]
    return sp.Add(*known), rest


def upper_bound(expr: sp.Basic, specs: Mapping, lower: Mapping | None = None) -> Bound:
    """Bound ``|expr|`` from above by the triangle-inequality calculus.

    Parameters
    ----------
    expr : sympy expression
        The expression whose magnitude is bounded, in the specified quantities and other terms.
    specs : mapping
        ``M -> q``: the specification ``|q| <= M`` (``{M_Theta: Theta}``).
    lower : mapping, optional
        ``eps -> q``: lower bounds ``|q| >= eps`` (needed to bound ``|1/q|``).

    Returns
    -------
    Bound
        The bound, its requirements and proof steps.

    Raises
    ------
    DerivationError
        A part of ``expr`` has no bound (a quantity with only a lower bound, a non-integer power, a
        function of a specified quantity).

    Examples
    --------
    >>> M, q, k = sp.symbols("M q k")
    >>> upper_bound(k + q, {M: q}).value
    M + Abs(k)
    >>> b = upper_bound(1 / (1 + q), {M: q})
    >>> b.value, b.requirements
    (1/(1 - M), (1 - M > 0,))
    """
    qs = _spec_quantities(specs)
    ls = _spec_quantities(lower or {})
    known = _bounded(specs, lower)
    e = sp.sympify(expr)
    if not (e.free_symbols & known):
        return Bound(sp.Abs(e))
    if e in qs:
        return Bound(qs[e])
    if e in ls:
        raise DerivationError(f"no upper bound for |{format_value(e)}|: only a lower bound is specified", expr=e)
    if e.is_Add:
        known_part, rest = _split_add(e, known)
        parts = [upper_bound(t, specs, lower) for t in rest]
        val = sp.Abs(known_part) + sp.Add(*(p.value for p in parts))
        return Bound(val, sum((p.requirements for p in parts), ()),
                      sum((p.steps for p in parts), ()) + ("triangle inequality |a + b| <= |a| + |b|",))
    if e.is_Mul:
        parts = [upper_bound(f, specs, lower) for f in e.args]
        return Bound(sp.Mul(*(p.value for p in parts)), sum((p.requirements for p in parts), ()),
                      sum((p.steps for p in parts), ()))
    if e.is_Pow and e.exp.is_Integer:
        if e.exp > 0:
            b = upper_bound(e.base, specs, lower)
            return Bound(b.value ** e.exp, b.requirements, b.steps)
        b = lower_bound(e.base, specs, lower)
        return Bound(b.value ** e.exp, b.requirements + (sp.StrictGreaterThan(b.value, 0),),
                      b.steps + ("|1/a| <= 1/L when |a| >= L > 0",))
    raise DerivationError(f"no magnitude bound for {format_value(e)}", expr=e)


def lower_bound(expr: sp.Basic, specs: Mapping, lower: Mapping | None = None) -> Bound:
    """Bound ``|expr|`` from below by the (reverse) triangle-inequality calculus.

    Parameters
    ----------
    expr : sympy expression
        The expression whose magnitude is bounded.
    specs : mapping
        ``M -> q``: the specification ``|q| <= M``.
    lower : mapping, optional
        ``eps -> q``: lower bounds ``|q| >= eps``.

    Returns
    -------
    Bound
        The bound (possibly 0), its requirements (a product of lower bounds needs each factor
        non-negative) and proof steps.

    Raises
    ------
    DerivationError
        A part of ``expr`` has no bound.

    Examples
    --------
    >>> M, q = sp.symbols("M q")
    >>> lower_bound(1 + q, {M: q}).value
    1 - M
    """
    qs = _spec_quantities(specs)
    ls = _spec_quantities(lower or {})
    known = _bounded(specs, lower)
    e = sp.sympify(expr)
    if not (e.free_symbols & known):
        return Bound(sp.Abs(e))
    if e in ls:
        return Bound(ls[e])
    if e in qs:
        return Bound(sp.Integer(0))
    if e.is_Add:
        known_part, rest = _split_add(e, known)
        if known_part == 0:
            return Bound(sp.Integer(0))
        if len(rest) == 1 and rest[0] in qs and qs[rest[0]] == ls.get(rest[0]):
            # |q| = a exactly: |k + q| >= ||k| - a| (valid on both sides of a = |k|)
            return Bound(sp.Abs(sp.Abs(known_part) - qs[rest[0]]), (),
                          ("reverse triangle inequality |k + q| >= ||k| - |q||",))
        parts = [upper_bound(t, specs, lower) for t in rest]
        val = sp.Abs(known_part) - sp.Add(*(p.value for p in parts))
        return Bound(val, sum((p.requirements for p in parts), ()),
                      sum((p.steps for p in parts), ()) + ("reverse triangle inequality |k + b| >= |k| - |b|",))
    if e.is_Mul:
        parts = [lower_bound(f, specs, lower) for f in e.args]
        reqs = sum((p.requirements for p in parts), ())
        reqs += tuple(sp.GreaterThan(p.value, 0) for p in parts if p.value.is_nonnegative is not True)
        return Bound(sp.Mul(*(p.value for p in parts)), reqs, sum((p.steps for p in parts), ()))
    if e.is_Pow and e.exp.is_Integer:
        if e.exp > 0:
            b = lower_bound(e.base, specs, lower)
            req = () if b.value.is_nonnegative else (sp.GreaterThan(b.value, 0),)
            return Bound(b.value ** e.exp, b.requirements + req, b.steps)
        b = upper_bound(e.base, specs, lower)
        return Bound(b.value ** e.exp, b.requirements, b.steps + ("|1/a| >= 1/U when |a| <= U",))
    raise DerivationError(f"no magnitude bound for {format_value(e)}", expr=e)


def _relation_margin(rel: sp.Basic) -> tuple[sp.Basic, bool]:
    """``(g, strict)`` such that ``rel`` says ``g > 0`` (strict) or ``g >= 0``."""
    if isinstance(rel, (sp.StrictGreaterThan, sp.GreaterThan)):
        return rel.lhs - rel.rhs, isinstance(rel, sp.StrictGreaterThan)
    if isinstance(rel, (sp.StrictLessThan, sp.LessThan)):
        return rel.rhs - rel.lhs, isinstance(rel, sp.StrictLessThan)
    raise DerivationError(f"not an inequality: {format_value(rel)}", relation=rel)


def _abs_as_positive(e: sp.Basic) -> sp.Basic:
    """Replace each ``|x|`` by a positive symbol (magnitudes of nonzero transfer functions)."""
    e = sp.sympify(e)
    return e.xreplace({a: sp.Dummy("abs", positive=True) for a in e.atoms(sp.Abs)})


def requirements_met(requirements: Iterable, conditions: Iterable) -> list:
    """List the requirements not implied by the conditions.

    A requirement ``g > 0`` (or ``>=``) is met if sympy's assumptions prove it (magnitudes taken
    positive), or if a condition states ``c > 0`` with ``g / c`` provably positive.

    Parameters
    ----------
    requirements : iterable of sympy relationals
        What a bound needs (:attr:`Bound.requirements`); ``true`` is met, ``false`` never.
    conditions : iterable of sympy relationals
        What the hypotheses supply (``M_Theta < 1``); other kinds of condition are ignored.

    Returns
    -------
    list
        The unmet requirements, in order (empty when all are met).

    Raises
    ------
    DerivationError
        A requirement is not an inequality.

    Examples
    --------
    >>> M = sp.Symbol("M")
    >>> requirements_met([1 - M > 0], [M < 1]), requirements_met([1 - M > 0], [])
    ([], [1 - M > 0])
    """
    conds = [_relation_margin(c) for c in conditions
             if isinstance(c, (sp.StrictGreaterThan, sp.GreaterThan, sp.StrictLessThan, sp.LessThan))]
    unmet = []
    for r in requirements:
        if r is sp.true:
            continue
        if r is sp.false:
            unmet.append(r)
            continue
        g, strict = _relation_margin(r)
        ga = _abs_as_positive(g)
        if (ga.is_positive if strict else ga.is_nonnegative):
            continue
        ok = False
        for c, cstrict in conds:
            if strict and not cstrict:
                continue
            ratio = cancel(g / c) if c != 0 else None
            if ratio is None:
                continue
            # g = ratio * c: c > 0 (or >= 0) by the condition, ratio > 0 (or >= 0) by assumptions
            ratio = _abs_as_positive(ratio)
            if (ratio.is_positive if strict else ratio.is_nonnegative):
                ok = True
                break
        if not ok:
            unmet.append(r)
    return unmet


def _abs_symbol(f: sp.Basic) -> sp.Symbol:
    f = sp.expand(f)
    syms = sorted(f.free_symbols, key=sp.default_sort_key)
    lc = sp.Poly(f, *syms).LC() if syms else f
    if lc.is_number and (lc.is_negative or (lc.is_real is False and sp.im(lc).is_negative)):
        f = -f
    return sp.Symbol(f"|{sp.sstr(f)}|", positive=True)


def canonical_abs(expr: sp.Basic) -> sp.Basic:
    """Replace each ``|x|`` by a product of positive symbols ``|f_i|^k_i`` over the factors of ``x``.

    ``|P/R_d - 1|`` and ``|P - R_d|/|R_d|`` become the same expression, so two
    magnitude expressions can be compared with the exact zero test.

    Parameters
    ----------
    expr : sympy expression
        An expression with ``Abs``.

    Returns
    -------
    sympy expression
        ``expr`` with each ``Abs`` replaced by positive symbols named ``|f|`` (the sign of each factor
        normalized) and the magnitudes of numeric factors.

    Examples
    --------
    >>> P, R_d = sp.symbols("P R_d")
    >>> canonical_abs(sp.Abs(P / R_d - 1)) == canonical_abs(sp.Abs(P - R_d) / sp.Abs(R_d))
    True
    """
    expr = sp.sympify(expr)

    def conv(a: sp.Abs) -> sp.Basic:
        num, den = sp.fraction(sp.together(a.args[0]))
        out = sp.Integer(1)
        for part, sign in ((num, 1), (den, -1)):
            coeff, factors = sp.factor_list(part)
            out *= sp.Abs(coeff) ** sign
            for f, k in factors:
                if f.is_number:
                    out *= sp.Abs(f) ** (k * sign)
                else:
                    out *= _abs_symbol(f) ** (k * sign)
        return out

    return expr.replace(lambda e: isinstance(e, sp.Abs), conv)


def positive_under(expr: sp.Basic, conditions: Iterable) -> bool:
    """Tell whether ``expr`` is provably positive: every factor positive, up to an even number of sign flips.

    Parameters
    ----------
    expr : sympy expression
        A rational expression (magnitudes ``|.|`` count as positive).
    conditions : iterable of sympy relationals
        Hypotheses: a factor that is a positive multiple of a condition's margin is positive.

    Returns
    -------
    bool
        True when the sign is proven positive; False when it is negative or undecided.

    Examples
    --------
    >>> M = sp.Symbol("M")
    >>> positive_under(3 * (M - 1) ** 2, [M < 1]), positive_under(M - 1, [M < 1]), positive_under(1 - M, [])
    (True, False, False)
    """
    num, den = sp.fraction(cancel(expr, together=True))
    cn, fn = sp.factor_list(num)
    cd, fd = sp.factor_list(den)
    coeff = cn / cd
    factors = list(fn) + list(fd)
    if not (coeff.is_number and coeff.is_real and coeff != 0):
        return False
    negative = bool(coeff.is_negative)
    margins = [(_relation_margin(c)[0]) for c in conditions
               if isinstance(c, (sp.StrictGreaterThan, sp.GreaterThan, sp.StrictLessThan, sp.LessThan))]

    def positive(g: sp.Basic) -> bool:
        if _abs_as_positive(g).is_positive:
            return True
        return any(cancel(g / m).is_number and cancel(g / m).is_positive for m in margins if m != 0)

    for f, k in factors:
        if positive(f):
            continue
        if positive(-f):
            negative ^= bool(k % 2)
            continue
        return False
    return not negative


def same_inequality(a: Inequality, b: Inequality, conditions: Iterable = ()) -> bool:
    """Tell whether ``a`` and ``b`` state the same inequality up to a positive factor.

    Both are reduced to ``slack >= 0`` with magnitudes in canonical form; they
    agree when the ratio of the slacks is positive under the conditions.

    Parameters
    ----------
    a, b : Inequality
        The two inequalities (their ``given`` substitutions are applied first).
    conditions : iterable of sympy relationals
        Hypotheses that may make the ratio of the slacks positive.

    Returns
    -------
    bool
        True when the slacks are equal or have a provably positive ratio.
    """
    sa = canonical_abs(sp.sympify(a.slack()).xreplace(a.given_map))
    sb = canonical_abs(sp.sympify(b.slack()).xreplace(b.given_map))
    if sb == 0:
        return is_identically_zero(sa)
    if is_identically_zero(sa - sb):
        return True
    ratio = cancel(sa / sb, together=True)
    return positive_under(ratio, conditions)
