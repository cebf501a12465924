r"""The symbols of the dissertation, named as the text names them.

Transfer functions and closed-loop quantities are complex-valued, so their
symbols carry no assumptions.  Frequencies and specification bounds are real
and positive.  The LaTeX rendering of every symbol is the text's own
(``R_d``, ``\Theta_c``, ``T_{zw}``, ``K^C``); see :mod:`hapticsym.derivations.printing`.

Conventions (Chapter 2):

* Laplace variable ``s``; frequency responses are evaluated at ``s = j omega``.
* Device ``y = P(f + u)`` (2.1); controller ``u = -C(y + n)`` (2.2), i.e. negative
  feedback; virtual environment ``y_d = R_d f`` (2.3).
* General control configuration ``[z; y] = G [w; u]`` with ``u = K y`` (the
  positive-feedback form implied by (2.7)).
"""

from __future__ import annotations

import sympy as sp

__all__ = [
    "s", "omega", "omega_c", "zeta",
    "f", "u", "y", "n", "y_d", "z", "w",
    "P", "C", "R_d", "K",
    "G_zw", "G_zu", "G_yw", "G_yu", "G",
    "R", "Theta", "Theta_c", "Theta_o", "S", "T", "T_zw", "Gamma", "Q", "K_C", "y_n",
    "M_Theta", "M_S", "M_T",
    "N_P", "D_P", "N_R", "D_R",
]

# Laplace variable and frequency
s = sp.Symbol("s")
omega = sp.Symbol("omega", positive=True)
omega_c = sp.Symbol("omega_c", positive=True)
zeta = sp.Symbol("zeta", positive=True)

# signals of Figs. 2.1-2.3
f, u, y, n, y_d, z, w = sp.symbols("f u y n y_d z w")

# blocks (transfer functions)
P = sp.Symbol("P")
C = sp.Symbol("C")
R_d = sp.Symbol("R_d")
K = sp.Symbol("K")
G_zw, G_zu, G_yw, G_yu = sp.symbols("G_zw G_zu G_yw G_yu")
G = sp.Symbol("G")

# closed-loop and open-loop quantities
R = sp.Symbol("R")
Theta = sp.Symbol("Theta")
Theta_c = sp.Symbol("Theta_c")
Theta_o = sp.Symbol("Theta_o")
S = sp.Symbol("S")
T = sp.Symbol("T")
T_zw = sp.Symbol("T_zw")
Gamma = sp.Symbol("Gamma")
Q = sp.Symbol("Q")
K_C = sp.Symbol("K^C")
y_n = sp.Symbol("y_n")  # the response from n to y (Section 2.4)

# specification bounds (2.12), (2.15), (2.17): real, positive
M_Theta = sp.Symbol("M_Theta", positive=True)
M_S = sp.Symbol("M_S", positive=True)
M_T = sp.Symbol("M_T", positive=True)

# numerator / denominator polynomials of P and R_d, treated as symbols in the
# pole-location proofs (Proposition 3.4.1)
N_P, D_P, N_R, D_R = sp.symbols("N_P D_P N_R D_R")
