"""Argument validation in one place, with messages that show the bad value.

Public functions call these helpers before any sympy work, so bad input
produces a specific :class:`~hapticsym.derivations.errors.HapticsymError`
rather than a traceback from deep inside sympy.
"""

from __future__ import annotations

from collections.abc import Iterable
from fractions import Fraction

import sympy as sp

from hapticsym.derivations.algebra.rational import require_rational
from hapticsym.derivations.errors import (
    ImproperTransferFunctionError,
    InvalidArgument,
    InvalidSeedError,
    InvalidValue,
    NonRationalError,
    WrongSymbolError,
)
from hapticsym.derivations.symbols import s as s_default

__all__ = [
    "as_transfer_function", "relative_degree", "validate_seed", "validate_positive_int",
    "exact_number",
]


def exact_number(c) -> sp.Basic:
    """A real or complex coefficient as an exact sympy number (floats at their exact binary value)."""
    if isinstance(c, Fraction):
        return sp.Rational(c.numerator, c.denominator)
    if isinstance(c, bool):
        raise InvalidArgument(f"coefficient {c!r} is a bool, expected a number")
    if isinstance(c, int):
        return sp.Integer(c)
    if isinstance(c, float):
        if c != c or c in (float("inf"), float("-inf")):
            raise InvalidArgument(f"coefficient {c!r} is not finite")
        return sp.Rational(c)
    if isinstance(c, complex):
        return exact_number(c.real) + sp.I * exact_number(c.imag)
    try:
        import numpy as np

        if isinstance(c, np.generic):
            return exact_number(c.item())
    except ImportError:  # pragma: no cover
        pass
    cs = sp.sympify(c)
    if not cs.is_number:
        raise InvalidArgument(f"coefficient {c!r} is not a number")
    return sp.nsimplify(cs, rational=True) if cs.has(sp.Float) else cs


def _from_control(tf, var: sp.Symbol) -> sp.Basic:
    """A SISO python-control TransferFunction as an exact rational function in ``var``."""
    try:
        num = tf.num[0][0] if hasattr(tf, "num_array") or isinstance(tf.num, list) else tf.num
        den = tf.den[0][0] if hasattr(tf, "den_array") or isinstance(tf.den, list) else tf.den
    except (AttributeError, IndexError, TypeError):
        raise InvalidArgument(f"cannot read coefficients of {tf!r}") from None
    if getattr(tf, "ninputs", 1) != 1 or getattr(tf, "noutputs", 1) != 1:
        raise InvalidArgument(f"expected a SISO transfer function, got {tf.noutputs}x{tf.ninputs}")
    if getattr(tf, "dt", 0) not in (0, None):
        raise InvalidArgument(f"expected a continuous-time transfer function, got dt={tf.dt}")
    n = sum(exact_number(c) * var**k for k, c in enumerate(reversed(list(num))))
    d = sum(exact_number(c) * var**k for k, c in enumerate(reversed(list(den))))
    if d == 0:
        raise InvalidArgument(f"{tf!r} has a zero denominator")
    return n / d


def as_transfer_function(x: object, name: str = "transfer function", var: sp.Symbol = s_default,
                         parameters: Iterable[sp.Symbol] = (), proper: bool = False,
                         strictly_proper: bool = False) -> sp.Basic:
    """Validate and convert a transfer function to an exact sympy rational function of ``var``.

    Parameters
    ----------
    x : sympy expression, number, str, or python-control ``TransferFunction``
    name : str
        Used in error messages (``"P"``).
    var : Symbol
        The Laplace variable (default ``s``).
    parameters : iterable of Symbol
        Other symbols allowed in the coefficients.
    proper, strictly_proper : bool
        Require degree(num) <= degree(den) (or <).

    Returns
    -------
    sympy expression

    Raises
    ------
    InvalidArgument
        ``x`` cannot be read as an expression.
    NonRationalError
        ``x`` is not rational in ``var``.
    WrongSymbolError
        ``x`` depends on a symbol other than ``var`` and ``parameters``.
    ImproperTransferFunctionError
        Properness was required and fails.

    Examples
    --------
    >>> import sympy as sp
    >>> s = sp.Symbol("s")
    >>> as_transfer_function(1/(s**2 + 0.775*s), "P")
    1/(s**2 + 31*s/40)
    """
    if hasattr(x, "num") and hasattr(x, "den") and not isinstance(x, sp.Basic):
        expr = _from_control(x, var)
    else:
        if isinstance(x, bool) or x is None:
            raise InvalidArgument(f"{name} must be a transfer function, got {x!r}")
        try:
            expr = sp.sympify(x)
        except (sp.SympifyError, TypeError, SyntaxError):
            raise InvalidArgument(f"{name} = {x!r} cannot be read as an expression") from None
        if not isinstance(expr, sp.Expr) or getattr(expr, "is_Matrix", False):
            raise InvalidArgument(f"{name} = {x!r} is not a scalar expression")
    allowed = {var} | set(parameters)
    extra = expr.free_symbols - allowed
    if extra:
        raise WrongSymbolError(
            f"{name} = {expr} depends on {sorted(map(str, extra))}; expected a function of {var} only"
            + (f" and parameters {sorted(map(str, parameters))}" if parameters else "")
        )
    try:
        expr = require_rational(expr, name, variables=[var])
    except NonRationalError:
        raise
    if expr.has(sp.zoo, sp.oo, sp.nan):
        raise InvalidArgument(f"{name} = {expr} is not finite")
    _, den = sp.fraction(sp.cancel(sp.together(expr)))
    if den == 0:
        raise InvalidArgument(f"{name} = {expr} has a zero denominator")
    if proper or strictly_proper:
        rd = relative_degree(expr, var)
        if rd < 0 or (strictly_proper and rd == 0):
            need = "strictly proper" if strictly_proper else "proper"
            raise ImproperTransferFunctionError(
                f"{name} = {expr} has relative degree {rd}; a {need} transfer function is required"
            )
    return expr


def relative_degree(expr: sp.Basic, var: sp.Symbol = s_default) -> int:
    """Denominator degree minus numerator degree of a rational function of ``var``."""
    num, den = sp.fraction(sp.cancel(sp.together(sp.sympify(expr))))
    if num == 0:
        raise InvalidArgument("the zero transfer function has no relative degree")
    return sp.Poly(den, var).degree() - sp.Poly(num, var).degree()


def validate_seed(value) -> int:
    """A seed as a non-negative integer; strings of digits are accepted.

    Raises
    ------
    InvalidSeedError
        For anything else (``"abc"``, ``-1``, ``1.5``), naming the value.
    """
    if isinstance(value, bool):
        raise InvalidSeedError(f"seed {value!r} is not a non-negative integer")
    if isinstance(value, int):
        v = value
    elif isinstance(value, str) and value.strip().isdigit():
        v = int(value.strip())
    else:
        raise InvalidSeedError(f"seed {value!r} is not a non-negative integer")
    if v < 0:
        raise InvalidSeedError(f"seed {value!r} is negative; expected a non-negative integer")
    return v


def validate_positive_int(value, name: str) -> int:
    """A positive integer (strings of digits accepted), else :class:`InvalidValue`."""
    v = value
    if isinstance(v, str) and v.strip().isdigit():
        v = int(v.strip())
    if isinstance(v, bool) or not isinstance(v, int) or v < 1:
        raise InvalidValue(f"{name} {value!r} is not a positive integer")
    return v
