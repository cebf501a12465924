"""Frequency responses of any supported system at ``s = jw``: the inputs of the structural kernels.

:func:`freqresp` evaluates

* a sympy expression in ``s`` (a rational function; made exact first, as everywhere in hapticsym),
* a python-control ``TransferFunction``, ``StateSpace`` or ``FrequencyResponseData`` (SISO,
  continuous time; FRD data at the requested frequencies, which must be on its grid),
* a ``(num, den)`` pair of coefficient sequences, highest power first (numpy/python-control order),
* a number (a constant gain),
* a callable ``f(s)`` evaluated on the array ``s = 1j*w``.

Rational systems are evaluated in real arithmetic, ``p(jw) = E(w^2) + j w O(w^2)``
(:mod:`hapticsym.numeric._horner`).  Frequencies are rad/s.  At a pole on the imaginary axis the
value is ``inf`` and a :class:`~hapticsym.derivations.errors.PoleOnAxisWarning` names the
frequencies; every other failure raises the package's own errors.
"""

from __future__ import annotations

import numbers
import warnings
from collections.abc import Callable

import numpy as np

from hapticsym.numeric import _errors as _E
from hapticsym.numeric._backend import CHUNK
from hapticsym.numeric._horner import descending, evaluate_rational, split_even_odd

__all__ = ["freqresp", "as_frequencies", "rational_coefficients", "is_rational_system"]


def as_frequencies(w: object, allow_negative: bool = True, one_dimensional: bool = False,
                   name: str = "w", check_finite: bool = True) -> np.ndarray:
    """Validate frequencies (rad/s) as a float array: finite, real, not empty.

    Parameters
    ----------
    w : array_like
    allow_negative : bool
        Negative frequencies are meaningful for ``G(jw)`` (``G(-jw)`` is the conjugate), not for
        Bode plots or FRD data.
    one_dimensional : bool
        Require a 1-D array of strictly increasing frequencies (FRD output).
    name : str
        Used in messages.
    check_finite : bool
        Check for NaN and infinite values here (the rational loops check inside their own pass).

    Returns
    -------
    numpy.ndarray

    Raises
    ------
    InvalidArgument
        Non-numeric or complex frequencies.
    InvalidValue
        Empty, NaN, infinite, negative (where not allowed), not 1-D or not increasing.

    Examples
    --------
    >>> as_frequencies([1, 10])
    array([ 1., 10.])
    """
    if isinstance(w, (str, bytes)) or w is None:
        raise _E.InvalidArgument(f"{name} = {w!r} is not an array of frequencies")
    try:
        a = np.asarray(w)
    except (TypeError, ValueError) as exc:
        raise _E.InvalidArgument(f"{name} cannot be read as an array of frequencies: {exc}") from None
    if a.dtype.kind == "c":
        raise _E.InvalidArgument(f"{name} must be real frequencies in rad/s, got complex values (pass w, not 1j*w)")
    if a.dtype.kind not in "iuf":
        raise _E.InvalidArgument(f"{name} has dtype {a.dtype}; expected real frequencies in rad/s")
    a = a.astype(np.float64, copy=False)
    if a.size == 0:
        raise _E.InvalidValue(f"{name} is empty; expected at least one frequency")
    if (check_finite or one_dimensional or not allow_negative) and not np.isfinite(a).all():
        i = int(np.flatnonzero(~np.isfinite(a))[0])
        raise _E.InvalidValue(f"{name}[{i}] = {float(a.ravel()[i])!r}: frequencies must be finite")
    if not allow_negative and (a < 0).any():
        i = int(np.flatnonzero(a < 0)[0])
        raise _E.InvalidValue(f"{name}[{i}] = {float(a.ravel()[i])!r}: negative frequencies are not meaningful here")
    if one_dimensional:
        if a.ndim != 1:
            raise _E.InvalidValue(f"{name} must be a 1-D array of frequencies, got shape {a.shape}")
        if a.size > 1 and not (np.diff(a) > 0).all():
            i = int(np.flatnonzero(np.diff(a) <= 0)[0])
            raise _E.InvalidValue(f"{name} must be strictly increasing: {name}[{i}] = {float(a[i])!r}, "
                                  f"{name}[{i + 1}] = {float(a[i + 1])!r}")
    return a


