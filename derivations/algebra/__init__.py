"""Exact algebra: rational functions, polynomials, roots, frequency analysis, passivity, time responses.

Also the integral relations on the jw axis (:mod:`.integrals`, on the quadrature engine :mod:`.quadrature`).
The rooms here know nothing of block diagrams or records: they take sympy expressions in ``s`` (or
``omega``) and decide, isolate or integrate exactly (or with a stated error bound).
"""
