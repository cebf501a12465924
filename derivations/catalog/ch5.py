"""Chapter 5, Force-reflecting teleoperation under position feedback: the records of the chapter.

Equations (5.1)-(5.37), Propositions 5.4.1 and 5.4.2, and the claims of the steer-by-wire example
(Section 5.5).

Models: :mod:`hapticsym.derivations.models.teleoperation` (Figs. 5.1-5.4, controller ``u = C x``).
Every response is solved from the hardware equations of Fig. 5.1; in the ``teleoperator``
context the controller is composed from ``T_m, T_s, A, B`` by (5.6)-(5.8), so the identities
in the design parameters test the loop transformation itself.  Where the text carries the
asymmetry ``A`` it stays a free symbol; ``A = 1`` only where the text sets it.

Steer-by-wire data: :mod:`hapticsym.derivations.examples.steer_by_wire`.  Claims that use only printed
numbers keep the inertias symbolic; claims that need the unprinted inertias or road wheel
carry ``chosen_data`` and are reported as such.  Readings as in Chapter 4: "approximately"
means within a factor 2; a stated frequency holds to the rounding of its last digit.
"""

from __future__ import annotations

import sympy as sp

from hapticsym.derivations.examples.steer_by_wire import CHOSEN_TEXT, J_m, J_s, design, design_a, design_b, master
from hapticsym.derivations.models.teleoperation import (
    C_1,
    C_4,
    CONTROLLER,
    T_FF,
    T_FF_SHAPED,
    X_TRACKING,
    X_TRANSPARENCY,
    Z_E,
    A,
    B,
    C_m,
    C_s,
    Cp_m,
    Cp_s,
    P_e,
    P_h,
    P_m,
    P_s,
    Phi_e,
    Phi_h,
    T_m,
    T_mh,
    T_ms,
    T_s,
    T_se,
    Theta_e,
    Theta_h,
    Theta_h_limit,
    Theta_star,
    f_e,
    f_e_star,
    f_h,
    f_h_star,
    u_m,
    u_s,
    up_m,
    up_s,
    x_m,
    x_s,
    z_Phi,
    z_Theta,
)
from hapticsym.derivations.recipes.bounds import IntervalBound, TriangleBound
from hapticsym.derivations.statements.forms import FrequencyClaim, IdentityClaim, Inequality, LimitClaim
from hapticsym.derivations.statements.record import Hypothesis, Kind, KnownErratum, Record, TFClass
from hapticsym.derivations.statements.registry import register
from hapticsym.derivations.statements.specs import equal, lower, upper
from hapticsym.derivations.symbols import omega, s

TELE = "teleoperator"
HW = "teleop_hardware"
CONV = "controller u = C x (5.5); generalized tracking error x_m - A x_s; u'_m = -B(x_m - A x_s) (5.9)"
SYM = ((A, sp.Integer(1)),)
A_SWAP = ("with (5.9), x_m responds to f_e through u'_m = A B x_s, so the (1,2) entry carries A B and the (2,1) "
          "entry B/A: the printed A and A^{-1} are interchanged")
a_l, a_u, a, m = sp.symbols("a_l a_u a m", positive=True)


def _rec(key, label, kind, statement, printed, context=TELE, conventions=(CONV,), **kw) -> Record:
    return register(Record(key=key, label=label, chapter=5, kind=kind, statement=statement, context=context,
                           printed=printed, conventions=conventions, **kw))


def _scaled(factor, rows) -> sp.Basic:
    with sp.evaluate(False):
        return sp.MatMul(factor, sp.ImmutableMatrix(rows))


# ---------------------------------------------------------------- 5.2 the model
_rec("teleop.master", "(5.1)", Kind.DEFINITION, "master x_m = P_m(u_m + f_h)",
     IdentityClaim(x_m, P_m * (u_m + f_h)), context=HW, section="5.2")
_rec("teleop.slave", "(5.2)", Kind.DEFINITION, "slave x_s = P_s(u_s + f_e)",
     IdentityClaim(x_s, P_s * (sp.Symbol("u_s") + f_e)), context=HW, section="5.2")
_rec("teleop.human", "(5.3)", Kind.DEFINITION, "human operator f_h = -x_m/P_h + f_h^*",
     IdentityClaim(f_h, -x_m / P_h + f_h_star), context=HW, section="5.2")
