"""Rational functions at ``s = jw`` in real arithmetic: ``p(jw) = E(w^2) + j w O(w^2)``.

A real polynomial ``p(s) = sum c_k s^k`` splits into its even and odd parts; at ``s = jw``,
``p(jw) = E(w^2) + j w O(w^2)`` with ``E(x) = sum (-1)^m c_2m x^m`` and
``O(x) = sum (-1)^m c_(2m+1) x^m``, each evaluated by Horner's rule in ``x = w^2``.  A quotient
``N(jw)/D(jw)`` then needs four real Horner loops of half the degree and one complex division,
``(a + jb)/(c + jd) = ((ac + bd) + j(bc - ad))/(c^2 + d^2)`` (Smith's algorithm where ``c^2 + d^2``
would overflow or underflow): about a quarter of the work of complex Horner.  With numba this is one
compiled loop over blocks of points (:mod:`hapticsym.numeric._horner_numba`); without, the same
recurrences run on numpy chunks.

A point where ``D(jw)`` is exactly zero (a pole on the imaginary axis) gets ``inf``; the caller
warns and names the frequencies.
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING

import numpy as np

from hapticsym.numeric import _errors as _E
from hapticsym.numeric._backend import CHUNK, backend

if TYPE_CHECKING:  # pragma: no cover - names for the annotations only
    from numpy.typing import ArrayLike

__all__ = ["split_even_odd", "evaluate_rational", "descending"]


def descending(coeffs: ArrayLike) -> np.ndarray:
    """Coefficients (highest power first) as a float array without leading zeros (``[0.]`` for zero).

    Parameters
    ----------
    coeffs : array_like, real
        A number or a sequence of coefficients, highest power first.

    Returns
    -------
    numpy.ndarray
        float64, 1-D, not empty.

    Examples
    --------
    >>> descending([0, 0, 1, 2]), descending(0)
    (array([1., 2.]), array([0.]))
    """
    c = np.atleast_1d(np.asarray(coeffs, dtype=np.float64))
    nz = np.flatnonzero(c)
    return c[nz[0]:] if nz.size else np.zeros(1)


def split_even_odd(coeffs_desc: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``(E, O)`` coefficients, highest power of ``x = w^2`` first, of ``p(jw) = E(w^2) + j w O(w^2)``.

    Parameters
    ----------
    coeffs_desc : numpy.ndarray
        Real coefficients of ``p(s)``, highest power first.

    Returns
    -------
    (numpy.ndarray, numpy.ndarray)
        ``E`` and ``O`` (each ``[0.]`` when empty).

    Examples
    --------
    >>> split_even_odd(np.array([1.0, 2.0, 3.0]))     # s^2 + 2 s + 3 at jw: (3 - w^2) + j w 2
    (array([-1.,  3.]), array([2.]))
    """
    asc = np.asarray(coeffs_desc, dtype=np.float64)[::-1]
    even, odd = asc[0::2].copy(), asc[1::2].copy()
    even[1::2] *= -1
    odd[1::2] *= -1
    return (even[::-1].copy() if even.size else np.zeros(1)), (odd[::-1].copy() if odd.size else np.zeros(1))


def _numba_loop() -> Callable:
    """The compiled loop (:func:`hapticsym.numeric._horner_numba.rational_loop`; importing it imports numba)."""
    from hapticsym.numeric._horner_numba import rational_loop

    return rational_loop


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

    The finiteness of ``w`` is checked inside the same pass.

    Parameters
    ----------
    num_split : (numpy.ndarray, numpy.ndarray)
        ``(E, O)`` of the numerator.
    den_split : (numpy.ndarray, numpy.ndarray)
        ``(E, O)`` of the denominator.
    w : numpy.ndarray
        1-D float64 frequencies in rad/s.
    out : numpy.ndarray, optional
        A contiguous complex128 array like ``w`` to write into.

    Returns
    -------
    (numpy.ndarray, numpy.ndarray or None)
        The values (``out`` when given), and a boolean mask of the points where ``D(jw) = 0``
        (value ``inf``), or None when there is none.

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
