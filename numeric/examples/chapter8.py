"""Section 8.4 reproduced: the four designs (8.13) of Table 8.1, Figs. 8.1-8.4.

For each design: closed-loop stability (Routh, exact), passivity of ``sR``
(:func:`~hapticsym.derivations.algebra.passivity.is_passive`, exact, with a witness frequency), the
bandwidth over which ``|Theta| <= 0.5`` (exact root isolation), the minimum phase of ``R``
(sampled), and (8.12) at that bandwidth.  :func:`~hapticsym.numeric.tradeoffs.max_passive_bandwidth`
gives the largest ``omega_c`` Proposition 8.3.1 leaves open.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import sympy as sp

from hapticsym.derivations.algebra.frequency import analyze, level_set
from hapticsym.derivations.algebra.passivity import is_passive
from hapticsym.derivations.algebra.polynomials import is_hurwitz
from hapticsym.derivations.algebra.root_functionals import phase_on_axis, rational_parts
from hapticsym.derivations.examples.section_8_4 import DESIGNS, M_THETA_84, P78, RD78, TABLE_8_1
from hapticsym.derivations.symbols import s
from hapticsym.numeric.examples._registry import entry, example
from hapticsym.numeric.tradeoffs import max_passive_bandwidth, passivity_phase_condition

__all__ = ["reproduce_chapter8", "design_table", "DESIGN_IDS"]

_W = np.logspace(-1, 4, 3000)


def _closed_loop(C) -> dict:
    S = sp.cancel(1 / (1 + P78 * C))
    R = sp.cancel(P78 * S)
    return {"S": S, "R": R, "Theta": sp.cancel(R / RD78 - 1), "T": sp.cancel(1 - S)}


#: the identifiers of the designs of Table 8.1 in the JSON
DESIGN_IDS = {"A": "design_a", "B": "design_b", "C": "design_c", "D": "design_d"}


def design_table() -> dict:
    """Table 8.1 with the measured properties of each design (see the module docstring).

    Returns
    -------
    dict of str to dict
        Design identifier (:data:`DESIGN_IDS`: ``"design_a"`` to ``"design_d"``) -> its ``description``
        and entries (:func:`~hapticsym.numeric.examples._registry.entry`): the break frequencies of
        Table 8.1 (Hz), closed-loop stability (Routh), exact passivity of ``s R`` with a witness frequency
        when it fails (``null``: none, the design is passive), the bandwidth where ``|Theta| <= 0.5``, the
        minimum sampled phase of ``R``, the two sides of (8.12) at that bandwidth and whether (8.12)
        holds there, and what the text says.
    """
    out = {}
    for name, C in DESIGNS.items():
        cl = _closed_loop(C)
        den = sp.Poly(sp.fraction(cl["S"] * cl["T"])[1], s)
        pas = is_passive(cl["R"])
        ivs, _ = level_set(analyze(cl["Theta"]), "<", M_THETA_84)
        bw = float(ivs[0][1]) if ivs and float(ivs[0][0]) == 0 else 0.0
        ph = phase_on_axis(*rational_parts(cl["R"]))
        phases = np.degrees([ph(w) for w in _W])
        cond = passivity_phase_condition(P78, RD78, omega0=bw, M_Theta=float(M_THETA_84))
        out[DESIGN_IDS[name]] = {
            "description": f"design {name} of Table 8.1",
            "tau_break_hz": entry("(2 pi tau)^-1 Hz", value=float(TABLE_8_1[name][0])),
            "gamma_break_hz": entry("(2 pi gamma)^-1 Hz", value=float(TABLE_8_1[name][1])),
            "stable": entry("closed-loop stable (Routh)", value=bool(is_hurwitz(den.all_coeffs()))),
            "passive": entry("passive (sR positive real, exact)", value=pas.passive),
            "witness_omega": entry("witness w with Re[jw R(jw)] < 0 (rad/s)",
                                   value=None if pas.witness_omega is None else float(pas.witness_omega)),
            "bandwidth": entry("bandwidth |Theta| <= 0.5 (rad/s)", value=bw),
            "min_phase_r_deg": entry("min phase of R (deg), sampled 0.1-1e4 rad/s", value=float(phases.min())),
            "condition_8_12": entry("(8.12) at the bandwidth: lhs, rhs", lhs=cond.lhs, rhs=cond.rhs),
            "condition_8_12_holds": entry("(8.12) holds at the bandwidth", value=cond.holds),
            "text": entry("what the text says", value="passive" if name == "D" else
                          "not passive (phase below -180 deg)"),
        }
    return out


def _figures(out: Path, table: dict, wmax: float) -> list[str]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    files = []

    def save(fig, name):
        fig.tight_layout()
        fig.savefig(out / name, dpi=110)
        plt.close(fig)
        files.append(name)

    v = np.linspace(-3, 3, 1201)
    fig, ax = plt.subplots(figsize=(6, 4))
    with np.errstate(all="ignore"):
        ax.plot(v[v < 0], np.exp(v[v < 0]) / np.sqrt(1 - np.exp(2 * v[v < 0])), label="e^v/sqrt(1 - e^2v)")
        ax.plot(v[v > 0], np.exp(v[v > 0]) / np.sqrt(np.exp(2 * v[v > 0]) - 1), label="e^v/sqrt(e^2v - 1)")
    ax.set_ylim(0, 5)
    ax.set_xlabel("v = log(w/w_0)")
    ax.set_title("Fig. 8.1: gain-phase weighting factors of (8.3)")
    ax.legend()
    save(fig, "fig8_1.png")

    w0s = np.logspace(-1, 1.3, 40)
    conds = [passivity_phase_condition(P78, RD78, omega0=w, M_Theta=float(M_THETA_84)) for w in w0s]
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.semilogx(w0s, [c.lhs for c in conds], label="left side of (8.12)")
    ax.semilogx(w0s, [c.rhs for c in conds], label="right side of (8.12)")
    for name, key in DESIGN_IDS.items():
        ax.axvline(table[key]["bandwidth"]["value"], color="0.5", ls=":")
        ax.text(table[key]["bandwidth"]["value"], 2, name)
    ax.axvline(wmax, color="r", ls="--", label=f"max passive bandwidth {wmax:.3g} rad/s")
    ax.set_xlabel("omega_0 (rad/s)")
    ax.set_title("Fig. 8.2: Proposition 8.3.1, M_Theta = 0.5")
    ax.legend(fontsize=7)
    save(fig, "fig8_2.png")

    fig, ax = plt.subplots(figsize=(6, 4))
    fig2, (b1, b2) = plt.subplots(2, 1, figsize=(7, 7), sharex=True)
    for fn_p, lab in ((P78, "P"), (RD78, "R_d")):
        f = sp.lambdify(s, fn_p, "numpy")
        b1.loglog(_W, np.abs(f(1j * _W)), "k" if lab == "P" else "k--", label=lab)
        ph = phase_on_axis(*rational_parts(fn_p))
        b2.semilogx(_W, np.degrees([ph(w) for w in _W]), "k" if lab == "P" else "k--", label=lab)
    for name, C in DESIGNS.items():
        cl = _closed_loop(C)
        th = sp.lambdify(s, cl["Theta"], "numpy")
        ax.loglog(_W, np.abs(th(1j * _W)), label=name)
        r = sp.lambdify(s, cl["R"], "numpy")
        b1.loglog(_W, np.abs(r(1j * _W)), label=name)
        ph = phase_on_axis(*rational_parts(cl["R"]))
        b2.semilogx(_W, np.degrees([ph(w) for w in _W]), label=name)
    ax.axhline(0.5, color="0.5", ls=":")
    ax.set_xlabel("omega (rad/s)")
    ax.set_title("Fig. 8.3: |Theta| for designs A-D")
    ax.legend()
    save(fig, "fig8_3.png")
    b2.axhline(-180, color="r", ls=":")
    b1.set_title("Fig. 8.4: R for designs A-D, P and R_d")
    b1.legend(fontsize=7)
    b2.set_xlabel("omega (rad/s)")
    b2.set_ylabel("phase (deg), (8.2)")
    save(fig2, "fig8_4.png")
    return files


@example(8)
def reproduce_chapter8(out: Path) -> dict:
    """Numbers and figures of Section 8.4 into ``out``.

    Table 8.1 with its measured properties, and the largest bandwidth a passive rendering allows by (8.12)
    with ``M_Theta = 0.5``, which decides which lines of the table cannot be achieved passively.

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
    table = design_table()
    bandwidth = max_passive_bandwidth(P78, RD78, float(M_THETA_84), omega_max=100, points=30)
    wmax = bandwidth.omega_c
    for row in table.values():
        row["infeasible_by_8_12"] = entry("(8.12) decides infeasibility for this line",
                                          value=row["bandwidth"]["value"] > wmax)
    numbers = {
        "controller_difference": entry("C = 1/R_d - 1/P (text: -s^2 + 10)", value=str(sp.expand(1 / RD78 - 1 / P78))),
        "table_8_1": {"description": "Table 8.1 and measured properties", **table},
        "max_passive_bandwidth": entry("max passive bandwidth by (8.12), M_Theta = 0.5 (rad/s)", value=wmax,
                                       limited_by=bandwidth.limited_by, bracket=list(bandwidth.bracket)),
        "text": entry("what the text says", value="A cannot be achieved passively (|Theta| <= 0.5 up to 10 rad/s); "
                                                  "B, C undecided; D passive"),
    }
    return {"chapter": 8, "section": "8.4", "numbers": numbers, "figures": _figures(out, table, wmax),
            "note": "verdicts of the claims: hapticsym check --only 'passivity.*'"}
