"""Chapter 2, Haptic rendering under position feedback: equations (2.1)-(2.20) and the prose claims.

Models: the haptic loop and the model-matching configuration
(:mod:`hapticsym.derivations.models.haptic`), the general control configuration
(:mod:`hapticsym.derivations.models.general_config`).  Printed forms are transcribed
from the text; derived forms are computed by the recipes named here.
"""

from __future__ import annotations

import sympy as sp

from hapticsym.derivations.catalog._common import GCC, JW_AXIS, K_IS_MINUS_C, LOOP, RD_NONZERO
from hapticsym.derivations.models.general_config import CLOSED_LOOP_FORMULA
from hapticsym.derivations.models.haptic import (
    COMPLEMENTARY_DEF,
    DISTORTION_DEF,
    PERFORMANCE_OUTPUT_DEF,
    RENDERED_DEF,
    S_K,
    SCATTERING_DEF,
    SENSITIVITY_DEF,
)
from hapticsym.derivations.recipes.derive import SolveGiven
from hapticsym.derivations.statements.forms import Equivalence, FrequencyClaim, IdentityClaim, Inequality, LimitClaim
from hapticsym.derivations.statements.record import Kind, KnownErratum, Record
from hapticsym.derivations.statements.registry import register
from hapticsym.derivations.symbols import (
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
    Q,
    R,
    R_d,
    S,
    T,
    T_zw,
    Theta,
    f,
    n,
    omega,
    s,
    u,
    w,
    y,
    y_d,
    y_n,
    z,
)

HAPTIC = "haptic"


def _def(key: str, label: str, statement: str, printed, context: str = HAPTIC, conventions=(LOOP,),
         **kw) -> Record:
    return register(Record(key=key, label=label, chapter=2, kind=Kind.DEFINITION, statement=statement,
                           context=context, printed=printed, conventions=conventions, **kw))


# ---------------------------------------------------------------- 2.1 signals
_def("haptic.device", "(2.1)", "haptic device: y = P(f + u)", IdentityClaim(y, P * (f + u)), section="2.1")
_def("haptic.controller", "(2.2)", "controller in negative feedback with sensor noise: u = -C(y + n)",
     IdentityClaim(u, -C * (y + n)), section="2.1")
_def("haptic.virtual_environment", "(2.3)", "desired output of the virtual environment: y_d = R_d f",
     IdentityClaim(y_d, R_d * f), section="2.1")
_def("haptic.rendered_environment", "(2.4)", "rendered virtual environment R := P/(1 + PC)",
     IdentityClaim(R, RENDERED_DEF), section="2.1",
     consistency=IdentityClaim(R, RENDERED_DEF))
_def("haptic.distortion", "(2.5)", "distortion Theta := (R - R_d)/R_d", IdentityClaim(Theta, DISTORTION_DEF),
     section="2.1", hypotheses=(RD_NONZERO,))

# ---------------------------------------------------------------- 2.2 model matching
with sp.evaluate(False):
    _gcc_rhs = sp.MatMul(sp.ImmutableMatrix([[G_zw, G_zu], [G_yw, G_yu]]), sp.ImmutableMatrix([w, u]))
_def("gcc.generalized_plant", "(2.6)", "general control configuration [z; y] = G [w; u]",
     IdentityClaim(sp.ImmutableMatrix([z, y]), _gcc_rhs), context="gcc", section="2.2")

register(Record(
    key="gcc.closed_loop", label="(2.7)", chapter=2, kind=Kind.IDENTITY, section="2.2",
    statement="closed-loop disturbance response of the general control configuration",
    context="gcc", printed=IdentityClaim(T_zw, CLOSED_LOOP_FORMULA), conventions=(GCC,),
))

register(Record(
    key="haptic.controller_sign_convention", label="Section 2.2", part="K = C", chapter=2,
    kind=Kind.CLAIM, section="2.2",
    statement="'Let the generalized controller K be C': with K = C, (2.7) and (2.9) give T_zw = Theta",
    source="Let the generalized controller K be C, and define the performance output as (2.8)",
    context=HAPTIC, printed=IdentityClaim(T_zw, Theta, ((K, C),)), recipe=SolveGiven(K),
    conventions=(LOOP, GCC),
    erratum=KnownErratum(
        "(2.7) closes the loop with u = K y while (2.2) has u = -C(y + n), so the generalized controller is K = -C",
        consequence="(2.10)-(2.11) hold with K = -C; (3.25)-(3.26) give a K, so the C achieving zero "
                    "distortion is -K^C, which Proposition 3.4.1 needs",
    ),
))

