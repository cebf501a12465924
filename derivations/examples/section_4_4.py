"""Data of Section 4.4: the haptic wheel (4.16), the environments (4.17)-(4.18), the couplers (4.19), (4.23).

The printed forms keep the text's decimals as Floats (for the definition records); the exact forms read
the decimals as the rationals they denote, so every transfer function of the section is rational and the
exact tests apply.  The filter's break frequency is ``tau = 1/(2 pi 185)`` with ``pi`` to 40 digits
(:data:`~hapticsym.derivations.algebra.rational.PI40`).
"""

from __future__ import annotations

import sympy as sp

from hapticsym.derivations.algebra.rational import PI40
from hapticsym.derivations.models.coupler import V11, V12, V21, V22
from hapticsym.derivations.symbols import P, R_d, s

__all__ = ["P44", "RD1", "RD2", "P44_LIGHT", "F44", "TAU44", "PI40", "FILTER_423", "K44", "B44", "P44_PRINTED",
           "RD1_PRINTED", "FILTER_PRINTED", "spring_damper_substitution", "cancellation_substitution",
           "environment_substitution"]

# as printed (decimals as Floats) for the definition records, and exactly (the decimals as the
# rationals they denote) for the substitutions the checks compute with
P44_PRINTED = 1550 / (s**2 + sp.Float("0.775") * s)                            # (4.16)
RD1_PRINTED = 474 / (s**2 + sp.Float("5.03") * s + 158)                        # (4.17)
with sp.evaluate(False):
    FILTER_PRINTED = ((sp.Float("8.085e5") * s + sp.Float("1.27e8"))
                      / (s**3 + 1608 * s**2 + sp.Float("8.085e5") * s + sp.Float("1.27e8")))  # (4.23)

P44 = 1550 / (s**2 + sp.Rational("0.775") * s)
RD1 = 474 / (s**2 + sp.Rational("5.03") * s + 158)
RD2 = 5 * RD1                                                                   # (4.18)
P44_LIGHT = 1550 / (sp.Rational(7, 10) * s**2 + sp.Rational("0.775") * s)     # 30% less inertia
K44, B44 = sp.Rational("17.1"), sp.Rational("0.203")
TAU44 = 1 / (2 * PI40 * 185)                                                    # break frequency 185 Hz
F44 = (B44 * s + K44) / (TAU44 * s + 1)
FILTER_423 = (808500 * s + 127000000) / (s**3 + 1608 * s**2 + 808500 * s + 127000000)

#: the cancellation coupler of Section 4.4.2 by the procedure of Section 4.3 (step 5 with (4.5)):
#: V11 = -F, H12 = H21 = (4.23), H22 = 0, so V12 = V21 = H12/H11 and V22 = -H12 H21/H11
_H11_44 = P44 / (1 + P44 * F44)
_V_CC = ((V11, -F44), (V12, FILTER_423 / _H11_44), (V21, FILTER_423 / _H11_44),
         (V22, -FILTER_423 * FILTER_423 / _H11_44))
_V_SD = ((V11, -F44), (V12, F44), (V21, F44), (V22, -F44))


def spring_damper_substitution(plant=P44, env=RD1) -> tuple:
    """``given`` of the Section 4.4.1 loop: device, environment and the spring-damper coupler (4.19).

    Parameters
    ----------
    plant : sympy expression
        The device ``P`` (default the haptic wheel (4.16), exact).
    env : sympy expression
        The environment ``R_d`` (default (4.17)).

    Returns
    -------
    tuple of (Symbol, expression)
        ``P``, ``R_d`` and the coupler ``V11 = V22 = -F``, ``V12 = V21 = F`` with ``F = (b s + k)/(tau s + 1)``.
    """
    return ((P, plant), (R_d, env), *_V_SD)


def cancellation_substitution(plant=P44, env=RD1) -> tuple:
    """``given`` of the Section 4.4.2 loop: device, environment and the cancellation coupler.

    Parameters
    ----------
    plant : sympy expression
        The device ``P`` (default the haptic wheel (4.16), exact).
    env : sympy expression
        The environment ``R_d`` (default (4.17)).

    Returns
    -------
    tuple of (Symbol, expression)
        ``P``, ``R_d`` and the coupler of Section 4.3 with the filter (4.23) (``V11 = -F``,
        ``V12 = V21 = H12/H11``, ``V22 = -H12 H21/H11``, computed on the nominal wheel).
    """
    return ((P, plant), (R_d, env), *_V_CC)


def environment_substitution(env) -> tuple:
    """``given`` of an environment rendered on the nominal haptic wheel (4.16).

    Parameters
    ----------
    env : sympy expression
        The environment ``R_d``.

    Returns
    -------
    tuple of (Symbol, expression)
        ``((P, P44), (R_d, env))``.
    """
    return ((P, P44), (R_d, env))
