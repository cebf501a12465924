"""Chapter 4, Virtual coupler design: the records of the chapter.

Equations (4.1)-(4.23), the claims of Sections 4.2-4.3, and the numbers of the experiment of Section 4.4.

Model: :mod:`hapticsym.derivations.models.coupler` (Fig. 4.1, coupler ``u = V11 y + V12 y'_d``).
Section 4.4 data are kept as printed (decimals as Floats, made exact by the checkers); the
coupler pole's break frequency of 185 Hz gives ``tau = 1/(2 pi 185)``, with pi taken to 40
digits so that every transfer function of the experiment stays rational.

Reading of qualitative words in Section 4.4 (stated once, used everywhere): "significant
attenuation" means ``|.| < 1/2`` (-6 dB); "approximately 1", "close" and "only slightly"
mean within a factor 2 (+-6 dB); "low distortion" means ``|Theta_c| < 0.1``; a stated
frequency or band edge is taken to the rounding of its last printed digit.
"""

from __future__ import annotations

import sympy as sp

from hapticsym.derivations.examples.section_4_4 import (
    FILTER_423,
    FILTER_PRINTED,
    P44_LIGHT,
    P44_PRINTED,
    RD1,
    RD1_PRINTED,
    RD2,
    cancellation_substitution,
    environment_substitution,
    spring_damper_substitution,
)
from hapticsym.derivations.models.coupler import (
    H11,
    H12,
    H21,
    H22,
    V11,
    V12,
    V21,
    V22,
    F,
    b,
    epsilon,
    f_e,
    k,
    tau,
    y_dp,
)
from hapticsym.derivations.recipes.bounds import TriangleBound
from hapticsym.derivations.statements.forms import (
    Equivalence,
    FrequencyClaim,
    IdentityClaim,
    Inequality,
    LimitClaim,
    StepClaim,
    ValueClaim,
)
from hapticsym.derivations.statements.record import Hypothesis, Kind, KnownErratum, Record
from hapticsym.derivations.statements.registry import register
from hapticsym.derivations.statements.specs import lower
from hapticsym.derivations.symbols import Gamma, P, R, R_d, S, Theta_c, Theta_o, f, omega, s, u, y

COUPLER = "coupler"
HAPTIC = "haptic"
CONV = "coupler: u = V11 y + V12 y'_d, f_e = V21 y + V22 y'_d (4.2), environment y'_d = R_d f_e"

_sd, _cc, _env = spring_damper_substitution, cancellation_substitution, environment_substitution


def _rec(key, label, kind, statement, printed, context=COUPLER, conventions=(CONV,), **kw) -> Record:
    return register(Record(key=key, label=label, chapter=4, kind=kind, statement=statement, context=context,
                           printed=printed, conventions=conventions, **kw))


_V = sp.ImmutableMatrix([[V11, V12], [V21, V22]])
_H = sp.ImmutableMatrix([[H11, H12], [H21, H22]])
_CANCEL = ((V22, -V21 * V12 * P / (1 - V11 * P)),)
_SD_GEN = ((V11, -F), (V12, F), (V21, F), (V22, -F))
H11_NONZERO = Hypothesis("H11 is not identically zero", conditions=(sp.Ne(H11, 0),))
V11_PROPER = Hypothesis("V11 proper and P strictly proper: V11 bounded and P -> 0 as s -> oo; "
                        "the limit is taken as P -> 0 with V11 fixed")

# ---------------------------------------------------------------- 4.2 the generalized coupler
_rec("coupler.definition", "(4.1)", Kind.DEFINITION, "the generalized virtual coupler V",
     IdentityClaim(sp.Symbol("V"), _V), section="4.2")
with sp.evaluate(False):
    _42 = sp.MatMul(_V, sp.ImmutableMatrix([y, y_dp]))
_rec("coupler.signals", "(4.2)", Kind.DEFINITION, "[u; f_e] = V [y; y'_d]",
     IdentityClaim(sp.ImmutableMatrix([u, f_e]), _42), section="4.2")
with sp.evaluate(False):
    _43 = sp.ImmutableMatrix([[P / (1 - V11 * P), V12 * P / (1 - V11 * P)],
                              [V21 * P / (1 - V11 * P), V22 + V21 * V12 * P / (1 - V11 * P)]])
_rec("coupler.closed_loop", "(4.3)", Kind.IDENTITY, "input/output response of P in feedback with V",
     IdentityClaim(_H, _43), section="4.2")