_def("haptic.performance_output", "(2.8)", "performance output z := R_d^{-1}(y - y_d)",
     IdentityClaim(z, PERFORMANCE_OUTPUT_DEF), section="2.2", hypotheses=(RD_NONZERO,))

with sp.evaluate(False):
    _G_printed = sp.ImmutableMatrix([[P / R_d - 1, P / R_d], [P, P]])
register(Record(
    key="haptic.generalized_plant", label="(2.9)", chapter=2, kind=Kind.IDENTITY, section="2.2",
    statement="generalized plant of the model-matching configuration (Fig. 2.3)",
    context=HAPTIC, printed=IdentityClaim(sp.ImmutableMatrix([[G_zw, G_zu], [G_yw, G_yu]]), _G_printed),
    hypotheses=(RD_NONZERO,), conventions=(LOOP,),
))

with sp.evaluate(False):
    _tzw_printed = (1 / R_d) * (P / (1 + P * C) - R_d)
register(Record(
    key="haptic.disturbance_response", label="(2.10)", chapter=2, kind=Kind.IDENTITY, section="2.2",
    statement="T_zw of the model-matching configuration, from (2.9) in (2.7)",
    context=HAPTIC, printed=IdentityClaim(T_zw, _tzw_printed), hypotheses=(RD_NONZERO,),
    conventions=(LOOP, GCC, K_IS_MINUS_C),
))
register(Record(
    key="haptic.distortion_general_config", label="(2.11)", chapter=2, kind=Kind.IDENTITY, section="2.2",
    statement="the disturbance response of the model-matching configuration is the distortion",
    context=HAPTIC, printed=IdentityClaim(T_zw, Theta), hypotheses=(RD_NONZERO,),
    conventions=(LOOP, GCC, K_IS_MINUS_C),
))
register(Record(
    key="haptic.servo_limit", label="Section 2.2", part="R_d = 0", chapter=2, kind=Kind.LIMIT, section="2.2",
    statement="with R_d -> 0 (servo control) the problem becomes a simple feedback loop: Gamma -> 1",
    source="the disturbance rejection problem implies ideally a null response from f to y, or $R_d = 0$. "
           "The model-matching block diagram then reduces to a simple feedback loop.",
    context=HAPTIC, printed=LimitClaim(Gamma, R_d, sp.Integer(0), sp.Integer(1)), conventions=(LOOP,),
))

# ---------------------------------------------------------------- 2.4 requirements
_def("haptic.performance_spec", "(2.12)", "performance specification |Theta(jw)| <= M_Theta(w)",
     Inequality(sp.Abs(Theta), "<=", M_Theta), section="2.4", conventions=(JW_AXIS,))
_def("haptic.sensitivity", "(2.13)", "Bode sensitivity S := 1/(1 + PC)", IdentityClaim(S, SENSITIVITY_DEF),
     section="2.4", consistency=IdentityClaim(S, S_K))

register(Record(
    key="haptic.sensitivity_to_device", label="(2.14)", chapter=2, kind=Kind.IDENTITY, section="2.4",
    statement="relative sensitivity of R to the device dynamics P is S",
    context=HAPTIC, printed=IdentityClaim((P / R) * sp.Derivative(R, P), S), conventions=(LOOP,),
))

_def("haptic.sensitivity_spec", "(2.15)", "robustness specification |S(jw)| <= M_S(w)",
     Inequality(sp.Abs(S), "<=", M_S), section="2.4", conventions=(JW_AXIS,))
_def("haptic.complementary_sensitivity", "(2.16)", "complementary sensitivity T := PC/(1 + PC)",
     IdentityClaim(T, COMPLEMENTARY_DEF), section="2.4", consistency=IdentityClaim(T, -y_n))

register(Record(
    key="haptic.noise_response", label="Section 2.4", part="n -> y", chapter=2, kind=Kind.CLAIM, section="2.4",
    statement="'The response from n to y is given by the complementary sensitivity function T'",
    source="The response from n to y is given by the complementary sensitivity function (2.16)",
    context=HAPTIC, printed=IdentityClaim(y_n, T), conventions=(LOOP,),
    erratum=KnownErratum(
        "solving (2.1)-(2.2) gives y/n = -PC/(1 + PC) = -T: the response from n to y is -T",
        consequence="only |T| enters (2.17) and the noise argument, so nothing downstream changes",
    ),
))

