"""Exact rational functions of ``s`` (python-flint) and their accurate values on the jw axis.

The numeric engine of the integral relations of Chapters 7-8 (:mod:`.side_plans`): once a case is
substituted, every transfer function in a side is a rational function with rational coefficients.
:class:`RatFunc` holds one exactly (``flint.fmpq_poly`` numerator and monic denominator, reduced by
their gcd), built from a sympy expression by :func:`ratfunc_of` (the expression tree evaluated in
exact rational-function arithmetic, no sympy ``cancel``).  :class:`AxisRational` evaluates it on the
axis from its certified roots (``fmpq_poly.complex_roots``, acb balls refined to the precision asked):

* ``log|G(jw)|`` as ``log|k| + sum_i m_i log|jw - r_i|`` with each root factor in a form free of
  cancellation: for a real root ``r``, ``log|jw - r| = (1/2) log(w^2 + r^2)`` when ``w <= |r|`` and
  ``log w + (1/2) log1p(r^2/w^2)`` beyond; for a conjugate pair ``x +- j y`` (``b = x^2 + y^2``),
  ``log(|jw - z||jw - conj z|) = (1/2) log((b - w^2)^2 + 4 x^2 w^2)`` when ``w^2 <= 2b`` and
  ``2 log w + (1/2) log1p((4x^2 - 2b)/w^2 + b^2/w^4)`` beyond.  The ``log w`` terms are collected
  with an integer count, so where ``G(jw) -> 1`` (the tails of (7.2)-(7.6)) the value keeps its
  relative accuracy in float64 (no ``log|1 + small|`` cancellation);
* ``arg G(j w)`` as (8.2) defines it: ``sum_i m_i arg(jw - r_i)`` (each in ``(-pi, pi]``) plus ``pi``
  when the gain ``k`` is negative (as :func:`.root_functionals.phase_on_axis`);
* ``G(jw)`` itself, ``exp(log|G| + j arg G)``.

Each comes as a float function (scalar or numpy array, for ``scipy.integrate.quad`` and the sampling
of :func:`.quadrature.axis_sup`) and as an mpmath function at the working precision (roots refined
to 15 digits more than it).
"""

from __future__ import annotations

import cmath
import math
from collections.abc import Mapping

import flint
import mpmath
import numpy as np
import sympy as sp

from hapticsym.derivations.algebra.flint_backend import arb_precision, arb_to_mpf, mpf_to_arb
from hapticsym.derivations.errors import DerivationError, format_value
from hapticsym.derivations.symbols import s

__all__ = ["RatFunc", "ratfunc_of", "AxisRational", "NotRational"]



class NotRational(DerivationError):
    """An expression is not a rational function of ``s`` with rational coefficients (``pi``, ``sqrt``, ...)."""


_ZERO = flint.fmpq_poly([])
_ONE = flint.fmpq_poly([1])