_rec("teleop.environment", "(5.4)", Kind.DEFINITION, "environment f_e = -x_s/P_e + f_e^*",
     IdentityClaim(f_e, -x_s / P_e + f_e_star), context=HW, section="5.2")
with sp.evaluate(False):
    _55 = sp.MatMul(CONTROLLER, sp.ImmutableMatrix([x_m, x_s]))
_rec("teleop.controller", "(5.5)", Kind.DEFINITION, "the four-channel position controller",
     IdentityClaim(sp.ImmutableMatrix([u_m, u_s]), _55), context=HW, section="5.2")

# ---------------------------------------------------------------- 5.3.1 parameterizing the free-free dynamics
_56 = sp.MatAdd(sp.ImmutableMatrix([[-Cp_m, 0], [0, -Cp_s]]),
                sp.MatMul(B, sp.ImmutableMatrix([[-1, A], [1 / A, -1]]), evaluate=False), evaluate=False)
_rec("teleop.decomposition", "(5.6)", Kind.DEFINITION,
     "the controller as local compensation plus a virtual coupler of gain B on x_m - A x_s",
     IdentityClaim(CONTROLLER, _56), section="5.3.1",
     note="(5.6) gives A B = C_4 and B/A = C_1, so B^2 = C_1 C_4: A and B are rational transfer functions only "
          "when C_1 C_4 is the square of a rational function (decompose_controller raises otherwise, e.g. "
          "C_1 = 1, C_4 = s + 1); otherwise they exist frequency by frequency, B(jw) = +-sqrt(C_1 C_4)(jw). "
          "Where it exists the decomposition is unique up to the sign of (A, B).")
_rec("teleop.shaped_master", "(5.7)", Kind.DEFINITION, "shaped master T_m = P_m/(1 + P_m C'_m)",
     IdentityClaim(T_m, P_m / (1 + P_m * Cp_m)), section="5.3.1",
     consistency=IdentityClaim(T_m, P_m / (1 + P_m * Cp_m)))
_rec("teleop.shaped_slave", "(5.8)", Kind.DEFINITION, "shaped slave T_s = P_s/(1 + P_s C'_s)",
     IdentityClaim(T_s, P_s / (1 + P_s * Cp_s)), section="5.3.1",
     consistency=IdentityClaim(T_s, P_s / (1 + P_s * Cp_s)))
_rec("teleop.coupler_inputs", "(5.9)", Kind.IDENTITY,
     "the feedback left after removing C'_m x_m and C'_s x_s: u' = u + diag(C'_m, C'_s) x",
     IdentityClaim(sp.ImmutableMatrix([up_m, up_s]),
              sp.MatMul(sp.ImmutableMatrix([[-B, A * B], [B / A, -B]]), sp.ImmutableMatrix([x_m, x_s]),
                        evaluate=False)), section="5.3.1")
_rec("teleop.loop_transformation", "Figure 5.2", Kind.CLAIM,
     "Fig. 5.2(b) (T_m, T_s with the coupler (5.9)) has the free-free dynamics of Fig. 5.2(a)",
     IdentityClaim(T_FF_SHAPED, T_FF), part="loop transformation", section="5.3.1",
     source="The transformed feedback system, in terms of the parameters T_m, T_s, A, and B, is shown in Fig. 5.2(b).")
_rec("teleop.coupler_tracking_error", "Section 5.3.1", Kind.CLAIM,
     "u'_m and u'_s are proportional to the generalized tracking error x_m - A x_s",
     IdentityClaim(sp.ImmutableMatrix([up_m, up_s]),
                   sp.ImmutableMatrix([-B * (x_m - A * x_s), B / A * (x_m - A * x_s)])),
     part="coupler acts on x_m - A x_s", section="5.3.1",
     source="the feedback remaining in u'_m and u'_s after removing the contribution due to C'_m x_m and "
            "C'_s x_s is proportional to the generalized tracking error x_m - Ax_s.")
