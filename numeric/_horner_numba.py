"""The compiled loop of :mod:`hapticsym.numeric._horner`: ``N(jw)/D(jw)`` in real arithmetic, with numba.

Imported only when the numba backend evaluates a rational function (importing it imports numba).

Two loops.  :func:`fused_loop`, the fast one, takes the four coefficient sequences as tuples of one
common length ``L`` (padded with leading zeros, which Horner's rule carries exactly), so numba compiles
one loop per ``L`` with a constant trip count: the Horner steps unroll, each point is evaluated in
registers in one pass and the compiler vectorizes the loop over the points (SIMD), reading ``w`` and
writing ``out`` once -- about 1.6 ns per point at 10^6 points, near the cost of writing the result.
It only counts the points whose ``|D|^2`` leaves the float range (or is NaN); where there are any,
the caller redoes the call with :func:`rational_loop`, the careful one.

:func:`rational_loop` runs over blocks of :data:`BLOCK` points: the four Horner recurrences of
``p(jw) = E(w^2) + j w O(w^2)`` (:func:`_horner_block`) go coefficient by coefficient over a block
held in L1, so the compiler vectorizes them (SIMD, about 1.4x faster than one point at a time); the
quotient ``(a + jb)/(c + jd) = ((ac + bd) + j(bc - ad))/(c^2 + d^2)`` is vectorized too
(:func:`_fast_quotient`), and only the points where ``c^2 + d^2`` leaves the float range are redone
(:func:`_careful_quotient`: Smith's algorithm, or ``inf`` at an exact pole).  The helpers are
inlined into the loop by numba (``inline="always"``), so the compiled code is one loop nest.

Both release the GIL (``nogil=True``): :mod:`hapticsym.numeric._parallel` runs them on ranges of a
large array from several threads.
"""

from __future__ import annotations

import numba
import numpy as np

__all__ = ["BLOCK", "FUSED_MAX", "fused_loop", "rational_loop"]

#: points per block of the compiled loop
BLOCK = 256

#: longest coefficient tuple (``L``, degree up to ``4 L - 1``) the fused loop is compiled for
FUSED_MAX = 8

_inline = numba.njit(inline="always", error_model="numpy")


@_inline
def _squares(w: np.ndarray, s0: int, m: int, x2: np.ndarray) -> int:  # pragma: no cover - compiled
    """``x2[j] = w[s0 + j]**2`` for the block; returns the count of non-finite frequencies in it."""
    badw = 0
    for j in range(m):
        x = w[s0 + j]
        badw += not (abs(x) < np.inf)
        x2[j] = x * x
    return badw


@_inline
def _horner_block(coeffs: np.ndarray, x2: np.ndarray, acc: np.ndarray, m: int) -> None:  # pragma: no cover
    """``acc[j] = sum coeffs[k] x2[j]**(n - k)`` by Horner's rule, coefficient by coefficient over the block."""
    c0 = coeffs[0]
    for j in range(m):
        acc[j] = c0
    for k in range(1, coeffs.size):
        ck = coeffs[k]
        for j in range(m):
            acc[j] = acc[j] * x2[j] + ck


@_inline
def _fast_quotient(a: np.ndarray, b: np.ndarray, c: np.ndarray, d: np.ndarray, w: np.ndarray, s0: int, m: int,
                   out: np.ndarray) -> int:  # pragma: no cover - compiled
    """``out = (a + j w b)/(c + j w d)`` for the block (``b``, ``d`` scaled by ``w`` in place).

    Returns the count of points where ``|D|^2`` is out of range (they are redone by
    :func:`_careful_quotient`).
    """
    nbad = 0
    for j in range(m):
        x = w[s0 + j]
        bj = b[j] * x
        dj = d[j] * x
        b[j] = bj
        d[j] = dj
        q = c[j] * c[j] + dj * dj
        inv = 1.0 / q
        out[s0 + j] = complex((a[j] * c[j] + bj * dj) * inv, (bj * c[j] - a[j] * dj) * inv)
        nbad += not (1e-300 < q < 1e300)
    return nbad