class RatFunc:
    """An exact rational function ``num/den`` of ``s``: flint polynomials, reduced, ``den`` monic.

    Parameters
    ----------
    num, den : flint.fmpq_poly
        Numerator and denominator (``den`` nonzero); reduced by their gcd on construction.

    Raises
    ------
    ZeroDivisionError
        ``den`` is the zero polynomial.
    """

    __slots__ = ("den", "num")

    def __init__(self, num: flint.fmpq_poly, den: flint.fmpq_poly) -> None:
        if den.is_zero():
            raise ZeroDivisionError("rational function with zero denominator")
        if num.is_zero():
            self.num, self.den = _ZERO, _ONE
            return
        if den.degree() > 0 and num.degree() > 0:
            g = num.gcd(den)
            if g.degree() > 0:
                num, den = num // g, den // g
        lc = den.leading_coefficient()
        self.num, self.den = (num, den) if lc == 1 else (num / lc, den / lc)

    @classmethod
    def constant(cls, q) -> RatFunc:
        """The constant function ``q``.

        Parameters
        ----------
        q : int, flint.fmpq or sympy Rational
            The value.

        Returns
        -------
        RatFunc
            ``q``.
        """
        return cls(flint.fmpq_poly([_fmpq(q)]), _ONE)

    def __add__(self, other: RatFunc) -> RatFunc:
        return RatFunc(self.num * other.den + other.num * self.den, self.den * other.den)

    def __sub__(self, other: RatFunc) -> RatFunc:
        return RatFunc(self.num * other.den - other.num * self.den, self.den * other.den)

    def __mul__(self, other: RatFunc) -> RatFunc:
        return RatFunc(self.num * other.num, self.den * other.den)

    def __truediv__(self, other: RatFunc) -> RatFunc:
        return RatFunc(self.num * other.den, self.den * other.num)

    def __pow__(self, k: int) -> RatFunc:
        if k >= 0:
            return RatFunc(self.num**k, self.den**k)
        return RatFunc(self.den ** (-k), self.num ** (-k))

    def is_zero(self) -> bool:
        """Tell whether this is the zero function."""
        return self.num.is_zero()

    def limit_at_infinity(self) -> flint.fmpq | None:
        """``lim_{s -> oo}``: the exact value, or None when it is infinite (numerator of higher degree)."""
        dn, dd = self.num.degree(), self.den.degree()
        if self.num.is_zero() or dn < dd:
            return flint.fmpq(0)
        if dn > dd:
            return None
        return self.num.leading_coefficient() / self.den.leading_coefficient()

    def sign_at_infinity(self) -> int:
        """The sign of the leading coefficient ratio (the sign of ``G(s)`` for large real ``s``)."""
        return 0 if self.num.is_zero() else (1 if self.num.leading_coefficient() > 0 else -1)

    def coefficients(self) -> tuple[list, list]:
        """Numerator and denominator coefficients as sympy Rationals, highest power first."""
        def conv(p):
            return [sp.Rational(int(c.p), int(c.q)) for c in reversed(p.coeffs())] or [sp.Integer(0)]
        return conv(self.num), conv(self.den)

    def as_expr(self) -> sp.Basic:
        """The function as a sympy expression in ``s``."""
        num, den = self.coefficients()
        return sp.Poly(num, s).as_expr() / sp.Poly(den, s).as_expr()


def _fmpq(q) -> flint.fmpq:
    if isinstance(q, flint.fmpq):
        return q
    q = sp.Rational(q)
    return flint.fmpq(int(q.p), int(q.q))


_S_POLY = RatFunc(flint.fmpq_poly([0, 1]), _ONE)


def ratfunc_of(expr: sp.Basic, leaves: Mapping, on_limit=None) -> RatFunc:
    """Evaluate a sympy expression tree in exact rational-function arithmetic.

    Parameters
    ----------
    expr : sympy expression
        Built from ``s``, rational numbers (floats are read as the rational they print as), the symbols
        of ``leaves``, ``+``, ``*``, integer powers and ``Limit(g, s, oo)``.
    leaves : mapping Symbol -> RatFunc
        The values of the symbols.
    on_limit : callable, optional
        ``(limit expression, RatFunc of its argument) -> RatFunc``: how a ``Limit`` is taken
        (default: the exact limit at infinity; an infinite one raises :class:`ZeroDivisionError`).

    Returns
    -------
    RatFunc
        The value.

    Raises
    ------
    DerivationError
        A symbol without value.
    NotRational
        A construct outside the list above.
    ZeroDivisionError
        A division by the zero function.

    Examples
    --------
    >>> g = ratfunc_of((s + 1) / (s**2 - 1), {})
    >>> g.as_expr()
    1/(s - 1)
    """
    e = expr
    if e == s:
        return _S_POLY
    if e.is_Symbol:
        try:
            return leaves[e]
        except KeyError:
            raise DerivationError(f"{e} has no value (expected one of {sorted(map(str, leaves))} or s)") from None
    if e.is_Rational:
        return RatFunc.constant(e)
    if e.is_Float:
        return RatFunc.constant(sp.Rational(str(e)))
    if e.is_Add or e.is_Mul:
        vals = [ratfunc_of(a, leaves, on_limit) for a in e.args]
        acc = vals[0]
        for v in vals[1:]:
            acc = acc + v if e.is_Add else acc * v
        return acc
    if e.is_Pow and e.exp.is_Integer:
        return ratfunc_of(e.base, leaves, on_limit) ** int(e.exp)
    if isinstance(e, sp.Limit) and e.args[1] == s and e.args[2] == sp.oo:
        inner = ratfunc_of(e.args[0], leaves, on_limit)
        if on_limit is not None:
            return on_limit(e, inner)
        val = inner.limit_at_infinity()
        if val is None:
            raise ZeroDivisionError(f"{format_value(e)} is infinite")
        return RatFunc.constant(val)
    raise NotRational(f"{format_value(e)} is not a rational function of s and the transfer functions", expr=e)


