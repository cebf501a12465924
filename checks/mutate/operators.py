"""The five mutation operators on one expression: flip sign, swap symbols, reciprocal, drop factor, perturb constant.

Each operator turns an expression into its single-step mutants, as ``(change, new expression)``
pairs; :func:`mutate_expression` applies all five, entry by entry for a matrix, leaves out the
mutants that change nothing or divide by zero, and sorts the rest (sympy's order of arguments
depends on its cache: the sort makes the mutants reproducible).  Where in a form the operators
act is the business of :mod:`hapticsym.checks.mutate.sites`.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable, Iterable, Sequence

import sympy as sp

from hapticsym.derivations.algebra.rational import is_infinite

__all__ = ["OPERATORS", "mutate_expression"]

OPERATORS = ("flip sign", "swap symbols", "reciprocal", "drop factor", "perturb constant")

_PERTURB = sp.Rational(11, 10)

#: one mutant: the change in words and the new expression
Change = tuple[str, sp.Basic]


def _unique(nodes: Iterable[sp.Basic]) -> list:
    seen, out = set(), []
    for n in nodes:
        if n not in seen:
            seen.add(n)
            out.append(n)
    return out


def _flip_sign(e: sp.Basic, _others) -> list[Change]:
    adds = _unique(n for n in sp.preorder_traversal(e) if n.is_Add)
    if not adds:
        return [(f"{sp.sstr(e)} -> {sp.sstr(-e)}", -e)]
    out = []
    for a in adds:
        for t in a.args:
            new = sp.Add(*[-x if x is t else x for x in a.args])
            out.append((f"term {sp.sstr(t)} -> {sp.sstr(-t)}", e.xreplace({a: new})))
    return out


def _symbols(e: sp.Basic) -> list[sp.Symbol]:
    return sorted(e.free_symbols, key=sp.default_sort_key)


def _swap(e: sp.Basic, others, compatible=None) -> list[Change]:
    ok = compatible or (lambda a, b: True)
    syms = _symbols(e)
    if len(syms) >= 2:
        return [(f"{a} <-> {b}", e.xreplace({a: b, b: a})) for a, b in itertools.combinations(syms, 2) if ok(a, b)]
    if len(syms) == 1:
        a = syms[0]
        return [(f"{a} -> {b}", e.xreplace({a: b})) for b in others if b != a and ok(a, b)]
    return []


def _reciprocal(e: sp.Basic, _others) -> list[Change]:
    return [(f"{x} -> 1/{x}", e.xreplace({x: 1 / x})) for x in _symbols(e)]


def _drop_factor(e: sp.Basic, _others) -> list[Change]:
    out = []
    for m in _unique(n for n in sp.preorder_traversal(e) if n.is_Mul):
        for i, a in enumerate(m.args):
            rest = sp.Mul(*(m.args[:i] + m.args[i + 1:]))
            out.append((f"drop {sp.sstr(a)} from {sp.sstr(m)}", e.xreplace({m: rest})))
    return out


def _perturbed(c: sp.Number) -> sp.Number:
    if c == 0:
        return sp.Rational(1, 10)
    if isinstance(c, sp.Float):
        return sp.Float(c * sp.Float("1.1"), 15)
    return c * _PERTURB


def _perturb_constant(e: sp.Basic, _others) -> list[Change]:
    if is_infinite(e):
        return [(f"{e} -> 1", sp.Integer(1))]
    if e.is_Number:
        c = _perturbed(e)
        return [(f"{sp.sstr(e)} -> {sp.sstr(c)}", c)]
    out = []
    for parent in _unique(n for n in sp.preorder_traversal(e) if n.is_Add or n.is_Mul):
        for i, c in enumerate(parent.args):
            if c.is_Number and c.is_finite:
                args = list(parent.args)
                args[i] = _perturbed(c)
                out.append((f"constant {sp.sstr(c)} -> {sp.sstr(args[i])} in {sp.sstr(parent)}",
                            e.xreplace({parent: parent.func(*args)})))
    if not out and not any(a.is_Float for a in e.atoms(sp.Number)):
        out.append((f"implicit coefficient 1 -> {_PERTURB}", _PERTURB * e))
    return out


_OPERATOR_FUNCS: dict[str, Callable] = {
    "flip sign": _flip_sign, "swap symbols": _swap, "reciprocal": _reciprocal,
    "drop factor": _drop_factor, "perturb constant": _perturb_constant,
}


def _mutate_matrix(m: sp.ImmutableMatrix, others, compatible) -> dict[str, list[Change]]:
    """The mutants of a matrix: every mutant of one entry, the other entries kept."""
    out: dict[str, list] = {}
    for op in OPERATORS:
        out[op] = []
        for i, j in itertools.product(range(m.rows), range(m.cols)):
            for change, new in mutate_expression(m[i, j], others, compatible)[op]:
                mm = sp.Matrix(m)
                mm[i, j] = new
                out[op].append((f"entry ({i + 1},{j + 1}): {change}", sp.ImmutableMatrix(mm)))
    return out


def mutate_expression(expr: sp.Basic, others: Sequence[sp.Symbol] = (),
                      compatible: Callable[[sp.Symbol, sp.Symbol], bool] | None = None,
                      ) -> dict[str, list[tuple[str, sp.Basic]]]:
    """Every single-step mutant of ``expr``, per operator, as ``(change, new expression)`` pairs.

    Matrices are mutated one entry at a time.  Mutants equal to ``expr`` are left out, and so are
    mutants that divide by zero (``zoo`` or ``nan`` where ``expr`` had none); the rest are sorted
    by their description.

    Parameters
    ----------
    expr : sympy expression or matrix
        The derived part to mutate.
    others : sequence of Symbol
        The symbols a lone symbol may be replaced by (``swap symbols``).
    compatible : callable ``(a, b) -> bool``, optional
        Which symbols may trade places (a swap of a transfer function with a real parameter
        states nothing); by default every pair may.

    Returns
    -------
    dict
        For each name of :data:`OPERATORS`, the list of ``(change, new expression)`` pairs.

    Examples
    --------
    >>> import sympy as sp
    >>> P, S, R_d = sp.symbols("P S R_d")
    >>> mutate_expression(P*S/R_d - 1)["flip sign"]
    [('term -1 -> 1', P*S/R_d + 1), ('term P*S/R_d -> -P*S/R_d', -P*S/R_d - 1)]
    >>> [change for change, _ in mutate_expression(P*S/R_d - 1)["swap symbols"]]  # P <-> S changes nothing
    ['P <-> R_d', 'R_d <-> S']
    """
    expr = sp.sympify(expr)
    if isinstance(expr, sp.MatrixBase):
        return _mutate_matrix(sp.ImmutableMatrix(expr), others, compatible)
    out: dict[str, list] = {}
    for op in OPERATORS:
        try:
            cands = _swap(expr, others, compatible) if op == "swap symbols" else _OPERATOR_FUNCS[op](expr, others)
        except (TypeError, ValueError, ZeroDivisionError):  # pragma: no cover - sympy refusing an odd node
            cands = []
        # a mutant that divides by zero states nothing: leave it out
        bad = (sp.zoo, sp.nan) if not expr.has(sp.zoo, sp.nan) else ()
        kept = [(c, new) for c, new in cands if new != expr and not (bad and new.has(*bad))]
        # sympy's order of arguments depends on its cache: sort, so that the mutants are reproducible
        out[op] = sorted(kept, key=lambda cn: (cn[0], sp.srepr(cn[1])))
    return out
