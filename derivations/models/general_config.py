"""General control configuration (Section 2.2, Fig. 2.2; Section 3.3.1).

Signal equations (2.6), with the generalized controller in the loop::

    z = G_zw w + G_zu u
    y = G_yw w + G_yu u
    u = K y

Convention: ``u = K y`` with no minus sign, the form under which the printed
closed loop (2.7) holds.  The four blocks of ``G`` and ``K`` are the primitives
of the context ``"gcc"``; ``T_zw`` is solved from the equations, the Bode
sensitivity of the configuration is ``S = 1/(1 - G_yu K)`` (Section 3.3.1),
the tradeoff severity ``Gamma`` is the definition (3.12), and the cancellation
controller ``K^C`` is the ``K`` for which ``T_zw = 0`` (3.25).
"""

from __future__ import annotations

import sympy as sp

from hapticsym.derivations.models.context import Context, Definition, Response, Solution
from hapticsym.derivations.models.context_registry import register_context
from hapticsym.derivations.models.lft import gcc_model
from hapticsym.derivations.symbols import K_C, G_yu, G_yw, G_zu, G_zw, Gamma, K, S, T_zw

__all__ = [
    "GCC_LOOP", "SENSITIVITY_GCC", "TRADEOFF_SEVERITY_DEF", "CLOSED_LOOP_FORMULA", "gcc_context",
]

#: Fig. 2.2 as signal equations (2.6) closed with u = K y (the model behind :func:`lft`).
GCC_LOOP, _GCC_SIGNALS = gcc_model(blocks=(G_zw, G_zu, G_yw, G_yu, K))
_Z, _W = _GCC_SIGNALS["z"][0], _GCC_SIGNALS["w"][0]

#: Section 3.3.1: "The Bode sensitivity function for the general control configuration is S = 1/(1 - G_yu K)".
SENSITIVITY_GCC = 1 / (1 - G_yu * K)

#: (3.12) as printed: Gamma := G_zu G_yw / (G_zw G_yu).
TRADEOFF_SEVERITY_DEF = G_zu * G_yw / (G_zw * G_yu)

#: (2.7) as printed: T_zw = G_zw + G_zu K (1 - G_yu K)^{-1} G_yw.
with sp.evaluate(False):
    CLOSED_LOOP_FORMULA = G_zw + G_zu * K * (1 - G_yu * K) ** -1 * G_yw


@register_context("gcc")
def gcc_context() -> Context:
    """Build the context ``"gcc"``: the general control configuration with scalar blocks.

    Returns
    -------
    Context
        Primitives ``G_zw, G_zu, G_yw, G_yu, K``; quantities ``T_zw`` (solved from (2.6)), ``S``
        (Section 3.3.1), ``Gamma`` (3.12) and ``K^C`` (the ``K`` with ``T_zw = 0``, (3.25)).
    """
    return Context(
        "gcc",
        primitives=(G_zw, G_zu, G_yw, G_yu, K),
        quantities={
            T_zw: Response(GCC_LOOP, _Z, _W),
            S: Definition(SENSITIVITY_GCC, "Section 3.3.1"),
            Gamma: Definition(TRADEOFF_SEVERITY_DEF, "(3.12)"),
            K_C: Solution(sp.Eq(T_zw, 0), K, "(3.25)"),
        },
        description="general control configuration (2.6), u = K y",
    )
