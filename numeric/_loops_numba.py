"""The generated point loops compiled with numba (imported only by the numba backend: it imports numba).

Each kernel of :mod:`hapticsym.numeric._generated_kernels` comes with ``<kernel>__loop(args...,
out)``: the kernel's expression at every point of 1-D arrays, written into ``out``, returning the
number of non-finite values (the finiteness check folded into the same pass).  :func:`point_loop`
compiles it with ``numba.njit(cache=True, nogil=True, error_model="numpy")`` (it releases the GIL, so
:mod:`hapticsym.numeric._parallel` runs ranges of a large array on several threads): the loop is a module-level
function of the generated file, so its machine code is cached on disk and a new process loads it
in milliseconds (a kernel passed as an argument to one shared loop would be recompiled in every
process).

Every division in the loops is ``_quotient(a, b)``, plain ``a / b`` in Python; here it is
overloaded by a complex division in real arithmetic,
``(a + jb)/(c + jd) = ((ac + bd) + j(bc - ad))/(c^2 + d^2)``, with Smith's algorithm (as numpy and
CPython divide) where ``|a|^2`` or ``c^2 + d^2`` is outside (:data:`TINY`, :data:`HUGE`) or zero
(far outside the values of block responses), so no value overflows or underflows that
numpy's division would keep finite; a zero divisor gives inf or nan as in numpy (never an
exception), which the caller diagnoses.

numba invalidates a cached loop when the generated file changes; a change of :func:`_smith` or of
the overloads here needs ``NUMBA_CACHE_DIR`` cleared or the generated file touched (numba tracks
only the file of the cached function).
"""

from __future__ import annotations

from collections.abc import Callable

import numba
import numpy as np
from numba import types
from numba.extending import overload

from hapticsym.numeric import _generated_kernels as _gen

__all__ = ["point_loop"]

_LOOPS: dict[str, Callable] = {}

#: ``|a|^2`` and ``|b|^2`` strictly inside (TINY, HUGE) (or ``a = 0``): the direct division neither
#: overflows nor loses digits to underflow (every product and the result stay within 1e-292..1e292)
TINY, HUGE = 1e-146, 1e146


@numba.njit(inline="always", error_model="numpy")
def _smith(ar: float, ai: float, br: float, bi: float) -> complex:  # pragma: no cover - compiled
    """``(ar + j ai)/(br + j bi)`` by Smith's algorithm (numpy's: a zero divisor gives inf or nan)."""
    abs_r, abs_i = abs(br), abs(bi)
    if abs_r >= abs_i:
        if abs_r == 0.0:
            return complex(ar / abs_r, ai / abs_r)
        ratio = bi / br
        den = br + bi * ratio
        return complex((ar + ai * ratio) / den, (ai - ar * ratio) / den)
    if abs_i >= abs_r:
        ratio = br / bi
        den = br * ratio + bi
        return complex((ar * ratio + ai) / den, (ai * ratio - ar) / den)
    return complex(np.nan, np.nan)


def _in_range(p: float, q: float) -> bool:  # pragma: no cover - compiled (inlined)
    """``|b|^2 = q`` in (TINY, HUGE), and ``|a|^2 = p`` too or zero: the direct division is exact to rounding."""
    return (TINY < q) & (q < HUGE) & (p < HUGE) & ((p > TINY) | (p == 0.0))


_in_range = numba.njit(inline="always")(_in_range)


@numba.njit(inline="always", error_model="numpy")
def _careful_quotient(ar: float, ai: float, br: float, bi: float) -> complex:  # pragma: no cover - compiled
    """The real-arithmetic quotient where :func:`_in_range`, :func:`_smith` elsewhere."""
    q = br * br + bi * bi
    if _in_range(ar * ar + ai * ai, q):
        inv = 1.0 / q
        return complex((ar * br + ai * bi) * inv, (ai * br - ar * bi) * inv)
    return _smith(ar, ai, br, bi)


@numba.njit(inline="always", error_model="numpy")
def _complex_quotient(ar: float, ai: float, br: float, bi: float,
                      careful: bool) -> complex:  # pragma: no cover - compiled
    """:func:`_careful_quotient` (``careful``), or the real-arithmetic quotient with NaN where not in range.

    The fast pass is branch-free, so the loop vectorizes; the caller redoes the call carefully where
    it returns non-finite values.
    """
    if careful:  # loop-invariant: the compiler unswitches the loop, and the fast version is branch-free
        return _careful_quotient(ar, ai, br, bi)
    q = br * br + bi * bi
    p = ar * ar + ai * ai
    inv = 1.0 / q
    ok = (TINY < q) & (q < HUGE) & (p < HUGE) & ((p > TINY) | (p == 0.0))  # _in_range, written out: the
    scale = 1.0 if ok else np.nan                                          # compiler then selects, not branches
    return complex((ar * br + ai * bi) * inv * scale, (ai * br - ar * bi) * inv * scale)


@overload(_gen._quotient, inline="always", jit_options={"error_model": "numpy"})
def _quotient_overload(a, b, careful):  # numba compares this signature (no annotations) with the lambdas'
    """Numba's ``_quotient``: by the types of dividend and divisor (complex or real)."""
    if isinstance(b, types.Complex):
        if isinstance(a, types.Complex):
            return lambda a, b, careful: _complex_quotient(a.real, a.imag, b.real, b.imag, careful)
        if isinstance(a, (types.Float, types.Integer)):
            return lambda a, b, careful: _complex_quotient(float(a), 0.0, b.real, b.imag, careful)
        return None
    if isinstance(b, (types.Float, types.Integer)):
        if isinstance(a, types.Complex):
            return lambda a, b, careful: complex(a.real / b, a.imag / b)
        if isinstance(a, (types.Float, types.Integer)):
            return lambda a, b, careful: float(a) / b
    return None


def point_loop(name: str) -> Callable:
    """The compiled point loop of the kernel ``name`` (compiled once per process, cached on disk).

    Parameters
    ----------
    name : str
        A key of ``hapticsym.numeric._generated_kernels.KERNELS``.

    Returns
    -------
    callable
        ``loop(*arrays, out, careful) -> int``: 1-D arrays of one length in the kernel's argument
        order, ``out`` written with the values, ``careful`` as in :func:`_complex_quotient`;
        returns the number of non-finite values.

    Raises
    ------
    KeyError
        An unknown kernel.
    """
    got = _LOOPS.get(name)
    if got is None:
        fn = getattr(_gen, _gen.KERNELS[name]["loop"])
        got = _LOOPS[name] = numba.njit(cache=True, nogil=True, error_model="numpy")(fn)
    return got
