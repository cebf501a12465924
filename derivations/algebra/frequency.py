"""Algebraic frequency-response analysis of rational transfer functions.

For ``G(s) = N(s)/D(s)`` with real coefficients, ``|G(j w)|^2 = A(x)/B(x)`` with
``x = w^2`` and real polynomials ``A``, ``B`` (:func:`magnitude_polynomials`).
Statements such as "``|R_d2(jw)| > |P(jw)|`` above 1 Hz" or "``|Gamma|`` crosses 1
near 4 Hz" then reduce to the real roots of polynomials in ``x``: exactly with
rational coefficients, at 80 digits otherwise (:mod:`.roots`).

:attr:`Analysis.exact` says which route was taken.  Frequencies are in rad/s
here; the forms convert to Hz where the text speaks in Hz.
"""

from __future__ import annotations

import functools
import itertools
from dataclasses import dataclass

import mpmath
import sympy as sp

from hapticsym.derivations.algebra.rational import as_exact, cancel, polynomials
from hapticsym.derivations.algebra.roots import DPS, X, even_odd, is_rational_poly, positive_roots, to_mpf
from hapticsym.derivations.errors import DerivationError, InvalidValue, NoGainCrossover, format_value
from hapticsym.derivations.symbols import s

__all__ = [
    "Analysis", "magnitude_polynomials", "analyze", "level_set", "crossings", "extremum", "phase_margin",
    "zeros_at_origin", "HZ",
]

HZ = 2 * sp.pi


def magnitude_polynomials(G: sp.Basic, var: sp.Symbol = s) -> tuple[sp.Poly, sp.Poly]:
    """Compute ``(A, B)`` with ``|G(j w)|^2 = A(w^2)/B(w^2)``, polynomials in ``x = w^2``.

    Parameters
    ----------
    G : sympy expression
        A rational function of ``var`` with real constant coefficients (floats are made exact).
    var : Symbol
        The Laplace variable (default ``s``).

    Returns
    -------
    (Poly, Poly)
        ``A = E_N^2 + x O_N^2`` and ``B = E_D^2 + x O_D^2`` from the even and odd parts of the
        numerator and denominator (:func:`~hapticsym.derivations.algebra.roots.even_odd`).

    Raises
    ------
    DerivationError
        If ``G`` is not a rational function of ``var`` with real coefficients.
    """
    pn, pd = polynomials(G, var)
    for c in pn.coeffs() + pd.coeffs():
        if c.free_symbols or c.is_real is False:
            raise DerivationError(f"{format_value(G)} has a coefficient {format_value(c)} that is not a real constant",
                                  transfer_function=G, coefficient=c)
    en, on = even_odd(pn)
    ed, od = even_odd(pd)
    A = sp.Poly(sp.expand(en**2 + X * on**2), X)
    B = sp.Poly(sp.expand(ed**2 + X * od**2), X)
    return A, B


@dataclass(frozen=True)
class Analysis:
    """``|G(j w)|^2 = A/B`` and the route (exact isolation or 80-digit roots) used.

    Made by :func:`analyze`.

    Attributes
    ----------
    G : sympy expression
        The transfer function.
    A, B : Poly
        The magnitude polynomials in ``x = w^2`` (:func:`magnitude_polynomials`).
    exact : bool
        True when ``A`` and ``B`` have rational coefficients (roots certified exactly).
    """

    G: sp.Basic
    A: sp.Poly
    B: sp.Poly
    exact: bool

    @functools.cached_property
    def _mp_coeffs(self) -> tuple[list, list]:
        with mpmath.workdps(DPS):
            return ([to_mpf(c) for c in self.A.all_coeffs()], [to_mpf(c) for c in self.B.all_coeffs()])

    def magnitude(self, w) -> mpmath.mpf:
        """``|G(j w)|`` at ``w`` (rad/s), at 80 digits.

        Parameters
        ----------
        w : number or mpmath.mpf
            The frequency (rad/s).

        Returns
        -------
        mpmath.mpf
            ``sqrt(A(w^2) / B(w^2))``.
        """
        a_c, b_c = self._mp_coeffs
        with mpmath.workdps(DPS):
            x = mpmath.mpf(w) ** 2
            return mpmath.sqrt(mpmath.polyval(a_c, x) / mpmath.polyval(b_c, x))