with sp.evaluate(False):
    _44 = sp.MatMul(_H, sp.ImmutableMatrix([f, y_dp]))
_rec("coupler.hybrid_matrix", "(4.4)", Kind.DEFINITION, "the hybrid matrix H of (4.3)",
     IdentityClaim(sp.ImmutableMatrix([y, f_e]), _44), section="4.2")
with sp.evaluate(False):
    _45 = sp.ImmutableMatrix([[(H11 - P) / (H11 * P), H12 / H11], [H21 / H11, H22 - H12 * H21 / H11]])
_rec("coupler.from_hybrid", "(4.5)", Kind.IDENTITY, "for H11 != 0, H determines V uniquely",
     IdentityClaim(_V, _45), hypotheses=(H11_NONZERO,), section="4.2")
_rec("coupler.ideal_hybrid", "(4.6)", Kind.DEFINITION, "perfect performance: the ideal hybrid matrix",
     IdentityClaim(_H, sp.ImmutableMatrix([[0, 1], [1, 0]])), section="4.2")
_rec("coupler.ideal_distortion", "Section 4.2", Kind.CLAIM,
     "with H = [[0, 1], [1, 0]], (4.12) gives Theta_c = 0 for every R_d",
     IdentityClaim(H11 / R_d + H12 * H21 / (1 - H22 * R_d) - 1, sp.Integer(0),
              ((H11, 0), (H12, 1), (H21, 1), (H22, 0))), part="(4.6) gives zero distortion", section="4.2",
     source="If, as in (4.6), H_{11} and H_{22} are 0, and H_{12}, and H_{21} are 1, then Theta_c is 0 regardless "
            "of the virtual environment.")
_rec("coupler.h11", "(4.7)", Kind.IDENTITY, "H11 = P/(1 - V11 P)", IdentityClaim(H11, P / (1 - V11 * P)), section="4.2")
_rec("coupler.h11_nonzero", "Section 4.2", Kind.CLAIM, "H11 vanishes only with P: no finite V11 makes it zero",
     Equivalence(sp.Eq(H11, 0), sp.Eq(P, 0), via=P, nonzero=()), part="H11 != 0", section="4.2",
     source="This term cannot be made identically zero with finite feedback V_{11}.")
_rec("coupler.h11_high_frequency", "Section 4.2", Kind.LIMIT,
     "with V11 proper and P strictly proper, H11 approaches P at high frequencies",
     LimitClaim(H11 / P, P, sp.Integer(0), sp.Integer(1)), part="H11 -> P", hypotheses=(V11_PROPER,), section="4.2",
     source="suppose that V_{11} is proper and P is strictly proper. Then H_{11} must approach the open-loop "
            "dynamics P at high frequencies.")
_rec("coupler.h12", "(4.8)", Kind.IDENTITY, "H12 = V12 H11", IdentityClaim(H12, V12 * H11), section="4.2")
_rec("coupler.h21", "(4.9)", Kind.IDENTITY, "H21 = V21 H11", IdentityClaim(H21, V21 * H11), section="4.2")
_rec("coupler.h12_strictly_proper", "Section 4.2", Kind.LIMIT,
     "with V12 proper, H12 is strictly proper: it vanishes with P", LimitClaim(H12, P, sp.Integer(0), sp.Integer(0)),
     part="H12 strictly proper", hypotheses=(V11_PROPER,), section="4.2",
     source="If the controller elements V_{12} and V_{21} are proper, it follows that H_{12} and H_{21} are "
            "strictly proper")
_rec("coupler.h21_strictly_proper", "Section 4.2", Kind.LIMIT,
     "with V21 proper, H21 is strictly proper: it vanishes with P", LimitClaim(H21, P, sp.Integer(0), sp.Integer(0)),
     part="H21 strictly proper", hypotheses=(V11_PROPER,), section="4.2",
     source="If the controller elements V_{12} and V_{21} are proper, it follows that H_{12} and H_{21} are "
            "strictly proper")
_rec("coupler.h22", "(4.10)", Kind.IDENTITY, "H22 = V22 + V21 V12 H11", IdentityClaim(H22, V22 + V21 * V12 * H11),
     section="4.2")