_rec("teleop.symmetric_coupler", "Section 5.3.1", Kind.CLAIM,
     "with A = 1 the coupler forces are equal and opposite (a mechanical element such as a spring-damper)",
     IdentityClaim(sp.ImmutableMatrix([C_m + Cp_m + C_1, C_4 + C_s + Cp_s]), sp.ImmutableMatrix([0, 0]), SYM),
     part="A = 1: a parallel spring-damper", section="5.3.1",
     source="When A = 1 at all frequencies, the network of transfer functions (5.9) can describe, for example, "
            "the response of a parallel spring-damper.")
_rec("teleop.master_reference", "Section 5.3.1", Kind.LIMIT,
     "as A -> 0 the master does not respond to the slave side (x_m/f_e -> 0): x_m is a reference for the slave",
     LimitClaim(T_FF[0, 1], A, sp.Integer(0), sp.Integer(0)), part="A -> 0", section="5.3.1",
     source="as A approaches zero, the master position x_m becomes a reference signal for the slave to track")
_rec("teleop.slave_reference", "Section 5.3.1", Kind.LIMIT,
     "as A -> oo the slave does not respond to the master side (x_s/f_h -> 0): x_s is a reference for the master",
     LimitClaim(T_FF[1, 0], A, sp.oo, sp.Integer(0)), part="A -> oo", section="5.3.1",
     source="as A approaches infinity, the slave position x_s becomes a reference signal to be tracked by the "
            "master")

# ---------------------------------------------------------------- 5.3.2-5.3.3 performance models
_rec("teleop.t_se", "Section 5.3.2", Kind.DEFINITION, "shaped slave coupled with the environment",
     IdentityClaim(T_se, T_s * P_e / (T_s + P_e)), part="T_se", section="5.3.2",
     source="We denote these combined dynamics by T_{se} \\triangleq T_s P_e / (T_s + P_e).")
_D10 = 1 / (1 + B * (T_m + T_se))
_rec("teleop.transparency_responses", "(5.10)", Kind.IDENTITY, "responses of x_m and x_s to f_h and f_e^* (Fig. 5.3)",
     IdentityClaim(X_TRANSPARENCY, _scaled(_D10, [[T_m + T_m * T_se * B, T_m * T_se * B / A],
                                             [T_m * T_se * A * B, T_se + T_m * T_se * B]])), section="5.3.2",
     erratum=KnownErratum(A_SWAP, consequence="(5.17), (5.30), (5.31), (6.5), (6.6) carry the same interchange; "
                                               "every result with A = 1 survives"))
_rec("teleop.theta_h", "(5.11)", Kind.DEFINITION, "transparency distortion for the operator force",
     IdentityClaim(Theta_h, (X_TRANSPARENCY[0, 0] - P_e) / P_e), section="5.3.2")
_rec("teleop.theta_e", "(5.12)", Kind.DEFINITION, "transparency distortion for the environment force",
     IdentityClaim(Theta_e, (X_TRANSPARENCY[0, 1] - P_e) / P_e), section="5.3.2")
_rec("teleop.z_theta", "(5.13)", Kind.IDENTITY, "z_Theta = (x_m - P_e(f_h + f_e^*))/P_e = Theta_h f_h + Theta_e f_e^*",
     IdentityClaim(z_Theta, Theta_h * f_h + Theta_e * f_e_star), section="5.3.2")
_rec("teleop.t_mh", "Section 5.3.3", Kind.DEFINITION, "shaped master coupled with the operator",
     IdentityClaim(T_mh, T_m * P_h / (T_m + P_h)), part="T_mh", section="5.3.3",
     source="the combined dynamics of the master and human T_{mh} \\triangleq T_m P_h / (T_m + P_h)")
_rec("teleop.t_se_tracking", "Section 5.3.3", Kind.CLAIM,
     "the slave coupled with the environment in Fig. 5.4, as printed with P_s",
     IdentityClaim(T_se, P_s * P_e / (P_s + P_e)), part="T_se in Fig. 5.4", section="5.3.3",
     source="the combined dynamics of the slave and environment T_{se} \\triangleq P_s P_e / (P_s + P_e)",
     erratum=KnownErratum("in Fig. 5.4 the slave is the shaped T_s: T_se = T_s P_e/(T_s + P_e) as in Section 5.3.2; "
                          "P_s is a typo",
                          consequence="(5.14) and (5.30)-(5.35) hold with the Section 5.3.2 definition"))
