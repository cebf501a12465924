"""Conversions between the exact sympy transfer functions of the derivations and python-control.

The one module for the two directions (:func:`to_control`, :func:`from_control`), exported from
:mod:`hapticsym.derivations`; :mod:`hapticsym.derivations.models.coupler` re-exports them under
their former address.  Reading foreign systems (python-control ``TransferFunction`` and
``StateSpace``, ``sympy.physics.control`` systems, ``(num, den)`` pairs) is done by
:func:`~hapticsym.derivations.validation.read_foreign`, which every derivation's argument
validation (:func:`~hapticsym.derivations.validation.as_transfer_function`) goes through.

Floats become the decimals they denote by default, as in sympy's ``nsimplify(x, rational=True)``:
``control.tf([1], [0.05, 0.8, 0])`` is read as ``1/(s**2/20 + 4*s/5)``, not with the 17-digit
integers of the binary value of ``0.05``; ``exact=True`` keeps the binary value (see
:func:`~hapticsym.derivations.validation.exact_number` for the tolerance: 15 significant digits).
"""

from __future__ import annotations

from typing import TYPE_CHECKING, TypeAlias

import sympy as sp

from hapticsym.derivations.algebra.rational import cancel
from hapticsym.derivations.symbols import s
from hapticsym.derivations.validation import TransferFunctionLike, as_transfer_function

if TYPE_CHECKING:  # pragma: no cover - names for the annotations only
    import control

__all__ = ["to_control", "from_control", "like_inputs", "is_control_system", "TransferFunctionOut",
           "TransferMatrixOut"]

#: what a derivation returns for a transfer function: sympy, or python-control when it went in (:func:`like_inputs`)
TransferFunctionOut: TypeAlias = "sp.Basic | control.TransferFunction"
#: what a derivation returns for a matrix of them: a sympy Matrix, or a MIMO python-control ``TransferFunction``
TransferMatrixOut: TypeAlias = "sp.MatrixBase | control.TransferFunction"


def is_control_system(x: object) -> bool:
    """True for a python-control ``TransferFunction`` or ``StateSpace`` (SISO or MIMO), without importing control.

    Parameters
    ----------
    x : object
        Any value.

    Returns
    -------
    bool
        Whether ``x`` is one of the two rational system classes of python-control.

    Examples
    --------
    >>> import control
    >>> is_control_system(control.tf([1], [1, 1])), is_control_system(1/s)
    (True, False)
    """
    module = type(x).__module__ or ""
    return (module == "control" or module.startswith("control.")) and type(x).__name__ in (
        "TransferFunction", "StateSpace")


_is_control_system = is_control_system


def _monic_coefficients(expr: sp.Basic, var: sp.Symbol) -> tuple[list[float], list[float]]:
    """Float coefficients of ``expr`` cancelled, over a monic denominator (highest power first)."""
    num, den = sp.fraction(cancel(sp.sympify(expr), together=True))
    pn, pd = sp.Poly(num, var), sp.Poly(den, var)
    lead = pd.LC()
    return [float(c / lead) for c in pn.all_coeffs()], [float(c / lead) for c in pd.all_coeffs()]


