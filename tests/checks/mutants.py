"""Wrong versions of catalog forms, shared by the exact and randomized checker tests."""

from __future__ import annotations

import sympy as sp

from hapticsym.derivations import get
from hapticsym.derivations.statements.forms import (
    Equivalence,
    IdentityClaim,
    Inequality,
    LimitClaim,
    PoleLocation,
    ValueClaim,
)
from hapticsym.derivations.symbols import (
    K_C,
    M_S,
    C,
    Gamma,
    M_Theta,
    P,
    R,
    R_d,
    S,
    T,
    Theta,
    Theta_c,
    Theta_o,
    omega,
)

RATIO = Theta_c / Theta_o

#: (record key, description, wrong form)
MUTANTS = [
    ("haptic.distortion_from_sensitivity", "flipped sign", IdentityClaim(Theta, P * S / R_d + 1)),
    ("haptic.distortion_from_sensitivity", "swapped symbols P, R_d", IdentityClaim(Theta, R_d * S / P - 1)),
    ("haptic.s_plus_t", "flipped sign", IdentityClaim(S - T, sp.Integer(1))),
    ("gcc.performance_sensitivity_identity", "swapped symbol S -> Gamma",
     IdentityClaim(sp.Symbol("T_zw") / sp.Symbol("G_zw"), 1 + S * (Gamma - 1) + Gamma - S)),
    ("haptic.tradeoff_severity", "reciprocal", IdentityClaim(Gamma, 1 + Theta_o)),
    ("haptic.sensitivity_limit", "wrong limit (reciprocal)", LimitClaim(S, RATIO, sp.Integer(0), P / R_d, via=C)),
    ("haptic.sensitivity_limit", "wrong limit (sign)", LimitClaim(S, RATIO, sp.Integer(0), -R_d / P, via=C)),
    ("haptic.sensitivity_limit", "wrong limit (infinite)", LimitClaim(S, RATIO, sp.Integer(0), sp.zoo, via=C)),
    ("haptic.theta_o_large_environment", "wrong limit value", LimitClaim(Theta_o, R_d, sp.oo, sp.Integer(1))),
    ("example.3_3_1.spring_gamma_low", "wrong limit point",
     LimitClaim(Gamma, omega, sp.oo, sp.Integer(1), given=((P, 1 / sp.Symbol("s") ** 2), (R_d, sp.Integer(1))))),
    ("haptic.theta_s_feasibility", "flipped sign",
     Inequality(M_Theta - sp.Abs(P / R_d) * M_S, ">=", sp.Integer(1), specs=((M_Theta, Theta), (M_S, S)))),
    ("haptic.theta_s_feasibility", "swapped symbols",
     Inequality(M_Theta + sp.Abs(R_d / P) * M_S, ">=", sp.Integer(1), specs=((M_Theta, Theta), (M_S, S)))),
    ("haptic.theta_s_feasibility", "reversed relation",
     Inequality(M_Theta + sp.Abs(P / R_d) * M_S, "<=", sp.Integer(1), specs=((M_Theta, Theta), (M_S, S)))),
    ("haptic.scattering_passivity", "flipped sign",
     Equivalence(sp.LessThan(sp.Abs(sp.Symbol("Q")), 1), sp.LessThan(sp.re(sp.I * omega * R, evaluate=False), 0),
                 coordinates=(R,), on_axis=True)),
    ("haptic.scattering_passivity", "swapped R -> jwR",
     Equivalence(sp.LessThan(sp.Abs(sp.Symbol("Q")), 1), sp.GreaterThan(sp.re(R, evaluate=False), 0),
                 coordinates=(R,), on_axis=True)),
    ("example.3_3_1.damping_ratio", "perturbed constant",
     ValueClaim("damping_ratio", get("example.3_3_1.damping_ratio").printed.of, sp.Float("0.06"),
                sp.Rational(5, 10000))),
    ("haptic.cancellation_stability", "flipped sign of the law",
     PoleLocation(C, K_C, (S, P * S, C * S, P * C * S))),
]

#: forms that hold, to show the checkers accept what is true
TRUE_FORMS = [
    ("haptic.distortion_from_sensitivity", IdentityClaim(Theta, (P / R_d) * S - 1)),
    ("example.3_3_1.damping_ratio",
     ValueClaim("damping_ratio", get("example.3_3_1.damping_ratio").printed.of, sp.Float("0.05"),
                sp.Rational(5, 10000))),
    ("haptic.cancellation_stability", PoleLocation(C, -K_C, (S, P * S, C * S, P * C * S))),
    ("haptic.sensitivity_limit", LimitClaim(S, RATIO, sp.Integer(0), 1 - 1 / Gamma, via=C)),
]
