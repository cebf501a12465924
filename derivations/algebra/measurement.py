"""The measurement backends' protocol, and the algebraic backend (measurement by polynomial root isolation).

The algebraic backend makes the frequency measurements of ``G`` by polynomial root isolation.  The same
measures (:mod:`hapticsym.derivations.statements.measures`) run on this backend (exact or
80-digit) and on the sampling backend of :mod:`hapticsym.checks`; the two routes differ only in how
they measure.  :class:`MeasurementBackend` is what a measure's decider may ask of a backend.
"""

from __future__ import annotations

from typing import Protocol, runtime_checkable

import sympy as sp

from hapticsym.derivations.algebra.frequency import (
    Analysis,
    analyze,
    crossings,
    extremum,
    level_set,
    phase_margin,
    zeros_at_origin,
)
from hapticsym.derivations.algebra.passivity import is_passive
from hapticsym.derivations.algebra.polynomials import is_hurwitz
from hapticsym.derivations.algebra.rational import as_exact
from hapticsym.derivations.errors import NoGainCrossover
from hapticsym.derivations.symbols import s
from hapticsym.derivations.validation import relative_degree

__all__ = ["MeasurementBackend", "AlgebraicBackend"]


@runtime_checkable
class MeasurementBackend(Protocol):
    """Frequency measurements of one transfer function ``G(s)``; frequencies in rad/s.

    Implemented by :class:`AlgebraicBackend` (root isolation, exact or 80-digit) and by the
    sampling backend :class:`hapticsym.checks.frequency_numeric.NumericBackend` (float64).
    """

    def level_set(self, rel: str, level, lo, hi) -> list:
        """The intervals of ``[lo, hi]`` where ``|G(jw)| rel level``.

        Parameters
        ----------
        rel : str
            ``"<"`` or ``">"``.
        level : number
            The level.
        lo : number
            The lower end (rad/s).
        hi : number or None
            The upper end (rad/s), ``None`` for infinity.

        Returns
        -------
        list of (a, b)
            Disjoint intervals in increasing order (``b`` may be infinite).
        """

    def crossings(self, level, lo, hi) -> list:
        """The frequencies in ``(lo, hi)`` where ``|G(jw)|`` crosses ``level``.

        Parameters
        ----------
        level : number
            The level.
        lo : number
            The lower end (rad/s).
        hi : number or None
            The upper end (rad/s), ``None`` for infinity.

        Returns
        -------
        list
            The crossing frequencies (rad/s), increasing.
        """

    def extremum(self, kind: str, lo, hi):
        """Where ``|G(jw)|`` is smallest (``kind = "min"``) or largest (``"max"``) on ``[lo, hi]``.

        Parameters
        ----------
        kind : str
            ``"min"`` or ``"max"``.
        lo : number
            The lower end (rad/s), positive.
        hi : number
            The upper end (rad/s), finite.

        Returns
        -------
        number
            The frequency (rad/s).
        """

    def magnitude(self, w):
        """``|G(jw)|``.

        Parameters
        ----------
        w : number
            The frequency (rad/s).

        Returns
        -------
        number
        """

    def phase_margin(self) -> tuple:
        """The phase margin of the loop ``G``.

        Returns
        -------
        (margin, crossover)
            The margin in degrees and the gain crossover in rad/s; ``(None, None)`` when ``|G(jw)|``
            never crosses 1.
        """

    def zeros_at_origin(self) -> int:
        """The number of zeros of ``G`` at ``s = 0`` (negative for poles).

        Returns
        -------
        int
        """

    def passive(self) -> tuple[bool, str]:
        """Whether ``s G`` is positive real (the passivity of (2.18)).

        Returns
        -------
        (bool, str)
            The decision and how it was reached.
        """

    def stable(self) -> tuple[bool, str]:
        """Whether ``G`` has all its poles in the open left half plane.

        Returns
        -------
        (bool, str)
            The decision and how it was reached.
        """


