"""Integral relations on the jw axis (Chapters 7-8): functionals, and their evaluation by quadrature.

A side of an :class:`~hapticsym.derivations.forms.IntegralClaim` is a sympy expression in the
model's symbols built from

* ``Integral(f, (omega, a, b))`` -- the integrand ``f`` is read at ``s = j omega`` (every
  transfer function in it is evaluated on the axis); ``a``, ``b`` may be ``oo`` or parameters;
* ``Limit(g, s, oo)`` -- the exact limit of a rational function (7.4);
* :class:`ORHPZeroSum` / :class:`ORHPPoleSum` -- ``sum Re z_i`` over the open-right-half-plane
  zeros / poles of a rational function (7.2), (7.5);
* :class:`Phase` -- ``arg G(j omega)`` as (8.2) defines it: ``sum arg(jw - z_i) - sum arg(jw - p_i)``
  with each ``arg`` in ``(-pi, pi]`` (plus ``pi`` when the gain ``k`` is negative), which is
  continuous in ``omega`` away from roots on the axis, unlike the principal value of ``arg G``;
* ``Abs``, ``log``, ``sqrt``, ``pi`` and numbers.

Two numeric routes evaluate a side for given transfer functions:

* ``"mp"`` -- mpmath at 30 digits: ``mpmath.quad`` (tanh-sinh, robust at the integrable
  endpoint singularities of (8.3)) with its error estimate, roots by ``mpmath.polyroots``;
* ``"scipy"`` -- ``scipy.integrate.quad`` (QUADPACK) in float64, split at the break
  frequencies of the integrand, with its absolute error estimate; roots by ``numpy.roots``.

Limits are exact in both routes.  A quadrature whose error estimate exceeds the tolerance
raises :class:`~hapticsym.derivations.errors.QuadratureError` with the estimate.
"""

from __future__ import annotations

import itertools
import math
import warnings
from collections.abc import Mapping

import mpmath
import numpy as np
import sympy as sp

from .errors import DerivationError, QuadratureError
from .rational import as_exact, rational_limit
from .symbols import omega, s

__all__ = ["AxisSup", "Phase", "ORHPZeroSum", "ORHPPoleSum", "Evaluated", "evaluate_side", "evaluate_claim",
           "case_substitution", "rational_parts", "phase_on_axis"]

_MP_DPS = 30


class Phase(sp.Function):
    """``arg G(j omega)`` as defined by (8.2) (sum of the arguments of the root factors)."""

    nargs = 1


class ORHPZeroSum(sp.Function):
    """``sum Re z_i`` over the zeros of a rational function in the open right half plane (7.2)."""

    nargs = 1


class ORHPPoleSum(sp.Function):
    """``sum Re p_i`` over the poles of a rational function in the open right half plane (7.2)."""

    nargs = 1


class AxisSup(sp.Function):
    """``sup f(omega)`` over ``lo <= omega <= hi`` (``AxisSup(f, lo, hi)``), measured: dense sampling, refined."""

    nargs = 3


class Evaluated:
    """A number with the absolute error estimate of the quadratures that produced it."""

    __slots__ = ("error", "value")

    def __init__(self, value: float, error: float) -> None:
        self.value, self.error = value, error

    def __repr__(self) -> str:
        return f"Evaluated({self.value!r}, +- {self.error:.2g})"


def rational_parts(G: sp.Basic) -> tuple[list, list]:
    """Numerator and denominator coefficients (exact, highest power first) of a rational ``G(s)``.

    Raises
    ------
    DerivationError
        If ``G`` is not rational in ``s`` with numeric coefficients.
    """
    num, den = sp.fraction(sp.cancel(sp.together(as_exact(sp.sympify(G)))))
    try:
        pn, pd = sp.Poly(num, s), sp.Poly(den, s)
    except sp.PolynomialError as exc:
        raise DerivationError(f"{G} is not a rational function of s: {exc}") from None
    cs = pn.all_coeffs() + pd.all_coeffs()
    if any(c.free_symbols for c in cs):
        extra = sorted(map(str, set().union(*(c.free_symbols for c in cs))))
        raise DerivationError(f"{G} has symbolic coefficients in {extra}")
    return pn.all_coeffs(), pd.all_coeffs()


def _roots(coeffs: list, route: str) -> list:
    cs = [c for c in coeffs]
    while cs and cs[0] == 0:
        cs.pop(0)
    if len(cs) < 2:
        return []
    if route == "mp":
        with mpmath.workdps(_MP_DPS + 20):
            return [mpmath.mpc(r) for r in mpmath.polyroots([mpmath.mpf(sp.N(c, _MP_DPS + 20)) for c in cs],
                                                             maxsteps=500, extraprec=200)]
    return list(np.roots([float(c) for c in cs]))


