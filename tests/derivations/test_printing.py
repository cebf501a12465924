"""LaTeX in the text's notation: exact strings, and every printed form rendered."""

from __future__ import annotations

import re

import pytest
import sympy as sp

from hapticsym.derivations import get, records
from hapticsym.derivations.errors import InvalidArgument
from hapticsym.derivations.printing import latex, latex_escape, latex_form, renders_in_amsmath, text_form
from hapticsym.derivations.statements.forms import (
    Equivalence,
    FrequencyClaim,
    IdentityClaim,
    Inequality,
    IntegralClaim,
    LimitClaim,
    PoleLocation,
    StepClaim,
    ValueClaim,
)
from hapticsym.derivations.statements.measures import Measure, ValueMeasure
from hapticsym.derivations.symbols import K_C, M_S, M_T, M_Theta, P, R_d, S, T, T_zw, Theta_c, Theta_o, omega, s


@pytest.mark.parametrize(("key", "expected"), [
    ("haptic.s_plus_t", "S + T = 1"),
    ("haptic.distortion_general_config", r"T_{zw} = \Theta"),
    ("haptic.theta_s_feasibility", r"M_S \left|\frac{P}{R_d}\right| + M_\Theta \geq 1"),
    ("haptic.environment_upper_bound_s", r"\left|R_d\right| \leq \frac{M_S \left|P\right|}{1 - M_\Theta}"),
    ("haptic.sensitivity_limit", r"\lim_{\frac{\Theta_c}{\Theta_o} \rightarrow 0} S = \frac{R_d}{P}"),
    ("haptic.tradeoff_severity", r"\Gamma = 1 + \frac{1}{\Theta_o}"),
    ("haptic.cancellation_controller", r"K^C = - \frac{1}{R_d} + \frac{1}{P}"),
    ("haptic.passivity_condition",
     r"\operatorname{Re}\left[R s\right] \geq 0 \iff \operatorname{Re}\left[j R \omega\right] \geq 0"),
])
def test_printed_latex_exact(key, expected):
    assert latex_form(get(key).printed) == expected


def test_symbols_as_the_text_writes_them():
    assert latex(Theta_c) == r"\Theta_c"
    assert latex(T_zw) == "T_{zw}"
    assert latex(K_C) == "K^C"
    assert latex(M_Theta * M_S) == r"M_S M_\Theta"
    assert latex(sp.I * omega) == r"j \omega"
    assert latex(sp.Abs(P / R_d)) == r"\left|\frac{P}{R_d}\right|"


_GREEK = re.compile(r"\\(Theta|Gamma|omega|zeta)")
_ENV = re.compile(r"\\(begin|end)\{[a-z]+\}")
_COMMAND = re.compile(r"\\[A-Za-z]+")
_SYMBOL = re.compile(r"[A-Za-zΘΓωζ](?:_(?:\{[^}]*\}|[A-Za-zΘ0-9]+))?")

