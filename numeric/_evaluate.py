"""Evaluation of the generated kernels: validation, broadcasting, the compiled loop or the numpy chunks, diagnosis.

:func:`evaluate_kernel` is the one route from block values to a generated kernel's value, shared by the
structural kernels of :mod:`hapticsym.numeric.kernels` and :mod:`hapticsym.numeric.teleop_kernels`: the
arguments validated (:mod:`hapticsym.numeric.validation`; a real-valued array for a block of
:data:`PROPER_BLOCKS`, whose values are measured or computed frequency responses, is refused,
:func:`~hapticsym.numeric.validation.complex_response`, unless the kernel reads only its magnitude: the
``magnitude_args`` of ``KERNELS``, found by the generator), the compiled
point loop where the arrays are flat (:mod:`hapticsym.numeric._loops_numba`, on threads for large arrays,
:mod:`hapticsym.numeric._parallel`), a numba ufunc or the numpy chunks otherwise, and every non-finite
value diagnosed (a NaN or infinite input, a closed-loop pole: ``inf`` and a warning, an overflow).
"""

from __future__ import annotations

import contextlib
import warnings
from typing import TYPE_CHECKING

import numpy as np

from hapticsym.numeric import _errors as _E
from hapticsym.numeric import _generated_kernels as _gen
from hapticsym.numeric._backend import backend, chunked, flat_views, vectorized
from hapticsym.numeric._parallel import split_loop
from hapticsym.numeric.validation import as_array, at_index, broadcast_shape, check_out, complex_response, flat_index

if TYPE_CHECKING:  # pragma: no cover - names for the annotations only
    from numpy.typing import ArrayLike

__all__ = ["evaluate_kernel", "PROPER_BLOCKS"]

#: blocks that model hardware, environments or closed loops: they must be proper (the rational kernels), and
#: their values are frequency responses, so a real-valued array for one is refused (most often a magnitude
#: with the phase lost); controllers and gains (``C``, ``B``, ``A``, ...) may be real arrays (a batch of
#: gains).  The same set as the derivations' ``hapticsym.derivations.validation.PROPER_BLOCKS`` (a test
#: holds them equal: importing that module here would load sympy with ``hapticsym.numeric``).
PROPER_BLOCKS = frozenset({"P", "R_d", "H11", "H12", "H21", "H22", "P_m", "P_s", "P_e", "P_h", "T_m", "T_s"})


def _all_finite(out: np.ndarray) -> bool:
    """True if every value is finite: one summation pass (an overflowing sum falls back to isfinite)."""
    total = np.add.reduce(out.reshape(-1).view(np.float64)) if out.flags.c_contiguous else np.nan
    return bool(np.isfinite(total)) or bool(np.isfinite(out).all())


def evaluate_kernel(name: str, *values: ArrayLike, out: np.ndarray | None = None) -> np.ndarray:
    """Evaluate the generated kernel ``name`` on block values (validated, broadcast).

    Parameters
    ----------
    name : str
        A key of ``hapticsym.numeric._generated_kernels.KERNELS``.
    *values : array_like
        The arguments in the kernel's order (``KERNELS[name]["args"]``): complex block values, or
        real bounds for the arguments listed in ``KERNELS[name]["real_args"]``.
    out : numpy.ndarray, optional
        A C-contiguous array of the broadcast shape and the result's dtype to write into (reusing a
        buffer saves the allocation, about 10% at 10^6 points).

    Returns
    -------
    numpy.ndarray
        Complex (or real, for bounds) of the broadcast shape; a numpy scalar when every argument is
        a scalar.

    Raises
    ------
    InvalidValue
        An unknown kernel; empty, NaN or (where the result is no limit) infinite values.
    InvalidArgument
        The wrong number of arguments, values that are not numbers, a bad ``out`` buffer.
    ShapeMismatchError
        Shapes that do not broadcast.
    NumericalError
        An overflow in the evaluation.

    Warns
    -----
    PoleOnAxisWarning
        Where the closed loop's denominator vanishes (the value there is ``inf``).

    Examples
    --------
    >>> evaluate_kernel("sensitivity", -0.5, 1.0)
    np.complex128(2+0j)
    """
    meta = _gen.KERNELS.get(name)
    if meta is None:
        raise _E.InvalidValue(f"no generated kernel {name!r}; known: {sorted(_gen.KERNELS)}")
    names = meta["args"]
    if len(values) != len(names):
        raise _E.InvalidArgument(f"kernel {name!r} takes {len(names)} arguments {names}, got {len(values)}")
    real_args = meta["real_args"]
    # a device, environment or loop response must be complex, unless the kernel reads only its magnitude
    phase = set(names) & PROPER_BLOCKS - set(meta["magnitude_args"])
    arrays = [as_array(v, n, real=True) if n in real_args
              else as_array(complex_response(v, n) if n in phase else v, n) for v, n in zip(values, names)]
    shape = broadcast_shape(arrays, names)
    fn = getattr(_gen, name)
    dtype = np.float64 if meta["real_output"] else np.complex128
    if out is not None:
        check_out(out, shape, dtype)
    if out is not None and any(np.may_share_memory(out, a) for a in arrays):
        out[...] = evaluate_kernel(name, *arrays)   # out overlaps an input: the inputs stay for the diagnosis
        return out
    with np.errstate(all="ignore"):
        views = flat_views(arrays, shape) if backend() == "numba" else None
        if views is not None:
            return _looped(name, meta, arrays, names, views, shape, dtype, out)
        result = _broadcast_evaluation(name, meta, fn, arrays, shape, dtype, out)
    if result.shape != shape:  # an expression free of some argument
        result = np.array(np.broadcast_to(result, shape))
    if not _all_finite(result):
        result = _diagnose(name, meta, arrays, names, result, shape)
        if out is not None and result is not out:
            out[...] = result
            result = out
    return result[()] if result.ndim == 0 else result