_D14 = 1 / (1 + B * (T_mh + T_se))
_rec("teleop.tracking_responses", "(5.14)", Kind.IDENTITY, "responses of x_m and x_s to f_h^* and f_e^* (Fig. 5.4)",
     IdentityClaim(X_TRACKING, _scaled(_D14, [[T_mh + T_mh * T_se * B, T_mh * T_se * B / A],
                                         [T_mh * T_se * A * B, T_se + T_mh * T_se * B]])), section="5.3.3",
     erratum=KnownErratum(A_SWAP, consequence="Phi_h and Phi_e (5.30)-(5.31) inherit it; A = 1 results survive"))
_rec("teleop.z_phi", "(5.15)", Kind.DEFINITION, "tracking error z_Phi = x_m - x_s = Phi_h f_h^* + Phi_e f_e^*",
     IdentityClaim(z_Phi, Phi_h * f_h_star + Phi_e * f_e_star), section="5.3.3",
     consistency=IdentityClaim(z_Phi, Phi_h * f_h_star + Phi_e * f_e_star))

# ---------------------------------------------------------------- 5.4.1 transparency
_rec("teleop.theta_h_closed", "(5.16)", Kind.IDENTITY, "Theta_h in the design parameters",
     IdentityClaim(Theta_h, ((T_m + T_m * T_se * B) / (1 + B * (T_m + T_se)) - P_e) / P_e), section="5.4.1")
_rec("teleop.theta_e_closed", "(5.17)", Kind.IDENTITY, "Theta_e in the design parameters",
     IdentityClaim(Theta_e, (T_m * T_se * B / A / (1 + B * (T_m + T_se)) - P_e) / P_e), section="5.4.1",
     erratum=KnownErratum("x_m/f_e^* carries A B (see (5.10)): the printed A^{-1} should be A",
                          consequence="with A = 1, as used from (5.18) on, nothing changes"))
_rec("teleop.theta_h_high_gain", "(5.18)", Kind.LIMIT, "A = 1, |B| -> oo: Theta_h -> Theta^*",
     LimitClaim(Theta_h, B, sp.oo, Theta_star, given=SYM), section="5.4.1")
_rec("teleop.theta_e_high_gain", "(5.19)", Kind.LIMIT, "A = 1, |B| -> oo: Theta_e -> Theta^*",
     LimitClaim(Theta_e, B, sp.oo, Theta_star, given=SYM), section="5.4.1")
_rec("teleop.theta_star", "(5.20)", Kind.DEFINITION, "Theta^*, the high-gain distortion",
     IdentityClaim(Theta_star, T_m * T_se / (P_e * (T_m + T_se)) - 1), section="5.4.1")
_rec("teleop.theta_star_tms", "(5.21)", Kind.IDENTITY, "Theta^* = -P_e/(T_ms + P_e)",
     IdentityClaim(Theta_star, -P_e / (T_m * T_s / (T_m + T_s) + P_e)), section="5.4.1",
     note="the text says 'from the definitions of T_mh and T_se'; T_mh plays no role, (5.21) follows from those of "
          "T_se and (5.22)")
_rec("teleop.t_ms", "(5.22)", Kind.DEFINITION, "rigidly coupled master and slave",
     IdentityClaim(T_ms, T_m * T_s / (T_m + T_s)), section="5.4.1")
_rec("teleop.a", "(5.23)", Kind.DEFINITION, "a = |P_e/T_ms| at a frequency", IdentityClaim(a, sp.Abs(P_e / T_ms)),
     section="5.4.1")
_CLASS_E = Hypothesis("P_e in E: a_l <= |P_e/T_ms| <= a_u, with a_l > 0 and a_u < 1",
                      conditions=(sp.StrictLessThan(a_u, 1), sp.LessThan(a_l, a_u), sp.StrictLessThan(a_l, 1)))
_SPEC_E = (lower(a_l, Z_E), upper(a_u, Z_E))
_rec("teleop.prop541_lower", "(5.24)", Kind.PROPOSITION, "Proposition 5.4.1, lower bound: |Theta^*| >= a_l/(1 + a_l)",
     Inequality(sp.Abs(Theta_star), ">=", a_l / (1 + a_l), specs=_SPEC_E), part="Proposition 5.4.1, lower",
     hypotheses=(_CLASS_E,), section="5.4.1",
     recipe=IntervalBound(Theta_star, (Z_E,), "lower", Z_E, (a_l, a_u), anchor="(5.21)"))
