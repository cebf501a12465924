"""Chapter 3, Algebraic tradeoffs in haptic rendering: the records of the chapter.

Equations (3.1)-(3.26), Examples 3.2.1 and 3.3.1, Proposition 3.4.1 and the prose claims.

Identities are derived by eliminating the controller (:func:`~hapticsym.derivations.recipes.derive.express`);
inequalities by the triangle-inequality calculus of :mod:`hapticsym.derivations.recipes.bounds`; limits
exactly (:func:`~hapticsym.derivations.algebra.rational.rational_limit`).
"""

from __future__ import annotations

import sympy as sp

from hapticsym.derivations.catalog._common import (
    GCC,
    JW_AXIS,
    K_IS_MINUS_C,
    LOOP,
    M_T_LT_1,
    M_THETA_LT_1,
    P_MIN_PHASE,
    P_NEQ_RD,
    RD_NONZERO,
    RD_STABLE,
)
from hapticsym.derivations.examples.example_3_3_1 import P_MASS, RD_MSD, RD_SPRING
from hapticsym.derivations.models.general_config import CLOSED_LOOP_FORMULA, TRADEOFF_SEVERITY_DEF
from hapticsym.derivations.models.haptic import C_0, OPEN_LOOP_DISTORTION_DEF
from hapticsym.derivations.recipes.bounds import BoxVertices, TriangleAffine, TriangleBound
from hapticsym.derivations.recipes.derive import SolveLaw
from hapticsym.derivations.statements.forms import (
    Equivalence,
    IdentityClaim,
    Inequality,
    LimitClaim,
    PoleLocation,
    ValueClaim,
)
from hapticsym.derivations.statements.record import Kind, KnownErratum, Record
from hapticsym.derivations.statements.registry import register
from hapticsym.derivations.statements.specs import upper
from hapticsym.derivations.symbols import (
    K_C,
    M_S,
    M_T,
    C,
    G_yu,
    G_yw,
    G_zu,
    G_zw,
    Gamma,
    K,
    M_Theta,
    P,
    R,
    R_d,
    S,
    T,
    T_zw,
    Theta,
    Theta_c,
    Theta_o,
    omega,
    s,
    zeta,
)

HAPTIC = "haptic"
RATIO = Theta_c / Theta_o

# |P(jw)/R_d(jw)| and a common small parameter, for the prose limits of Section 3.2
rho = sp.Symbol("rho", positive=True)
eps = sp.Symbol("epsilon", positive=True)



def _rec(key: str, label: str, kind: Kind, statement: str, printed, context: str = HAPTIC,
         conventions=(LOOP,), **kw) -> Record:
    return register(Record(key=key, label=label, chapter=3, kind=kind, statement=statement,
                           context=context, printed=printed, conventions=conventions, **kw))


def _spring(**extra):
    return ((P, P_MASS), (R_d, RD_SPRING), *extra.items())


def _msd():
    return ((P, P_MASS), (R_d, RD_MSD))


# ---------------------------------------------------------------- 3.2 three-way tradeoff
_rec("haptic.s_plus_t", "(3.1)", Kind.IDENTITY, "S + T = 1", IdentityClaim(S + T, sp.Integer(1)), section="3.2")
_rec("haptic.s_t_feasibility", "(3.2)", Kind.INEQUALITY,
     "specifications on S and T are feasible only if M_S + M_T >= 1",
     Inequality(M_S + M_T, ">=", sp.Integer(1), specs=(upper(M_S, S), upper(M_T, T))),
     recipe=TriangleAffine(S, T, (P, R_d), anchor="(3.1)"), section="3.2", conventions=(LOOP, JW_AXIS))

with sp.evaluate(False):
    _33 = P * S / R_d - 1
_rec("haptic.distortion_from_sensitivity", "(3.3)", Kind.IDENTITY, "sensitivity and performance: Theta = PS/R_d - 1",
     IdentityClaim(Theta, _33), hypotheses=(RD_NONZERO,), section="3.2")
_rec("haptic.theta_s_feasibility", "(3.4)", Kind.INEQUALITY,
     "specifications on Theta and S are feasible only if M_Theta + |P/R_d| M_S >= 1",
     Inequality(M_Theta + sp.Abs(P / R_d) * M_S, ">=", sp.Integer(1), specs=(upper(M_Theta, Theta), upper(M_S, S))),
     recipe=TriangleAffine(Theta, S, (P, R_d), anchor="(3.3)"), hypotheses=(RD_NONZERO,), section="3.2",
     conventions=(LOOP, JW_AXIS))
