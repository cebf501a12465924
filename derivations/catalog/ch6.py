"""Chapter 6, Algebraic tradeoffs in teleoperation: the records of the chapter.

Equations (6.1)-(6.11), Proposition 6.2.1 and the claims of the steer-by-wire example (Section 6.3).

Models: :mod:`hapticsym.derivations.models.teleoperation`.  The output sensitivity ``S`` (6.1) is
solved from ``x = P u + d`` with ``u = C x`` (an output disturbance ``d``), ``T_ff`` from
Fig. 5.2(a).  In the ``teleoperator`` context ``S`` keeps ``P_m, P_s`` and the controller
composed by (5.6)-(5.8); ``S^*`` is the limit ``B -> oo`` (a :class:`~hapticsym.derivations.models.context.LimitOf`).
"""

from __future__ import annotations

import sympy as sp

from hapticsym.derivations.catalog.ch5 import A_SWAP, CONV, HW, SYM, TELE, _scaled
from hapticsym.derivations.examples.steer_by_wire import CHOSEN_TEXT, design
from hapticsym.derivations.models.teleoperation import (
    C_1,
    C_4,
    CONTROLLER,
    S_FF,
    S_STAR,
    T_FF,
    Z_E,
    A,
    B,
    C_m,
    C_s,
    P_e,
    P_m,
    P_s,
    T_m,
    T_ms,
    T_s,
    Theta_star,
    f_e,
    f_h,
    x_m,
    x_s,
)
from hapticsym.derivations.recipes.bounds import TriangleBound, WorstCaseBound
from hapticsym.derivations.statements.forms import FrequencyClaim, IdentityClaim, Inequality, LimitClaim
from hapticsym.derivations.statements.record import Hypothesis, Kind, KnownErratum, Record
from hapticsym.derivations.statements.registry import register
from hapticsym.derivations.statements.specs import equal, upper, worst
from hapticsym.derivations.symbols import omega

epsilon, m, a_u = sp.symbols("epsilon m a_u", positive=True)
_PLANT = sp.ImmutableMatrix([[P_m, 0], [0, P_s]])
_INV_P = sp.ImmutableMatrix([[1 / P_m, 1 / P_s], [1 / P_m, 1 / P_s]])


def _rec(key, label, kind, statement, printed, context=TELE, conventions=(CONV,), **kw) -> Record:
    return register(Record(key=key, label=label, chapter=6, kind=kind, statement=statement, context=context,
                           printed=printed, conventions=conventions, **kw))


def _return_difference() -> sp.Basic:
    return sp.MatAdd(sp.Identity(2), sp.MatMul(-1, _PLANT, CONTROLLER, evaluate=False), evaluate=False)


# ---------------------------------------------------------------- 6.2
_rec("tradeoff.output_sensitivity", "(6.1)", Kind.DEFINITION, "output sensitivity of the free-free dynamics",
     IdentityClaim(S_FF, sp.Inverse(_return_difference())), context=HW, section="6.2",
     consistency=IdentityClaim(S_FF, sp.Inverse(_return_difference())),
     note="solved from x = P u + d, u = C x: S is the response of x to the output disturbance d")
_rec("tradeoff.no_feedback", "Section 6.2", Kind.LIMIT, "as the controller elements approach 0, S -> I: S_11 -> 1",
     LimitClaim(S_FF[0, 0], (C_m, C_4, C_1, C_s), sp.Integer(0), sp.Integer(1)), context=HW, part="S -> I (1,1)",
     section="6.2", source="in the absence of feedback, or as the elements of the controller approach 0, the "
                           "sensitivity function approaches I.")
_rec("tradeoff.no_feedback_offdiagonal", "Section 6.2", Kind.LIMIT,
     "as the controller elements approach 0, S -> I: S_12 -> 0",
     LimitClaim(S_FF[0, 1], (C_m, C_4, C_1, C_s), sp.Integer(0), sp.Integer(0)), context=HW, part="S -> I (1,2)",
     section="6.2", source="in the absence of feedback, or as the elements of the controller approach 0, the "
                           "sensitivity function approaches I.")
with sp.evaluate(False):
    _62 = sp.MatMul(T_FF, sp.ImmutableMatrix([f_h, f_e]))
_rec("tradeoff.free_free", "(6.2)", Kind.DEFINITION, "the free-free dynamics T_ff",
     IdentityClaim(sp.ImmutableMatrix([x_m, x_s]), _62), context=HW, section="6.2")
