"""Structural kernels of force-reflecting teleoperation (Chapters 5-6), from block frequency responses.

Model (:mod:`hapticsym.derivations.models.teleoperation`, Fig. 5.1): master ``x_m = P_m(u_m + f_h)``, slave
``x_s = P_s(u_s + f_e)``, controller ``u = C x`` with ``C = [[C_m, C_4], [C_1, C_s]]`` (5.5) (positive
feedback), environment ``f_e = -x_s/P_e + f_e^*`` (5.4), operator ``f_h = -x_m/P_h + f_h^*`` (5.3); the
design parameters ``T_m, T_s, A, B`` by (5.6)-(5.8).  Every kernel is the generated expression of a
quantity of the contexts ``teleop_hardware`` and ``teleoperator`` (responses solved from the signal
equations), or, for (6.8), the derived forms of the records ``tradeoff.prop621_11`` ... ``_22``
(Proposition 6.2.1, the worst-case calculus of the catalog).

Arguments are complex frequency-response arrays that broadcast; 2x2 results have the shape
``broadcast + (2, 2)`` (numpy's convention for stacks of matrices).  Bad input raises as in
:mod:`hapticsym.numeric.kernels`.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from hapticsym.numeric.kernels import evaluate_kernel
from hapticsym.numeric.validation import broadcast_shape, controller_entries, positive_values

if TYPE_CHECKING:  # pragma: no cover - names for the annotations only
    from numpy.typing import ArrayLike

__all__ = ["free_free", "output_sensitivity", "teleoperator_free_free", "teleoperator_sensitivity", "s_star",
           "transparency", "tracking", "theta_star", "sensitivity_bound", "rigid_coupling"]


def _matrix(prefix: str, *values: ArrayLike) -> np.ndarray:
    """The 2x2 quantity ``prefix`` (kernels ``prefix_11`` ... ``prefix_22``) as a stack ``broadcast + (2, 2)``."""
    entries = [evaluate_kernel(f"{prefix}_{e}", *values) for e in ("11", "12", "21", "22")]
    shape = np.broadcast_shapes(*(np.shape(x) for x in entries))
    out = np.empty(shape + (2, 2), dtype=np.result_type(*entries))
    for k, (i, j) in enumerate(((0, 0), (0, 1), (1, 0), (1, 1))):
        out[..., i, j] = entries[k]
    return out


def free_free(P_m: ArrayLike, P_s: ArrayLike, C: ArrayLike) -> np.ndarray:
    """Free-free dynamics ``T_ff`` (6.2)-(6.3): ``[x_m; x_s] = T_ff [f_h; f_e]``, from the hardware loop.

    Parameters
    ----------
    P_m : array_like, complex
        Master ``P_m(jw)`` (5.1).
    P_s : array_like, complex
        Slave ``P_s(jw)`` (5.2).
    C : array_like
        The controller ``[[C_m, C_4], [C_1, C_s]]`` at ``jw`` (5.5), positive feedback ``u = C x``:
        nested rows, or an array of shape ``(..., 2, 2)``.

    Returns
    -------
    numpy.ndarray
        Complex, shape ``broadcast + (2, 2)``.

    Raises
    ------
    InvalidArgument
        ``C`` is not 2x2; non-numeric values.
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
    return _matrix("free_free", P_m, P_s, *controller_entries(C))


def output_sensitivity(P_m: ArrayLike, P_s: ArrayLike, C: ArrayLike) -> np.ndarray:
    """Output sensitivity ``S = (I - diag(P_m, P_s) C)^-1`` (6.1); ``T_ff = S diag(P_m, P_s)`` (6.4).

    Parameters
    ----------
    P_m : array_like, complex
        Master ``P_m(jw)`` (5.1).
    P_s : array_like, complex
        Slave ``P_s(jw)`` (5.2).
    C : array_like
        The controller (5.5): nested rows ``[[C_m, C_4], [C_1, C_s]]`` or an array ``(..., 2, 2)``.

    Returns
    -------
    numpy.ndarray
        Complex, shape ``broadcast + (2, 2)``.

    Raises
    ------
    InvalidArgument
        ``C`` is not 2x2; non-numeric values.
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
    return _matrix("output_sensitivity", P_m, P_s, *controller_entries(C))


def teleoperator_free_free(T_m: ArrayLike, T_s: ArrayLike, B: ArrayLike, A: ArrayLike = 1) -> np.ndarray:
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

    Returns
    -------
    numpy.ndarray
        Complex, shape ``broadcast + (2, 2)``.

    Raises
    ------
    InvalidArgument, InvalidValue, ShapeMismatchError
        Non-numeric, empty or NaN values; shapes that do not broadcast.

    Examples
    --------
    >>> np.round(teleoperator_free_free(-1j, -1j, 1)[0, 0], 12)     # the same loop as free_free's example
    np.complex128(0.2-0.6j)
    """
    return _matrix("teleoperator_free_free", T_m, T_s, A, B)


