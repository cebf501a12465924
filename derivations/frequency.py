"""Algebraic frequency-response analysis of rational transfer functions.

For ``G(s) = N(s)/D(s)`` with real coefficients, ``|G(j w)|^2 = A(x)/B(x)`` with
``x = w^2`` and real polynomials ``A``, ``B`` (:func:`magnitude_polynomials`).
Statements such as "``|R_d2(jw)| > |P(jw)|`` above 1 Hz" or "``|Gamma|`` crosses 1
near 4 Hz" then reduce to the real roots of polynomials in ``x``:

* with rational coefficients the roots are isolated exactly (sympy's
  ``Poly.intervals``) and refined to 1e-30;
* with other real coefficients (``pi`` from a break frequency in Hz) the
  polynomial's coefficients are evaluated to 80 digits and the roots found by
  ``mpmath.polyroots`` at that precision.

:attr:`Analysis.exact` says which route was taken.  Frequencies are in rad/s
here; the forms convert to Hz where the text speaks in Hz.
"""

from __future__ import annotations

import functools
import itertools
from dataclasses import dataclass

import mpmath
import sympy as sp

from .errors import DerivationError, InvalidValue, NoGainCrossover
from .rational import as_exact, polynomials
from .symbols import s

__all__ = [
    "Analysis", "magnitude_polynomials", "analyze", "level_set", "crossings", "extremum", "phase_margin",
    "zeros_at_origin", "HZ", "AlgebraicBackend", "decide_frequency_claim", "measure_claim",
]

HZ = 2 * sp.pi
_x = sp.Symbol("x")  # x = w^2; no assumptions: they make sympy query signs of huge expressions
_DPS = 80


