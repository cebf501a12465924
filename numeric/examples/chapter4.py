"""Section 4.4 reproduced: the haptic wheel, two environments, two couplers (Figs. 4.2, 4.4-4.10).

Every curve is computed from the closed-loop expressions derived from the signal
equations of Fig. 4.1 (:mod:`hapticsym.derivations.models.coupler`), evaluated with
numpy; numbers come from :mod:`hapticsym.derivations.algebra.frequency` (polynomial root
isolation) and step responses are simulated with python-control.  The JSON puts
each number the text states beside the computed one.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import sympy as sp

from hapticsym.derivations.algebra.frequency import analyze, crossings, extremum, level_set, phase_margin
from hapticsym.derivations.examples.section_4_4 import (
    B44,
    F44,
    FILTER_423,
    K44,
    P44,
    P44_LIGHT,
    RD1,
    RD2,
    TAU44,
    cancellation_substitution,
    environment_substitution,
    spring_damper_substitution,
)
from hapticsym.derivations.models.context_registry import get_context
from hapticsym.derivations.models.coupler import H11, H12, H21, to_control
from hapticsym.derivations.recipes.measure import second_order_measures
from hapticsym.derivations.symbols import Gamma, P, R, R_d, S, Theta_c, Theta_o, s
from hapticsym.numeric.examples._registry import entry, example

__all__ = ["reproduce_chapter4"]

_F = np.logspace(-1, np.log10(300), 3000)  # Hz
_ENVS = {"R_d1": RD1, "R_d2": RD2}
_COUPLERS = {"spring-damper": spring_damper_substitution, "cancellation": cancellation_substitution}


def _tf(context: str, quantity, given) -> sp.Basic:
    return sp.cancel(sp.together(get_context(context).to_primitives(quantity, dict(given))))


def _response(G: sp.Basic, f=_F) -> np.ndarray:
    fn = sp.lambdify(s, G, modules="numpy")
    return np.asarray(fn(2j * np.pi * np.asarray(f)), dtype=complex) * np.ones_like(f)


def _fig_number(filename: str) -> str:
    """The figure's number in the text, from its file name.

    >>> _fig_number("fig4_10.png")
    '4.10'
    """
    return filename.removeprefix("fig").removesuffix(".png").replace("_", ".")


def _hz(w) -> float:
    return float(w) / (2 * np.pi)


def _intervals(G, rel, level) -> list:
    """The frequency intervals (Hz) where ``|G| rel level``; an unbounded one ends at ``inf`` (not ``None``)."""
    iv, _ = level_set(analyze(G), rel, level)
    return [[_hz(a), (float("inf") if str(b) == "+inf" else _hz(b))] for a, b in iv]


#: the identifiers of the environments and couplers in the JSON (written once, never made from the names)
_ENV_IDS = {"R_d1": "r_d1", "R_d2": "r_d2"}
_COUPLER_IDS = {"spring-damper": "spring_damper", "cancellation": "cancellation"}
#: the frequencies (Hz) at which |Theta_c/Theta_o| is reported, with their identifiers
_RATIO_AT = ((0.5, "ratio_at_0_5_hz"), (1, "ratio_at_1_hz"), (2, "ratio_at_2_hz"), (5, "ratio_at_5_hz"),
             (30, "ratio_at_30_hz"), (100, "ratio_at_100_hz"))


def _data() -> dict:
    return {
        "p": entry("P", value=str(P44)), "r_d1": entry("R_d1", value=str(RD1)), "r_d2": entry("R_d2", value=str(RD2)),
        "k": entry("k", value=float(K44)), "b": entry("b", value=float(B44)), "tau": entry("tau", value=float(TAU44)),
        "coupler_pole_break_hz": entry("coupler pole break frequency (Hz)", value=185.0),
        "h12_h21": entry("H12 = H21 (4.23)", value=str(FILTER_423)),
        "p_light": entry("perturbed P (30% less inertia)", value=str(P44_LIGHT))}


def _loops() -> dict:
    L = _tf("coupler", -P * sp.Symbol("V_11"), spring_damper_substitution())
    pm, wc, _ = phase_margin(L)
    pm_printed, wc_printed, _ = phase_margin(-L)
    return {
        "spring_damper_loop": {
            "description": "spring-damper loop -P V11 = P F",
            "phase_margin_deg": entry("phase margin (deg)", text=60, computed=float(pm)),
            "gain_crossover_hz": entry("gain crossover (Hz)", text=50, computed=_hz(wc))},
        "printed_loop": {
            "description": "P V11 as printed (erratum: the loop is 1 - P V11)",
            "phase_margin_deg": entry("phase margin (deg)", text=60, computed=float(pm_printed)),
            "gain_crossover_hz": entry("gain crossover (Hz)", text=50, computed=_hz(wc_printed))}}


def _coupler_numbers(given) -> dict:
    ratio = _tf("coupler", Theta_c / Theta_o, given)
    sens = _tf("coupler", S, given)
    d = {
        "ratio_above_1_hz": entry("|Theta_c/Theta_o| > 1 on (Hz)", value=_intervals(ratio, ">", 1)),
        "sensitivity_above_1_hz": entry("|S| > 1 on (Hz)", value=_intervals(sens, ">", 1)),
        "theta_c_below_0_1_hz": entry("|Theta_c| < 0.1 on (Hz)",
                                      value=_intervals(_tf("coupler", Theta_c, given), "<", sp.Rational(1, 10))),
    }
    for hz, key in _RATIO_AT:
        x = complex(np.ravel(_response(ratio, [hz]))[0])
        d[key] = entry(f"|Theta_c/Theta_o| at {hz} Hz", value=abs(x))
    wmax = extremum(analyze(sens), "max", 2 * np.pi * 0.5, 2 * np.pi * 10)[0]
    d["sensitivity_peak_hz"] = entry("peak of |S| in 0.5-10 Hz (Hz)", value=_hz(wmax))
    return d


def _numbers() -> dict:
    out: dict = {"data": _data()}
    for name, env in _ENVS.items():
        m = second_order_measures(env)
        out[_ENV_IDS[name]] = {
            "natural_frequency_hz": entry("natural frequency (Hz)", text=2.0,
                                          computed=float(m["natural_frequency"] / (2 * sp.pi))),
            "damping_ratio": entry("damping ratio", text=0.2, computed=float(m["damping_ratio"])),
        }
    G2 = _tf("haptic", R_d / P, environment_substitution(RD2))
    cross = crossings(analyze(G2), 1)[0]
    out["r_d2"]["above_p_from_hz"] = entry("|R_d2| > |P| above (Hz)", text=1.0, computed=_hz(cross[0]))
    out["r_d1"]["below_p_on_hz"] = entry(
        "|R_d1| < |P| on (Hz)", text="all frequencies",
        computed=_intervals(_tf("haptic", R_d / P, environment_substitution(RD1)), "<", 1))
    gam2 = _tf("haptic", Gamma, environment_substitution(RD2))
    w_min = extremum(analyze(gam2), "min", 2 * np.pi * 0.5, 2 * np.pi * 10)[0]
    out["r_d2"]["gamma_dip_hz"] = entry("Gamma dip (Hz)", text="near 2", computed=_hz(w_min),
                                        gamma_magnitude_there=float(analyze(gam2).magnitude(w_min)))
    gc = crossings(analyze(gam2), 1)[0]
    gval = complex(sp.N(gam2.subs(s, sp.I * sp.Float(float(gc[0]), 30))))
    out["r_d2"]["gamma_unity_hz"] = entry("|Gamma| = 1 at (Hz)", text="near 4-5", computed=[_hz(w) for w in gc],
                                          gamma_there=gval)
    out.update(_loops())
    for cname, sub in _COUPLERS.items():
        for ename, env in _ENVS.items():
            out.setdefault(_COUPLER_IDS[cname], {})[_ENV_IDS[ename]] = _coupler_numbers(sub(env=env))
    return out


def _step(G: sp.Basic, t: np.ndarray) -> np.ndarray:
    import control

    return control.forced_response(to_control(G), t, np.ones_like(t)).outputs


def _db(x: np.ndarray) -> np.ndarray:
    """Magnitude in dB."""
    return 20 * np.log10(np.abs(x))


class _Saver:
    """Writes figures into ``out`` (tight layout, 110 dpi), closes them, and lists the file names in order."""

    def __init__(self, out: Path) -> None:
        self.out = out
        self.files: list[str] = []

    def __call__(self, fig, name: str) -> None:
        import matplotlib.pyplot as plt

        path = self.out / name
        fig.tight_layout()
        fig.savefig(path, dpi=110)
        plt.close(fig)
        self.files.append(path.name)


def _fig_4_2(save: _Saver) -> None:
    """Fig. 4.2: |P|, |R_d1|, |R_d2| and Gamma."""
    import matplotlib.pyplot as plt

    fig, (a1, a2) = plt.subplots(2, 1, figsize=(7, 7), sharex=True)
    a1.semilogx(_F, _db(_response(P44)), "k", label="P")
    for name, env in _ENVS.items():
        a1.semilogx(_F, _db(_response(env)), label=name)
        a2.semilogx(_F, _db(_response(_tf("haptic", Gamma, environment_substitution(env)))), label=f"Gamma, {name}")
    a1.set_ylabel("magnitude (dB, rad/N-m)")
    a1.set_title("Fig. 4.2: environments and device; tradeoff severity")
    a2.axhline(0, color="0.6", lw=0.8)
    a2.set_ylabel("|Gamma| (dB)")
    a2.set_xlabel("frequency (Hz)")
    for a in (a1, a2):
        a.legend()
        a.grid(True, which="both", alpha=0.3)
    save(fig, "fig4_2.png")


def _figs_distortion_sensitivity(save: _Saver) -> None:
    """Figs. 4.4/4.8 (distortion) and 4.5/4.9 (sensitivity) for both couplers."""
    import matplotlib.pyplot as plt

    for cname, sub, fd, fs in (("spring-damper", spring_damper_substitution, "fig4_4.png", "fig4_5.png"),
                               ("cancellation", cancellation_substitution, "fig4_8.png", "fig4_9.png")):
        fig, axes = plt.subplots(2, 1, figsize=(7, 7), sharex=True)
        figs, axs = plt.subplots(2, 1, figsize=(7, 7), sharex=True)
        for ax, axs_, (ename, env) in zip(axes, axs, _ENVS.items()):
            g = sub(env=env)
            ax.semilogx(_F, _db(_response(_tf("coupler", Theta_c, g))), label="closed loop Theta_c")
            ax.semilogx(_F, _db(_response(_tf("coupler", Theta_o, g))), "--", label="open loop Theta_o")
            ax.set_ylabel(f"{ename}: |distortion| (dB)")
            axs_.semilogx(_F, _db(_response(_tf("coupler", S, g))), label="S")
            axs_.semilogx(_F, _db(_response(_tf("haptic", R_d / P, environment_substitution(env)))), "--",
                          label="limit R_d/P")
            axs_.set_ylabel(f"{ename}: |S| (dB)")
            for a in (ax, axs_):
                a.legend()
                a.grid(True, which="both", alpha=0.3)
        axes[0].set_title(f"Fig. {_fig_number(fd)}: distortion, {cname} coupler")
        axs[0].set_title(f"Fig. {_fig_number(fs)}: Bode sensitivity, {cname} coupler")
        axes[1].set_xlabel("frequency (Hz)")
        axs[1].set_xlabel("frequency (Hz)")
        save(fig, fd)
        save(figs, fs)


def _fig_4_7(save: _Saver) -> None:
    """Fig. 4.7: the design parameters of the cancellation coupler."""
    import matplotlib.pyplot as plt

    g = cancellation_substitution()
    fig, ax = plt.subplots(figsize=(7, 4.5))
    ax.semilogx(_F, _db(_response(_tf("coupler", H11, g))), label="H11")
    ax.semilogx(_F, _db(_response(_tf("coupler", H12, g))), label="H12 = H21")
    ax.semilogx(_F, _db(_response(_tf("coupler", 1 - H12 * H21, g))), label="1 - H12 H21")
    ax.set_xlabel("frequency (Hz)")
    ax.set_ylabel("magnitude (dB)")
    ax.set_title("Fig. 4.7: cancellation coupler design parameters")
    ax.legend()
    ax.grid(True, which="both", alpha=0.3)
    save(fig, "fig4_7.png")


def _figs_steps(save: _Saver) -> None:
    """Figs. 4.6 and 4.10: step responses, nominal and 30% less inertia (simulated)."""
    import matplotlib.pyplot as plt

    t = np.linspace(0, 3, 3001)
    for cname, sub, name in (("spring-damper", spring_damper_substitution, "fig4_6.png"),
                             ("cancellation", cancellation_substitution, "fig4_10.png")):
        fig, axes = plt.subplots(2, 1, figsize=(7, 7), sharex=True)
        for ax, (ename, env) in zip(axes, _ENVS.items()):
            torque = float(np.pi / sp.N(env.subs(s, 0)))  # DC response: half a rotation
            ax.plot(t, torque * _step(env, t), "k", label=f"{ename} (desired)")
            ax.plot(t, torque * _step(_tf("coupler", R, sub(env=env)), t), "--", label="R (nominal P)")
            ax.plot(t, torque * _step(_tf("coupler", R, sub(plant=P44_LIGHT, env=env)), t), "-.",
                    label="R (perturbed P, 30% less inertia)")
            ax.set_ylabel(f"{ename}: position (rad)\nstep of {torque:.3g} N-m")
            ax.legend()
            ax.grid(True, alpha=0.3)
        axes[0].set_title(f"Fig. {_fig_number(name)}: step responses, {cname} coupler (simulated)")
        axes[1].set_xlabel("time (s)")
        save(fig, name)


def _figures(out: Path) -> list[str]:
    """Write Figs. 4.2 and 4.4-4.10 into ``out``; returns the file names, in the order written."""
    import matplotlib

    matplotlib.use("Agg")
    save = _Saver(out)
    _fig_4_2(save)
    _figs_distortion_sensitivity(save)
    _fig_4_7(save)
    _figs_steps(save)
    return save.files


def _step_numbers() -> dict:
    t = np.linspace(0, 3, 3001)
    out: dict = {"description": "step responses (3 s, simulated)"}
    for cname, sub in _COUPLERS.items():
        for ename, env in _ENVS.items():
            yd = _step(env, t)
            fin = float(sp.N(env.subs(s, 0)))
            yn = _step(_tf("coupler", R, sub(env=env)), t)
            yp = _step(_tf("coupler", R, sub(plant=P44_LIGHT, env=env)), t)
            out[f"{_COUPLER_IDS[cname]}_{_ENV_IDS[ename]}"] = {
                "description": f"{cname}, {ename}",
                "error_nominal": entry("max |y - y_d| / y_d(oo), nominal", value=float(np.max(np.abs(yn - yd)) / fin)),
                "error_light": entry("max |y - y_d| / y_d(oo), 30% less inertia",
                                     value=float(np.max(np.abs(yp - yd)) / fin)),
                "perturbed_vs_nominal": entry("max |y_perturbed - y_nominal| / y_d(oo)",
                                              value=float(np.max(np.abs(yp - yn)) / fin)),
            }
    return out


@example(4)
def reproduce_chapter4(out: Path) -> dict:
    """Numbers and figures of Section 4.4 into ``out``.

    Parameters
    ----------
    out : pathlib.Path
        The folder the figures are written into (it must exist).

    Returns
    -------
    dict
        JSON-serializable: the numbers the text states beside the computed ones, the figure files,
        and the step-response measures (simulated with python-control).
    """
    numbers = _numbers()
    numbers["step_responses"] = _step_numbers()
    files = _figures(out)
    return {"chapter": 4, "section": "4.4", "numbers": numbers, "figures": files,
            "note": "verdicts of the claims: hapticsym check --only 'coupler.*'"}


_ = (F44,)
