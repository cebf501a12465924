"""Random plants as exact rational transfer functions.

A :class:`RationalTF` holds exact ``Fraction`` coefficients (highest power
first) and knows the roots it was built from, so its class (stable, minimum
phase, ...) is known exactly.  It evaluates at any mpmath precision (at a complex
point in Arb's ball arithmetic, the value certified to that precision, else by
Horner's rule in mpmath), converts
to a sympy expression, and takes part in exact arithmetic in the field
``QQ(s)`` (used by the pole-location checks).
"""

from __future__ import annotations

import functools
from collections.abc import Sequence
from dataclasses import dataclass
from fractions import Fraction
from math import gcd

import flint
import mpmath
import sympy as sp
from sympy import QQ

from hapticsym.derivations.algebra.field import QQ_S, S_GEN
from hapticsym.derivations.algebra.flint_backend import ACB_GUARD_BITS, acb_to_mpc, mpc_to_acb
from hapticsym.derivations.symbols import s as s_sym

__all__ = ["RationalTF", "poly_from_roots"]


def poly_from_roots(real_roots: Sequence[Fraction], pairs: Sequence[tuple[Fraction, Fraction]]) -> tuple:
    """Monic polynomial (highest power first) with the given real roots and complex pairs ``re +- j im``.

    The roots are brought to a common denominator so the product is formed in
    integer arithmetic; only the final coefficients are Fractions.

    Parameters
    ----------
    real_roots : sequence of Fraction
        The real roots.
    pairs : sequence of (Fraction, Fraction)
        ``(re, im)`` of each complex pair ``re +- j im``.

    Returns
    -------
    tuple of Fraction
        The coefficients, highest power first (the first is 1).

    Examples
    --------
    >>> poly_from_roots([Fraction(1, 2)], [(Fraction(0), Fraction(1))])     # (s - 1/2)(s^2 + 1)
    (Fraction(1, 1), Fraction(-1, 2), Fraction(1, 1), Fraction(-1, 2))
    """
    dens = [r.denominator for r in real_roots] + [x.denominator for p in pairs for x in p]
    q = 1
    for d in dens:
        q = q * d // gcd(q, d)
    coeffs = [1]  # integer coefficients of prod (q s - q r) = q^n prod (s - r)

    def mul(c, factor):
        out = [0] * (len(c) + len(factor) - 1)
        for i, a in enumerate(c):
            if a:
                for j, b in enumerate(factor):
                    out[i + j] += a * b
        return out

    for r in real_roots:
        coeffs = mul(coeffs, [q, -int(r * q)])
    for re_, im_ in pairs:
        a, b = int(re_ * q), int(im_ * q)
        coeffs = mul(coeffs, [q * q, -2 * a * q, a * a + b * b])
    lead = coeffs[0]
    return tuple(Fraction(c, lead) for c in coeffs)


@functools.lru_cache(maxsize=4096)
def _factored_text(num: tuple, den: tuple) -> str:
    """The factored form of ``num/den`` as text, cached per coefficients.

    A counterexample is formatted at every failing case met while shrinking (80 or so per erratum),
    on a few dozen distinct plants: sympy's ``factor`` runs once per plant, not once per case.
    """
    return sp.sstr(sp.factor(RationalTF(num, den).to_sympy()))