def analyze(G: sp.Basic) -> Analysis:
    """Prepare ``G`` for frequency-domain statements (cached per expression).

    Parameters
    ----------
    G : sympy expression
        A rational function of ``s`` with real constant coefficients.

    Returns
    -------
    Analysis
        Its magnitude polynomials and whether their roots are decided exactly.

    Raises
    ------
    DerivationError
        If ``G`` is not rational in ``s`` with real constant coefficients.

    Examples
    --------
    >>> an = analyze(1 / (s + 1))
    >>> an.A.as_expr(), an.B.as_expr(), an.exact
    (1, x + 1, True)
    >>> float(an.magnitude(1)) == 2 ** -0.5
    True
    """
    return _analyze(sp.sympify(G))


@functools.lru_cache(maxsize=256)
def _analyze(G: sp.Basic) -> Analysis:
    A, B = magnitude_polynomials(G)
    return Analysis(G, A, B, is_rational_poly(A) and is_rational_poly(B))


def _sign_changes(poly: sp.Poly, lo, hi) -> tuple[list, bool]:
    rts, exact = positive_roots(poly)
    lo2, hi2 = mpmath.mpf(lo) ** 2, (mpmath.inf if hi is None or hi == mpmath.inf else mpmath.mpf(hi) ** 2)
    return [mpmath.sqrt(r) for r in rts if lo2 < r < hi2], exact


def level_set(an: Analysis, rel: str, level, lo=0, hi=None) -> tuple[list, bool]:
    """Intervals of ``[lo, hi]`` (rad/s) where ``|G(j w)| rel level``.

    Parameters
    ----------
    an : Analysis
        ``G`` prepared by :func:`analyze`.
    rel : {"<", ">"}
        The strict relation between ``|G(j w)|`` and ``level``.
    level : number or sympy expression
        The level (a real constant).
    lo : number
        The lower end of the range (rad/s).
    hi : number or None
        The upper end (rad/s); None for no end.

    Returns
    -------
    (intervals, exact)
        ``intervals`` is a list of ``(w_start, w_end)`` (``mpmath.inf`` for no end); ``exact`` says
        whether the cut frequencies are certified (rational ``G`` and level).

    Raises
    ------
    InvalidValue
        If ``rel`` is not ``"<"`` or ``">"``.

    Examples
    --------
    >>> ivs, exact = level_set(analyze(1 / (s + 1)), ">", sp.Rational(1, 2))   # |G| > 1/2 below sqrt(3)
    >>> [(float(a), float(b)) for a, b in ivs] == [(0.0, 3 ** 0.5)], exact
    (True, True)
    """
    if rel not in ("<", ">"):
        raise InvalidValue(f"rel must be '<' or '>', got {rel!r}")
    lev2 = sp.nsimplify(sp.sympify(level)) ** 2
    Q = an.A - an.B * lev2
    cuts, exact = _sign_changes(Q, lo, hi)
    exact = exact and an.exact and sp.sympify(level).is_Rational
    with mpmath.workdps(DPS):
        edges = [mpmath.mpf(lo)] + cuts + [mpmath.inf if hi is None else mpmath.mpf(hi)]
        out = []
        for a, bnd in itertools.pairwise(edges):
            mid = (a + bnd) / 2 if bnd != mpmath.inf else (a + 1) * 2
            m = an.magnitude(mid)
            ok = m < mpmath.mpf(sp.N(level, DPS)) if rel == "<" else m > mpmath.mpf(sp.N(level, DPS))
            if ok:
                if out and out[-1][1] == a:
                    out[-1] = (out[-1][0], bnd)
                else:
                    out.append((a, bnd))
        return out, exact


def crossings(an: Analysis, level, lo=0, hi=None) -> tuple[list, bool]:
    """Frequencies (rad/s) in ``(lo, hi)`` where ``|G(j w)|`` equals ``level`` (sign changes only).

    Parameters
    ----------
    an : Analysis
        ``G`` prepared by :func:`analyze`.
    level : number or sympy expression
        The level; a non-positive level is never crossed.
    lo : number
        The lower end of the range (rad/s).
    hi : number or None
        The upper end (rad/s); None for no end.

    Returns
    -------
    (list of mpf, bool)
        The crossing frequencies, increasing (a touch without sign change of ``|G|^2 - level^2``
        is not a crossing), and whether they are certified exactly.

    Examples
    --------
    >>> ws, exact = crossings(analyze(2 / (s + 1)), 1)
    >>> [float(w) for w in ws] == [3 ** 0.5], exact
    (True, True)
    """
    lev = sp.nsimplify(sp.sympify(level))
    if lev.is_extended_real and lev <= 0:  # a magnitude never crosses a non-positive level
        return [], True
    lev2 = lev**2
    Q = an.A - an.B * lev2
    return _sign_changes(Q, lo, hi)


