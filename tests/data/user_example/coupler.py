"""A spring-damper coupler between a haptic device and a virtual environment.

Signal equations (forces and positions; ``s`` is the Laplace variable)::

    y = P (f - u)           device: position y, driven by the user's force f and the coupler force u
    u = (k + b s) (y - x)   spring-damper coupler, stiffness k and damping b, stretched by y - x
    x = E u                 virtual environment, an admittance: the coupler force moves it to x

The user feels the admittance ``R = y/f``.  Convention: the coupler force acts on
the device against the user (``f - u``) and on the environment along ``u``.
"""

from __future__ import annotations

import sympy as sp

from hapticsym.derivations import authoring

s = sp.Symbol("s")
y, u, x, f = sp.symbols("y u x f")
P, E, k, b = sp.symbols("P E k b")
R, Z_c = sp.symbols("R Z_c")

COUPLED = authoring.model(
    "spring_damper_coupling",
    [sp.Eq(y, P * (f - u)), sp.Eq(u, (k + b * s) * (y - x)), sp.Eq(x, E * u)],
    signals=[y, u, x],
    inputs=[f],
)

authoring.context(
    "user_example.coupler",
    {R: authoring.response(COUPLED, y, f), Z_c: authoring.definition(k + b * s, "coupler impedance")},
    description="device y = P(f - u), coupler u = (k + b s)(y - x), environment x = E u",
)

CONVENTIONS = ("device y = P(f - u): the coupler force opposes the user's force",)

authoring.identity(
    "user_example.felt_admittance", "(C.1)", 1 / R, 1 / P + 1 / (E + 1 / Z_c),
    context="user_example.coupler", conventions=CONVENTIONS,
    statement="the user feels the device in parallel with the coupler in series with the environment",
)

authoring.limit(
    "user_example.rigid_coupler", "(C.2)", R, k, sp.oo, P * E / (P + E),
    context="user_example.coupler", conventions=CONVENTIONS,
    statement="a rigid coupler (k -> oo) joins device and environment: R -> PE/(P + E)",
)
