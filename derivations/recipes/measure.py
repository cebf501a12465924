"""Measuring recipes: derived forms that are measured on the model rather than solved.

* :class:`ExactValue` -- numbers in the prose: the exact second-order measure
  (:func:`second_order_measures`: damping ratio, natural, damped and peak frequencies);
* :class:`MeasureFrequency` -- frequency claims: the measure decided on the algebraic backend; where the claim
  fails, the derived form is the corrected claim (its row of :mod:`~hapticsym.derivations.statements.measures`
  says what the claim reads);
* :class:`MeasureStep` -- step-response comparisons: both deviations measured, the relation that holds;
* :class:`MeasureIntegral`, :class:`AllPassCalibration` -- integral relations, decided by quadrature.

Each registers itself as the default recipe of its form.
"""

from __future__ import annotations

from dataclasses import replace

import sympy as sp

from hapticsym.derivations.algebra.rational import cancel, is_identically_zero
from hapticsym.derivations.errors import DerivationError, format_value
from hapticsym.derivations.statements.forms import (
    FrequencyClaim,
    IntegralClaim,
    StepClaim,
    ValueClaim,
)
from hapticsym.derivations.statements.measures import Measure, Reading, decide_frequency_claim, measure_claim
from hapticsym.derivations.statements.record import register_default_recipe
from hapticsym.derivations.symbols import omega, s

__all__ = ["second_order_measures", "ExactValue", "MeasureFrequency", "MeasureStep", "MeasureIntegral",
           "AllPassCalibration"]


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

    num, den = sp.fraction(cancel(as_exact(tf)))
    pd = sp.Poly(den, s)
    if pd.degree() != 2 or sp.Poly(num, s).degree() > 0:
        raise DerivationError(f"{format_value(tf)} is not a constant over a second-order polynomial",
                              transfer_function=tf)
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
            raise DerivationError(f"{form.measure} is not defined for {format_value(form.of)}",
                                  transfer_function=form.of)
        value = m[key] / (2 * sp.pi) if form.unit == "Hz" and key.endswith("frequency") else m[key]
        return ValueClaim(form.measure, form.of, value, sp.Integer(0), form.unit)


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


class MeasureIntegral:
    """Integral-relation recipe: the relation as printed, decided by quadrature (no closed form to derive)."""

    def describe(self) -> str:
        """Describe the method for the report: adaptive quadrature (scipy) and closed forms from certified roots."""
        return ("integral relation evaluated by adaptive quadrature (scipy) and in closed form from certified roots "
                "(arb; tanh-sinh at 30 digits where no closed form applies)")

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


def _limits_at_infinity(expr: sp.Basic, sub: dict) -> sp.Basic:
    """Evaluate every ``Limit`` of ``expr`` as ``s -> oo`` after the substitution ``sub``, innermost first.

    A limit whose argument holds another limit (``lim s (G - lim G)/lim G``) is taken once the inner
    ones are numbers, so nothing unevaluated is left for a simplification to take.
    """
    while True:
        inner = [lim for lim in expr.atoms(sp.Limit) if not lim.args[0].has(sp.Limit)]
        if not inner:
            return expr
        expr = expr.xreplace({lim: sp.limit(lim.args[0].xreplace(sub), s, sp.oo) for lim in inner})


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
            raise DerivationError(f"probe {format_value(allpass)} is not all-pass", transfer_function=allpass)
        rhs = form.rhs
        sums = [x for x in rhs.atoms(ORHPZeroSum, ORHPPoleSum)]
        target = [x for x in sums if isinstance(x, fn)]
        if len(target) != 1:
            raise DerivationError(f"expected one {fn.__name__} on the right side, found {len(target)}")
        rest = rhs.xreplace({x: 0 for x in sums})
        rest = _limits_at_infinity(rest, {self.probe: allpass})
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


# the default recipe of each measured form (a record that names none uses it)
register_default_recipe(ValueClaim)(lambda form: ExactValue())
register_default_recipe(FrequencyClaim)(lambda form: MeasureFrequency())
register_default_recipe(StepClaim)(lambda form: MeasureStep())
register_default_recipe(IntegralClaim)(lambda form: MeasureIntegral())