_rec("teleop.prop541_upper", "(5.24)", Kind.PROPOSITION, "Proposition 5.4.1, upper bound: |Theta^*| <= a_u/(1 - a_u)",
     Inequality(sp.Abs(Theta_star), "<=", a_u / (1 - a_u), specs=_SPEC_E), part="Proposition 5.4.1, upper",
     hypotheses=(_CLASS_E,), section="5.4.1",
     recipe=IntervalBound(Theta_star, (Z_E,), "upper", Z_E, (a_l, a_u), anchor="(5.21)"))
_rec("teleop.triangle_lower", "(5.25)", Kind.INEQUALITY, "triangle inequality on (5.21): |Theta^*| >= a/(1 + a)",
     Inequality(sp.Abs(Theta_star), ">=", a / (1 + a), specs=(equal(a, Z_E),)), part="lower", section="5.4.1",
     recipe=TriangleBound(Theta_star, (Z_E,), "lower", anchor="(5.21)"))
_rec("teleop.triangle_upper", "(5.25)", Kind.INEQUALITY, "triangle inequality on (5.21): |Theta^*| <= a/|1 - a|",
     Inequality(sp.Abs(Theta_star), "<=", a / sp.Abs(1 - a), specs=(equal(a, Z_E),)), part="upper",
     section="5.4.1", recipe=TriangleBound(Theta_star, (Z_E,), "upper", anchor="(5.21)"))
_rec("teleop.theta_h_rigid", "(5.26)", Kind.LIMIT, "|T_m|, |T_s| -> oo (so |T_ms| -> oo): Theta_h -> 1/(B P_e)",
     LimitClaim(Theta_h, (T_m, T_s), sp.oo, 1 / (B * P_e)), section="5.4.1")
_rec("teleop.theta_e_rigid", "(5.27)", Kind.LIMIT, "A = 1, |T_m|, |T_s| -> oo: Theta_e -> 0",
     LimitClaim(Theta_e, (T_m, T_s), sp.oo, sp.Integer(0), given=SYM), section="5.4.1")
_rec("teleop.prop542_upper", "(5.28)", Kind.PROPOSITION,
     "Proposition 5.4.2: for |P_e| >= m, lim |Theta_h| <= 1/(m |B|)",
     Inequality(sp.Abs(Theta_h_limit), "<=", 1 / (m * sp.Abs(B)), specs=(lower(m, P_e),)),
     part="Proposition 5.4.2, |P_e| >= m", section="5.4.1",
     recipe=TriangleBound(Theta_h_limit, (B, P_e), "upper", anchor="(5.26)"))
_rec("teleop.prop542_lower", "(5.29)", Kind.PROPOSITION,
     "Proposition 5.4.2: for |P_e| <= m, lim |Theta_h| >= 1/(m |B|)",
     Inequality(sp.Abs(Theta_h_limit), ">=", 1 / (m * sp.Abs(B)), specs=(upper(m, P_e),)),
     part="Proposition 5.4.2, |P_e| <= m", section="5.4.1",
     recipe=TriangleBound(Theta_h_limit, (B, P_e), "lower", anchor="(5.26)"))

# ---------------------------------------------------------------- 5.4.2 tracking
_rec("teleop.phi_h_closed", "(5.30)", Kind.IDENTITY, "Phi_h = (1,1) - (2,1) of (5.14)",
     IdentityClaim(Phi_h, (T_mh + T_mh * T_se * B * (1 - A)) / (1 + B * (T_mh + T_se))), section="5.4.2",
     erratum=KnownErratum("the (2,1) entry of (5.14) is T_mh T_se B/A: the factor is (1 - 1/A), not (1 - A)",
                          consequence="with A = 1, (5.32)-(5.35) are unaffected"))