_rec("coupler.feedthrough_strictly_proper", "Section 4.2", Kind.LIMIT,
     "V21 V12 H11 is strictly proper", LimitClaim(V21 * V12 * H11, P, sp.Integer(0), sp.Integer(0)),
     part="V21 V12 H11 strictly proper", hypotheses=(V11_PROPER,), section="4.2",
     source="The assumptions on H_{11}, V_{21}, and V_{12} imply that V_{21}V_{12}H_{11} is strictly proper.")
_rec("coupler.rendered", "(4.11)", Kind.IDENTITY, "the rendered environment through the coupler",
     IdentityClaim(R, H11 + H12 * H21 * R_d / (1 - H22 * R_d)), section="4.2")
_rec("coupler.distortion", "(4.12)", Kind.IDENTITY, "distortion of the coupled loop",
     IdentityClaim(Theta_c, H11 / R_d + H12 * H21 / (1 - H22 * R_d) - 1), section="4.2")

# ---------------------------------------------------------------- 4.3 the cancellation coupler
_rec("coupler.cancellation_h22", "Section 4.3", Kind.CLAIM, "V22 = -V21 V12 P/(1 - V11 P) makes H22 = 0",
     IdentityClaim(H22, sp.Integer(0), _CANCEL), part="H22 = 0", section="4.3",
     source="H_{22} can in fact be made identically zero if V_{22} = -V_{21}V_{12}P/(1 - V_{11}P).")
_rec("coupler.cancellation_distortion", "(4.13)", Kind.IDENTITY, "distortion of the cancellation coupler",
     IdentityClaim(Theta_c, H11 / R_d + H12 * H21 - 1, _CANCEL), section="4.3")
_rec("coupler.environment_class", "(4.14)", Kind.DEFINITION, "environments with |R_d(jw)| >= epsilon(w)",
     Inequality(sp.Abs(R_d), ">=", epsilon), section="4.3")
_rec("coupler.distortion_bound", "(4.15)", Kind.INEQUALITY,
     "distortion bound of the cancellation coupler over the class (4.14)",
     Inequality(sp.Abs(Theta_c), "<=", sp.Abs(H11) / epsilon + sp.Abs(H12 * H21 - 1),
                specs=(lower(epsilon, R_d),), given=_CANCEL),
     recipe=TriangleBound(Theta_c, (H11, H12, H21, R_d), "upper", anchor="(4.13)"), section="4.3")
_rec("coupler.cancellation_poles", "Section 4.3", Kind.CLAIM,
     "with H22 = 0, R = H11 + H12 H21 R_d: its poles are those of R_d and of the filters",
     IdentityClaim(R, H11 + H12 * H21 * R_d, _CANCEL), part="poles of R", section="4.3",
     source="with H_{22} = 0, the poles of closed-loop rendered virtual environment R include the poles of the "
            "virtual environment R_d and the stable poles of the filters H_{11}, H_{12}, and H_{21}.")

# ---------------------------------------------------------------- 4.4 data and the environments
_rec("coupler.device_44", "(4.16)", Kind.DEFINITION, "the haptic wheel", IdentityClaim(P, P44_PRINTED), section="4.4")
_rec("coupler.environment_1", "(4.17)", Kind.DEFINITION, "virtual environment R_d1",
     IdentityClaim(sp.Symbol("R_d1"), RD1_PRINTED),
     section="4.4")
_rec("coupler.environment_2", "(4.18)", Kind.DEFINITION, "virtual environment R_d2 = 5 R_d1",
     IdentityClaim(sp.Symbol("R_d2"), 5 * sp.Symbol("R_d1")), section="4.4")
_S44 = "Section 4.4"
for i, env in ((1, RD1), (2, RD2)):
    _rec(f"coupler.env{i}_natural_frequency", _S44, Kind.CLAIM, f"R_d{i} has a natural frequency of 2 Hz",
         ValueClaim("natural_frequency", env, sp.Integer(2), sp.Rational(1, 2), "Hz"),
         part=f"R_d{i} natural frequency", section="4.4", conventions=(),
         source="Both virtual environments have a natural frequency of 2 Hz and a damping ratio of 0.2")
    _rec(f"coupler.env{i}_damping", _S44, Kind.CLAIM, f"R_d{i} has a damping ratio of 0.2",
         ValueClaim("damping_ratio", env, sp.Float("0.2"), sp.Rational(5, 100)),
         part=f"R_d{i} damping ratio", section="4.4", conventions=(),
         source="Both virtual environments have a natural frequency of 2 Hz and a damping ratio of 0.2")