def teleoperator_sensitivity(T_m: ArrayLike, T_s: ArrayLike, P_m: ArrayLike, P_s: ArrayLike, B: ArrayLike,
                             A: ArrayLike = 1) -> np.ndarray:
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

    Returns
    -------
    numpy.ndarray
        Complex, shape ``broadcast + (2, 2)``.

    Raises
    ------
    InvalidArgument, InvalidValue, ShapeMismatchError
        Non-numeric, empty or NaN values; shapes that do not broadcast.

    Examples
    --------
    >>> teleoperator_sensitivity(-1j, -1j, -1j, -1j, 0)[0, 0].real       # T = P and B = 0: no feedback
    np.float64(1.0)
    """
    return _matrix("teleoperator_sensitivity", T_m, T_s, A, B, P_m, P_s)


def s_star(T_m: ArrayLike, T_s: ArrayLike, P_m: ArrayLike, P_s: ArrayLike, A: ArrayLike = 1) -> np.ndarray:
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

    Returns
    -------
    numpy.ndarray
        Complex, shape ``broadcast + (2, 2)``.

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
    return _matrix("s_star", T_m, T_s, A, P_m, P_s)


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
    return (evaluate_kernel("transparency_h", T_m, T_s, P_e, B, A),
            evaluate_kernel("transparency_e", T_m, T_s, P_e, B, A))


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
    return (evaluate_kernel("tracking_h", T_m, T_s, P_h, P_e, B, A),
            evaluate_kernel("tracking_e", T_m, T_s, P_h, P_e, B, A))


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
    return evaluate_kernel("theta_star", T_m, T_s, P_e)


def sensitivity_bound(P_m: ArrayLike, P_s: ArrayLike, m: ArrayLike, epsilon: ArrayLike) -> np.ndarray:
    """Proposition 6.2.1, (6.8): element-wise lower bound on ``|S*(jw)|`` for ``|Theta*| <= epsilon``.

    If ``|Theta*(jw)| <= epsilon`` for every environment with ``|P_e(jw)| <= m``, then
    ``|S*_i1| >= m (1 + epsilon)/(epsilon |P_m|)`` and ``|S*_i2| >= m (1 + epsilon)/(epsilon |P_s|)``.

    Parameters
    ----------
    P_m : array_like, complex
        Master hardware (5.1) at ``jw``.
    P_s : array_like, complex
        Slave hardware (5.2) at ``jw``.
    m : array_like, real, > 0
        Largest environment magnitude of the class (Fig. 6.1: ``m = |P_e(jw)|``).
    epsilon : array_like, real, > 0
        Distortion specification.

    Returns
    -------
    numpy.ndarray
        Real, shape ``broadcast + (2, 2)``: the bound on each element of ``|S*|``.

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
    entries = [evaluate_kernel(f"sensitivity_bound_{e}", P, m, epsilon)
               for e, P in (("11", P_m), ("12", P_s), ("21", P_m), ("22", P_s))]
    shape = broadcast_shape([np.asarray(x) for x in entries], ("(1,1)", "(1,2)", "(2,1)", "(2,2)"))
    out = np.empty(shape + (2, 2))
    for k, (i, j) in enumerate(((0, 0), (0, 1), (1, 0), (1, 1))):
        out[..., i, j] = entries[k]
    return out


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
    return evaluate_kernel("rigid_coupling", T_m, T_s)