#: symbols a printed form names that its source writes another way
_ALLOWED = {
    "haptic.generalized_plant": {"G_zw", "G_zu", "G_yw", "G_yu"},     # the text writes G = [...]
    "haptic.passivity_condition": {"s"},  # left side from the prose: 'whether sR is passive'
    "haptic.scattering_passivity": {"R"},  # right side is (2.18), by reference: 'R satisfies (2.18)'
    "haptic.disturbance_response_is_distortion": {"T_zw"},  # (3.24) continues (3.23): '= Theta'
    "haptic.cancellation_controller": {"K", "C"},  # K^C: (3.26) continues (3.25): '= 1/P - 1/R_d'
    "coupler.signals": {"V_11", "V_12", "V_21", "V_22"},  # the text writes V, whose entries (4.1) defines
    "coupler.closed_loop": {"H_11", "H_12", "H_21", "H_22"},  # (4.3) is the matrix that (4.4) names H
    "coupler.spring_damper_hybrid": {"H_11", "H_12", "H_21", "H_22"},  # the text writes H = [...]
    "coupler.filter_423": {"H_12"},  # (4.23) has no left side: the prose sets H12 = H21 to it
    # Chapters 7-8: A (7.4) and B (7.15) written out; sums and arguments of (8.1)-(8.2) as named symbols
    "waterbed.distortion_integral": {"P", "R_d", "s"},
    "waterbed.peak_bound": {"P", "R_d", "s", "l", "d", "ω_1", "ω_0"},
    "waterbed.middle_band_area": {"P", "R_d", "s", "l", "ω_1", "ω_0"},
    "passivity.sensitivity_factored": {"N_S", "D_S"},
    # Chapters 5-6: the text names the matrices (C^(a), S, T_ff) whose entries the records spell out,
    # and states the limit variable in the prose ("as |B(jw)| -> oo", "as |T_ms(jw)| -> oo")
    "teleop.sbw_design_a": {"C_m", "C_4", "C_1", "C_s"},
    "teleop.sbw_design_b": {"C_m", "C_4", "C_1", "C_s"},
    **{k: {"B"} for k in ("teleop.theta_h_high_gain", "teleop.theta_e_high_gain", "teleop.phi_h_high_gain",
                          "teleop.phi_e_high_gain")},
    **{k: {"T_m", "T_s"} for k in ("teleop.theta_h_rigid", "teleop.theta_e_rigid", "teleop.phi_h_rigid",
                                   "teleop.phi_e_rigid")},
    **{k: {f"S_{i}{j}" for i in (1, 2) for j in (1, 2)} for k in ("tradeoff.output_sensitivity",
                                                                  "tradeoff.sensitivity_design")},
    **{k: {f"T_ff,{i}{j}" for i in (1, 2) for j in (1, 2)} for k in ("tradeoff.free_free",
                                                                     "tradeoff.free_free_hardware",
                                                                     "tradeoff.free_free_design")},
    "tradeoff.free_free_sensitivity": {f"{n}{i}{j}" for n in ("S_", "T_ff,") for i in (1, 2) for j in (1, 2)},
    "passivity.phase_s": {"ω"},  # (8.6) pointwise, stated as a supremum over the axis
    "passivity.sensitivity_lower_bound": {"ω_c"},  # (8.10) holds 'for 0 <= omega <= omega_c' (the prose)
    "passivity.phase_definition": {"m_arg zeros", "m_arg poles", "u"},
}


def _tokens(tex: str) -> set[str]:
    tex = tex.replace("\\\\", " ")  # LaTeX row separators
    tex = _ENV.sub(" ", tex)
    tex = re.sub(r"\\operatorname\{[A-Za-z]+\}", " ", tex)
    tex = _GREEK.sub(lambda m: {"Theta": "Θ", "Gamma": "Γ", "omega": "ω", "zeta": "ζ"}[m.group(1)], tex)
    tex = _COMMAND.sub(" ", tex)
    return {m.group(0).replace("{", "").replace("}", "") for m in _SYMBOL.finditer(tex)}


def test_every_printed_form_renders_with_the_symbols_of_its_source():
    """Each printed form renders; every symbol it uses appears in the text's own LaTeX.

    A transcription check: a symbol the source does not contain means the
    printed form was not transcribed from it.
    """
    checked = 0
    for r in records():
        if r.printed is None:
            continue
        tex = latex_form(r.printed)
        assert tex, r.key
        tex = tex.split(r", \quad \text{with }")[0]  # the equation, without the substitutions it is stated under
        src = r.source_latex
        assert src, r.key
        if not r.label.startswith("("):
            continue
        extra = _tokens(tex) - _tokens(src) - {"j", "Re", "Im"} - _ALLOWED.get(r.key, set())
        assert not extra, (r.key, extra, tex, src)
        checked += 1
    assert checked >= 40


def test_value_claims_print_the_number_as_the_text_does():
    assert latex_form(get("example.3_3_1.damping_ratio").printed).endswith("= 0.053")
    assert latex_form(get("example.3_3_1.resonant_frequency").printed).endswith(r"= 1.05\ \mathrm{rad/s}")


