"""Step responses of rational transfer functions by partial fractions, poles at 50 digits.

``Y(s) = G(s)/s = sum_p sum_k A_{p,k}/(s - p)^k`` gives the unit-step response
``y(t) = sum A_{p,k} t^(k-1) e^(p t)/(k-1)!``: multiplicities come from the exact
square-free decomposition of the denominator, poles from ``mpmath.polyroots`` and the
coefficients from Taylor expansions at the poles, all at 50 digits.  The numeric
route of the checks simulates the same systems with python-control instead.
"""

from __future__ import annotations

import functools
import math

import mpmath
import numpy as np
import sympy as sp

from hapticsym.derivations.algebra.flint_backend import flint_complex_roots
from hapticsym.derivations.algebra.rational import polynomials
from hapticsym.derivations.errors import DerivationError, format_value
from hapticsym.derivations.symbols import s

__all__ = ["step_response", "deviation", "step_cases", "step_deviations"]

_DPS = 50


def step_response(G: sp.Basic, times) -> list:
    """Unit-step response of ``G`` at ``times`` (seconds), as mpf values.

    ``Y(s) = G(s)/s`` is expanded in partial fractions: the denominator's exact
    square-free decomposition gives each pole's multiplicity ``m`` (the cancellation
    coupler's ``H12 H21`` repeats the filter's poles), the poles of each factor are
    found at 50 digits, and the coefficients ``A_k`` of ``A_k/(s - p)^k`` are the
    Taylor coefficients at ``p`` of ``(s - p)^m Y(s)``, so that
    ``y(t) = sum A_k t^(k-1) e^(p t)/(k-1)!``.

    Parameters
    ----------
    G : sympy expression
        A proper rational function of ``s`` with real constant coefficients and no pole at ``s = 0``.
    times : iterable of number
        The times (seconds).

    Returns
    -------
    list of mpmath.mpf
        ``y(t)`` at each time, at 50 digits.

    Raises
    ------
    DerivationError
        If ``G`` is improper, not rational in ``s``, or has a pole at the origin.
    """
    pn, pd = _poly_pair(G)
    with mpmath.workdps(_DPS):
        terms = _terms(pn, pd)
        out = []
        for t in times:
            tt = mpmath.mpf(t)
            y = mpmath.fsum(a * tt**k / mpmath.factorial(k) * mpmath.exp(p * tt)
                            for p, coeffs in terms for k, a in enumerate(coeffs))
            out.append(mpmath.re(y))
        return out


def _poly_pair(G: sp.Basic) -> tuple[sp.Poly, sp.Poly]:
    pn, pd = polynomials(G, s)
    if pn.degree() > pd.degree():
        raise DerivationError(f"{format_value(G)} is improper: no step response", transfer_function=G)
    if pd.eval(0) == 0:
        raise DerivationError(f"{format_value(G)} has a pole at the origin: its step response has no final value",
                              transfer_function=G)
    return pn, pd


def _terms(pn: sp.Poly, pd: sp.Poly) -> list:
    """Poles of ``Y = N/(s D)`` and their partial-fraction coefficients ``[A_1, ..., A_m]``, at 50 digits."""
    py = pd * sp.Poly(s, s)
    nc, yc = [_mp(c) for c in pn.all_coeffs()], [_mp(c) for c in py.all_coeffs()]
    terms = []
    for factor, mult in py.sqf_list()[1]:
        terms.extend((p, _laurent_coefficients(nc, yc, p, mult)) for p in _poles(factor))
    return terms


def _poles(factor: sp.Poly) -> list:
    """The roots of a square-free factor at 50 digits: Arb's certified balls, else ``mpmath.polyroots``."""
    fc = [_mp(c) for c in factor.all_coeffs()]
    if factor.degree() == 1 and fc[1] == 0:
        return [mpmath.mpc(0)]
    if all(c.is_Rational for c in factor.all_coeffs()):
        roots = flint_complex_roots(factor, _DPS + 10)
        if roots is not None:
            return roots
    return [mpmath.mpc(r) for r in mpmath.polyroots(fc, maxsteps=500, extraprec=3 * _DPS)]


def _fast_response(G: sp.Basic, t: np.ndarray) -> tuple[np.ndarray, float]:
    """Step response on the grid ``t`` from the 50-digit poles and coefficients, summed in double precision.

    Returns the response and a bound on its rounding error (16 ulps of the sum of the terms' moduli).
    """
    pn, pd = _poly_pair(G)
    with mpmath.workdps(_DPS):
        terms = _terms(pn, pd)
    y = np.zeros_like(t, dtype=complex)
    mod = np.zeros_like(t)
    for p, coeffs in terms:
        e = np.exp(complex(p) * t)
        for k, a in enumerate(coeffs):
            term = complex(a) * t**k / math.factorial(k) * e
            y += term
            mod += np.abs(term)
    return y.real, float(16 * np.finfo(float).eps * mod.max())


def _mp(c: sp.Basic) -> mpmath.mpf:
    return mpmath.mpf(c.p) / c.q if c.is_Rational else mpmath.mpf(sp.N(c, _DPS))


def _taylor(coeffs: list, p, order: int) -> list:
    """Taylor coefficients at ``p`` (orders ``0..order-1``) of the polynomial ``coeffs`` (highest first)."""
    c = list(coeffs)
    out = []
    for _ in range(order):
        # synthetic division by (s - p): remainder is the value, quotient the next polynomial
        acc, quo = mpmath.mpc(0), []
        for a in c:
            acc = acc * p + a
            quo.append(acc)
        out.append(quo.pop() if quo else mpmath.mpc(0))
        c = quo
    return out