def _even_odd(poly: sp.Poly) -> tuple[sp.Basic, sp.Basic]:
    """``p(j w) = E(w^2) + j w O(w^2)`` for a real polynomial ``p``: returns ``(E(x), O(x))``."""
    E, O = sp.Integer(0), sp.Integer(0)
    for (k,), c in poly.terms():
        jk = sp.I**k  # (j w)^k = j^k w^k
        if k % 2 == 0:
            E += c * sp.re(jk) * _x ** (k // 2)
        else:
            O += c * sp.im(jk) * _x ** ((k - 1) // 2)
    return sp.expand(E), sp.expand(O)


def magnitude_polynomials(G: sp.Basic, var: sp.Symbol = s) -> tuple[sp.Poly, sp.Poly]:
    """``(A, B)`` with ``|G(j w)|^2 = A(w^2)/B(w^2)``, polynomials in ``x = w^2``.

    Raises
    ------
    DerivationError
        If ``G`` is not a rational function of ``var`` with real coefficients.
    """
    pn, pd = polynomials(G, var)
    for c in pn.coeffs() + pd.coeffs():
        if c.free_symbols or c.is_real is False:
            raise DerivationError(f"{G} has a coefficient {c} that is not a real constant")
    en, on = _even_odd(pn)
    ed, od = _even_odd(pd)
    A = sp.Poly(sp.expand(en**2 + _x * on**2), _x)
    B = sp.Poly(sp.expand(ed**2 + _x * od**2), _x)
    return A, B


def _rational(poly: sp.Poly) -> bool:
    return all(c.is_Rational for c in poly.all_coeffs())


@functools.lru_cache(maxsize=256)
def _positive_roots(poly: sp.Poly) -> tuple[tuple, bool]:
    """Positive real roots of a polynomial in ``x``, as mpf at ``_DPS`` digits; and whether exact.

    Cached: a claim is measured by the recipe, then by the exact checker for the printed
    and the derived form, all on the same polynomials.
    """
    if poly.is_zero:
        raise DerivationError("the zero polynomial has every root")
    if poly.degree() < 1:
        return (), _rational(poly)
    with mpmath.workdps(_DPS):
        if _rational(poly):
            sqf = poly.sqf_part() if poly.degree() > 1 else poly
            certified = _certified_positive_roots(sqf)
            if certified is not None:
                return tuple(certified), True
            roots = []
            for (lo, hi), _mult in sqf.intervals(eps=sp.Rational(1, 10**30)):
                r = (mpmath.mpf(lo.p) / lo.q + mpmath.mpf(hi.p) / hi.q) / 2
                if r > 0:
                    roots.append(r)
            return tuple(sorted(roots)), True
        coeffs = [_mpf(c) for c in poly.all_coeffs()]
        while coeffs and coeffs[0] == 0:
            coeffs.pop(0)
        if len(coeffs) < 2:
            return (), False
        rts = mpmath.polyroots(coeffs, maxsteps=400, extraprec=4 * _DPS)
        out = []
        for r in rts:
            rr = mpmath.mpc(r)
            if abs(rr.imag) <= mpmath.mpf(10) ** (-_DPS // 3) * (1 + abs(rr)) and rr.real > 0:
                out.append(rr.real)
        return tuple(sorted(out)), False


def _rational_of(v: mpmath.mpf) -> sp.Rational:
    """The binary value of an mpf, exactly."""
    man, exp = int(v.man), int(v.exp)
    return sp.Rational(man * 2**exp) if exp >= 0 else sp.Rational(man, 2 ** (-exp))


def _certified_positive_roots(sqf: sp.Poly) -> list | None:
    """Positive roots of a square-free rational polynomial, found numerically and certified exactly.

    The roots come from ``mpmath.polyroots`` at 80 digits; each real positive one is
    bracketed by rationals at which the exact polynomial changes sign, the brackets are
    disjoint, and a Sturm count shows there are no other positive roots.  This proves
    the root list as rigorously as sympy's isolation (which is much slower on the
    large coefficients that pi to 40 digits produces).  Returns None when the
    certificate fails; the caller then isolates exactly.
    """
    with mpmath.workdps(_DPS):
        return _certify(sqf)


def _certify(sqf: sp.Poly) -> list | None:
    coeffs = [_mpf(c) for c in sqf.all_coeffs()]
    try:
        rts = mpmath.polyroots(coeffs, maxsteps=400, extraprec=4 * _DPS)
    except mpmath.libmp.NoConvergence:
        return None
    tiny = mpmath.mpf(10) ** (-_DPS // 3)
    cands = sorted(z.real for z in map(mpmath.mpc, rts) if abs(z.imag) <= tiny * (1 + abs(z)) and z.real > 0)
    n = sqf.count_roots(0, None) - (1 if sqf.eval(0) == 0 else 0)
    if n != len(cands):
        return None
    prev_hi = sp.Integer(0)
    for r in cands:
        delta = r * mpmath.mpf(10) ** (-_DPS // 4)
        lo, hi = _rational_of(r - delta), _rational_of(r + delta)
        if lo <= prev_hi or sp.sign(sqf.eval(lo)) * sp.sign(sqf.eval(hi)) >= 0:
            return None
        prev_hi = hi
    return cands


@dataclass(frozen=True)
class Analysis:
    """``|G(j w)|^2 = A/B`` and the route (exact isolation or 80-digit roots) used."""

    G: sp.Basic
    A: sp.Poly
    B: sp.Poly
    exact: bool

    @functools.cached_property
    def _mp_coeffs(self) -> tuple[list, list]:
        with mpmath.workdps(_DPS):
            return ([_mpf(c) for c in self.A.all_coeffs()], [_mpf(c) for c in self.B.all_coeffs()])

    def magnitude(self, w) -> mpmath.mpf:
        """``|G(j w)|`` at ``w`` (rad/s), at 80 digits."""
        a_c, b_c = self._mp_coeffs
        with mpmath.workdps(_DPS):
            x = mpmath.mpf(w) ** 2
            return mpmath.sqrt(mpmath.polyval(a_c, x) / mpmath.polyval(b_c, x))


def _mpf(c: sp.Basic) -> mpmath.mpf:
    """A real constant at the working precision (rationals exactly rounded, without sympy's evalf)."""
    if c.is_Rational:
        return mpmath.mpf(c.p) / c.q
    return mpmath.mpf(sp.N(c, _DPS))


def analyze(G: sp.Basic) -> Analysis:
    """Prepare ``G`` for frequency-domain statements (cached per expression)."""
    return _analyze(sp.sympify(G))


@functools.lru_cache(maxsize=256)
def _analyze(G: sp.Basic) -> Analysis:
    A, B = magnitude_polynomials(G)
    return Analysis(G, A, B, _rational(A) and _rational(B))


def _sign_changes(poly: sp.Poly, lo, hi) -> tuple[list, bool]:
    rts, exact = _positive_roots(poly)
    lo2, hi2 = mpmath.mpf(lo) ** 2, (mpmath.inf if hi is None or hi == mpmath.inf else mpmath.mpf(hi) ** 2)
    return [mpmath.sqrt(r) for r in rts if lo2 < r < hi2], exact


def level_set(an: Analysis, rel: str, level, lo=0, hi=None) -> tuple[list, bool]:
    """Intervals of ``[lo, hi]`` (rad/s) where ``|G(j w)| rel level``; ``rel`` is ``"<"`` or ``">"``.

    Returns
    -------
    (intervals, exact)
        ``intervals`` is a list of ``(w_start, w_end)`` (``mpmath.inf`` for no end).
    """
    if rel not in ("<", ">"):
        raise InvalidValue(f"rel must be '<' or '>', got {rel!r}")
    lev2 = sp.nsimplify(sp.sympify(level)) ** 2
    Q = an.A - an.B * lev2
    cuts, exact = _sign_changes(Q, lo, hi)
    exact = exact and an.exact and sp.sympify(level).is_Rational
    with mpmath.workdps(_DPS):
        edges = [mpmath.mpf(lo)] + cuts + [mpmath.inf if hi is None else mpmath.mpf(hi)]
        out = []
        for a, bnd in itertools.pairwise(edges):
            mid = (a + bnd) / 2 if bnd != mpmath.inf else (a + 1) * 2
            m = an.magnitude(mid)
            ok = m < mpmath.mpf(sp.N(level, _DPS)) if rel == "<" else m > mpmath.mpf(sp.N(level, _DPS))
            if ok:
                if out and out[-1][1] == a:
                    out[-1] = (out[-1][0], bnd)
                else:
                    out.append((a, bnd))
        return out, exact


def crossings(an: Analysis, level, lo=0, hi=None) -> tuple[list, bool]:
    """Frequencies (rad/s) in ``(lo, hi)`` where ``|G(j w)|`` equals ``level`` (sign changes only)."""
    lev = sp.nsimplify(sp.sympify(level))
    if lev.is_extended_real and lev <= 0:  # a magnitude never crosses a non-positive level
        return [], True
    lev2 = lev**2
    Q = an.A - an.B * lev2
    return _sign_changes(Q, lo, hi)


def extremum(an: Analysis, kind: str, lo, hi) -> tuple[mpmath.mpf, bool]:
    """Frequency (rad/s) of the minimum or maximum of ``|G(j w)|`` on ``[lo, hi]`` (critical points and ends)."""
    if kind not in ("min", "max"):
        raise InvalidValue(f"kind must be 'min' or 'max', got {kind!r}")
    dQ = an.A.diff(_x) * an.B - an.A * an.B.diff(_x)
    cands, exact = _sign_changes(dQ, lo, hi) if not dQ.is_zero else ([], True)
    with mpmath.workdps(_DPS):
        pts = [mpmath.mpf(lo), mpmath.mpf(hi)] + cands
        vals = [(an.magnitude(w), w) for w in pts if w > 0]
        best = min(vals) if kind == "min" else max(vals)
        return best[1], exact and an.exact


def phase_margin(L: sp.Basic) -> tuple[mpmath.mpf, mpmath.mpf, bool]:
    """Phase margin (degrees) and gain crossover (rad/s) of the loop ``L`` (negative feedback ``1 + L``).

    With several crossovers the smallest margin is returned.

    Raises
    ------
    NoGainCrossover
        If ``|L(j w)|`` never crosses 1 (a ``DerivationError``).
    """
    an = analyze(L)
    ws, exact = crossings(an, 1)
    if not ws:
        raise NoGainCrossover(f"|L(jw)| never crosses 1 for L = {L}")
    f = sp.lambdify(s, as_exact(sp.sympify(L)), modules="mpmath")
    best = None
    with mpmath.workdps(_DPS):
        for w in ws:
            ph = mpmath.arg(f(mpmath.mpc(0, w)))  # (-pi, pi]
            pm = 180 + mpmath.degrees(ph)
            pm = (pm + 180) % 360 - 180
            if best is None or pm < best[0]:
                best = (pm, w)
    return best[0], best[1], exact


def zeros_at_origin(G: sp.Basic, var: sp.Symbol = s) -> int:
    """Multiplicity of ``s = 0`` as a zero of ``G`` (negative for a pole), exactly."""
    num, den = sp.fraction(sp.cancel(sp.together(as_exact(sp.sympify(G)))))

    def order(p: sp.Basic) -> int:
        poly = sp.Poly(p, var)
        return min(m[0] for m in poly.monoms())

    return order(num) - order(den)


class AlgebraicBackend:
    """Frequency measurements of ``G`` by polynomial root isolation (see :func:`analyze`)."""

    def __init__(self, G: sp.Basic) -> None:
        self.G = as_exact(sp.sympify(G))
        self._an = None

    @property
    def an(self) -> Analysis:
        if self._an is None:
            self._an = analyze(self.G)
        return self._an

    @property
    def exact(self) -> bool:
        return self.an.exact

    def level_set(self, rel: str, level, lo, hi) -> list:
        return level_set(self.an, rel, level, lo, hi)[0]

    def crossings(self, level, lo, hi) -> list:
        return crossings(self.an, level, lo, hi)[0]

    def extremum(self, kind: str, lo, hi):
        return extremum(self.an, kind, lo, hi)[0]

    def magnitude(self, w):
        return self.an.magnitude(w)

    def phase_margin(self) -> tuple:
        """``(margin in degrees, crossover in rad/s)``, or ``(None, None)`` when ``|L|`` never crosses 1."""
        try:
            pm, wc, _ = phase_margin(self.G)
        except NoGainCrossover:
            return None, None
        return pm, wc

    def zeros_at_origin(self) -> int:
        return zeros_at_origin(self.G)

    def passive(self) -> tuple[bool, str]:
        """Exact: :func:`~hapticsym.derivations.passivity.is_passive` (``s G`` positive real)."""
        from .passivity import is_passive
        from .validation import relative_degree

        rd = relative_degree(self.G)
        if rd < 0:  # an improper G: s G grows like s^(1 - rd) at infinity, which no PR function does
            return False, f"G is improper (relative degree {rd}): s G grows like s^{1 - rd} at infinity, not PR"
        r = is_passive(self.G)
        wit = f" (witness w = {float(r.witness_omega):.6g} rad/s)" if r.witness_omega is not None else ""
        return r.passive, r.reason + wit

    def stable(self) -> tuple[bool, str]:
        """Exact: the Routh array of the denominator."""
        from .polynomials import is_hurwitz

        den = sp.Poly(sp.fraction(sp.cancel(sp.together(self.G)))[1], s)
        ok = den.degree() == 0 or is_hurwitz(den.all_coeffs())
        return ok, "Routh array: " + ("all poles in the OLHP" if ok else "a pole in the closed RHP")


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
    """Decide a :class:`~hapticsym.derivations.forms.FrequencyClaim` with a measurement backend.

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
