"""Measures: what a frequency claim or a value claim measures, one table row each.

The claims are :class:`~hapticsym.derivations.statements.forms.FrequencyClaim` and
:class:`~hapticsym.derivations.statements.forms.ValueClaim`.

Every :class:`Measure` has one row of :data:`MEASURES` (a :class:`MeasureRow`): the relations a
claim may state, its decider on a measurement backend, the LaTeX template of the statement, and
what the measured value is (:class:`Reading`).  :func:`decide_frequency_claim` looks the row up and
gives one semantics to every route: the algebraic backend
(:class:`~hapticsym.derivations.algebra.measurement.AlgebraicBackend`, exact or 80-digit) and the
sampling backend of :mod:`hapticsym.checks`, which differ only in how they measure (the protocol
:class:`~hapticsym.derivations.algebra.measurement.MeasurementBackend`).

A template is a function of pieces already rendered (:class:`TexPieces`): the LaTeX printer
(:mod:`hapticsym.derivations.printing`) renders them and calls the row's template.

Every :class:`ValueMeasure` (a number of a second-order transfer function stated in the prose) has one
row of :data:`VALUE_MEASURES`: its LaTeX symbol and the exact measures it may name.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from enum import StrEnum
from functools import partial
from operator import methodcaller
from types import MappingProxyType

import mpmath
import sympy as sp

from hapticsym.derivations.algebra.measurement import AlgebraicBackend, MeasurementBackend
from hapticsym.derivations.errors import DerivationError, InvalidValue

__all__ = [
    "Measure", "Reading", "Band", "TexPieces", "MeasureRow", "MEASURES", "as_measure", "band_of",
    "ValueMeasure", "ValueMeasureRow", "VALUE_MEASURES", "as_value_measure",
    "decide_frequency_claim", "measure_claim",
]


class Measure(StrEnum):
    """What a frequency claim measures.

    The table of :class:`~hapticsym.derivations.statements.forms.FrequencyClaim` gives each one's statement.
    """

    BAND = "band"
    EXISTS = "exists"
    AT = "at"
    CROSSING = "crossing"
    ARGMIN = "argmin"
    ARGMAX = "argmax"
    PHASE_MARGIN = "phase_margin"
    CROSSOVER = "crossover"
    ZEROS_AT_ORIGIN = "zeros_at_origin"
    BANDWIDTH = "bandwidth"
    PEAK = "peak"
    PASSIVE = "passive"
    STABLE = "stable"

    @property
    def row(self) -> MeasureRow:
        """The measure's row of :data:`MEASURES`."""
        return MEASURES[self]


class Reading(StrEnum):
    """What a measure's claim compares, hence what a recipe corrects in a claim that fails."""

    LEVEL = "level"            # |G| against a level over (or at a point of) a band
    NUMBER = "number"          # a measured frequency or angle against the stated one, +- tolerance
    COUNT = "count"            # a count (zeros at the origin)
    TRUTH = "truth"            # a property that holds or not (passivity, stability)
    COMPARISON = "comparison"  # against another transfer function, or a stated number


class ValueMeasure(StrEnum):
    """A number of a second-order transfer function stated in the prose (a :class:`ValueClaim`)."""

    DAMPING_RATIO = "damping_ratio"
    NATURAL_FREQUENCY = "natural_frequency"
    RESONANT_FREQUENCY = "resonant_frequency"
    PEAK_FREQUENCY = "peak_frequency"

    @property
    def row(self) -> ValueMeasureRow:
        """The measure's row of :data:`VALUE_MEASURES`."""
        return VALUE_MEASURES[self]


@dataclass(frozen=True)
class Band:
    """A frequency claim's band in rad/s (its ``band`` is in Hz).

    Parameters
    ----------
    lo : float
        The lower edge; ``0`` when the band starts at 0 or is open below.
    hi : float or None
        The upper edge; ``None`` when the band is open above.
    """

    lo: float
    hi: float | None


