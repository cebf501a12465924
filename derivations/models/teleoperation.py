"""Force-reflecting teleoperation under position feedback (Chapters 5-6, Figs. 5.1-5.4).

Signal equations of Fig. 5.1 (all signals and blocks functions of ``s``)::

    x_m = P_m (u_m + f_h)                  master (5.1)
    x_s = P_s (u_s + f_e)                  slave (5.2)
    f_h = -x_m/P_h + f_h^*                 human operator (5.3), closed for tracking only
    f_e = -x_s/P_e + f_e^*                 environment (5.4)
    u_m = C_m x_m + C_4 x_s                controller (5.5): positive feedback u = C x
    u_s = C_1 x_m + C_s x_s

Models: the free-free dynamics (Fig. 5.2(a), inputs ``f_h, f_e``), the output sensitivity
(6.1) (an output disturbance ``d`` added to ``x = P u + d``), the transparency loop (Fig. 5.3,
environment closed, inputs ``f_h, f_e^*``) and the tracking loop (Fig. 5.4, operator and
environment closed, inputs ``f_h^*, f_e^*``).  The loop-transformed model of Fig. 5.2(b) with
(5.9) is written separately, so that the loop transformation itself is checked.

Two contexts:

* ``teleop_hardware`` -- primitives ``P_m, P_s, C_m, C_s, C_1, C_4, P_e, P_h`` (Sections 5.2, 6.2);
* ``teleoperator`` -- the design parameters ``T_m, T_s, A, B`` of (5.6)-(5.9) with ``P_m, P_s,
  P_e, P_h``: the controller is *composed* by (5.6), ``C'_m`` and ``C'_s`` are (5.7)-(5.8)
  solved for them, and every response is still solved from the hardware equations of Fig. 5.1.

Convention: ``A`` scales the generalized tracking error ``x_m - A x_s``; the coupler terms of
(5.9) are ``u'_m = -B (x_m - A x_s)`` and ``u'_s = (B/A)(x_m - A x_s)``.

The closed-loop maps :func:`free_free`, :func:`output_sensitivity`, :func:`transparency`,
:func:`tracking` and :func:`theta_star` are exact; they refuse improper hardware or environments
(:func:`~hapticsym.derivations.validation.as_block`, as the numeric kernels; controllers may be improper)
and return python-control (2x2: MIMO) when it went in (:func:`~hapticsym.derivations.models.interop.like_inputs`).
Their numeric twins in :mod:`hapticsym.numeric`
(the same names, parameters and order) evaluate the same expressions on frequency-response arrays.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from dataclasses import dataclass

import numpy as np
import sympy as sp

from hapticsym.derivations.algebra.rational import cancel, is_identically_zero
from hapticsym.derivations.errors import HypothesisViolation, InvalidArgument, InvalidValue
from hapticsym.derivations.models.context import Context, Definition, LimitOf, Response
from hapticsym.derivations.models.context_registry import get_context, register_context
from hapticsym.derivations.models.coupler import _matrix_arg
from hapticsym.derivations.models.interop import TransferFunctionOut, TransferMatrixOut, like_inputs
from hapticsym.derivations.models.signals import SignalModel
from hapticsym.derivations.symbols import s
from hapticsym.derivations.validation import TransferFunctionLike, TransferMatrixLike, as_block, as_transfer_function

__all__ = [
    "x_m", "x_s", "u_m", "u_s", "f_h", "f_e", "f_h_star", "f_e_star", "up_m", "up_s", "d_m", "d_s",
    "P_m", "P_s", "P_h", "P_e", "C_m", "C_s", "C_1", "C_4", "Cp_m", "Cp_s", "A", "B", "T_m", "T_s",
    "T_se", "T_mh", "T_ms", "Z_E", "z_Theta", "z_Phi", "Theta_h", "Theta_e", "Theta_star", "Phi_h", "Phi_e",
    "Theta_h_limit",
    "T_FF", "S_FF", "S_STAR", "T_FF_SHAPED", "X_TRANSPARENCY", "X_TRACKING", "CONTROLLER", "COMPOSITION",
    "FREE_FREE", "OUTPUT_SENSITIVITY", "TRANSPARENCY_LOOP", "TRACKING_LOOP", "SHAPED_FREE_FREE",
    "hardware_context", "teleoperator_context",
    "compose_controller", "decompose_controller", "Decomposition",
    "free_free", "output_sensitivity", "transparency", "tracking", "theta_star",
]

# ---------------------------------------------------------------- symbols (named as in the text)
x_m, x_s, u_m, u_s, f_h, f_e = sp.symbols("x_m x_s u_m u_s f_h f_e")
f_h_star, f_e_star = sp.Symbol("f_h^*"), sp.Symbol("f_e^*")
up_m, up_s = sp.Symbol("u'_m"), sp.Symbol("u'_s")
d_m, d_s = sp.symbols("d_m d_s")
P_m, P_s, P_h, P_e = sp.symbols("P_m P_s P_h P_e")
C_m, C_s, C_1, C_4 = sp.symbols("C_m C_s C_1 C_4")
Cp_m, Cp_s = sp.Symbol("C'_m"), sp.Symbol("C'_s")
A, B = sp.symbols("A B")
T_m, T_s = sp.symbols("T_m T_s")
T_se, T_mh, T_ms = sp.symbols("T_se T_mh T_ms")
Theta_h, Theta_e, Theta_star = sp.Symbol("Theta_h"), sp.Symbol("Theta_e"), sp.Symbol("Theta^*")
Phi_h, Phi_e = sp.symbols("Phi_h Phi_e")
#: ``lim Theta_h`` as ``|T_m|, |T_s| -> oo`` (Proposition 5.4.2)
Theta_h_limit = sp.Symbol("Theta_h^oo")
#: performance variables of transparency (5.13) and tracking (5.15)
z_Theta, z_Phi = sp.Symbol("z_Theta"), sp.Symbol("z_Phi")
#: the ratio whose magnitude is ``a`` of (5.23)
Z_E = sp.Symbol("P_e/T_ms")


def _matrix(name: str) -> sp.ImmutableMatrix:
    return sp.ImmutableMatrix(2, 2, [sp.Symbol(f"{name}{i}{j}") for i in (1, 2) for j in (1, 2)])


#: free-free dynamics (6.2): [x_m; x_s] = T_ff [f_h; f_e]
T_FF = _matrix("T_ff")
#: output sensitivity (6.1)
S_FF = _matrix("S_")
#: S as B -> oo (6.7)
S_STAR = _matrix("S^*_")
#: free-free dynamics of the loop-transformed model, Fig. 5.2(b)
T_FF_SHAPED = _matrix("T'_ff")
#: responses of Fig. 5.3: [x_m; x_s] = X [f_h; f_e^*] (5.10)
X_TRANSPARENCY = sp.ImmutableMatrix([[sp.Symbol("x_m/f_h"), sp.Symbol("x_m/f_e^*")],
                                     [sp.Symbol("x_s/f_h"), sp.Symbol("x_s/f_e^*")]])
#: responses of Fig. 5.4: [x_m; x_s] = X [f_h^*; f_e^*] (5.14)
X_TRACKING = sp.ImmutableMatrix([[sp.Symbol("x_m/f_h^*"), sp.Symbol("x_m/f_e^*|h")],
                                 [sp.Symbol("x_s/f_h^*"), sp.Symbol("x_s/f_e^*|h")]])
#: the controller of (5.5)
CONTROLLER = sp.ImmutableMatrix([[C_m, C_4], [C_1, C_s]])
#: the parameterization (5.6): each controller element in C'_m, C'_s, A, B
COMPOSITION = {C_m: -Cp_m - B, C_4: A * B, C_1: B / A, C_s: -Cp_s - B}

# ---------------------------------------------------------------- signal equations
_DEVICES = [sp.Eq(x_m, P_m * (u_m + f_h)), sp.Eq(x_s, P_s * (u_s + f_e))]
_CONTROL = [sp.Eq(u_m, C_m * x_m + C_4 * x_s), sp.Eq(u_s, C_1 * x_m + C_s * x_s)]
_HUMAN = sp.Eq(f_h, -x_m / P_h + f_h_star)
_ENVIRONMENT = sp.Eq(f_e, -x_s / P_e + f_e_star)

FREE_FREE = SignalModel("free_free", _DEVICES + _CONTROL, [x_m, x_s, u_m, u_s], [f_h, f_e])
OUTPUT_SENSITIVITY = SignalModel(
    "output_sensitivity",
    [sp.Eq(x_m, P_m * u_m + d_m), sp.Eq(x_s, P_s * u_s + d_s), *_CONTROL], [x_m, x_s, u_m, u_s], [d_m, d_s])
TRANSPARENCY_LOOP = SignalModel("transparency_loop", _DEVICES + _CONTROL + [_ENVIRONMENT],
                                [x_m, x_s, u_m, u_s, f_e], [f_h, f_e_star])
TRACKING_LOOP = SignalModel("tracking_loop", _DEVICES + _CONTROL + [_HUMAN, _ENVIRONMENT],
                            [x_m, x_s, u_m, u_s, f_h, f_e], [f_h_star, f_e_star])
#: Fig. 5.2(b): shaped master and slave with the coupler (5.9)
SHAPED_FREE_FREE = SignalModel(
    "shaped_free_free",
    [sp.Eq(x_m, T_m * (up_m + f_h)), sp.Eq(x_s, T_s * (up_s + f_e)),
     sp.Eq(up_m, -B * x_m + A * B * x_s), sp.Eq(up_s, B / A * x_m - B * x_s)],
    [x_m, x_s, up_m, up_s], [f_h, f_e])


def _responses(model: SignalModel, matrix: sp.ImmutableMatrix, outputs, inputs) -> dict:
    return {matrix[i, j]: Response(model, outputs[i], inputs[j]) for i in range(2) for j in range(2)}


def _common_quantities() -> dict:
    q = {}
    q.update(_responses(FREE_FREE, T_FF, (x_m, x_s), (f_h, f_e)))
    q.update(_responses(OUTPUT_SENSITIVITY, S_FF, (x_m, x_s), (d_m, d_s)))
    q.update(_responses(TRANSPARENCY_LOOP, X_TRANSPARENCY, (x_m, x_s), (f_h, f_e_star)))
    q.update(_responses(TRACKING_LOOP, X_TRACKING, (x_m, x_s), (f_h_star, f_e_star)))
    X, Y = X_TRANSPARENCY, X_TRACKING
    q[Theta_h] = Definition((X[0, 0] - P_e) / P_e, "(5.11)")
    q[Theta_e] = Definition((X[0, 1] - P_e) / P_e, "(5.12)")
    q[Phi_h] = Definition(Y[0, 0] - Y[1, 0], "(5.15): z_Phi = x_m - x_s")
    q[Phi_e] = Definition(Y[0, 1] - Y[1, 1], "(5.15): z_Phi = x_m - x_s")
    return q


@register_context("teleop_hardware")
def hardware_context() -> Context:
    """Context of Fig. 5.1 in the hardware controller ``C_m, C_s, C_1, C_4`` (Sections 5.2, 6.2).

    Returns
    -------
    Context
        Primitives ``P_m, P_s, C_m, C_s, C_1, C_4, P_e, P_h``; the free-free dynamics (6.2), the output
        sensitivity (6.1), the transparency (5.11)-(5.12) and tracking (5.15) responses solved from
        the signal equations (5.1)-(5.5).
    """
    return Context("teleop_hardware", primitives=(P_m, P_s, C_m, C_s, C_1, C_4, P_e, P_h),
                   quantities=_common_quantities(),
                   description="teleoperator (5.1)-(5.5): x = P(u + f), u = C x, f_h = -x_m/P_h + f_h^*, "
                               "f_e = -x_s/P_e + f_e^*")


@register_context("teleoperator")
def teleoperator_context() -> Context:
    """Context of the design parameters ``T_m, T_s, A, B`` (5.6)-(5.9), responses solved from Fig. 5.1.

    Returns
    -------
    Context
        Primitives ``T_m, T_s, A, B, P_m, P_s, P_e, P_h``; the controller composed by (5.6) with
        ``C'_m``, ``C'_s`` from (5.7)-(5.8), the responses of :func:`hardware_context`, ``T_ms``
        (5.22), ``Theta^*`` (5.20), ``S^*`` (6.7) and the loop-transformed model of Fig. 5.2(b).
    """
    q = _common_quantities()
    # (5.7)-(5.8) solved for the local feedback; the records (5.7)-(5.8) check that these solve them
    q[Cp_m] = Definition(1 / T_m - 1 / P_m, "(5.7) solved for C'_m")
    q[Cp_s] = Definition(1 / T_s - 1 / P_s, "(5.8) solved for C'_s")
    for sym, expr in COMPOSITION.items():
        q[sym] = Definition(expr, "(5.6)")
    # the motor commands (5.5) and what is left of them after the local feedback (Section 5.3.1)
    q[u_m] = Definition(C_m * x_m + C_4 * x_s, "(5.5)")
    q[u_s] = Definition(C_1 * x_m + C_s * x_s, "(5.5)")
    q[z_Theta] = Definition((X_TRANSPARENCY[0, 0] * f_h + X_TRANSPARENCY[0, 1] * f_e_star - P_e * (f_h + f_e_star))
                            / P_e, "Section 5.3.2: z_Theta = (x_m - x_m^(d))/P_e, x_m^(d) = P_e(f_h + f_e^*)")
    q[z_Phi] = Definition((X_TRACKING[0, 0] - X_TRACKING[1, 0]) * f_h_star
                          + (X_TRACKING[0, 1] - X_TRACKING[1, 1]) * f_e_star, "Section 5.3.3: z_Phi = x_m - x_s")
    q[up_m] = Definition(u_m + Cp_m * x_m, "Section 5.3.1: u_m = -C'_m x_m + u'_m")
    q[up_s] = Definition(u_s + Cp_s * x_s, "Section 5.3.1: u_s = -C'_s x_s + u'_s")
    q[T_se] = Definition(T_s * P_e / (T_s + P_e), "Section 5.3.2")
    q[T_mh] = Definition(T_m * P_h / (T_m + P_h), "Section 5.3.3")
    q[T_ms] = Definition(T_m * T_s / (T_m + T_s), "(5.22)")
    q[Theta_star] = Definition(T_m * T_se / (P_e * (T_m + T_se)) - 1, "(5.20)")
    q[Z_E] = Definition(P_e / T_ms, "(5.23): a = |P_e/T_ms|")
    q.update(_responses(SHAPED_FREE_FREE, T_FF_SHAPED, (x_m, x_s), (f_h, f_e)))
    for i in range(2):
        for j in range(2):
            q[S_STAR[i, j]] = LimitOf(S_FF[i, j], (B,), sp.oo, "(6.7): B -> oo")
    q[Theta_h_limit] = LimitOf(Theta_h, (T_m, T_s), sp.oo, "Proposition 5.4.2: |T_ms| -> oo")
    return Context("teleoperator", primitives=(T_m, T_s, A, B, P_m, P_s, P_e, P_h), quantities=q,
                   description="teleoperator in the design parameters (5.6): C = -diag(C'_m, C'_s) + "
                               "B [[-1, A], [1/A, -1]], T_m = P_m/(1 + P_m C'_m), T_s = P_s/(1 + P_s C'_s)")


# ---------------------------------------------------------------- design functions
def _controller_rows(C: TransferMatrixLike) -> list[list]:
    """The rows of the controller ``[[C_m, C_4], [C_1, C_s]]`` (5.5), or :class:`InvalidArgument`."""
    return _matrix_arg(C, "the controller [[C_m, C_4], [C_1, C_s]] (5.5)")


#: the parameters of (5.6), as symbols
_PARAMETERS = (Cp_m, Cp_s, A, B)


def compose_controller(Cp_m: TransferFunctionLike, Cp_s: TransferFunctionLike, A: TransferFunctionLike,
                       B: TransferFunctionLike) -> TransferMatrixOut:
    """The controller ``[[C_m, C_4], [C_1, C_s]]`` of the parameters ``C'_m, C'_s, A, B``, (5.6).

    Parameters
    ----------
    Cp_m : TransferFunctionLike
        Local feedback ``C'_m`` shaping the master (5.7).
    Cp_s : TransferFunctionLike
        Local feedback ``C'_s`` shaping the slave (5.8).
    A : TransferFunctionLike
        Asymmetry (motion scaling) of the virtual coupler (5.9), not identically zero.
    B : TransferFunctionLike
        Gain of the virtual coupler (5.9).

    Returns
    -------
    sympy.Matrix or control.TransferFunction
        The controller (5.5), entries cancelled (2x2 python-control if python-control went in).

    Raises
    ------
    InvalidArgument, InvalidTransferFunction
        An argument that is not a rational function of ``s``.
    HypothesisViolation
        If ``A`` is identically zero (``1/A`` appears in (5.6)).

    Examples
    --------
    >>> s = sp.Symbol("s")
    >>> compose_controller(-3*s/10, -6*s/5, 1, 150)
    Matrix([
    [3*s/10 - 150,         150],
    [         150, 6*s/5 - 150]])
    """
    vals = {sym: as_transfer_function(value, name)
            for sym, value, name in zip(_PARAMETERS, (Cp_m, Cp_s, A, B), ("C'_m", "C'_s", "A", "B"))}
    if is_identically_zero(vals[_PARAMETERS[2]]):
        raise HypothesisViolation("A is identically zero: the tracking error x_m - A x_s and 1/A in (5.6) "
                                  "need A finite and not identically zero")
    return like_inputs(sp.Matrix(2, 2, [cancel(CONTROLLER[i, j].xreplace(COMPOSITION).xreplace(vals))
                                        for i in range(2) for j in range(2)]), Cp_m, Cp_s, A, B)


@dataclass(frozen=True)
class Decomposition:
    """``C = -diag(C'_m, C'_s) + B [[-1, A], [1/A, -1]]`` (5.6); iterable as ``(C'_m, C'_s, A, B)``.

    Parameters
    ----------
    Cp_m : sympy.Basic
        Local feedback ``C'_m`` (5.7).
    Cp_s : sympy.Basic
        Local feedback ``C'_s`` (5.8).
    A : sympy.Basic
        Asymmetry of the virtual coupler (5.9).
    B : sympy.Basic
        Gain of the virtual coupler (5.9).
    """

    Cp_m: sp.Basic
    Cp_s: sp.Basic
    A: sp.Basic
    B: sp.Basic

    def __iter__(self) -> Iterator[sp.Basic]:
        """``C'_m, C'_s, A, B``, the order of :func:`compose_controller`'s parameters."""
        return iter((self.Cp_m, self.Cp_s, self.A, self.B))


