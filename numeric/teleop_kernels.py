"""Structural kernels of force-reflecting teleoperation (Chapters 5-6), from block frequency responses.

Model (:mod:`hapticsym.derivations.models.teleoperation`, Fig. 5.1): master ``x_m = P_m(u_m + f_h)``, slave
``x_s = P_s(u_s + f_e)``, controller ``u = C x`` with ``C = [[C_m, C_4], [C_1, C_s]]`` (5.5) (positive
feedback), environment ``f_e = -x_s/P_e + f_e^*`` (5.4), operator ``f_h = -x_m/P_h + f_h^*`` (5.3); the
design parameters ``T_m, T_s, A, B`` by (5.6)-(5.8).  Every kernel is the generated expression of a
quantity of the contexts ``teleop_hardware`` and ``teleoperator`` (responses solved from the signal
equations), or, for (6.8), the derived forms of the records ``tradeoff.prop621_11`` ... ``_22``
(Proposition 6.2.1, the worst-case calculus of the catalog).

Arguments are complex frequency-response arrays that broadcast (a real value is a complex one with
zero imaginary part, numpy's promotion), or python-control ``FrequencyResponseData`` on one frequency
grid.  Every 2x2 argument and result has one layout, never guessed from the shape
(:func:`hapticsym.numeric.validation.matrix_entries`): ``(2, 2) + broadcast``, the matrix axes first --
python-control's MIMO layout ``(outputs, inputs, frequencies)``, what ``np.array([[C_m, C_4], [C_1, C_s]])``
builds from four response arrays --; ``layout="trailing"`` reads and returns numpy's stacks
``broadcast + (2, 2)``; an array that reads both ways (``(2, 2, 2)``) is refused unless ``layout``
says which.  Bad input raises as in :mod:`hapticsym.numeric.kernels`.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from hapticsym.numeric import _errors as _E
from hapticsym.numeric._matrix_layout import frd_data, is_frd
from hapticsym.numeric.kernels import evaluate_kernel
from hapticsym.numeric.validation import matrix_entries, matrix_result, positive_values

if TYPE_CHECKING:  # pragma: no cover - names for the annotations only
    from numpy.typing import ArrayLike

    from hapticsym.numeric.validation import MatrixLayout

__all__ = ["free_free", "output_sensitivity", "teleoperator_free_free", "teleoperator_sensitivity", "s_star",
           "transparency", "tracking", "theta_star", "sensitivity_bound", "rigid_coupling"]


_C = "the 2x2 controller [[C_m, C_4], [C_1, C_s]] (5.5)"


def _matrix(prefix: str, layout: MatrixLayout, *values: ArrayLike) -> np.ndarray:
    """The 2x2 quantity ``prefix`` (kernels ``prefix_11`` ... ``prefix_22``) in ``layout``."""
    return matrix_result([evaluate_kernel(f"{prefix}_{e}", *values) for e in ("11", "12", "21", "22")], layout)


def _frd_values(**named: object) -> list:
    """The arguments with SISO FRD data replaced by their values; every FRD (also a MIMO ``C``) on one grid."""
    grids = [(n, frd_data(x, n)) for n, x in named.items() if is_frd(x)]
    for n, (_, w) in grids[1:]:
        w0 = grids[0][1][1]
        if w.shape != w0.shape or not np.array_equal(w, w0):
            raise _E.ShapeMismatchError(f"{n} and {grids[0][0]} are FRD data on different frequency grids "
                                        f"({w.size} and {w0.size} points): evaluate them on one grid")
    data = dict(grids)
    out = []
    for n, x in named.items():
        if n in data and n != "C":
            if data[n][0].shape[:2] != (1, 1):
                raise _E.InvalidArgument(f"{n} is FRD data of shape {data[n][0].shape[:2]}; expected SISO")
            x = data[n][0][0, 0]
        out.append(x)
    return out


def free_free(P_m: ArrayLike, P_s: ArrayLike, C: ArrayLike, *, layout: MatrixLayout = None) -> np.ndarray:
    """Free-free dynamics ``T_ff`` (6.2)-(6.3): ``[x_m; x_s] = T_ff [f_h; f_e]``, from the hardware loop.

    Parameters
    ----------
    P_m : array_like, complex
        Master ``P_m(jw)`` (5.1).
    P_s : array_like, complex
        Slave ``P_s(jw)`` (5.2).
    C : array_like or control.FrequencyResponseData
        The controller ``[[C_m, C_4], [C_1, C_s]]`` at ``jw`` (5.5), positive feedback ``u = C x``:
        an array of shape ``(2, 2, ...)`` (``(..., 2, 2)`` with ``layout="trailing"``), nested rows,
        or python-control FRD data with 2 outputs and 2 inputs.
    layout : {None, "leading", "trailing"}, optional, keyword-only
        Where the matrix axes of 2x2 arrays are: ``(2, 2, ...)`` (None, ``"leading"``: python-control's
        layout) or ``(..., 2, 2)`` (``"trailing"``); the result takes the same layout.

    Returns
    -------
    numpy.ndarray
        Complex, shape ``(2, 2) + broadcast`` (``broadcast + (2, 2)`` with ``layout="trailing"``).

    Raises
    ------
    InvalidArgument
        ``C`` is not 2x2, not in the layout, or reads both ways without ``layout``; non-numeric values.
    InvalidValue, ShapeMismatchError
        Empty or NaN values; shapes that do not broadcast.

    See Also
    --------
    hapticsym.derivations.models.teleoperation.free_free : the exact twin (same parameters).

    Examples
    --------
    >>> free_free(-1j, -1j, [[-1, 1], [1, -1]])      # P = 1/s at s = j, a spring coupler
    array([[ 0.2-0.6j, -0.2-0.4j],
           [-0.2-0.4j,  0.2-0.6j]])
    """
    P_m, P_s, C = _frd_values(P_m=P_m, P_s=P_s, C=C)
    return _matrix("free_free", layout, P_m, P_s, *matrix_entries(C, "C", _C, layout))


def output_sensitivity(P_m: ArrayLike, P_s: ArrayLike, C: ArrayLike, *, layout: MatrixLayout = None) -> np.ndarray:
    """Output sensitivity ``S = (I - diag(P_m, P_s) C)^-1`` (6.1); ``T_ff = S diag(P_m, P_s)`` (6.4).

    Parameters
    ----------
    P_m : array_like, complex
        Master ``P_m(jw)`` (5.1).
    P_s : array_like, complex
        Slave ``P_s(jw)`` (5.2).
    C : array_like or control.FrequencyResponseData
        The controller ``[[C_m, C_4], [C_1, C_s]]`` at ``jw`` (5.5), positive feedback ``u = C x``:
        an array of shape ``(2, 2, ...)`` (``(..., 2, 2)`` with ``layout="trailing"``), nested rows,
        or python-control FRD data with 2 outputs and 2 inputs.
    layout : {None, "leading", "trailing"}, optional, keyword-only
        Where the matrix axes of 2x2 arrays are: ``(2, 2, ...)`` (None, ``"leading"``: python-control's
        layout) or ``(..., 2, 2)`` (``"trailing"``); the result takes the same layout.

    Returns
    -------
    numpy.ndarray
        Complex, shape ``(2, 2) + broadcast`` (``broadcast + (2, 2)`` with ``layout="trailing"``).

    Raises
    ------
    InvalidArgument
        ``C`` is not 2x2, not in the layout, or reads both ways without ``layout``; non-numeric values.
    InvalidValue, ShapeMismatchError
        Empty or NaN values; shapes that do not broadcast.

    See Also
    --------
    hapticsym.derivations.models.teleoperation.output_sensitivity : the exact twin (same parameters).

    Examples
    --------
    >>> output_sensitivity(-1j, -1j, [[0, 0], [0, 0]]).real     # no feedback: S = I
    array([[1., 0.],
           [0., 1.]])
    """
    P_m, P_s, C = _frd_values(P_m=P_m, P_s=P_s, C=C)
    return _matrix("output_sensitivity", layout, P_m, P_s, *matrix_entries(C, "C", _C, layout))


def teleoperator_free_free(T_m: ArrayLike, T_s: ArrayLike, B: ArrayLike, A: ArrayLike = 1, *,
                           layout: MatrixLayout = None) -> np.ndarray:
    """``T_ff`` in the design parameters, (6.5): shaped master ``T_m``, slave ``T_s``, coupler ``A``, ``B``.

    Parameters
    ----------
    T_m : array_like, complex
        Shaped master (5.7).
    T_s : array_like, complex
        Shaped slave (5.8).
    B : array_like, complex
        Virtual coupler gain (5.9).
    A : array_like, complex, optional
        Motion scaling (5.9), default 1.
    layout : {None, "leading", "trailing"}, optional, keyword-only
        The result's layout: ``(2, 2) + broadcast`` (None, ``"leading"``: python-control's) or
        ``broadcast + (2, 2)`` (``"trailing"``).

    Returns
    -------
    numpy.ndarray
        Complex, shape ``(2, 2) + broadcast`` (``broadcast + (2, 2)`` with ``layout="trailing"``).

    Raises
    ------
    InvalidArgument, InvalidValue, ShapeMismatchError
        Non-numeric, empty or NaN values; shapes that do not broadcast.

    Examples
    --------
    >>> np.round(teleoperator_free_free(-1j, -1j, 1)[0, 0], 12)     # the same loop as free_free's example
    np.complex128(0.2-0.6j)
    """
    return _matrix("teleoperator_free_free", layout, *_frd_values(T_m=T_m, T_s=T_s, A=A, B=B))


def teleoperator_sensitivity(T_m: ArrayLike, T_s: ArrayLike, P_m: ArrayLike, P_s: ArrayLike, B: ArrayLike,
                             A: ArrayLike = 1, *, layout: MatrixLayout = None) -> np.ndarray:
    """Output sensitivity ``S`` in the design parameters, (6.6).

    Parameters
    ----------
    T_m : array_like, complex
        Shaped master (5.7).
    T_s : array_like, complex
        Shaped slave (5.8).
    P_m : array_like, complex
        Master hardware (5.1).
    P_s : array_like, complex
        Slave hardware (5.2).
    B : array_like, complex
        Virtual coupler gain (5.9).
    A : array_like, complex, optional
        Motion scaling (5.9), default 1.
    layout : {None, "leading", "trailing"}, optional, keyword-only
        The result's layout: ``(2, 2) + broadcast`` (None, ``"leading"``: python-control's) or
        ``broadcast + (2, 2)`` (``"trailing"``).

    Returns
    -------
    numpy.ndarray
        Complex, shape ``(2, 2) + broadcast`` (``broadcast + (2, 2)`` with ``layout="trailing"``).

    Raises
    ------
    InvalidArgument, InvalidValue, ShapeMismatchError
        Non-numeric, empty or NaN values; shapes that do not broadcast.

    Examples
    --------
    >>> teleoperator_sensitivity(-1j, -1j, -1j, -1j, 0)[0, 0].real       # T = P and B = 0: no feedback
    np.float64(1.0)
    """
    return _matrix("teleoperator_sensitivity", layout, *_frd_values(T_m=T_m, T_s=T_s, A=A, B=B, P_m=P_m, P_s=P_s))


def s_star(T_m: ArrayLike, T_s: ArrayLike, P_m: ArrayLike, P_s: ArrayLike, A: ArrayLike = 1, *,
           layout: MatrixLayout = None) -> np.ndarray:
    """``S*``, the output sensitivity as ``B -> oo`` (6.7): ``T_ms/P_m`` and ``T_ms/P_s`` columns (A = 1).

    Parameters
    ----------
    T_m : array_like, complex
        Shaped master (5.7).
    T_s : array_like, complex
        Shaped slave (5.8).
    P_m : array_like, complex
        Master hardware (5.1).
    P_s : array_like, complex
        Slave hardware (5.2).
    A : array_like, complex, optional
        Motion scaling, default 1 (the text's (6.7)).
    layout : {None, "leading", "trailing"}, optional, keyword-only
        The result's layout: ``(2, 2) + broadcast`` (None, ``"leading"``: python-control's) or
        ``broadcast + (2, 2)`` (``"trailing"``).

    Returns
    -------
    numpy.ndarray
        Complex, shape ``(2, 2) + broadcast`` (``broadcast + (2, 2)`` with ``layout="trailing"``).

    Raises
    ------
    InvalidArgument, InvalidValue, ShapeMismatchError
        Non-numeric, empty or NaN values; shapes that do not broadcast.

    Examples
    --------
    >>> s_star(2.0, 2.0, 1.0, 0.5)      # T_ms = 1
    array([[1.+0.j, 2.+0.j],
           [1.+0.j, 2.+0.j]])
    """
    return _matrix("s_star", layout, *_frd_values(T_m=T_m, T_s=T_s, A=A, P_m=P_m, P_s=P_s))


def transparency(T_m: ArrayLike, T_s: ArrayLike, P_e: ArrayLike, B: ArrayLike,
                 A: ArrayLike = 1) -> tuple[np.ndarray, np.ndarray]:
    """Distortion ``(Theta_h, Theta_e)`` (5.11)-(5.12), i.e. (5.16)-(5.17), of the teleoperator on ``P_e``.

    Parameters
    ----------
    T_m : array_like, complex
        Shaped master (5.7) at ``jw``.
    T_s : array_like, complex
        Shaped slave (5.8) at ``jw``.
    P_e : array_like, complex
        Environment (5.4).
    B : array_like, complex
        Virtual coupler gain (5.9).
    A : array_like, complex, optional
        Motion scaling (5.9), default 1.

    Returns
    -------
    (numpy.ndarray, numpy.ndarray)
        ``Theta_h`` (response to the operator's force) and ``Theta_e`` (to the environment's), complex,
        of the broadcast shape.

    Raises
    ------
    InvalidArgument, InvalidValue, ShapeMismatchError
        Non-numeric, empty or NaN values; shapes that do not broadcast.

    Warns
    -----
    PoleOnAxisWarning
        Where the closed loop's denominator vanishes.

    See Also
    --------
    hapticsym.derivations.models.teleoperation.transparency : the exact twin (same parameters).

    Examples
    --------
    >>> th, te = transparency(-1j, -1j, 1.0, 10.0)    # T = 1/s at s = j, a spring environment P_e = 1
    >>> th.round(4), te.round(4)
    (np.complex128(-0.7701-0.4253j), np.complex128(-0.8276-0.4023j))
    """
    values = _frd_values(T_m=T_m, T_s=T_s, P_e=P_e, B=B, A=A)
    return evaluate_kernel("transparency_h", *values), evaluate_kernel("transparency_e", *values)


def tracking(T_m: ArrayLike, T_s: ArrayLike, P_h: ArrayLike, P_e: ArrayLike, B: ArrayLike,
             A: ArrayLike = 1) -> tuple[np.ndarray, np.ndarray]:
    """Tracking error responses ``(Phi_h, Phi_e)`` (5.15), i.e. (5.30)-(5.31), with operator and environment.

    Parameters
    ----------
    T_m : array_like, complex
        Shaped master (5.7).
    T_s : array_like, complex
        Shaped slave (5.8).
    P_h : array_like, complex
        Operator dynamics (5.3).
    P_e : array_like, complex
        Environment (5.4).
    B : array_like, complex
        Virtual coupler gain (5.9).
    A : array_like, complex, optional
        Motion scaling (5.9), default 1.

    Returns
    -------
    (numpy.ndarray, numpy.ndarray)
        ``Phi_h = (x_m - x_s)/f_h^*`` and ``Phi_e = (x_m - x_s)/f_e^*``, complex, of the broadcast shape.

    Raises
    ------
    InvalidArgument, InvalidValue, ShapeMismatchError
        Non-numeric, empty or NaN values; shapes that do not broadcast.

    See Also
    --------
    hapticsym.derivations.models.teleoperation.tracking : the exact twin (same parameters).

    Examples
    --------
    >>> ph, pe = tracking(-1j, -1j, -1j, -1j, 150.0)
    >>> ph.round(6)
    np.complex128(0.003333-2.2e-05j)
    """
    values = _frd_values(T_m=T_m, T_s=T_s, P_h=P_h, P_e=P_e, B=B, A=A)
    return evaluate_kernel("tracking_h", *values), evaluate_kernel("tracking_e", *values)


def theta_star(T_m: ArrayLike, T_s: ArrayLike, P_e: ArrayLike) -> np.ndarray:
    """``Theta*`` (5.20) = (5.21), the limit of ``Theta_h`` and ``Theta_e`` as ``|B| -> oo`` (``A = 1``).

    Parameters
    ----------
    T_m : array_like, complex
        Shaped master (5.7).
    T_s : array_like, complex
        Shaped slave (5.8).
    P_e : array_like, complex
        Environment (5.4).

    Returns
    -------
    numpy.ndarray
        Complex, of the broadcast shape.

    Raises
    ------
    InvalidArgument, InvalidValue, ShapeMismatchError
        Non-numeric, empty or NaN values; shapes that do not broadcast.

    See Also
    --------
    hapticsym.derivations.models.teleoperation.theta_star : the exact twin (same parameters).

    Examples
    --------
    >>> theta_star(2.0, 2.0, 1.0)        # -P_e/(T_ms + P_e) with T_ms = 1
    np.complex128(-0.5+0j)
    """
    return evaluate_kernel("theta_star", *_frd_values(T_m=T_m, T_s=T_s, P_e=P_e))


def sensitivity_bound(P_m: ArrayLike, P_s: ArrayLike, m: ArrayLike, epsilon: ArrayLike, *,
                      layout: MatrixLayout = None) -> np.ndarray:
    """Proposition 6.2.1, (6.8): element-wise lower bound on ``|S*(jw)|`` for ``|Theta*| <= epsilon``.

    If ``|Theta*(jw)| <= epsilon`` for every environment with ``|P_e(jw)| <= m``, then
    ``|S*_i1| >= m (1 + epsilon)/(epsilon |P_m|)`` and ``|S*_i2| >= m (1 + epsilon)/(epsilon |P_s|)``.

    Parameters
    ----------
    P_m : array_like, complex or real
        Master hardware (5.1) at ``jw``, or its magnitude ``|P_m(jw)|`` (the bound reads only that, so a
        real array is accepted here, unlike in the kernels that need the phase: ``magnitude_args``).
    P_s : array_like, complex or real
        Slave hardware (5.2) at ``jw``, or its magnitude.
    m : array_like, real, > 0
        Largest environment magnitude of the class (Fig. 6.1: ``m = |P_e(jw)|``).
    epsilon : array_like, real, > 0
        Distortion specification.
    layout : {None, "leading", "trailing"}, optional, keyword-only
        The result's layout: ``(2, 2) + broadcast`` (None, ``"leading"``: python-control's) or
        ``broadcast + (2, 2)`` (``"trailing"``).

    Returns
    -------
    numpy.ndarray
        Real, shape ``(2, 2) + broadcast``: the bound on each element of ``|S*|``.

    Raises
    ------
    InvalidArgument
        Values that are not numbers.
    InvalidValue
        ``m`` or ``epsilon`` not positive (or NaN); empty input.
    ShapeMismatchError
        Shapes that do not broadcast.

    Examples
    --------
    >>> sensitivity_bound(1.0, 0.5, 1.0, 0.5)
    array([[3., 6.],
           [3., 6.]])
    """
    for value, name in ((m, "m"), (epsilon, "epsilon")):
        positive_values(value, name, "Proposition 6.2.1")
    P_m, P_s = _frd_values(P_m=P_m, P_s=P_s)     # magnitudes pass: the kernels read only |P_m|, |P_s|
    return matrix_result([evaluate_kernel(f"sensitivity_bound_{e}", P, m, epsilon)
                          for e, P in (("11", P_m), ("12", P_s), ("21", P_m), ("22", P_s))], layout)


def rigid_coupling(T_m: ArrayLike, T_s: ArrayLike) -> np.ndarray:
    """``T_ms = T_m T_s/(T_m + T_s)`` (5.22): the rigidly coupled shaped master and slave.

    Parameters
    ----------
    T_m : array_like, complex
        Shaped master (5.7) at ``jw``.
    T_s : array_like, complex
        Shaped slave (5.8) at ``jw``.

    Returns
    -------
    numpy.ndarray
        Complex, of the broadcast shape.

    Raises
    ------
    InvalidArgument, InvalidValue, ShapeMismatchError
        Non-numeric, empty or NaN values; shapes that do not broadcast.

    Examples
    --------
    >>> rigid_coupling(2.0, 2.0).real
    np.float64(1.0)
    """
    return evaluate_kernel("rigid_coupling", *_frd_values(T_m=T_m, T_s=T_s))