_rec("teleop.phi_e_closed", "(5.31)", Kind.IDENTITY, "Phi_e = (1,2) - (2,2) of (5.14)",
     IdentityClaim(Phi_e, (-T_se + T_mh * T_se * B * (1 / A - 1)) / (1 + B * (T_mh + T_se))), section="5.4.2",
     erratum=KnownErratum("the (1,2) entry of (5.14) is T_mh T_se A B: the factor is (A - 1), not (1/A - 1)",
                          consequence="with A = 1, (5.32)-(5.35) are unaffected"))
_rec("teleop.phi_h_high_gain", "(5.32)", Kind.LIMIT, "A = 1, |B| -> oo: Phi_h -> 0",
     LimitClaim(Phi_h, B, sp.oo, sp.Integer(0), given=SYM), section="5.4.2")
_rec("teleop.phi_e_high_gain", "(5.33)", Kind.LIMIT, "A = 1, |B| -> oo: Phi_e -> 0",
     LimitClaim(Phi_e, B, sp.oo, sp.Integer(0), given=SYM), section="5.4.2")
_rec("teleop.phi_h_rigid", "(5.34)", Kind.LIMIT, "A = 1, |T_m|, |T_s| -> oo: Phi_h -> P_h/(1 + B(P_h + P_e))",
     LimitClaim(Phi_h, (T_m, T_s), sp.oo, P_h / (1 + B * (P_h + P_e)), given=SYM), section="5.4.2")
_rec("teleop.phi_e_rigid", "(5.35)", Kind.LIMIT, "A = 1, |T_m|, |T_s| -> oo: Phi_e -> -P_e/(1 + B(P_h + P_e))",
     LimitClaim(Phi_e, (T_m, T_s), sp.oo, -P_e / (1 + B * (P_h + P_e)), given=SYM), section="5.4.2")

# ---------------------------------------------------------------- 5.5 steer-by-wire
_S55 = "Section 5.5"
_rec("teleop.sbw_design_a", "(5.36)", Kind.EXAMPLE, "design (a): A = 1, B = 150, no shaping (T_m = P_m, T_s = P_s)",
     IdentityClaim(CONTROLLER, sp.ImmutableMatrix([[-150, 150], [150, -150]]), design_a()), section="5.5.1")
_rec("teleop.sbw_design_b", "(5.37)", Kind.EXAMPLE, "design (b): (5.6) with C'_m = -0.3 s, C'_s = -1.2 s",
     IdentityClaim(CONTROLLER, sp.ImmutableMatrix([[sp.Float("0.3") * s - 150, 150], [150, sp.Float("1.2") * s - 150]]),
              design_b()), section="5.5.1")
for who, Pq, Cq, j, b0, b1 in (("master", P_m, Cp_m, J_m, "0.6", "0.3"), ("slave", P_s, Cp_s, J_s, "1.5", "0.3")):
    cp = "-0.3" if who == "master" else "-1.2"
    _rec(f"teleop.sbw_{who}_damping", _S55, Kind.CLAIM,
         f"C'_{who[0]} = {cp} s reduces the {who} damping from {b0} to {b1} N-m-s/rad, for any inertia",
         IdentityClaim(Pq / (1 + Pq * Cq), 1 / (j * s**2 + sp.Float(b1) * s),
                  ((Pq, 1 / (j * s**2 + sp.Float(b0) * s)), (Cq, sp.Float(cp) * s))),
         part=f"{who} damping {b0} -> {b1}", section="5.5.1", conventions=(),
         source="we let C'_m = -0.3s and C'_s = -1.2s ... reduce the steering-wheel damping from 0.6 N-m-s/rad to "
                "0.3 N-m-s/rad ... reduce damping from 1.5 N-m-s/rad to 0.3 N-m-s/rad")
with sp.evaluate(False):  # the decimals as printed, computed exactly by the checkers
    _FRACTIONS = sp.ImmutableMatrix([(sp.Float("0.6") - sp.Float("0.3")) / sp.Float("0.6"),
                                     (sp.Float("1.5") - sp.Float("0.3")) / sp.Float("1.5")])
_rec("teleop.sbw_cancelled_fraction", "Figure 5.6", Kind.CLAIM,
     "design (b) cancels 50% of the master damping and 80% of the slave damping",
     IdentityClaim(_FRACTIONS, sp.ImmutableMatrix([sp.Float("0.5"), sp.Float("0.8")])), part="50% and 80%",
     section="5.5.1",
     conventions=(), source="Design (b) cancels 50% of the master damping and 80% of the slave damping.")