@_inline
def _careful_quotient(a: np.ndarray, b: np.ndarray, c: np.ndarray, d: np.ndarray, s0: int, m: int,
                      out: np.ndarray) -> tuple[int, int]:  # pragma: no cover - compiled
    """Redo the points whose ``|D|^2`` is out of range: ``inf`` at ``D = 0``, else Smith's algorithm.

    Returns ``(poles, nans)``: the exact poles, and the points still NaN (numerator and
    denominator both overflowed).
    """
    poles = 0
    nans = 0
    for j in range(m):
        aj, bj, cj, dj = a[j], b[j], c[j], d[j]
        q = cj * cj + dj * dj
        if 1e-300 < q < 1e300:
            continue
        if cj == 0.0 and dj == 0.0:
            out[s0 + j] = complex(np.inf, 0.0)
            poles += 1
        elif abs(cj) >= abs(dj):
            r = dj / cj
            t = 1.0 / (cj + dj * r)
            out[s0 + j] = complex((aj + bj * r) * t, (bj - aj * r) * t)
        else:
            r = cj / dj
            t = 1.0 / (cj * r + dj)
            out[s0 + j] = complex((aj * r + bj) * t, (bj * r - aj) * t)
        v = out[s0 + j]
        nans += v.real != v.real or v.imag != v.imag
    return poles, nans


@numba.njit(cache=True, nogil=True, error_model="numpy")
def rational_loop(ne: np.ndarray, no: np.ndarray, de: np.ndarray, do: np.ndarray, w: np.ndarray,
                  out: np.ndarray) -> tuple[int, int, int]:  # pragma: no cover - compiled; tested via both backends
    """``out = N(jw)/D(jw)`` from the even and odd parts of ``N`` and ``D`` (:func:`~._horner.split_even_odd`).

    Parameters
    ----------
    ne : numpy.ndarray
        Coefficients of ``E`` of the numerator, highest power of ``w^2`` first.
    no : numpy.ndarray
        Coefficients of ``O`` of the numerator.
    de : numpy.ndarray
        Coefficients of ``E`` of the denominator.
    do : numpy.ndarray
        Coefficients of ``O`` of the denominator.
    w : numpy.ndarray
        1-D float64 frequencies (rad/s).
    out : numpy.ndarray
        1-D complex128 array like ``w``, written.

    Returns
    -------
    (int, int, int)
        The number of exact poles (value ``inf``), of NaN results (an overflow), and of non-finite
        frequencies; the caller raises or warns.
    """
    a = np.empty(BLOCK)
    b = np.empty(BLOCK)
    c = np.empty(BLOCK)
    d = np.empty(BLOCK)
    x2 = np.empty(BLOCK)
    poles = 0
    nans = 0
    badw = 0
    for s0 in range(0, w.size, BLOCK):
        m = min(BLOCK, w.size - s0)
        badw += _squares(w, s0, m, x2)
        _horner_block(ne, x2, a, m)
        _horner_block(no, x2, b, m)
        _horner_block(de, x2, c, m)
        _horner_block(do, x2, d, m)
        if _fast_quotient(a, b, c, d, w, s0, m, out):
            p, n = _careful_quotient(a, b, c, d, s0, m, out)
            poles += p
            nans += n
    return poles, nans, badw


@numba.njit(cache=True, nogil=True, error_model="numpy")
def fused_loop(ne: tuple, no: tuple, de: tuple, do: tuple, w: np.ndarray,
               out: np.ndarray) -> int:  # pragma: no cover - compiled; tested via both backends
    """``out = N(jw)/D(jw)`` in one vectorized pass; the coefficient tuples have one common length.

    Parameters
    ----------
    ne : tuple of float
        ``E`` of the numerator, highest power of ``w^2`` first, padded with leading zeros.
    no : tuple of float
        ``O`` of the numerator, padded likewise.
    de : tuple of float
        ``E`` of the denominator, padded likewise.
    do : tuple of float
        ``O`` of the denominator, padded likewise.
    w : numpy.ndarray
        1-D float64 frequencies (rad/s).
    out : numpy.ndarray
        1-D C-contiguous complex128 array like ``w``, written.

    Returns
    -------
    int
        The number of points where ``|D(jw)|^2`` is NaN or outside ``(1e-300, 1e300)`` (a pole, an
        overflow or underflow, a non-finite frequency); when it is not zero the values are not
        trusted and the caller evaluates again with :func:`rational_loop`.
    """
    of = out.view(np.float64)
    nbad = 0
    for i in range(w.size):
        x = w[i]
        x2 = x * x
        a = ne[0]
        b = no[0]
        c = de[0]
        d = do[0]
        for k in range(1, len(ne)):
            a = a * x2 + ne[k]
            b = b * x2 + no[k]
            c = c * x2 + de[k]
            d = d * x2 + do[k]
        b *= x
        d *= x
        q = c * c + d * d
        inv = 1.0 / q
        of[2 * i] = (a * c + b * d) * inv
        of[2 * i + 1] = (b * c - a * d) * inv
        nbad += np.int64(q < 1e-300) | np.int64(q > 1e300) | np.int64(q != q)
    return nbad
