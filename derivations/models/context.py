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
expressions in the primitives) and
:class:`~hapticsym.derivations.models.numeric_env.NumericEnv` (mpmath values from
numeric values of the primitives, solving the signal equations numerically).
Both accept *overrides* (``given``): a primitive or quantity replaced by an
expression, e.g. ``P := 1/s**2`` in an example or ``C := K^C`` in a proposition.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import sympy as sp

from hapticsym.derivations.algebra.rational import cancel, is_identically_zero
from hapticsym.derivations.errors import CyclicDefinition, DerivationError, InvalidArgument, format_value
from hapticsym.derivations.models.signals import SignalModel

__all__ = [
    "Response", "Definition", "Solution", "Alias", "LimitOf", "QuantitySpec",
    "Context", "SymbolicEnv", "FREE",
]


@dataclass(frozen=True)
class Response:
    """Transfer function ``output/input`` of a signal model (other inputs zero).

    Attributes
    ----------
    model : SignalModel
        The signal equations.
    output : Symbol
        A signal of the model.
    input : Symbol
        An exogenous input of the model.
    """

    model: SignalModel
    output: sp.Symbol
    input: sp.Symbol

    @property
    def origin(self) -> str:
        """Where the quantity comes from, in words (for ``hapticsym show``)."""
        return f"response {self.output}/{self.input} of {self.model.name}"


@dataclass(frozen=True)
class Definition:
    """A definition of the text, ``symbol := expr`` with ``expr`` in text symbols.

    Attributes
    ----------
    expr : sympy expression
        The defining expression, in symbols of the context.
    label : str
        The text's equation number (``"(2.5)"``).
    """

    expr: sp.Basic
    label: str

    @property
    def origin(self) -> str:
        """Where the quantity comes from, in words (for ``hapticsym show``)."""
        return f"definition {self.label}"


@dataclass(frozen=True)
class Solution:
    """The unique value of ``unknown`` for which ``equation`` holds.

    Attributes
    ----------
    equation : sympy Eq
        The equation, in symbols of the context.
    unknown : Symbol
        The symbol solved for (free while the equation is resolved).
    label : str
        The text's reference (``"(3.5)"``).
    """

    equation: sp.Eq
    unknown: sp.Symbol
    label: str

    @property
    def origin(self) -> str:
        """Where the quantity comes from, in words (for ``hapticsym show``)."""
        return f"solution of {self.equation} for {self.unknown} ({self.label})"


@dataclass(frozen=True)
class Alias:
    """Another name for an existing symbol.

    Attributes
    ----------
    target : Symbol
        The symbol this one stands for.
    """

    target: sp.Symbol

    @property
    def origin(self) -> str:
        """Where the quantity comes from, in words (for ``hapticsym show``)."""
        return f"alias of {self.target}"