class AlgebraicBackend:
    """Frequency measurements of ``G`` by polynomial root isolation (see :func:`analyze`).

    A :class:`MeasurementBackend`: exact when the analysis of ``G`` is exact, else at 80 digits.

    Parameters
    ----------
    G : sympy.Basic
        A rational function of ``s``; floats become exact rationals.
    """

    def __init__(self, G: sp.Basic) -> None:
        self.G = as_exact(sp.sympify(G))
        self._an = None

    @property
    def an(self) -> Analysis:
        """The root-isolation analysis of ``G`` (:func:`analyze`), computed the first time it is asked for."""
        if self._an is None:
            self._an = analyze(self.G)
        return self._an

    @property
    def exact(self) -> bool:
        """Whether the analysis is exact (else its roots are isolated at 80 digits)."""
        return self.an.exact

    def level_set(self, rel: str, level, lo, hi) -> list:
        """The intervals of ``[lo, hi]`` where ``|G(jw)| rel level`` (see :meth:`MeasurementBackend.level_set`).

        Parameters
        ----------
        rel : str
            ``"<"`` or ``">"``.
        level : number
            The level.
        lo : number
            The lower end (rad/s).
        hi : number or None
            The upper end (rad/s), ``None`` for infinity.

        Returns
        -------
        list of (a, b)
            Disjoint intervals in increasing order (``b`` may be infinite).
        """
        return level_set(self.an, rel, level, lo, hi)[0]

    def crossings(self, level, lo, hi) -> list:
        """The frequencies in ``(lo, hi)`` where ``|G(jw)|`` crosses ``level``.

        Parameters
        ----------
        level : number
            The level.
        lo : number
            The lower end (rad/s).
        hi : number or None
            The upper end (rad/s), ``None`` for infinity.

        Returns
        -------
        list
            The crossing frequencies (rad/s), increasing.
        """
        return crossings(self.an, level, lo, hi)[0]

    def extremum(self, kind: str, lo, hi):
        """Where ``|G(jw)|`` is smallest (``kind = "min"``) or largest (``"max"``) on ``[lo, hi]``.

        Parameters
        ----------
        kind : str
            ``"min"`` or ``"max"``.
        lo : number
            The lower end (rad/s), positive.
        hi : number
            The upper end (rad/s), finite.

        Returns
        -------
        number
            The frequency (rad/s).
        """
        return extremum(self.an, kind, lo, hi)[0]

    def magnitude(self, w):
        """``|G(jw)|``, from the analysis.

        Parameters
        ----------
        w : number
            The frequency (rad/s).

        Returns
        -------
        number
            The magnitude.
        """
        return self.an.magnitude(w)

    def phase_margin(self) -> tuple:
        """The phase margin of the loop ``G``.

        Returns
        -------
        (margin, crossover)
            The margin in degrees and the gain crossover in rad/s; ``(None, None)`` when ``|G(jw)|``
            never crosses 1.
        """
        try:
            pm, wc, _ = phase_margin(self.G)
        except NoGainCrossover:
            return None, None
        return pm, wc

    def zeros_at_origin(self) -> int:
        """The number of zeros of ``G`` at ``s = 0`` (negative for poles).

        Returns
        -------
        int
            The order of ``G`` at the origin.
        """
        return zeros_at_origin(self.G)

    def passive(self) -> tuple[bool, str]:
        """Whether ``s G`` is positive real (the passivity of (2.18)), exactly.

        Decided by :func:`~hapticsym.derivations.algebra.passivity.is_passive`; an improper ``G`` is not passive.

        Returns
        -------
        (bool, str)
            The decision and how it was reached (with a witness frequency when there is one).
        """
        rd = relative_degree(self.G)
        if rd < 0:  # an improper G: s G grows like s^(1 - rd) at infinity, which no PR function does
            return False, f"G is improper (relative degree {rd}): s G grows like s^{1 - rd} at infinity, not PR"
        r = is_passive(self.G)
        wit = f" (witness w = {float(r.witness_omega):.6g} rad/s)" if r.witness_omega is not None else ""
        return r.passive, r.reason + wit

    def stable(self) -> tuple[bool, str]:
        """Whether ``G`` has all its poles in the open left half plane, exactly (the Routh array).

        Returns
        -------
        (bool, str)
            The decision and how it was reached.
        """
        den = sp.Poly(sp.fraction(sp.cancel(sp.together(self.G)))[1], s)
        ok = den.degree() == 0 or is_hurwitz(den.all_coeffs())
        return ok, "Routh array: " + ("all poles in the OLHP" if ok else "a pole in the closed RHP")