_rec("teleop.sbw_unity_asymptotes", _S55, Kind.CLAIM,
     "the bounds of Propositions 5.4.1-5.4.2 are unity at |P_e| = (1/2)|T_ms| and at |P_e| = |1/B|",
     IdentityClaim(sp.ImmutableMatrix([a_u / (1 - a_u), 1 / (m * sp.Abs(B))]), sp.ImmutableMatrix([1, 1]),
              ((a_u, sp.Rational(1, 2)), (m, 1 / sp.Abs(B)))), part="unity bounds", section="5.5.2", conventions=(),
     source="the bounds on distortion provided by Propositions 5.4.1 and 5.4.2 are unity when |P_e(j\\omega)| \\leq "
            "1/2|T_{ms}(j\\omega)| and |P_e(j\\omega)| \\geq |B(j\\omega)^{-1}|.")
_DRIVER = ((P_m, master()), (P_h, master()))
_rec("teleop.sbw_driver", _S55, Kind.CLAIM, "the driver P_h = P_m doubles the mass and damping of the steering wheel",
     IdentityClaim(P_m * P_h / (P_m + P_h), 1 / (2 * J_m * s**2 + 2 * sp.Float("0.6") * s), _DRIVER),
     part="driver doubles mass and damping", section="5.5.2", conventions=(),
     source="we assume a very simple model for the driver: P_h = P_m. In effect, the driver doubles the mass and "
            "damping of the steering-wheel.")
_ROAD_WHEEL = Hypothesis("the road wheel P_e is stable (finite DC gain: an aligning stiffness)",
                         classes=((P_e, TFClass(stable=True)),))
for d in ("a", "b"):
    g = design(d, chosen=False, env=False, driver=True)
    _rec(f"teleop.sbw_dc_tracking_{d}", "Figure 5.9", Kind.CLAIM,
         f"design ({d}): at DC Phi_h = 1/150 rad/N-m, the DC compliance of the coupler (any inertias, P_e(0) finite)",
         LimitClaim(Phi_h, omega, sp.Integer(0), sp.Rational(1, 150), given=g), part=f"({d}) DC tracking 1/150",
         hypotheses=(_ROAD_WHEEL,),
         section="5.5.2", note="the text writes Phi_f for Phi_h",
         source="At DC, the response of Phi_f is 1/150 rad/N-m, which is simply the DC stiffness of the virtual "
                "coupler.")
    _rec(f"teleop.sbw_dc_tracking_env_{d}", "Figure 5.9", Kind.CLAIM,
         f"design ({d}): zero DC tracking error for environment forces (poles at the origin of P_m and P_h)",
         LimitClaim(Phi_e, omega, sp.Integer(0), sp.Integer(0), given=g), part=f"({d}) DC tracking of f_e^*",
         hypotheses=(_ROAD_WHEEL,),
         section="5.5.2",
         source="There is zero DC tracking error in response to exogenous environment forces f_e^* due to a pole at "
                "the origin in both the master and human operator dynamics.")

# claims that need the unprinted inertias and road wheel
_UNITY = {"a": ("0.3", "0.4"), "b": ("0.9", "0.5")}
for d, (f0, level) in _UNITY.items():
    _rec(f"teleop.sbw_unity_{d}", "Figure 5.8", Kind.CLAIM,
         f"design ({d}): the transparency diagram predicts unity worst-case distortion at {f0} Hz "
         "(|P_e| = (1/2)|T_ms| there)",
         FrequencyClaim(2 * P_e / T_ms, "crossing", "==", sp.Float(f0), tolerance=sp.Rational(5, 100),
                        band=(sp.Rational(1, 100), sp.Integer(5)), given=design(d)),
         part=f"({d}) unity distortion at {f0} Hz", section="5.5.2", conventions=(), chosen_data=CHOSEN_TEXT,
         source="The transparency diagram predicts a worst-case performance of unity distortion at 0.3 and 0.9 Hz "
                "for designs (a) and (b)")
    for q in (Theta_h, Theta_e):
        _rec(f"teleop.sbw_{q.name.lower()}_{d}", "Figure 5.9", Kind.CLAIM,
             f"design ({d}): |{q}| is approximately {level} at {f0} Hz",
             FrequencyClaim(q, "at", "approx", sp.Float(level), band=(sp.Float(f0), None), given=design(d)),
             part=f"({d}) |{q}| ~ {level} at {f0} Hz", section="5.5.2", conventions=(), chosen_data=CHOSEN_TEXT,
             source="whereas |\\Theta_h^{(a)}| and |\\Theta_e^{(a)}| are approximately 0.4 at 0.3 Hz and "
                    "|\\Theta_h^{(b)}| and |\\Theta_e^{(b)}| are approximately 0.5 at 0.9 Hz.")
