"""Functionals of the roots of a rational function: its phase on the jw axis (8.2), ORHP root sums (7.2).

The integral relations of Chapters 7-8 (:mod:`.integrals`, evaluated by :mod:`.quadrature`) read a
rational function ``G(s)`` of numeric coefficients through its roots: :class:`Phase` is
``arg G(j omega)`` as (8.2) defines it, the sum of the arguments of the root factors (continuous in
``omega`` away from roots on the axis, unlike the principal value of ``arg G``), evaluated by
:func:`phase_on_axis`; :func:`orhp_root_sum` sums the real parts of the roots in the open right half
plane; :func:`break_frequencies` lists the moduli of the roots, where an integrand's features are.

Two routes find the roots: ``"scipy"`` (``numpy.roots`` in float64, after an exact scaling) and
``"mp"`` (``mpmath.polyroots`` at 50 digits).
"""

from __future__ import annotations

import math
from collections.abc import Callable

import mpmath
import numpy as np
import sympy as sp

from hapticsym.derivations.algebra.rational import as_exact
from hapticsym.derivations.errors import DerivationError, format_value
from hapticsym.derivations.symbols import s

__all__ = ["Phase", "rational_parts", "polynomial_roots", "phase_on_axis", "orhp_root_sum", "break_frequencies"]

#: digits of the "mp" route's root finding
_ROOT_DPS = 50


class Phase(sp.Function):
    """``arg G(j omega)`` as defined by (8.2): the sum of the arguments of the root factors.

    ``Phase(G)`` stands in an integrand (or an :class:`~hapticsym.derivations.algebra.integrals.AxisSup`)
    for ``sum arg(j omega - z_i) - sum arg(j omega - p_i)`` (plus ``pi`` when the gain of ``G`` is
    negative) over the zeros ``z_i`` and poles ``p_i`` of the rational function ``G`` of the model's
    symbols; it is evaluated by :func:`phase_on_axis`.

    Parameters
    ----------
    G : sympy expression
        A rational function of ``s`` in the model's symbols (resolved to numeric coefficients when evaluated).
    """

    nargs = 1



def rational_parts(G: sp.Basic) -> tuple[list, list]:
    """Numerator and denominator coefficients (exact, highest power first) of a rational ``G(s)``.

    Parameters
    ----------
    G : sympy expression
        A rational function of ``s`` with numeric coefficients (floats are made exact first).

    Returns
    -------
    (list, list)
        The coefficients of the numerator and of the denominator of ``G`` after cancellation.

    Raises
    ------
    DerivationError
        If ``G`` is not rational in ``s`` with numeric coefficients.
    """
    num, den = sp.fraction(sp.cancel(sp.together(as_exact(sp.sympify(G)))))
    try:
        pn, pd = sp.Poly(num, s), sp.Poly(den, s)
    except sp.PolynomialError as exc:
        raise DerivationError(f"{format_value(G)} is not a rational function of s: {exc}",
                              transfer_function=G) from None
    cs = pn.all_coeffs() + pd.all_coeffs()
    if any(c.free_symbols for c in cs):
        extra = sorted(map(str, set().union(*(c.free_symbols for c in cs))))
        raise DerivationError(f"{format_value(G)} has symbolic coefficients in {extra}", transfer_function=G)
    return pn.all_coeffs(), pd.all_coeffs()


def polynomial_roots(coeffs: list, route: str) -> list:
    """Find the roots of a polynomial with exact (or numeric) coefficients.

    Parameters
    ----------
    coeffs : list
        Coefficients, highest power first; leading zeros are dropped.
    route : {"scipy", "mp"}
        ``numpy.roots`` in float64 (after scaling exactly by the largest coefficient), or
        ``mpmath.polyroots`` at 50 digits.

    Returns
    -------
    list
        The roots (complex, or mpmath ``mpc``); empty for a constant.

    Examples
    --------
    >>> sorted(float(r.real) for r in polynomial_roots([1, -3, 2], "scipy"))
    [1.0, 2.0]
    """
    cs = [c for c in coeffs]
    while cs and cs[0] == 0:
        cs.pop(0)
    if len(cs) < 2:
        return []
    if route == "mp":
        with mpmath.workdps(_ROOT_DPS):
            return [mpmath.mpc(r) for r in mpmath.polyroots([mpmath.mpf(sp.N(c, _ROOT_DPS)) for c in cs],
                                                             maxsteps=500, extraprec=200)]
    return _float_roots(cs)


