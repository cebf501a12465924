"""Frequency-claim measures: what a :class:`~hapticsym.derivations.statements.forms.FrequencyClaim` measures,
and its decision on a measurement backend.

:func:`decide_frequency_claim` gives one semantics to every route: the algebraic backend
(:class:`~hapticsym.derivations.algebra.measurement.AlgebraicBackend`, exact or 80-digit) and the sampling
backend of :mod:`hapticsym.checks`.
"""

from __future__ import annotations

import mpmath
import sympy as sp

from hapticsym.derivations.algebra.measurement import AlgebraicBackend
from hapticsym.derivations.errors import DerivationError

__all__ = ["decide_frequency_claim", "measure_claim"]


def _hz(w) -> float:
    return float(w / (2 * mpmath.pi)) if w != mpmath.inf else float("inf")


def _interval_text(iv: list) -> str:
    return ", ".join(f"[{_hz(a):.4g}, {_hz(b):.4g}] Hz" for a, b in iv) or "nowhere"


def _bandwidth(backend, level) -> float:
    """Largest w with |G| < level on (0, w] (rad/s); 0 if |G| >= level at low frequency."""
    ivs = backend.level_set("<", level, 0, None)
    for a, bnd in ivs:
        if float(a) == 0:
            return float("inf") if bnd == mpmath.inf or bnd == float("inf") else float(bnd)
    return 0.0