def _broadcast_evaluation(name: str, meta: dict, fn, arrays: list, shape: tuple, dtype: type,
                          out: np.ndarray | None) -> np.ndarray:
    """The numba ufunc (broadcasting inputs), else the numpy chunks; into ``out`` when given."""
    names, real_args = meta["args"], meta["real_args"]
    if backend() == "numba":
        ufunc = vectorized(name, fn, len(names), tuple(i for i, n in enumerate(names) if n in real_args),
                           meta["real_output"])
        with contextlib.suppress(ZeroDivisionError):  # numba's complex division raises: the numpy path diagnoses
            return ufunc(*arrays, out=out) if out is not None else np.asarray(ufunc(*arrays), dtype=dtype)
    result = chunked(fn, arrays, shape, dtype)
    if out is None:
        return result
    out[...] = result
    return out


def _looped(name: str, meta: dict, arrays: list, names: tuple, views: list, shape: tuple, dtype: type,
            out: np.ndarray | None) -> np.ndarray:
    """The compiled point loop: the fast pass, the careful one where it found non-finite values, the diagnosis."""
    from hapticsym.numeric._loops_numba import point_loop

    result = np.empty(shape, dtype=dtype) if out is None else out
    flat = result.reshape(-1)
    if split_loop(point_loop(name), views, flat, False) and split_loop(point_loop(name), views, flat, True):
        result = _diagnose(name, meta, arrays, names, result, shape)
    return result[()] if result.ndim == 0 else result


def _diagnose(name: str, meta: dict, arrays: list, names: tuple, out: np.ndarray, shape: tuple) -> np.ndarray:
    """Non-finite results: a NaN or infinite input, a closed-loop pole (inf + warning), or an overflow."""
    bad = ~np.isfinite(out)
    for a, n in zip(arrays, names):
        b = np.broadcast_to(a, shape)
        nan = np.isnan(b) & bad
        if nan.any():
            raise _E.InvalidValue(f"{name}: {n} is NaN{at_index(int(np.flatnonzero(nan)[0]), shape)}")
    for a, n in zip(arrays, names):
        b = np.broadcast_to(a, shape)
        inf = np.isinf(b) & bad
        if inf.any():
            at = at_index(int(np.flatnonzero(inf)[0]), shape)
            raise _E.InvalidValue(f"{name}: {n} is infinite{at} (a pole of that block on the jw axis); "
                               "the kernel needs finite block values there -- evaluate the closed loop from "
                               "rational blocks with hapticsym.numeric.rational_kernel, which cancels exactly")
    den_name = meta["den"]
    pole = np.zeros(shape, dtype=bool)
    if den_name is not None:
        with np.errstate(all="ignore"):
            den = np.broadcast_to(getattr(_gen, den_name)(*arrays), shape)
        pole = bad & (den == 0)
    if pole.any():
        idx = [flat_index(int(k), shape) for k in np.flatnonzero(pole)[:5]]
        more = "" if pole.sum() <= 5 else f" and {int(pole.sum()) - 5} more"
        warnings.warn(f"{name} {meta['label']}: the closed-loop denominator vanishes at index {idx}{more}: "
                      "a pole on the jw axis; the value there is inf", _E.PoleOnAxisWarning, stacklevel=4)
        out[pole] = np.inf
    rest = bad & ~pole
    if rest.any():
        k = int(np.flatnonzero(rest)[0])
        vals = ", ".join(f"{n} = {np.broadcast_to(a, shape).ravel()[k]!r}" for a, n in zip(arrays, names))
        raise _E.NumericalError(f"{name} {meta['label']}: the evaluation overflowed{at_index(k, shape)} ({vals})")
    return out
