"""Exact arithmetic in the field ``QQ(s)`` of rational functions with rational coefficients.

Used where many exact evaluations of one expression tree are needed: the pole-location checks on
random plants (:mod:`hapticsym.checks`) and the exact cancellation of parametric kernels
(:mod:`hapticsym.numeric.rational`).
"""

from __future__ import annotations

from fractions import Fraction

import sympy as sp
from sympy import QQ
from sympy.polys.fields import field

from hapticsym.derivations.errors import InvalidValue, format_value

__all__ = ["QQ_S", "S_GEN", "to_field", "field_coeffs"]

#: the field QQ(s) (sympy's sparse rational-function field) and its generator s
QQ_S, S_GEN = field("s", QQ)


def to_field(expr: sp.Basic, values: dict, memo: dict | None = None) -> object:
    """Evaluate a sympy expression tree over QQ(s) with field values for its symbols.

    Supports sums, products, integer powers, rational numbers and symbols.

    Parameters
    ----------
    expr : sympy expression
        The tree to evaluate.
    values : dict
        Symbol -> element of :data:`QQ_S` (e.g. ``QQ_S(S_GEN + 1)``) for every symbol of ``expr``.
    memo : dict, optional
        Cache of sub-expression -> value, shared between several calls with the same ``values``.

    Returns
    -------
    element of QQ_S
        The value of ``expr``.

    Raises
    ------
    InvalidValue
        ``expr`` contains anything else (a function, a non-integer power, a float).
    KeyError
        A symbol of ``expr`` has no value.

    Examples
    --------
    >>> P = sp.Symbol("P")
    >>> to_field(1 / (1 + P), {P: 1 / S_GEN})
    s/(s + 1)
    """
    if memo is None:
        memo = {}
    got = memo.get(expr)
    if got is not None:
        return got
    if expr.is_Symbol:
        out = values[expr]
    elif expr.is_Rational:
        out = QQ_S(QQ(int(expr.p), int(expr.q)))
    elif expr.is_Add:
        out = QQ_S(0)
        for a in expr.args:
            out = out + to_field(a, values, memo)
    elif expr.is_Mul:
        out = QQ_S(1)
        for a in expr.args:
            out = out * to_field(a, values, memo)
    elif expr.is_Pow and expr.exp.is_Integer:
        base = to_field(expr.base, values, memo)
        k = int(expr.exp)
        out = base**k if k >= 0 else (1 / base) ** (-k)
    else:
        raise InvalidValue(f"cannot evaluate {format_value(expr)} over QQ(s): only sums, products, integer powers, "
                           "rationals and symbols", expr=expr)
    memo[expr] = out
    return out


def field_coeffs(poly) -> list[Fraction]:
    """Dense coefficients (highest power first) of a polynomial of QQ(s), as Fractions.

    Parameters
    ----------
    poly : polynomial over QQ
        The numerator or denominator of an element of :data:`QQ_S` (``value.numer``, ``value.denom``).

    Returns
    -------
    list of Fraction
        The coefficients, highest power first.

    Examples
    --------
    >>> field_coeffs((S_GEN**2 + 3).numer)
    [Fraction(1, 1), Fraction(0, 1), Fraction(3, 1)]
    """
    return [Fraction(int(c.numerator), int(c.denominator)) for c in poly.to_dense()]