@dataclass(frozen=True)
class TexPieces:
    r"""The LaTeX pieces of a frequency claim, rendered by :mod:`hapticsym.derivations.printing`.

    Parameters
    ----------
    magnitude : str
        ``|G(j omega)|``.
    relation : str
        The relation (``<``, ``>``, ``\approx``, ``=``, ``\in``).
    band : str
        ``f \in [lo, hi] Hz``.
    at : str
        The band's lower edge in Hz (the frequency of an ``at`` claim).
    value : str
        The stated value (a number, or an interval).
    quantity : str
        ``G``.
    level : str
        The level of a crossing or of a bandwidth.
    other : str
        The other transfer function of a comparison, ``""`` without one.
    other_given : str
        Its substitutions, inline (``""`` without any).
    negation : str
        ``\text{not }`` for a property stated not to hold, else ``""``.
    versus_other : bool
        Whether a comparison is with the other transfer function (rather than with ``value``).
    """

    magnitude: str
    relation: str
    band: str
    at: str
    value: str
    quantity: str
    level: str
    other: str
    other_given: str
    negation: str
    versus_other: bool


Decider = Callable[[object, MeasurementBackend, MeasurementBackend | None, Band], tuple[bool, str, object]]


@dataclass(frozen=True)
class MeasureRow:
    """One measure's row of :data:`MEASURES`.

    Parameters
    ----------
    relations : tuple of str
        The relations a claim of this measure may state.
    decide : callable
        ``(form, backend, other, band) -> (holds, detail, measured)`` on a measurement backend;
        ``other`` is the backend of the compared transfer function (or ``None``), ``band`` the
        claim's :class:`Band`.
    template : callable
        ``(TexPieces) -> str``, the LaTeX of the statement (without its substitutions).
    text : str
        The plain-text statement (for listings), a :meth:`str.format` template of the plain-text
        pieces ``quantity``, ``relation``, ``value``, ``band``, ``at``, ``level``, ``compared``
        (the value, or the other transfer function of a comparison) and ``negation`` (see
        :func:`hapticsym.derivations.printing.text_form`).
    reading : Reading
        What the claim compares.
    exact : bool, optional
        Whether the decision is exact on any backend (a count of zeros at the origin is, also when
        the coefficients are not rational).
    """

    relations: tuple[str, ...]
    decide: Decider
    template: Callable[[TexPieces], str]
    text: str
    reading: Reading
    exact: bool = False


@dataclass(frozen=True)
class ValueMeasureRow:
    r"""One value measure's row of :data:`VALUE_MEASURES`.

    Parameters
    ----------
    symbol : str
        The LaTeX symbol (``\zeta``, ``\omega_n``).
    reads : tuple of str
        The exact measures of a second-order transfer function
        (:func:`~hapticsym.derivations.recipes.measure.second_order_measures`) the stated number may
        be; the derived value is the first.
    """

    symbol: str
    reads: tuple[str, ...]


# ---------------------------------------------------------------- deciders
_TWO_PI = float(2 * mpmath.pi)


def _hz(w) -> float:
    return float(w / (2 * mpmath.pi)) if w != mpmath.inf else float("inf")


def _interval_text(iv: list) -> str:
    return ", ".join(f"[{_hz(a):.4g}, {_hz(b):.4g}] Hz" for a, b in iv) or "nowhere"


def _tolerance(form) -> float:
    return float(sp.N(form.tolerance))


def band_of(form) -> Band:
    """The band of a frequency claim in rad/s.

    Parameters
    ----------
    form : FrequencyClaim
        The claim (its ``band`` in Hz, ``None`` for an open edge).

    Returns
    -------
    Band
    """
    lo_hz, hi_hz = form.band
    lo = 0 if lo_hz in (None, 0) else float(sp.N(lo_hz)) * _TWO_PI
    hi = None if hi_hz is None else float(sp.N(hi_hz)) * _TWO_PI
    return Band(lo, hi)


def _compare(form, x: float, tol: float) -> bool:
    if form.relation == "in":
        lo_v, hi_v = (float(sp.N(v)) for v in form.value)
        return lo_v - tol <= x <= hi_v + tol
    return abs(x - float(sp.N(form.value))) <= tol * (1 + 1e-12)


