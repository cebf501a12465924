"""Certified positive real roots of real polynomials (in ``x = w^2``), exactly or at 80 digits.

* with rational coefficients the roots are isolated by Arb in FLINT (balls proven to hold one root
  each, real roots with an exactly zero imaginary part) and bracketed by rationals with exact sign
  changes (:func:`certified_positive_roots`, route ``"flint"``); the reference route ``"mpmath"`` finds
  them with ``mpmath.polyroots`` at 80 digits and certifies them by the brackets and a Sturm count;
  sympy's exact isolation (``Poly.intervals``) is the fallback of both;
* with other real coefficients (``pi`` from a break frequency in Hz) the coefficients are evaluated
  to 80 digits and the roots found by ``mpmath.polyroots`` at that precision.

:func:`even_odd` splits ``p(j w)`` into its even and odd parts in ``x = w^2``, the form in which the
frequency analysis (:mod:`.frequency`) and the passivity test (:mod:`.passivity`) meet these roots.
"""

from __future__ import annotations

import functools

import mpmath
import sympy as sp

from hapticsym.derivations.algebra.flint_backend import flint_positive_roots
from hapticsym.derivations.errors import DerivationError, InvalidValue

__all__ = ["X", "DPS", "even_odd", "is_rational_poly", "positive_roots", "certified_positive_roots",
           "rational_of", "to_mpf"]

#: the variable ``x = w^2``; no assumptions: they make sympy query signs of huge expressions
X = sp.Symbol("x")
#: working precision (digits) of the numerical root finding
DPS = 80