_rec("teleop.sbw_resonance", "Figure 5.9", Kind.CLAIM,
     "the peak of |Theta_h| is near 11 Hz, the master-slave resonance through the coupler (design (b))",
     FrequencyClaim(Theta_h, "argmax", "==", sp.Integer(11), band=(sp.Integer(3), sp.Integer(30)),
                    tolerance=sp.Rational(1, 2), given=design("b")), part="11 Hz resonance", section="5.5.2",
     conventions=(), chosen_data=CHOSEN_TEXT,
     source="The peaks and valleys in Theta_h and Theta_e around 11 Hz are coincident with a resonant frequency "
            "between the master and slave sprung by the virtual coupler.")
_rec("teleop.sbw_inertia_b", "Section 5.5.2", Kind.CLAIM,
     "with the damping of design (b), inertia dominates T_ms above 1 Hz: |(J_m + J_s) w| > 0.6 there",
     FrequencyClaim((J_m + J_s) * s / sp.Float("0.6"), "band", ">",
                    sp.Integer(1), band=(sp.Integer(1), None), tolerance=sp.Rational(1, 2),
                    given=((J_m, sp.Rational(44, 1000)), (J_s, sp.Rational(88, 1000)))),
     part="inertia above 1 Hz", section="5.5.2", conventions=(), chosen_data=CHOSEN_TEXT,
     source="With the effective damping in design (b), inertial effects dominate above 1 Hz")
_rec("teleop.sbw_wider_band", "Figure 5.9", Kind.CLAIM,
     "design (b) keeps |Theta_h| low (< 0.1) over a wider bandwidth than design (a)",
     FrequencyClaim(Theta_h, "bandwidth", ">", None, level=sp.Rational(1, 10), given=design("b"),
                    other=(Theta_h, design("a"))),
     part="(b) wider low-distortion band", section="5.5.2", conventions=(), chosen_data=CHOSEN_TEXT,
     source="As predicted, design (b) achieves low distortion over a wider bandwidth than design (a).")
for q in (Phi_h, Phi_e):
    _rec(f"teleop.sbw_{q.name.lower()}_peak_raised", "Figure 5.9", Kind.CLAIM,
         f"partially cancelling the hardware damping (design (b)) raises the resonant peak of |{q}| over design (a)",
         FrequencyClaim(q, "peak", ">", None, band=(sp.Integer(5), sp.Integer(20)), given=design("b", driver=True),
                        other=(q, design("a", driver=True))),
         part=f"{q} peak raised by (b)", section="5.5.2", conventions=(), chosen_data=CHOSEN_TEXT,
         note="'around 11 Hz' read as the band 5-20 Hz of the master-slave resonance: with the driver (P_h = P_m) "
              "on the master the tracking peak sits at 8.7 Hz on the chosen inertias",
         source="Around 11 Hz, the effect of partially cancelling hardware damping is to increase the peak resonant "
                "response.")
_rec("teleop.sbw_not_limited_by_b", "Figure 5.8", Kind.CLAIM,
     "transparency is limited by T_ms, not by B: |P_e| > |1/B| wherever |P_e| < (1/2)|T_ms^(b)| (below 0.9 Hz)",
     FrequencyClaim(B * P_e, "band", ">", sp.Integer(1), band=(None, sp.Float("0.9")), given=design("b")),
     part="limited by T_ms, not B", section="5.5.2", conventions=(), chosen_data=CHOSEN_TEXT,
     source="transparency for the particular road-wheel steering dynamics is not limited by the virtual coupler "
            "gain B but by the dynamics of the shaped master and slave, T_m and T_s.")