_rec("haptic.theta_s_feasibility_limit", "Section 3.2", Kind.LIMIT,
     "as |P/R_d| -> 0, (3.4) forces M_Theta >= 1: its least admissible M_Theta, 1 - |P/R_d| M_S, tends to 1",
     LimitClaim(1 - rho * M_S, rho, sp.Integer(0), sp.Integer(1)), part="|P/R_d| -> 0",
     source="As $|P(j\\omega)/R_d(j\\omega)|$ approaches zero, the performance specification must be relaxed "
            "such that $M_{\\Theta}(\\omega) \\geq 1$.",
     section="3.2", conventions=("rho = |P(jw)/R_d(jw)|", JW_AXIS))

with sp.evaluate(False):
    _35 = (P / R_d - 1) - (P / R_d) * T
_rec("haptic.distortion_from_complementary", "(3.5)", Kind.IDENTITY,
     "performance and bandwidth: Theta = (P/R_d - 1) - (P/R_d) T", IdentityClaim(Theta, _35),
     hypotheses=(RD_NONZERO,), section="3.2")
_rec("haptic.theta_t_feasibility", "(3.6)", Kind.INEQUALITY,
     "specifications on Theta and T are feasible only if M_Theta + |P/R_d| M_T >= |P/R_d - 1|",
     Inequality(M_Theta + sp.Abs(P / R_d) * M_T, ">=", sp.Abs(P / R_d - 1),
                specs=(upper(M_Theta, Theta), upper(M_T, T))),
     recipe=TriangleAffine(Theta, T, (P, R_d), anchor="(3.5)"), hypotheses=(RD_NONZERO,), section="3.2",
     conventions=(LOOP, JW_AXIS))
_rec("haptic.theta_t_feasibility_limit", "Section 3.2", Kind.LIMIT,
     "as M_Theta and M_T -> 0, (3.6) forces |P/R_d - 1| -> 0: its bound M_Theta + |P/R_d| M_T tends to 0",
     LimitClaim(M_Theta + rho * M_T, eps, sp.Integer(0), sp.Integer(0), given=((M_Theta, eps), (M_T, eps))),
     part="M_Theta, M_T -> 0",
     source="As $M_{\\Theta}(\\omega)$ and $M_T(\\omega)$ become small, the simultaneous constraints can only be "
            "satisfied when the difference between ... $R_d(j\\omega)$ and ... $P(j\\omega)$ is small.",
     section="3.2", conventions=("rho = |P(jw)/R_d(jw)|", JW_AXIS))

_rec("haptic.environment_from_sensitivity", "(3.7)", Kind.IDENTITY, "R_d = PS/(1 + Theta)",
     IdentityClaim(R_d, P * S / (1 + Theta)), section="3.2")
_rec("haptic.environment_upper_bound_s", "(3.8)", Kind.INEQUALITY,
     "upper bound on |R_d| from the performance and sensitivity specifications",
     Inequality(sp.Abs(R_d), "<=", sp.Abs(P) * M_S / (1 - M_Theta), specs=(upper(M_Theta, Theta), upper(M_S, S))),
     recipe=TriangleBound(R_d, (P, S, Theta), "upper", anchor="(3.7)"), hypotheses=(M_THETA_LT_1,),
     section="3.2", conventions=(LOOP, JW_AXIS))

with sp.evaluate(False):
    _39 = P * ((1 + T) / (1 + Theta))
_rec("haptic.environment_from_complementary", "(3.9)", Kind.IDENTITY, "R_d in terms of T and Theta",
     IdentityClaim(R_d, _39), section="3.2",
     erratum=KnownErratum(
         "(3.5) gives 1 + Theta = (P/R_d)(1 - T), so R_d = P(1 - T)/(1 + Theta): the sign of T is wrong",
         consequence="(3.10) and (3.11) survive: |1 - T| and |1 + T| have the same triangle bounds 1 +- M_T",
     ))
with sp.evaluate(False):
    _310 = sp.Abs(P) * ((1 + M_T) / (1 - M_Theta))
    _311 = sp.Abs(P) * ((1 - M_T) / (1 + M_Theta))