_rec("coupler.env2_fifth_impedance", _S44, Kind.CLAIM,
     "R_d2 has 1/5 the mass, damping and stiffness of R_d1: its impedance 1/R_d2 is 1/R_d1 divided by 5",
     IdentityClaim(1 / RD2, (1 / RD1) / 5), part="R_d2 a fifth of R_d1", section="4.4", conventions=(),
     source="In mechanical terms, R_{d2} has 1/5 the mass, damping, and spring stiffness of R_{d1}.")
_rec("coupler.env1_below_device", _S44, Kind.CLAIM, "|R_d1(jw)| < |P(jw)| at all frequencies",
     FrequencyClaim(R_d / P, "band", "<", sp.Integer(1), band=(None, None), given=_env(RD1)), context=HAPTIC,
     part="|R_d1| < |P|", section="4.4", conventions=(),
     source="While |R_{d1}(j\\omega)| is less than |P(j\\omega)| at all frequencies")
_rec("coupler.env2_above_device", _S44, Kind.CLAIM, "|R_d2(jw)| > |P(jw)| above 1 Hz",
     FrequencyClaim(R_d / P, "band", ">", sp.Integer(1), band=(sp.Integer(1), None), tolerance=sp.Rational(1, 2),
                    given=_env(RD2)), context=HAPTIC, part="|R_d2| > |P| above 1 Hz", section="4.4",
     conventions=(), source="|R_{d2}(j\\omega)| is greater than |P(j\\omega)| at frequencies above 1 Hz (or "
                            "\\omega = 2\\pi)",
     note="the crossover is at 1.290 Hz (8.105 rad/s); between 1 and 1.29 Hz |R_d2| < |P|, so 'above 1 Hz' holds "
          "only to the rounding of the stated 1 Hz")
_rec("coupler.env2_partial_cancellation", _S44, Kind.CLAIM,
     "rendering R_d2 accurately requires partial cancellation of the device dynamics (|R| > |P|, the definition of "
     "Section 8.3): |R_d2(jw)| > |P(jw)| at some frequency (for R_d1, never: the record |R_d1| < |P|)",
     FrequencyClaim(R_d / P, "exists", ">", sp.Integer(1), band=(None, None), given=_env(RD2)), context=HAPTIC,
     part="R_d2 needs partial cancellation", section="4.4", conventions=(),
     source="Partial cancellation of the device dynamics is necessary to render R_{d2} accurately.")
for i, env, rel in ((1, RD1, ">"), (2, RD2, "<")):
    _rec(f"coupler.env{i}_inertia", _S44, Kind.CLAIM,
         f"the inertia of R_d{i} is {'greater' if rel == '>' else 'less'} than the device inertia: at high "
         f"frequency |R_d{i}/P| {'<' if rel == '>' else '>'} 1",
         FrequencyClaim(R_d / P, "at", "<" if rel == ">" else ">", sp.Integer(1), band=(sp.Integer(10**6), None),
                        given=_env(env)), context=HAPTIC, part=f"inertia of R_d{i}", section="4.4",
         conventions=(), source="the inertia of R_{d1} is greater than the device inertia, but the inertia of "
                                "R_{d2} is less than the device inertia.")
for i, env in ((1, RD1), (2, RD2)):
    _rec(f"coupler.env{i}_gamma_low", "Figure 4.2", Kind.LIMIT, f"Gamma -> 1 at low frequency for R_d{i}",
         LimitClaim(Gamma, omega, sp.Integer(0), sp.Integer(1), given=_env(env)), context=HAPTIC,
         part=f"R_d{i}: Gamma at low frequency", section="4.4", conventions=(),
         source="As indicated by Gamma ~ 1, no tradeoff exists at low frequencies")
_rec("coupler.env2_gamma_dip", "Figure 4.2", Kind.CLAIM, "the dip of |Gamma| for R_d2 is near 2 Hz",
     FrequencyClaim(Gamma, "argmin", "==", sp.Integer(2), band=(sp.Rational(1, 2), sp.Integer(10)),
                    tolerance=sp.Rational(1, 2), given=_env(RD2)), context=HAPTIC, part="R_d2: Gamma dip",
     section="4.4", conventions=(),
     source="The most severe tradeoff between performance and sensitivity occurs for R_{d2} near 2 Hz.")