class AxisRational:
    """A :class:`RatFunc` ``G`` evaluated on the jw axis from its certified roots (see the module docstring).

    Parameters
    ----------
    g : RatFunc
        The function; nonzero.

    Raises
    ------
    DerivationError
        ``g`` is the zero function (``log|G|`` and ``arg G`` are undefined).
    """

    def __init__(self, g: RatFunc) -> None:
        if g.is_zero():
            raise DerivationError("the zero function has no logarithm or phase on the axis")
        self.g = g
        k = g.num.leading_coefficient() / g.den.leading_coefficient()
        self.k = k
        self.offset = math.pi if k < 0 else 0.0
        self.m0 = _low_order(g.num) - _low_order(g.den)
        self._mp_cache: dict = {}
        roots = _roots(g, 53 + 20)
        self.roots = [(complex(z), m) for z, m in roots]
        self.reals = [(float(z.real) ** 2, m) for z, m in self.roots if z.imag == 0]
        self.pairs = [(4 * z.real**2 - 2 * abs(z) ** 2, abs(z) ** 2, m) for z, m in self.roots if z.imag > 0]
        self.logk = float(abs(flint.arb(k)).log())  # no float overflow for 80-digit data

    def root_balls(self, bits: int) -> list:
        """The nonzero roots as certified acb balls refined to ``bits`` bits (cached).

        Parameters
        ----------
        bits : int
            The precision.

        Returns
        -------
        list of (flint.acb, int)
            Each root with its multiplicity, positive for a zero, negative for a pole; a real root has
            an exactly zero imaginary part.
        """
        key = ("balls", bits)
        if key not in self._mp_cache:
            self._mp_cache[key] = _roots(self.g, bits)
        return self._mp_cache[key]

    @property
    def moduli(self) -> list[float]:
        """The moduli of the nonzero roots (zeros and poles)."""
        return [abs(z) for z, _ in self.roots]

    # ------------------------------------------------------------------ float64
    def logabs(self, w: float) -> float:
        """``log|G(jw)|`` in float64 for a scalar ``w >= 0``.

        Parameters
        ----------
        w : float
            The frequency (rad/s).

        Returns
        -------
        float
            The value; ``+-inf`` at ``w = 0`` for a zero (pole) at 0.
        """
        w2 = w * w
        acc, n = self.logk, self.m0
        for r2, m in self.reals:
            if w2 <= r2:
                acc += m * 0.5 * math.log(w2 + r2)
            else:
                acc += m * 0.5 * math.log1p(r2 / w2)
                n += m
        for a, b, m in self.pairs:
            if w2 <= 2 * b:
                d = b - w2
                acc += m * 0.5 * math.log(d * d + (a + 2 * b) * w2)
            else:
                u = 1.0 / w2
                acc += m * 0.5 * math.log1p(u * (a + b * b * u))
                n += 2 * m
        if n:
            if w == 0:
                return -math.inf if n > 0 else math.inf
            acc += n * math.log(w)
        return acc

    def logabs_array(self, w: np.ndarray) -> np.ndarray:
        """``log|G(jw)|`` in float64 on an array of ``w >= 0`` (as :meth:`logabs`, vectorized).

        Parameters
        ----------
        w : numpy.ndarray
            The frequency (rad/s), or frequencies.

        Returns
        -------
        numpy.ndarray
            The values.
        """
        w = np.asarray(w, dtype=float)
        w2 = w * w
        acc = np.full_like(w, self.logk)
        n = np.full_like(w, float(self.m0))
        with np.errstate(divide="ignore", invalid="ignore"):
            u = 1.0 / w2
            for r2, m in self.reals:
                small = w2 <= r2
                acc += m * 0.5 * np.where(small, np.log(w2 + r2), np.log1p(r2 * u))
                n += m * ~small
            for a, b, m in self.pairs:
                small = w2 <= 2 * b
                d = b - w2
                acc += m * 0.5 * np.where(small, np.log(d * d + (a + 2 * b) * w2), np.log1p(u * (a + b * b * u)))
                n += 2 * m * ~small
            logw = np.log(w)
            return acc + np.where(n != 0, n * logw, 0.0)

    def phase(self, w: float) -> float:
        """``arg G(jw)`` of (8.2) in float64 for a scalar ``w``.

        Parameters
        ----------
        w : float
            The frequency (rad/s).

        Returns
        -------
        float
            The phase: the sum of the root factors' arguments (plus pi for a negative gain).
        """
        jw = complex(0.0, w)
        acc = self.offset + (self.m0 * cmath.phase(jw) if self.m0 else 0.0)
        for z, m in self.roots:
            acc += m * cmath.phase(jw - z)
        return acc

    def phase_array(self, w: np.ndarray) -> np.ndarray:
        """``arg G(jw)`` of (8.2) on an array of ``w``.

        Parameters
        ----------
        w : numpy.ndarray
            The frequency (rad/s), or frequencies.

        Returns
        -------
        numpy.ndarray
            The phases.
        """
        jw = 1j * np.asarray(w, dtype=float)
        acc = np.full(jw.shape, self.offset) + (self.m0 * np.angle(jw) if self.m0 else 0.0)
        for z, m in self.roots:
            acc += m * np.angle(jw - z)
        return acc

    def value(self, w: float) -> complex:
        """``G(jw)`` in complex float64 for a scalar ``w``.

        Parameters
        ----------
        w : float
            The frequency (rad/s).

        Returns
        -------
        complex
            The value, ``exp(log|G| + j arg G)``.
        """
        la = self.logabs(w)
        if la == -math.inf:
            return 0j
        if la == math.inf:
            return complex(math.inf, 0)
        return cmath.rect(math.exp(la), self.phase(w))

    def value_array(self, w: np.ndarray) -> np.ndarray:
        """``G(jw)`` on an array of ``w``.

        Parameters
        ----------
        w : numpy.ndarray
            The frequency (rad/s), or frequencies.

        Returns
        -------
        numpy.ndarray
            The complex values.
        """
        with np.errstate(over="ignore", invalid="ignore"):
            return np.exp(self.logabs_array(w) + 1j * self.phase_array(w))

    # ------------------------------------------------------------------ mpmath (computed in arb)
    def _arb_roots(self) -> tuple[int, list, flint.arb]:
        """Roots as arb ``(re, im, m)`` at 30 bits above the working mpmath precision, and ``log|k|``."""
        bits = -(-(mpmath.mp.prec + 30) // 64) * 64
        got = self._mp_cache.get(bits)
        if got is None:
            roots = _roots(self.g, bits + 20)
            with arb_precision(bits):
                got = (bits, [(z.real.mid(), z.imag.mid(), m) for z, m in roots], abs(flint.arb(self.k)).log())
            self._mp_cache[bits] = got
        return got

    def logabs_mp(self, w) -> mpmath.mpf:
        """``log|G(jw)|`` at the working mpmath precision (computed in arb 30 bits above it).

        Parameters
        ----------
        w : mpmath.mpf or float
            The frequency (rad/s).

        Returns
        -------
        mpmath.mpf
            The value (``w >= 0``; ``+-inf`` at 0 for a root there).
        """
        bits, roots, logk = self._arb_roots()
        wf = float(w)
        with arb_precision(bits):
            wa = mpf_to_arb(mpmath.mpf(w))
            w2 = wa * wa
            acc, n = logk, self.m0
            for x, y, m in roots:
                if y < 0:
                    continue
                if y == 0:
                    r2 = x * x
                    if wf <= abs(float(x)):
                        acc += m * (w2 + r2).log() / 2
                    else:
                        acc += m * (r2 / w2).log1p() / 2
                        n += m
                    continue
                b = x * x + y * y
                if wf * wf <= 2 * float(b):
                    d = b - w2
                    acc += m * (d * d + 4 * x * x * w2).log() / 2
                else:
                    u = 1 / w2
                    acc += m * (u * (4 * x * x - 2 * b + b * b * u)).log1p() / 2
                    n += 2 * m
            if n:
                if wf == 0:
                    return mpmath.ninf if n > 0 else mpmath.inf
                acc += n * wa.log()
            return arb_to_mpf(acc)

    def phase_mp(self, w) -> mpmath.mpf:
        """``arg G(jw)`` of (8.2) at the working mpmath precision (computed in arb 30 bits above it).

        Parameters
        ----------
        w : mpmath.mpf or float
            The frequency (rad/s).

        Returns
        -------
        mpmath.mpf
            The phase.
        """
        bits, roots, _ = self._arb_roots()
        with arb_precision(bits):
            wa = mpf_to_arb(mpmath.mpf(w))
            acc = flint.arb.pi() if self.offset else flint.arb(0)
            if self.m0 and float(w) != 0:
                acc += self.m0 * flint.arb.pi() / 2
            for x, y, m in roots:
                acc += m * flint.arb.atan2(wa - y, -x)
            return arb_to_mpf(acc)

    def value_mp(self, w) -> mpmath.mpc:
        """``G(jw)`` at the working precision.

        Parameters
        ----------
        w : mpmath.mpf or float
            The frequency (rad/s).

        Returns
        -------
        mpmath.mpc
            The value.

        Raises
        ------
        ZeroDivisionError
            A pole at ``w``.
        """
        la = self.logabs_mp(w)
        if la == mpmath.ninf:
            return mpmath.mpc(0)
        if la == mpmath.inf:
            raise ZeroDivisionError("pole on the axis")
        return mpmath.exp(la) * mpmath.expj(self.phase_mp(w))


def _low_order(p: flint.fmpq_poly) -> int:
    """The multiplicity of the root at 0 of a nonzero polynomial (its lowest nonzero power)."""
    for i, c in enumerate(p.coeffs()):
        if c != 0:
            return i
    return 0  # pragma: no cover - the zero polynomial is excluded by the callers


def _roots(g: RatFunc, bits: int) -> list:
    """Nonzero roots of ``g`` (zeros with +m, poles with -m) as acb balls refined to ``bits`` bits."""
    with arb_precision(max(bits, 53)):
        out = []
        for p, sign in ((g.num, 1), (g.den, -1)):
            p = p // flint.fmpq_poly([0] * _low_order(p) + [1]) if _low_order(p) else p
            if p.degree() < 1:
                continue
            for z, m in p.complex_roots():
                if 0 in z.imag:
                    z = flint.acb(z.real, 0)
                out.append((z, sign * m))
        return out
