"""Bound recipes: magnitude inequalities derived from exact identities by the triangle inequality.

Each feasibility inequality of Chapter 3 is obtained in two steps:

1. an *anchor identity*, computed by elimination (:func:`~hapticsym.derivations.models.elimination.express`),
   e.g. ``R_d = P S / (1 + Theta)`` (3.7) or ``1 = (P/R_d) S - Theta`` (from (3.3));
2. bounds on the magnitude of its right side, built by the triangle calculus of :mod:`.triangle`
   (:func:`~.triangle.upper_bound`, :func:`~.triangle.lower_bound`) from ``|q(jw)| <= M_q``.

The calculus records every requirement it needs (``1 - M_Theta > 0``) and the
recipe refuses to derive a bound whose requirements are not among the record's
hypotheses.  Recipes: :class:`TriangleAffine` (two specifications that cannot
both be small), :class:`TriangleBound` (bounds on a known transfer function),
:class:`BoxVertices` (an inequality between bounds only, proven at the vertices
of the box of admissible bound values).
"""

from __future__ import annotations

import itertools
from collections.abc import Iterable

import sympy as sp

from hapticsym.derivations.algebra.rational import cancel, is_identically_zero
from hapticsym.derivations.errors import DerivationError, InvalidValue, format_value
from hapticsym.derivations.recipes.triangle import (
    Bound,
    canonical_abs,
    lower_bound,
    positive_under,
    requirements_met,
    upper_bound,
)
from hapticsym.derivations.statements.forms import Inequality
from hapticsym.derivations.statements.specs import SpecKind

__all__ = [
    "TriangleAffine", "TriangleBound", "IntervalBound", "WorstCaseBound", "BoxVertices", "box_minimum",
]



_ANCHORS: dict = {}


def _cached_anchor(recipe, record, compute):
    key = (id(recipe), record.key)
    got = _ANCHORS.get(key)
    if got is None:
        got = _ANCHORS[key] = compute(record)
    return got


class TriangleAffine:
    """Two specifications that cannot both be small.

    Eliminating the controller writes ``first = a + b * second`` with ``a``,
    ``b`` free of the controller (checked to be affine).  Then
    ``a = first - b * second`` and the triangle inequality gives
    ``|a| <= M_first + |b| M_second``.

    Parameters
    ----------
    first, second : Symbol
        The specified quantities (``Theta`` and ``S`` for (3.4)).
    coordinates : iterable of Symbol
        The known primitives kept besides ``second`` (``P, R_d``).
    anchor : str
        Label of the identity the anchor comes from (for the proof text).
    """

    def __init__(self, first: sp.Symbol, second: sp.Symbol, coordinates: Iterable[sp.Symbol],
                 anchor: str = "") -> None:
        self.first = first
        self.second = second
        self.coordinates = tuple(coordinates)
        self.anchor = anchor

    def anchor_identity(self, record) -> tuple[sp.Basic, sp.Basic]:
        """``(a, first - b*second)``: the exact identity the bound rests on (cached per record).

        Parameters
        ----------
        record : Record
            The catalog record (:class:`~hapticsym.derivations.statements.record.Record`) whose model and
            printed substitutions the controller is eliminated in.

        Returns
        -------
        (Basic, Basic)
            ``a`` and ``first - b*second``, equal identically in the model.

        Raises
        ------
        DerivationError
            If ``first`` is not affine in ``second``.
        """
        return _cached_anchor(self, record, self._anchor)

    def _anchor(self, record) -> tuple[sp.Basic, sp.Basic]:
        from hapticsym.derivations.models.elimination import express

        e = express(record.model, self.first, (self.second,) + self.coordinates, record.printed.given_map)
        a = cancel(e.subs(self.second, 0))
        b = cancel(sp.diff(e, self.second))
        if not is_identically_zero(e - (a + b * self.second)):
            raise DerivationError(f"{self.first} is not affine in {self.second}: {format_value(e)}", expr=e)
        return a, self.first - b * self.second

    def proof(self, record) -> list[str]:
        """The proof of the bound: the anchor identity, the triangle inequality, the bounds.

        Parameters
        ----------
        record : Record
            The catalog record (:class:`~hapticsym.derivations.statements.record.Record`): its ``printed``
            form is an :class:`~hapticsym.derivations.statements.forms.Inequality`, its ``model`` the
            context the symbols are read in.

        Returns
        -------
        list of str
            The steps of the proof, one line each.
        """
        a, rhs = self.anchor_identity(record)
        src = f" (from {self.anchor})" if self.anchor else ""
        return [f"anchor identity{src}: {sp.sstr(a)} = {sp.sstr(rhs)}, checked exactly",
                "triangle inequality |x - y| <= |x| + |y|",
                "bounds " + ", ".join(f"|{q}| <= {m}" for m, q in record.printed.spec_map.items())]

    def describe(self) -> str:
        """Describe the method for the report: controller eliminated, then the triangle inequality."""
        return f"eliminate the controller between {self.first} and {self.second}; triangle inequality"

    def derive(self, record) -> Inequality:
        """Derive the inequality ``M_first + |b| M_second >= |a|`` (the bound of (3.4) and its kin).

        Parameters
        ----------
        record : Record
            The catalog record (:class:`~hapticsym.derivations.statements.record.Record`): its ``printed``
            form is an :class:`~hapticsym.derivations.statements.forms.Inequality`, its ``model`` the
            context the symbols are read in.

        Returns
        -------
        Inequality
            The bound on ``|a|`` by the specifications, from the anchor identity.

        Raises
        ------
        DerivationError
            If the bound needs a requirement that is not among the record's hypotheses.
        """
        form = record.printed
        a, rhs = self.anchor_identity(record)
        ub = upper_bound(rhs, form.spec_map)
        unmet = requirements_met(ub.requirements, record.hypothesis_conditions())
        if unmet:
            raise DerivationError(f"{record.key}: the bound needs {format_value(unmet)}, not among the hypotheses",
                                  requirements=unmet)
        return Inequality(ub.value, ">=", sp.Abs(a), form.specs, form.given)