_rec("coupler.env2_gamma_crossing", "Figure 4.2", Kind.CLAIM, "|Gamma| crosses 1 near 4-5 Hz for R_d2",
     FrequencyClaim(Gamma, "crossing", "in", (sp.Integer(4), sp.Integer(5)), tolerance=sp.Rational(1, 2),
                    given=_env(RD2)), context=HAPTIC, part="R_d2: |Gamma| = 1", section="4.4", conventions=(),
     source="where |Gamma| crosses 1 near 4-5 Hz")
_rec("coupler.env2_gamma_phase", "Figure 4.2", Kind.CLAIM,
     "where |Gamma| crosses 1 (4-5 Hz) Gamma itself is not close to 1: |Gamma - 1| > 1/2",
     FrequencyClaim(Gamma - 1, "band", ">", sp.Rational(1, 2), band=(sp.Integer(4), sp.Integer(5)),
                    given=_env(RD2)), context=HAPTIC, part="R_d2: Gamma not close to 1", section="4.4",
     conventions=(), source="the complex value of Gamma is not in fact close to 1, and thus a significant tradeoff "
                            "still exists.")

# ---------------------------------------------------------------- 4.4.1 spring-damper coupler
with sp.evaluate(False):
    _419 = sp.ImmutableMatrix([[(-b * s - k) / (tau * s + 1), (b * s + k) / (tau * s + 1)],
                               [(b * s + k) / (tau * s + 1), (-b * s - k) / (tau * s + 1)]])
_rec("coupler.spring_damper", "(4.19)", Kind.DEFINITION, "the spring-damper virtual coupler", IdentityClaim(_V, _419),
     section="4.4.1")
_rec("coupler.spring_damper_phase_margin", "Section 4.4.1", Kind.CLAIM,
     "the open-loop transfer function P V11 has 60 degrees of phase margin",
     FrequencyClaim(P * V11, "phase_margin", "==", sp.Integer(60), tolerance=sp.Rational(1, 2),
                    given=_sd()), part="phase margin", section="4.4.1",
     source="which results in an open-loop transfer function PV_{11} with 60 deg of phase margin",
     erratum=KnownErratum(
         "with u = V11 y (4.3) the loop is 1 - P V11 = 1 + P F: P V11 itself has -120 deg; the 60.0 deg at "
         "50.0 Hz belong to -P V11 = P F",
         consequence="a sign convention only: the loop is as designed (60.0 deg at 50.0 Hz)"))
_rec("coupler.spring_damper_loop_margin", "Section 4.4.1", Kind.CLAIM,
     "the loop gain -P V11 = P F has 60 degrees of phase margin",
     FrequencyClaim(-P * V11, "phase_margin", "==", sp.Integer(60), tolerance=sp.Rational(1, 2), given=_sd()),
     part="phase margin of -P V11", section="4.4.1", source="60 deg of phase margin (of the loop 1 - P V11)")
_rec("coupler.spring_damper_crossover", "Section 4.4.1", Kind.CLAIM,
     "the gain crossover of P V11 is at 50 Hz",
     FrequencyClaim(-P * V11, "crossover", "==", sp.Integer(50), tolerance=sp.Rational(1, 2), given=_sd()),
     part="gain crossover", section="4.4.1", source="and a gain cross-over frequency of 50 Hz")
with sp.evaluate(False):
    _420 = sp.ImmutableMatrix([[P / (1 + P * F), P * F / (1 + P * F)], [P * F / (1 + P * F), -F / (1 + P * F)]])
_rec("coupler.spring_damper_hybrid", "(4.20)", Kind.IDENTITY, "H of the spring-damper coupler, F = (bs+k)/(tau s+1)",
     IdentityClaim(_H, _420, _SD_GEN), section="4.4.1")
with sp.evaluate(False):
    _421 = (P - R_d - R_d**2 * F) / (R_d * (1 + F * (P + R_d)))
_rec("coupler.spring_damper_distortion", "(4.21)", Kind.IDENTITY, "distortion of the spring-damper coupler",
     IdentityClaim(Theta_c, _421, _SD_GEN), section="4.4.1")
_rec("coupler.spring_damper_stiff_limit", "(4.22)", Kind.LIMIT,
     "a stiffer coupler does not drive distortion to 0", LimitClaim(sp.Abs(Theta_c), F, sp.oo, sp.Abs(R_d / (P + R_d)),
                                                                given=_SD_GEN), section="4.4.1")