_rec("tradeoff.free_free_hardware", "(6.3)", Kind.IDENTITY, "T_ff = (I - diag(P_m, P_s) C)^{-1} diag(P_m, P_s)",
     IdentityClaim(T_FF, sp.MatMul(sp.Inverse(_return_difference()), _PLANT, evaluate=False)), context=HW,
     section="6.2")
_rec("tradeoff.free_free_sensitivity", "(6.4)", Kind.IDENTITY, "T_ff = S diag(P_m, P_s), the analogue of R = S P",
     IdentityClaim(T_FF, sp.MatMul(S_FF, _PLANT, evaluate=False)), context=HW, section="6.2")
_D = 1 / (1 + B * (T_m + T_s))
_rec("tradeoff.free_free_design", "(6.5)", Kind.IDENTITY, "T_ff in the design parameters",
     IdentityClaim(T_FF, _scaled(_D, [[T_m + T_m * T_s * B, T_m * T_s * B / A],
                                      [T_m * T_s * A * B, T_s + T_m * T_s * B]])),
     section="6.2", erratum=KnownErratum(A_SWAP, consequence="(6.6) inherits it; (6.7) onwards (A = 1) survive"))
_rec("tradeoff.sensitivity_design", "(6.6)", Kind.IDENTITY, "S in the design parameters",
     IdentityClaim(S_FF, _scaled(_D, [[(T_m + T_m * T_s * B) / P_m, T_m * T_s * B / A / P_s],
                                 [T_m * T_s * A * B / P_m, (T_s + T_m * T_s * B) / P_s]])),
     section="6.2", erratum=KnownErratum(A_SWAP, consequence="with A = 1, (6.7) and Proposition 6.2.1 survive"))
_rec("tradeoff.sensitivity_high_gain", "(6.7)", Kind.LIMIT, "A = 1, B -> oo: each element of S is T_ms/P_m or T_ms/P_s",
     IdentityClaim(S_STAR, sp.ImmutableMatrix([[T_ms / P_m, T_ms / P_s], [T_ms / P_m, T_ms / P_s]]), SYM),
     section="6.2",
     note="the entries of S^* are the exact limits B -> oo of those of S (LimitOf quantities)")

# Proposition 6.2.1 and its proof
_HYP = Hypothesis("|Theta^*(jw)| <= epsilon for all P_e with |P_e(jw)| <= m (and A = 1)")
_WORST = worst(epsilon, Theta_star, P_e, m)
for (i, j), pq in (((0, 0), "P_m"), ((0, 1), "P_s"), ((1, 0), "P_m"), ((1, 1), "P_s")):
    _rec(f"tradeoff.prop621_{i + 1}{j + 1}", "(6.8)", Kind.PROPOSITION,
         f"Proposition 6.2.1, element ({i + 1},{j + 1}): |S^*| >= m(1 + eps)/eps |1/{pq}|",
         Inequality(sp.Abs(S_STAR[i, j]), ">=", m * (1 + epsilon) / epsilon * sp.Abs(_INV_P[i, j]),
                    specs=(_WORST,), given=SYM),
         part=f"Proposition 6.2.1 ({i + 1},{j + 1})", hypotheses=(_HYP,), section="6.2",
         recipe=WorstCaseBound(S_STAR[i, j], (P_m, P_s), Z_E, T_ms, anchor="(6.7)"),
         note="the proof cites Proposition 5.4.1 in the converse direction (|Theta^*| <= a_u/(1 - a_u) does not "
              "imply a <= a_u for one P_e); it holds because the hypothesis covers every phase of P_e: the worst "
              "case |P_e/T_ms| = a on the negative real axis gives |Theta^*| = a/(1 - a) exactly")
_rec("tradeoff.prop621_au", "(6.9)", Kind.IDENTITY, "with a_u = eps/(1 + eps), a_u/(1 - a_u) = eps",
     IdentityClaim(a_u / (1 - a_u), epsilon, ((a_u, epsilon / (1 + epsilon)),)), section="6.2", conventions=())
_rec("tradeoff.prop621_ratio", "(6.10)", Kind.INEQUALITY,
     "the hypothesis holds for the worst phase of P_e: |P_e/T_ms| <= a_u for every |P_e| <= m",
     Inequality(sp.Abs(Z_E), "<=", a_u, specs=(upper(a_u, Z_E),)), section="6.2",
     recipe=TriangleBound(Z_E, (Z_E,), "upper", anchor="(5.23)"),
     note="as printed (6.10) restates the class bound; that it follows from (6.9) is the worst-case argument "
          "checked with (6.8)")