def extremum(an: Analysis, kind: str, lo, hi) -> tuple[mpmath.mpf, bool]:
    """Frequency (rad/s) of the minimum or maximum of ``|G(j w)|`` on ``[lo, hi]`` (critical points and ends).

    Parameters
    ----------
    an : Analysis
        ``G`` prepared by :func:`analyze`.
    kind : {"min", "max"}
        Which extremum.
    lo, hi : number
        The closed range (rad/s); ``w = 0`` is left out of the candidates.

    Returns
    -------
    (mpmath.mpf, bool)
        The frequency of the extremum (among the ends and the critical points of ``A/B``) and
        whether the critical points are certified exactly.

    Raises
    ------
    InvalidValue
        If ``kind`` is not ``"min"`` or ``"max"``.

    Examples
    --------
    >>> w, exact = extremum(analyze(s / (s**2 + s + 1)), "max", sp.Rational(1, 10), 10)
    >>> float(w), exact
    (1.0, True)
    """
    if kind not in ("min", "max"):
        raise InvalidValue(f"kind must be 'min' or 'max', got {kind!r}")
    dQ = an.A.diff(X) * an.B - an.A * an.B.diff(X)
    cands, exact = _sign_changes(dQ, lo, hi) if not dQ.is_zero else ([], True)
    with mpmath.workdps(DPS):
        pts = [mpmath.mpf(lo), mpmath.mpf(hi)] + cands
        vals = [(an.magnitude(w), w) for w in pts if w > 0]
        best = min(vals) if kind == "min" else max(vals)
        return best[1], exact and an.exact


def phase_margin(L: sp.Basic) -> tuple[mpmath.mpf, mpmath.mpf, bool]:
    """Phase margin (degrees) and gain crossover (rad/s) of the loop ``L`` (negative feedback ``1 + L``).

    With several crossovers the smallest margin is returned.

    Parameters
    ----------
    L : sympy expression
        The loop transfer function, rational in ``s`` with real constant coefficients.

    Returns
    -------
    (mpmath.mpf, mpmath.mpf, bool)
        The phase margin in degrees (in ``[-180, 180)``), the gain crossover frequency (rad/s) and
        whether the crossover frequencies are certified exactly.

    Raises
    ------
    NoGainCrossover
        If ``|L(j w)|`` never crosses 1 (a ``DerivationError``).
    """
    an = analyze(L)
    ws, exact = crossings(an, 1)
    if not ws:
        raise NoGainCrossover(f"|L(jw)| never crosses 1 for L = {format_value(L)}", loop=L)
    f = sp.lambdify(s, as_exact(sp.sympify(L)), modules="mpmath")
    best = None
    with mpmath.workdps(DPS):
        for w in ws:
            ph = mpmath.arg(f(mpmath.mpc(0, w)))  # (-pi, pi]
            pm = 180 + mpmath.degrees(ph)
            pm = (pm + 180) % 360 - 180
            if best is None or pm < best[0]:
                best = (pm, w)
    return best[0], best[1], exact


def zeros_at_origin(G: sp.Basic, var: sp.Symbol = s) -> int:
    """Multiplicity of ``s = 0`` as a zero of ``G`` (negative for a pole), exactly.

    Parameters
    ----------
    G : sympy expression
        A rational function of ``var`` (floats are made exact).
    var : Symbol
        The Laplace variable (default ``s``).

    Returns
    -------
    int
        The order of the zero at the origin (0 when ``G(0)`` is finite and nonzero).

    Examples
    --------
    >>> zeros_at_origin(s**2 / (s + 1)), zeros_at_origin(1 / (s * (s + 1)))
    (2, -1)
    """
    num, den = sp.fraction(cancel(as_exact(sp.sympify(G)), together=True))

    def order(p: sp.Basic) -> int:
        poly = sp.Poly(p, var)
        return min(m[0] for m in poly.monoms())

    return order(num) - order(den)