@pytest.mark.parametrize(("measure", "symbol"), [
    pytest.param(ValueMeasure.DAMPING_RATIO, r"\zeta", id="damping_ratio"),
    pytest.param(ValueMeasure.NATURAL_FREQUENCY, r"\omega_n", id="natural_frequency"),
    pytest.param(ValueMeasure.RESONANT_FREQUENCY, r"\omega_r", id="resonant_frequency"),
    pytest.param(ValueMeasure.PEAK_FREQUENCY, r"\omega_{\mathrm{peak}}", id="peak_frequency"),
])
def test_value_claims_print_their_measures_symbol(measure, symbol):
    form = ValueClaim(str(measure), 1 / (s**2 + s + 1), sp.Rational(1, 2), sp.Integer(0), "Hz")
    assert latex_form(form) == symbol + r"\left(\frac{1}{s^{2} + s + 1}\right) = \frac{1}{2}\ \mathrm{Hz}"


def test_later_chapters_symbols_by_sympy_conventions():
    assert latex(sp.Symbol("T_ms")) == "T_{ms}"
    assert latex(sp.Symbol("H_12")) == "H_{12}"
    assert latex(sp.Symbol("omega")) == r"\omega"


@pytest.mark.parametrize(("text", "expected"), [
    ("R_d^{-1}", r"R\_d\textasciicircum{}\{-1\}"),
    ("|Q| <= 1 & 50% #1 $x$ ~", r"\ensuremath{|}Q\ensuremath{|} \ensuremath{<}= 1 \& 50\% \#1 \$x\$ \textasciitilde{}"),
    (r"\frac", r"\textbackslash{}frac"),
    ("1 +- M_T > 0", r"1 +- M\_T \ensuremath{>} 0"),
    ("Θ_c → 0 …", r"\ensuremath{\Theta}\_c \ensuremath{\rightarrow} 0 \ldots{}"),
    ("plain words, (2.7).", "plain words, (2.7)."),
])
def test_latex_escape_exact(text, expected):
    assert latex_escape(text) == expected


def test_latex_escape_rejects_non_strings():
    with pytest.raises(InvalidArgument, match="got int 3"):
        latex_escape(3)


@pytest.mark.parametrize(("tex", "ok"), [
    (r"R \triangleq \frac{P}{1 + PC}. \quad (2.4)", True),
    (r"\begin{bmatrix} z \\ y \end{bmatrix} = G", True),
    (r"\operatorname{Re}[j\omega R(j\omega)] \geq 0", True),
    (r"H(s) \rightarrow H(\infty) \tag{7.1}", True),
    (r"\frac{P}{R_d", False),                         # unbalanced brace
    (r"\frac{P}{R_d}}", False),
    (r"\mycommand{x}", False),                        # not an amsmath command
    (r"\left( x", False),                             # \left without \right
    (r"a & b", False),                                # & outside an environment
    (r"a \\ b", False),                               # row break outside an environment
    (r"\begin{tabular}{c} x \end{tabular}", False),   # not a math environment
    (r"\begin{bmatrix} x \end{pmatrix}", False),      # mismatched environments
    (r"\begin{aligned} x \tag{1} \end{aligned}", False),  # \tag inside an environment
    (r"x \tag{1} \tag{2}", False),
    (r"x = $y$", False),
    (r"x % comment", False),
    (r"\(x\)", False),
    ("", False),
])
def test_renders_in_amsmath(tex, ok):
    assert renders_in_amsmath(tex) is ok


def test_long_data_rationals_print_to_twelve_digits_and_short_ones_exactly():
    from hapticsym.derivations.examples.section_4_4 import F44

    tex = latex(F44)  # tau = 1/(2 pi 185) with pi to 40 digits
    assert "0.000860296989686 s" in tex and not re.search(r"\d{20}", tex)
    assert latex(sp.Rational(171, 10) + sp.Symbol("s") / 3) == r"\frac{s}{3} + \frac{171}{10}"


# ---------------------------------------------------------------- frequency claims: one template per measure
G, H = sp.symbols("G H")
_HALF = sp.Rational(1, 2)

