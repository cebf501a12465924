"""Example 7.2.1 reproduced: the waterbed bound (7.14) for (7.20), Figs. 7.1 and 7.2.

The numbers come from :func:`hapticsym.numeric.tradeoffs.waterbed_peak_bound` (exact limit,
``scipy.integrate.quad`` for (7.15)); the JSON puts the text's number beside the computed one.
Fig. 7.1 draws the bounds on ``log|Theta(jw)|`` (the rectangle below ``omega_0``, the envelope
``log|P/R_d - 1| +- (3 delta/2)(omega_1/omega)^(1+l)`` above ``omega_1``, the peak bound between);
Fig. 7.2 the bound as ``omega_0`` varies.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import sympy as sp

from hapticsym.derivations.examples.section_8_4 import DESIGNS, P78, RD78
from hapticsym.derivations.symbols import s
from hapticsym.numeric.examples._registry import entry, example
from hapticsym.numeric.tradeoffs import waterbed_peak_bound

__all__ = ["reproduce_chapter7", "EXAMPLE_721"]

#: the data of Example 7.2.1: M_Theta, omega_0, omega_1, delta, l
EXAMPLE_721 = {"M_Theta": 0.1, "omega0": 6.0, "omega1": 10.0, "delta": 0.3, "l": 2.0}


#: the identifiers of the data of Example 7.2.1 in the JSON
_DATA_IDS = {"M_Theta": "m_theta", "omega0": "omega0", "omega1": "omega1", "delta": "delta", "l": "l"}
#: the omega_0 (rad/s) of the sweep of Fig. 7.2
_SWEEP = (1, 2, 3, 4, 5, 6, 7, 8, 9)


def _numbers() -> dict:
    b = waterbed_peak_bound(P78, RD78, **EXAMPLE_721)
    sweep = [waterbed_peak_bound(P78, RD78, w0, EXAMPLE_721["M_Theta"], EXAMPLE_721["omega1"], EXAMPLE_721["delta"],
                                 EXAMPLE_721["l"]).bound for w0 in _SWEEP]
    return {
        "data": {"p": entry("P", value=str(P78)), "r_d": entry("R_d", value=str(RD78)),
                 **{_DATA_IDS[k]: entry(k, value=v) for k, v in EXAMPLE_721.items()}},
        "a_limit": entry("A = lim s P/R_d (7.21)", text=1, computed=str(b.A)),
        "area_term": entry("-pi/2 A", value=b.area_term),
        "performance_term": entry("-omega_0 log M_Theta", value=b.performance_term),
        "b_integral": entry("int_{omega_1}^oo log|P/R_d - 1| dw", value=b.B_integral,
                            quadrature_error_estimate=b.B_integral_error),
        "envelope_term": entry("3 delta omega_1 / (2 l)",
                               value=3 * EXAMPLE_721["delta"] * EXAMPLE_721["omega1"] / (2 * EXAMPLE_721["l"])),
        "b": entry("B (7.15)", value=b.B),
        "peak_bound_log": entry("peak bound on log|Theta| (7.14)", text=2.64, computed=b.bound,
                                verdict="erratum: not reproduced (record waterbed.example_peak)"),
        "peak_bound": entry("peak bound on |Theta|", text=14.0, computed=b.peak_magnitude),
        "bound_vs_omega0": entry("Fig. 7.2: bound vs omega_0 (rad/s)", omega0=list(_SWEEP), bound=sweep),
    }


def _figures(out: Path) -> list[str]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    files = []
    b = waterbed_peak_bound(P78, RD78, **EXAMPLE_721)
    w0, w1, d, ell, M = (EXAMPLE_721[k] for k in ("omega0", "omega1", "delta", "l", "M_Theta"))
    z = sp.lambdify(s, P78 / RD78 - 1, "numpy")
    w = np.linspace(0.01, 40, 2000)
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.fill_between([0, w0], [math.log(M)] * 2, [-8] * 2, color="0.85", label="(7.16): area below w_0")
    hi = w[w > w1]
    base = np.log(np.abs(z(1j * hi)))
    env = 1.5 * d * (w1 / hi) ** (1 + ell)
    ax.plot(hi, base + env, "k--", label="upper bound above w_1")
    ax.plot(hi, base - env, "k:", label="lower bound above w_1")
    ax.hlines(b.bound, w0, w1, colors="r", linestyles="dotted", label=f"peak bound {b.bound:.3f} (text: 2.64)")
    for name in ("D",):
        C = DESIGNS[name]
        th = sp.lambdify(s, sp.cancel((P78 / (1 + P78 * C)) / RD78 - 1), "numpy")
        ax.plot(w, np.log(np.abs(th(1j * w))),
                label=f"log|Theta|, design {name} of Table 8.1 (illustration: not within (7.7))")
    ax.set_xlabel("omega (rad/s)")
    ax.set_ylabel("log-magnitude (base e)")
    ax.set_ylim(-8, 4)
    ax.set_title("Fig. 7.1: bounds on log|Theta(jw)| (Example 7.2.1)")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out / "fig7_1.png", dpi=110)
    plt.close(fig)
    files.append("fig7_1.png")
    w0s = np.linspace(0.25, 9.75, 39)
    bounds = [waterbed_peak_bound(P78, RD78, x, M, w1, d, ell).bound for x in w0s]
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(w0s, bounds)
    ax.set_xlabel("omega_0 (rad/s)")
    ax.set_ylabel("lower bound on sup log|Theta|")
    ax.set_title("Fig. 7.2: peak bound (7.14) vs performance bandwidth")
    fig.tight_layout()
    fig.savefig(out / "fig7_2.png", dpi=110)
    plt.close(fig)
    files.append("fig7_2.png")
    return files


@example(7)
def reproduce_chapter7(out: Path) -> dict:
    """Numbers and figures of Example 7.2.1 into ``out``.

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
    return {"chapter": 7, "section": "7.2", "numbers": _numbers(), "figures": _figures(out),
            "note": "verdicts of the claims: hapticsym check --only 'waterbed.*'"}
