"""Haptic rendering under position feedback (Chapter 2, Figs. 2.1-2.3; Chapter 3).

Signal equations of the haptic loop (Fig. 2.1)::

    y   = P (f + u)        (2.1)  device: user force f and motor force u
    u   = -C (y + n)       (2.2)  controller, negative feedback, sensor noise n
    y_d = R_d f            (2.3)  virtual environment

Model-matching plant (Fig. 2.3), loop open at ``u``: the same device and
environment with the performance output ``z := R_d^{-1}(y - y_d)`` (2.8); the
measured output is ``y`` and the exogenous input is ``w = f``.  Its four blocks
``G_zw .. G_yu`` are solved responses; closing it with ``u = K y`` through the
general LFT (:func:`~hapticsym.derivations.models.lft.lft`, i.e. (2.9) into (2.7))
gives ``T_zw``.

Every closed-loop transfer function is solved from these equations.  The
generalized controller ``K`` that reproduces the haptic loop is read off the
loop's own signals, ``K = (u/f)/(y/f)``, since ``u = K y`` must hold along the
loop; it comes out as ``K = -C`` (with ``n = 0``), because (2.7) uses ``u = K y``
while (2.2) has a minus sign.  Definitions of the text (``Theta`` (2.5), ``S`` (2.13), ``T``
(2.16), ``Theta_o`` (3.14), ``Q`` (2.19), ``Gamma`` (3.12)) are applied to the
solved responses.

Public functions take transfer functions in ``s`` (sympy expressions, numbers, python-control
``TransferFunction``/``StateSpace``, ``sympy.physics.control`` systems, ``(num, den)`` pairs:
:data:`~hapticsym.derivations.validation.TransferFunctionLike`) and return exact rational functions,
as python-control ``TransferFunction`` (cancelled, monic denominator) when a python-control system
went in (:func:`~hapticsym.derivations.models.interop.like_inputs`, as numpy returns arrays for
arrays).  Improper inputs and results follow one rule
(:func:`~hapticsym.derivations.validation.as_block`, as the numeric kernels): the device ``P``
and the environment ``R_d`` must be proper (:class:`~hapticsym.derivations.errors.ImproperTransferFunctionError`
otherwise), a controller ``C`` may be improper, and the derived cancellation controller is
returned even when improper, with an :class:`~hapticsym.derivations.errors.ImproperControllerWarning`
(:func:`~hapticsym.derivations.validation.improper_result`).  Their numeric twins in :mod:`hapticsym.numeric` (the same
names, parameters and order) evaluate the same expressions on frequency-response arrays.
"""

from __future__ import annotations

import sympy as sp

from hapticsym.derivations import symbols as _sym
from hapticsym.derivations.algebra.rational import cancel
from hapticsym.derivations.errors import InvalidValue
from hapticsym.derivations.models.context import Alias, Context, Definition, Response, Solution
from hapticsym.derivations.models.context_registry import get_context, register_context
from hapticsym.derivations.models.general_config import SENSITIVITY_GCC, TRADEOFF_SEVERITY_DEF
from hapticsym.derivations.models.interop import TransferFunctionOut, TransferMatrixOut, like_inputs
from hapticsym.derivations.models.lft import lft
from hapticsym.derivations.models.signals import SignalModel
from hapticsym.derivations.symbols import (
    K_C,
    C,
    G_yu,
    G_yw,
    G_zu,
    G_zw,
    Gamma,
    K,
    P,
    Q,
    R,
    R_d,
    S,
    T,
    T_zw,
    Theta,
    Theta_c,
    Theta_o,
    f,
    n,
    s,
    u,
    y,
    y_d,
    y_n,
    z,
)
from hapticsym.derivations.validation import TransferFunctionLike, as_block, improper_result

