"""The quadrature rules of :mod:`.quadrature`: smoothing of the pieces, the tail map, the two routes.

* :func:`smoothed` maps a piece ``[a, b]`` onto ``[0, 1]`` with a Jacobian vanishing at both ends
  (``1/sqrt`` endpoint singularities of (8.3), (8.12));
* :func:`tail` maps ``[c, oo)`` onto ``(0, 1]`` by ``w = c/t``;
* :func:`quad_mp` (``mpmath.quad``, tanh-sinh at 30 digits) and :func:`quad_scipy`
  (``scipy.integrate.quad``, QUADPACK in float64) integrate over the pieces between the break
  frequencies and the tail, summing the error estimates.
"""

from __future__ import annotations

import itertools
import math
import warnings
from collections.abc import Callable

import mpmath
import sympy as sp

from hapticsym.derivations.errors import QuadratureError, format_value

__all__ = ["smoothed", "tail", "quad_mp", "quad_scipy"]

_MP_DPS = 30


def smoothed(fn: Callable, a: float, b: float) -> Callable:
    """``fn`` on ``[a, b]`` after ``w = a + (b - a)(3t^2 - 2t^3)``, ``t`` in ``[0, 1]``.

    The Jacobian ``6 (b - a) t (1 - t)`` vanishes at both ends, which removes the
    ``1/sqrt`` endpoint singularities of (8.3) and (8.12); where float rounding puts
    ``w`` on a singular endpoint the Jacobian is below 1e-12 and the product is taken as 0.

    Parameters
    ----------
    fn : callable
        The integrand ``w -> f(w)`` (float or mpmath).
    a, b : float or mpmath.mpf
        The piece.

    Returns
    -------
    callable
        ``t -> fn(w(t)) w'(t)``; it raises :class:`~hapticsym.derivations.errors.QuadratureError`
        where ``fn`` is not finite inside the piece.
    """
    span = b - a

    def g(t):
        jac = 6 * span * t * (1 - t)
        w = a + span * t * t * (3 - 2 * t)
        try:
            v = fn(w)
        except ZeroDivisionError:
            v = math.inf
        if not (mpmath.isfinite(v) if isinstance(v, mpmath.mpf) else math.isfinite(v)):
            if jac < 1e-12 * max(1.0, span):
                return 0.0
            raise QuadratureError(f"integrand not finite at omega = {w!r}")
        return v * jac
    return g


def tail(fn: Callable, c: float) -> Callable:
    """Map ``fn`` on ``[c, oo)`` onto ``t`` in ``(0, 1]`` by ``w = c/t``.

    An integrand decaying like ``1/w^2`` becomes bounded, so both quadratures see a finite interval.
    ``t = 0`` (``w = oo``) contributes 0.  On mpmath numbers the working precision grows by
    ``2 log10(1/t)`` digits (the cancellation in ``log|.|`` or ``pi + arg`` of the integrand).

    Parameters
    ----------
    fn : callable
        The integrand (float or mpmath); its ``at_high_frequency`` method, if any, evaluates the float route.
    c : float or mpmath.mpf
        The start of the tail.

    Returns
    -------
    callable
        ``t -> fn(c/t) c/t^2``.
    """

    def g(t):
        if t == 0:
            return 0.0
        if isinstance(t, mpmath.mpf):  # w^2 grows like 1/t^2: keep the digits the cancellation in log|.| eats
            with mpmath.workdps(mpmath.mp.dps + 10 + int(2 * max(0, -mpmath.log10(t)))):
                w = c / t
                return +(fn(w) * c / (t * t))
        w = c / t
        value = fn.at_high_frequency(w) if hasattr(fn, "at_high_frequency") else fn(w)
        return value * c / (t * t)
    return g


def quad_mp(integrand: Callable, lo_v: float, hi_v: float, brk: list) -> tuple[float, float]:
    """``mpmath.quad`` (tanh-sinh) at 30 digits over each piece between the break frequencies, and the tail.

    Parameters
    ----------
    integrand : callable
        ``w -> f(w)`` in mpmath.
    lo_v, hi_v : float
        The range (``hi_v`` may be ``math.inf``).
    brk : list of float
        The break frequencies inside the range, increasing.

    Returns
    -------
    (float, float)
        The value and the summed error estimates.
    """
    with mpmath.workdps(_MP_DPS):
        edges = [mpmath.mpf(lo_v)] + [mpmath.mpf(b) for b in brk]
        if hi_v < math.inf:
            edges.append(mpmath.mpf(hi_v))
        val = err = mpmath.mpf(0)
        for a, b in itertools.pairwise(edges):
            v, e = mpmath.quad(smoothed(integrand, a, b), [0, 1], error=True, maxdegree=10)
            val, err = val + v, err + e
        if hi_v == math.inf:
            v, e = mpmath.quad(tail(integrand, edges[-1]), [0, 1], error=True, maxdegree=10)
            val, err = val + v, err + e
        return float(val), float(err)


def quad_scipy(integrand: Callable, f: sp.Basic, lo_v: float, hi_v: float, brk: list,
               tol: float) -> tuple[float, float]:
    """``scipy.integrate.quad`` (QUADPACK) over each piece between the break frequencies, and the tail.

    Parameters
    ----------
    integrand : callable
        ``w -> f(w)`` in float64.
    f : sympy expression
        The integrand as written (for the messages).
    lo_v, hi_v : float
        The range (``hi_v`` may be ``math.inf``).
    brk : list of float
        The break frequencies inside the range, increasing.
    tol : float
        The absolute tolerance of the whole integral (a tenth of it is asked of each piece).

    Returns
    -------
    (float, float)
        The value and the summed error estimates.

    Raises
    ------
    QuadratureError
        A piece did not converge (QUADPACK's warning).
    """
    import scipy.integrate as si

    finite_hi = hi_v if hi_v < math.inf else 10 * max([lo_v, 1.0] + brk)
    edges = [lo_v] + brk + [finite_hi]
    val = err = 0.0
    pieces = list(itertools.pairwise(edges))
    if hi_v == math.inf:
        pieces.append((finite_hi, math.inf))
    with warnings.catch_warnings():
        warnings.simplefilter("error", si.IntegrationWarning)
        for a, b in pieces:
            fn = tail(integrand, a) if b == math.inf else smoothed(integrand, a, b)
            ta, tb = 0.0, 1.0
            try:
                v, e = si.quad(fn, ta, tb, limit=400, epsabs=tol / 10, epsrel=1e-10)
            except si.IntegrationWarning as exc:
                raise QuadratureError(f"quadrature of {format_value(f)} on [{a:.6g}, {b:.6g}] did not converge "
                                      f"({str(exc).splitlines()[0]})", integrand=f) from None
            val, err = val + v, err + e
    return val, err
