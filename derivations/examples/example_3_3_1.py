"""Data of Examples 3.2.1 and 3.3.1: the ideal-mass device (3.20) and the environments of Example 3.3.1.

Example 3.2.1 and Example 3.3.1 both use the device ``P = 1/s^2``; Example 3.3.1 renders a unit spring
and the mass-spring-damper (3.21), whose ``0.1`` is kept as printed (a Float).
"""

from __future__ import annotations

import sympy as sp

from hapticsym.derivations.symbols import s

__all__ = ["P_MASS", "RD_MSD", "RD_SPRING"]

#: the ideal-mass device of Examples 3.2.1 and 3.3.1, (3.20)
P_MASS = 1 / s**2
#: the mass-spring-damper environment (3.21), 0.1 kept as printed
RD_MSD = 1 / (s**2 + sp.Float("0.1") * s + 1)
#: the unit spring of Example 3.3.1
RD_SPRING = sp.Integer(1)