_rec("tradeoff.prop621_tms", "(6.11)", Kind.INEQUALITY, "|T_ms| >= m/a_u (at |P_e| = m)",
     Inequality(sp.Abs(T_ms), ">=", m / a_u, specs=(upper(a_u, Z_E), equal(m, P_e))), section="6.2",
     recipe=TriangleBound(T_ms, (P_e, Z_E), "lower", anchor="(5.23)"))
_rec("tradeoff.halving", "Section 6.2", Kind.LIMIT,
     "for small eps, halving the distortion doubles the sensitivity bound: bound(eps/2)/bound(eps) -> 2",
     LimitClaim((m * (1 + epsilon / 2) / (epsilon / 2)) / (m * (1 + epsilon) / epsilon), epsilon, sp.Integer(0),
           sp.Integer(2)), part="halving eps doubles the cost", section="6.2", conventions=(),
     source="For small \\varepsilon, every halving of distortion doubles the cost in terms of sensitivity.")
_rec("tradeoff.unbounded", "Section 6.2", Kind.LIMIT,
     "unlike haptic rendering, the bound on S^* grows without bound as the distortion eps -> 0",
     LimitClaim(m * (1 + epsilon) / epsilon, epsilon, sp.Integer(0), sp.zoo), part="eps -> 0", section="6.2",
     conventions=(), source="Note that in contrast to haptic rendering, the sensitivity function does not approach "
                            "a finite value as distortion approaches zero.")

# ---------------------------------------------------------------- 6.3 steer-by-wire
_S63 = "Section 6.3"
_TMS_A = (P_m * P_s / (P_m + P_s))
for d in ("a", "b"):
    _rec(f"tradeoff.sbw_low_frequency_{d}", _S63, Kind.CLAIM,
         f"design ({d}): at low frequencies S approximates (6.7): S_11/S^*_11 -> 1 as w -> 0 (any inertias)",
         LimitClaim(S_FF[0, 0] / S_STAR[0, 0], omega, sp.Integer(0), sp.Integer(1),
               given=design(d, chosen=False, env=False)),
         part=f"({d}) S ~ S^* at DC", section="6.3",
         source="At low frequencies, S approximates (6.7).")
_rec("tradeoff.sbw_damping_sum", _S63, Kind.CLAIM,
     "total damping 2.1 N-m-s/rad uncompensated, 0.6 after compensation: T_ms^(b)/T_ms^(a) -> 3.5 at DC, "
     "for any inertias",
     LimitClaim((T_m * T_s / (T_m + T_s)) / _TMS_A, omega, sp.Integer(0), sp.Float("3.5"),
           given=design("b", chosen=False, env=False)),
     part="3.5-fold amplification of T_ms", section="6.3",
     source="the total damping of the uncompensated steering-wheel and rack is 2.1 N-m-s/rad, and the total damping "
            "after compensation is 0.6 N-m-s/rad. Thus feedback compensation of the hardware damping results is a "
            "3.5-fold amplification of T_ms")
_rec("tradeoff.sbw_dc_sensitivity", _S63, Kind.CLAIM,
     "the DC elements of S grow 3.5-fold: S_11^(b) / (T_ms^(a)/P_m) -> 3.5 at DC, for any inertias",
     LimitClaim(S_FF[0, 0] / (_TMS_A / P_m), omega, sp.Integer(0), sp.Float("3.5"),
           given=design("b", chosen=False, env=False)),
     part="3.5-fold DC sensitivity", section="6.3",
     source="but at the cost of a 3.5-fold increase in the DC elements of S.",
     note="design (a)'s DC element T_ms^(a)/P_m is the low-frequency value of S^(a) (record (a) S ~ S^* at DC)")
_rec("tradeoff.sbw_resonance", "Figure 6.2", Kind.CLAIM, "design (b): the peak of |S_11| is at the 11 Hz resonance",
     FrequencyClaim(S_FF[0, 0], "argmax", "==", sp.Integer(11), band=(sp.Integer(3), sp.Integer(30)),
                    tolerance=sp.Rational(1, 2), given=design("b", env=False)),
     part="11 Hz sensitivity peak", section="6.3", conventions=(), chosen_data=CHOSEN_TEXT,
     source="the peak sensitivity at the resonant frequency of 11 Hz, while induced by the feedback controller, does "
            "not provide clear benefits in performance.")