def _module(x: object) -> str:
    return type(x).__module__.split(".")[0]


def _is_control(x: object, kind: str) -> bool:
    return _module(x) == "control" and any(c.__name__ == kind for c in type(x).__mro__)


def is_rational_system(x: object) -> bool:
    """True for the systems :func:`rational_coefficients` reads (not FRD data or callables)."""
    if isinstance(x, (numbers.Number, np.number)) and not isinstance(x, bool):
        return True
    if _module(x) == "sympy":
        return True
    if _is_control(x, "TransferFunction") or _is_control(x, "StateSpace"):
        return True
    return isinstance(x, tuple) and len(x) == 2


def _siso(sys: object, what: str) -> None:
    if getattr(sys, "ninputs", 1) != 1 or getattr(sys, "noutputs", 1) != 1:
        raise _E.InvalidArgument(f"{what}: expected a SISO system, got {sys.noutputs} outputs x {sys.ninputs} inputs")
    if getattr(sys, "dt", 0) not in (0, None):
        raise _E.InvalidArgument(f"{what}: expected a continuous-time system, got dt = {sys.dt}")


def _pair(x: tuple, name: str) -> tuple[np.ndarray, np.ndarray]:
    try:
        num = np.asarray(x[0])
        den = np.asarray(x[1])
    except (TypeError, ValueError) as exc:
        raise _E.InvalidArgument(f"{name}: (num, den) must be coefficient sequences: {exc}") from None
    for part, label in ((num, "num"), (den, "den")):
        if part.dtype.kind not in "iuf" or part.ndim > 1:
            raise _E.InvalidArgument(f"{name}: {label} must be a 1-D sequence of real coefficients, got {part!r}")
        if not np.isfinite(part.astype(float)).all():
            raise _E.InvalidValue(f"{name}: {label} has non-finite coefficients {part!r}")
    if not np.any(den):
        raise _E.InvalidValue(f"{name}: the denominator {den!r} is zero")
    return descending(num), descending(den)


