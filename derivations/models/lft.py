"""The general control configuration (Fig. 2.2) as a linear fractional transformation.

Signal equations (Section 2.2, (2.6))::

    z = G_zw w + G_zu u
    y = G_yw w + G_yu u
    u = K y

The controller convention ``u = K y`` (no minus sign) is the one under which
the printed formula (2.7), ``T_zw = G_zw + G_zu K (1 - G_yu K)^{-1} G_yw``, is
the closed loop; :func:`lft` obtains it by solving the equations, for scalar
and for matrix blocks.  :func:`generalized_plant` reads the four blocks of G off
an open-loop block diagram (for the haptic loop this gives (2.9)).
"""

from __future__ import annotations

from collections.abc import Sequence

import sympy as sp

from hapticsym.derivations.errors import InvalidArgument
from hapticsym.derivations.models.interop import TransferFunctionOut, TransferMatrixOut, is_control_system, like_inputs
from hapticsym.derivations.models.signals import SignalModel
from hapticsym.derivations.validation import read_foreign

__all__ = ["lft", "gcc_model", "generalized_plant"]


def _entry(x: object, name: str) -> sp.Basic:
    """One block entry, read exactly; other symbols than ``s`` allowed (a parametric plant).

    A python-control or ``sympy.physics.control`` system or a ``(num, den)`` pair goes through
    :func:`~hapticsym.derivations.validation.read_foreign`, anything else through ``sympify``.
    """
    foreign = read_foreign(x, name)
    if foreign is not None:
        return foreign
    try:
        return sp.sympify(x)
    except (sp.SympifyError, TypeError, SyntaxError):
        raise InvalidArgument(f"{name} must be a sympy expression or matrix, got {x!r}", value=x) from None


def _as_matrix(x: object, name: str) -> sp.Matrix:
    """A block as a sympy Matrix.

    A sympy Matrix, nested rows (a tuple entry is a ``(num, den)`` pair), a flat list (a column), a
    MIMO python-control system (one entry per channel) or a scalar.
    """
    if isinstance(x, sp.MatrixBase):
        return sp.Matrix(x)
    if is_control_system(x) and (getattr(x, "ninputs", 1), getattr(x, "noutputs", 1)) != (1, 1):
        return sp.Matrix(x.noutputs, x.ninputs, lambda i, j: _entry(x[int(i), int(j)], f"{name}[{i}, {j}]"))
    if isinstance(x, (list, tuple)):
        if not x:
            raise InvalidArgument(f"{name} is empty; expected a matrix of transfer functions", value=x)
        if all(isinstance(r, (list, tuple)) for r in x):
            rows = [[_entry(e, f"{name}[{i}, {j}]") for j, e in enumerate(r)] for i, r in enumerate(x)]
            if len({len(r) for r in rows}) != 1:
                raise InvalidArgument(f"{name} has rows of different lengths {[len(r) for r in rows]}", value=x)
            return sp.Matrix(rows)
        return sp.Matrix([[_entry(e, f"{name}[{i}]")] for i, e in enumerate(x)])
    return sp.Matrix([[_entry(x, name)]])


def gcc_model(nz: int = 1, nw: int = 1, ny: int = 1, nu: int = 1, blocks=None,
              name: str = "general_control_configuration") -> tuple[SignalModel, dict]:
    """Signal model of Fig. 2.2 with block matrices of the given sizes.

    Parameters
    ----------
    nz, nw, ny, nu : int
        Numbers of performance outputs, exogenous inputs, measurements and controls.
    blocks : tuple (G_zw, G_zu, G_yw, G_yu, K) of matrices, optional
        Explicit blocks; symbolic entries are created when omitted.
    name : str
        The model's name (in messages).

    Returns
    -------
    (SignalModel, dict)
        The model of (2.6) closed with ``u = K y``, and a dict with the signal vectors ``z, y, u, w``.

    Raises
    ------
    InvalidArgument
        A size is not a positive integer, or a block has the wrong shape.
    """
    for v, nm in ((nz, "nz"), (nw, "nw"), (ny, "ny"), (nu, "nu")):
        if not isinstance(v, int) or v < 1:
            raise InvalidArgument(f"{nm} must be a positive integer, got {v!r}")
    zs = sp.symbols(f"z_gcc0:{nz}")
    ws = sp.symbols(f"w_gcc0:{nw}")
    ys = sp.symbols(f"y_gcc0:{ny}")
    us = sp.symbols(f"u_gcc0:{nu}")
    if blocks is None:
        Gzw = sp.Matrix(nz, nw, lambda i, j: sp.Symbol(f"Gzw_{i}{j}"))
        Gzu = sp.Matrix(nz, nu, lambda i, j: sp.Symbol(f"Gzu_{i}{j}"))
        Gyw = sp.Matrix(ny, nw, lambda i, j: sp.Symbol(f"Gyw_{i}{j}"))
        Gyu = sp.Matrix(ny, nu, lambda i, j: sp.Symbol(f"Gyu_{i}{j}"))
        Km = sp.Matrix(nu, ny, lambda i, j: sp.Symbol(f"K_{i}{j}"))
    else:
        Gzw, Gzu, Gyw, Gyu, Km = (_as_matrix(b, nm) for b, nm in zip(
            blocks, ("G_zw", "G_zu", "G_yw", "G_yu", "K")))
        expected = {"G_zw": (nz, nw), "G_zu": (nz, nu), "G_yw": (ny, nw), "G_yu": (ny, nu), "K": (nu, ny)}
        for b, nm in zip((Gzw, Gzu, Gyw, Gyu, Km), expected):
            if b.shape != expected[nm]:
                raise InvalidArgument(f"block {nm} has shape {b.shape}, expected {expected[nm]}")
    zv, wv, yv, uv = (sp.Matrix(v) for v in (zs, ws, ys, us))
    eqs = []
    eqs += [sp.Eq(a, b) for a, b in zip(zv, Gzw * wv + Gzu * uv)]
    eqs += [sp.Eq(a, b) for a, b in zip(yv, Gyw * wv + Gyu * uv)]
    eqs += [sp.Eq(a, b) for a, b in zip(uv, Km * yv)]
    model = SignalModel(name, eqs, list(zs) + list(ys) + list(us), list(ws))
    return model, {"z": zs, "w": ws, "y": ys, "u": us}