_rec("haptic.environment_upper_bound_t", "(3.10)", Kind.INEQUALITY,
     "upper bound on |R_d| from the performance and bandwidth specifications",
     Inequality(sp.Abs(R_d), "<=", _310, specs=(upper(M_Theta, Theta), upper(M_T, T))),
     recipe=TriangleBound(R_d, (P, T, Theta), "upper", anchor="(3.9) corrected"), hypotheses=(M_THETA_LT_1,),
     section="3.2", conventions=(LOOP, JW_AXIS))
_rec("haptic.environment_lower_bound_t", "(3.11)", Kind.INEQUALITY,
     "lower bound on |R_d| from the performance and bandwidth specifications",
     Inequality(sp.Abs(R_d), ">=", _311, specs=(upper(M_Theta, Theta), upper(M_T, T))),
     recipe=TriangleBound(R_d, (P, T, Theta), "lower", anchor="(3.9) corrected"), hypotheses=(M_T_LT_1,),
     section="3.2", conventions=(LOOP, JW_AXIS))

_rec("example.3_2_1.feasible_band", "Example 3.2.1", Kind.EXAMPLE,
     "with P = 1/s^2 and M_S = 3, the upper bound (3.8) lies above the lower bound (3.11) at every frequency, "
     "for every M_Theta < 1 and M_T < 1, so the feasible band of Fig. 3.3 is never empty",
     Inequality(sp.Abs(P) * M_S / (1 - M_Theta), ">=", sp.Abs(P) * (1 - M_T) / (1 + M_Theta),
                given=((P, P_MASS), (M_S, sp.Integer(3)))),
     recipe=BoxVertices((M_Theta, M_T)), hypotheses=(M_THETA_LT_1, M_T_LT_1), part="feasible band",
     source="Let the haptic device dynamics be given by a simple inertia $P = 1/s^2$ ... across all frequencies, "
            "S must not exceed the bound $M_S = 3$. Figure 3.3 depicts resulting bounds ... (3.8) ... (3.11). "
            "(The upper bound given by (3.10) has not been included as it is nearly identical to (3.8).)",
     section="3.2", conventions=(JW_AXIS,),
     note="the remark that (3.10) is nearly identical to (3.8) cannot be checked: Fig. 3.2's M_T is not "
          "printed. Exactly, (3.10)/(3.8) = (1 + M_T)/M_S = (1 + M_T)/3: the two coincide only where M_T = 2, "
          "and (3.10) is the tighter bound wherever M_T < 2")

# ---------------------------------------------------------------- 3.3.1 general configuration
_rec("gcc.tradeoff_severity", "(3.12)", Kind.DEFINITION, "tradeoff severity Gamma := G_zu G_yw/(G_zw G_yu)",
     IdentityClaim(Gamma, TRADEOFF_SEVERITY_DEF), context="gcc", conventions=(GCC,), section="3.3.1")
_rec("gcc.sensitivity", "Section 3.3.1", Kind.DEFINITION,
     "Bode sensitivity of the general control configuration S = 1/(1 - G_yu K)",
     IdentityClaim(S, 1 / (1 - G_yu * K)), context="gcc", conventions=(GCC,), part="S", section="3.3.1",
     source="The Bode sensitivity function for the general control configuration is $S = 1/(1 - G_{yu}K)$.")
_rec("gcc.performance_sensitivity_identity", "(3.13)", Kind.IDENTITY,
     "T_zw/G_zw = 1 + Gamma(S - 1), free of the controller",
     IdentityClaim(T_zw / G_zw, 1 + Gamma * (S - 1)), context="gcc", conventions=(GCC,), section="3.3.1")
_rec("gcc.gamma_one_only", "Section 3.3.1", Kind.CLAIM,
     "T_zw/G_zw equals S exactly when Gamma = 1 (with feedback present, S != 1)",
     Equivalence(sp.Eq(T_zw / G_zw, S), sp.Eq(Gamma, 1), via=G_zu, nonzero=(K, G_yu, G_zw)),
     context="gcc", conventions=(GCC,), part="Gamma = 1",
     source="Only when $\\Gamma = 1$ is disturbance attenuation described by the Bode sensitivity function.",
     section="3.3.1")