@dataclass(frozen=True)
class RationalTF:
    """An exact rational transfer function ``gain * num(s)/den(s)``.

    Parameters
    ----------
    num, den : tuple of Fraction
        Coefficients, highest power first (``den`` monic as built by the strategies).
    zeros, poles : tuple of complex
        The roots the polynomials were built from (for reports).

    Raises
    ------
    ValueError
        The denominator is empty or zero.
    """

    num: tuple
    den: tuple
    zeros: tuple = ()
    poles: tuple = ()

    def __post_init__(self) -> None:
        if not self.den or all(c == 0 for c in self.den):
            raise ValueError("zero denominator")

    def _mp_coeffs(self) -> tuple:
        """Coefficients as mpf at the current precision (cached per precision)."""
        prec = mpmath.mp.prec
        cache = self.__dict__.setdefault("_mp", {})
        got = cache.get(prec)
        if got is None:
            shifts = self.__dict__.get("_shifts")
            if shifts is not None:  # coefficients are integers over powers of two: exact and fast
                ni, ns, di, ds = shifts
                conv = [[mpmath.ldexp(c, -ns) for c in ni], [mpmath.ldexp(c, -ds) for c in di]]
            else:
                conv = [[mpmath.mpf(c.numerator) / c.denominator for c in cs] for cs in (self.num, self.den)]
            got = cache[prec] = tuple(conv)
        return got

    def _acb_polys(self) -> tuple:
        """``(num, den, shift)``: ``acb_poly`` of the numerator and denominator, up to the factor ``2^shift``.

        With the strategies' binary fractions (``_shifts``), the integer polynomials (exact) and the
        difference of their shifts; else the rational coefficients rounded at ``flint.ctx.prec`` (not
        cached, a plant is built per case).
        """
        shifts = self.__dict__.get("_shifts")
        if shifts is not None:
            ni, ns, di, ds = shifts
            return flint.acb_poly(ni[::-1]), flint.acb_poly(di[::-1]), (ds - ns, -ds)
        num, den = (flint.acb_poly(flint.fmpq_poly([flint.fmpq(c.numerator, c.denominator) for c in reversed(cs)]))
                    for cs in (self.num, self.den))
        return num, den, None

    def _acb_value(self, x) -> tuple | None:
        """``(num(x)/den(x), den(x))`` as mpc, in acb at the working precision plus guard bits.

        None when a ball does not certify the working precision (at or near a pole, or near a zero):
        the caller then evaluates by Horner's rule in mpmath, as before.
        """
        prec = mpmath.mp.prec
        saved = flint.ctx.prec
        flint.ctx.prec = prec + ACB_GUARD_BITS
        try:
            num, den, shift = self._acb_polys()
            xa = mpc_to_acb(x)
            d = den(xa)
            if d.rel_accuracy_bits() < prec:
                return None
            v = num(xa) / d
            if v.rel_accuracy_bits() < prec:
                return None
            if shift is not None:  # exact scalings by powers of two
                v, d = v * flint.arb((1, shift[0])), d * flint.arb((1, shift[1]))
        finally:
            flint.ctx.prec = saved
        return acb_to_mpc(v, prec), acb_to_mpc(d, prec)

    @staticmethod
    def _horner(coeffs, x):
        acc = mpmath.mpf(0)
        for c in coeffs:
            acc = acc * x + c
        return acc

    def __call__(self, x) -> mpmath.mpc:
        """Value at the (complex) point ``x``, in the current mpmath precision.

        Parameters
        ----------
        x : mpmath number
            The point ``s``.

        Returns
        -------
        mpmath.mpc
            ``num(x) / den(x)``.

        Raises
        ------
        ZeroDivisionError
            ``x`` is a pole (the denominator vanishes exactly there).
        """
        if isinstance(x, mpmath.mpc):
            got = self._acb_value(x)
            if got is not None:
                return got[0]
        num, den = self._mp_coeffs()
        d = self._horner(den, x)
        if not d:
            raise ZeroDivisionError("evaluation at a pole")
        return self._horner(num, x) / d

    def value_and_denominator(self, x) -> tuple:
        """``(value, denominator value)`` at ``x``; the value is None at a pole.

        Parameters
        ----------
        x : mpmath number
            The point ``s``.

        Returns
        -------
        (mpmath.mpc or None, mpmath.mpc)
            The value (None where the denominator is zero) and the denominator's value.  At a complex
            ``x`` both are computed in Arb's ball arithmetic and certified to the working precision
            (midpoints rounded to it); where a ball does not certify it (near a pole or a zero), and at a
            real ``x``, by Horner's rule in mpmath.
        """
        if isinstance(x, mpmath.mpc):
            got = self._acb_value(x)
            if got is not None:
                return got
        num, den = self._mp_coeffs()
        d = self._horner(den, x)
        return (self._horner(num, x) / d if d else None), d

    def denominator_at(self, x) -> mpmath.mpc:
        """Evaluate the denominator polynomial at ``x``.

        Parameters
        ----------
        x : mpmath number
            The point ``s``.

        Returns
        -------
        mpmath.mpc
            ``den(x)`` in the current mpmath precision.
        """
        return self._horner(self._mp_coeffs()[1], x)

    def to_sympy(self, var: sp.Symbol = s_sym) -> sp.Basic:
        """Convert the transfer function to an exact sympy expression in ``var``.

        Parameters
        ----------
        var : Symbol
            The Laplace variable (default ``s``).

        Returns
        -------
        sympy expression
            ``num(var) / den(var)`` with Rational coefficients.

        Examples
        --------
        >>> RationalTF((Fraction(2),), (Fraction(1), Fraction(1, 2))).to_sympy()
        2/(s + 1/2)
        """
        def poly(c):
            n = len(c) - 1
            return sp.Add(*(sp.Rational(x.numerator, x.denominator) * var ** (n - i) for i, x in enumerate(c)))
        return poly(self.num) / poly(self.den)

    def to_field(self):
        """Convert the transfer function to an element of the field QQ(s).

        Returns
        -------
        element of QQ_S
            ``num / den`` in :data:`~hapticsym.derivations.algebra.field.QQ_S`.
        """
        def poly(c):
            acc = QQ_S(0)
            for x in c:
                acc = acc * S_GEN + QQ(x.numerator, x.denominator)
            return acc
        return poly(self.num) / poly(self.den)

    def __str__(self) -> str:
        return _factored_text(tuple(self.num), tuple(self.den))

    def describe(self) -> str:
        """Describe the transfer function: its factored form with its zeros and poles.

        Returns
        -------
        str
            ``"<factored form> (zeros: ...; poles: ...)"``.
        """
        z = ", ".join(f"{complex(r):.4g}" for r in self.zeros) or "none"
        p = ", ".join(f"{complex(r):.4g}" for r in self.poles) or "none"
        return f"{self} (zeros: {z}; poles: {p})"
