"""Shared conventions and hypotheses of the built-in catalog."""

from __future__ import annotations

import sympy as sp

from hapticsym.derivations.statements.record import Hypothesis, TFClass
from hapticsym.derivations.symbols import M_T, M_Theta, P, R_d

__all__ = [
    "LOOP", "GCC", "K_IS_MINUS_C", "JW_AXIS",
    "RD_NONZERO", "P_NEQ_RD", "M_THETA_LT_1", "M_T_LT_1", "P_MIN_PHASE", "RD_STABLE",
]

LOOP = "haptic loop: y = P(f + u) (2.1), u = -C(y + n) (2.2), negative feedback"
GCC = "general control configuration closed with u = K y, the form of (2.7)"
K_IS_MINUS_C = "generalized controller of the haptic loop: K = -C (solved; the text writes K = C)"
JW_AXIS = "frequency responses at s = j omega, omega > 0; P, R_d, Theta, S, T stand for their values there"

RD_NONZERO = Hypothesis("R_d is not identically zero", conditions=(sp.Ne(R_d, 0),))
P_NEQ_RD = Hypothesis("P is not identically equal to R_d", conditions=(sp.Ne(P, R_d),))
M_THETA_LT_1 = Hypothesis("M_Theta(omega) < 1", conditions=(sp.StrictLessThan(M_Theta, 1),))
M_T_LT_1 = Hypothesis("M_T(omega) < 1", conditions=(sp.StrictLessThan(M_T, 1),))
P_MIN_PHASE = Hypothesis("P has no CRHP zeros", classes=((P, TFClass(minimum_phase=True)),))
RD_STABLE = Hypothesis("R_d has no CRHP poles", classes=((R_d, TFClass(stable=True)),))