class TriangleBound:
    """Bounds on a known transfer function written in specified quantities.

    ``target`` (e.g. ``R_d``) is expressed in ``coordinates`` (e.g. ``P, S, Theta``)
    and its magnitude bounded above or below by the calculus of this module.

    Parameters
    ----------
    target : Symbol
        The bounded transfer function.
    coordinates : iterable of Symbol
        The quantities ``target`` is expressed in.
    direction : str
        ``"upper"`` or ``"lower"``.
    anchor : str
        Label of the identity the anchor comes from (for the proof text).

    Raises
    ------
    InvalidValue
        If ``direction`` is neither ``"upper"`` nor ``"lower"``.
    """

    split = True  # a lower-bounded quantity is split out by partial fractions

    def __init__(self, target: sp.Symbol, coordinates: Iterable[sp.Symbol], direction: str,
                 anchor: str = "") -> None:
        if direction not in ("upper", "lower"):
            raise InvalidValue(f"direction must be 'upper' or 'lower', got {direction!r}")
        self.target = target
        self.coordinates = tuple(coordinates)
        self.direction = direction
        self.anchor = anchor

    def anchor_identity(self, record) -> tuple[sp.Basic, sp.Basic]:
        """``(target, expression)``: the exact identity the bound rests on (cached per record).

        Parameters
        ----------
        record : Record
            The catalog record (:class:`~hapticsym.derivations.statements.record.Record`) whose model and
            printed substitutions ``target`` is expressed in.

        Returns
        -------
        (Symbol, Basic)
            ``target`` and its expression in the coordinates (split by partial fractions over the
            lower-bounded quantities).
        """
        return _cached_anchor(self, record, self._anchor)

    def _anchor(self, record) -> tuple[sp.Basic, sp.Basic]:
        from hapticsym.derivations.models.elimination import express

        e = express(record.model, self.target, self.coordinates, record.printed.given_map)
        form = record.printed
        lower = {m: q for m, q in form.lower_spec_map.items() if m not in form.equal_spec_map}
        if lower and self.split:
            # a lower-bounded quantity may appear only through 1/q: split the expression over it
            for q in lower.values():
                e = sp.apart(e, q) if e.has(q) else e
        return self.target, e

    def _bound(self, record) -> Bound:
        _, e = self.anchor_identity(record)
        fn = upper_bound if self.direction == "upper" else lower_bound
        return fn(e, record.printed.spec_map, record.printed.lower_spec_map)

    def proof(self, record) -> list[str]:
        """The proof of the bound: the anchor identity, the calculus's steps, its requirements.

        Parameters
        ----------
        record : Record
            The catalog record (:class:`~hapticsym.derivations.statements.record.Record`): its ``printed``
            form is an :class:`~hapticsym.derivations.statements.forms.Inequality`, its ``model`` the
            context the symbols are read in.

        Returns
        -------
        list of str
            The steps of the proof, one line each.
        """
        t, e = self.anchor_identity(record)
        b = self._bound(record)
        src = f" (from {self.anchor})" if self.anchor else ""
        steps = [f"anchor identity{src}: {t} = {sp.sstr(e)}, checked exactly"]
        steps += list(dict.fromkeys(b.steps))
        if b.requirements:
            steps.append("requires " + ", ".join(sp.sstr(r) for r in b.requirements))
        return steps

    def describe(self) -> str:
        """Describe the method for the report: the bound on ``|target|`` from its expression."""
        return f"{self.direction} bound on |{self.target}| from its expression in {self.coordinates}"

    def derive(self, record) -> Inequality:
        """Derive the inequality: ``|target|`` bounded above or below by the specifications.

        Parameters
        ----------
        record : Record
            The catalog record (:class:`~hapticsym.derivations.statements.record.Record`): its ``printed``
            form is an :class:`~hapticsym.derivations.statements.forms.Inequality`, its ``model`` the
            context the symbols are read in.

        Returns
        -------
        Inequality
            ``|target| <= bound`` (upper) or ``|target| >= bound`` (lower).

        Raises
        ------
        DerivationError
            If the bound needs a requirement that is not among the record's hypotheses.
        """
        form = record.printed
        b = self._bound(record)
        unmet = requirements_met(b.requirements, record.hypothesis_conditions())
        if unmet:
            raise DerivationError(f"{record.key}: the bound needs {format_value(unmet)}, not among the hypotheses",
                                  requirements=unmet)
        rel = "<=" if self.direction == "upper" else ">="
        return Inequality(sp.Abs(self.target), rel, b.value, form.specs, form.given)