_rec("gcc.gamma_case_a", "Section 3.3.1", Kind.CLAIM,
     "case (a): G_zu = G_yu and G_zw = G_yw give Gamma = 1",
     IdentityClaim(Gamma, sp.Integer(1), ((G_zu, G_yu), (G_zw, G_yw))), context="gcc", conventions=(GCC,),
     part="case (a)", section="3.3.1",
     source="(a) systems whose performance variable is also the measured output, that is $G_{zu} = G_{yu}$ and "
            "$G_{zw} = G_{yw}$")
_rec("gcc.gamma_case_b", "Section 3.3.1", Kind.CLAIM,
     "case (b): G_zu = G_zw and G_yu = G_yw give Gamma = 1",
     IdentityClaim(Gamma, sp.Integer(1), ((G_zu, G_zw), (G_yu, G_yw))), context="gcc", conventions=(GCC,),
     part="case (b)", section="3.3.1",
     source="(b) systems whose control and exogenous input enter the system through the same dynamics, that is "
            "$G_{zu} = G_{zw}$ and $G_{yu} = G_{yw}$")

# ---------------------------------------------------------------- 3.3.2 haptic rendering
_rec("haptic.open_loop_distortion", "(3.14)", Kind.DEFINITION, "open-loop distortion Theta_o := (P - R_d)/R_d",
     IdentityClaim(Theta_o, OPEN_LOOP_DISTORTION_DEF), section="3.3.2", hypotheses=(RD_NONZERO,),
     consistency=IdentityClaim(Theta_o, G_zw))
_rec("haptic.no_feedback_sensitivity", "Section 3.3.2", Kind.CLAIM,
     "without feedback (C = 0) the Bode sensitivity is precisely 1",
     IdentityClaim(S, sp.Integer(1), ((C, sp.Integer(0)),)), part="C = 0: S", section="3.3.2",
     source="In the absence of feedback, the Bode sensitivity function S and the ratio $\\Theta_c/\\Theta_o$ are "
            "precisely unity at all frequencies.")
_rec("haptic.no_feedback_ratio", "Section 3.3.2", Kind.CLAIM,
     "without feedback (C = 0) the ratio Theta_c/Theta_o is precisely 1",
     IdentityClaim(RATIO, sp.Integer(1), ((C, sp.Integer(0)),)), part="C = 0: Theta_c/Theta_o", section="3.3.2",
     source="In the absence of feedback, the Bode sensitivity function S and the ratio $\\Theta_c/\\Theta_o$ are "
            "precisely unity at all frequencies.")
_rec("haptic.performance_sensitivity_identity", "(3.15)", Kind.IDENTITY,
     "Theta_c/Theta_o = 1 + Gamma(S - 1) for haptic rendering",
     IdentityClaim(RATIO, 1 + Gamma * (S - 1)), hypotheses=(RD_NONZERO, P_NEQ_RD), section="3.3.2",
     conventions=(LOOP, K_IS_MINUS_C))
_rec("haptic.tradeoff_severity", "(3.16)", Kind.IDENTITY, "Gamma = 1 + 1/Theta_o",
     IdentityClaim(Gamma, 1 + 1 / Theta_o), hypotheses=(RD_NONZERO, P_NEQ_RD), section="3.3.2")
_rec("haptic.gamma_small_environment", "Section 3.3.2", Kind.LIMIT, "1/Theta_o -> 0 as R_d -> 0",
     LimitClaim(1 / Theta_o, R_d, sp.Integer(0), sp.Integer(0)), part="1/Theta_o as R_d -> 0", section="3.3.2",
     source="Given a fixed device model P, the term $1/\\Theta_o$ approaches 0 as $R_d$ approaches 0.")
_rec("haptic.gamma_not_one", "Section 3.3.2", Kind.CLAIM, "Gamma = 1 exactly when R_d = 0",
     Equivalence(sp.Eq(Gamma, 1), sp.Eq(R_d, 0), via=R_d, nonzero=(P,)), part="Gamma != 1", section="3.3.2",
     source="For $R_d \\neq 0$, the tradeoff severity $\\Gamma \\neq 1$")
_rec("haptic.gamma_at_theta_o_minus_one", "Section 3.3.2", Kind.LIMIT, "Gamma -> 0 as Theta_o -> -1",
     LimitClaim(Gamma, Theta_o, sp.Integer(-1), sp.Integer(0), via=R_d), part="Theta_o -> -1", section="3.3.2",
     source="We first consider the situation where $\\Theta_o \\rightarrow -1$ and thus $\\Gamma \\rightarrow 0$.")