__all__ = [
    "HAPTIC_LOOP", "MODEL_MATCHING_PLANT", "MODEL_MATCHING_LOOP",
    "RENDERED_DEF", "DISTORTION_DEF", "SENSITIVITY_DEF", "COMPLEMENTARY_DEF", "OPEN_LOOP_DISTORTION_DEF",
    "SCATTERING_DEF", "PERFORMANCE_OUTPUT_DEF", "U_F", "S_K", "C_0", "G_BLOCKS",
    "haptic_context",
    "rendered_environment", "distortion", "open_loop_distortion", "sensitivity",
    "complementary_sensitivity", "tradeoff_severity", "cancellation_controller", "generalized_plant_haptic",
]

#: Fig. 2.1: (2.1), (2.2), (2.3).
HAPTIC_LOOP = SignalModel(
    "haptic_loop",
    [sp.Eq(y, P * (f + u)), sp.Eq(u, -C * (y + n)), sp.Eq(y_d, R_d * f)],
    [y, u, y_d],
    [f, n],
)

#: (2.8) as printed: z := R_d^{-1} (y - y_d).
PERFORMANCE_OUTPUT_DEF = R_d**-1 * (y - y_d)

#: Fig. 2.3 with the loop open at u: inputs w = f and u; outputs z and y.
MODEL_MATCHING_PLANT = SignalModel(
    "model_matching_plant",
    [sp.Eq(y, P * (f + u)), sp.Eq(y_d, R_d * f), sp.Eq(z, PERFORMANCE_OUTPUT_DEF)],
    [y, y_d, z],
    [f, u],
)

#: Fig. 2.3 closed with the generalized controller, u = K y (kept for users and tests;
#: the context closes the loop through the general LFT instead).
MODEL_MATCHING_LOOP = SignalModel(
    "model_matching_loop",
    [sp.Eq(y, P * (f + u)), sp.Eq(y_d, R_d * f), sp.Eq(z, PERFORMANCE_OUTPUT_DEF), sp.Eq(u, K * y)],
    [y, y_d, z, u],
    [f],
)

#: the blocks of the generalized plant, as symbols (their meaning: responses of MODEL_MATCHING_PLANT)
G_BLOCKS = sp.ImmutableMatrix([[G_zw, G_zu], [G_yw, G_yu]])

# definitions as printed
RENDERED_DEF = P / (1 + P * C)                 # (2.4)
DISTORTION_DEF = (R - R_d) / R_d               # (2.5)
SENSITIVITY_DEF = 1 / (1 + P * C)              # (2.13)
COMPLEMENTARY_DEF = P * C / (1 + P * C)        # (2.16)
SCATTERING_DEF = (s * R - 1) / (s * R + 1)     # (2.19)
OPEN_LOOP_DISTORTION_DEF = (P - R_d) / R_d     # (3.14)

#: internal symbols: u/f of the haptic loop, the sensitivity of the general
#: configuration, and the zero-distortion controller of the haptic loop.
U_F = sp.Symbol("U_F")
S_K = sp.Symbol("S_K")
C_0 = sp.Symbol("C_0")


@register_context("haptic")
def haptic_context() -> Context:
    """Context of the haptic loop (2.1)-(2.3) and its model-matching configuration (Fig. 2.3, (2.7)-(2.9)).

    Returns
    -------
    Context
        Primitives ``P, C, R_d``; the responses ``R`` (2.4), ``G_zw .. G_yu`` (2.9) solved from the
        signal equations, the definitions (2.5), (2.13), (2.16), (2.19), (3.12), (3.14), and the
        solutions ``K^C`` (3.25) and ``C_0`` (Section 3.4).
    """
    return Context(
        "haptic",
        primitives=(P, C, R_d),
        quantities={
            R: Response(HAPTIC_LOOP, y, f),
            y_n: Response(HAPTIC_LOOP, y, n),
            Theta: Definition(DISTORTION_DEF, "(2.5)"),
            Theta_c: Alias(Theta),
            S: Definition(SENSITIVITY_DEF, "(2.13)"),
            T: Definition(COMPLEMENTARY_DEF, "(2.16)"),
            Theta_o: Definition(OPEN_LOOP_DISTORTION_DEF, "(3.14)"),
            Q: Definition(SCATTERING_DEF, "(2.19)"),
            G_zw: Response(MODEL_MATCHING_PLANT, z, f),
            G_zu: Response(MODEL_MATCHING_PLANT, z, u),
            G_yw: Response(MODEL_MATCHING_PLANT, y, f),
            G_yu: Response(MODEL_MATCHING_PLANT, y, u),
            U_F: Response(HAPTIC_LOOP, u, f),
            K: Definition(U_F / R, "Section 2.2"),
            # (2.9) into (2.7): the general LFT of the solved generalized plant with K
            T_zw: Definition(lft(G_BLOCKS, K), "(2.7) with (2.9)"),
            S_K: Definition(SENSITIVITY_GCC, "Section 3.3.1"),
            Gamma: Definition(TRADEOFF_SEVERITY_DEF, "(3.12)"),
            K_C: Solution(sp.Eq(T_zw, 0), K, "(3.25)"),
            C_0: Solution(sp.Eq(Theta, 0), C, "Section 3.4"),
        },
        description="haptic loop y = P(f+u), u = -C(y+n), y_d = R_d f; model matching with u = K y",
    )


