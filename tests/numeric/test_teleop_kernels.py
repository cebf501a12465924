"""Teleoperation kernels (Chapters 5-6) against 50-digit mpmath and a numeric solve of the signal equations.

Route 1 (mpmath, 50 digits, the kernel's expression at its own float inputs) has the tolerance of
:mod:`tests.numeric.test_kernels_verified`: ``64 eps (|ref| + scale)``.  Route 2 is independent of
the derivations: the signal equations of Fig. 5.1 (master, slave, controller (5.5), environment (5.4),
operator (5.3)) as a linear system at ``s = jw``, solved by ``numpy.linalg.solve``, with the controller
composed from the design parameters by (5.6) and ``C'_m``, ``C'_s`` from (5.7)-(5.8); tolerance
``1e-8 (|ref| + scale)``.  (python-control closes MIMO loops only through state space, which needs
slycot for a 2x2 transfer-function controller; the linear solve is the same computation without it.)
"""

from __future__ import annotations

import mpmath
import numpy as np
import pytest
from hypothesis import given

from hapticsym.checks.strategies import cases, grid
from hapticsym.derivations.errors import InvalidArgument, InvalidValue
from hapticsym.numeric import teleop_kernels as TK

from .reference import mp_reference, normalized_error, rounding_scale


def _solve(P_m, P_s, C, P_e=None, P_h=None):
    """Responses of Fig. 5.1 at one frequency: unknowns x_m, x_s, u_m, u_s, f_h, f_e; inputs f_h^*, f_e^*
    (or f_h, f_e when the operator or the environment is absent)."""
    (C_m, C_4), (C_1, C_s) = C
    # rows: x_m - P_m u_m - P_m f_h = 0, x_s - P_s u_s - P_s f_e = 0, u - C x = 0, human, environment
    M = np.zeros((6, 6), dtype=complex)
    rhs = np.zeros((6, 2), dtype=complex)
    M[0, [0, 2, 4]] = 1, -P_m, -P_m
    M[1, [1, 3, 5]] = 1, -P_s, -P_s
    M[2, [0, 1, 2]] = -C_m, -C_4, 1
    M[3, [0, 1, 3]] = -C_1, -C_s, 1
    if P_h is None:      # f_h is an input
        M[4, 4] = 1
        rhs[4, 0] = 1
    else:                # f_h = -x_m/P_h + f_h^*
        M[4, [0, 4]] = 1 / P_h, 1
        rhs[4, 0] = 1
    if P_e is None:
        M[5, 5] = 1
        rhs[5, 1] = 1
    else:                # f_e = -x_s/P_e + f_e^*
        M[5, [1, 5]] = 1 / P_e, 1
        rhs[5, 1] = 1
    X = np.linalg.solve(M, rhs)         # rows: signals, columns: the two inputs
    _COND[0] = np.linalg.cond(M) * np.abs(X).max()      # forward-error scale of the solve
    return X


_COND = [0.0]


def _composed(T_m, T_s, A, B, P_m, P_s):
    """(5.6) with C'_m, C'_s from (5.7)-(5.8)."""
    Cp_m = (P_m - T_m) / (P_m * T_m)
    Cp_s = (P_s - T_s) / (P_s * T_s)
    return ((-Cp_m - B, A * B), (B / A, -Cp_s - B))


def _values(tfs, w):
    with mpmath.workdps(50):
        try:
            return [complex(t(mpmath.mpc(0, w))) for t in tfs]
        except ZeroDivisionError:
            return None


def _check(name, args, value, independent, cond=None):
    """Route 1 within rounding; route 2 within 1e-8 of the kernel's scale plus the solve's forward error."""
    ref = mp_reference(name, args)
    sc = rounding_scale(name, args)
    if not (np.isfinite(sc) and sc < 1e10):
        return
    assert normalized_error(value, ref, sc) <= 1, (name, args, value, ref)
    solve = 64 * np.finfo(float).eps * (_COND[0] if cond is None else cond)
    assert abs(value - independent) <= 1e-8 * (abs(ref) + sc) + solve, (name, args, value, independent)


_HW = (("tf", None),) * 6 + (("frequency",),)