@dataclass(frozen=True)
class LimitOf:
    """The limit of ``expr`` as every primitive in ``variables`` approaches ``point`` together.

    Symbolically the joint limit of the rational function (:func:`~hapticsym.derivations.algebra.rational.joint_limit`,
    which refuses irregular points); numerically a Richardson extrapolation of the values at
    ``x = u_i t`` and ``2 u_i t`` for a large ``t`` and fixed directions ``u_i``, so the
    numeric route never uses the symbolic limit.

    Attributes
    ----------
    expr : sympy expression
        The quantity whose limit is taken, in symbols of the context.
    variables : tuple of Symbol
        The primitives that approach ``point`` together (free while ``expr`` is resolved).
    point : sympy number
        ``oo`` or ``0`` (the numeric route takes no other point).
    label : str
        The text's reference (``"Proposition 5.4.2"``).
    """

    expr: sp.Basic
    variables: tuple
    point: sp.Basic
    label: str

    @property
    def origin(self) -> str:
        """Where the quantity comes from, in words (for ``hapticsym show``)."""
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
        The context's name (``"haptic"``), by which records and :func:`get_context` refer to it.
    primitives : sequence of Symbol
        Independent transfer functions (and variables) of the model.
    quantities : mapping Symbol -> QuantitySpec
        How each quantity of the text is obtained (:class:`Response`, :class:`Definition`,
        :class:`Solution`, :class:`Alias`, :class:`LimitOf`).
    description : str
        One line naming the model and its conventions.

    Raises
    ------
    InvalidArgument
        A symbol is both a primitive and a quantity.

    See Also
    --------
    hapticsym.derivations.models.context_registry.get_context : the built-in contexts by name.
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
        """The primitives and the quantities of the context."""
        return set(self.primitives) | set(self.quantities)

    def knows(self, sym: sp.Symbol) -> bool:
        """Tell whether ``sym`` is a primitive or a quantity of the context.

        Parameters
        ----------
        sym : Symbol
            The symbol.

        Returns
        -------
        bool
            True for a primitive or a quantity.
        """
        return sym in self.quantities or sym in self.primitives

    def expr(self, sym: sp.Symbol) -> sp.Basic:
        """Exact expression of ``sym`` in the primitives (cached).

        Parameters
        ----------
        sym : Symbol
            A quantity (or primitive, returned as is) of the context.

        Returns
        -------
        sympy expression
            The quantity in the primitives.

        Raises
        ------
        DerivationError
            A :class:`Solution` has not exactly one solution, or a limit is irregular.
        CyclicDefinition
            The quantity is defined in terms of itself.
        """
        return self._plain.expr(sym)

    def env(self, given: Mapping | None = None) -> SymbolicEnv:
        """Return the symbolic evaluator with the substitutions ``given`` (cached per substitution).

        Parameters
        ----------
        given : mapping Symbol -> expression or FREE, optional
            Overrides: a primitive or quantity replaced by an expression (``P := 1/s**2``), or kept as
            a free variable (:data:`FREE`).

        Returns
        -------
        SymbolicEnv
            The evaluator (the same object for equal substitutions).
        """
        if not given:
            return self._plain
        key = tuple(sorted(((k, v) for k, v in dict(given).items()), key=lambda kv: sp.default_sort_key(kv[0])))
        envs = self.__dict__.setdefault("_envs", {})
        env = envs.get(key)
        if env is None:
            env = envs[key] = SymbolicEnv(self, dict(key))
        return env

    def to_primitives(self, expr: sp.Basic, given: Mapping | None = None) -> sp.Basic:
        """Substitute every quantity of ``expr`` by its expression in the primitives.

        Parameters
        ----------
        expr : sympy expression
            An expression in symbols of the context.
        given : mapping Symbol -> expression or FREE, optional
            Overrides, as for :meth:`env`.

        Returns
        -------
        sympy expression
            ``expr`` in the primitives (and the free symbols it keeps).
        """
        return self.env(given).resolve(expr)

    def dependencies(self, sym: sp.Symbol) -> frozenset:
        """Primitives (and free variables such as ``s``) a symbol depends on, read off the structure.

        Parameters
        ----------
        sym : Symbol
            A symbol; one the context does not define depends on itself only.

        Returns
        -------
        frozenset of Symbol
            The symbols ``sym`` depends on (cached), without computing its expression.
        """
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
        """Say where a symbol comes from (for ``hapticsym show``).

        Parameters
        ----------
        sym : Symbol
            A primitive or a quantity of the context.

        Returns
        -------
        str
            ``"primitive"``, or the :attr:`origin` of the quantity's specification.

        Raises
        ------
        KeyError
            ``sym`` is not known to the context.
        """
        if sym in self.primitives:
            return "primitive"
        return self.quantities[sym].origin


def _explicit(expr):
    """Turn an unevaluated matrix expression as printed (``(I - P C)^{-1} P``, (6.3)) into an explicit matrix."""
    if isinstance(expr, sp.MatrixExpr) and not isinstance(expr, sp.MatrixBase):
        return sp.ImmutableMatrix(expr.as_explicit())
    return expr


