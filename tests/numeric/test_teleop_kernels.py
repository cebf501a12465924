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
from hapticsym.derivations.errors import InvalidArgument, InvalidValue, ShapeMismatchError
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
    assert b.shape == (2, 2, 2)                                  # (2, 2, n): the matrix axes first
    np.testing.assert_allclose(b[:, :, 0], [[3, 6], [3, 6]])
    np.testing.assert_allclose(b[:, :, 1], [[1.5, 6], [1.5, 6]])
    with pytest.raises(InvalidValue, match="epsilon must be positive"):
        TK.sensitivity_bound(1.0, 1.0, 1.0, 0.0)
    with pytest.raises(InvalidValue, match="m must be positive"):
        TK.sensitivity_bound(1.0, 1.0, -1.0, 0.5)
    with pytest.raises(ShapeMismatchError, match=r"\(3,\), \(4,\), \(3,\), \(4,\)"):
        TK.sensitivity_bound(np.ones(3), np.ones(4), 1.0, 0.5)


def _hardware(n, seed=0):
    """Random hardware responses and a controller at n points: P_m, P_s (n,), C_m, C_4, C_1, C_s (n,)."""
    rng = np.random.default_rng(seed)
    return [rng.normal(size=n) + 1j * rng.normal(size=n) for _ in range(6)]


def _solved_free_free(P_m, P_s, entries):
    """T_ff at each point from the signal equations of Fig. 5.1 (independent of the kernels), shape (n, 2, 2)."""
    return np.array([_solve(pm, ps, ((cm, c4), (c1, cs)))[:2, :2]
                     for pm, ps, cm, c4, c1, cs in zip(P_m, P_s, *entries)])


def _frd(data, n):
    control = pytest.importorskip("control")
    return control.FrequencyResponseData(data, np.linspace(1.0, 2.0, n))


#: (id, how the controller is passed, layout keyword): every form must give the numbers of the signal equations
_FORMS = [
    ("array-(2,2,n)", lambda E, n: np.array([[E[0], E[1]], [E[2], E[3]]]), "leading"),
    ("array-(2,2,n)-default", lambda E, n: np.array([[E[0], E[1]], [E[2], E[3]]]), None),
    ("array-(n,2,2)-trailing", lambda E, n: np.moveaxis(np.array([[E[0], E[1]], [E[2], E[3]]]), -1, 0), "trailing"),
    ("nested-rows-of-arrays", lambda E, n: [[E[0], E[1]], [E[2], E[3]]], "leading"),
    ("nested-rows-default", lambda E, n: [[E[0], E[1]], [E[2], E[3]]], None),
    ("frd-2x2", lambda E, n: _frd(np.array([[E[0], E[1]], [E[2], E[3]]]), n), None),
]


@pytest.mark.parametrize("n", [1, 2, 3, 50], ids=lambda n: f"n={n}")
@pytest.mark.parametrize(("form", "layout"), [(f, lay) for _, f, lay in _FORMS], ids=[i for i, _, _ in _FORMS])
def test_every_controller_form_gives_the_signal_equations_numbers(form, layout, n):
    """Issue 16.1: (2, 2, n) is read as the matrix axes first for every n (n = 2 was read as (n, 2, 2))."""
    P_m, P_s, *E = _hardware(n)
    C = form(E, n)
    if n == 2 and layout is None and not hasattr(C, "omega"):
        with pytest.raises(InvalidArgument, match="reads both as"):      # (2, 2, 2): refused, never guessed
            TK.free_free(P_m, P_s, C)
        return
    T = TK.free_free(P_m, P_s, C, layout=layout)
    want = _solved_free_free(P_m, P_s, E)                                 # (n, 2, 2)
    got = T if layout == "trailing" else np.moveaxis(T, (0, 1), (-2, -1))
    assert T.shape == ((n, 2, 2) if layout == "trailing" else (2, 2, n))
    np.testing.assert_allclose(got, want, rtol=1e-9, atol=1e-9 * np.abs(want).max())
    S = TK.output_sensitivity(P_m, P_s, C, layout=layout)
    P = np.array([P_m, P_s]) if layout != "trailing" else np.array([P_m, P_s]).T[:, None, :]
    np.testing.assert_allclose(S * P, T, rtol=1e-12)                      # (6.4): T_ff = S diag(P_m, P_s)


def test_ragged_rows_broadcast_their_entries():
    P_m, P_s, C_m, _, _, C_s = _hardware(4)
    T = TK.free_free(P_m, P_s, [[C_m, 0], [0, C_s]])                     # a diagonal controller written out
    want = _solved_free_free(P_m, P_s, (C_m, np.zeros(4), np.zeros(4), C_s))
    np.testing.assert_allclose(np.moveaxis(T, (0, 1), (-2, -1)), want, rtol=1e-9)


def test_siso_frd_blocks_are_read_on_their_grid():
    P_m, P_s, *E = _hardware(5)
    C = np.array([[E[0], E[1]], [E[2], E[3]]])
    T = TK.free_free(_frd(P_m, 5), _frd(P_s, 5), _frd(C, 5))
    np.testing.assert_array_equal(T, TK.free_free(P_m, P_s, C))
    th = TK.transparency(_frd(P_m, 5), P_s, E[0], 1e3)[0]
    np.testing.assert_array_equal(th, TK.transparency(P_m, P_s, E[0], 1e3)[0])


