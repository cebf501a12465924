"""Rational functions at ``s = jw`` in real arithmetic: ``p(jw) = E(w^2) + j w O(w^2)``.

A real polynomial ``p(s) = sum c_k s^k`` splits into its even and odd parts; at ``s = jw``,
``p(jw) = E(w^2) + j w O(w^2)`` with ``E(x) = sum (-1)^m c_2m x^m`` and
``O(x) = sum (-1)^m c_(2m+1) x^m``, each evaluated by Horner's rule in ``x = w^2``.  A quotient
``N(jw)/D(jw)`` then needs four real Horner loops of half the degree and one complex division
(Smith's algorithm, no overflow of ``|D|^2``): about a quarter of the work of complex Horner.
With numba this is one compiled loop; without, the same recurrences run on numpy chunks.

A point where ``D(jw)`` is exactly zero (a pole on the imaginary axis) gets ``inf``; the caller
warns and names the frequencies.
"""

from __future__ import annotations

import numpy as np

from ._backend import CHUNK, backend

__all__ = ["split_even_odd", "evaluate_rational", "descending"]


def descending(coeffs: object) -> np.ndarray:
    """Coefficients (highest power first) as a float array without leading zeros (``[0.]`` for zero)."""
    c = np.atleast_1d(np.asarray(coeffs, dtype=np.float64))
    nz = np.flatnonzero(c)
    return c[nz[0]:] if nz.size else np.zeros(1)


def split_even_odd(coeffs_desc: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``(E, O)`` coefficients, highest power of ``x = w^2`` first, of ``p(jw) = E(w^2) + j w O(w^2)``."""
    asc = np.asarray(coeffs_desc, dtype=np.float64)[::-1]
    even, odd = asc[0::2].copy(), asc[1::2].copy()
    even[1::2] *= -1
    odd[1::2] *= -1
    return (even[::-1].copy() if even.size else np.zeros(1)), (odd[::-1].copy() if odd.size else np.zeros(1))


_JIT: dict = {}


def _numba_loop():
    got = _JIT.get("loop")
    if got is None:
        import numba

        @numba.njit(cache=True, fastmath=False)
        def loop(ne, no, de, do, w, out):  # pragma: no cover - compiled; tested through both backends
            poles = 0
            for i in range(w.size):
                x = w[i]
                x2 = x * x
                a = ne[0]
                for k in range(1, ne.size):
                    a = a * x2 + ne[k]
                b = no[0]
                for k in range(1, no.size):
                    b = b * x2 + no[k]
                b *= x
                c = de[0]
                for k in range(1, de.size):
                    c = c * x2 + de[k]
                d = do[0]
                for k in range(1, do.size):
                    d = d * x2 + do[k]
                d *= x
                if c == 0.0 and d == 0.0:
                    out[i] = complex(np.inf, 0.0)
                    poles += 1
                elif abs(c) >= abs(d):
                    r = d / c
                    t = 1.0 / (c + d * r)
                    out[i] = complex((a + b * r) * t, (b - a * r) * t)
                else:
                    r = c / d
                    t = 1.0 / (c * r + d)
                    out[i] = complex((a * r + b) * t, (b * r - a) * t)
            return poles

        got = _JIT["loop"] = loop
    return got


def _horner(c: np.ndarray, x: np.ndarray) -> np.ndarray:
    acc = np.full(x.shape, c[0])
    for ck in c[1:]:
        acc *= x
        acc += ck
    return acc


def _numpy_chunk(ne, no, de, do, w: np.ndarray, out: np.ndarray) -> int:
    x2 = w * w
    a, b = _horner(ne, x2), _horner(no, x2) * w
    c, d = _horner(de, x2), _horner(do, x2) * w
    pole = (c == 0) & (d == 0)
    with np.errstate(all="ignore"):
        out[:] = (a + 1j * b) / (c + 1j * d)
    if pole.any():
        out[pole] = np.inf
    return int(pole.sum())


def evaluate_rational(num_split: tuple, den_split: tuple, w: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``N(jw)/D(jw)`` for real frequencies ``w`` (1-D float array) from :func:`split_even_odd` parts.

    Returns the values and a boolean mask of the points where ``D(jw) = 0`` (value ``inf``).
    """
    ne, no = num_split
    de, do = den_split
    out = np.empty(w.shape, dtype=np.complex128)
    if backend() == "numba":
        poles = _numba_loop()(ne, no, de, do, w, out)
    else:
        poles = 0
        for i in range(0, w.size, CHUNK):
            poles += _numpy_chunk(ne, no, de, do, w[i:i + CHUNK], out[i:i + CHUNK])
    mask = np.isinf(out) if poles else np.zeros(w.shape, dtype=bool)
    return out, mask