def _closed_form(symbol: sp.Symbol, **tfs: TransferFunctionLike) -> sp.Basic:
    """``symbol`` of the haptic context with the primitives replaced by user transfer functions."""
    ctx = get_context("haptic")
    prims = {"P": _sym.P, "C": _sym.C, "R_d": _sym.R_d}
    sub = {prims[name]: as_block(value, name) for name, value in tfs.items()}
    out = ctx.expr(symbol).xreplace(sub)
    num, den = sp.fraction(cancel(out, together=True))
    if den == 0 or out.has(sp.zoo, sp.nan):
        raise InvalidValue(f"{symbol} is undefined for {tfs}: its denominator vanishes identically")
    return sp.factor(num / den)


def rendered_environment(P: TransferFunctionLike, C: TransferFunctionLike) -> TransferFunctionOut:
    """Rendered environment ``R = y/f`` of the haptic loop, (2.4), solved from (2.1)-(2.2).

    Parameters
    ----------
    P : TransferFunctionLike
        Haptic device (2.1).
    C : TransferFunctionLike
        Controller, in negative feedback ``u = -C(y + n)`` (2.2).

    Returns
    -------
    sympy.Basic or control.TransferFunction
        ``R = P/(1 + P C)``, exact and factored; a python-control ``TransferFunction``
        (monic denominator) if one went in.

    Raises
    ------
    InvalidArgument
        An argument that cannot be read as a transfer function.
    NonRationalError, WrongSymbolError
        An argument that is not a rational function of ``s`` alone.
    ImproperTransferFunctionError
        ``P`` improper: a device and an environment must be proper
        (:func:`~hapticsym.derivations.validation.as_block`, as for the numeric kernels); the controller
        ``C`` may be improper.
    InvalidValue
        If the quantity is identically undefined for these arguments (its denominator vanishes).

    See Also
    --------
    hapticsym.numeric.rendered_environment : the numeric twin, on frequency-response arrays (same parameters).

    Examples
    --------
    >>> import sympy as sp
    >>> s = sp.Symbol("s")
    >>> rendered_environment(1/s**2, 10)
    1/(s**2 + 10)
    """
    return like_inputs(_closed_form(R, P=P, C=C), P, C)


