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

from typing import TYPE_CHECKING

import sympy as sp

from hapticsym.derivations.algebra.rational import cancel
from hapticsym.derivations.symbols import s
from hapticsym.derivations.validation import TransferFunctionLike, as_transfer_function

if TYPE_CHECKING:  # pragma: no cover - names for the annotations only
    import control

__all__ = ["to_control", "from_control"]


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

    e = as_transfer_function(expr, "transfer function", var=var)
    num, den = sp.fraction(cancel(e, together=True))
    pn, pd = sp.Poly(num, var), sp.Poly(den, var)
    lead = pd.LC()
    nc = [float(c / lead) for c in pn.all_coeffs()]
    dc = [float(c / lead) for c in pd.all_coeffs()]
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
