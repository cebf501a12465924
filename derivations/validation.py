"""Argument validation of the derivations, in one place, with messages that show the bad value.

Public functions call these helpers before any sympy work, so bad input
produces a specific :class:`~hapticsym.derivations.errors.HapticsymError`
rather than a traceback from deep inside sympy.

The kinds of argument the exact functions take are named here (type aliases, written as strings
so that importing them imports neither python-control nor anything else that is slow):
:data:`TransferFunctionLike`, what :func:`as_transfer_function` reads, and
:data:`TransferMatrixLike`, a 2x2 matrix of them (a coupler (4.2), a controller (5.5)).
The numeric layer names its own in :mod:`hapticsym.numeric.validation`.
"""

from __future__ import annotations

from collections.abc import Iterable
from fractions import Fraction
from typing import TYPE_CHECKING, TypeAlias

import sympy as sp

from hapticsym.derivations.algebra.rational import require_rational
from hapticsym.derivations.errors import (
    ImproperTransferFunctionError,
    InvalidArgument,
    InvalidSeedError,
    InvalidValue,
    WrongSymbolError,
)
from hapticsym.derivations.symbols import s as s_default

if TYPE_CHECKING:  # pragma: no cover - names for the annotations only
    from collections.abc import Sequence

    import control

__all__ = [
    "TransferFunctionLike", "TransferMatrixLike",
    "as_transfer_function", "relative_degree", "validate_seed", "validate_positive_int",
    "exact_number",
]

#: a transfer function in ``s``: a sympy expression, a number, a string sympy parses, or a SISO
#: continuous-time python-control ``TransferFunction`` (what :func:`as_transfer_function` reads)
TransferFunctionLike: TypeAlias = "sp.Expr | int | float | complex | Fraction | str | control.TransferFunction"
#: a 2x2 matrix of transfer functions: a sympy Matrix or nested rows ``[[a, b], [c, d]]``
TransferMatrixLike: TypeAlias = "sp.MatrixBase | Sequence[Sequence[TransferFunctionLike]]"


def exact_number(c: object) -> sp.Basic:
    """A real or complex coefficient as an exact sympy number (floats at their exact binary value).

    Parameters
    ----------
    c : object
        The value to convert: an int, float, complex, ``fractions.Fraction``, numpy scalar or a
        sympy number.

    Returns
    -------
    sympy.Basic
        An exact number (``Integer``, ``Rational``, or a complex combination of them).

    Raises
    ------
    InvalidArgument
        A bool, a non-finite float, or something that is not a number.

    Examples
    --------
    >>> exact_number(0.5), exact_number(2 + 1j)
    (1/2, 2 + I)
    """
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


def _from_control(tf: control.TransferFunction, var: sp.Symbol) -> sp.Basic:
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
    x : object
        The value to validate, a :data:`TransferFunctionLike`: a sympy expression, number, str, or
        SISO continuous-time python-control ``TransferFunction``.
    name : str, optional
        Used in error messages (``"P"``).
    var : sympy.Symbol, optional
        The Laplace variable (default ``s``).
    parameters : iterable of sympy.Symbol, optional
        Other symbols allowed in the coefficients.
    proper : bool, optional
        Require ``degree(num) <= degree(den)``.
    strictly_proper : bool, optional
        Require ``degree(num) < degree(den)``.

    Returns
    -------
    sympy.Basic
        An exact rational function of ``var``.

    Raises
    ------
    InvalidArgument
        ``x`` cannot be read as an expression, is not finite or has a zero denominator; a MIMO or
        discrete-time ``TransferFunction``.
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
    expr = require_rational(expr, name, variables=[var])   # NonRationalError names the non-rational part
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
    """Denominator degree minus numerator degree of a rational function of ``var``.

    Parameters
    ----------
    expr : sympy.Basic
        A rational function of ``var``, not identically zero.
    var : sympy.Symbol, optional
        The variable (default ``s``).

    Returns
    -------
    int
        Negative for an improper function.

    Raises
    ------
    InvalidArgument
        The zero function.

    Examples
    --------
    >>> import sympy as sp
    >>> relative_degree(1/(sp.Symbol("s")**2 + 1))
    2
    """
    num, den = sp.fraction(sp.cancel(sp.together(sp.sympify(expr))))
    if num == 0:
        raise InvalidArgument("the zero transfer function has no relative degree")
    return sp.Poly(den, var).degree() - sp.Poly(num, var).degree()


def validate_seed(value: object) -> int:
    """A seed as a non-negative integer; strings of digits are accepted.

    Parameters
    ----------
    value : object
        The value to validate.

    Returns
    -------
    int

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


def validate_positive_int(value: object, name: str) -> int:
    """A positive integer (strings of digits accepted), else :class:`InvalidValue`.

    Parameters
    ----------
    value : object
        The value to validate.
    name : str
        Its name in the message.

    Returns
    -------
    int

    Raises
    ------
    InvalidValue
        A bool, a non-integer, or an integer below 1.

    Examples
    --------
    >>> validate_positive_int("3", "samples")
    3
    """
    v = value
    if isinstance(v, str) and v.strip().isdigit():
        v = int(v.strip())
    if isinstance(v, bool) or not isinstance(v, int) or v < 1:
        raise InvalidValue(f"{name} {value!r} is not a positive integer")
    return v