@given(batch=cases(_HW, batch=2))
def test_free_free_and_sensitivity_match_mpmath_and_the_signal_equations(batch):
    for *tfs, w in batch:
        v = _values(tfs, w)
        if v is None or 0 in v[:2]:
            continue
        P_m, P_s, C_m, C_4, C_1, C_s = v
        C = ((C_m, C_4), (C_1, C_s))
        try:
            X = _solve(P_m, P_s, C)
        except np.linalg.LinAlgError:
            continue
        T = TK.free_free(P_m, P_s, [[C_m, C_4], [C_1, C_s]])
        S = TK.output_sensitivity(P_m, P_s, np.array([[C_m, C_4], [C_1, C_s]]))
        P = np.diag([P_m, P_s])
        for i in range(2):
            for j in range(2):
                c = _COND[0]
                _check(f"free_free_{i + 1}{j + 1}", v, T[i, j], X[i, j], c)
                # (6.4): T_ff = S diag(P_m, P_s), so S = T_ff diag(P)^-1 from the same solve
                _check(f"output_sensitivity_{i + 1}{j + 1}", v, S[i, j], X[i, j] / P[j, j], c / abs(P[j, j]))


_DESIGN = (("tf", None),) * 8 + (("frequency",),)


@given(batch=cases(_DESIGN, batch=2))
def test_transparency_tracking_theta_star_match_mpmath_and_the_signal_equations(batch):
    for *tfs, w in batch:
        v = _values(tfs, w)
        if v is None or 0 in v:
            continue
        T_m, T_s, A, B, P_m, P_s, P_e, P_h = v
        C = _composed(T_m, T_s, A, B, P_m, P_s)
        try:
            Xt = _solve(P_m, P_s, C, P_e=P_e)             # Fig. 5.3: inputs f_h, f_e^*
            ct = _COND[0]
            Xk = _solve(P_m, P_s, C, P_e=P_e, P_h=P_h)    # Fig. 5.4: inputs f_h^*, f_e^*
            ck = _COND[0]
            Xf = _solve(P_m, P_s, C)                      # Fig. 5.2: inputs f_h, f_e
            cf = _COND[0]
        except np.linalg.LinAlgError:
            continue
        th, te = TK.transparency(T_m, T_s, P_e, B, A)
        _check("transparency_h", [T_m, T_s, P_e, B, A], th, (Xt[0, 0] - P_e) / P_e, ct / abs(P_e))
        _check("transparency_e", [T_m, T_s, P_e, B, A], te, (Xt[0, 1] - P_e) / P_e, ct / abs(P_e))
        ph, pe = TK.tracking(T_m, T_s, P_h, P_e, B, A)
        _check("tracking_h", [T_m, T_s, P_h, P_e, B, A], ph, Xk[0, 0] - Xk[1, 0], ck)
        _check("tracking_e", [T_m, T_s, P_h, P_e, B, A], pe, Xk[0, 1] - Xk[1, 1], ck)
        Tff = TK.teleoperator_free_free(T_m, T_s, B, A)
        S = TK.teleoperator_sensitivity(T_m, T_s, P_m, P_s, B, A)
        for i in range(2):
            for j in range(2):
                e = f"{i + 1}{j + 1}"
                _check(f"teleoperator_free_free_{e}", [T_m, T_s, A, B], Tff[i, j], Xf[i, j], cf)
                _check(f"teleoperator_sensitivity_{e}", [T_m, T_s, A, B, P_m, P_s], S[i, j],
                       Xf[i, j] / (P_m, P_s)[j], cf / abs((P_m, P_s)[j]))
        # Theta* (5.20) against the text's other form (5.21), -P_e/(T_ms + P_e), T_ms = T_m T_s/(T_m + T_s)
        if T_m + T_s != 0:
            ts = TK.theta_star(T_m, T_s, P_e)
            t_ms = T_m * T_s / (T_m + T_s)
            sc = rounding_scale("theta_star", [T_m, T_s, P_e])
            if np.isfinite(sc) and sc < 1e10:
                assert normalized_error(ts, mp_reference("theta_star", [T_m, T_s, P_e]), sc) <= 1
                assert abs(ts + P_e / (t_ms + P_e)) <= 1e-8 * (abs(ts) + sc)


