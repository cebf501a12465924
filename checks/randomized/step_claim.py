"""Numeric check of a step-response claim: python-control simulates the same transfer functions.

The deviation of two step responses, relative to the final value, is compared with the other pair's
(or with the stated number).
"""

from __future__ import annotations

import numpy as np
import sympy as sp

from hapticsym.checks.outcome import Counterexample
from hapticsym.checks.randomized.driver import randomized
from hapticsym.derivations.algebra.rational import as_exact
from hapticsym.derivations.statements.forms import StepClaim
from hapticsym.derivations.symbols import s

__all__: list[str] = []


def _simulated_deviation(G1, G2, horizon) -> float:
    import control

    from hapticsym.derivations.models.coupler import to_control

    t = np.linspace(0.0, float(sp.N(horizon)), 3001)
    y1 = control.forced_response(to_control(G1), t, np.ones_like(t)).outputs
    y2 = control.forced_response(to_control(G2), t, np.ones_like(t)).outputs
    fin = abs(float(sp.N(sp.cancel(as_exact(G2)).subs(s, 0))))
    return float(np.max(np.abs(y1 - y2)) / fin)


@randomized.register
def _randomized_step_claim(form: StepClaim, record, settings):
    """Numeric route: python-control simulation of the same transfer functions."""
    from hapticsym.derivations.algebra.timeresp import step_cases

    (a1, a2), second = step_cases(form, record.model)
    d1 = _simulated_deviation(a1, a2, form.horizon)
    d2 = _simulated_deviation(*second, form.horizon) if second is not None else float(sp.N(form.second))
    ok = d1 < d2 if form.relation == "<" else d1 > d2
    detail = f"simulated deviations {d1:.4g} {form.relation} {d2:.4g}"
    if ok:
        return "numeric", 1, None, detail
    return "numeric", 1, Counterexample({}, "", {"simulation": detail}), detail
