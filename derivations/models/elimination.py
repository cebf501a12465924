"""Elimination: a quantity of the text written in chosen coordinates.

:func:`express` writes a quantity in *coordinates* (other quantities and primitives) by
eliminating the primitives that are not coordinates.  ``Theta`` in terms of ``(P, S, R_d)`` is
obtained by solving ``S = 1/(1 + P C)`` for ``C`` and substituting into ``Theta(P, C, R_d)``; the
result is the identity (3.3), computed rather than typed.  The recipes of
:mod:`hapticsym.derivations.recipes` start from such anchor identities.
"""

from __future__ import annotations

import functools
import itertools
from collections.abc import Iterable, Mapping

import sympy as sp

from hapticsym.derivations.algebra.rational import cancel, is_identically_zero
from hapticsym.derivations.errors import DerivationError, NonRationalError, format_value
from hapticsym.derivations.models.context import Context
from hapticsym.derivations.symbols import omega, s

__all__ = ["express", "tidy", "rhs_coordinates", "vanishes"]


def vanishes(expr: sp.Basic) -> bool:
    """Tell whether a rational expression is identically zero (or undefined).

    Parameters
    ----------
    expr : sympy expression
        The expression; one that is not rational, or undefined, counts as vanishing.

    Returns
    -------
    bool
        True when :func:`~hapticsym.derivations.algebra.rational.is_identically_zero` says so or raises.
    """
    try:
        return is_identically_zero(expr)
    except (DerivationError, NonRationalError):
        return True


def tidy(expr: sp.Basic) -> sp.Basic:
    """Pick the shortest of the cancelled, factored and expanded forms of ``expr`` (all exactly equal).

    Parameters
    ----------
    expr : sympy expression or matrix
        The expression (a matrix is tidied entry by entry).

    Returns
    -------
    sympy expression or matrix
        The form with the fewest operations (then the shortest string); a constant is simplified
        (floats made rational, radicals rationalized).

    Examples
    --------
    >>> x = sp.Symbol("x")
    >>> tidy((x**2 - 1) / (x - 1))
    x + 1
    """
    if isinstance(expr, sp.MatrixBase):
        return expr.applyfunc(tidy)
    expr = sp.sympify(expr)
    if not expr.free_symbols:
        return sp.nsimplify(expr) if expr.has(sp.Float) else sp.radsimp(expr) if expr.has(sp.Pow) else expr
    candidates = [cancel(expr), sp.factor(expr)]
    try:
        candidates.append(sp.expand(cancel(expr)))
    except sp.PolynomialError:  # pragma: no cover - defensive
        pass
    return min(candidates, key=lambda e: (sp.count_ops(e), len(str(e))))


def express(context: Context, target: sp.Basic, coordinates: Iterable[sp.Symbol],
            given: Mapping | None = None, eliminate: Iterable[sp.Symbol] | None = None,
            named: Mapping[sp.Symbol, sp.Basic] | None = None) -> sp.Basic:
    """Write ``target`` in the given coordinates by eliminating the other primitives.

    Parameters
    ----------
    context : Context
        The model.
    target : sympy expression
        The quantity to write, in text symbols.
    coordinates : iterable of Symbol
        Symbols kept in the result (quantities or primitives).
    given : mapping, optional
        Substitutions applied first.
    eliminate : iterable of Symbol, optional
        The primitives to solve for; by default every combination of the right
        size is tried until one eliminates everything that is not a coordinate.
    named : mapping Symbol -> expression, optional
        Extra coordinates that stand for expressions (``rho := Theta_c/Theta_o``).

    Returns
    -------
    sympy expression
        ``target`` in the coordinates (and ``s``, ``omega``), cancelled.

    Raises
    ------
    DerivationError
        If no elimination writes ``target`` in the coordinates alone.
    """
    env = context.env(given)
    coords = list(coordinates)
    named = dict(named or {})
    target_p = env.resolve(target)
    defining = []
    for c in coords:
        if c in context.quantities and c not in env.overrides:
            defining.append((c, env.expr(c)))
    for c, e in named.items():
        defining.append((c, env.resolve(e)))
    allowed = set(coords) | set(named) | {s, omega}
    prims = set(context.primitives)

    def leftover(e: sp.Basic) -> set:
        return (e.free_symbols & prims) - allowed

    if not defining:
        res = cancel(target_p)
        if leftover(res):
            raise DerivationError(
                f"{format_value(target)} depends on {sorted(map(str, leftover(res)))}, which are not coordinates "
                f"{coords}", target=target)
        return res
    involved = set(target_p.free_symbols)
    for _, e in defining:
        involved |= e.free_symbols
    candidates_pool = sorted((involved & prims) - allowed, key=sp.default_sort_key)
    if eliminate is not None:
        combos = [tuple(eliminate)]
    else:
        combos = list(itertools.combinations(candidates_pool, len(defining)))
    if not combos:
        raise DerivationError(f"nothing to eliminate to write {format_value(target)} in {coords}", target=target)
    res = _first_elimination(combos, defining, target_p, leftover)
    if res is not None:
        return res
    raise DerivationError(
        f"could not write {format_value(target)} in the coordinates {coords + list(named)} "
        f"(tried eliminating {combos})", target=target
    )