_BAD_MATRICES = [
    pytest.param(lambda: TK.free_free(1, 1, np.zeros((2, 2, 2))), InvalidArgument,
                 r"shape \(2, 2, 2\), which reads both as \(2, 2, ...\).*layout='leading' or layout='trailing'",
                 id="(2,2,2)-without-layout"),
    pytest.param(lambda: TK.free_free(1, 1, np.zeros((2, 2, 3, 2, 2))), InvalidArgument, "reads both as",
                 id="(2,2,3,2,2)-without-layout"),
    pytest.param(lambda: TK.free_free(1, 1, np.zeros((5, 2, 2))), InvalidArgument,
                 r"shape \(5, 2, 2\), not \(2, 2, ...\).*pass layout='trailing'", id="(5,2,2)-default-layout"),
    pytest.param(lambda: TK.free_free(1, 1, np.zeros((2, 2, 5)), layout="trailing"), InvalidArgument,
                 r"not \(..., 2, 2\) as layout='trailing' says", id="(2,2,5)-layout-trailing"),
    pytest.param(lambda: TK.free_free(1, 1, np.zeros((5, 2, 2)), layout="leading"), InvalidArgument,
                 r"not \(2, 2, ...\)", id="(5,2,2)-layout-leading"),
    pytest.param(lambda: TK.free_free(1, 1, np.zeros((2, 2)), layout="numpy"), InvalidValue,
                 "layout = 'numpy'; expected 'leading'", id="layout-unknown-name"),
    pytest.param(lambda: TK.s_star(1, 1, 1, 1, layout=1), InvalidValue, "layout = 1", id="result-layout-int"),
    pytest.param(lambda: TK.free_free(1, 1, [[1, 2, 3], [4, 5, 6]]), InvalidArgument, "2x2 controller",
                 id="controller-2x3"),
    pytest.param(lambda: TK.free_free(1, 1, 5), InvalidArgument, "2x2 controller", id="controller-scalar"),
    pytest.param(lambda: TK.free_free(1, 1, [[1, 2], [3]]), InvalidArgument, "2x2 controller",
                 id="controller-ragged-row"),
    pytest.param(lambda: TK.free_free(1, 1, _frd(np.ones(3), 3)), InvalidArgument,
                 r"FRD data with 1 output\(s\) and 1 input\(s\)", id="controller-frd-siso"),
    pytest.param(lambda: TK.free_free(_frd(np.ones((2, 2, 3)), 3), 1, np.eye(2)), InvalidArgument,
                 "P_m is FRD data of shape .2, 2.; expected SISO", id="P_m-frd-mimo"),
    pytest.param(lambda: TK.free_free(_frd(np.ones(3), 3), 1,
                                      __import__("control").FrequencyResponseData(np.ones((2, 2, 3)), [1, 2, 4])),
                 ShapeMismatchError, "different frequency grids", id="frd-grids-differ"),
    pytest.param(lambda: TK.free_free(_frd(np.array([1, np.nan, 1]), 3), 1, np.eye(2)), InvalidValue,
                 "FRD data are NaN at w = 1.5", id="frd-nan"),
]


@pytest.mark.parametrize(("call", "error", "match"), _BAD_MATRICES)
def test_bad_2x2_arguments(call, error, match):
    with pytest.raises(error, match=match):
        call()


def _C(h, layout=None):
    """The controller of the responses h, in ``layout`` (the 2x2 argument takes the result's layout)."""
    C = np.array([[h[2], h[3]], [h[4], h[5]]])
    return np.moveaxis(C, (0, 1), (-2, -1)) if layout == "trailing" else C


#: every kernel with a 2x2 result: (id, call(h, layout)) on the six responses h of _hardware
_MATRIX_RESULTS = [
    ("free_free", lambda h, lay: TK.free_free(h[0], h[1], _C(h, lay), layout=lay)),
    ("output_sensitivity", lambda h, lay: TK.output_sensitivity(h[0], h[1], _C(h, lay), layout=lay)),
    ("teleoperator_free_free", lambda h, lay: TK.teleoperator_free_free(*h[:3], layout=lay)),
    ("teleoperator_sensitivity", lambda h, lay: TK.teleoperator_sensitivity(*h[:5], layout=lay)),
    ("s_star", lambda h, lay: TK.s_star(*h[:4], layout=lay)),
    ("sensitivity_bound", lambda h, lay: TK.sensitivity_bound(h[0], h[1], 1.0, 0.5, layout=lay)),
]


@pytest.mark.parametrize("call", [c for _, c in _MATRIX_RESULTS], ids=[i for i, _ in _MATRIX_RESULTS])
def test_every_2x2_result_has_the_documented_layout(call):
    """(2, 2) + points by default and with "leading", points + (2, 2) with "trailing"; [i, j, k] is entry
    (i, j) at point k (the value of the same call at that point alone)."""
    h = _hardware(3)
    leading, default, trailing = call(h, "leading"), call(h, None), call(h, "trailing")
    assert default.shape == leading.shape == (2, 2, 3) and trailing.shape == (3, 2, 2)
    np.testing.assert_array_equal(default, leading)
    for k in range(3):
        alone = call([x[k] for x in h], None)
        assert alone.shape == (2, 2)
        np.testing.assert_allclose(leading[:, :, k], alone, rtol=1e-14)
        np.testing.assert_allclose(trailing[k], alone, rtol=1e-14)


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