def _derivative_placeholders(expr: sp.Basic) -> list[sp.Derivative]:
    return sorted(expr.atoms(sp.Derivative), key=sp.default_sort_key)


#: the marker of a symbol not yet in an environment's cache (a cached value may be anything, even None)
_MISSING = object()


def _memoized(env, sym: sp.Symbol):
    """Compute ``env._compute(sym)``, cached in ``env._cache``.

    A symbol met again while it is being computed is a substitution in terms of itself
    (``CyclicDefinition``); shared by the symbolic and the numeric environment.
    """
    cache = env._cache
    got = cache.get(sym, _MISSING)
    if got is not _MISSING:
        return got
    if sym in env._active:
        raise CyclicDefinition(f"context {env.context.name!r}: {sym} is defined in terms of itself")
    env._active.add(sym)
    try:
        out = env._compute(sym)
    finally:
        env._active.discard(sym)
    cache[sym] = out
    return out


class SymbolicEnv:
    """Resolve text symbols to exact expressions in the primitives of a context.

    Made by :meth:`Context.env` (which caches one per substitution).

    Parameters
    ----------
    context : Context
        The model.
    overrides : mapping Symbol -> expression or FREE, optional
        Primitives or quantities replaced by an expression, or kept free (:data:`FREE`).
    """

    def __init__(self, context: Context, overrides: Mapping | None = None) -> None:
        self.context = context
        self.overrides = dict(overrides or {})
        self._cache: dict[sp.Symbol, sp.Basic] = {}
        self._active: set[sp.Symbol] = set()

    def with_overrides(self, extra: Mapping) -> SymbolicEnv:
        """Return the evaluator of the same context with more overrides.

        Parameters
        ----------
        extra : mapping Symbol -> expression or FREE
            Overrides added to (and replacing) the current ones.

        Returns
        -------
        SymbolicEnv
            The context's cached evaluator for the merged overrides.
        """
        merged = dict(self.overrides)
        merged.update(extra)
        return self.context.env(merged)

    def expr(self, sym: sp.Symbol) -> sp.Basic:
        """Exact expression of ``sym`` in the primitives, under the overrides (cached).

        Parameters
        ----------
        sym : Symbol
            Any symbol; one the context does not define (and no override names) is returned as is.

        Returns
        -------
        sympy expression
            The expression.

        Raises
        ------
        DerivationError
            A :class:`Solution` has not exactly one solution, or a limit is irregular.
        CyclicDefinition
            The symbol is defined (or overridden) in terms of itself.
        """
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
            return cancel(self.resolve(spec.expr))
        if isinstance(spec, Response):
            tf = spec.model.response(spec.output, spec.input)
            sub = {b: self.expr(b) for b in spec.model.blocks}
            return cancel(tf.xreplace(sub))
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
            sols = [cancel(x) for x in sols if not is_identically_zero(den.subs(spec.unknown, x))]
            if len(sols) != 1:
                raise DerivationError(
                    f"solution of {format_value(spec.equation)} for {spec.unknown} ({spec.label}): expected one "
                    f"solution, found {len(sols)}: {format_value(sols)}", equation=spec.equation, solutions=sols)
            return sols[0]
        raise DerivationError(f"unknown quantity specification {spec!r}")  # pragma: no cover

    def resolve(self, expr: sp.Basic) -> sp.Basic:
        """Replace every known symbol of ``expr`` by its expression in the primitives.

        Matrix expressions are made explicit first and resolved entry by entry; derivatives are taken
        after their argument is resolved.

        Parameters
        ----------
        expr : sympy expression or matrix
            An expression in symbols of the context.

        Returns
        -------
        sympy expression or matrix
            ``expr`` in the primitives.
        """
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