_rec("haptic.gamma_at_theta_o_zero", "Section 3.3.2", Kind.LIMIT, "|Gamma| -> infinity as Theta_o -> 0",
     LimitClaim(Gamma, Theta_o, sp.Integer(0), sp.zoo, via=R_d), part="Theta_o -> 0", section="3.3.2",
     source="Let us alternatively consider what happens as $\\Theta_o \\rightarrow 0$ and thus "
            "$\\Gamma \\rightarrow \\infty$.")
_rec("haptic.theta_o_large_environment", "Section 3.3.2", Kind.LIMIT, "Theta_o -> -1 where |R_d| >> |P|",
     LimitClaim(Theta_o, R_d, sp.oo, sp.Integer(-1)), part="|R_d| >> |P|", section="3.3.2",
     source="we see that $\\Theta_o \\rightarrow -1$ at frequencies where $|R_d(j\\omega)| \\gg |P(j\\omega)|$")
_rec("haptic.sensitivity_limit_gamma", "Section 3.3.2", Kind.LIMIT, "S -> 1 - 1/Gamma where Theta_c/Theta_o -> 0",
     LimitClaim(S, RATIO, sp.Integer(0), 1 - 1 / Gamma, via=C), part="S -> 1 - 1/Gamma", section="3.3.2",
     source="regardless of the controller synthesis technique or controller complexity, "
            "$S \\rightarrow 1 - 1/\\Gamma$ at frequencies where $\\Theta_c/\\Theta_o \\rightarrow 0$",
     conventions=(LOOP,))
_rec("haptic.sensitivity_limit", "(3.17)", Kind.LIMIT, "perfect rendering forces S = R_d/P",
     LimitClaim(S, RATIO, sp.Integer(0), R_d / P, via=C), hypotheses=(RD_NONZERO, P_NEQ_RD), section="3.3.2")
_rec("haptic.sensitivity_from_distortion", "(3.18)", Kind.IDENTITY, "S = (R_d/P)(1 + Theta_c)",
     IdentityClaim(S, (R_d / P) * (1 + Theta_c)), section="3.3.2")
with sp.evaluate(False):
    _319 = (S - R_d / P) / (R_d / P)
_rec("haptic.sensitivity_relative_error", "(3.19)", Kind.IDENTITY, "(S - R_d/P)/(R_d/P) = Theta_c",
     IdentityClaim(_319, Theta_c), section="3.3.2")
_rec("haptic.spring_sensitivity_growth", "Section 3.3.2", Kind.LIMIT,
     "rendering a spring on an inertia: the sensitivity R_d/P of perfect rendering grows without bound with "
     "frequency",
     LimitClaim(R_d / P, omega, sp.oo, sp.zoo, given=_spring()), part="spring on an inertia", section="3.3.2",
     source="rendering a pure spring with low distortion using a haptic device with inertia induces sensitivity "
            "that increases with frequency.", conventions=(JW_AXIS,))

# ---------------------------------------------------------------- Example 3.3.1
_rec("example.3_3_1.device", "(3.20)", Kind.DEFINITION, "ideal-mass device P = 1/s^2",
     IdentityClaim(P, P_MASS), section="3.3.2")
_rec("example.3_3_1.environment", "(3.21)", Kind.DEFINITION, "mass-spring-damper environment",
     IdentityClaim(R_d, RD_MSD), section="3.3.2")

_EX = "Example 3.3.1"
_rec("example.3_3_1.spring_gamma_low", _EX, Kind.LIMIT, "spring R_d = 1: Gamma -> 1 at low frequency",
     LimitClaim(Gamma, omega, sp.Integer(0), sp.Integer(1), given=_spring()), part="spring: Gamma at low frequency",
     source="At low frequencies where $|P(j\\omega)| \\gg |R_d(j\\omega)|$, $\\Gamma$ approaches unity",
     section="3.3.2", conventions=(JW_AXIS,))
_rec("example.3_3_1.spring_p_large_low", _EX, Kind.LIMIT, "spring R_d = 1: |P| >> |R_d| at low frequency",
     LimitClaim(P / R_d, omega, sp.Integer(0), sp.zoo, given=_spring()), part="spring: |P/R_d| at low frequency",
     source="At low frequencies where $|P(j\\omega)| \\gg |R_d(j\\omega)|$", section="3.3.2",
     conventions=(JW_AXIS,))