def _level_sets(form, backend) -> tuple[sp.Basic, list]:
    """The stated level, and the sets where ``|G|`` is on the stated side of it (two for ``approx``)."""
    level = sp.sympify(form.value)
    if form.relation == "approx":
        return level, [backend.level_set(">", level / 2, 0, None), backend.level_set("<", 2 * level, 0, None)]
    return level, [backend.level_set(form.relation, level, 0, None)]


def _decide_band(form, backend, other, band: Band) -> tuple[bool, str, object]:
    """``|G| rel value`` on all of the band, its edges moved inwards by the tolerance."""
    level, sets = _level_sets(form, backend)
    tol = _tolerance(form) * _TWO_PI
    a = band.lo + (tol if band.lo > 0 else 0)
    bnd = (band.hi - tol) if band.hi is not None else float("inf")
    if a >= bnd:  # the rounding of the edges leaves only the middle of the band
        a = bnd = (band.lo + band.hi) / 2 if band.hi is not None else a
    ok = all(any(x <= a and (y == mpmath.inf or y >= bnd) for x, y in ivs) for ivs in sets)
    return ok, f"|G| {form.relation} {level} on {_interval_text(sets[0])}" + (
        f" and {_interval_text(sets[1])}" if len(sets) > 1 else ""), sets[0]


def _decide_exists(form, backend, other, band: Band) -> tuple[bool, str, object]:
    """``|G| rel value`` somewhere in the band, its edges moved outwards by the tolerance."""
    level, sets = _level_sets(form, backend)
    tol = _tolerance(form) * _TWO_PI
    a = max(0.0, band.lo - tol)
    bnd = (band.hi + tol) if band.hi is not None else float("inf")
    if len(sets) == 1:
        ok = any(x < bnd and (y == mpmath.inf or y > a) for x, y in sets[0])
    else:
        ok = any(max(x1, x2) < min(bnd, y1, y2) and min(y1, y2) > max(a, x1, x2)
                 for x1, y1 in sets[0] for x2, y2 in sets[1])
    return ok, f"|G| {form.relation} {level} on {_interval_text(sets[0])}", sets[0]


def _decide_at(form, backend, other, band: Band) -> tuple[bool, str, object]:
    """``|G(j w0)| rel value`` at the band's lower edge."""
    lo_hz = form.band[0]
    g = backend.magnitude(float(sp.N(lo_hz)) * _TWO_PI)
    level = float(sp.N(form.value))
    ok = {"<": g < level, ">": g > level, "approx": level / 2 < g < 2 * level}[form.relation]
    return bool(ok), f"|G(j 2 pi {float(sp.N(lo_hz)):g})| = {float(g):.6g}", float(g)


def _located(form, backend, w) -> tuple[bool, str, object]:
    """A claim on the frequency ``w`` (rad/s) at which something happens."""
    f = _hz(w)
    return (_compare(form, f, _tolerance(form)),
            f"{form.measure} at {f:.6g} Hz (|G| = {float(backend.magnitude(w)):.6g})", f)


def _decide_crossing(form, backend, other, band: Band) -> tuple[bool, str, object]:
    """``|G|`` crosses ``level`` once in the band, at the stated frequency."""
    cs = backend.crossings(form.level, band.lo, band.hi)
    if len(cs) != 1:
        return False, f"|G| = {form.level} at {[round(_hz(c), 6) for c in cs]} Hz (not exactly once)", None
    return _located(form, backend, cs[0])


def _decide_extremum(kind: str, form, backend, other, band: Band) -> tuple[bool, str, object]:
    """The minimum (``kind = "min"``) or maximum of ``|G|`` over the band is at the stated frequency."""
    if band.hi is None:
        raise DerivationError("an extremum needs a finite band")
    return _located(form, backend, backend.extremum(kind, band.lo or 1e-6, band.hi))


def _decide_gain_crossover(pick: Callable, form, backend, other, band: Band) -> tuple[bool, str, object]:
    """The phase margin (degrees) or the gain crossover (Hz) of the loop ``G``, ``pick(pm, wc)``, is the stated one."""
    pm, wc = backend.phase_margin()
    if pm is None:  # no crossover: no finite margin, and no crossover frequency, to equal a stated one
        return False, "|L(jw)| never crosses 1: no gain crossover, the phase margin is infinite", None
    x = pick(pm, wc)
    return _compare(form, x, _tolerance(form)), f"phase margin {float(pm):.6g} deg at {_hz(wc):.6g} Hz", x