def lft(G: object, K: object, nz: int | None = None,
        nw: int | None = None) -> TransferFunctionOut | TransferMatrixOut:
    """Closed-loop map ``T_zw`` of the general control configuration, by solving (2.6) with ``u = K y``.

    Parameters
    ----------
    G : sympy Matrix, nested rows, or python-control system
        The generalized plant ``[[G_zw, G_zu], [G_yw, G_yu]]``; a 2x2 matrix of
        scalars, or a block matrix whose partition is given by ``nz`` and ``nw``.  Entries are
        sympy expressions (other symbols allowed: a parametric plant), numbers, SISO python-control
        or ``sympy.physics.control`` systems, or ``(num, den)`` pairs; a MIMO python-control
        ``TransferFunction``/``StateSpace`` is read channel by channel.
    K : expression, Matrix, or python-control system
        The generalized controller, ``u = K y`` (the same kinds of entries).
    nz, nw : int, optional
        Numbers of performance outputs and exogenous inputs (rows / columns of
        ``G_zw``); default: the scalar partition (1, 1) when ``G`` is 2x2, else
        inferred from the shape of ``K``.

    Returns
    -------
    sympy expression (scalar case) or Matrix, or control.TransferFunction
        ``T_zw``; for scalars this equals ``G_zw + G_zu K (1 - G_yu K)^{-1} G_yw`` (2.7).  A
        python-control ``TransferFunction`` (monic denominators) when a python-control system went
        in and the result has no symbol but ``s``
        (:func:`~hapticsym.derivations.models.interop.like_inputs`).

    Raises
    ------
    InvalidArgument
        If the shapes of ``G`` and ``K`` do not fit together, or an entry cannot be read (a MIMO
        entry, an FRD, an unparsable string).

    Examples
    --------
    >>> import sympy as sp
    >>> a, b, c, d, k = sp.symbols("a b c d k")
    >>> sp.factor(lft(sp.Matrix([[a, b], [c, d]]), k) - (a + b*k*c/(1 - d*k)))
    0
    """
    Gm = _as_matrix(G, "G")
    Km = _as_matrix(K, "K")
    nu, ny = Km.shape
    if nz is None or nw is None:
        nz = Gm.rows - ny
        nw = Gm.cols - nu
    if nz < 1 or nw < 1 or Gm.rows != nz + ny or Gm.cols != nw + nu:
        raise InvalidArgument(
            f"G of shape {Gm.shape} does not partition with K of shape {Km.shape} "
            f"(nz={nz}, nw={nw})"
        )
    blocks = (Gm[:nz, :nw], Gm[:nz, nw:], Gm[nz:, :nw], Gm[nz:, nw:], Km)
    model, sig = gcc_model(nz, nw, ny, nu, blocks=blocks, name="lft")
    T = sp.Matrix(nz, nw, lambda i, j: model.response(sig["z"][i], sig["w"][j]))
    return like_inputs(T[0, 0] if T.shape == (1, 1) else T, G, K)


def generalized_plant(model: SignalModel, exogenous: Sequence[sp.Symbol], control: Sequence[sp.Symbol],
                      performance: Sequence[sp.Symbol], measured: Sequence[sp.Symbol]) -> sp.Matrix:
    """Generalized plant ``G`` of an open-loop block diagram, as responses of its signal equations.

    Parameters
    ----------
    model : SignalModel
        The open-loop block diagram: the control signals are inputs of the model (the loop is open).
    exogenous : sequence of Symbol
        The exogenous inputs ``w`` (inputs of ``model``).
    control : sequence of Symbol
        The control inputs ``u`` (inputs of ``model``).
    performance : sequence of Symbol
        The performance outputs ``z`` (signals of ``model``).
    measured : sequence of Symbol
        The measured outputs ``y`` (signals of ``model``).

    Returns
    -------
    Matrix
        The block matrix ``[[G_zw, G_zu], [G_yw, G_yu]]`` (for the haptic loop, (2.9)).

    Raises
    ------
    InvalidArgument
        An exogenous or control signal is not an input of ``model``, or an output is not one of its signals.

    Examples
    --------
    >>> y, f, u, P = sp.symbols("y f u P")
    >>> plant = SignalModel("open", [sp.Eq(y, P * (f + u))], [y], [f, u])
    >>> generalized_plant(plant, [f], [u], [y], [y])
    Matrix([
    [P, P],
    [P, P]])
    """
    ins = list(exogenous) + list(control)
    outs = list(performance) + list(measured)
    for x in ins:
        if x not in model.inputs:
            raise InvalidArgument(f"{x} is not an input of model {model.name!r}")
    return sp.Matrix(len(outs), len(ins), lambda i, j: sp.cancel(model.response(outs[i], ins[j])))