_rec("example.3_3_1.spring_gamma_high", _EX, Kind.LIMIT, "spring R_d = 1: Gamma -> 0 at high frequency",
     LimitClaim(Gamma, omega, sp.oo, sp.Integer(0), given=_spring()), part="spring: Gamma at high frequency",
     source="at high frequencies $|R_d(j\\omega)|$ is much greater than $|P(j\\omega)|$ and thus $\\Gamma$ "
            "approaches zero", section="3.3.2", conventions=(JW_AXIS,))
_rec("example.3_3_1.spring_p_small_high", _EX, Kind.LIMIT, "spring R_d = 1: |R_d| >> |P| at high frequency",
     LimitClaim(P / R_d, omega, sp.oo, sp.Integer(0), given=_spring()), part="spring: |P/R_d| at high frequency",
     source="at high frequencies $|R_d(j\\omega)|$ is much greater than $|P(j\\omega)|$", section="3.3.2",
     conventions=(JW_AXIS,))
_rec("example.3_3_1.resonant_frequency", _EX, Kind.CLAIM, "(3.21) has a resonant frequency of 1.05 rad/s",
     ValueClaim("resonant_frequency", RD_MSD, sp.Float("1.05"), sp.Rational(5, 1000), "rad/s"),
     part="resonant frequency", section="3.3.2",
     source="This ideal mass-spring-damper model has a resonant frequency of 1.05 rad/s",
     erratum=KnownErratum(
         "s^2 + 0.1 s + 1 has natural frequency 1 rad/s (damped 0.99875, |R_d| peaks at 0.99750); none is 1.05",
         consequence="only the stated number; the example's qualitative conclusions do not depend on it",
     ))
_rec("example.3_3_1.damping_ratio", _EX, Kind.CLAIM, "(3.21) is lightly damped with zeta = 0.053",
     ValueClaim("damping_ratio", RD_MSD, sp.Float("0.053"), sp.Rational(5, 10000)), part="damping ratio",
     section="3.3.2", source="is lightly damped ($\\zeta = 0.053$)",
     erratum=KnownErratum(
         "s^2 + 2 zeta w_n s + w_n^2 with 2 zeta w_n = 0.1 and w_n = 1 gives zeta = 0.05",
         consequence="only the stated number; 'lightly damped' holds",
     ))
_rec("example.3_3_1.same_mass", _EX, Kind.LIMIT, "(3.21) has the same mass parameter as P: R_d/P -> 1 as s -> oo",
     LimitClaim(R_d / P, s, sp.oo, sp.Integer(1), given=_msd()), part="same mass parameter", section="3.3.2",
     source="and has the same mass parameter as the device P")
_rec("example.3_3_1.msd_gamma_low", _EX, Kind.LIMIT, "mass-spring-damper: Gamma -> 1 at low frequency",
     LimitClaim(Gamma, omega, sp.Integer(0), sp.Integer(1), given=_msd()), part="msd: Gamma at low frequency",
     source="At low frequencies where $\\Gamma$ is nearly unity, there is not a significant tradeoff",
     section="3.3.2", conventions=(JW_AXIS,))
_rec("example.3_3_1.msd_gamma_resonance", _EX, Kind.LIMIT,
     "mass-spring-damper: at the resonance s = j, Gamma vanishes as the damping vanishes "
     "(R_d = 1/(s^2 + 2 zeta s + 1); |Gamma(j)| = 0.0995 at zeta = 0.05)",
     LimitClaim(Gamma, zeta, sp.Integer(0), sp.Integer(0),
           given=((P, P_MASS), (R_d, 1 / (s**2 + 2 * zeta * s + 1)), (s, sp.I))),
     part="msd: Gamma at the resonant peak", section="3.3.2",
     source="At the resonant peak, $\\Gamma$ approaches zero indicating that large amplification of S is required",
     conventions=("(3.21) generalized to 2 zeta = 0.1 -> free zeta",))
_rec("example.3_3_1.msd_gamma_high", _EX, Kind.LIMIT, "mass-spring-damper: |Gamma| grows without bound at high "
     "frequency", LimitClaim(Gamma, omega, sp.oo, sp.zoo, given=_msd()), part="msd: Gamma at high frequency",
     source="At high-frequencies, $\\Gamma$ becomes large", section="3.3.2", conventions=(JW_AXIS,))