def _drop_abs(expr: sp.Basic, conditions: Iterable) -> sp.Basic:
    """``|x|`` replaced by ``x`` or ``-x`` where the sign of ``x`` is provable under the conditions."""
    conditions = list(conditions)

    def conv(x: sp.Abs) -> sp.Basic:
        arg = x.args[0]
        if positive_under(arg, conditions):
            return arg
        if positive_under(-arg, conditions):
            return -arg
        return x

    return sp.sympify(expr).replace(lambda e: isinstance(e, sp.Abs), conv)


class IntervalBound(TriangleBound):
    """A bound over a class ``lo <= |q| <= hi`` from the bound ``g(a)`` at ``|q| = a`` exactly.

    The calculus bounds ``|target|`` by ``g(a)`` for ``|q| = a`` ((5.25) from (5.21)); when
    ``g`` is monotone on ``0 < a < 1`` (its derivative's factors have a provable sign), the
    bound over ``lo <= a <= hi`` is ``g`` at the proper end of the interval (Proposition 5.4.1).
    The record's hypotheses must give ``lo > 0`` and ``hi < 1``.

    Parameters
    ----------
    target, coordinates, direction, anchor : as for :class:`TriangleBound`
    quantity : Symbol
        The quantity ``q`` whose magnitude ranges over the interval.
    interval : (Symbol, Symbol)
        The bound symbols ``(lo, hi)``.
    """

    split = False

    def __init__(self, target: sp.Symbol, coordinates: Iterable[sp.Symbol], direction: str, quantity: sp.Symbol,
                 interval: tuple, anchor: str = "") -> None:
        super().__init__(target, coordinates, direction, anchor)
        self.quantity = quantity
        self.interval = tuple(interval)

    def describe(self) -> str:
        """Describe the method for the report: the bound at the end of the interval (monotone)."""
        lo, hi = self.interval
        return (f"{self.direction} bound on |{self.target}| at |{self.quantity}| = a, monotone in a, "
                f"at the end of {lo} <= a <= {hi}")

    def _bound(self, record) -> Bound:
        _, e = self.anchor_identity(record)
        a = sp.Dummy("a", positive=True)
        fn = upper_bound if self.direction == "upper" else lower_bound
        g = fn(e, {a: self.quantity}, {a: self.quantity})
        lo, hi = self.interval
        unmet = requirements_met([sp.StrictGreaterThan(lo, 0), sp.StrictGreaterThan(1 - hi, 0)],
                                 record.hypothesis_conditions())
        if unmet:
            raise DerivationError(f"{record.key}: the interval bound needs {format_value(unmet)} among the hypotheses",
                                  requirements=unmet)
        inside = [sp.StrictGreaterThan(a, 0), sp.StrictGreaterThan(1 - a, 0)]
        value = _drop_abs(g.value, inside)
        slope = sp.diff(value, a)
        if positive_under(slope, inside):
            end, how = (hi, "increasing") if self.direction == "upper" else (lo, "increasing")
        elif positive_under(-slope, inside):
            end, how = (lo, "decreasing") if self.direction == "upper" else (hi, "decreasing")
        else:
            raise DerivationError(f"{record.key}: the bound {format_value(value)} is not provably monotone in a on "
                                  "(0, 1)", bound=value)
        steps = g.steps + (f"the bound {sp.sstr(value)} is {how} in a on (0, 1): take a = {end}",)
        return Bound(cancel(value.subs(a, end)), g.requirements, steps)