def _decide_zeros_at_origin(form, backend, other, band: Band) -> tuple[bool, str, object]:
    """``G`` has the stated number of zeros at ``s = 0``."""
    n = backend.zeros_at_origin()
    return n == int(form.value), f"{n} zeros at the origin", n


def _decide_property(test: Callable, form, backend, other, band: Band) -> tuple[bool, str, object]:
    """The property ``test(backend) -> (got, why)`` (passivity, stability) holds, or not, as stated."""
    got, why = test(backend)
    return got == bool(form.value), f"{form.measure}: {got} ({why})", got


def _decide_peak(form, backend, other, band: Band) -> tuple[bool, str, object]:
    """The maximum of ``|G|`` over the band against the other's, or the stated number."""
    if band.hi is None:
        raise DerivationError("a peak needs a finite band")
    w = backend.extremum("max", band.lo or 1e-6, band.hi)
    g = float(backend.magnitude(w))
    if form.relation == "==":
        return _compare(form, g, _tolerance(form)), f"max |G| = {g:.6g} at {_hz(w):.6g} Hz", g
    if other is None:
        raise DerivationError("a peak comparison needs the other transfer function")
    wo = other.extremum("max", band.lo or 1e-6, band.hi)
    go = float(other.magnitude(wo))
    ok = g > go if form.relation == ">" else g < go
    return ok, f"max |G| = {g:.6g} at {_hz(w):.6g} Hz, the other's {go:.6g} at {_hz(wo):.6g} Hz", g


def _bandwidth(backend, level) -> float:
    """Largest w with |G| < level on (0, w] (rad/s); 0 if |G| >= level at low frequency."""
    ivs = backend.level_set("<", level, 0, None)
    for a, bnd in ivs:
        if float(a) == 0:
            return float("inf") if bnd == mpmath.inf or bnd == float("inf") else float(bnd)
    return 0.0


def _decide_bandwidth(form, backend, other, band: Band) -> tuple[bool, str, object]:
    """The largest f with ``|G| < level`` on (0, f] against the other's, or the stated number."""
    bw = _bandwidth(backend, form.level) / _TWO_PI
    if form.relation == "==":
        return _compare(form, bw, _tolerance(form)), f"|G| < {form.level} up to {bw:.6g} Hz", bw
    if other is None:
        raise DerivationError("a bandwidth comparison needs the other transfer function")
    bo = _bandwidth(other, form.level) / _TWO_PI
    ok = bw > bo if form.relation == ">" else bw < bo
    return ok, f"|G| < {form.level} up to {bw:.6g} Hz, the other's up to {bo:.6g} Hz", bw


# ---------------------------------------------------------------- LaTeX templates
_HZ = r"\ \mathrm{Hz}"


def _tex_band(p: TexPieces) -> str:
    return rf"{p.magnitude} {p.relation} {p.value} \text{{ for all }} {p.band}"


def _tex_exists(p: TexPieces) -> str:
    return rf"{p.magnitude} {p.relation} {p.value} \text{{ for some }} {p.band}"


def _tex_at(p: TexPieces) -> str:
    return rf"{p.magnitude} {p.relation} {p.value} \text{{ at }} f = {p.at}{_HZ}"


def _tex_crossing(p: TexPieces) -> str:
    return rf"{p.magnitude} = {p.level} \text{{ at }} f {p.relation} {p.value}{_HZ}"


def _tex_extremum(name: str, p: TexPieces) -> str:
    return rf"\operatorname{{{name}}}_{{{p.band}}} {p.magnitude} {p.relation} {p.value}{_HZ}"


def _tex_phase_margin(p: TexPieces) -> str:
    return rf"\mathrm{{PM}}\left({p.quantity}\right) {p.relation} {p.value}^\circ"


def _tex_crossover(p: TexPieces) -> str:
    return rf"f_c\left({p.quantity}\right) {p.relation} {p.value}{_HZ}"


def _tex_zeros_at_origin(p: TexPieces) -> str:
    return rf"\text{{zeros of }} {p.quantity} \text{{ at }} s = 0 = {p.value}"