def _first_elimination(combos: list, defining: list, target_p: sp.Basic, leftover) -> sp.Basic | None:
    """Substitute into ``target_p`` the first elimination of ``combos`` that works; None when none does.

    An elimination works when it solves ``defining`` uniquely and leaves no primitive outside the
    coordinates (``leftover`` of the result empty).
    """
    equations = tuple(sp.numer(sp.together(c - e)) for c, e in defining)
    dens = tuple(sp.denom(sp.together(c - e)) for c, e in defining)
    for combo in combos:
        sol = _unique_solution(equations, dens, tuple(combo))
        if sol is None:
            continue
        res = cancel(target_p.xreplace(sol), together=True)
        if not leftover(res):
            return res
    return None


@functools.lru_cache(maxsize=512)
def _unique_solution(equations: tuple, dens: tuple, combo: tuple) -> dict | None:
    """The unique solution of ``equations = 0`` for ``combo`` off the zeros of ``dens``, or None.

    Cached: the entries of a matrix quantity ((6.3)-(6.6), Figure 5.2) are written in the same
    coordinates one by one, on the same system of equations.
    """
    sols = _linear_chain(list(equations), list(combo))
    if sols is None:
        try:
            sols = sp.solve(list(equations), list(combo), dict=True, simplify=False, check=False)
        except (NotImplementedError, sp.PolynomialError):
            return None
    # drop spurious solutions that make a defining equation's denominator vanish
    sols = [sol for sol in sols if not any(vanishes(d.xreplace(sol)) for d in dens)]
    if len(sols) != 1 or set(sols[0]) != set(combo):
        return None
    return sols[0]


def _linear_chain(equations: list, unknowns: list) -> list[dict] | None:
    """The solution of polynomial equations that can be solved one unknown at a time, each linearly.

    Closed-loop maps are linear-fractional in each block: most eliminations pick an equation of
    degree one in some unknown, solve it, substitute, and go on, without the Groebner basis that
    ``sp.solve`` computes for a system that is not linear jointly.  The solution is then unique
    (where the coefficients solved by do not vanish), as ``sp.solve`` finds it.  None when at some
    step no equation is of degree one in a remaining unknown (``sp.solve`` decides then).
    """
    eqs, todo, sol = list(equations), list(unknowns), {}
    while todo:
        step = _linear_step(eqs, todo)
        if step is None:
            return None
        i, x, value = step
        sol = {k: cancel(v.xreplace({x: value})) for k, v in sol.items()}
        sol[x] = value
        eqs = [sp.numer(sp.together(e.xreplace({x: value}))) for j, e in enumerate(eqs) if j != i]
        todo.remove(x)
    if any(not vanishes(e) for e in eqs):
        return []  # more equations than unknowns, not all satisfied
    return [sol]


def _linear_step(eqs: list, todo: list) -> tuple | None:
    """``(index, unknown, value)`` for the first equation of degree one in a remaining unknown."""
    for i, e in enumerate(eqs):
        for x in todo:
            if not e.has(x):
                continue
            try:
                p = sp.Poly(e, x)
            except sp.PolynomialError:
                continue
            if p.degree() != 1:
                continue
            a, b = p.all_coeffs()
            if vanishes(a):
                continue
            return i, x, cancel(-b / a)
    return None


def rhs_coordinates(context: Context, rhs: sp.Basic, given: Mapping) -> list[sp.Symbol]:
    """List the symbols of a printed right-hand side that serve as coordinates for :func:`express`.

    Parameters
    ----------
    context : Context
        The model.
    rhs : sympy expression or matrix
        The right-hand side as printed.
    given : mapping
        Substitutions of the record; their symbols are not coordinates.

    Returns
    -------
    list of Symbol
        The symbols of ``rhs`` known to the context and not in ``given``, sorted.
    """
    syms = rhs.free_symbols if not isinstance(rhs, sp.MatrixBase) else set().union(
        *(e.free_symbols for e in rhs))
    return sorted((x for x in syms if context.knows(x) and x not in given), key=sp.default_sort_key)
