"""A model context: what each symbol of the text means in terms of a block diagram.

The dissertation writes identities in its own symbols (``Theta``, ``S``,
``Gamma``, ``T_zw``).  A :class:`Context` says how each of them is obtained from
the *primitives* of a model (the independent transfer functions ``P``, ``C``,
``R_d``):

* :class:`Response` -- a closed-loop transfer function solved from the signal
  equations of a :class:`~hapticsym.derivations.models.signals.SignalModel`;
* :class:`Definition` -- a definition of the text (``Theta := (R - R_d)/R_d``,
  (2.5)), in terms of other symbols;
* :class:`Solution` -- the value of an unknown that makes an equation hold
  (the cancellation controller is the ``K`` with ``T_zw = 0``);
* :class:`Alias` -- another name for the same quantity (``Theta_c`` is ``Theta``);
* :class:`LimitOf` -- the limit of a quantity as primitives approach a point together
  (``Theta_h`` as ``|T_m|, |T_s| -> oo``, Proposition 5.4.2).

Two evaluators resolve a symbol: :class:`SymbolicEnv` (exact sympy
expressions in the primitives) and :class:`NumericEnv` (mpmath values from
numeric values of the primitives, solving the signal equations numerically).
Both accept *overrides* (``given``): a primitive or quantity replaced by an
expression, e.g. ``P := 1/s**2`` in an example or ``C := K^C`` in a proposition.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import mpmath
import sympy as sp

from hapticsym.derivations.algebra.rational import is_identically_zero
from hapticsym.derivations.errors import CyclicDefinition, DerivationError, InvalidArgument
from hapticsym.derivations.models.signals import SignalModel

__all__ = [
    "Response", "Definition", "Solution", "Alias", "LimitOf", "QuantitySpec",
    "Context", "SymbolicEnv", "NumericEnv", "FREE", "mobius_root", "mobius_fit", "mobius_solve",
]


@dataclass(frozen=True)
class Response:
    """Transfer function ``output/input`` of a signal model (other inputs zero)."""

    model: SignalModel
    output: sp.Symbol
    input: sp.Symbol

    @property
    def origin(self) -> str:
        return f"response {self.output}/{self.input} of {self.model.name}"


@dataclass(frozen=True)
class Definition:
    """A definition of the text, ``symbol := expr`` with ``expr`` in text symbols."""

    expr: sp.Basic
    label: str

    @property
    def origin(self) -> str:
        return f"definition {self.label}"


@dataclass(frozen=True)
class Solution:
    """The unique value of ``unknown`` for which ``equation`` holds."""

    equation: sp.Eq
    unknown: sp.Symbol
    label: str

    @property
    def origin(self) -> str:
        return f"solution of {self.equation} for {self.unknown} ({self.label})"


@dataclass(frozen=True)
class Alias:
    """Another name for an existing symbol."""

    target: sp.Symbol

    @property
    def origin(self) -> str:
        return f"alias of {self.target}"


@dataclass(frozen=True)
class LimitOf:
    """The limit of ``expr`` as every primitive in ``variables`` approaches ``point`` together.

    Symbolically the joint limit of the rational function (:func:`~hapticsym.derivations.algebra.rational.joint_limit`,
    which refuses irregular points); numerically a Richardson extrapolation of the values at
    ``x = u_i t`` and ``2 u_i t`` for a large ``t`` and fixed directions ``u_i``, so the
    numeric route never uses the symbolic limit.
    """

    expr: sp.Basic
    variables: tuple
    point: sp.Basic
    label: str

    @property
    def origin(self) -> str:
        names = ", ".join(map(str, self.variables))
        return f"limit of {self.expr} as {names} -> {self.point} ({self.label})"


QuantitySpec = Response | Definition | Solution | Alias | LimitOf


class _Free:
    """Marker: in an override, the symbol stays a free variable."""

    def __repr__(self) -> str:
        return "FREE"


FREE = _Free()


class Context:
    """The meaning of the text's symbols for one model.

    Parameters
    ----------
    name : str
    primitives : sequence of Symbol
        Independent transfer functions (and variables) of the model.
    quantities : mapping Symbol -> QuantitySpec
    description : str
        One line naming the model and its conventions.
    """

    def __init__(self, name: str, primitives, quantities: Mapping[sp.Symbol, QuantitySpec],
                 description: str = "") -> None:
        self.name = name
        self.primitives = tuple(primitives)
        self.quantities = dict(quantities)
        self.description = description
        overlap = set(self.primitives) & set(self.quantities)
        if overlap:
            raise InvalidArgument(f"context {name!r}: {overlap} are both primitives and quantities")
        self._plain = SymbolicEnv(self)

    def __repr__(self) -> str:
        return f"Context({self.name!r})"

    @property
    def symbols(self) -> set[sp.Symbol]:
        return set(self.primitives) | set(self.quantities)

    def knows(self, sym: sp.Symbol) -> bool:
        return sym in self.quantities or sym in self.primitives

    def expr(self, sym: sp.Symbol) -> sp.Basic:
        """Exact expression of ``sym`` in the primitives (cached)."""
        return self._plain.expr(sym)

    def env(self, given: Mapping | None = None) -> SymbolicEnv:
        """The symbolic evaluator with the substitutions ``given`` (cached per substitution)."""
        if not given:
            return self._plain
        key = tuple(sorted(((k, v) for k, v in dict(given).items()), key=lambda kv: sp.default_sort_key(kv[0])))
        envs = self.__dict__.setdefault("_envs", {})
        env = envs.get(key)
        if env is None:
            env = envs[key] = SymbolicEnv(self, dict(key))
        return env

    def to_primitives(self, expr: sp.Basic, given: Mapping | None = None) -> sp.Basic:
        """Substitute every quantity of ``expr`` by its expression in the primitives."""
        return self.env(given).resolve(expr)

    def dependencies(self, sym: sp.Symbol) -> frozenset:
        """Primitives (and free variables such as ``s``) a symbol depends on, read off the structure."""
        cache = self.__dict__.setdefault("_deps", {})
        if sym in cache:
            return cache[sym]
        cache[sym] = frozenset({sym})  # guards recursion
        if sym not in self.quantities:
            out = frozenset({sym})
        else:
            spec = self.quantities[sym]
            if isinstance(spec, Alias):
                out = self.dependencies(spec.target)
            elif isinstance(spec, Definition):
                out = self._deps_of(spec.expr)
            elif isinstance(spec, Response):
                out = frozenset().union(*(self.dependencies(b) for b in spec.model.blocks))
            elif isinstance(spec, LimitOf):
                out = self._deps_of(spec.expr) - set(spec.variables)
            else:  # Solution: everything in the equation except the unknown itself
                out = self._deps_of(spec.equation.lhs - spec.equation.rhs) - {spec.unknown}
        cache[sym] = out
        return out

    def _deps_of(self, expr: sp.Basic) -> frozenset:
        syms = sp.sympify(expr).free_symbols
        return frozenset().union(*(self.dependencies(x) for x in syms)) if syms else frozenset()

    def origin(self, sym: sp.Symbol) -> str:
        if sym in self.primitives:
            return "primitive"
        return self.quantities[sym].origin


def _explicit(expr):
    """An unevaluated matrix expression as printed (``(I - P C)^{-1} P``, (6.3)) as an explicit matrix."""
    if isinstance(expr, sp.MatrixExpr) and not isinstance(expr, sp.MatrixBase):
        return sp.ImmutableMatrix(expr.as_explicit())
    return expr


def _derivative_placeholders(expr: sp.Basic) -> list[sp.Derivative]:
    return sorted(expr.atoms(sp.Derivative), key=sp.default_sort_key)


def _memoized(env, sym: sp.Symbol):
    """``env._compute(sym)``, cached in ``env._cache``; a symbol met again while it is being computed is a
    substitution in terms of itself (``CyclicDefinition``), shared by the symbolic and the numeric environment."""
    if sym in env._cache:
        return env._cache[sym]
    if sym in env._active:
        raise CyclicDefinition(f"context {env.context.name!r}: {sym} is defined in terms of itself")
    env._active.add(sym)
    try:
        out = env._compute(sym)
    finally:
        env._active.discard(sym)
    env._cache[sym] = out
    return out


class SymbolicEnv:
    """Resolve text symbols to exact expressions in the primitives of a context."""

    def __init__(self, context: Context, overrides: Mapping | None = None) -> None:
        self.context = context
        self.overrides = dict(overrides or {})
        self._cache: dict[sp.Symbol, sp.Basic] = {}
        self._active: set[sp.Symbol] = set()

    def with_overrides(self, extra: Mapping) -> SymbolicEnv:
        merged = dict(self.overrides)
        merged.update(extra)
        return self.context.env(merged)

    def expr(self, sym: sp.Symbol) -> sp.Basic:
        return _memoized(self, sym)

    def _compute(self, sym: sp.Symbol) -> sp.Basic:
        ctx = self.context
        if sym in self.overrides:
            value = self.overrides[sym]
            if value is FREE:
                return sym
            return self.resolve(value)
        if sym in ctx.primitives or sym not in ctx.quantities:
            return sym
        spec = ctx.quantities[sym]
        if isinstance(spec, Alias):
            return self.expr(spec.target)
        if isinstance(spec, Definition):
            return sp.cancel(self.resolve(spec.expr))
        if isinstance(spec, Response):
            tf = spec.model.response(spec.output, spec.input)
            sub = {b: self.expr(b) for b in spec.model.blocks}
            return sp.cancel(tf.xreplace(sub))
        if isinstance(spec, LimitOf):
            from hapticsym.derivations.algebra.rational import joint_limit

            env = self.with_overrides(dict.fromkeys(spec.variables, FREE))
            return joint_limit(env.resolve(spec.expr), spec.variables, spec.point)
        if isinstance(spec, Solution):
            env = self.with_overrides({spec.unknown: FREE})
            eq = env.resolve(spec.equation.lhs - spec.equation.rhs)
            num = sp.numer(sp.together(eq))
            sols = sp.solve(num, spec.unknown, dict=False, simplify=False, check=False)
            den = sp.denom(sp.together(eq))
            sols = [sp.cancel(x) for x in sols if not is_identically_zero(den.subs(spec.unknown, x))]
            if len(sols) != 1:
                raise DerivationError(
                    f"{spec.origin}: expected one solution, found {len(sols)}: {sols}"
                )
            return sols[0]
        raise DerivationError(f"unknown quantity specification {spec!r}")  # pragma: no cover

    def resolve(self, expr: sp.Basic) -> sp.Basic:
        """Expression with every known symbol replaced by its expression in the primitives."""
        expr = _explicit(sp.sympify(expr))
        if isinstance(expr, sp.MatrixBase):
            return expr.applyfunc(self.resolve)
        for d in _derivative_placeholders(expr):
            inner = self.resolve(d.expr)
            diffed = inner
            for var, count in d.variable_count:
                diffed = sp.diff(diffed, self.expr(var) if var in self.overrides else var, count)
            expr = expr.xreplace({d: diffed})
        syms = [x for x in expr.free_symbols if self.context.knows(x) or x in self.overrides]
        return expr.xreplace({x: self.expr(x) for x in syms})


class NumericEnv:
    """Resolve text symbols to mpmath numbers from numeric values of the primitives.

    Responses are computed by solving the signal equations numerically, so the
    values do not depend on the symbolic solution.

    Parameters
    ----------
    context : Context
    values : mapping Symbol -> number
        Values of the primitives (and of ``s`` / ``omega`` where used).
    overrides : mapping Symbol -> expression, optional
    """

    def __init__(self, context: Context, values: Mapping, overrides: Mapping | None = None) -> None:
        self.context = context
        self.values = dict(values)
        self.overrides = dict(overrides or {})
        self._cache: dict[sp.Symbol, mpmath.mpc] = {}
        self._solutions: dict = {}
        self._active: set[sp.Symbol] = set()

    def with_values(self, extra: Mapping) -> NumericEnv:
        """A copy with some values changed; cached quantities that do not depend on them are kept."""
        vals = dict(self.values)
        vals.update(extra)
        ov = {k: v for k, v in self.overrides.items() if k not in extra}
        env = NumericEnv(self.context, vals, ov)
        changed = set(extra)
        if not (set(self.overrides) & changed):
            dep = self.context.dependencies
            env._cache = {k: v for k, v in self._cache.items()
                          if k not in changed and k not in self.overrides and not (dep(k) & changed)}
        return env

    def value(self, sym: sp.Symbol) -> mpmath.mpc:
        return _memoized(self, sym)

    def _compute(self, sym: sp.Symbol):
        ctx = self.context
        if sym in self.overrides and self.overrides[sym] is not FREE:
            return self.evaluate(self.overrides[sym])
        if sym in self.values:
            return self.values[sym]
        if sym not in ctx.quantities:
            raise InvalidArgument(f"no numeric value for {sym} in context {ctx.name!r}")
        spec = ctx.quantities[sym]
        if isinstance(spec, Alias):
            return self.value(spec.target)
        if isinstance(spec, Definition):
            return self.evaluate(spec.expr)
        if isinstance(spec, Response):
            model = spec.model
            sol = self._solutions.get(model)  # block values are fixed within one environment
            if sol is None:
                sol = model.numeric_solution({b: self.value(b) for b in model.blocks})
                self._solutions[model] = sol
            return sol[model.signals.index(spec.output)][model.inputs.index(spec.input)]
        if isinstance(spec, LimitOf):
            return self._limit_of(spec)
        if isinstance(spec, Solution):
            residual = spec.equation.lhs - spec.equation.rhs

            def g(v):
                return self.with_values({spec.unknown: v}).evaluate(residual)

            return mobius_root(g, mpmath.mpc("0.3", "0.2"), what=spec.origin)
        raise DerivationError(f"unknown quantity specification {spec!r}")  # pragma: no cover

    def _limit_of(self, spec: LimitOf):
        """Richardson extrapolation ``2 f(2t) - f(t)`` (error O(1/t^2)) of the values near the point."""
        if spec.point not in (sp.oo, 0):
            raise InvalidArgument(f"{spec.origin}: numeric limits are taken at 0 or oo")
        big = mpmath.mpf(10) ** max(6, mpmath.mp.dps // 3)
        dirs = [mpmath.mpc(1 + mpmath.mpf(i) / 3, (-1) ** i * mpmath.mpf(i + 1) / 5)
                for i in range(len(spec.variables))]

        def at(t):
            if spec.point == sp.oo:
                vals = {x: d * t for x, d in zip(spec.variables, dirs)}
            else:
                vals = {x: d / t for x, d in zip(spec.variables, dirs)}
            return self.with_values(vals).evaluate(spec.expr)

        dps = mpmath.mp.dps
        with mpmath.workdps(2 * dps + 10):  # the large values must not eat the working precision
            out = 2 * at(2 * big) - at(big)
        return +out

    def evaluate(self, expr: sp.Basic):
        """Numeric value of an expression in text symbols."""
        expr = _explicit(expr)
        plan = _PLANS.get(expr)
        if plan is None:
            plan = _plan(expr)
        if plan is _MATRIX:
            return [self.evaluate(e) for e in expr]
        syms, derivs, fn = plan
        args = [self._derivative(d) if d is not None else self.value(x) for x, d in zip(syms, derivs)]
        return fn(*args)

    def _derivative(self, d: sp.Derivative):
        (var, count), = d.variable_count
        if count != 1:
            raise InvalidArgument(f"only first derivatives are evaluated numerically, got {d}")
        x0 = self.value(var)

        def h(t):
            return self.with_values({var: t}).evaluate(d.expr)

        return mpmath.diff(h, x0)


def mobius_fit(g, x0) -> tuple:
    """Coefficients ``(a, b, c)`` with ``g(v) = (a v + b)/(c v + 1)``, from three evaluations near ``x0``.

    Exact (to working precision) when ``g`` is linear-fractional in ``v``.
    """
    x0 = mpmath.mpc(x0)
    pts = [x0, x0 + 1 + x0 * mpmath.mpf("0.1"), x0 - mpmath.mpc("0.7", "-1.3")]
    hs = [g(v) for v in pts]
    M = mpmath.matrix([[v, 1, -v * h] for v, h in zip(pts, hs)])
    a, b, c = mpmath.lu_solve(M, mpmath.matrix(hs))
    return a, b, c


def mobius_solve(coeffs: tuple, target):
    """The ``v`` with ``(a v + b)/(c v + 1) = target``."""
    a, b, c = coeffs
    return (target - b) / (a - target * c)


def mobius_root(g, x0, target=0, what: str = "equation"):
    """Root of ``g(v) = target`` for a function that is linear-fractional (Moebius) in ``v``.

    Closed-loop maps are linear-fractional in any one block gain, so three
    evaluations determine ``g`` and its root exactly; the root is then checked
    and refined with the secant method if ``g`` is not Moebius after all.

    Raises
    ------
    DerivationError
        If no root is found to half the working precision.
    """
    x0 = mpmath.mpc(x0)
    pts = [x0, x0 + 1 + x0 * mpmath.mpf("0.1"), x0 - mpmath.mpc("0.7", "-1.3")]
    hs = [g(v) - target for v in pts]
    # h(v) (c v + 1) = a v + b  ->  a v + b - c v h = h
    M = mpmath.matrix([[v, 1, -v * h] for v, h in zip(pts, hs)])
    tol = mpmath.mpf(10) ** (-(mpmath.mp.dps // 2))
    try:
        a, b, _c = mpmath.lu_solve(M, mpmath.matrix(hs))
        root = -b / a
    except (ZeroDivisionError, ValueError):
        root = x0
    try:
        val = g(root) - target
    except ZeroDivisionError:
        val = mpmath.mpc(mpmath.inf)
    # residuals are relative to the size of the function near the root
    scale = 1 + abs(target) + max(abs(h) for h in hs)
    if mpmath.isfinite(val) and abs(val) <= tol * scale:
        return root
    try:
        root = mpmath.findroot(lambda v: g(v) - target, (root, root * (1 + tol ** 0.5) + tol ** 0.5),
                               solver="secant")
    except (ValueError, ZeroDivisionError):
        raise DerivationError(f"{what}: no numeric root found") from None
    if abs(g(root) - target) > tol * scale:
        raise DerivationError(f"{what}: numeric root did not converge")
    return root


_PLANS: dict = {}
_MATRIX = object()


def _plan(expr) -> tuple | object:
    """Compile an expression once: its argument symbols, derivative nodes and an mpmath function."""
    key = expr
    expr = sp.sympify(expr)
    if isinstance(expr, sp.MatrixBase):
        _PLANS[key] = _MATRIX
        return _MATRIX
    reps = {d: sp.Dummy("d") for d in _derivative_placeholders(expr)}
    expr_r = expr.xreplace(reps)
    syms = tuple(sorted(expr_r.free_symbols, key=sp.default_sort_key))
    inverse = {v: k for k, v in reps.items()}
    derivs = tuple(inverse.get(x) for x in syms)
    fn = sp.lambdify(syms, expr_r, modules="mpmath")
    plan = (syms, derivs, fn)
    _PLANS[key] = plan
    return plan
