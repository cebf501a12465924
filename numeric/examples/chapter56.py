"""The steer-by-wire example of Sections 5.5 and 6.3 reproduced: numbers and Figs. 5.6-5.9, 6.1, 6.2.

Printed data (damping, ``C'_m``, ``C'_s``, ``A = 1``, ``B = 150``) are used as printed; the
inertias and the road wheel ``P_e`` are not printed and are the values chosen in
:mod:`hapticsym.derivations.examples.steer_by_wire` (stated in the JSON under ``"chosen data"``).
Every transfer function comes from the verified expressions of the ``teleoperator`` context
(:func:`hapticsym.derivations.models.teleoperation.transparency`, ``tracking``, ``output_sensitivity``).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import sympy as sp

from hapticsym.derivations.examples import steer_by_wire as sbw
from hapticsym.derivations.models.context_registry import get_context
from hapticsym.derivations.models.teleoperation import S_FF, Phi_e, Phi_h, T_m, T_ms, T_s, Theta_e, Theta_h, Theta_star
from hapticsym.derivations.symbols import s
from hapticsym.numeric.examples._registry import entry, example
from hapticsym.numeric.teleoperation import sensitivity_lower_bound, transparency_diagram

__all__ = ["reproduce_chapter5", "reproduce_chapter6", "steer_by_wire_responses"]

_F = np.logspace(-2, 2, 600)  # Hz
_W = 2 * np.pi * _F


def _tf(quantity, design: str, driver: bool = False, env: bool = True) -> sp.Basic:
    given = sbw.design(design, chosen=True, env=env, driver=driver)
    return sp.cancel(get_context("teleoperator").to_primitives(quantity, dict(given)))


def _response(G: sp.Basic, w=_W) -> np.ndarray:
    return np.asarray(sp.lambdify(s, G, "numpy")(1j * w), dtype=complex) * np.ones(np.shape(w))


def steer_by_wire_responses(design: str, w=_W) -> dict:
    """Frequency responses of steer-by-wire design ``"a"`` or ``"b"`` on the frequencies ``w``.

    The quantities of the ``teleoperator`` context: the admittances ``Theta_h``, ``Theta_e``, ``Theta_star``,
    the driver responses ``Phi_h``, ``Phi_e``, the transparency ``T_ms`` with ``T_m`` and ``T_s``, and the
    entries ``S_ij`` of the output sensitivity ``S_FF`` (Sections 5.5 and 6.3).

    Parameters
    ----------
    design : str
        ``"a"`` or ``"b"``, the design of :func:`hapticsym.derivations.examples.steer_by_wire.design`
        (with the chosen, unprinted data).
    w : numpy.ndarray
        The frequencies (rad/s); by default 600 points from 1e-2 to 1e2 Hz.

    Returns
    -------
    dict of str to numpy.ndarray
        Each quantity's name -> its complex response on ``w``.
    """
    out = {str(q): _response(_tf(q, design, driver=q in (Phi_h, Phi_e)), w)
           for q in (Theta_h, Theta_e, Phi_h, Phi_e, Theta_star)}
    out["T_ms"] = _response(_tf(T_ms, design), w)
    out["T_m"] = _response(_tf(T_m, design), w)
    out["T_s"] = _response(_tf(T_s, design), w)
    for i in range(2):
        for j in range(2):
            out[f"S_{i + 1}{j + 1}"] = _response(_tf(S_FF[i, j], design, env=False), w)
    return out


def _hz(w: float) -> float:
    return float(w / (2 * np.pi))


def _crossing(ratio: np.ndarray, f=_F) -> float | None:
    g = np.log(np.abs(ratio))
    idx = np.flatnonzero(np.sign(g[:-1]) != np.sign(g[1:]))
    if idx.size == 0:
        return None
    i = idx[0]
    return float(np.exp(np.interp(0.0, sorted([g[i], g[i + 1]]),
                                  [np.log(f[i]), np.log(f[i + 1])][:: 1 if g[i] < g[i + 1] else -1])))


def _at(G: sp.Basic, f_hz: float) -> float:
    return float(abs(complex(G.subs(s, 2j * np.pi * f_hz).evalf())))


def _peak(x: np.ndarray, lo: float = 3, hi: float = 30, f=_F) -> float:
    band = (f >= lo) & (f <= hi)
    return float(f[band][np.argmax(np.abs(x[band]))])


#: the identifiers of the chosen data (:data:`~hapticsym.derivations.examples.steer_by_wire.CHOSEN`) in the JSON
_CHOSEN_IDS = {"J_m": "j_m", "J_s": "j_s", "J_e": "j_e", "b_e": "b_e", "k_e": "k_e"}


def _chosen() -> dict:
    return {"description": "chosen data (not printed)",
            "note": entry("how the data were chosen", value=sbw.CHOSEN_TEXT),
            **{_CHOSEN_IDS[k]: entry(k, value=str(v)) for k, v in sbw.CHOSEN.items()},
            "p_m": entry("P_m", value=str(sbw.master(sbw.CHOSEN["J_m"]))),
            "p_s": entry("P_s", value=str(sbw.slave(sbw.CHOSEN["J_s"]))),
            "p_e": entry("P_e", value=str(sbw.environment()))}


#: the designs' identifiers, the frequency (Hz) of their unity worst-case distortion and the level there
_DESIGNS5 = {"a": ("design_a", 0.3, 0.4), "b": ("design_b", 0.9, 0.5)}
_CHOSEN = "chosen data"


def _design5(d: str, f0: float, level: float, Pe: np.ndarray) -> dict:
    r = steer_by_wire_responses(d)
    return {
        "description": f"design ({d})",
        "unity_distortion_hz": entry("unity worst-case distortion |P_e| = (1/2)|T_ms| (Hz)", text=f0,
                                     computed=_crossing(2 * Pe / r["T_ms"]), depends_on=_CHOSEN),
        "theta_h_at_f0": entry(f"|Theta_h| at {f0} Hz", text=f"approximately {level}",
                               computed=_at(_tf(Theta_h, d), f0), depends_on=_CHOSEN),
        "theta_e_at_f0": entry(f"|Theta_e| at {f0} Hz", text=f"approximately {level}",
                               computed=_at(_tf(Theta_e, d), f0), depends_on=_CHOSEN),
        "theta_h_peak_hz": entry("peak of |Theta_h| between 3 and 30 Hz (Hz)", text="around 11",
                                 computed=_peak(r["Theta_h"]), depends_on=_CHOSEN),
        "phi_h_dc": entry("Phi_h at DC (rad/N-m)", text="1/150",
                          computed=str(sp.limit(_tf(Phi_h, d, driver=True), s, 0)),
                          depends_on="printed data only (checked for any inertias)"),
        "phi_e_dc": entry("Phi_e at DC", text=0, computed=str(sp.limit(_tf(Phi_e, d, driver=True), s, 0))),
        "controller": entry("C", value=str(get_context("teleoperator").to_primitives(
            sp.Matrix([[sp.Symbol("C_m"), sp.Symbol("C_4")], [sp.Symbol("C_1"), sp.Symbol("C_s")]]),
            dict(sbw.design(d))).applyfunc(sp.cancel).tolist())),
    }


def _numbers5() -> dict:
    Pe = _response(sbw.environment())
    out = {"chosen_data": _chosen(),
           "printed_data": {"description": "printed data", "b": entry("B", value=150), "a": entry("A", value=1),
                            "c_m_prime": entry("C'_m", value="-0.3 s"), "c_s_prime": entry("C'_s", value="-1.2 s")}}
    for d, (key, f0, level) in _DESIGNS5.items():
        out[key] = _design5(d, f0, level, Pe)
    Jm, Js = float(sbw.CHOSEN["J_m"]), float(sbw.CHOSEN["J_s"])
    out["inertia_dominates_t_ms_b_hz"] = entry("inertia dominates T_ms^(b) above (Hz)", text="about 1",
                                               computed=float(0.6 / (2 * np.pi * (Jm + Js))), depends_on=_CHOSEN)
    out["free_free_resonance_hz"] = entry(
        "free-free resonance sqrt(B (1/J_m + 1/J_s)) (Hz)", text=11,
        computed=float(np.sqrt(150 * (1 / Jm + 1 / Js)) / (2 * np.pi)), depends_on=_CHOSEN)
    return out


def _figures5(out: Path) -> list[str]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    files = []
    ra, rb = steer_by_wire_responses("a"), steer_by_wire_responses("b")
    fig, ax = plt.subplots(figsize=(6, 4))
    for key, style, lab in (("T_m", "b-", "master"), ("T_s", "r-", "slave")):
        ax.loglog(_F, np.abs(ra[key]), style, label=f"{lab} P (design a)")
        ax.loglog(_F, np.abs(rb[key]), style[0] + "--", label=f"{lab} T (design b)")
    ax.set_xlabel("frequency (Hz)")
    ax.set_ylabel("magnitude (rad/N-m)")
    ax.set_title("Fig. 5.6: master and slave dynamics")
    ax.legend(fontsize=7)
    files.append(_save(fig, out, "fig5_6_master_slave.png"))

    Pe = sbw.environment()
    W = _W[::4]
    da = transparency_diagram(_response(_tf(T_m, "a"), W), _response(_tf(T_s, "a"), W), 150, Pe, W, phases=240)
    db = transparency_diagram(_response(_tf(T_m, "b"), W), _response(_tf(T_s, "b"), W), 150, Pe, W, phases=240)
    fig, ax = plt.subplots(figsize=(6, 4))
    da.plot(ax, label="(a)")
    ax.set_title("Fig. 5.7: transparency diagram, design (a), worst-case |Theta_h| contours")
    files.append(_save(fig, out, "fig5_7_transparency_diagram_a.png"))
    fig, ax = plt.subplots(figsize=(6, 4))
    x = W / (2 * np.pi)
    ax.loglog(x, da.half_T_ms, "b-", label="(1/2)|T_ms| (a)")
    ax.loglog(x, db.half_T_ms, "g-", label="(1/2)|T_ms| (b)")
    ax.loglog(x, da.inverse_B, "k--", label="|1/B|")
    ax.loglog(x, np.abs(da.P_e), "r-", lw=2, label="|P_e|")
    ax.set_xlabel("frequency (Hz)")
    ax.set_ylabel("magnitude (rad/N-m)")
    ax.set_title("Fig. 5.8: transparency diagrams of designs (a) and (b)")
    ax.legend(fontsize=7)
    files.append(_save(fig, out, "fig5_8_transparency_a_b.png"))
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(6, 6), sharex=True)
    for r, d, c in ((ra, "a", "b"), (rb, "b", "g")):
        a1.loglog(_F, np.abs(r["Theta_h"]), c + "-", label=f"|Theta_h| ({d})")
        a1.loglog(_F, np.abs(r["Theta_e"]), c + "--", label=f"|Theta_e| ({d})")
        a2.loglog(_F, np.abs(r["Phi_h"]), c + "-", label=f"|Phi_h| ({d})")
        a2.loglog(_F, np.abs(r["Phi_e"]), c + "--", label=f"|Phi_e| ({d})")
    a1.set_ylabel("distortion")
    a2.set_ylabel("tracking (rad/N-m)")
    a2.set_xlabel("frequency (Hz)")
    a1.set_title("Fig. 5.9: transparency (top) and tracking (bottom)")
    a1.legend(fontsize=7)
    a2.legend(fontsize=7)
    files.append(_save(fig, out, "fig5_9_transparency_tracking.png"))
    return files


def _save(fig, out: Path, name: str) -> str:
    fig.tight_layout()
    fig.savefig(out / name, dpi=110)
    import matplotlib.pyplot as plt

    plt.close(fig)
    return name


@example(5)
def reproduce_chapter5(out: Path) -> dict:
    """Numbers and figures of Section 5.5 (Figs. 5.6-5.9) into ``out``.

    Parameters
    ----------
    out : pathlib.Path
        The folder the figures are written into (it must exist).

    Returns
    -------
    dict
        JSON-serializable: the chapter and section, the numbers the text states beside the computed ones,
        the figure files, and where the verdicts of the claims are.
    """
    return {"chapter": 5, "section": "5.5", "numbers": _numbers5(), "figures": _figures5(out),
            "note": "verdicts of the claims: hapticsym check --only 'teleop.*'"}


def _numbers6() -> dict:
    ra, rb = steer_by_wire_responses("a", np.array([2 * np.pi * 1e-4])), steer_by_wire_responses(
        "b", np.array([2 * np.pi * 1e-4]))
    full_a, full_b = steer_by_wire_responses("a"), steer_by_wire_responses("b")
    return {
        "chosen_data": _chosen(),
        "t_ms_ratio_low": entry("T_ms^(b)/T_ms^(a) at 1e-4 Hz", text=3.5,
                                computed=float(abs(rb["T_ms"][0] / ra["T_ms"][0])),
                                depends_on="printed damping only (exact limit checked)"),
        "s_11_ratio_low": entry("S_11^(b)/S_11^(a) at 1e-4 Hz", text=3.5,
                                computed=float(abs(rb["S_11"][0] / ra["S_11"][0]))),
        "s_12_ratio_low": entry("S_12^(b)/S_12^(a) at 1e-4 Hz", text=3.5,
                                computed=float(abs(rb["S_12"][0] / ra["S_12"][0]))),
        "s_11_b_peak_hz": entry("peak of |S_11^(b)| (Hz)", text=11, computed=_peak(full_b["S_11"]), depends_on=_CHOSEN),
        "s_11_a_peak_hz": entry("peak of |S_11^(a)| (Hz)", computed=_peak(full_a["S_11"]), depends_on=_CHOSEN),
        "prop_6_2_1": entry("Prop. 6.2.1 with eps = 0.5 and m = |P_e|",
                            value="Fig. 6.1 (lower bounds 3 |P_e/P_m| and 3 |P_e/P_s|)"),
    }


def _figures6(out: Path) -> list[str]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    files = []
    Pm, Ps = sbw.master(sbw.CHOSEN["J_m"]), sbw.slave(sbw.CHOSEN["J_s"])
    bound = sensitivity_lower_bound(Pm, Ps, sbw.environment(), 0.5, _W)
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(8, 3.5))
    a1.loglog(_F, bound[0, 0], "b-")
    a1.set_title("(1,1), (2,1) elements of S^*")
    a2.loglog(_F, bound[0, 1], "r-")
    a2.set_title("(1,2), (2,2) elements of S^*")
    for ax in (a1, a2):
        ax.set_xlabel("frequency (Hz)")
        ax.set_ylabel("lower bound on |S^*|")
    fig.suptitle("Fig. 6.1: Proposition 6.2.1, eps = 0.5, m = |P_e|", fontsize=9)
    files.append(_save(fig, out, "fig6_1_sensitivity_bound.png"))
    ra, rb = steer_by_wire_responses("a"), steer_by_wire_responses("b")
    fig, axes = plt.subplots(2, 2, figsize=(7, 5), sharex=True)
    for (i, j), ax in zip(((1, 1), (1, 2), (2, 1), (2, 2)), axes.flat):
        ax.loglog(_F, np.abs(ra[f"S_{i}{j}"]), "b-", label="(a)")
        ax.loglog(_F, np.abs(rb[f"S_{i}{j}"]), "g--", label="(b)")
        ax.set_title(f"|S_{i}{j}|", fontsize=8)
        ax.legend(fontsize=7)
    for ax in axes[1]:
        ax.set_xlabel("frequency (Hz)")
    fig.suptitle("Fig. 6.2: output sensitivity S of designs (a) and (b)", fontsize=9)
    files.append(_save(fig, out, "fig6_2_output_sensitivity.png"))
    return files


@example(6)
def reproduce_chapter6(out: Path) -> dict:
    """Numbers and figures of Section 6.3 (Figs. 6.1, 6.2) into ``out``.

    Parameters
    ----------
    out : pathlib.Path
        The folder the figures are written into (it must exist).

    Returns
    -------
    dict
        JSON-serializable: the chapter and section, the numbers the text states beside the computed ones,
        the figure files, and where the verdicts of the claims are.
    """
    return {"chapter": 6, "section": "6.3", "numbers": _numbers6(), "figures": _figures6(out),
            "note": "verdicts of the claims: hapticsym check --only 'tradeoff.*'"}