def like_inputs(result: sp.Basic, *inputs: object, var: sp.Symbol = s) -> object:
    """``result`` in the kind of the inputs: python-control out where python-control went in.

    As numpy returns arrays for arrays and sympy expressions for expressions, a derivation given a
    python-control ``TransferFunction`` or ``StateSpace`` returns a python-control
    ``TransferFunction`` (:func:`to_control`: cancelled, monic denominator; a matrix result
    becomes a MIMO ``TransferFunction``); given only sympy (or numbers, strings, pairs) it returns
    sympy.  A result with symbols other than ``var`` (a parametric design) stays sympy, since
    python-control has no symbolic coefficients.

    Parameters
    ----------
    result : sympy.Basic
        The exact result: a rational function of ``var`` or a matrix of them.
    *inputs : object
        The arguments the result was derived from (nested lists and matrices are searched).
    var : sympy.Symbol, optional
        The Laplace variable (default ``s``).

    Returns
    -------
    sympy.Basic or control.TransferFunction
        ``result`` unchanged, or converted.

    Examples
    --------
    >>> import control
    >>> like_inputs(1/(2*s + 2), control.tf([1], [1, 0])).den[0][0]
    array([1., 1.])
    >>> like_inputs(1/(2*s + 2), 1/s)
    1/(2*s + 2)
    """
    def has_control(x: object) -> bool:
        if _is_control_system(x):
            return True
        if isinstance(x, (list, tuple)):
            return any(has_control(e) for e in x)
        return False

    if not any(has_control(x) for x in inputs) or sp.sympify(result).free_symbols - {var}:
        return result
    import control

    if isinstance(result, sp.MatrixBase):
        pairs = [[_monic_coefficients(e, var) for e in row] for row in result.tolist()]
        return control.tf([[p[0] for p in row] for row in pairs], [[p[1] for p in row] for row in pairs])
    num, den = _monic_coefficients(result, var)
    return control.tf(num, den)


def to_control(expr: TransferFunctionLike, var: sp.Symbol = s) -> control.TransferFunction:
    """A rational transfer function as a python-control ``TransferFunction`` (float coefficients).

    The result is normalized as python-control's ``minreal`` leaves it: common factors cancelled
    and the denominator monic (leading coefficient 1), so that ``to_control`` of equal functions
    gives equal coefficient arrays whatever the scaling of the input.

    Parameters
    ----------
    expr : TransferFunctionLike
        A rational function of ``var`` (any input of
        :func:`~hapticsym.derivations.validation.as_transfer_function`, a python-control system
        included), without other symbols.
    var : sympy.Symbol, optional
        The Laplace variable (default ``s``).

    Returns
    -------
    control.TransferFunction
        With the exact coefficients rounded to float.

    Raises
    ------
    InvalidArgument, InvalidTransferFunction
        If ``expr`` is not a rational function of ``var`` alone (see
        :func:`~hapticsym.derivations.validation.as_transfer_function`).

    Examples
    --------
    >>> G = to_control(1/(2*s + 4))
    >>> G.num[0][0], G.den[0][0]
    (array([0.5]), array([1., 2.]))
    """
    import control

    nc, dc = _monic_coefficients(as_transfer_function(expr, "transfer function", var=var), var)
    return control.tf(nc, dc)


def from_control(tf: control.TransferFunction | control.StateSpace, var: sp.Symbol = s,
                 exact: bool = False) -> sp.Basic:
    """A SISO python-control system as an exact sympy rational function.

    Floats are read as the decimals they denote (``0.05 -> 1/20``, to 15 significant digits, as
    sympy's ``nsimplify(x, rational=True)``), or with ``exact=True`` at their exact binary value
    (``Rational(0.05)``, as ``nsimplify(..., rational_conversion="exact")``).

    Parameters
    ----------
    tf : control.TransferFunction or control.StateSpace
        SISO, continuous time (a ``StateSpace`` is converted exactly: ``C (sI - A)^-1 B + D``).
    var : sympy.Symbol, optional
        The Laplace variable of the result (default ``s``).
    exact : bool, optional
        Keep the exact binary value of every float coefficient (default False: its decimal).

    Returns
    -------
    sympy.Basic
        The exact rational function.

    Raises
    ------
    InvalidArgument
        A MIMO or discrete-time system, another kind of object, or unreadable coefficients.

    Examples
    --------
    >>> import control
    >>> from_control(control.tf([1], [0.05, 0.8, 0]))
    1/(s**2/20 + 4*s/5)
    >>> from_control(control.tf([1], [1, 0.5]), exact=True)
    1/(s + 1/2)
    """
    return as_transfer_function(tf, "transfer function", var=var, exact=exact)