#: (id, claim, LaTeX): every measure's template, with the pieces the printer renders
FREQUENCY_LATEX = [
    ("band", FrequencyClaim(R_d / P, "band", "<", sp.Integer(1), band=(sp.Integer(1), None), given=((R_d, 1 / s),)),
     r"\left|\frac{R_d}{P}(j\omega)\right| < 1 \text{ for all } f \in [1, \infty]\ \mathrm{Hz}, \quad \text{with } "
     r"R_d = \frac{1}{s}"),
    ("exists", FrequencyClaim(G, "exists", "approx", sp.Integer(1), band=(_HALF, sp.Integer(2))),
     r"\left|G(j\omega)\right| \approx 1 \text{ for some } f \in [\frac{1}{2}, 2]\ \mathrm{Hz}"),
    ("at", FrequencyClaim(G, "at", ">", sp.Integer(1), band=(sp.Integer(10**6), None)),
     r"\left|G(j\omega)\right| > 1 \text{ at } f = 1000000\ \mathrm{Hz}"),
    ("crossing", FrequencyClaim(G, "crossing", "in", (sp.Integer(4), sp.Integer(5)), level=_HALF),
     r"\left|G(j\omega)\right| = \frac{1}{2} \text{ at } f \in \left[4, 5\right]\ \mathrm{Hz}"),
    ("argmin", FrequencyClaim(G, "argmin", "==", sp.Integer(2), band=(_HALF, sp.Integer(10))),
     r"\operatorname{argmin}_{f \in [\frac{1}{2}, 10]\ \mathrm{Hz}} \left|G(j\omega)\right| = 2\ \mathrm{Hz}"),
    ("argmax", FrequencyClaim(G, "argmax", "==", sp.Integer(11), band=(sp.Integer(3), sp.Integer(30))),
     r"\operatorname{argmax}_{f \in [3, 30]\ \mathrm{Hz}} \left|G(j\omega)\right| = 11\ \mathrm{Hz}"),
    ("phase_margin", FrequencyClaim(-P * G, "phase_margin", "==", sp.Integer(60)),
     r"\mathrm{PM}\left(- G P\right) = 60^\circ"),
    ("crossover", FrequencyClaim(G, "crossover", "==", sp.Integer(50)), r"f_c\left(G\right) = 50\ \mathrm{Hz}"),
    ("zeros_at_origin", FrequencyClaim(1 - G**2, "zeros_at_origin", "==", sp.Integer(2)),
     r"\text{zeros of } 1 - G^{2} \text{ at } s = 0 = 2"),
    ("bandwidth", FrequencyClaim(G, "bandwidth", ">", None, level=sp.Rational(1, 10), other=(H, ((P, 1 / s),))),
     r"f_{\mathrm{bw}}\left(\left|G(j\omega)\right| < \frac{1}{10}\right) > f_{\mathrm{bw}}\text{ of } "
     r"H\,\big|_{P = \frac{1}{s}}"),
    ("bandwidth-value", FrequencyClaim(G, "bandwidth", "==", sp.Float("0.5", 3), level=sp.Rational(1, 10)),
     r"f_{\mathrm{bw}}\left(\left|G(j\omega)\right| < \frac{1}{10}\right) = 0.5"),
    ("peak", FrequencyClaim(G, "peak", ">", None, band=(sp.Integer(5), sp.Integer(20)), other=(H, ())),
     r"\max_{f \in [5, 20]\ \mathrm{Hz}} \left|G(j\omega)\right| > \max_{f \in [5, 20]\ \mathrm{Hz}} "
     r"\left|H(j\omega)\right|"),
    ("peak-value", FrequencyClaim(G, "peak", "==", sp.Integer(3), band=(sp.Integer(5), sp.Integer(20))),
     r"\max_{f \in [5, 20]\ \mathrm{Hz}} \left|G(j\omega)\right| = 3"),
    ("passive", FrequencyClaim(G, "passive", "==", True), r"s G \text{ is }\text{positive real}"),
    ("passive-not", FrequencyClaim(G, "passive", "==", False, given=((G, 1 / s**2),)),
     r"s G \text{ is }\text{not }\text{positive real}, \quad \text{with } G = \frac{1}{s^{2}}"),
    ("stable", FrequencyClaim(G, "stable", "==", True), r"G \text{ is }\text{stable}"),
    ("stable-not", FrequencyClaim(G, "stable", "==", False), r"G \text{ is }\text{not }\text{stable}"),
]


def test_every_measure_has_a_template_case():
    assert {form.measure for _, form, _ in FREQUENCY_LATEX} == set(Measure)


