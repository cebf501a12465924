"""The functionals of the sides of integral relations (Chapters 7-8) that are not sympy's own.

Defined here so that both :mod:`.integrals` (which re-exports them) and :mod:`.side_plans` can read
them; see :mod:`.integrals` for how a side is built and evaluated.
"""

from __future__ import annotations

import sympy as sp

__all__ = ["AxisSup", "ORHPZeroSum", "ORHPPoleSum"]


class ORHPZeroSum(sp.Function):
    """``sum Re z_i`` over the zeros of a rational function in the open right half plane (7.2).

    Parameters
    ----------
    G : sympy expression
        A rational function of ``s`` in the model's symbols (resolved to numeric coefficients when evaluated).
    """

    nargs = 1


class ORHPPoleSum(sp.Function):
    """``sum Re p_i`` over the poles of a rational function in the open right half plane (7.2), (7.5).

    Parameters
    ----------
    G : sympy expression
        A rational function of ``s`` in the model's symbols (resolved to numeric coefficients when evaluated).
    """

    nargs = 1


class AxisSup(sp.Function):
    """``sup f(omega)`` over ``lo <= omega <= hi``, measured: dense sampling, refined.

    Evaluated by :func:`~hapticsym.derivations.algebra.quadrature.axis_sup` (a measurement: a narrow
    peak between the samples can be missed).

    Parameters
    ----------
    f : sympy expression
        The function, in the model's symbols, ``omega`` and
        :class:`~hapticsym.derivations.algebra.root_functionals.Phase`; read at ``s = j omega``.
    lo, hi : sympy expression or number
        The frequency range (rad/s); ``hi`` may be ``oo``.
    """

    nargs = 3