def _rational_sqrt(expr: sp.Basic) -> sp.Basic | None:
    """A real rational ``r`` with ``r**2 = expr`` (positive leading coefficient), or None."""
    num, den = sp.fraction(cancel(expr, together=True))
    out = sp.Integer(1)
    for part, sign in ((num, 1), (den, -1)):
        coeff, factors = sp.factor_list(part, s)
        if not (coeff.is_rational or coeff.is_number) or coeff.is_negative:
            return None
        root = sp.sqrt(coeff)
        if not root.is_rational:
            return None
        out *= root ** sign
        for f, k in factors:
            if k % 2:
                return None
            out *= f ** (sign * k // 2)
    return out


def decompose_controller(C: TransferMatrixLike, sign: int = 1) -> Decomposition:
    """The parameters ``(C'_m, C'_s, A, B)`` of a controller, inverting (5.6) exactly.

    From (5.6), ``A B = C_4`` and ``B/A = C_1``: ``B**2 = C_1 C_4``, ``A = C_4/B``,
    ``C'_m = -C_m - B`` and ``C'_s = -C_s - B``.  The decomposition exists as rational
    transfer functions exactly when ``C_1 C_4`` is not identically zero *and* is the square
    of a real rational function; it is then unique up to the sign of ``(A, B)``, chosen by
    ``sign`` (``+1``: the leading coefficient of ``B`` is positive, a stiffness-like coupler).

    Parameters
    ----------
    C : TransferMatrixLike
        The controller ``[[C_m, C_4], [C_1, C_s]]`` (5.5).
    sign : {1, -1}, optional
        The sign of the leading coefficient of ``B``.

    Returns
    -------
    Decomposition
        Iterable as ``(C'_m, C'_s, A, B)``; composing it gives back ``C`` exactly (python-control in, out).

    Raises
    ------
    InvalidValue
        If ``sign`` is not +1 or -1.
    InvalidArgument
        If ``C`` is not 2x2.
    InvalidTransferFunction
        An entry that is not a rational function of ``s``.
    HypothesisViolation
        If ``C_1 C_4`` is identically zero, or not the square of a rational function (then
        ``A`` and ``B`` exist only frequency by frequency, ``B(jw) = +-sqrt(C_1 C_4)(jw)``).

    Examples
    --------
    >>> s = sp.Symbol("s")
    >>> tuple(decompose_controller([[3*s/10 - 150, 150], [150, 6*s/5 - 150]]))
    (-3*s/10, -6*s/5, 1, 150)
    """
    if sign not in (1, -1):
        raise InvalidValue(f"sign must be +1 or -1, got {sign!r}")
    rows = _controller_rows(C)
    c = {sym: as_transfer_function(rows[i][j], str(sym))
         for (i, j), sym in (((0, 0), C_m), ((0, 1), C_4), ((1, 0), C_1), ((1, 1), C_s))}
    prod = cancel(c[C_1] * c[C_4])
    if is_identically_zero(prod):
        raise HypothesisViolation(f"C_1 C_4 is identically zero (C_1 = {c[C_1]}, C_4 = {c[C_4]}): (5.6) needs "
                                  "both channel controllers not identically zero")
    root = _rational_sqrt(prod)
    if root is None:
        raise HypothesisViolation(
            f"C_1 C_4 = {sp.factor(prod)} is not the square of a real rational function: the parameters A, B of "
            "(5.6) are not rational transfer functions (they exist frequency by frequency only, B(jw) = "
            "+-sqrt(C_1(jw) C_4(jw)))")
    Bv = sign * root
    out = Decomposition(cancel(-c[C_m] - Bv), cancel(-c[C_s] - Bv), cancel(c[C_4] / Bv), cancel(Bv))
    back = compose_controller(*out)
    ok = all(is_identically_zero(back[i, j] - rows_ij) for (i, j), rows_ij in
             (((0, 0), c[C_m]), ((0, 1), c[C_4]), ((1, 0), c[C_1]), ((1, 1), c[C_s])))
    if not ok:  # pragma: no cover - guards the algebra above
        raise HypothesisViolation("the decomposition does not reproduce C")
    return Decomposition(*(like_inputs(x, C) for x in out))


# ---------------------------------------------------------------- closed-loop maps, exact
def _refuse_arrays(function: str, values: Sequence[object]) -> None:
    """Frequency-response arrays belong to the numeric twin: derivations are exact (and import no numeric code)."""
    for v in values:
        if isinstance(v, (np.ndarray, complex, float, np.number)) and not isinstance(v, bool):
            raise InvalidArgument(
                f"{function}() takes exact transfer functions (sympy expressions, integers, python-control "
                f"TransferFunction) and returns them exactly; got a {type(v).__name__}: floating-point values and "
                f"frequency-response arrays go to hapticsym.numeric.{function}() (the same parameters, in the same "
                "order); for an exact result pass 150 or sympy.Rational(3, 2) instead of 150.0 or 1.5")


def _evaluate(context: str, quantity: sp.Basic, prims: tuple, names: tuple,
              values: tuple[TransferFunctionLike, ...]) -> sp.Basic:
    """``quantity`` of ``context`` with the primitives replaced by transfer functions, exactly."""
    sub = {p: as_block(v, n) for p, n, v in zip(prims, names, values)}
    return sp.factor(cancel(get_context(context).expr(quantity).xreplace(sub)))


def _hardware(quantity: sp.Symbol, P_m_: TransferFunctionLike, P_s_: TransferFunctionLike,
              C: TransferMatrixLike) -> sp.Basic:
    """``quantity`` of the context ``teleop_hardware`` for the hardware and the controller (5.5)."""
    rows = _controller_rows(C)
    prims = (P_m, P_s, C_m, C_4, C_1, C_s)
    names = ("P_m", "P_s", "C_m", "C_4", "C_1", "C_s")
    vals = (P_m_, P_s_, rows[0][0], rows[0][1], rows[1][0], rows[1][1])
    return _evaluate("teleop_hardware", quantity, prims, names, vals)


def free_free(P_m: TransferFunctionLike, P_s: TransferFunctionLike, C: TransferMatrixLike) -> TransferMatrixOut:
    """Free-free dynamics ``T_ff`` (6.2)-(6.3): ``[x_m; x_s] = T_ff [f_h; f_e]``, solved from Fig. 5.2(a).

    Parameters
    ----------
    P_m : TransferFunctionLike
        Master (5.1).
    P_s : TransferFunctionLike
        Slave (5.2).
    C : TransferMatrixLike
        The controller ``[[C_m, C_4], [C_1, C_s]]`` (5.5), positive feedback ``u = C x``.

    Returns
    -------
    sympy.Matrix or control.TransferFunction
        2x2, entries exact and factored (a 2x2 python-control ``TransferFunction`` if one went in).

    Raises
    ------
    InvalidArgument
        A float, complex or array (a frequency response: use the numeric twin), an unreadable argument,
        or a ``C`` that is not 2x2.
    InvalidTransferFunction
        Not rational in ``s``; ``ImproperTransferFunctionError``: an improper ``P_m`` or ``P_s``.

    Examples
    --------
    >>> s = sp.Symbol("s")
    >>> free_free(1/s, 1/s, [[-1, 1], [1, -1]])[0, 0]
    (s + 1)/(s*(s + 2))
    """
    _refuse_arrays("free_free", (P_m, P_s, C))
    return like_inputs(sp.Matrix(2, 2, [_hardware(T_FF[i, j], P_m, P_s, C) for i in range(2) for j in range(2)]),
                       P_m, P_s, C)


def output_sensitivity(P_m: TransferFunctionLike, P_s: TransferFunctionLike,
                       C: TransferMatrixLike) -> TransferMatrixOut:
    """Output sensitivity ``S = (I - diag(P_m, P_s) C)^{-1}`` (6.1), solved from the signal equations.

    Parameters
    ----------
    P_m : TransferFunctionLike
        Master (5.1).
    P_s : TransferFunctionLike
        Slave (5.2).
    C : TransferMatrixLike
        The controller ``[[C_m, C_4], [C_1, C_s]]`` (5.5).

    Returns
    -------
    sympy.Matrix or control.TransferFunction
        2x2, entries exact and factored (python-control if it went in); ``T_ff = S diag(P_m, P_s)`` (6.4).

    Raises
    ------
    InvalidArgument
        A float, complex or array (a frequency response: use the numeric twin), an unreadable argument,
        or a ``C`` that is not 2x2.
    InvalidTransferFunction
        Not rational in ``s``; ``ImproperTransferFunctionError``: an improper ``P_m`` or ``P_s``.

    Examples
    --------
    >>> s = sp.Symbol("s")
    >>> output_sensitivity(1/s, 1/s, [[-1, 1], [1, -1]])[0, 0]
    (s + 1)/(s + 2)
    """
    _refuse_arrays("output_sensitivity", (P_m, P_s, C))
    return like_inputs(sp.Matrix(2, 2, [_hardware(S_FF[i, j], P_m, P_s, C) for i in range(2) for j in range(2)]),
                       P_m, P_s, C)


_DESIGN = (T_m, T_s, A, B, P_e, P_h)
_DESIGN_NAMES = ("T_m", "T_s", "A", "B", "P_e", "P_h")


def _design(quantity: sp.Symbol, values: tuple) -> sp.Basic:
    """``quantity`` of the context ``teleoperator`` for ``values`` (in :data:`_DESIGN` order), in their kind."""
    return like_inputs(_evaluate("teleoperator", quantity, _DESIGN, _DESIGN_NAMES, values), *values)


def transparency(T_m: TransferFunctionLike, T_s: TransferFunctionLike, P_e: TransferFunctionLike,
                 B: TransferFunctionLike, A: TransferFunctionLike = 1) -> tuple[TransferFunctionOut, ...]:
    """Distortion ``(Theta_h, Theta_e)`` (5.11)-(5.12) of the teleoperator with environment ``P_e``.

    Solved from Fig. 5.1 with the controller (5.6) composed from ``T_m, T_s, A, B``.

    Parameters
    ----------
    T_m : TransferFunctionLike
        Shaped master (5.7).
    T_s : TransferFunctionLike
        Shaped slave (5.8).
    P_e : TransferFunctionLike
        Environment (5.4).
    B : TransferFunctionLike
        Gain of the virtual coupler (5.9).
    A : TransferFunctionLike, optional
        Motion scaling of the virtual coupler (5.9), default 1.

    Returns
    -------
    (sympy.Basic, sympy.Basic)
        ``Theta_h`` (response to the operator's force) and ``Theta_e`` (to the environment's), exact
        (python-control ``TransferFunction`` if one went in).

    Raises
    ------
    InvalidArgument
        A float, complex or array (a frequency response: use the numeric twin), or an unreadable argument.
    InvalidTransferFunction
        Not rational in ``s``; ``ImproperTransferFunctionError``: an improper device or environment.

    Examples
    --------
    >>> s = sp.Symbol("s")
    >>> transparency(1/s, 1/s, 1, 10)[1]
    -s*(s + 21)/(s**2 + 21*s + 10)
    """
    _refuse_arrays("transparency", (T_m, T_s, P_e, B, A))
    return tuple(_design(q, (T_m, T_s, A, B, P_e, 1)) for q in (Theta_h, Theta_e))


def tracking(T_m: TransferFunctionLike, T_s: TransferFunctionLike, P_h: TransferFunctionLike,
             P_e: TransferFunctionLike, B: TransferFunctionLike,
             A: TransferFunctionLike = 1) -> tuple[TransferFunctionOut, ...]:
    """Tracking error responses ``(Phi_h, Phi_e)`` (5.15) with operator ``P_h`` and environment ``P_e``.

    Parameters
    ----------
    T_m : TransferFunctionLike
        Shaped master (5.7).
    T_s : TransferFunctionLike
        Shaped slave (5.8).
    P_h : TransferFunctionLike
        Operator (5.3).
    P_e : TransferFunctionLike
        Environment (5.4).
    B : TransferFunctionLike
        Gain of the virtual coupler (5.9).
    A : TransferFunctionLike, optional
        Motion scaling of the virtual coupler (5.9), default 1.

    Returns
    -------
    (sympy.Basic, sympy.Basic)
        ``Phi_h = (x_m - x_s)/f_h^*`` and ``Phi_e = (x_m - x_s)/f_e^*`` (5.30)-(5.31), exact
        (python-control ``TransferFunction`` if one went in).

    Raises
    ------
    InvalidArgument
        A float, complex or array (a frequency response: use the numeric twin), or an unreadable argument.
    InvalidTransferFunction
        Not rational in ``s``; ``ImproperTransferFunctionError``: an improper device or environment.

    Examples
    --------
    >>> s = sp.Symbol("s")
    >>> tracking(1/s, 1/s, 1/s, 1/s, 150)[0]
    1/(2*(s + 150))
    """
    _refuse_arrays("tracking", (T_m, T_s, P_h, P_e, B, A))
    return tuple(_design(q, (T_m, T_s, A, B, P_e, P_h)) for q in (Phi_h, Phi_e))


def theta_star(T_m: TransferFunctionLike, T_s: TransferFunctionLike, P_e: TransferFunctionLike) -> TransferFunctionOut:
    """``Theta^*`` (5.20) = (5.21), the limit of ``Theta_h`` and ``Theta_e`` as ``|B| -> oo`` with ``A = 1``.

    Parameters
    ----------
    T_m : TransferFunctionLike
        Shaped master (5.7).
    T_s : TransferFunctionLike
        Shaped slave (5.8).
    P_e : TransferFunctionLike
        Environment (5.4).

    Returns
    -------
    sympy.Basic or control.TransferFunction
        ``Theta^*``, exact and factored (python-control if it went in).

    Raises
    ------
    InvalidArgument
        A float, complex or array (a frequency response: use the numeric twin), or an unreadable argument.
    InvalidTransferFunction
        Not rational in ``s``; ``ImproperTransferFunctionError``: an improper device or environment.

    Examples
    --------
    >>> s = sp.Symbol("s")
    >>> theta_star(1/s, 1/s, 1)
    -2*s/(2*s + 1)
    """
    _refuse_arrays("theta_star", (T_m, T_s, P_e))
    return _design(Theta_star, (T_m, T_s, 1, 1, P_e, 1))