for i, env in ((1, RD1), (2, RD2)):
    _rec(f"coupler.sd{i}_high_frequency", "Section 4.4.1", Kind.LIMIT,
         f"spring-damper, R_d{i}: Theta_c approaches Theta_o at high frequency",
         LimitClaim(Theta_c / Theta_o, omega, sp.oo, sp.Integer(1), given=_sd(env=env)),
         part=f"SD R_d{i}: Theta_c -> Theta_o", section="4.4.1",
         source="Closed-loop distortion Theta_c approaches open-loop distortion Theta_o at high-frequencies")
    _rec(f"coupler.sd{i}_low_attenuation", "Section 4.4.1", Kind.CLAIM,
         f"spring-damper, R_d{i}: significant attenuation of Theta_c/Theta_o below 1 Hz",
         FrequencyClaim(Theta_c / Theta_o, "band", "<", sp.Rational(1, 2), band=(None, sp.Integer(1)),
                        tolerance=sp.Rational(1, 2), given=_sd(env=env)),
         part=f"SD R_d{i}: attenuation below 1 Hz", section="4.4.1",
         source="For the spring-damper virtual coupler, significant attenuation of Theta_c/Theta_o is achieved "
                "below 1 Hz")
    _rec(f"coupler.sd{i}_s_limit_low", "Figure 4.5", Kind.CLAIM,
         f"spring-damper, R_d{i}: below 0.5 Hz S is close to its limit R_d/P",
         FrequencyClaim(S * P / R_d, "band", "approx", sp.Integer(1), band=(None, sp.Rational(1, 2)),
                        tolerance=sp.Rational(5, 100), given=_sd(env=env)),
         part=f"SD R_d{i}: S near R_d/P below 0.5 Hz", section="4.4.1",
         source="Below 0.5 Hz, where distortion is small, S is close to the predicted limit.")
_rec("coupler.sd1_slight_attenuation", "Section 4.4.1", Kind.CLAIM,
     "spring-damper, R_d1: near 2 Hz Theta_c is only slightly smaller than Theta_o",
     FrequencyClaim(Theta_c / Theta_o, "exists", "approx", sp.Integer(1),
                    band=(sp.Rational(3, 2), sp.Rational(5, 2)), given=_sd(env=RD1)),
     part="SD R_d1: slight attenuation near 2 Hz", section="4.4.1",
     source="For R_{d1}, attenuation of Theta_c is only slightly smaller than Theta_o near 2 Hz",
     erratum=KnownErratum(
         "the model predicts |Theta_c/Theta_o| <= 0.37 on 1.5-2.5 Hz (0.368 at 2 Hz, -8.7 dB): Theta_c is less than "
         "half of Theta_o, not 'only slightly smaller' (read as within a factor 2)",
         consequence="descriptive only; the comparison with R_d2 (worse than open loop above 2 Hz) stands"))
_rec("coupler.sd2_worse_than_open_loop", "Section 4.4.1", Kind.CLAIM,
     "spring-damper, R_d2: closed-loop distortion is worse than open-loop distortion above 2 Hz",
     FrequencyClaim(Theta_c / Theta_o, "band", ">", sp.Integer(1), band=(sp.Integer(2), sp.Integer(100)),
                    tolerance=sp.Rational(1, 2), given=_sd(env=RD2)),
     part="SD R_d2: worse than open loop", section="4.4.1",
     source="for R_{d2}, closed-loop distortion is actually worse than open-loop distortion above 2 Hz.",
     note="exactly: |Theta_c/Theta_o| > 1 on 2.414-172.0 Hz (and on 1.272-1.513 Hz); the check covers 2.5-99.5 Hz, "
          "the upper end 100 Hz being an assumption on the range of Fig. 4.4")
_rec("coupler.sd2_ratio_near_one", "Section 4.4.1", Kind.CLAIM,
     "spring-damper, R_d2: between 1 and 2 Hz |Theta_c/Theta_o| is approximately 1",
     FrequencyClaim(Theta_c / Theta_o, "band", "approx", sp.Integer(1), band=(sp.Integer(1), sp.Integer(2)),
                    tolerance=sp.Rational(1, 2), given=_sd(env=RD2)),
     part="SD R_d2: |Theta_c/Theta_o| ~ 1 on 1-2 Hz", section="4.4.1",
     source="Between 1 and 2 Hz, we see that |Theta_c/Theta_o| is approximately 1 for R_{d2}")