def distortion(P: TransferFunctionLike, C: TransferFunctionLike, R_d: TransferFunctionLike) -> TransferFunctionOut:
    """Distortion ``Theta = (R - R_d)/R_d`` (2.5) of the closed loop.

    Parameters
    ----------
    P : TransferFunctionLike
        Haptic device (2.1).
    C : TransferFunctionLike
        Controller, in negative feedback ``u = -C(y + n)`` (2.2).
    R_d : TransferFunctionLike
        Virtual environment (2.3).

    Returns
    -------
    sympy.Basic or control.TransferFunction
        ``Theta``, exact and factored; a python-control ``TransferFunction``
        (monic denominator) if one went in.

    Raises
    ------
    InvalidArgument
        An argument that cannot be read as a transfer function.
    NonRationalError, WrongSymbolError
        An argument that is not a rational function of ``s`` alone.
    ImproperTransferFunctionError
        ``P`` or ``R_d`` improper: a device and an environment must be proper
        (:func:`~hapticsym.derivations.validation.as_block`, as for the numeric kernels); the controller
        ``C`` may be improper.
    InvalidValue
        If the quantity is identically undefined for these arguments (its denominator vanishes).

    See Also
    --------
    hapticsym.numeric.distortion : the numeric twin, on frequency-response arrays (same parameters).

    Examples
    --------
    >>> import sympy as sp
    >>> s = sp.Symbol("s")
    >>> distortion(1/s**2, 10, 1/(s**2 + 10))
    0
    """
    return like_inputs(_closed_form(Theta, P=P, C=C, R_d=R_d), P, C, R_d)


def open_loop_distortion(P: TransferFunctionLike, R_d: TransferFunctionLike) -> TransferFunctionOut:
    """Open-loop distortion ``Theta_o = (P - R_d)/R_d`` (3.14): the distortion without feedback.

    Parameters
    ----------
    P : TransferFunctionLike
        Haptic device (2.1).
    R_d : TransferFunctionLike
        Virtual environment (2.3).

    Returns
    -------
    sympy.Basic or control.TransferFunction
        ``Theta_o``, exact and factored; a python-control ``TransferFunction``
        (monic denominator) if one went in.

    Raises
    ------
    InvalidArgument
        An argument that cannot be read as a transfer function.
    NonRationalError, WrongSymbolError
        An argument that is not a rational function of ``s`` alone.
    ImproperTransferFunctionError
        ``P`` or ``R_d`` improper: a device and an environment must be proper
        (:func:`~hapticsym.derivations.validation.as_block`, as for the numeric kernels).
    InvalidValue
        If the quantity is identically undefined for these arguments (its denominator vanishes).

    See Also
    --------
    hapticsym.numeric.open_loop_distortion : the numeric twin, on frequency-response arrays (same parameters).

    Examples
    --------
    >>> import sympy as sp
    >>> s = sp.Symbol("s")
    >>> open_loop_distortion(1/s**2, 1/(s**2 + 0.1*s + 1))
    (s + 10)/(10*s**2)
    """
    return like_inputs(_closed_form(Theta_o, P=P, R_d=R_d), P, R_d)


def sensitivity(P: TransferFunctionLike, C: TransferFunctionLike) -> TransferFunctionOut:
    """Bode sensitivity ``S = 1/(1 + PC)`` (2.13).

    Parameters
    ----------
    P : TransferFunctionLike
        Haptic device (2.1).
    C : TransferFunctionLike
        Controller, in negative feedback ``u = -C(y + n)`` (2.2).

    Returns
    -------
    sympy.Basic or control.TransferFunction
        ``S``, exact and factored; a python-control ``TransferFunction``
        (monic denominator) if one went in.

    Raises
    ------
    InvalidArgument
        An argument that cannot be read as a transfer function.
    NonRationalError, WrongSymbolError
        An argument that is not a rational function of ``s`` alone.
    ImproperTransferFunctionError
        ``P`` improper: a device and an environment must be proper
        (:func:`~hapticsym.derivations.validation.as_block`, as for the numeric kernels); the controller
        ``C`` may be improper.
    InvalidValue
        If the quantity is identically undefined for these arguments (its denominator vanishes).

    See Also
    --------
    hapticsym.numeric.sensitivity : the numeric twin, on frequency-response arrays (same parameters).

    Examples
    --------
    >>> import sympy as sp
    >>> s = sp.Symbol("s")
    >>> sensitivity(1/s**2, 10)
    s**2/(s**2 + 10)
    """
    return like_inputs(_closed_form(S, P=P, C=C), P, C)