def phase_on_axis(num: list, den: list, route: str = "scipy"):
    """A function ``w -> arg G(j w)`` by (8.2), from the coefficient lists of ``G``."""
    zs, ps = _roots(num, route), _roots(den, route)
    k = sp.N(num[next(i for i, c in enumerate(num) if c != 0)] / den[0])
    offset = math.pi if k < 0 else 0.0
    if route == "mp":
        def ph(w):
            jw = mpmath.mpc(0, w)
            return sum(mpmath.arg(jw - z) for z in zs) - sum(mpmath.arg(jw - p) for p in ps) + offset
        return ph
    za, pa = np.asarray(zs, dtype=complex), np.asarray(ps, dtype=complex)

    def phf(w):
        jw = 1j * w
        return float(np.sum(np.angle(jw - za)) - np.sum(np.angle(jw - pa)) + offset)
    return phf


def _orhp_sum(coeffs: list, route: str) -> float:
    rts = _roots(coeffs, route)
    return float(sum(complex(r).real for r in rts if complex(r).real > 1e-12 * (1 + abs(complex(r)))))


def _break_points(exprs: list, route: str) -> list[float]:
    """Moduli of the roots of the rational functions in an integrand (where its features are)."""
    pts: set[float] = set()
    for num, den in exprs:
        for r in _roots(num, "scipy") + _roots(den, "scipy"):
            m = abs(complex(r))
            if m > 1e-9:
                pts.add(m)
    return sorted(pts)


class _Integrand:
    """``f(omega)`` of an Integral, with the model's transfer functions evaluated on the axis."""

    def __init__(self, f: sp.Basic, resolve, params: Mapping, route: str) -> None:
        self.route = route
        self.parts = []
        repl: dict = {}
        impl: dict = {}
        # Phase(G): a placeholder function of omega computed from the roots of G
        for k, ph in enumerate(sorted(f.atoms(Phase), key=str)):
            G = resolve(ph.args[0])
            num, den = rational_parts(G)
            name = f"_phase{k}"
            fn = sp.Function(name)
            repl[ph] = fn(omega)
            impl[name] = phase_on_axis(num, den, route)
            self.parts.append((num, den))
        f = f.xreplace(repl)
        g = resolve(f)
        g = as_exact(g.subs(params))
        rat_atoms = [a for a in g.atoms(sp.Abs) if a.args[0].has(s)]
        for a in rat_atoms:
            num, den = rational_parts(a.args[0])
            self.parts.append((num, den))
        g = g.subs(s, sp.I * omega)
        if g.free_symbols - {omega}:
            raise DerivationError(f"integrand {f} keeps the symbols {sorted(map(str, g.free_symbols - {omega}))}")
        modules = [impl, "mpmath"] if route == "mp" else [impl, "numpy"]
        self.fn = sp.lambdify(omega, g, modules=modules)
        self._g, self._impl = g, impl
        self._mp_fn = None

    def __call__(self, w):
        v = self.fn(w)
        if self.route == "mp":
            return mpmath.re(v) if isinstance(v, mpmath.mpc) else v
        return float(np.real(v))

    def at_high_frequency(self, w: float) -> float:
        """The float route's value at large ``w``, computed at 25 digits: in float64 the cancellation in
        ``log|1 + small|`` times the tail Jacobian ``c/t^2`` would be rounding noise."""
        if self._mp_fn is None:
            self._mp_fn = sp.lambdify(omega, self._g, modules=["mpmath"]) if not self._impl else self.fn
        if self._impl:
            return self(w)
        with mpmath.workdps(25 + int(2 * max(0.0, math.log10(max(w, 1.0))))):
            v = self._mp_fn(mpmath.mpf(w))
            return float(mpmath.re(v))