_rec("coupler.sd2_sensitivity_above_one", "Section 4.4.1", Kind.CLAIM,
     "spring-damper, R_d2: between 1 and 2 Hz |S| > 1",
     FrequencyClaim(S, "band", ">", sp.Integer(1), band=(sp.Integer(1), sp.Integer(2)), tolerance=sp.Rational(1, 2),
                    given=_sd(env=RD2)),
     part="SD R_d2: |S| > 1 on 1-2 Hz", section="4.4.1", source="and that |S| is greater than 1.")
_rec("coupler.env2_limit_peak", "Section 4.4.1", Kind.CLAIM,
     "driving Theta_c/Theta_o to 0 near 2 Hz induces a sensitivity peak for R_d2: |R_d2/P| > 1 there",
     FrequencyClaim(R_d / P, "exists", ">", sp.Integer(1), band=(sp.Rational(3, 2), sp.Rational(5, 2)),
                    given=_env(RD2)), context=HAPTIC, part="R_d2: peak of the limit R_d/P", section="4.4.1",
     conventions=(), source="driving Theta_c/Theta_o to zero near 2 Hz will induce a peak in sensitivity when "
                            "rendering R_{d2} but not when rendering R_{d1}.")
_rec("coupler.env1_limit_no_peak", "Section 4.4.1", Kind.CLAIM,
     "but not for R_d1: |R_d1/P| < 1 near 2 Hz",
     FrequencyClaim(R_d / P, "band", "<", sp.Integer(1), band=(sp.Rational(3, 2), sp.Rational(5, 2)),
                    given=_env(RD1)), context=HAPTIC, part="R_d1: no peak of R_d/P", section="4.4.1",
     conventions=(), source="driving Theta_c/Theta_o to zero near 2 Hz will induce a peak in sensitivity when "
                            "rendering R_{d2} but not when rendering R_{d1}.")

# ---------------------------------------------------------------- 4.4.2 cancellation coupler
_rec("coupler.filter_423", "(4.23)", Kind.DEFINITION, "the filter chosen for H12 and H21",
     IdentityClaim(H12, FILTER_PRINTED), section="4.4.2")
_rec("coupler.filter_double_zero", "Section 4.4.2", Kind.CLAIM, "1 - H12 H21 has two zeros at the origin",
     FrequencyClaim(1 - FILTER_423**2, "zeros_at_origin", "==", sp.Integer(2)), part="1 - H12 H21 at s = 0",
     section="4.4.2", conventions=(),
     source="we have selected the coefficients of the numerator such that 1 - H_{12}H_{21} has two zeros at the "
            "origin.")
for i, env in ((1, RD1), (2, RD2)):
    _rec(f"coupler.cc{i}_wider_bandwidth", "Section 4.4.2", Kind.CLAIM,
         f"R_d{i}: the cancellation coupler keeps distortion low (|Theta_c| < 0.1) over a wider bandwidth than the "
         "spring-damper coupler (hence S follows R_d/P over a wider bandwidth, by (3.19))",
         FrequencyClaim(Theta_c, "bandwidth", ">", None, level=sp.Rational(1, 10), given=_cc(env=env),
                        other=(Theta_c, _sd(env=env))),
         part=f"R_d{i}: wider low-distortion band", section="4.4.2",
         source="the cancellation coupler maintains low distortion over a wider bandwidth than the spring-damper "
                "virtual coupler. As a consequence, the Bode sensitivity function for the cancellation coupler "
                "design ... approximates the limit R_d/P over a wider bandwidth")
    _rec(f"coupler.cc{i}_sensitivity_peak", "Figure 4.9", Kind.CLAIM,
         f"R_d{i}: the cancellation coupler's S peaks near 2 Hz",
         FrequencyClaim(S, "argmax", "==", sp.Integer(2), band=(sp.Rational(1, 2), sp.Integer(10)),
                        tolerance=sp.Rational(1, 2), given=_cc(env=env)),
         part=f"CC R_d{i}: S peak near 2 Hz", section="4.4.2",
         source="the peaks in S near 2 Hz for the cancellation coupler cannot be attenuated without compromising "
                "performance.")
    _rec(f"coupler.cc{i}_amplifies_distortion", "Section 4.4.2", Kind.CLAIM,
         f"R_d{i}: from 30 Hz to 150 Hz the cancellation coupler amplifies distortion (|Theta_c/Theta_o| > 1)",
         FrequencyClaim(Theta_c / Theta_o, "band", ">", sp.Integer(1), band=(sp.Integer(30), sp.Integer(150)),
                        tolerance=sp.Integer(5), given=_cc(env=env)),
         part=f"CC R_d{i}: amplification 30-150 Hz", section="4.4.2",
         source="In the frequency range from 30 Hz to 150 Hz, the cancellation coupler amplifies rather than "
                "attenuates distortion.",
         erratum=None if i == 2 else KnownErratum(
             "for R_d1 the model gives |Theta_c/Theta_o| < 1 up to 99.75 Hz (0.66 at 30 Hz, 0.80 at 50 Hz): the "
             "cancellation coupler still attenuates distortion there; the statement holds for R_d2 (26.5-225.8 Hz)",
             consequence="the suboptimality remark of Section 4.4.2 applies to R_d2 only in 30-100 Hz"))
    _rec(f"coupler.cc{i}_amplifies_sensitivity", "Section 4.4.2", Kind.CLAIM,
         f"R_d{i}: at some frequencies in 30-150 Hz the cancellation coupler also amplifies sensitivity (|S| > 1)",
         FrequencyClaim(S, "exists", ">", sp.Integer(1), band=(sp.Integer(30), sp.Integer(150)),
                        tolerance=sp.Integer(5), given=_cc(env=env)),
         part=f"CC R_d{i}: |S| > 1 in 30-150 Hz", section="4.4.2",
         source="Furthermore, at some frequencies in this range, sensitivity is also amplified.")