def complementary_sensitivity(P: TransferFunctionLike, C: TransferFunctionLike) -> TransferFunctionOut:
    """Complementary sensitivity ``T = PC/(1 + PC)`` (2.16); ``S + T = 1`` (3.1).

    Parameters
    ----------
    P : TransferFunctionLike
        Haptic device (2.1).
    C : TransferFunctionLike
        Controller, in negative feedback ``u = -C(y + n)`` (2.2).

    Returns
    -------
    sympy.Basic or control.TransferFunction
        ``T``, exact and factored; a python-control ``TransferFunction``
        (monic denominator) if one went in.

    Raises
    ------
    InvalidArgument
        An argument that cannot be read as a transfer function.
    NonRationalError, WrongSymbolError
        An argument that is not a rational function of ``s`` alone.
    ImproperTransferFunctionError
        ``P`` improper: a device and an environment must be proper
        (:func:`~hapticsym.derivations.validation.as_block`, as for the numeric kernels); the controller
        ``C`` may be improper.
    InvalidValue
        If the quantity is identically undefined for these arguments (its denominator vanishes).

    See Also
    --------
    hapticsym.numeric.complementary_sensitivity : the numeric twin, on frequency-response arrays (same parameters).

    Examples
    --------
    >>> import sympy as sp
    >>> s = sp.Symbol("s")
    >>> complementary_sensitivity(1/s**2, 10)
    10/(s**2 + 10)
    """
    return like_inputs(_closed_form(T, P=P, C=C), P, C)


def tradeoff_severity(P: TransferFunctionLike, R_d: TransferFunctionLike) -> TransferFunctionOut:
    """Tradeoff severity ``Gamma`` (3.12) of the haptic model-matching plant (2.9).

    For haptic rendering ``Gamma = P/(P - R_d)``; ``Theta = Theta_o (1 + Gamma (S - 1))`` (3.13).

    Parameters
    ----------
    P : TransferFunctionLike
        Haptic device (2.1).
    R_d : TransferFunctionLike
        Virtual environment (2.3).

    Returns
    -------
    sympy.Basic or control.TransferFunction
        ``Gamma``, exact and factored; a python-control ``TransferFunction``
        (monic denominator) if one went in.

    Raises
    ------
    InvalidArgument
        An argument that cannot be read as a transfer function.
    NonRationalError, WrongSymbolError
        An argument that is not a rational function of ``s`` alone.
    ImproperTransferFunctionError
        ``P`` or ``R_d`` improper: a device and an environment must be proper
        (:func:`~hapticsym.derivations.validation.as_block`, as for the numeric kernels).
    InvalidValue
        If the quantity is identically undefined for these arguments (its denominator vanishes).

    See Also
    --------
    hapticsym.numeric.tradeoff_severity : the numeric twin, on frequency-response arrays (same parameters).

    Examples
    --------
    >>> import sympy as sp
    >>> s = sp.Symbol("s")
    >>> tradeoff_severity(1/s**2, 1)
    -1/((s - 1)*(s + 1))
    """
    return like_inputs(_closed_form(Gamma, P=P, R_d=R_d), P, R_d)


