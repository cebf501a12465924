"""Rational functions at ``s = jw`` in real arithmetic: ``p(jw) = E(w^2) + j w O(w^2)``.

A real polynomial ``p(s) = sum c_k s^k`` splits into its even and odd parts; at ``s = jw``,
``p(jw) = E(w^2) + j w O(w^2)`` with ``E(x) = sum (-1)^m c_2m x^m`` and
``O(x) = sum (-1)^m c_(2m+1) x^m``, each evaluated by Horner's rule in ``x = w^2``.  A quotient
``N(jw)/D(jw)`` then needs four real Horner loops of half the degree and one complex division,
``(a + jb)/(c + jd) = ((ac + bd) + j(bc - ad))/(c^2 + d^2)`` (Smith's algorithm where ``c^2 + d^2``
would overflow or underflow): about a quarter of the work of complex Horner.  With numba this is one
compiled loop over blocks of points (:mod:`hapticsym.numeric._horner_numba`); without, the same
recurrences run on numpy chunks, and numpy's complex division (Smith's algorithm)
divides.

A point where ``D(jw)`` is exactly zero (a pole on the imaginary axis) gets ``inf``; the caller
warns and names the frequencies.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from hapticsym.numeric import _errors as _E
from hapticsym.numeric._backend import CHUNK, backend
from hapticsym.numeric._parallel import run_split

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


def _numba_evaluate(ne: np.ndarray, no: np.ndarray, de: np.ndarray, do: np.ndarray, w: np.ndarray,
                    out: np.ndarray) -> tuple[int, int, int]:
    """The compiled loops of :mod:`hapticsym.numeric._horner_numba` (importing it imports numba).

    The fused loop first (the coefficients padded with leading zeros to one length, as tuples); where
    it reports a point out of range, or the degree is above its limit, the careful blocked loop.
    """
    from hapticsym.numeric._horner_numba import FUSED_MAX, fused_loop, rational_loop

    size = max(ne.size, no.size, de.size, do.size)
    if size <= FUSED_MAX and w.size and out.flags.c_contiguous:
        padded = [(0.0,) * (size - c.size) + tuple(c.tolist()) for c in (ne, no, de, do)]
        if sum(run_split(lambda a, b: fused_loop(*padded, w[a:b], out[a:b]), w.size)) == 0:
            return 0, 0, 0
    counts = run_split(lambda a, b: rational_loop(ne, no, de, do, w[a:b], out[a:b]), w.size)
    return tuple(sum(c) for c in zip(*counts))


def _even_into(c: np.ndarray, x2: np.ndarray, acc: np.ndarray, dst: np.ndarray) -> None:
    """``dst = E(x2)`` by Horner's rule (``acc`` contiguous scratch; ``dst`` may be a strided view)."""
    if c.size == 1:
        dst.fill(c[0])
        return
    if c.size == 2:
        np.multiply(x2, c[0], out=acc)
    else:
        np.multiply(x2, c[0], out=acc)
        np.add(acc, c[1], out=acc)
        for ck in c[2:-1]:
            np.multiply(acc, x2, out=acc)
            np.add(acc, ck, out=acc)
        np.multiply(acc, x2, out=acc)
    np.add(acc, c[-1], out=dst)


def _odd_into(c: np.ndarray, x2: np.ndarray, w: np.ndarray, acc: np.ndarray, dst: np.ndarray) -> None:
    """``dst = w O(x2)`` by Horner's rule (``acc`` contiguous scratch; ``dst`` may be a strided view)."""
    if c.size == 1:
        np.multiply(w, c[0], out=dst)
        return
    np.multiply(x2, c[0], out=acc)
    np.add(acc, c[1], out=acc)
    for ck in c[2:]:
        np.multiply(acc, x2, out=acc)
        np.add(acc, ck, out=acc)
    np.multiply(acc, w, out=dst)


class _Scratch:
    """Work arrays of one chunk, allocated once per call."""

    def __init__(self, n: int) -> None:
        self.x2, self.acc = np.empty(n), np.empty(n)
        self.num, self.den = np.empty(n, dtype=np.complex128), np.empty(n, dtype=np.complex128)


def _numpy_chunk(ne, no, de, do, w: np.ndarray, out: np.ndarray, sc: _Scratch) -> tuple[int, int, int]:
    """One chunk: ``N(jw)`` and ``D(jw)`` by the real recurrences, then numpy's complex division.

    numpy divides complex numbers by Smith's algorithm (no overflow where ``|D|^2`` would leave the
    float range); a zero ``D`` gives a non-finite value, which the single summation pass finds.
    """
    m = w.size
    x2, acc = np.multiply(w, w, out=sc.x2[:m]), sc.acc[:m]
    num, den = sc.num[:m], sc.den[:m]
    _even_into(ne, x2, acc, num.real)
    _odd_into(no, x2, w, acc, num.imag)
    _even_into(de, x2, acc, den.real)
    _odd_into(do, x2, w, acc, den.imag)
    np.divide(num, den, out=out)
    if np.isfinite(np.add.reduce(out.view(np.float64))) and np.isfinite(np.add.reduce(w)):
        return 0, 0, 0
    badw = int(m - np.count_nonzero(np.isfinite(w)))
    pole = den == 0
    out[pole] = np.inf
    return int(pole.sum()), int(np.count_nonzero(np.isnan(out))), badw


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
        poles, nans, badw = _numba_evaluate(ne, no, de, do, w, out)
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