@given(batch=cases((("tf", None),) * 4 + (("frequency",), ("grid", 0.05, 2), ("grid", 0, 1)), batch=2))
def test_proposition_621_bound_holds_and_is_tight(batch):
    """If |Theta*| <= eps for every |P_e| <= m, then |S*| >= (6.8); with m at the edge of the class it is equality."""
    phases = np.exp(1j * np.linspace(0, 2 * np.pi, 721))
    for T_m, T_s, P_m, P_s, w, eps, frac in batch:
        v = _values((T_m, T_s, P_m, P_s), w)
        if v is None or 0 in v or v[0] + v[1] == 0:
            continue
        tm, ts, pm, ps = v
        eps = float(eps)
        t_ms = tm * ts / (tm + ts)
        m_edge = abs(t_ms) * eps / (1 + eps)
        m = m_edge * float(frac) if frac > 0 else m_edge
        if m == 0:
            continue
        # the hypothesis, checked numerically over the class (magnitudes up to m, every phase)
        worst = max(np.abs(TK.theta_star(tm, ts, r * m * phases)).max() for r in (0.5, 1.0))
        assert worst <= eps * (1 + 1e-9)
        S = np.abs(TK.s_star(tm, ts, pm, ps))
        bound = TK.sensitivity_bound(pm, ps, m, eps)
        assert np.all(S >= bound * (1 - 1e-12))
        edge = TK.sensitivity_bound(pm, ps, m_edge, eps)
        np.testing.assert_allclose(S, edge, rtol=1e-12)


def test_proposition_621_bound_values_and_bad_input():
    b = TK.sensitivity_bound(np.array([1.0, 2.0]), 0.5, 1.0, 0.5)
    assert b.shape == (2, 2, 2)
    np.testing.assert_allclose(b[0], [[3, 6], [3, 6]])
    np.testing.assert_allclose(b[1], [[1.5, 6], [1.5, 6]])
    with pytest.raises(InvalidValue, match="epsilon must be positive"):
        TK.sensitivity_bound(1.0, 1.0, 1.0, 0.0)
    with pytest.raises(InvalidValue, match="m must be positive"):
        TK.sensitivity_bound(1.0, 1.0, -1.0, 0.5)


def test_controller_layouts_and_bad_controller():
    C = np.array([[-1 + 0j, 1], [1, -1]])
    batch = np.broadcast_to(C, (3, 2, 2))
    a = TK.free_free(-1j, -1j, C)
    b = TK.free_free(-1j, -1j, batch)
    c = TK.free_free(-1j, -1j, np.moveaxis(batch, 0, -1))       # (2, 2, N) layout
    assert a.shape == (2, 2) and b.shape == (3, 2, 2) and c.shape == (3, 2, 2)
    np.testing.assert_allclose(b[1], a, rtol=4e-16, atol=0)   # the point loop (scalars) and the ufunc (batch) agree
    np.testing.assert_array_equal(c, b)
    with pytest.raises(InvalidArgument, match="2x2 controller"):
        TK.free_free(1, 1, [[1, 2, 3], [4, 5, 6]])
    with pytest.raises(InvalidArgument, match="2x2 controller"):
        TK.free_free(1, 1, 5)


def test_transparency_broadcasts_batches_of_designs_over_frequencies():
    w = np.logspace(-1, 2, 50)
    s = 1j * w
    B = np.array([[1e4], [1e6], [1e8]])
    T, P_e = 1 / (s**2 + s), 1 / (s**2 + s + 5)           # damped: no resonance with a real B
    th, te = TK.transparency(T, T, P_e, B)
    assert th.shape == te.shape == (3, 50)
    # a stiffer coupler approaches Theta* (5.18)-(5.19), the error falling like 1/B
    ts = TK.theta_star(T, T, P_e)
    for x in (th, te):
        err = np.abs(x - ts).max(axis=1)
        assert err[0] > 30 * err[1] > 900 * err[2]


def test_grid_strategy_is_shared():
    """The Prop. 6.2.1 test draws its specifications from the checks' strategy module (one source)."""
    assert grid(0.05, 2) is grid(0.05, 2)