def _tex_passive(p: TexPieces) -> str:
    return rf"s {p.quantity} \text{{ is }}{p.negation}\text{{positive real}}"


def _tex_stable(p: TexPieces) -> str:
    return rf"{p.quantity} \text{{ is }}{p.negation}\text{{stable}}"


def _tex_peak(p: TexPieces) -> str:
    other = rf"\left|{p.other}(j\omega)\right|{p.other_given}" if p.other else ""
    return rf"\max_{{{p.band}}} {p.magnitude} {p.relation} " + (
        rf"\max_{{{p.band}}} {other}" if p.versus_other else p.value)


def _tex_bandwidth(p: TexPieces) -> str:
    other = rf"\text{{ of }} {p.other}{p.other_given}" if p.other else ""
    return rf"f_{{\mathrm{{bw}}}}\left({p.magnitude} < {p.level}\right) {p.relation} " + (
        rf"f_{{\mathrm{{bw}}}}{other}" if p.versus_other else p.value)


# ---------------------------------------------------------------- the tables
_LEVEL_RELATIONS = ("<", ">", "approx")
_COMPARISON_RELATIONS = (">", "<", "==")
_NUMBER_RELATIONS = ("==", "in")

_G = "|{quantity}(jw)|"
_PHASE_MARGIN = partial(_decide_gain_crossover, lambda pm, wc: float(pm))
_CROSSOVER = partial(_decide_gain_crossover, lambda pm, wc: _hz(wc))

#: every frequency-claim measure's row
MEASURES: Mapping[Measure, MeasureRow] = MappingProxyType({
    Measure.BAND: MeasureRow(_LEVEL_RELATIONS, _decide_band, _tex_band,
                             _G + " {relation} {value} for all f in {band}", Reading.LEVEL),
    Measure.EXISTS: MeasureRow(_LEVEL_RELATIONS, _decide_exists, _tex_exists,
                               _G + " {relation} {value} for some f in {band}", Reading.LEVEL),
    Measure.AT: MeasureRow(_LEVEL_RELATIONS, _decide_at, _tex_at,
                           _G + " {relation} {value} at f = {at} Hz", Reading.LEVEL),
    Measure.CROSSING: MeasureRow(_NUMBER_RELATIONS, _decide_crossing, _tex_crossing,
                                 _G + " = {level} once in {band}, at f {relation} {value} Hz", Reading.NUMBER),
    Measure.ARGMIN: MeasureRow(_NUMBER_RELATIONS, partial(_decide_extremum, "min"), partial(_tex_extremum, "argmin"),
                               "argmin over {band} of " + _G + " {relation} {value} Hz", Reading.NUMBER),
    Measure.ARGMAX: MeasureRow(_NUMBER_RELATIONS, partial(_decide_extremum, "max"), partial(_tex_extremum, "argmax"),
                               "argmax over {band} of " + _G + " {relation} {value} Hz", Reading.NUMBER),
    Measure.PHASE_MARGIN: MeasureRow(_NUMBER_RELATIONS, _PHASE_MARGIN, _tex_phase_margin,
                                     "phase margin of {quantity} {relation} {value} deg", Reading.NUMBER),
    Measure.CROSSOVER: MeasureRow(_NUMBER_RELATIONS, _CROSSOVER, _tex_crossover,
                                  "gain crossover of {quantity} {relation} {value} Hz", Reading.NUMBER),
    Measure.ZEROS_AT_ORIGIN: MeasureRow(_NUMBER_RELATIONS, _decide_zeros_at_origin, _tex_zeros_at_origin,
                                        "zeros of {quantity} at s = 0 {relation} {value}", Reading.COUNT,
                                        exact=True),
    Measure.BANDWIDTH: MeasureRow(_COMPARISON_RELATIONS, _decide_bandwidth, _tex_bandwidth,
                                  "f_bw(" + _G + " < {level}) {relation} {compared}", Reading.COMPARISON),
    Measure.PEAK: MeasureRow(_COMPARISON_RELATIONS, _decide_peak, _tex_peak,
                             "max over {band} of " + _G + " {relation} {compared}", Reading.COMPARISON),
    Measure.PASSIVE: MeasureRow(_NUMBER_RELATIONS, partial(_decide_property, methodcaller("passive")), _tex_passive,
                                "s {quantity} is {negation}positive real", Reading.TRUTH),
    Measure.STABLE: MeasureRow(_NUMBER_RELATIONS, partial(_decide_property, methodcaller("stable")), _tex_stable,
                               "{quantity} is {negation}stable", Reading.TRUTH),
})