class WorstCaseBound(TriangleBound):
    """A bound implied by a worst-case specification over a class of environments (Proposition 6.2.1).

    The specification ``(eps, Q, "worst", X, m)`` of the printed inequality says
    ``sup_{|X(jw)| <= m} |Q(jw)| <= eps``.  With ``Q`` written in the ratio ``r = X/K``
    (``K`` the *carrier*: ``r = P_e/T_ms``, ``K = T_ms``):

    1. the calculus bounds ``|Q| <= U(a)`` for ``|r| <= a``; the bound is attained at ``r = -a``
       (checked exactly), so the supremum over the class is ``U(m/|K|)``;
    2. ``U`` is increasing on ``0 < a < 1`` (its derivative's factors are positive), so
       ``U(m/|K|) <= eps`` exactly when ``|K| >= m/a*`` with ``U(a*) = eps``;
    3. the target, written in ``K`` and the other coordinates, is bounded below with
       ``|K| >= m/a*``.

    Parameters
    ----------
    target : Symbol
    coordinates : iterable of Symbol
        The coordinates of the target besides ``carrier``.
    ratio, carrier : Symbol
        ``r`` and ``K`` above.
    anchor : str
    """

    split = False

    def __init__(self, target: sp.Symbol, coordinates: Iterable[sp.Symbol], ratio: sp.Symbol, carrier: sp.Symbol,
                 anchor: str = "") -> None:
        super().__init__(target, (carrier, *coordinates), "lower", anchor)
        self.ratio = ratio
        self.carrier = carrier

    def describe(self) -> str:
        """Describe the method for the report: the worst case over the class, then the lower bound."""
        return (f"worst case over the class: sup |Q| = U(m/|{self.carrier}|), attained; U increasing; "
                f"lower bound on |{self.target}| from |{self.carrier}| >= m/a*")

    def _worst(self, record) -> tuple:
        from hapticsym.derivations.models.elimination import express

        form = record.printed
        worst = [spec for spec in form.specs if spec.kind is SpecKind.WORST]
        if len(worst) != 1:
            raise DerivationError(f"{record.key}: a worst-case bound needs one worst-case specification "
                                  f"worst(eps, Q, X, m), got {len(worst)}")
        eps, q, m = worst[0].bound, worst[0].quantity, worst[0].radius
        a = sp.Dummy("a", positive=True)
        eq = express(record.model, q, (self.ratio,), form.given_map)
        bound = upper_bound(eq, {a: self.ratio})
        inside = [sp.StrictGreaterThan(a, 0), sp.StrictGreaterThan(1 - a, 0)]
        U = _drop_abs(bound.value, inside)
        attained = cancel(eq.subs(self.ratio, -a))  # real for real a: |Q(-a)| = +-Q(-a)
        if U.has(sp.Abs) or not (is_identically_zero(attained - U) or is_identically_zero(attained + U)):
            raise DerivationError(f"{record.key}: the bound {format_value(U)} is not attained at {self.ratio} = -a",
                                  bound=U)
        if not positive_under(sp.diff(U, a), inside):
            raise DerivationError(f"{record.key}: {format_value(U)} is not provably increasing in a on (0, 1)",
                                  bound=U)
        roots = [r for r in sp.solve(sp.Eq(U, eps), a) if positive_under(r, ())]
        if len(roots) != 1:
            raise DerivationError(f"{record.key}: U(a) = {format_value(eps)} has no unique positive root: "
                                  f"{format_value(roots)}", level=eps, roots=roots)
        return m, roots[0], U, eq

    def _bound(self, record) -> Bound:
        m, a_star, U, eq = self._worst(record)
        _, e = self.anchor_identity(record)
        L = sp.Dummy("L", positive=True)
        b = lower_bound(e, {}, {L: self.carrier})
        steps = (f"{self.target} class: |Q| = |{sp.sstr(eq)}| <= {sp.sstr(U)} for |{self.ratio}| <= a, attained at "
                 f"{self.ratio} = -a", f"{sp.sstr(U)} increasing on (0, 1); U(a*) = eps at a* = {sp.sstr(a_star)}",
                 f"so |{self.carrier}| >= m/a* = {sp.sstr(cancel(m / a_star))}") + b.steps
        return Bound(cancel(b.value.subs(L, m / a_star)), b.requirements, steps)


