"""Exact algebra: rational functions, polynomials, certified real roots, frequency analysis, passivity,
time responses and integrals.

The rooms here know nothing of block diagrams or records: they take sympy expressions in ``s`` (or
``omega``) and decide, isolate or integrate exactly (or with a stated error bound).
"""
