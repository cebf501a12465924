"""Numeric check of a value stated in the prose (a damping ratio, a frequency) of a second-order function.

An independent float route: the poles by numpy, the magnitude peak by scipy; the printed value must
lie within its tolerance (plus the float route's own rounding) of a candidate measure.
"""

from __future__ import annotations

import numpy as np
import sympy as sp

from hapticsym.checks.outcome import Counterexample, ShownValue
from hapticsym.checks.randomized.driver import randomized
from hapticsym.derivations.algebra.rational import as_exact
from hapticsym.derivations.errors import CheckError
from hapticsym.derivations.statements.forms import ValueClaim
from hapticsym.derivations.symbols import s

__all__: list[str] = []


def _numeric_measures(tf: sp.Basic) -> dict[str, float]:
    """Independent numeric route: poles by numpy, the magnitude peak by scipy."""
    from scipy.optimize import minimize_scalar

    num, den = sp.fraction(sp.cancel(as_exact(tf)))
    dc = np.array([float(c) for c in sp.Poly(den, s).all_coeffs()])
    nc = np.array([float(c) for c in sp.Poly(num, s).all_coeffs()])
    poles = np.roots(dc)
    pair = [p for p in poles if p.imag > 0]
    if len(poles) != 2:
        raise CheckError(f"{tf} is not second order")
    p = pair[0] if pair else poles[0]
    wn = abs(p)
    out = {"natural_frequency": wn, "damping_ratio": -p.real / wn, "damped_frequency": abs(p.imag)}

    def neg_mag(x):
        return -abs(np.polyval(nc, 1j * x) / np.polyval(dc, 1j * x))

    res = minimize_scalar(neg_mag, bounds=(0.05 * wn, 5 * wn), method="bounded", options={"xatol": 1e-12})
    if 0.051 * wn < res.x < 4.99 * wn:  # an interior maximum: a resonant peak
        out["peak_frequency"] = float(res.x)
    return out


@randomized.register
def _randomized_value_claim(form: ValueClaim, record, settings):
    m = _numeric_measures(form.of)
    if form.unit == "Hz":
        m = {k: (v / (2 * np.pi) if k.endswith("frequency") else v) for k, v in m.items()}
    value = float(as_exact(form.value))
    tol = float(as_exact(form.tolerance))
    if form.measure == "resonant_frequency":
        cands = {k: v for k, v in m.items() if k in ("natural_frequency", "damped_frequency", "peak_frequency")}
    else:
        if form.measure not in m:
            raise CheckError(f"{record.key}: no numeric route for {form.measure}")
        cands = {form.measure: m[form.measure]}
    # a float route: allow its own rounding on top of the printed tolerance
    hits = [k for k, v in cands.items() if abs(v - value) <= tol + 1e-9 * max(1.0, abs(v))]
    if hits:
        return "numeric", 1, None, ""
    cex = Counterexample({"transfer function": sp.sstr(form.of)}, "",
                         {**{k: ShownValue(f"{v:.6g}", float(v)) for k, v in cands.items()},
                          "printed": ShownValue(f"{value:g}", float(value))})
    return "numeric", 1, cex, ""