_rec("example.3_3_1.msd_theta_o_high", _EX, Kind.LIMIT, "mass-spring-damper: Theta_o -> 0 at high frequency "
     "(Fig. 3.6)", LimitClaim(Theta_o, omega, sp.oo, sp.Integer(0), given=_msd()),
     part="msd: Theta_o at high frequency",
     source="Inspection of $\\Theta_o$ shown in Fig. 3.6 reveals that the open-loop distortion approaches zero at "
            "high frequencies.", section="3.3.2", conventions=(JW_AXIS,))

# ---------------------------------------------------------------- 3.4 cancellation controller
with sp.evaluate(False):
    _G322 = sp.ImmutableMatrix([[P / R_d - 1, P / R_d], [P, P]])
_rec("haptic.generalized_plant_repeated", "(3.22)", Kind.IDENTITY, "the generalized plant (2.9), restated",
     IdentityClaim(sp.ImmutableMatrix([[G_zw, G_zu], [G_yw, G_yu]]), _G322), hypotheses=(RD_NONZERO,),
     section="3.4")
_rec("gcc.closed_loop_definition", "(3.23)", Kind.DEFINITION, "T_zw := G_zw + G_zu K (1 - G_yu K)^{-1} G_yw",
     IdentityClaim(T_zw, CLOSED_LOOP_FORMULA), context="gcc", conventions=(GCC,), section="3.4",
     consistency=IdentityClaim(T_zw, CLOSED_LOOP_FORMULA))
_rec("haptic.disturbance_response_is_distortion", "(3.24)", Kind.IDENTITY, "T_zw = Theta, restated",
     IdentityClaim(T_zw, Theta), hypotheses=(RD_NONZERO,), section="3.4", conventions=(LOOP, GCC, K_IS_MINUS_C))
_rec("gcc.cancellation_controller", "(3.25)", Kind.IDENTITY,
     "the K with T_zw = 0 is K^C = G_zw/(G_zw G_yu - G_zu G_yw)",
     IdentityClaim(K_C, G_zw / (G_zw * G_yu - G_zu * G_yw)), context="gcc", conventions=(GCC,), section="3.4",
     hypotheses=(P_NEQ_RD,))
with sp.evaluate(False):
    _326 = 1 / P - 1 / R_d
_rec("haptic.cancellation_controller", "(3.26)", Kind.IDENTITY, "for haptic rendering K^C = 1/P - 1/R_d",
     IdentityClaim(K_C, _326), hypotheses=(P_NEQ_RD, RD_NONZERO), section="3.4", conventions=(LOOP, GCC))

_rec("haptic.cancellation_stability", "Proposition 3.4.1", Kind.PROPOSITION,
     "if P has no CRHP zeros, R_d no CRHP poles and C = K^C, then S, PS, CS, PCS have their poles in the OLHP",
     PoleLocation(C, K_C, (S, P * S, C * S, P * C * S)), recipe=SolveLaw(C_0),
     hypotheses=(P_MIN_PHASE, RD_STABLE, P_NEQ_RD), section="3.4", conventions=(LOOP, GCC),
     source="Proposition 3.4.1. If P has no CRHP zeros, R_d has no CRHP poles, and $C = K^C$, then the poles of "
            "S, PS, CS, and PCS lie in the OLHP.",
     erratum=KnownErratum(
         "with u = -C y the zero-distortion controller is C = 1/R_d - 1/P = -K^C; C = K^C gives "
         "1 + PC = 2 - P/R_d and S = R_d/(2 R_d - P), which can be unstable",
         consequence="the statement and its proof hold verbatim with C = -K^C",
     ))
_rec("haptic.proof_ps_is_r", "Proposition 3.4.1", Kind.IDENTITY, "in the proof: PS = R",
     IdentityClaim(P * S, R), part="proof: PS = R", section="3.4",
     source="From (2.4) and (2.13) we can show that $PS = R$.")
_rec("haptic.proof_kc_at_pole", "Proposition 3.4.1", Kind.LIMIT,
     "in the proof: at a pole of P (P -> infinity), K^C = -1/R_d",
     LimitClaim(K_C, P, sp.oo, -1 / R_d), part="proof: K^C at a pole of P", section="3.4",
     source="At any CRHP pole of P, $K^C$ is given by $-1/R_d$ which is non-zero since $R_d$ has no CRHP poles.")

__all__: list[str] = []  # a chapter exports nothing: its records are in the registry, its data in examples