def _laurent_coefficients(nc: list, dc: list, p, m: int) -> list:
    """``[A_1, ..., A_m]`` of ``N/D = sum A_k/(s - p)^k + (terms regular at p)`` for a pole of order ``m``."""
    # D = (s - p)^m D_r: D's Taylor coefficients at p start at order m, and those of D_r are the same shifted
    d = _taylor(dc, p, 2 * m)[m:]
    n = _taylor(nc, p, m)
    phi: list = []  # Taylor coefficients of N/D_r at p, by power-series division
    for j in range(m):
        acc = n[j] - mpmath.fsum(phi[i] * d[j - i] for i in range(j))
        phi.append(acc / d[0])
    # A_k = phi_{m-k}
    return [phi[m - k] for k in range(1, m + 1)]


@functools.lru_cache(maxsize=128)
def deviation(G1: sp.Basic, G2: sp.Basic, horizon, points: int = 3001) -> mpmath.mpf:
    """``max_t |y_1(t) - y_2(t)| / |G2(0)|`` over ``points`` equally spaced times in ``[0, horizon]``.

    Poles and partial-fraction coefficients are computed at 50 digits; the responses are
    summed in double precision when the rounding bound of the sum is below 1e-12 of the
    final value, and at 50 digits otherwise.  Cached: the recipe and the exact checker
    compare the same responses.

    Parameters
    ----------
    G1, G2 : sympy expression
        Proper rational functions of ``s`` without a pole at the origin; ``G2`` is the reference
        (its final value ``G2(0)`` normalizes).
    horizon : number or sympy number
        The end of the time range (seconds).
    points : int
        Number of equally spaced times, both ends included.

    Returns
    -------
    mpmath.mpf
        The largest relative deviation of the unit-step responses.

    Raises
    ------
    DerivationError
        If ``G1`` or ``G2`` is improper, not rational in ``s``, or has a pole at the origin.

    Examples
    --------
    >>> s = sp.Symbol("s")
    >>> float(deviation(1 / (s + 1), 1 / (s + 1), 3))
    0.0
    >>> round(float(deviation(2 / (s + 2), 1 / (s + 1), 5, 501)), 4)     # max of e^-t - e^-2t at t = ln 2
    0.25
    """
    ts = np.linspace(0.0, float(sp.N(horizon)), points)
    (y1, e1), (y2, e2) = _fast_response(G1, ts), _fast_response(G2, ts)
    pn, pd = _poly_pair(G2)
    with mpmath.workdps(_DPS):
        fin = abs(_mp(pn.eval(0)) / _mp(pd.eval(0)))
        if (e1 + e2) < 1e-12 * float(fin):
            return mpmath.mpf(float(np.max(np.abs(y1 - y2)))) / fin
        tm = [mpmath.mpf(horizon) * k / (points - 1) for k in range(points)]
        m1, m2 = step_response(G1, tm), step_response(G2, tm)
        return max(abs(a - b) for a, b in zip(m1, m2)) / fin


def step_cases(form, model) -> tuple[tuple, tuple | None]:
    """Resolve the transfer functions of a :class:`~hapticsym.derivations.statements.forms.StepClaim` in ``model``.

    Parameters
    ----------
    form : StepClaim
        The claim; each case of ``form.first`` (and of ``form.second`` when it is a pair) is
        ``(quantity, given)``.
    model : Context
        The model (:class:`~hapticsym.derivations.models.context.Context`) the quantities belong to.

    Returns
    -------
    (tuple, tuple or None)
        ``((G1, G2), (G3, G4))`` in the primitives of the model, or ``((G1, G2), None)`` when the
        second side is a number.
    """
    def tf(case):
        q, given = case
        return model.to_primitives(q, dict(given))

    first = tuple(tf(c) for c in form.first)
    second = tuple(tf(c) for c in form.second) if isinstance(form.second, tuple) else None
    return first, second


def step_deviations(form, model) -> tuple[mpmath.mpf, mpmath.mpf]:
    """Evaluate both sides of a :class:`~hapticsym.derivations.statements.forms.StepClaim`: ``(d1, d2)``.

    Parameters
    ----------
    form : StepClaim
        The claim (its cases, ``horizon``, and the second side: a pair of cases or a number).
    model : Context
        The model the quantities belong to.

    Returns
    -------
    (mpmath.mpf, mpmath.mpf)
        ``d1`` is the :func:`deviation` of the first pair of step responses over ``[0, horizon]``,
        ``d2`` that of the second pair (or the stated number at 50 digits).

    Raises
    ------
    DerivationError
        If a transfer function has no step response with a final value.
    """
    try:
        return _step_deviations(form, model)
    except TypeError:  # an unhashable form (a mutant with a list inside): not cached
        return _step_deviations.__wrapped__(form, model)


@functools.lru_cache(maxsize=128)
def _step_deviations(form, model) -> tuple[mpmath.mpf, mpmath.mpf]:
    """:func:`step_deviations`, cached: the recipe derives the claim, the exact checker decides the same form."""
    first, second = step_cases(form, model)
    d1 = deviation(*first, form.horizon)
    if second is not None:
        return d1, deviation(*second, form.horizon)
    with mpmath.workdps(_DPS):
        return d1, mpmath.mpf(sp.N(form.second, _DPS))