def _float_roots(cs: list) -> list:
    """``numpy.roots`` of exact coefficients, scaled exactly first (80-digit data overflow float64 otherwise)."""
    cs = [sp.sympify(c) for c in cs]
    big = max(abs(c) for c in cs)
    scaled = [c / big for c in cs]
    if all(c.is_real for c in scaled):
        return list(np.roots([float(c) for c in scaled]))
    return list(np.roots([complex(c) for c in scaled]))


def phase_on_axis(num: list, den: list, route: str = "scipy") -> Callable:
    """Build the function ``w -> arg G(j w)`` of (8.2) from the coefficient lists of ``G``.

    Parameters
    ----------
    num, den : list
        Numerator and denominator coefficients of ``G``, highest power first (as :func:`rational_parts` gives).
    route : {"scipy", "mp"}
        ``"scipy"``: roots by ``numpy.roots``, a float function; ``"mp"``: roots by ``mpmath.polyroots``
        at 50 digits, an mpmath function.

    Returns
    -------
    callable
        ``w -> sum arg(jw - z_i) - sum arg(jw - p_i)`` (plus ``pi`` when the gain is negative), each
        ``arg`` in ``(-pi, pi]``: continuous in ``w`` away from roots on the axis.

    Examples
    --------
    >>> ph = phase_on_axis([1], [1, 1])       # G = 1/(s + 1)
    >>> round(ph(1.0), 12) == round(-math.pi / 4, 12)
    True
    """
    zs, ps = polynomial_roots(num, route), polynomial_roots(den, route)
    k = sp.N(num[next(i for i, c in enumerate(num) if c != 0)] / den[0])
    offset = math.pi if k < 0 else 0.0
    if route == "mp":
        def ph(w):
            jw = mpmath.mpc(0, w)
            return (sum(mpmath.arg(jw - z) for z in zs) - sum(mpmath.arg(jw - p) for p in ps)
                    + (mpmath.pi if offset else 0))  # pi at the working precision, not float64's
        return ph
    za, pa = np.asarray(zs, dtype=complex), np.asarray(ps, dtype=complex)

    def phf(w):
        jw = 1j * w
        return float(np.sum(np.angle(jw - za)) - np.sum(np.angle(jw - pa)) + offset)
    return phf


def orhp_root_sum(coeffs: list, route: str) -> float:
    """Sum the real parts of the roots of a polynomial that lie in the open right half plane (7.2), (7.5).

    Parameters
    ----------
    coeffs : list
        Coefficients, highest power first (leading zeros are dropped).
    route : {"scipy", "mp"}
        Roots by ``numpy.roots`` or by ``mpmath.polyroots`` (:func:`polynomial_roots`).

    Returns
    -------
    float
        ``sum Re z_i`` over the roots with ``Re z_i > 1e-12 (1 + |z_i|)`` (0 when there is none).

    Examples
    --------
    >>> orhp_root_sum([1, -3, 2], "scipy")    # (s - 1)(s - 2)
    3.0
    """
    rts = polynomial_roots(coeffs, route)
    return float(sum(complex(r).real for r in rts if complex(r).real > 1e-12 * (1 + abs(complex(r)))))


def break_frequencies(parts: list) -> list[float]:
    """List the moduli of the roots of rational functions: where an integrand's features are.

    Parameters
    ----------
    parts : list of (list, list)
        Numerator and denominator coefficients of each rational function (as :func:`rational_parts`
        gives); the roots are found in float64.

    Returns
    -------
    list of float
        The distinct moduli above ``1e-9``, increasing.

    Examples
    --------
    >>> break_frequencies([([1], [1, 11, 10])])      # poles at -1, -10
    [1.0, 10.0]
    """
    pts: set[float] = set()
    for num, den in parts:
        for r in polynomial_roots(num, "scipy") + polynomial_roots(den, "scipy"):
            m = abs(complex(r))
            if m > 1e-9:
                pts.add(m)
    return sorted(pts)

