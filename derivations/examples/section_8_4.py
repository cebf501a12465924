"""Data of Section 8.4: the performance level and the designs of Table 8.1.

The controllers (8.13) ``C = ((tau s + 1)^2/R_d - 1/P) / (gamma s + 1)^3`` take ``tau`` and ``gamma``
from the break frequencies of Table 8.1 in Hz, ``tau = 1/(2 pi f_tau)``; ``pi`` is taken to 40
digits (as in Chapter 4) so that every transfer function stays rational and the exact tests
(root isolation, Routh, :func:`~hapticsym.derivations.algebra.passivity.is_passive`) apply.  The
plant and environment are those of Example 7.2.1, (7.20).
"""

from __future__ import annotations

import sympy as sp

from hapticsym.derivations.algebra.rational import PI40
from hapticsym.derivations.examples.example_7_2_1 import P78, RD78
from hapticsym.derivations.symbols import s

__all__ = ["P78", "RD78", "PI40", "TABLE_8_1", "design_controller", "DESIGNS", "M_THETA_84"]

#: Table 8.1: (2 pi tau)^-1 and (2 pi gamma)^-1 in Hz
TABLE_8_1 = {"A": (8, 400), "B": (4, 100), "C": (sp.Rational(8, 5), 15), "D": (sp.Rational(3, 5), 2)}
#: the performance level of Section 8.4
M_THETA_84 = sp.Rational(1, 2)


def design_controller(f_tau, f_gamma, plant=P78, env=RD78) -> sp.Basic:
    """Design the controller (8.13) for break frequencies ``f_tau``, ``f_gamma`` in Hz.

    ``C = ((tau s + 1)^2/R_d - 1/P) / (gamma s + 1)^3`` with ``tau = 1/(2 pi f_tau)`` and
    ``gamma = 1/(2 pi f_gamma)`` (``pi`` to 40 digits).

    Parameters
    ----------
    f_tau, f_gamma : number or sympy Rational
        The break frequencies ``(2 pi tau)^-1`` and ``(2 pi gamma)^-1`` (Hz), as in Table 8.1.
    plant : sympy expression
        The device ``P`` (default (7.20)).
    env : sympy expression
        The environment ``R_d`` (default (7.20)).

    Returns
    -------
    sympy expression
        The controller ``C``, rational in ``s``.

    Examples
    --------
    >>> design_controller(1 / (2 * PI40), 1 / (2 * PI40))   # tau = gamma = 1
    (s**3 + 11*s**2 + 20*s + 10)/(s + 1)**3
    """
    tau = 1 / (2 * PI40 * sp.sympify(f_tau))
    gamma = 1 / (2 * PI40 * sp.sympify(f_gamma))
    return sp.expand((tau * s + 1) ** 2 / env - 1 / plant) / (gamma * s + 1) ** 3


DESIGNS = {name: design_controller(ft, fg) for name, (ft, fg) in TABLE_8_1.items()}