def decide_frequency_claim(form, backend, other=None) -> tuple[bool, str, object]:
    """Decide a :class:`~hapticsym.derivations.statements.forms.FrequencyClaim` with a measurement backend.

    The same semantics serve the algebraic backend (here) and the numeric one
    (in :mod:`hapticsym.checks`), so the two routes differ only in how they measure.

    Returns
    -------
    (holds, detail, measured)
        ``measured`` is the number (Hz, degrees, count) or the intervals (rad/s) found.
    """
    two_pi = 2 * mpmath.pi
    lo_hz, hi_hz = form.band
    tol = float(sp.N(form.tolerance))
    lo = 0 if lo_hz in (None, 0) else float(sp.N(lo_hz)) * float(two_pi)
    hi = None if hi_hz is None else float(sp.N(hi_hz)) * float(two_pi)
    m = form.measure
    val = form.value
    if m in ("band", "exists"):
        level = sp.sympify(val)
        if form.relation == "approx":
            sets = [backend.level_set(">", level / 2, 0, None), backend.level_set("<", 2 * level, 0, None)]
        else:
            sets = [backend.level_set(form.relation, level, 0, None)]
        if m == "band":
            a = lo + (tol * float(two_pi) if lo > 0 else 0)
            bnd = (hi - tol * float(two_pi)) if hi is not None else float("inf")
            if a >= bnd:  # the rounding of the edges leaves only the middle of the band
                a = bnd = (lo + hi) / 2 if hi is not None else a
            ok = all(any(x <= a and (y == mpmath.inf or y >= bnd) for x, y in ivs) for ivs in sets)
            return ok, f"|G| {form.relation} {level} on {_interval_text(sets[0])}" + (
                f" and {_interval_text(sets[1])}" if len(sets) > 1 else ""), sets[0]
        a = max(0.0, lo - tol * float(two_pi))
        bnd = (hi + tol * float(two_pi)) if hi is not None else float("inf")
        if len(sets) == 1:
            ok = any(x < bnd and (y == mpmath.inf or y > a) for x, y in sets[0])
        else:
            ok = any(max(x1, x2) < min(bnd, y1, y2) and min(y1, y2) > max(a, x1, x2)
                     for x1, y1 in sets[0] for x2, y2 in sets[1])
        return ok, f"|G| {form.relation} {level} on {_interval_text(sets[0])}", sets[0]
    if m == "at":
        w0 = float(sp.N(lo_hz)) * float(two_pi)
        g = backend.magnitude(w0)
        level = float(sp.N(val))
        ok = {"<": g < level, ">": g > level, "approx": level / 2 < g < 2 * level}[form.relation]
        return bool(ok), f"|G(j 2 pi {float(sp.N(lo_hz)):g})| = {float(g):.6g}", float(g)
    if m in ("crossing", "argmin", "argmax"):
        if m == "crossing":
            cs = backend.crossings(form.level, lo, hi)
            if len(cs) != 1:
                return False, f"|G| = {form.level} at {[round(_hz(c), 6) for c in cs]} Hz (not exactly once)", None
            w = cs[0]
        else:
            if hi is None:
                raise DerivationError("an extremum needs a finite band")
            w = backend.extremum("min" if m == "argmin" else "max", lo or 1e-6, hi)
        f = _hz(w)
        return _compare(form, f, tol), f"{m} at {f:.6g} Hz (|G| = {float(backend.magnitude(w)):.6g})", f
    if m in ("phase_margin", "crossover"):
        pm, wc = backend.phase_margin()
        if pm is None:  # no crossover: no finite margin, and no crossover frequency, to equal a stated one
            return False, "|L(jw)| never crosses 1: no gain crossover, the phase margin is infinite", None
        x = float(pm) if m == "phase_margin" else _hz(wc)
        return _compare(form, x, tol), f"phase margin {float(pm):.6g} deg at {_hz(wc):.6g} Hz", x
    if m == "zeros_at_origin":
        n = backend.zeros_at_origin()
        return n == int(val), f"{n} zeros at the origin", n
    if m in ("passive", "stable"):
        got, why = backend.passive() if m == "passive" else backend.stable()
        return got == bool(form.value), f"{m}: {got} ({why})", got
    if m == "peak":
        if hi is None:
            raise DerivationError("a peak needs a finite band")
        w = backend.extremum("max", lo or 1e-6, hi)
        g = float(backend.magnitude(w))
        if form.relation == "==":
            return _compare(form, g, tol), f"max |G| = {g:.6g} at {_hz(w):.6g} Hz", g
        if other is None:
            raise DerivationError("a peak comparison needs the other transfer function")
        wo = other.extremum("max", lo or 1e-6, hi)
        go = float(other.magnitude(wo))
        ok = g > go if form.relation == ">" else g < go
        return ok, f"max |G| = {g:.6g} at {_hz(w):.6g} Hz, the other's {go:.6g} at {_hz(wo):.6g} Hz", g
    if m == "bandwidth":
        bw = _bandwidth(backend, form.level) / float(two_pi)
        if form.relation == "==":
            return _compare(form, bw, tol), f"|G| < {form.level} up to {bw:.6g} Hz", bw
        if other is None:
            raise DerivationError("a bandwidth comparison needs the other transfer function")
        bo = _bandwidth(other, form.level) / float(two_pi)
        ok = bw > bo if form.relation == ">" else bw < bo
        return ok, f"|G| < {form.level} up to {bw:.6g} Hz, the other's up to {bo:.6g} Hz", bw
    raise DerivationError(f"unknown measure {m}")  # pragma: no cover


def _compare(form, x: float, tol: float) -> bool:
    if form.relation == "in":
        lo_v, hi_v = (float(sp.N(v)) for v in form.value)
        return lo_v - tol <= x <= hi_v + tol
    return abs(x - float(sp.N(form.value))) <= tol * (1 + 1e-12)


def measure_claim(form, model, backend: type = AlgebraicBackend) -> tuple[bool, str, object, object]:
    """Resolve a frequency claim's transfer functions in ``model`` and decide it with ``backend``.

    One route for the recipe, the exact checker (:class:`AlgebraicBackend`), the numeric
    checker (its sampling backend) and the self-audit.

    Returns
    -------
    (holds, detail, measured, main_backend)
    """
    main = backend(model.to_primitives(form.quantity, form.given_map))
    other = backend(model.to_primitives(form.other[0], dict(form.other[1]))) if form.other else None
    holds, detail, measured = decide_frequency_claim(form, main, other)
    return holds, detail, measured, main
