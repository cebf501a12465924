"""Rational functions at ``s = jw`` in real arithmetic: ``p(jw) = E(w^2) + j w O(w^2)``.

A real polynomial ``p(s) = sum c_k s^k`` splits into its even and odd parts; at ``s = jw``,
``p(jw) = E(w^2) + j w O(w^2)`` with ``E(x) = sum (-1)^m c_2m x^m`` and
``O(x) = sum (-1)^m c_(2m+1) x^m``, each evaluated by Horner's rule in ``x = w^2``.  A quotient
``N(jw)/D(jw)`` then needs four real Horner loops of half the degree and one complex division,
``(a + jb)/(c + jd) = ((ac + bd) + j(bc - ad))/(c^2 + d^2)`` (Smith's algorithm where ``c^2 + d^2``
would overflow or underflow): about a quarter of the work of complex Horner.  With numba this is one
compiled loop over blocks of points; without, the same recurrences run on numpy chunks.

A point where ``D(jw)`` is exactly zero (a pole on the imaginary axis) gets ``inf``; the caller
warns and names the frequencies.
"""

from __future__ import annotations

import numpy as np

from hapticsym.numeric import _errors as _E
from hapticsym.numeric._backend import CHUNK, backend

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

#: points per block of the compiled loop: the four Horner recurrences run over a block held in L1,
#: coefficient by coefficient, so the compiler vectorizes them (SIMD) -- about 1.4x faster than
#: one point at a time
BLOCK = 256


def _numba_loop():
    got = _JIT.get("loop")
    if got is None:
        import numba

        @numba.njit(cache=True, error_model="numpy")
        def loop(ne, no, de, do, w, out):  # pragma: no cover - compiled; tested through both backends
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
                for j in range(m):
                    x = w[s0 + j]
                    badw += not (abs(x) < np.inf)
                    x2[j] = x * x
                    a[j] = ne[0]
                    b[j] = no[0]
                    c[j] = de[0]
                    d[j] = do[0]
                for k in range(1, ne.size):
                    ck = ne[k]
                    for j in range(m):
                        a[j] = a[j] * x2[j] + ck
                for k in range(1, no.size):
                    ck = no[k]
                    for j in range(m):
                        b[j] = b[j] * x2[j] + ck
                for k in range(1, de.size):
                    ck = de[k]
                    for j in range(m):
                        c[j] = c[j] * x2[j] + ck
                for k in range(1, do.size):
                    ck = do[k]
                    for j in range(m):
                        d[j] = d[j] * x2[j] + ck
                nbad = 0
                for j in range(m):  # the fast quotient, vectorized; points out of range are redone below
                    x = w[s0 + j]
                    bj = b[j] * x
                    dj = d[j] * x
                    b[j] = bj
                    d[j] = dj
                    q = c[j] * c[j] + dj * dj
                    inv = 1.0 / q
                    out[s0 + j] = complex((a[j] * c[j] + bj * dj) * inv, (bj * c[j] - a[j] * dj) * inv)
                    nbad += not (1e-300 < q < 1e300)
                if nbad:
                    for j in range(m):
                        aj, bj, cj, dj = a[j], b[j], c[j], d[j]
                        q = cj * cj + dj * dj
                        if 1e-300 < q < 1e300:
                            continue
                        if cj == 0.0 and dj == 0.0:
                            out[s0 + j] = complex(np.inf, 0.0)
                            poles += 1
                        elif abs(cj) >= abs(dj):  # |D|^2 out of range: Smith's algorithm
                            r = dj / cj
                            t = 1.0 / (cj + dj * r)
                            out[s0 + j] = complex((aj + bj * r) * t, (bj - aj * r) * t)
                        else:
                            r = cj / dj
                            t = 1.0 / (cj * r + dj)
                            out[s0 + j] = complex((aj * r + bj) * t, (bj * r - aj) * t)
                        v = out[s0 + j]
                        nans += v.real != v.real or v.imag != v.imag
            return poles, nans, badw

        got = _JIT["loop"] = loop
    return got


