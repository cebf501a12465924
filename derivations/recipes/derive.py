"""Derivation recipes: how the derived form of a record is computed from its model.

The central operation is elimination, :func:`~hapticsym.derivations.models.elimination.express` (its own
module): a quantity of the text in chosen coordinates, e.g. the identity (3.3) computed rather than typed.

Recipes (each registered as the default of its form with
:func:`~hapticsym.derivations.statements.record.register_default_recipe`):

* :class:`Express` -- identities: the left side expressed in the symbols of the
  printed right side;
* :class:`ExactLimit` -- limits: the exact limit of the rational function;
* :class:`CanonicalCondition` -- equivalences: the polynomial sign condition
  equivalent to the left condition;
* :class:`SolveLaw` -- pole-location statements: the controller law solved from
  its defining equation.

Inequality recipes live in :mod:`hapticsym.derivations.recipes.bounds`; the recipes that measure (values,
frequency and step claims, integrals) in :mod:`hapticsym.derivations.recipes.measure`.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping

import sympy as sp

from hapticsym.derivations.algebra.rational import cancel, joint_limit, rational_limit, real_coordinates
from hapticsym.derivations.errors import DerivationError, format_value
from hapticsym.derivations.models.context import FREE, Context
from hapticsym.derivations.models.elimination import express, rhs_coordinates, tidy, vanishes
from hapticsym.derivations.statements.forms import (
    Equivalence,
    IdentityClaim,
    LimitClaim,
    PoleLocation,
)
from hapticsym.derivations.statements.record import register_default_recipe
from hapticsym.derivations.symbols import omega, s

__all__ = ["Express", "SolveGiven", "ExactLimit", "CanonicalCondition", "SolveLaw", "limit_function",
           "condition_polynomial"]


class Express:
    """IdentityClaim recipe: the printed left side, expressed in the symbols of the printed right side.

    When the left side is not a function of those symbols alone (the printed
    identity cannot hold), the derived right side is the left side's closed
    form in the primitives.

    Parameters
    ----------
    coordinates : iterable of Symbol, optional
        Override the coordinates (default: the known symbols of the printed right side).
    eliminate : iterable of Symbol, optional
        The primitives to solve for.
    """

    def __init__(self, coordinates: Iterable[sp.Symbol] | None = None,
                 eliminate: Iterable[sp.Symbol] | None = None) -> None:
        self.coordinates = None if coordinates is None else tuple(coordinates)
        self.eliminate = None if eliminate is None else tuple(eliminate)

    def describe(self) -> str:
        """Describe the method for the report: elimination by sympy ``solve`` and ``cancel``."""
        return "express the left side in the symbols of the right side (sympy solve + cancel)"

    def derive(self, record) -> IdentityClaim:
        """Derive the identity: the printed left side expressed in the coordinates, under the printed substitutions.

        Parameters
        ----------
        record : Record
            The catalog record (:class:`hapticsym.derivations.statements.record.Record`) to derive: its
            ``printed`` form is an :class:`~hapticsym.derivations.statements.forms.IdentityClaim`, and its
            ``model`` is the context (:class:`~hapticsym.derivations.models.context.Context`) the symbols are
            read in.

        Returns
        -------
        IdentityClaim
            The printed left side and, as right side, its expression in the coordinates (or, if it is not a
            function of the printed right side's symbols alone, its closed form in the primitives).

        Raises
        ------
        DerivationError
            If the left side cannot be expressed (in the given ``coordinates``, or else in the primitives).
        """
        form = record.printed
        ctx = record.model
        given = form.given_map
        coords = list(self.coordinates) if self.coordinates is not None else rhs_coordinates(ctx, form.rhs, given)

        def one(e):
            try:
                return tidy(express(ctx, e, coords, given, self.eliminate))
            except DerivationError:
                if self.coordinates is not None:
                    raise
                # the left side is not a function of the printed right side's symbols alone:
                # give its closed form in the primitives instead
                return tidy(express(ctx, e, [p for p in ctx.primitives if p not in given], given))

        rhs = form.lhs.applyfunc(one) if isinstance(form.lhs, sp.MatrixBase) else one(form.lhs)
        return IdentityClaim(form.lhs, rhs, form.given)


def limit_function(context: Context, form: LimitClaim) -> tuple[sp.Basic, sp.Symbol]:
    """The limit's expression as a rational function of one variable, and that variable.

    Parameters
    ----------
    context : Context
        The model context the limit's symbols are read in.
    form : LimitClaim
        The limit; ``form.via`` names the primitive that moves when ``form.var`` is a derived quantity.

    Returns
    -------
    (expression, variable)
        The expression, resolved in the primitives, and the variable of the limit (a tuple of primitives for
        a joint limit, ``s`` for a limit in ``omega`` at 0 or infinity, a dummy for a derived quantity).

    Raises
    ------
    DerivationError
        If a joint limit moves a non-primitive, or a limit in a derived quantity names no ``via``.
    """
    given = form.given_map
    env = context.env(given)
    var = form.var
    if isinstance(form.expr, sp.Abs):  # the limit of |g| is |lim g|
        from dataclasses import replace

        return limit_function(context, replace(form, expr=form.expr.args[0]))
    if isinstance(var, tuple):  # joint limit in several primitives
        bad = [v for v in var if v not in context.primitives]
        if bad:
            raise DerivationError(f"a joint limit moves primitives only; {bad} are not primitives of {context.name}")
        return cancel(env.with_overrides(dict.fromkeys(var, FREE)).resolve(form.expr)), var
    if var in context.primitives or var in (s, omega) or (var.is_Symbol and not context.knows(var)):
        e = env.resolve(form.expr)
        if var == omega and form.point in (0, sp.oo):
            # a rational function has the same limit along s = j omega as in s: stay free of I
            return sp.together(e), s
        if var == omega:
            e = e.subs(s, sp.I * omega)
        return cancel(e), var
    rho = sp.Dummy("rho")
    if form.via is None:
        raise DerivationError(f"limit in {var}: name the primitive that moves (via=...)")
    coords = [p for p in context.primitives if p != form.via and p not in given]
    e = express(context, form.expr, coords, given, eliminate=None, named={rho: var})
    return e, rho


class ExactLimit:
    """LimitClaim recipe: the exact limit of the rational function (leading coefficients / lowest orders)."""

    def describe(self) -> str:
        """Describe the method for the report: degrees and leading coefficients of the rational function."""
        return "exact limit of a rational function (degrees and leading coefficients)"

    def derive(self, record) -> LimitClaim:
        """Derive the limit: its exact value from the rational function of :func:`limit_function`.

        Parameters
        ----------
        record : Record
            The catalog record (:class:`hapticsym.derivations.statements.record.Record`) to derive: its
            ``printed`` form is a :class:`~hapticsym.derivations.statements.forms.LimitClaim`, and its ``model``
            is the context (:class:`~hapticsym.derivations.models.context.Context`) the symbols are read in.

        Returns
        -------
        LimitClaim
            The printed limit with its exact value (``zoo`` when it is infinite); ``|lim g|`` for a limit of ``|g|``.

        Raises
        ------
        DerivationError
            If the limit's expression cannot be written as a rational function of one variable.
        """
        form = record.printed
        e, v = limit_function(record.model, form)
        value = joint_limit(e, v, form.point) if isinstance(v, tuple) else rational_limit(e, v, form.point)
        value = tidy(value) if value != sp.zoo else value
        if isinstance(form.expr, sp.Abs) and value != sp.zoo:
            value = sp.Abs(value)
        return LimitClaim(form.expr, form.var, form.point, value, form.via, form.given)


def condition_polynomial(context: Context, cond: sp.Basic, coordinates: Iterable[sp.Symbol],
                         on_axis: bool, given: Mapping | None = None) -> tuple[sp.Basic, str]:
    """A condition rewritten as ``poly REL 0``, with ``poly`` a polynomial.

    Quantities listed in ``coordinates`` stay symbols; everything else is
    resolved in the primitives.  For sign conditions the complex symbols are
    written in real coordinates (``R = R_re + j R_im``), ``|A| <= c`` becomes
    ``c^2 - A conj(A) >= 0`` and ``Re``/``Im`` become rational.  The common
    denominator is then a product of squared moduli, positive wherever the
    condition is defined, and is dropped: ``poly`` is the numerator only.

    Parameters
    ----------
    context : Context
        The model context the condition's symbols are read in.
    cond : Basic
        The condition: a sympy relational (``>=``, ``>``, ``<=``, ``<``, ``Eq`` or ``Ne``).
    coordinates : iterable of Symbol
        The quantities that stay symbols.
    on_axis : bool
        Whether the condition is read on the imaginary axis (``s = j omega``).
    given : mapping, optional
        Substitutions ``symbol -> value`` in force.

    Returns
    -------
    (poly, relation)
        ``poly`` is written with ``re(x)``, ``im(x)`` of the complex symbols;
        relation is ``">="`` for sign conditions, ``"=="`` or ``"!="`` for equalities.

    Raises
    ------
    DerivationError
        If the condition is not a comparison or equality, or is not real-valued.
    """
    env = context.env(given)
    env = env.with_overrides({x: FREE for x in coordinates})

    def res(e):
        out = env.resolve(e)
        if on_axis:
            out = out.subs(s, sp.I * omega)
        return out

    if isinstance(cond, (sp.Eq, sp.Ne)):
        num, _ = sp.fraction(sp.together(res(cond.lhs) - res(cond.rhs)))
        return sp.expand(num), ("==" if isinstance(cond, sp.Eq) else "!=")
    if isinstance(cond, (sp.GreaterThan, sp.StrictGreaterThan)):
        big, small = cond.lhs, cond.rhs
    elif isinstance(cond, (sp.LessThan, sp.StrictLessThan)):
        big, small = cond.rhs, cond.lhs
    else:
        raise DerivationError(f"unsupported condition {format_value(cond)}", condition=cond)
    big, small = res(big), res(small)
    if big.has(sp.Abs) or small.has(sp.Abs):
        big, small = _square_side(big), _square_side(small)
    diff = big - small
    complex_syms = sorted((x for x in diff.free_symbols if not x.is_real), key=sp.default_sort_key)
    expr, mapping = real_coordinates(diff, complex_syms)
    # together() without expanding into real and imaginary parts first: the
    # denominator stays a product of conjugate pairs w * conj(w) = |w|^2 > 0
    num, _ = sp.fraction(sp.together(expr))
    num = sp.expand(num)
    if num.has(sp.I):
        num = sp.expand(sp.expand_complex(num))
        if num.has(sp.I):
            raise DerivationError(f"condition {format_value(cond)} is not real-valued: {format_value(num)}",
                                  condition=cond, expr=num)
    back = {}
    for x, z in mapping.items():
        re_, im_ = z.as_real_imag()
        back[re_] = sp.re(x)
        back[im_] = sp.im(x)
    return num.xreplace(back), ">="


def _square_side(e: sp.Basic) -> sp.Basic:
    """Square one side of a magnitude comparison: ``|x| -> x conj(x)``, a constant ``c >= 0 -> c^2``."""
    if isinstance(e, sp.Abs):
        x = e.args[0]
        return x * sp.conjugate(x)
    if e.has(sp.Abs) or not e.is_nonnegative:
        raise DerivationError(f"cannot square {format_value(e)}: expected |x| or a non-negative constant", expr=e)
    return e**2


class CanonicalCondition:
    """Equivalence recipe: the left condition rewritten as a polynomial sign condition."""

    def describe(self) -> str:
        """Describe the method for the report: the left condition as a polynomial sign condition in real coordinates."""
        return "left condition as a polynomial sign condition in real coordinates"

    def derive(self, record) -> Equivalence:
        """Derive the equivalence: the left condition and the equivalent ``poly REL 0`` (:func:`condition_polynomial`).

        Parameters
        ----------
        record : Record
            The catalog record (:class:`hapticsym.derivations.statements.record.Record`) to derive: its
            ``printed`` form is an :class:`~hapticsym.derivations.statements.forms.Equivalence`, and its
            ``model`` is the context (:class:`~hapticsym.derivations.models.context.Context`) the symbols are
            read in.

        Returns
        -------
        Equivalence
            The printed left condition, equivalent to the polynomial condition on the right.

        Raises
        ------
        DerivationError
            If the condition is not a comparison or equality, or is not real-valued.
        """
        form = record.printed
        poly, rel = condition_polynomial(record.model, form.left, form.coordinates, form.on_axis,
                                            form.given_map)
        right = {">=": sp.GreaterThan, "==": sp.Eq, "!=": sp.Ne}[rel](tidy(poly), 0)
        return Equivalence(form.left, right, form.coordinates, form.on_axis, form.via, form.nonzero,
                           form.given)


class SolveLaw:
    """Pole-location recipe: the controller law solved from its defining equation.

    Parameters
    ----------
    quantity : Symbol
        A quantity of the context defined as a :class:`~hapticsym.derivations.models.context.Solution`
        (e.g. the zero-distortion controller).
    """

    def __init__(self, quantity: sp.Symbol) -> None:
        self.quantity = quantity

    def describe(self) -> str:
        """Describe the method for the report: the controller law solved from the definition of ``quantity``."""
        return f"controller law solved from the definition of {self.quantity}"

    def derive(self, record) -> PoleLocation:
        """Derive the pole-location statement: the controller law is the context's solution for ``quantity``.

        Parameters
        ----------
        record : Record
            The catalog record (:class:`hapticsym.derivations.statements.record.Record`) to derive: its
            ``printed`` form is a :class:`~hapticsym.derivations.statements.forms.PoleLocation`, and its
            ``model`` is the context (:class:`~hapticsym.derivations.models.context.Context`) the symbols are
            read in.

        Returns
        -------
        PoleLocation
            The printed controller with the solved law and the printed maps.
        """
        form = record.printed
        law = tidy(record.model.expr(self.quantity))
        return PoleLocation(form.controller, law, form.maps)


class SolveGiven:
    """IdentityClaim recipe for a stated substitution: solve the identity for the substituted symbol.

    The printed form says ``lhs = rhs`` holds with ``symbol := value``; the
    derived form gives the value of ``symbol`` for which it does hold.

    Parameters
    ----------
    symbol : Symbol
        The substituted symbol to solve for.
    """

    def __init__(self, symbol: sp.Symbol) -> None:
        self.symbol = symbol

    def describe(self) -> str:
        """Describe the method for the report: the identity solved for ``symbol``."""
        return f"solve the identity for {self.symbol}"

    def derive(self, record) -> IdentityClaim:
        """Derive the substitution: the value of ``symbol`` for which the printed identity holds.

        Parameters
        ----------
        record : Record
            The catalog record (:class:`hapticsym.derivations.statements.record.Record`) to derive: its
            ``printed`` form is an :class:`~hapticsym.derivations.statements.forms.IdentityClaim` with
            ``symbol`` among its substitutions, and its ``model`` is the context
            (:class:`~hapticsym.derivations.models.context.Context`) the symbols are read in.

        Returns
        -------
        IdentityClaim
            The printed identity with the substitution ``symbol := value`` replaced by the solved value.

        Raises
        ------
        DerivationError
            If the identity does not have exactly one solution in ``symbol``.
        """
        form = record.printed
        given = {k: v for k, v in form.given_map.items() if k != self.symbol}
        env = record.model.env(given).with_overrides({self.symbol: FREE})
        d = sp.together(env.resolve(form.lhs) - env.resolve(form.rhs))
        sols = [x for x in sp.solve(sp.numer(d), self.symbol, simplify=False, check=False)
                if not vanishes(sp.denom(d).subs(self.symbol, x))]
        if len(sols) != 1:
            raise DerivationError(f"{record.key}: expected one value of {self.symbol}, found {format_value(sols)}",
                                  solutions=sols)
        new_given = tuple((k, v) for k, v in form.given if k != self.symbol) + ((self.symbol, tidy(sols[0])),)
        return IdentityClaim(form.lhs, form.rhs, new_given)


# the default recipe of each solved form (a record that names none uses it)
register_default_recipe(IdentityClaim)(lambda form: Express())
register_default_recipe(LimitClaim)(lambda form: ExactLimit())
register_default_recipe(Equivalence)(lambda form: CanonicalCondition())