# ---------------------------------------------------------------- 4.4 step responses (Figs. 4.6, 4.10)
_T = sp.Integer(3)
for coupler_name, giv in (("spring-damper", _sd), ("cancellation", _cc)):
    tag = "sd" if coupler_name == "spring-damper" else "cc"
    nominal = {i: ((R, giv(env=env)), (R_d, _env(env))) for i, env in ((1, RD1), (2, RD2))}
    perturbed = {i: ((R, giv(plant=P44_LIGHT, env=env)), (R, giv(env=env))) for i, env in ((1, RD1), (2, RD2))}
    _rec(f"coupler.{tag}_step_sensitivity", "Figure 4.6" if tag == "sd" else "Figure 4.10", Kind.CLAIM,
         f"{coupler_name} coupler: with 30% less device inertia the step response of R_d2 changes more than that "
         "of R_d1",
         StepClaim(perturbed[2], ">", perturbed[1], _T), part=f"{tag.upper()}: sensitivity of the step responses",
         section="4.4.1" if tag == "sd" else "4.4.2",
         source="the rendered response of R_{d2} exhibits greater sensitivity to hardware variations than the "
                "rendered response of R_{d1}")
_rec("coupler.sd_step_mismatch", "Figure 4.6", Kind.CLAIM,
     "spring-damper coupler: the rendered step response matches R_d1 better than R_d2",
     StepClaim(((R, _sd(env=RD1)), (R_d, _env(RD1))), "<", ((R, _sd(env=RD2)), (R_d, _env(RD2))), _T),
     part="SD: mismatch R_d1 < R_d2", section="4.4.1",
     source="a smaller mismatch between the actual and desired traces for R_{d1} than for R_{d2}.")
for i, env in ((1, RD1), (2, RD2)):
    _rec(f"coupler.cc{i}_step_better", "Figure 4.10", Kind.CLAIM,
         f"R_d{i}: the cancellation coupler tracks the desired step response better than the spring-damper",
         StepClaim(((R, _cc(env=env)), (R_d, _env(env))), "<", ((R, _sd(env=env)), (R_d, _env(env))), _T),
         part=f"R_d{i}: CC tracks better than SD", section="4.4.2",
         source="rendered step-responses of the cancellation coupler ... track the desired responses of R_{d1} and "
                "R_{d2} better than rendered step-responses of the spring-damper coupler")
    _rec(f"coupler.cc{i}_step_close", "Figure 4.10", Kind.CLAIM,
         f"R_d{i}: on the nominal device the cancellation coupler's step response closely matches the desired one "
         "(deviation < 10% of the final value)",
         StepClaim(((R, _cc(env=env)), (R_d, _env(env))), "<", sp.Rational(1, 10), _T),
         part=f"R_d{i}: CC step close to desired", section="4.4.2",
         source="the step-responses of R_{d1} and R_{d2} rendered on the nominal device closely match the desired "
                "step-responses")

__all__: list[str] = []  # a chapter exports nothing: its records are in the registry, its data in examples