def _horner(c: np.ndarray, x: np.ndarray, acc: np.ndarray) -> np.ndarray:
    acc.fill(c[0])
    for ck in c[1:]:
        np.multiply(acc, x, out=acc)
        np.add(acc, ck, out=acc)
    return acc


class _Scratch:
    """Work arrays of one chunk, allocated once per call."""

    def __init__(self, n: int) -> None:
        self.a, self.b, self.c, self.d, self.x2, self.q, self.t = (np.empty(n) for _ in range(7))


def _numpy_chunk(ne, no, de, do, w: np.ndarray, out: np.ndarray, sc: _Scratch) -> tuple[int, int, int]:
    m = w.size
    badw = int(m - np.count_nonzero(np.isfinite(w)))
    x2 = np.multiply(w, w, out=sc.x2[:m])
    a = _horner(ne, x2, sc.a[:m])
    b = np.multiply(_horner(no, x2, sc.b[:m]), w, out=sc.b[:m])
    c = _horner(de, x2, sc.c[:m])
    d = np.multiply(_horner(do, x2, sc.d[:m]), w, out=sc.d[:m])
    q, t = sc.q[:m], sc.t[:m]
    np.multiply(c, c, out=q)
    np.add(q, np.multiply(d, d, out=t), out=q)
    re, im = out.real, out.imag
    np.multiply(a, c, out=t)
    np.add(np.multiply(b, d, out=re), t, out=re)
    np.divide(re, q, out=re)
    np.multiply(b, c, out=t)
    np.subtract(t, np.multiply(a, d, out=im), out=im)
    np.divide(im, q, out=im)
    bad = ~((q > 1e-300) & (q < 1e300))
    if not bad.any():
        return 0, 0, badw
    pole = bad & (c == 0) & (d == 0)
    rest = bad & ~pole
    if rest.any():  # |D|^2 out of range: numpy's complex division (Smith's algorithm)
        out[rest] = (a[rest] + 1j * b[rest]) / (c[rest] + 1j * d[rest])
    out[pole] = np.inf
    return int(pole.sum()), int(np.isnan(out[rest]).sum()), badw


def evaluate_rational(num_split: tuple, den_split: tuple, w: np.ndarray,
                      out: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """``N(jw)/D(jw)`` for real frequencies ``w`` (1-D float array) from :func:`split_even_odd` parts.

    Returns the values (in ``out`` when given, a contiguous complex128 array like ``w``) and a
    boolean mask of the points where ``D(jw) = 0`` (value ``inf``), or None when there is none.
    The finiteness of ``w`` is checked inside the same pass.

    Raises
    ------
    InvalidValue
        A NaN or infinite frequency.
    NumericalError
        Where numerator and denominator both overflow (a frequency too high for the degree).
    """
    ne, no = num_split
    de, do = den_split
    if out is None:
        out = np.empty(w.shape, dtype=np.complex128)
    if backend() == "numba":
        poles, nans, badw = _numba_loop()(ne, no, de, do, w, out)
    else:
        poles = nans = badw = 0
        scratch = _Scratch(min(CHUNK, w.size))
        with np.errstate(all="ignore"):
            for i in range(0, w.size, CHUNK):
                p, n, b = _numpy_chunk(ne, no, de, do, w[i:i + CHUNK], out[i:i + CHUNK], scratch)
                poles += p
                nans += n
                badw += b
    if badw:
        i = int(np.flatnonzero(~np.isfinite(w))[0])
        raise _E.InvalidValue(f"w[{i}] = {float(w[i])!r}: frequencies must be finite")
    if nans:
        i = int(np.flatnonzero(np.isnan(out))[0])
        raise _E.NumericalError(f"the rational function overflowed at w = {float(w[i])!r} rad/s: numerator "
                                "and denominator both exceed the float range there")
    return out, (np.isinf(out) if poles else None)