def _smoothed(fn, a: float, b: float):
    """``fn`` on ``[a, b]`` after ``w = a + (b - a)(3t^2 - 2t^3)``, ``t`` in ``[0, 1]``.

    The Jacobian ``6 (b - a) t (1 - t)`` vanishes at both ends, which removes the
    ``1/sqrt`` endpoint singularities of (8.3) and (8.12); where float rounding puts
    ``w`` on a singular endpoint the Jacobian is below 1e-12 and the product is taken as 0.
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


def _tail(fn, c):
    """``fn`` on ``[c, oo)`` after ``w = c/t``, ``t`` in ``(0, 1]``: an integrand decaying like ``1/w^2``
    becomes bounded, so both quadratures see a finite interval.  ``t = 0`` (``w = oo``) contributes 0."""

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


def _integrate(f: sp.Basic, lo, hi, resolve, params: Mapping, route: str, tol: float) -> Evaluated:
    integrand = _Integrand(f, resolve, params, route)
    lo_v = float(sp.N(sp.sympify(lo).subs(params)))
    hi_s = sp.sympify(hi).subs(params)
    hi_v = math.inf if hi_s == sp.oo else float(sp.N(hi_s))
    if not hi_v > lo_v:
        raise DerivationError(f"integral over an empty range [{lo_v}, {hi_v}]")
    brk = [b for b in _break_points(integrand.parts, route) if lo_v < b < hi_v]
    if route == "mp":
        with mpmath.workdps(_MP_DPS):
            edges = [mpmath.mpf(lo_v)] + [mpmath.mpf(b) for b in brk]
            if hi_v < math.inf:
                edges.append(mpmath.mpf(hi_v))
            val = err = mpmath.mpf(0)
            for a, b in itertools.pairwise(edges):
                v, e = mpmath.quad(_smoothed(integrand, a, b), [0, 1], error=True, maxdegree=10)
                val, err = val + v, err + e
            if hi_v == math.inf:
                v, e = mpmath.quad(_tail(integrand, edges[-1]), [0, 1], error=True, maxdegree=10)
                val, err = val + v, err + e
            val, err = float(val), float(err)
    else:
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
                fn = _tail(integrand, a) if b == math.inf else _smoothed(integrand, a, b)
                ta, tb = 0.0, 1.0
                try:
                    v, e = si.quad(fn, ta, tb, limit=400, epsabs=tol / 10, epsrel=1e-10)
                except si.IntegrationWarning as exc:
                    raise QuadratureError(f"quadrature of {f} on [{a:.6g}, {b:.6g}] did not converge "
                                          f"({str(exc).splitlines()[0]})") from None
                val, err = val + v, err + e
    if not math.isfinite(val) or err > tol:
        raise QuadratureError(f"quadrature of {f} on [{lo_v:.6g}, {hi_v:.6g}] gives {val:.10g} with error "
                              f"estimate {err:.3g} > tolerance {tol:.3g}")
    return Evaluated(val, err)


def _axis_sup(sup: AxisSup, resolve, params: Mapping, route: str) -> float:
    """Measured supremum: 4001 log-spaced samples, the best refined by bounded scalar search."""
    from scipy.optimize import minimize_scalar

    f, lo, hi = sup.args
    fn = _Integrand(f, resolve, params, "scipy")
    lo_v = float(sp.N(sp.sympify(lo).subs(params)))
    hi_s = sp.sympify(hi).subs(params)
    hi_v = 1e6 * max(1.0, lo_v) if hi_s == sp.oo else float(sp.N(hi_s))
    grid = np.concatenate([np.linspace(lo_v, hi_v, 2001), np.logspace(math.log10(max(lo_v, 1e-6)),
                                                                      math.log10(hi_v), 2001)])
    grid = grid[(grid >= lo_v) & (grid <= hi_v)]
    with np.errstate(all="ignore"):
        vals = np.array([fn(w) for w in grid])
    vals[~np.isfinite(vals)] = -np.inf
    i = int(np.argmax(vals))
    a, b = grid[max(i - 1, 0)], grid[min(i + 1, len(grid) - 1)]
    best = float(vals[i])
    if b > a:
        res = minimize_scalar(lambda w: -fn(w), bounds=(a, b), method="bounded", options={"xatol": 1e-12})
        best = max(best, -float(res.fun))
    return best


def evaluate_side(expr: sp.Basic, resolve, params: Mapping | None = None, route: str = "scipy",
                  tol: float = 1e-7) -> Evaluated:
    """Evaluate one side of an integral relation for concrete transfer functions.

    Parameters
    ----------
    expr : sympy expression
        Built from the functionals of this module and the model's symbols.
    resolve : callable
        Maps an expression of the model's symbols to a rational function of ``s``
        (a :meth:`~hapticsym.derivations.context.SymbolicEnv.resolve` with the case substituted).
    params : mapping, optional
        Values of real parameters (``omega_0``, ``M_Theta``).
    route : {"scipy", "mp"}
    tol : float
        Largest accepted absolute error estimate of each quadrature.

    Returns
    -------
    Evaluated
        The value and the summed error estimates of its quadratures.

    Raises
    ------
    QuadratureError
        A quadrature did not converge to ``tol``.

    Examples
    --------
    >>> ev = evaluate_side(sp.Integral(sp.log(sp.Abs(s / (s + 1) + 1)), (omega, 0, 1)), lambda e: e)
    >>> round(ev.value, 6)
    0.226322
    """
    params = dict(params or {})
    expr = sp.sympify(expr)
    err = 0.0
    # limits first, innermost first (they may sit inside integrands and inside each other)
    while True:
        inner = [lim for lim in expr.atoms(sp.Limit) if not lim.args[0].has(sp.Limit)]
        if not inner:
            break
        repl: dict = {}
        for lim in inner:
            g, var, point = lim.args[0], lim.args[1], lim.args[2]
            if var != s or point != sp.oo:
                raise DerivationError(f"only limits s -> oo are supported, got {lim}")
            val = rational_limit(sp.cancel(sp.together(resolve(g))), s, sp.oo)
            if val.has(sp.oo, sp.zoo, sp.nan):
                raise DerivationError(f"{lim} is not finite")
            repl[lim] = val
        expr = expr.xreplace(repl)
    repl = {}
    for integral in expr.atoms(sp.Integral):
        (var, lo, hi), = integral.limits
        if var != omega:
            raise DerivationError(f"integrals are over omega, got {var}")
        ev = _integrate(integral.function, lo, hi, resolve, params, route, tol)
        repl[integral] = sp.Float(ev.value, 17)
        err += ev.error
    for sup in expr.atoms(AxisSup):
        repl[sup] = sp.Float(_axis_sup(sup, resolve, params, route), 17)
    for fn, which in ((ORHPZeroSum, 0), (ORHPPoleSum, 1)):
        for a in expr.atoms(fn):
            parts = rational_parts(resolve(a.args[0]))
            repl[a] = sp.Float(_orhp_sum(parts[which], route), 17)
    out = expr.xreplace(repl).subs(params)
    out = resolve(out) if out.free_symbols else out
    if out.free_symbols:
        raise DerivationError(f"{expr} keeps the symbols {sorted(map(str, out.free_symbols))}")
    return Evaluated(float(sp.N(out, 20)), err)


def case_substitution(form, case: Mapping) -> tuple[dict, dict]:
    """Split a case into ``(primitives, parameters)``, applying ``normalize`` and ``youla`` of the form."""
    pnames = {p[0] for p in form.parameters}

    def is_param(k, v) -> bool:  # declared, or a number given for a symbol that is not a transfer function
        return k in pnames or (k.name not in ("P", "C", "R_d", "S", "H", "Q_youla") and sp.sympify(v).is_number)

    params = {k: sp.sympify(v) for k, v in case.items() if is_param(k, v)}
    prims = {k: as_exact(sp.sympify(v)) for k, v in case.items() if not is_param(k, v)}
    for sym in form.normalize:
        if sym in prims:
            inf = rational_limit(sp.cancel(prims[sym]), s, sp.oo)
            if inf == 0 or inf.has(sp.oo, sp.zoo, sp.nan):
                raise DerivationError(f"{sym} = {prims[sym]} has no finite nonzero value at infinity")
            prims[sym] = sp.cancel(prims[sym] / inf)
    if form.youla and form.youla[0] not in prims:
        c_sym, p_sym = form.youla[0], form.youla[1]
        q = prims.pop(sp.Symbol("Q_youla"))
        prims[c_sym] = sp.cancel(q / (1 - prims[p_sym] * q))
    return prims, params


def evaluate_claim(form, context, case: Mapping, route: str = "scipy",
                   tol: float = 1e-7) -> tuple[bool, Evaluated, Evaluated, float]:
    """Evaluate both sides of an :class:`~hapticsym.derivations.forms.IntegralClaim` on one case.

    Returns
    -------
    (holds, lhs, rhs, allowance)
        ``allowance`` is the numerical slack granted: ten times the summed error estimates
        plus a relative ``1e-6`` (scipy) or ``1e-12`` (mp) of the magnitudes.
    """
    prims, params = case_substitution(form, case)
    env = context.env({**form.given_map, **prims})

    def resolve(e):
        return env.resolve(e)

    lhs = evaluate_side(form.lhs, resolve, params, route, tol)
    rhs = evaluate_side(form.rhs, resolve, params, route, tol)
    rel = 1e-12 if route == "mp" else 1e-6
    allow = 10 * (lhs.error + rhs.error) + rel * (1 + abs(lhs.value) + abs(rhs.value)) + float(form.tolerance)
    d = lhs.value - rhs.value
    holds = abs(d) <= allow if form.rel == "==" else (d >= -allow if form.rel == ">=" else d <= allow)
    return holds, lhs, rhs, allow