#: every value measure's row
VALUE_MEASURES: Mapping[ValueMeasure, ValueMeasureRow] = MappingProxyType({
    ValueMeasure.DAMPING_RATIO: ValueMeasureRow(r"\zeta", ("damping_ratio",)),
    ValueMeasure.NATURAL_FREQUENCY: ValueMeasureRow(r"\omega_n", ("natural_frequency",)),
    ValueMeasure.RESONANT_FREQUENCY: ValueMeasureRow(  # any of natural, damped-natural or peak frequency
        r"\omega_r", ("natural_frequency", "damped_frequency", "peak_frequency")),
    ValueMeasure.PEAK_FREQUENCY: ValueMeasureRow(r"\omega_{\mathrm{peak}}", ("peak_frequency",)),
})


def _convert(enum: type[StrEnum], name: object, what: str):
    known = tuple(m.value for m in enum)
    if not isinstance(name, str) or name not in known:
        raise InvalidValue(f"{what} must be one of {known}, got {name!r}")
    return enum(name)


def as_measure(name: str) -> Measure:
    """The frequency-claim measure named ``name``.

    Parameters
    ----------
    name : str or Measure
        The measure (``"band"``, ``Measure.PEAK``, ...).

    Returns
    -------
    Measure

    Raises
    ------
    InvalidValue
        If ``name`` is no :class:`Measure` (the message lists the known ones).
    """
    return _convert(Measure, name, "measure")


def as_value_measure(name: str) -> ValueMeasure:
    """The value-claim measure named ``name``.

    Parameters
    ----------
    name : str or ValueMeasure
        The measure (``"damping_ratio"``, ...).

    Returns
    -------
    ValueMeasure

    Raises
    ------
    InvalidValue
        If ``name`` is no :class:`ValueMeasure` (the message lists the known ones).
    """
    return _convert(ValueMeasure, name, "measure")


# ---------------------------------------------------------------- decisions
def decide_frequency_claim(form, backend, other=None) -> tuple[bool, str, object]:
    """Decide a :class:`~hapticsym.derivations.statements.forms.FrequencyClaim` with a measurement backend.

    The same semantics serve the algebraic backend (here) and the numeric one
    (in :mod:`hapticsym.checks`), so the two routes differ only in how they measure.

    Parameters
    ----------
    form : FrequencyClaim
        The claim.
    backend : MeasurementBackend
        The measurements of the claim's transfer function.
    other : MeasurementBackend, optional
        The measurements of the compared transfer function (``bandwidth`` and ``peak`` comparisons).

    Returns
    -------
    (holds, detail, measured)
        ``measured`` is the number (Hz, degrees, count) or the intervals (rad/s) found.

    Raises
    ------
    DerivationError
        If the claim cannot be measured (an extremum over an unbounded band, a comparison without the
        other transfer function).
    """
    return MEASURES[as_measure(form.measure)].decide(form, backend, other, band_of(form))


def measure_claim(form, model, backend: type = AlgebraicBackend) -> tuple[bool, str, object, object]:
    """Resolve a frequency claim's transfer functions in ``model`` and decide it with ``backend``.

    One route for the recipe, the exact checker (:class:`AlgebraicBackend`), the numeric
    checker (its sampling backend) and the self-audit.

    Parameters
    ----------
    form : FrequencyClaim
        The claim.
    model : Context
        The model that resolves the claim's quantities in its primitives.
    backend : type, optional
        The measurement backend's class (default :class:`AlgebraicBackend`).

    Returns
    -------
    (holds, detail, measured, main_backend)
    """
    main = backend(model.to_primitives(form.quantity, form.given_map))
    other = backend(model.to_primitives(form.other[0], dict(form.other[1]))) if form.other else None
    holds, detail, measured = decide_frequency_claim(form, main, other)
    return holds, detail, measured, main