def rational_coefficients(sys: object, name: str = "system", proper: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """``(num, den)`` float coefficients (highest power first) of a rational system.

    Parameters
    ----------
    sys : number, sympy expression in s, TransferFunction, StateSpace or (num, den)
    name : str
        Used in messages.
    proper : bool
        Require ``deg num <= deg den``.

    Returns
    -------
    (numpy.ndarray, numpy.ndarray)

    Raises
    ------
    InvalidArgument
        Not a rational system (FRD data, callables, arrays), MIMO, discrete time.
    ImproperTransferFunctionError
        ``proper`` and the system is improper.

    Examples
    --------
    >>> rational_coefficients((1, [1, 2]))
    (array([1.]), array([1., 2.]))
    """
    if isinstance(sys, bool) or sys is None:
        raise _E.InvalidArgument(f"{name} = {sys!r} is not a system")
    if isinstance(sys, (numbers.Number, np.number)):
        c = complex(sys)
        if c.imag != 0 or not np.isfinite(c.real):
            raise _E.InvalidValue(f"{name} = {sys!r}: a constant gain must be real and finite")
        num, den = np.array([c.real]), np.array([1.0])
    elif _module(sys) == "sympy":
        num, den = _sympy_coefficients(sys, name)
    elif _is_control(sys, "TransferFunction"):
        _siso(sys, name)
        num, den = _pair((np.asarray(sys.num[0][0], dtype=float), np.asarray(sys.den[0][0], dtype=float)), name)
    elif _is_control(sys, "StateSpace"):
        _siso(sys, name)
        from scipy.signal import ss2tf

        n, d = ss2tf(np.asarray(sys.A, float), np.asarray(sys.B, float), np.asarray(sys.C, float),
                     np.asarray(sys.D, float))
        num, den = _pair((n[0], d), name)
    elif isinstance(sys, tuple) and len(sys) == 2:
        num, den = _pair(sys, name)
    else:
        raise _E.InvalidArgument(f"{name}: {type(sys).__name__} is not a rational system (expected a sympy "
                                 "expression in s, a TransferFunction, StateSpace, (num, den) or a number)")
    if proper and num.size > den.size:
        raise _E.ImproperTransferFunctionError(
            f"{name} is improper (numerator degree {num.size - 1} > denominator degree {den.size - 1}): "
            "a proper transfer function is required here")
    return num, den


def _sympy_coefficients(expr: object, name: str) -> tuple[np.ndarray, np.ndarray]:
    try:
        got = _SYMPY_CACHE.get(expr)
    except TypeError:  # unhashable
        got = None
    if got is None:
        got = _sympy_coefficients_uncached(expr, name)
        if len(_SYMPY_CACHE) < 256:
            _SYMPY_CACHE[expr] = got
    return got[0].copy(), got[1].copy()


#: sympy systems already converted (an exact conversion costs milliseconds; repeated calls reuse it)
_SYMPY_CACHE: dict = {}


def _sympy_coefficients_uncached(expr: object, name: str) -> tuple[np.ndarray, np.ndarray]:
    import sympy as sp

    from hapticsym.derivations.symbols import s
    from hapticsym.derivations.validation import as_transfer_function

    e = as_transfer_function(expr, name)
    n, d = sp.fraction(sp.cancel(sp.together(e)))
    num = [float(c) for c in sp.Poly(n, s).all_coeffs()]
    den = [float(c) for c in sp.Poly(d, s).all_coeffs()]
    return descending(num), descending(den)


def _warn_poles(name: str, w: np.ndarray, mask: np.ndarray, stacklevel: int = 3) -> None:
    freqs = ", ".join(f"{x:.6g}" for x in w[mask][:5])
    more = "" if mask.sum() <= 5 else f" and {int(mask.sum()) - 5} more"
    warnings.warn(f"{name} has a pole on the imaginary axis at w = {freqs}{more} rad/s: the response there is inf",
                  _E.PoleOnAxisWarning, stacklevel=stacklevel)


def freqresp(sys: object, w: object, *, name: str = "system", proper: bool = False) -> np.ndarray:
    """The frequency response ``G(jw)`` of any supported system, as a complex array shaped like ``w``.

    Parameters
    ----------
    sys : system
        A sympy expression in ``s``, a python-control ``TransferFunction``, ``StateSpace`` or
        ``FrequencyResponseData`` (SISO, continuous time), a ``(num, den)`` pair of coefficient
        sequences (highest power first), a real number, or a callable ``f(s)`` evaluated on
        ``s = 1j*w``.
    w : array_like
        Frequencies in rad/s (any shape; negative frequencies give ``G(-jw)``, except for FRD data).
    name : str, optional
        The system's name in messages (``"P"``).
    proper : bool, optional
        Require a proper system (``deg num <= deg den``).

    Returns
    -------
    numpy.ndarray
        Complex, shaped like ``w``.

    Raises
    ------
    InvalidArgument
        An unsupported object (a bare array is already a response: pass it to the kernels), MIMO,
        discrete time, complex frequencies.
    InvalidValue
        Empty, NaN or infinite frequencies; FRD frequencies off the data grid; a callable that
        returns the wrong shape or NaN.
    ImproperTransferFunctionError
        ``proper=True`` and the system is improper.

    Warns
    -----
    PoleOnAxisWarning
        At a pole on the imaginary axis (the value there is ``inf``), naming the frequencies.

    Examples
    --------
    >>> import numpy as np
    >>> freqresp((1, [1, 1]), [0.0, 1.0])             # 1/(s + 1)
    array([1. +0.j , 0.5-0.5j])
    >>> import sympy as sp
    >>> s = sp.Symbol("s")
    >>> freqresp(1550/(s**2 + 0.775*s), [10.0]).round(4)    # the Section 4.4 device (4.16)
    array([-15.4075-1.1941j])
    """
    if _is_control(sys, "FrequencyResponseData"):
        wa = as_frequencies(w, allow_negative=False)
        return _frd_response(sys, wa, name)
    wa = as_frequencies(w, check_finite=False)
    if not (is_rational_system(sys) and not _is_control(sys, "StateSpace")) and not np.isfinite(wa).all():
        as_frequencies(wa)   # raises, naming the value
    if callable(sys) and not is_rational_system(sys) and _module(sys) != "control":
        return _callable_response(sys, wa, name)
    if isinstance(sys, (np.ndarray, list)):
        raise _E.InvalidArgument(f"{name}: an array is already a frequency response; pass it to the kernels directly "
                                 "(freqresp takes a system: sympy expression, TransferFunction, (num, den), ...)")
    if _is_control(sys, "StateSpace"):
        _siso(sys, name)
        return _ss_response(sys, wa, name)
    num, den = rational_coefficients(sys, name, proper=proper)
    flat = wa.ravel()
    out, mask = evaluate_rational(split_even_odd(num), split_even_odd(den), flat)
    if mask is not None:
        _warn_poles(name, flat, mask)
    return out.reshape(wa.shape)


def _frd_response(sys: object, w: np.ndarray, name: str) -> np.ndarray:
    _siso(sys, name)
    omega = np.asarray(sys.omega, dtype=float)
    try:
        data = np.asarray(sys.frdata)[0, 0]
    except AttributeError:  # python-control < 0.10.1
        data = np.asarray(sys.fresp)[0, 0]
    flat = w.ravel()
    idx = np.searchsorted(omega, flat)
    idx = np.clip(idx, 0, omega.size - 1)
    left = np.clip(idx - 1, 0, omega.size - 1)
    pick = np.where(np.abs(omega[left] - flat) < np.abs(omega[idx] - flat), left, idx)
    ok = np.abs(omega[pick] - flat) <= 1e-12 * np.maximum(1.0, np.abs(flat))
    if not ok.all():
        i = int(np.flatnonzero(~ok)[0])
        raise _E.InvalidValue(f"{name}: w = {float(flat[i])!r} rad/s is not on the FRD's frequency grid "
                              f"({omega.size} points from {omega[0]:.6g} to {omega[-1]:.6g} rad/s); "
                              "evaluate at its own frequencies (sys.omega)")
    out = data[pick].astype(np.complex128)
    if np.isnan(out).any():
        i = int(np.flatnonzero(np.isnan(out))[0])
        raise _E.InvalidValue(f"{name}: the FRD data are NaN at w = {float(flat[i])!r} rad/s")
    return out.reshape(w.shape)


def _callable_response(fn: Callable, w: np.ndarray, name: str) -> np.ndarray:
    try:
        out = np.asarray(fn(1j * w), dtype=np.complex128)
    except (TypeError, ValueError) as exc:
        raise _E.InvalidArgument(f"{name}: calling it on s = 1j*w (shape {w.shape}) failed: {exc}") from exc
    if out.shape != w.shape:
        try:
            out = np.array(np.broadcast_to(out, w.shape))
        except ValueError:
            raise _E.InvalidValue(f"{name}: returned shape {out.shape} for frequencies of shape {w.shape}") from None
    nan = np.isnan(out)
    if nan.any():
        i = int(np.flatnonzero(nan)[0])
        raise _E.InvalidValue(f"{name}: returned NaN at w = {float(w.ravel()[i])!r} rad/s")
    inf = np.isinf(out)
    if inf.any():
        _warn_poles(name, w.ravel(), inf.ravel(), stacklevel=4)
    return out


def _ss_response(sys: object, w: np.ndarray, name: str) -> np.ndarray:
    A, B = np.asarray(sys.A, dtype=float), np.asarray(sys.B, dtype=float)
    C, D = np.asarray(sys.C, dtype=float), np.asarray(sys.D, dtype=float)
    flat = w.ravel()
    out = np.empty(flat.shape, dtype=np.complex128)
    n = A.shape[0]
    if n == 0:
        out[:] = D[0, 0]
        return out.reshape(w.shape)
    eye = np.eye(n)
    step = max(1, CHUNK // max(1, n * n))
    poles = np.zeros(flat.shape, dtype=bool)
    for i in range(0, flat.size, step):
        ws = flat[i:i + step]
        M = 1j * ws[:, None, None] * eye - A
        try:
            x = np.linalg.solve(M, np.broadcast_to(B, (ws.size, n, 1)))
            out[i:i + step] = (C @ x)[:, 0, 0] + D[0, 0]
        except np.linalg.LinAlgError:
            for k, wk in enumerate(ws):
                try:
                    out[i + k] = (C @ np.linalg.solve(1j * wk * eye - A, B))[0, 0] + D[0, 0]
                except np.linalg.LinAlgError:
                    out[i + k] = np.inf
                    poles[i + k] = True
    if poles.any():
        _warn_poles(name, flat, poles, stacklevel=4)
    return out.reshape(w.shape)