_def("haptic.bandwidth_spec", "(2.17)", "bandwidth constraint |T(jw)| <= M_T(w) for w >= w_c, M_T -> 0",
     Inequality(sp.Abs(T), "<=", M_T), section="2.4", conventions=(JW_AXIS,))

register(Record(
    key="haptic.passivity_condition", label="(2.18)", chapter=2, kind=Kind.CONDITION, section="2.4",
    statement="sR is positive real on the jw axis exactly when Re[jw R(jw)] >= 0",
    context=HAPTIC,
    printed=Equivalence(sp.GreaterThan(sp.re(s * R, evaluate=False), 0),
                        sp.GreaterThan(sp.re(sp.I * omega * R, evaluate=False), 0),
                        coordinates=(R,), on_axis=True),
    hypotheses=(),
    conventions=("passivity of sR (force to velocity), C stabilizing", JW_AXIS),
))
register(Record(
    key="haptic.passivity_quadrants", label="Section 2.4", part="locus of R", chapter=2, kind=Kind.CLAIM,
    section="2.4",
    statement="Re[jw R(jw)] >= 0 exactly when the positive-w locus of R stays below the real axis",
    source="the Nyquist plot of sR must lie entirely in the right-half plane, or equivalently, the positive-"
           "$\\omega$ locus of R must remain below the real-axis. (Fig. 2.5: the response of R and sR at each "
           "frequency are separated by 90 degrees)",
    context=HAPTIC,
    printed=Equivalence(sp.GreaterThan(sp.re(sp.I * omega * R, evaluate=False), 0),
                        sp.LessThan(sp.im(R, evaluate=False), 0), coordinates=(R,), on_axis=True),
    conventions=(JW_AXIS,),
))

_def("haptic.scattering_operator", "(2.19)", "scattering operator Q := (sR - 1)/(sR + 1)",
     IdentityClaim(Q, SCATTERING_DEF), section="2.4")

register(Record(
    key="haptic.scattering_passivity", label="(2.20)", chapter=2, kind=Kind.CONDITION, section="2.4",
    statement="|Q(jw)| <= 1 exactly when R satisfies (2.18)",
    context=HAPTIC,
    printed=Equivalence(sp.LessThan(sp.Abs(Q), 1), sp.GreaterThan(sp.re(sp.I * omega * R, evaluate=False), 0),
                        coordinates=(R,), on_axis=True),
    conventions=(JW_AXIS,),
))

# ---------------------------------------------------------------- the passivity criterion quoted in 2.4
_CRIT_SRC = ("A necessary and sufficient condition for a linear time-invariant transfer function between a pair of "
             "power variables -- such force and velocity -- to be passive is that its poles lie in the open "
             "left-half plane and its Nyquist plot lies in the closed-right half plane [Slotine and Li, 1991].")
register(Record(
    key="haptic.passivity_criterion", label="Section 2.4", part="criterion: mass", chapter=2, kind=Kind.CLAIM,
    section="2.4",
    statement="by the quoted criterion (poles in the open LHP necessary), the mass sR = 1/s (R = 1/s^2) is not "
              "passive",
    source=_CRIT_SRC, context=HAPTIC,
    printed=FrequencyClaim(R, "passive", "==", False, given=((R, 1 / s**2),)),
    conventions=("passivity of sR: positive real (simple imaginary-axis poles with positive residues allowed)",),
    erratum=KnownErratum(
        "sR = 1/s (a pure mass) is positive real (simple pole at 0, residue 1 > 0) and passive, though its pole is "
        "not in the open LHP: the criterion is sufficient, not necessary; the positive-real conditions allow "
        "simple jw-axis poles with positive residues",
        consequence="Section 8.3 itself calls sP passive for an inertia-only P = 1/s^2; is_passive implements "
                    "the positive-real definition"),
))
register(Record(
    key="haptic.passivity_criterion_integrator", label="Section 2.4", part="criterion: R = 1/s", chapter=2,
    kind=Kind.CLAIM, section="2.4",
    statement="R = 1/s (a pure integrator, pole at 0) gives sR = 1: no poles, Nyquist plot at 1, passive by the "
              "criterion and by the positive-real definition",
    source=_CRIT_SRC, context=HAPTIC,
    printed=FrequencyClaim(R, "passive", "==", True, given=((R, 1 / s),)),
    conventions=("passivity of sR",),
    note="the suspected counterexample R = 1/s is not one: the criterion is applied to sR = 1, which has no pole; "
         "the counterexample to necessity is R = 1/s^2 (record 'criterion: mass')",
))
