"""Suprema on the jw axis (Chapters 7-8): dense sampling, the best sample refined by bounded search.

The measurement behind :class:`~hapticsym.derivations.algebra.functionals.AxisSup`: :func:`axis_sup`
for a sympy function and a ``resolve`` (the reference route), :func:`sup_prepared` for a prepared
float function (the planned route of :mod:`.side_plans`, which also samples a whole array at once).
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping

import numpy as np
import sympy as sp

from hapticsym.derivations.algebra.quadrature import DivergentSide, numeric_range, reference_integrand
from hapticsym.derivations.errors import format_value

__all__ = ["axis_sup", "sup_prepared"]


def axis_sup(f: sp.Basic, lo: sp.Basic | float, hi: sp.Basic | float, resolve: Callable[[sp.Basic], sp.Basic],
             params: Mapping) -> float:
    """Measure ``sup f(j omega)`` over ``lo <= omega <= hi``: 4002 samples, the best refined by bounded search.

    The samples are 2001 linearly and 2001 logarithmically spaced frequencies (float64, as the
    ``"scipy"`` route of :func:`integrate`); non-finite values (a pole on a sample) are skipped.  It is a
    measurement, not a bound: a narrow peak between samples can be missed.

    Parameters
    ----------
    f : sympy expression
        The function in the model's symbols, ``omega`` and :class:`~.root_functionals.Phase`, read at ``s = j omega``.
    lo, hi : sympy expression or number
        The range; ``hi = oo`` samples up to ``10^6 max(1, lo)``.
    resolve : callable
        Maps an expression of the model's symbols to a rational function of ``s``, as for :func:`integrate`.
    params : mapping
        Values of real parameters.

    Returns
    -------
    float
        The largest value found.

    Raises
    ------
    DivergentSide
        The range is empty (``hi < lo``): the supremum is ``-oo``.

    Examples
    --------
    >>> from hapticsym.derivations.symbols import omega
    >>> round(axis_sup(1 / (1 + omega**2), 0, 10, lambda e: e, {}), 9)
    1.0
    """
    fn = reference_integrand(f, resolve, params, "scipy")
    lo_v, hi_v = numeric_range(lo, hi, params)
    return sup_prepared(fn, f, lo, hi, lo_v, hi_v)


def sup_prepared(fn, f: sp.Basic, lo: sp.Basic | float, hi: sp.Basic | float, lo_v: float, hi_v: float,
                 sample: Callable[[np.ndarray], np.ndarray] | None = None) -> float:
    """Measure the supremum of a prepared float function over ``[lo_v, hi_v]``: the engine of :func:`axis_sup`.

    Parameters
    ----------
    fn : callable
        ``w -> f(j w)`` in float64 (a pole on a sample may raise ``ZeroDivisionError``: skipped).
    f : sympy expression
        The function as written (for the messages).
    lo, hi : sympy expression or number
        The range as written (for the messages).
    lo_v, hi_v : float
        The range; ``hi_v = math.inf`` samples up to ``10^6 max(1, lo_v)``.
    sample : callable, optional
        ``fn`` on an array of frequencies at once (the same values, vectorized); default: ``fn`` sample by sample.

    Returns
    -------
    float
        The largest value found.

    Raises
    ------
    DivergentSide
        The range is empty.
    """
    from scipy.optimize import minimize_scalar

    if hi_v == math.inf:
        hi_v = 1e6 * max(1.0, lo_v)
    if not hi_v >= lo_v:
        raise DivergentSide(f"the supremum of {format_value(f)} over the empty range [{format_value(lo)}, "
                            f"{format_value(hi)}] is -oo, not a finite number", integrand=f, lower=lo, upper=hi)

    def fn1(w, _f=fn):  # a pole on a sample is no value: skipped like the other non-finite ones
        try:
            return _f(w)
        except ZeroDivisionError:
            return math.nan

    grid = np.concatenate([np.linspace(lo_v, hi_v, 2001), np.logspace(math.log10(max(lo_v, 1e-6)),
                                                                      math.log10(hi_v), 2001)])
    grid = grid[(grid >= lo_v) & (grid <= hi_v)]
    with np.errstate(all="ignore"):
        vals = np.asarray(sample(grid), dtype=float) if sample is not None else np.array([fn1(w) for w in grid])
    vals[~np.isfinite(vals)] = -np.inf
    i = int(np.argmax(vals))
    a, b = grid[max(i - 1, 0)], grid[min(i + 1, len(grid) - 1)]
    best = float(vals[i])
    if b > a:
        res = minimize_scalar(lambda w: -fn1(w), bounds=(a, b), method="bounded", options={"xatol": 1e-12})
        best = max(best, -float(res.fun))
    return best
