"""Derivation recipes: how the derived form of a record is computed from its model.

The central operation is elimination, :func:`~hapticsym.derivations.models.elimination.express` (its own
module): a quantity of the text in chosen coordinates, e.g. the identity (3.3) computed rather than typed.

Recipes (one per form type, see :func:`default_recipe`):

* :class:`Express` -- identities: the left side expressed in the symbols of the
  printed right side;
* :class:`ExactLimit` -- limits: the exact limit of the rational function;
* :class:`CanonicalCondition` -- equivalences: the polynomial sign condition
  equivalent to the left condition;
* :class:`ExactValue` -- numbers in the prose: the exact value;
* :class:`SolveLaw` -- pole-location statements: the controller law solved from
  its defining equation.

Inequality recipes live in :mod:`hapticsym.derivations.recipes.bounds`.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import replace

import sympy as sp

from hapticsym.derivations.algebra.rational import is_identically_zero, joint_limit, rational_limit, real_coordinates
from hapticsym.derivations.errors import DerivationError
from hapticsym.derivations.models.context import FREE, Context
from hapticsym.derivations.models.elimination import express, rhs_coordinates, tidy, vanishes
from hapticsym.derivations.statements.forms import (
    Equivalence,
    FrequencyClaim,
    IdentityClaim,
    IntegralClaim,
    LimitClaim,
    PoleLocation,
    StepClaim,
    ValueClaim,
)
from hapticsym.derivations.statements.measures import Measure, Reading, decide_frequency_claim, measure_claim
from hapticsym.derivations.statements.record import register_default_recipe
from hapticsym.derivations.symbols import omega, s

__all__ = [
    "express", "tidy", "Express", "SolveGiven", "MeasureFrequency", "ExactLimit", "CanonicalCondition",
    "ExactValue", "SolveLaw", "MeasureIntegral", "AllPassCalibration",
    "second_order_measures", "condition_polynomial",
]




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
        return sp.cancel(env.with_overrides(dict.fromkeys(var, FREE)).resolve(form.expr)), var
    if var in context.primitives or var in (s, omega) or (var.is_Symbol and not context.knows(var)):
        e = env.resolve(form.expr)
        if var == omega and form.point in (0, sp.oo):
            # a rational function has the same limit along s = j omega as in s: stay free of I
            return sp.together(e), s
        if var == omega:
            e = e.subs(s, sp.I * omega)
        return sp.cancel(e), var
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
        raise DerivationError(f"unsupported condition {cond}")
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
            raise DerivationError(f"condition {cond} is not real-valued: {num}")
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
        raise DerivationError(f"cannot square {e}: expected |x| or a non-negative constant")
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


def second_order_measures(tf: sp.Basic) -> dict[str, sp.Basic]:
    """Exact natural frequency, damping ratio, damped and peak frequencies of ``k/(a s^2 + b s + c)``.

    Parameters
    ----------
    tf : Basic
        The transfer function, a rational function of ``s``.

    Returns
    -------
    dict of str to Basic
        ``natural_frequency``, ``damping_ratio``, ``damped_frequency``, and ``peak_frequency`` when the
        damping ratio is below ``1/sqrt(2)``.

    Raises
    ------
    DerivationError
        If ``tf`` is not a constant over a real second-order polynomial.
    """
    from hapticsym.derivations.algebra.rational import as_exact

    num, den = sp.fraction(sp.cancel(as_exact(tf)))
    pd = sp.Poly(den, s)
    if pd.degree() != 2 or sp.Poly(num, s).degree() > 0:
        raise DerivationError(f"{tf} is not a constant over a second-order polynomial")
    a, b, c = pd.all_coeffs()
    wn = sp.sqrt(c / a)
    z = b / (2 * sp.sqrt(a * c))
    out = {"natural_frequency": sp.nsimplify(wn), "damping_ratio": sp.nsimplify(z),
           "damped_frequency": sp.sqrt(sp.nsimplify(wn**2 * (1 - z**2)))}
    if z**2 < sp.Rational(1, 2):
        out["peak_frequency"] = sp.sqrt(sp.nsimplify(wn**2 * (1 - 2 * z**2)))
    return out


class ExactValue:
    """Value-claim recipe: the exact value of the measure."""

    def describe(self) -> str:
        """Describe the method for the report: the exact value from the coefficients."""
        return "exact value from the coefficients"

    def derive(self, record) -> ValueClaim:
        """Derive the value claim: the exact measure of the second-order system (:func:`second_order_measures`).

        Parameters
        ----------
        record : Record
            The catalog record (:class:`hapticsym.derivations.statements.record.Record`) to derive: its
            ``printed`` form is a :class:`~hapticsym.derivations.statements.forms.ValueClaim`, and its ``model``
            is the context (:class:`~hapticsym.derivations.models.context.Context`) the symbols are read in.

        Returns
        -------
        ValueClaim
            The printed claim with the exact value (divided by ``2 pi`` for a frequency stated in Hz) and tolerance 0.

        Raises
        ------
        DerivationError
            If the transfer function is not second order, or the measure is not defined for it (no peak).
        """
        form = record.printed
        m = second_order_measures(form.of)
        key = form.measure.row.reads[0]
        if key not in m:
            raise DerivationError(f"{form.measure} is not defined for {form.of}")
        value = m[key] / (2 * sp.pi) if form.unit == "Hz" and key.endswith("frequency") else m[key]
        return ValueClaim(form.measure, form.of, value, sp.Integer(0), form.unit)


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
            raise DerivationError(f"{record.key}: expected one value of {self.symbol}, found {sols}")
        new_given = tuple((k, v) for k, v in form.given if k != self.symbol) + ((self.symbol, tidy(sols[0])),)
        return IdentityClaim(form.lhs, form.rhs, new_given)


class MeasureFrequency:
    """Frequency-claim recipe: measure the stated quantity algebraically and state what holds.

    Numbers (crossings, extrema, margins, zeros at the origin) are replaced by
    their measured values.  For a band the derived form is the interval where
    the relation holds that overlaps the stated band most; for ``exists``/``at``
    claims that fail, the opposite relation on the stated band.  What is corrected follows the
    measure's :class:`~hapticsym.derivations.statements.measures.Reading`.
    """

    def describe(self) -> str:
        """Describe the method for the report: polynomial root isolation on ``|G(jw)|^2 = A(w^2)/B(w^2)``."""
        return "frequency response measured by polynomial root isolation (|G(jw)|^2 = A(w^2)/B(w^2))"

    def derive(self, record) -> FrequencyClaim:
        """Derive the frequency claim: measure it, and correct what the measure's reading says when it fails.

        Parameters
        ----------
        record : Record
            The catalog record (:class:`hapticsym.derivations.statements.record.Record`) to derive: its
            ``printed`` form is a :class:`~hapticsym.derivations.statements.forms.FrequencyClaim`, and its
            ``model`` is the context (:class:`~hapticsym.derivations.models.context.Context`) the symbols are
            read in.

        Returns
        -------
        FrequencyClaim
            The printed claim if it holds; otherwise the corrected claim (measured number, opposite relation,
            or the overlapping band).

        Raises
        ------
        DerivationError
            If the measure gives no number to correct with, or no simple corrected form holds.
        """
        form = record.printed
        return _CORRECTIONS[form.measure.row.reading](record, *measure_claim(form, record.model))


def _tolerance_of(measured: float) -> sp.Float:
    return sp.Float(abs(measured) * 1e-7 + 1e-9, 3)


def _corrected_comparison(record, holds, detail, measured, backend) -> FrequencyClaim:
    """A comparison that fails: the opposite one, or the measured number for an equality."""
    form = record.printed
    if holds:
        return form
    flipped = {">": "<", "<": ">"}.get(form.relation)
    if flipped is None:
        return replace(form, value=sp.Float(measured, 10), tolerance=_tolerance_of(measured))
    return replace(form, relation=flipped)


def _corrected_number(record, holds, detail, measured, backend) -> FrequencyClaim:
    """The measured frequency or angle."""
    if measured is None:
        raise DerivationError(f"{record.key}: {detail}")
    return replace(record.printed, relation="==", value=sp.Float(measured, 10), tolerance=_tolerance_of(measured))


def _corrected_count(record, holds, detail, measured, backend) -> FrequencyClaim:
    return replace(record.printed, relation="==", value=sp.Integer(measured))


def _corrected_truth(record, holds, detail, measured, backend) -> FrequencyClaim:
    return replace(record.printed, value=bool(measured))


def _overlapping_band(form: FrequencyClaim, measured: list) -> FrequencyClaim | None:
    """The band claim on the interval where the relation holds that overlaps the stated band most."""
    lo = float(sp.N(form.band[0] or 0)) * 2 * float(sp.pi)
    hi = float("inf") if form.band[1] is None else float(sp.N(form.band[1])) * 2 * float(sp.pi)
    best, overlap = None, 0.0
    for a, bnd in measured:
        ov = min(hi, float(bnd)) - max(lo, float(a))
        if ov > overlap:
            best, overlap = (a, bnd), ov
    if best is None:
        return None
    a, bnd = best
    lo_hz = sp.Float(float(a) / (2 * float(sp.pi)), 10)
    hi_hz = None if bnd == float("inf") or str(bnd) == "+inf" else sp.Float(float(bnd) / (2 * float(sp.pi)), 10)
    edge = sp.Float(1e-6 * (1 + float(hi_hz if hi_hz is not None else lo_hz)), 3)
    return replace(form, band=(lo_hz, hi_hz), tolerance=edge)


def _corrected_level(record, holds, detail, measured, backend) -> FrequencyClaim:
    """Correct a level claim that fails.

    The overlapping band (a band claim), else the opposite relation (an ``exists`` claim becomes a band claim),
    or for ``approx`` below half or above twice the value.
    """
    form = record.printed
    if holds:
        return form
    if form.measure is Measure.BAND:
        got = _overlapping_band(form, measured)
        if got is not None:
            return got
    measure = Measure.BAND if form.measure is Measure.EXISTS else form.measure
    flipped = {"<": ">", ">": "<"}.get(form.relation)
    if flipped is not None:
        alts = [replace(form, relation=flipped, measure=measure)]
    elif form.relation == "approx":  # not within a factor 2 anywhere: below half or above twice the value
        level = sp.sympify(form.value)
        alts = [replace(form, relation="<", value=level / 2, measure=measure),
                replace(form, relation=">", value=2 * level, measure=measure)]
    else:
        alts = []
    for alt in alts:
        if decide_frequency_claim(alt, backend)[0]:
            return alt
    raise DerivationError(f"{record.key}: no simple corrected form ({detail})")


_CORRECTIONS = {
    Reading.COMPARISON: _corrected_comparison, Reading.NUMBER: _corrected_number, Reading.COUNT: _corrected_count,
    Reading.TRUTH: _corrected_truth, Reading.LEVEL: _corrected_level,
}


class MeasureStep:
    """Step-response recipe: measure both deviations; the derived form is the relation that holds."""

    def describe(self) -> str:
        """Describe the method for the report: unit-step responses from the poles and residues at 50 digits."""
        return "unit-step responses from the poles and residues at 50 digits"

    def derive(self, record) -> StepClaim:
        """Derive the step claim: the relation between the two measured step deviations that holds.

        Parameters
        ----------
        record : Record
            The catalog record (:class:`hapticsym.derivations.statements.record.Record`) to derive: its
            ``printed`` form is a :class:`~hapticsym.derivations.statements.forms.StepClaim`, and its ``model``
            is the context (:class:`~hapticsym.derivations.models.context.Context`) the symbols are read in.

        Returns
        -------
        StepClaim
            The printed claim if its relation holds, else the claim with the opposite relation.
        """
        from dataclasses import replace

        from hapticsym.derivations.algebra.timeresp import step_deviations

        form = record.printed
        d1, d2 = step_deviations(form, record.model)
        holds = d1 < d2 if form.relation == "<" else d1 > d2
        return form if holds else replace(form, relation=">" if form.relation == "<" else "<")


# the default recipe of each form (a record that names none uses it)
register_default_recipe(IdentityClaim)(lambda form: Express())
register_default_recipe(LimitClaim)(lambda form: ExactLimit())
register_default_recipe(Equivalence)(lambda form: CanonicalCondition())
register_default_recipe(ValueClaim)(lambda form: ExactValue())
register_default_recipe(FrequencyClaim)(lambda form: MeasureFrequency())
register_default_recipe(StepClaim)(lambda form: MeasureStep())
register_default_recipe(IntegralClaim)(lambda form: MeasureIntegral())


class MeasureIntegral:
    """Integral-relation recipe: the relation as printed, decided by quadrature (no closed form to derive)."""

    def describe(self) -> str:
        """Describe the method for the report: adaptive quadrature (scipy) and tanh-sinh at 30 digits (mpmath)."""
        return "integral relation evaluated by adaptive quadrature (scipy) and tanh-sinh at 30 digits (mpmath)"

    def derive(self, record):
        """Derive the integral relation: the printed one, with a number stated in the prose computed.

        For ``lhs == number`` on fixed cases only (no random draws), the number is replaced by the value the
        30-digit route computes, when all cases agree on it.

        Parameters
        ----------
        record : Record
            The catalog record (:class:`hapticsym.derivations.statements.record.Record`) to derive: its
            ``printed`` form is an :class:`~hapticsym.derivations.statements.forms.IntegralClaim`, and its
            ``model`` is the context the symbols are read in.

        Returns
        -------
        IntegralClaim
            The printed claim, or the claim with the computed number and its tolerance.
        """
        from dataclasses import replace

        from hapticsym.derivations.algebra.integrals import evaluate_claim

        form = record.printed
        if form.rel != "==" or form.draws or not form.cases or not sp.sympify(form.rhs).is_number:
            return form
        values = [evaluate_claim(replace(form, rhs=sp.Integer(0)), record.model, dict(c), "mp")[1].value
                  for c in form.cases]
        if max(values) - min(values) > 1e-9 * (1 + abs(values[0])):
            return form
        return replace(form, rhs=sp.Float(values[0], 15), tolerance=sp.Float(1e-9 * (1 + abs(values[0])), 3))


class AllPassCalibration:
    """Bode-integral recipe: the coefficients of the ORHP root sums, derived from all-pass probes.

    For ``probe := k (s - a)/(s + a)`` (``a > 0``, ``k`` the value at infinity) ``|probe(jw)| = 1``
    exactly, so the integral side vanishes; the remaining terms of the printed right side
    (the limit, computed exactly) then fix the coefficient of ``ORHPZeroSum``; the probe
    ``k (s + a)/(s - a)`` fixes that of ``ORHPPoleSum``.  The derived form is the printed one with
    these coefficients: it differs from the printed form exactly when the text's coefficients are wrong.

    Parameters
    ----------
    probe : Symbol
        The symbol of the integrand's transfer function that the all-pass probes replace.
    at_infinity : int
        ``k``, the value of the probes at infinity.
    """

    def __init__(self, probe: sp.Symbol, at_infinity: int = 1) -> None:
        self.probe, self.k = probe, at_infinity

    def describe(self) -> str:
        """Describe the method for the report: the ORHP coefficients fixed by the all-pass probes."""
        return (f"coefficients of the ORHP sums fixed by the all-pass probes {self.probe} := "
                f"{self.k}(s -+ a)/(s +- a), for which log|{self.probe}(jw)| = 0 exactly")

    def _coefficient(self, form, fn, allpass: sp.Basic, a: sp.Symbol) -> sp.Basic:
        from hapticsym.derivations.algebra.integrals import ORHPPoleSum, ORHPZeroSum
        from hapticsym.derivations.algebra.rational import squared_modulus

        mod2 = squared_modulus(allpass.subs(s, sp.I * omega))
        if not is_identically_zero(sp.together(mod2 - 1)):
            raise DerivationError(f"probe {allpass} is not all-pass")
        rhs = form.rhs
        sums = [x for x in rhs.atoms(ORHPZeroSum, ORHPPoleSum)]
        target = [x for x in sums if isinstance(x, fn)]
        if len(target) != 1:
            raise DerivationError(f"expected one {fn.__name__} on the right side, found {len(target)}")
        rest = rhs.xreplace({x: 0 for x in sums})
        rest = rest.xreplace({lim: sp.limit(lim.args[0].xreplace({self.probe: allpass}), s, sp.oo)
                              for lim in rest.atoms(sp.Limit)})
        value = a  # the probe's single ORHP root has real part a
        return sp.simplify(-rest / value), target[0]

    def derive(self, record):
        """Derive the Bode-integral relation: the printed one, with the coefficients of the ORHP sums the probes fix.

        Parameters
        ----------
        record : Record
            The catalog record (:class:`hapticsym.derivations.statements.record.Record`) to derive: its
            ``printed`` form is an :class:`~hapticsym.derivations.statements.forms.IntegralClaim` whose right
            side has an ``ORHPZeroSum`` (and possibly an ``ORHPPoleSum``) term, and its ``model`` is the context
            (:class:`~hapticsym.derivations.models.context.Context`) the symbols are read in.

        Returns
        -------
        IntegralClaim
            The printed claim with the derived coefficients of ``ORHPZeroSum`` and ``ORHPPoleSum``.

        Raises
        ------
        DerivationError
            If a probe is not all-pass or the right side does not have exactly one sum of each kind used.
        """
        from dataclasses import replace

        from hapticsym.derivations.algebra.integrals import ORHPPoleSum, ORHPZeroSum

        form = record.printed
        a = sp.Symbol("a", positive=True)
        kz, z_atom = self._coefficient(form, ORHPZeroSum, self.k * (s - a) / (s + a), a)
        kp, p_atom = None, None
        if form.rhs.atoms(ORHPPoleSum):
            kp, p_atom = self._coefficient(form, ORHPPoleSum, self.k * (s + a) / (s - a), a)
        rhs = form.rhs
        sums = list(rhs.atoms(ORHPZeroSum, ORHPPoleSum))
        rest = rhs.xreplace({x: 0 for x in sums})
        new = rest + kz * z_atom + ((kp * p_atom) if p_atom is not None else 0)
        return replace(form, rhs=new)