def cancellation_controller(P: TransferFunctionLike, R_d: TransferFunctionLike,
                            improper: str = "warn") -> TransferFunctionOut:
    """The controller ``C`` (negative feedback, (2.2)) that makes ``Theta = 0`` (Section 3.4).

    It equals ``-K^C`` with ``K^C`` of (3.25)-(3.26), because the general control
    configuration closes the loop with ``u = K y``.

    ``C_0 = 1/R_d - 1/P`` is improper whenever ``P`` has a higher relative degree than ``R_d``
    (a device of relative degree 2 and a spring-damper environment give a second-order
    polynomial).  The text derives it all the same: Proposition 3.4.1 notes that BIBO stability
    needs ``K^C`` proper and points to a strictly proper approximation over a finite bandwidth
    when it is not; Section 8.3 obtains the improper ``C = -s^2 + 10`` and calls it "not
    practical".  So an improper ``C_0`` is returned, with an
    :class:`~hapticsym.derivations.errors.ImproperControllerWarning` by default, as numpy's
    ``polyfit`` returns its fit with a ``RankWarning``
    (:func:`~hapticsym.derivations.validation.improper_result`); the device and the environment
    themselves must be proper (:func:`~hapticsym.derivations.validation.as_block`).

    Parameters
    ----------
    P : TransferFunctionLike
        Haptic device (2.1), proper.
    R_d : TransferFunctionLike
        Virtual environment (2.3), proper.
    improper : {"warn", "raise", "ignore"}, optional
        What to do if ``C_0`` is improper: warn (default), raise
        :class:`~hapticsym.derivations.errors.ImproperTransferFunctionError`, or return it silently.

    Returns
    -------
    sympy.Basic or control.TransferFunction
        ``C_0 = (P - R_d)/(P R_d)``, solved from ``Theta = 0``, exact and factored; a python-control
        ``TransferFunction`` (monic denominator) if one went in.  python-control represents an
        improper transfer function too (``tf2ss`` refuses it).

    Raises
    ------
    InvalidArgument
        An argument that cannot be read as a transfer function.
    NonRationalError, WrongSymbolError
        An argument that is not a rational function of ``s`` alone.
    ImproperTransferFunctionError
        ``P`` or ``R_d`` improper; or ``C_0`` improper and ``improper="raise"``.
    InvalidValue
        If the quantity is identically undefined for these arguments (its denominator vanishes), or
        ``improper`` is not one of the three words.

    Warns
    -----
    ImproperControllerWarning
        ``C_0`` improper and ``improper="warn"``; the warning keeps ``expr`` and ``relative_degree``.

    Examples
    --------
    >>> import sympy as sp
    >>> s = sp.Symbol("s")
    >>> cancellation_controller(1/s**2, 1/(s**2 + 10))
    10
    >>> cancellation_controller(1/(s**2 + s), 1/(s + 10), improper="ignore")     # Section 8.3
    10 - s**2
    """
    C0 = _closed_form(C_0, P=P, R_d=R_d)
    C0 = improper_result(C0, "the cancellation controller C = -K^C (3.26)", improper,
                         note="BIBO stability needs K^C proper (Section 3.4); Proposition IV.7 of Freudenberg "
                              "et al. (2003) gives a strictly proper approximation over a finite bandwidth")
    return like_inputs(C0, P, R_d)


def generalized_plant_haptic(P: TransferFunctionLike, R_d: TransferFunctionLike) -> TransferMatrixOut:
    """The generalized plant ``G`` of Fig. 2.3, solved from the signal equations; compare (2.9).

    Parameters
    ----------
    P : TransferFunctionLike
        Haptic device (2.1).
    R_d : TransferFunctionLike
        Virtual environment (2.3).

    Returns
    -------
    sympy.Matrix or control.TransferFunction
        ``[[G_zw, G_zu], [G_yw, G_yu]]``: the responses of ``z`` (2.8) and ``y`` to ``w = f`` and ``u``;
        a 2x2 python-control ``TransferFunction`` if a python-control system went in.

    Raises
    ------
    InvalidArgument
        An argument that cannot be read as a transfer function.
    NonRationalError, WrongSymbolError
        An argument that is not a rational function of ``s`` alone.
    ImproperTransferFunctionError
        ``P`` or ``R_d`` improper: a device and an environment must be proper
        (:func:`~hapticsym.derivations.validation.as_block`, as for the numeric kernels).
    InvalidValue
        If the quantity is identically undefined for these arguments (its denominator vanishes).

    Examples
    --------
    >>> import sympy as sp
    >>> s = sp.Symbol("s")
    >>> generalized_plant_haptic(1/s**2, 1)
    Matrix([
    [-(s - 1)*(s + 1)/s**2, s**(-2)],
    [              s**(-2), s**(-2)]])
    """
    entries = [[G_zw, G_zu], [G_yw, G_yu]]
    return like_inputs(sp.Matrix([[_closed_form(e, P=P, R_d=R_d) for e in row] for row in entries]), P, R_d)