def even_odd(poly: sp.Poly) -> tuple[sp.Basic, sp.Basic]:
    """Split ``p(j w) = E(w^2) + j w O(w^2)`` for a real polynomial ``p``.

    Parameters
    ----------
    poly : Poly
        A polynomial in one variable (``s``) with real coefficients.

    Returns
    -------
    (sympy expression, sympy expression)
        ``E(x)`` and ``O(x)``, polynomials in :data:`X` (``x = w^2``).

    Examples
    --------
    >>> s = sp.Symbol("s")
    >>> even_odd(sp.Poly(s**2 + 3*s + 2, s))     # (jw)^2 + 3 jw + 2 = (2 - w^2) + j w 3
    (2 - x, 3)
    """
    E, O = sp.Integer(0), sp.Integer(0)
    for (k,), c in poly.terms():
        jk = sp.I**k  # (j w)^k = j^k w^k
        if k % 2 == 0:
            E += c * sp.re(jk) * X ** (k // 2)
        else:
            O += c * sp.im(jk) * X ** ((k - 1) // 2)
    return sp.expand(E), sp.expand(O)


def is_rational_poly(poly: sp.Poly) -> bool:
    """Tell whether every coefficient of ``poly`` is a rational number (the exact route applies).

    Parameters
    ----------
    poly : Poly
        The polynomial.

    Returns
    -------
    bool
        True when all coefficients are sympy Rationals (``pi`` or a float gives False).
    """
    return all(c.is_Rational for c in poly.all_coeffs())


@functools.lru_cache(maxsize=256)
def positive_roots(poly: sp.Poly) -> tuple[tuple, bool]:
    """Positive real roots of a polynomial in ``x``, as mpf at ``DPS`` digits; and whether exact.

    Cached: a claim is measured by the recipe, then by the exact checker for the printed
    and the derived form, all on the same polynomials.

    Parameters
    ----------
    poly : Poly
        A polynomial with real constant coefficients.

    Returns
    -------
    (tuple of mpf, bool)
        The distinct positive roots, increasing, and True when they are certified (rational
        coefficients: :func:`certified_positive_roots`, else sympy's exact isolation) rather than
        found by ``mpmath.polyroots`` at 80 digits.

    Raises
    ------
    DerivationError
        If ``poly`` is the zero polynomial.

    Examples
    --------
    >>> x = sp.Symbol("x")
    >>> roots, exact = positive_roots(sp.Poly((x - 4) * (x + 1), x))
    >>> [float(r) for r in roots], exact
    ([4.0], True)
    """
    if poly.is_zero:
        raise DerivationError("the zero polynomial has every root")
    if poly.degree() < 1:
        return (), is_rational_poly(poly)
    with mpmath.workdps(DPS):
        if is_rational_poly(poly):
            sqf = poly.sqf_part() if poly.degree() > 1 else poly
            certified = certified_positive_roots(sqf)
            if certified is not None:
                return tuple(certified), True
            roots = []
            for (lo, hi), _mult in sqf.intervals(eps=sp.Rational(1, 10**30)):
                r = (mpmath.mpf(lo.p) / lo.q + mpmath.mpf(hi.p) / hi.q) / 2
                if r > 0:
                    roots.append(r)
            return tuple(sorted(roots)), True
        coeffs = [to_mpf(c) for c in poly.all_coeffs()]
        while coeffs and coeffs[0] == 0:
            coeffs.pop(0)
        if len(coeffs) < 2:
            return (), False
        rts = mpmath.polyroots(coeffs, maxsteps=400, extraprec=4 * DPS)
        out = []
        for r in rts:
            rr = mpmath.mpc(r)
            if abs(rr.imag) <= mpmath.mpf(10) ** (-DPS // 3) * (1 + abs(rr)) and rr.real > 0:
                out.append(rr.real)
        return tuple(sorted(out)), False


def rational_of(v: mpmath.mpf) -> sp.Rational:
    """Convert an mpf to the Rational of its binary value, exactly.

    Parameters
    ----------
    v : mpmath.mpf
        A finite binary floating-point number.

    Returns
    -------
    sympy Rational
        ``man * 2**exp`` of ``v``.

    Examples
    --------
    >>> rational_of(mpmath.mpf(0.375))
    3/8
    """
    man, exp = int(v.man), int(v.exp)
    return sp.Rational(man * 2**exp) if exp >= 0 else sp.Rational(man, 2 ** (-exp))


def certified_positive_roots(sqf: sp.Poly, method: str = "flint") -> list | None:
    """Positive roots of a square-free rational polynomial, found numerically and certified exactly.

    Route ``"flint"`` (default): Arb's isolation of all complex roots (``fmpz_poly.complex_roots``),
    refined beyond 80 digits; each positive real root is bracketed by rationals at which the exact
    polynomial changes sign.  Route ``"mpmath"`` (the reference): the roots come from
    ``mpmath.polyroots`` at 80 digits; each real positive one is bracketed the same way, the brackets
    are disjoint, and a Sturm count shows there are no other positive roots.  Both prove the root list
    as rigorously as sympy's isolation (which is much slower on the large coefficients that pi to 40
    digits produces); the tests compare them.

    Parameters
    ----------
    sqf : Poly
        A square-free polynomial with rational coefficients.
    method : {"flint", "mpmath"}
        The route.

    Returns
    -------
    list of mpf or None
        The positive roots, increasing; None when the certificate fails (the caller then isolates
        exactly).

    Raises
    ------
    InvalidValue
        If ``method`` is neither ``"flint"`` nor ``"mpmath"``.
    """
    if method == "flint":
        return flint_positive_roots(sqf, DPS)
    if method != "mpmath":
        raise InvalidValue(f"unknown root isolation method {method!r}; expected 'flint' or 'mpmath'")
    with mpmath.workdps(DPS):
        return _certify(sqf)


def _certify(sqf: sp.Poly) -> list | None:
    coeffs = [to_mpf(c) for c in sqf.all_coeffs()]
    try:
        rts = mpmath.polyroots(coeffs, maxsteps=400, extraprec=4 * DPS)
    except mpmath.libmp.NoConvergence:
        return None
    tiny = mpmath.mpf(10) ** (-DPS // 3)
    cands = sorted(z.real for z in map(mpmath.mpc, rts) if abs(z.imag) <= tiny * (1 + abs(z)) and z.real > 0)
    n = sqf.count_roots(0, None) - (1 if sqf.eval(0) == 0 else 0)
    if n != len(cands):
        return None
    prev_hi = sp.Integer(0)
    for r in cands:
        delta = r * mpmath.mpf(10) ** (-DPS // 4)
        lo, hi = rational_of(r - delta), rational_of(r + delta)
        if lo <= prev_hi or sp.sign(sqf.eval(lo)) * sp.sign(sqf.eval(hi)) >= 0:
            return None
        prev_hi = hi
    return cands


def to_mpf(c: sp.Basic) -> mpmath.mpf:
    """Convert a real constant to an mpf at the working precision.

    Parameters
    ----------
    c : sympy number
        A real constant (``pi`` allowed).

    Returns
    -------
    mpmath.mpf
        Rationals correctly rounded (``p / q`` in mpmath, without sympy's evalf); others by ``N(c, DPS)``.
    """
    if c.is_Rational:
        return mpmath.mpf(c.p) / c.q
    return mpmath.mpf(sp.N(c, DPS))