@pytest.mark.parametrize(("form", "expected"), [c[1:] for c in FREQUENCY_LATEX], ids=[c[0] for c in FREQUENCY_LATEX])
def test_frequency_claim_latex_per_measure(form, expected):
    tex = latex_form(form)
    assert tex == expected
    assert renders_in_amsmath(tex)


# ---------------------------------------------------------------- plain text
#: (id, form, text): every form type; frequency claims worded by their measure's row
TEXT_FORMS = [
    ("identity", IdentityClaim(S + T, sp.Integer(1), given=((P, 1 / s**2),)), "S + T = 1 with P := s**(-2)"),
    ("inequality", Inequality(M_S + M_T, ">=", sp.Integer(1), specs=((M_S, S), (M_T, T))), "M_S + M_T >= 1"),
    ("limit", LimitClaim(S, Theta_c / Theta_o, 0, R_d / P, via=K_C), "S -> R_d/P as Theta_c/Theta_o -> 0"),
    ("equivalence", Equivalence(sp.Ge(sp.re(R_d * s), 0), sp.Ge(sp.re(R_d), 0), given=((P, 1 / s),)),
     "re(R_d*s) >= 0 <=> re(R_d) >= 0 with P := 1/s"),
    ("value", ValueClaim("damping_ratio", 1 / (s**2 + s / 10 + 1), sp.Rational(1, 20), sp.Rational(1, 200)),
     "damping_ratio of 1/(s**2 + s/10 + 1) = 1/20"),
    ("pole-location", PoleLocation(K_C, 1 / P - 1 / R_d, (S, T)), "K^C := -1/R_d + 1/P makes S, T stable"),
    ("integral", IntegralClaim(sp.Integral(sp.log(sp.Abs(S)), (omega, 0, sp.oo)), "==", sp.Integer(0)),
     "Integral(log(Abs(S)), (omega, 0, oo)) == 0"),
    ("frequency-band", FrequencyClaim(R_d / P, "band", "<", sp.Integer(1), band=(sp.Integer(1), None),
                                      tolerance=_HALF, given=((R_d, 1 / s),)),
     "|(R_d/P)(jw)| < 1 for all f in [1, oo] Hz (tolerance 1/2) with R_d := 1/s"),
    ("frequency-crossing", FrequencyClaim(G, "crossing", "in", (sp.Integer(4), sp.Integer(5)), band=(None, 10)),
     "|G(jw)| = 1 once in [0, 10] Hz, at f in [4, 5] Hz"),
    ("frequency-bandwidth", FrequencyClaim(G, "bandwidth", ">", None, level=sp.Rational(1, 10),
                                           other=(H, ((P, 1 / s),))),
     "f_bw(|G(jw)| < 1/10) > that of H with P := 1/s"),
    ("frequency-passive", FrequencyClaim(G, "passive", "==", False), "s G is not positive real"),
    ("frequency-margin", FrequencyClaim(-P * G, "phase_margin", "==", sp.Integer(60)),
     "phase margin of (-G*P) == 60 deg"),
    ("step-number", StepClaim(((S, ((P, 1 / s),)), (T, ())), "<", sp.Rational(1, 10)),
     "step deviation(S with P := 1/s; T) < 1/10 for t in [0, 3] s"),
    ("step-deviations", StepClaim(((S, ((P, 1 / s),)), (T, ())), ">", ((S, ()), (T, ((P, 2 / s),))), 5),
     "step deviation(S with P := 1/s; T) > step deviation(S; T with P := 2/s) for t in [0, 5] s"),
]


@pytest.mark.parametrize(("form", "expected"), [c[1:] for c in TEXT_FORMS], ids=[c[0] for c in TEXT_FORMS])
def test_text_form_exact(form, expected):
    assert text_form(form) == expected


def test_text_form_covers_every_form_and_refuses_others():
    assert {type(f) for _, f, _ in TEXT_FORMS} == {IdentityClaim, Inequality, LimitClaim, Equivalence, ValueClaim,
                                                   PoleLocation, IntegralClaim, FrequencyClaim, StepClaim}
    with pytest.raises(InvalidArgument, match="no text rendering for int"):
        text_form(3)
