"""Numeric route for frequency-response claims: dense sampling in numpy, refined with scipy.

Independent of :mod:`hapticsym.derivations.algebra.frequency` (which isolates polynomial
roots): here ``|G(j w)|`` is sampled on a logarithmic grid of 200,001 points,
level crossings and extrema are located on the grid and refined with
``scipy.optimize.brentq`` / ``minimize_scalar``, and phase margins come from
python-control's ``margin``.  Both routes feed the same claim semantics
(:func:`hapticsym.derivations.statements.measures.decide_frequency_claim`).
"""

from __future__ import annotations

import itertools
import math

import numpy as np
import sympy as sp

from hapticsym.derivations.algebra.rational import as_exact
from hapticsym.derivations.errors import CheckError
from hapticsym.derivations.symbols import s

__all__ = ["NumericBackend"]

_W_LO, _W_HI, _N = 2 * math.pi * 1e-4, 2 * math.pi * 1e5, 200_001


class NumericBackend:
    """Frequency measurements of a rational ``G(s)`` by sampling (float64).

    A :class:`~hapticsym.derivations.algebra.measurement.MeasurementBackend`: ``|G(jw)|`` is sampled once,
    at construction, on a logarithmic grid of 200,001 points from ``2 pi 1e-4`` to ``2 pi 1e5`` rad/s.

    Parameters
    ----------
    G : sympy.Basic
        A rational function of ``s`` with numeric coefficients.

    Raises
    ------
    CheckError
        If ``G`` is not such a function.
    """

    def __init__(self, G: sp.Basic) -> None:
        self.G = as_exact(sp.sympify(G))
        num, den = sp.fraction(sp.cancel(sp.together(self.G)))
        try:
            self.num = np.array([complex(sp.N(c)) for c in sp.Poly(num, s).all_coeffs()])
            self.den = np.array([complex(sp.N(c)) for c in sp.Poly(den, s).all_coeffs()])
        except (sp.PolynomialError, TypeError) as exc:
            raise CheckError(f"{G} is not a rational function of s with numeric coefficients: {exc}") from None
        self.w = np.logspace(math.log10(_W_LO), math.log10(_W_HI), _N)
        self.m = self._mag(self.w)

    def _mag(self, w):
        x = 1j * np.asarray(w, dtype=float)
        return np.abs(np.polyval(self.num, x) / np.polyval(self.den, x))

    def magnitude(self, w) -> float:
        """``|G(jw)|`` in float64.

        Parameters
        ----------
        w : float
            The frequency (rad/s).

        Returns
        -------
        float
            The magnitude of ``G`` at ``s = jw``.
        """
        return float(self._mag(float(w)))

    def _edges(self, f, lo, hi) -> list:
        """Sign changes of ``f(w)`` (sampled) in (lo, hi), refined by brentq."""
        from scipy.optimize import brentq

        w = self.w
        mask = (w > lo) & (w < (hi if hi is not None else np.inf))
        ww = w[mask]
        vals = f(ww)
        idx = np.nonzero(np.diff(np.sign(vals)))[0]
        out = []
        for i in idx:
            a, b = ww[i], ww[i + 1]
            try:
                out.append(brentq(f, a, b, xtol=1e-14 * b, rtol=1e-14))
            except ValueError:
                out.append(0.5 * (a + b))
        return out

    def level_set(self, rel: str, level, lo, hi) -> list:
        """The intervals of ``[lo, hi]`` where ``|G(jw)| rel level``, from the grid.

        The crossings of ``level`` on the grid (refined by ``brentq``) cut ``[lo, hi]``; each piece is kept
        when ``|G|`` at its geometric midpoint satisfies the relation, and adjacent pieces are merged.

        Parameters
        ----------
        rel : str
            ``"<"`` or ``">"``.
        level : number or sympy.Basic
            The level, evaluated to a float; a non-positive level is never above ``|G|``.
        lo : float
            The lower end (rad/s).
        hi : float or None
            The upper end (rad/s), ``None`` for infinity.

        Returns
        -------
        list of (float, float)
            Disjoint intervals in increasing order (the last end may be ``inf``).
        """
        lev = float(sp.N(level))
        if lev <= 0:  # a magnitude is never below a non-positive level, and always above it
            return [] if rel == "<" else [(lo, float("inf") if hi is None else hi)]

        def f(w):
            return np.log(self._mag(w) / lev)

        cuts = self._edges(f, lo, hi)
        top = float("inf") if hi is None else hi
        edges = [lo, *cuts, top]
        out = []
        for a, b in itertools.pairwise(edges):
            mid = math.sqrt(max(a, _W_LO) * (b if b != float("inf") else _W_HI))
            g = self.magnitude(mid)
            if (g < lev) if rel == "<" else (g > lev):
                if out and out[-1][1] == a:
                    out[-1] = (out[-1][0], b)
                else:
                    out.append((a, b))
        return out

    def crossings(self, level, lo, hi) -> list:
        """The frequencies in ``(lo, hi)`` where ``|G(jw)|`` crosses ``level``.

        Sign changes of ``log(|G| / level)`` on the grid, refined by ``brentq``.

        Parameters
        ----------
        level : number or sympy.Basic
            The level, evaluated to a float; a non-positive level is never crossed.
        lo : float
            The lower end (rad/s).
        hi : float or None
            The upper end (rad/s), ``None`` for infinity.

        Returns
        -------
        list of float
            The crossing frequencies (rad/s), increasing.
        """
        lev = float(sp.N(level))
        if lev <= 0:  # a magnitude never crosses a non-positive level
            return []
        return self._edges(lambda w: np.log(self._mag(w) / lev), lo, hi)

    def extremum(self, kind: str, lo, hi) -> float:
        """Where ``|G(jw)|`` is smallest (``kind = "min"``) or largest (``"max"``) on ``[lo, hi]``.

        The best of 100,001 logarithmically spaced samples, refined by a bounded ``minimize_scalar``
        between its neighbours.

        Parameters
        ----------
        kind : str
            ``"min"`` or ``"max"``.
        lo : float
            The lower end (rad/s), positive.
        hi : float
            The upper end (rad/s), finite.

        Returns
        -------
        float
            The frequency (rad/s).
        """
        from scipy.optimize import minimize_scalar

        ww = np.logspace(math.log10(lo), math.log10(hi), 100_001)
        mm = self._mag(ww)
        i = int(np.argmin(mm) if kind == "min" else np.argmax(mm))
        a, b = ww[max(i - 1, 0)], ww[min(i + 1, len(ww) - 1)]
        sign = 1 if kind == "min" else -1
        res = minimize_scalar(lambda w: sign * self.magnitude(w), bounds=(a, b), method="bounded",
                              options={"xatol": 1e-12 * b})
        return float(res.x)

    def stable(self) -> tuple[bool, str]:
        """Whether ``G`` has all its poles in the open left half plane, by numpy roots.

        Every real part of a root of the denominator must lie below ``-1e-9`` times ``1 + max |pole|``.

        Returns
        -------
        (bool, str)
            The decision and the largest real part found.
        """
        poles = np.roots(self.den) if len(self.den) > 1 else np.array([])
        scale = 1 + (np.max(np.abs(poles)) if poles.size else 0)
        ok = bool(np.all(poles.real < -1e-9 * scale))
        worst = float(np.max(poles.real)) if poles.size else float("-inf")
        return ok, f"numpy roots: largest real part {worst:.6g}"

    def passive(self) -> tuple[bool, str]:
        """Whether ``H = s G`` is positive real (the passivity of (2.18)), by numpy roots and a dense sweep.

        The conditions one by one: poles of ``H`` in the closed LHP; poles on the jw axis simple with a
        real positive residue; at infinity at most a simple pole with a positive coefficient;
        ``Re H(jw) >= 0`` on the 200,001-point grid.

        Returns
        -------
        (bool, str)
            The decision and the condition that decided it (or the minimum of ``Re H(jw)`` on the grid).
        """
        num = np.trim_zeros(np.polymul(self.num, [1, 0]), "f")
        den = np.trim_zeros(self.den, "f")
        while len(num) > 1 and len(den) > 1 and abs(num[-1]) <= 1e-14 * np.max(np.abs(num)) \
                and abs(den[-1]) <= 1e-14 * np.max(np.abs(den)):  # the factor s of H cancels a pole at 0
            num, den = num[:-1], den[:-1]
        poles = np.roots(den) if len(den) > 1 else np.array([])
        scale = 1 + (np.max(np.abs(poles)) if poles.size else 0)
        if np.any(poles.real > 1e-9 * scale):
            return False, "numpy roots: a pole of sG in the ORHP"
        axis = poles[np.abs(poles.real) <= 1e-9 * scale]
        dden = np.polyder(den)
        for p in axis:
            if np.sum(np.abs(poles - p) <= 1e-6 * scale) > 1:
                return False, f"numpy roots: a repeated pole of sG on the jw axis at {p:.6g}"
            res = np.polyval(num, p) / np.polyval(dden, p)
            if res.real <= 0 or abs(res.imag) > 1e-6 * max(1.0, abs(res)):
                return False, f"a pole of sG on the jw axis at {p:.6g} with residue {res:.6g} (not real positive)"
        excess = (len(num) - 1) - (len(den) - 1)
        if excess > 1:
            return False, f"sG grows like s^{excess} at infinity"
        if excess == 1:
            lead = num[0] / den[0]
            if lead.real <= 0 or abs(lead.imag) > 1e-9 * abs(lead):
                return False, f"sG ~ ({lead:.6g}) s at infinity: the coefficient is not positive"
        jw = 1j * self.w
        with np.errstate(all="ignore"):
            h = np.polyval(num, jw) / np.polyval(den, jw)
            re = np.real(h)
        fin = np.isfinite(re)
        tol = 1e-9 * np.max(np.abs(h[fin]))
        i = int(np.argmin(np.where(fin, re, np.inf)))
        ok = bool(re[i] >= -tol)
        return ok, f"sweep: min Re[jw G(jw)] = {re[i]:.6g} at {self.w[i]:.6g} rad/s"

    def phase_margin(self) -> tuple[float, float]:
        """The phase margin of the loop ``G``, by python-control's ``margin``.

        Returns
        -------
        (float, float) or (None, None)
            The margin in degrees and the gain crossover in rad/s; ``(None, None)`` when ``|G(jw)|``
            never crosses 1.
        """
        import control

        L = control.tf(self.num.real.tolist(), self.den.real.tolist())
        _gm, pm, _wg, wc = control.margin(L)
        if not np.isfinite(pm):  # python-control: no gain crossover
            return None, None
        return float(pm), float(wc)

    def zeros_at_origin(self) -> int:
        """The number of zeros of ``G`` at ``s = 0`` (negative for poles), from the low-frequency slope.

        The slope of ``|G|`` in dB/decade between ``1e-7`` and ``1e-6`` rad/s, divided by 20 and rounded.

        Returns
        -------
        int
            The order of the zero at the origin (negative: the order of the pole).
        """
        w1, w2 = 1e-7, 1e-6
        return round(math.log10(self.magnitude(w2) / self.magnitude(w1)))