def box_minimum(slack: sp.Basic, variables: Iterable[sp.Symbol], conditions: Iterable = ()) -> tuple:
    """Minimum over the box ``[0, 1]^n`` of the numerator of a slack, via its vertices.

    The slack is brought over a common denominator whose factors must be
    positive on the box (by sympy's assumptions or by the conditions).  Positive
    magnitude factors are divided out, and what remains must be multilinear in
    the variables: a multilinear polynomial attains its extremes on a box at the
    vertices, so the minimum over the vertices is exact.

    Parameters
    ----------
    slack : Basic
        The slack of the inequality (``lhs - rhs``, to be shown non-negative).
    variables : iterable of Symbol
        The variables ranging over ``[0, 1]``.
    conditions : iterable
        Conditions (sympy relationals) that may prove the denominator's factors positive.

    Returns
    -------
    (core, minimum)
        The multilinear core polynomial and its exact minimum over the box.

    Raises
    ------
    DerivationError
        If a denominator factor is not provably positive or the core is not multilinear.
    """
    vs = list(variables)
    num, den = sp.fraction(sp.together(canonical_abs(slack)))
    if not positive_under(den, conditions):
        raise DerivationError(f"cannot show the denominator {format_value(den)} is positive", denominator=den)
    coeff, factors = sp.factor_list(num)
    core = sp.Integer(1)
    sign = coeff
    for f, k in factors:
        if f.free_symbols & set(vs):
            core *= f**k
        elif f.is_positive:
            continue
        else:
            raise DerivationError(f"factor {format_value(f)} of the slack is not known to be positive", factor=f)
    core = sp.expand(core * (1 if sign > 0 else -1))
    poly = sp.Poly(core, *vs)
    if any(d > 1 for m in poly.monoms() for d in m):
        raise DerivationError(f"{format_value(core)} is not multilinear in {vs}", expr=core)
    values = [core.subs(dict(zip(vs, corner))) for corner in itertools.product((0, 1), repeat=len(vs))]
    return core, min(values)


class BoxVertices:
    """Inequalities between bound values only, proven on the box of admissible values.

    Parameters
    ----------
    variables : iterable of Symbol
        Bound symbols ranging over ``[0, 1)`` (``M_Theta``, ``M_T``).
    """

    def __init__(self, variables: Iterable[sp.Symbol]) -> None:
        self.variables = tuple(variables)

    def describe(self) -> str:
        """Describe the method for the report: the exact minimum at the vertices of the box."""
        return "multilinear inequality on [0, 1)^n, exact minimum at the vertices"

    def proof(self, record) -> list[str]:
        """The proof: the slack's numerator is multilinear, and its minimum over the vertices.

        Parameters
        ----------
        record : Record
            The catalog record (:class:`~hapticsym.derivations.statements.record.Record`): its ``printed``
            form is an :class:`~hapticsym.derivations.statements.forms.Inequality`, its ``model`` the
            context the symbols are read in.

        Returns
        -------
        list of str
            The steps of the proof, one line each.
        """
        core, m = box_minimum(record.printed.slack().xreplace(record.printed.given_map),
                              self.variables, record.hypothesis_conditions())
        return [f"slack numerator {sp.sstr(core)} is multilinear in {self.variables}",
                f"its minimum over the vertices of [0,1]^{len(self.variables)} is {m}"]

    def derive(self, record) -> Inequality:
        """Derive the inequality: the slack's multilinear core and its exact minimum over the box (:func:`box_minimum`).

        Parameters
        ----------
        record : Record
            The catalog record (:class:`~hapticsym.derivations.statements.record.Record`): its ``printed``
            form is an :class:`~hapticsym.derivations.statements.forms.Inequality`, its ``model`` the
            context the symbols are read in.

        Returns
        -------
        Inequality
            ``core >= minimum``: the slack is non-negative on the box exactly when the minimum is.

        Raises
        ------
        DerivationError
            If the slack's denominator is not provably positive or its core is not multilinear.
        """
        form = record.printed
        core, m = box_minimum(form.slack().xreplace(form.given_map), self.variables,
                              record.hypothesis_conditions())
        return Inequality(core, ">=", m, form.specs, form.given)
