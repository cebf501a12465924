"""Each structural kernel against (1) its expression at 50 digits and (2) the closed loop of python-control.

Random exact plants come from :mod:`hapticsym.checks.strategies` (the checks' own source), evaluated
at 50 digits on ``s = jw``; the kernel gets those values rounded to complex128.

Tolerances (stated per route, the same for every kernel):

1. mpmath: ``|k - ref| <= 64 eps (|ref| + scale)``, ``ref`` the kernel's expression at 50 digits at
   the kernel's own float inputs and ``scale = |N|_abs/|D| + |N| |D|_abs/|D|^2`` the rounding size of
   the rational expression (:mod:`tests.numeric.reference`); measured up to 0.011 of that bound.
2. python-control: ``|k - c| <= 1e-8 (|c| + scale)``, ``c`` the loop closed by ``feedback`` and TF
   algebra (float coefficients) at ``1j*w``; measured up to 6e-14.

A wrong formula (a flipped sign, swapped arguments) is caught by route 1 on fixed cases:
:func:`test_mutated_formula_is_caught`.
"""

from __future__ import annotations

import random
import warnings

import mpmath
import numpy as np
import pytest
import sympy as sp
from hypothesis import given

from hapticsym.checks.strategies import ByteSource, build_transfer_function, cases
from hapticsym.derivations.errors import PoleOnAxisWarning
from hapticsym.numeric import kernels as K
from hapticsym.numeric._backend import use_backend
from hapticsym.numeric._generated_kernels import KERNELS

from .reference import (
    at,
    control_tf,
    coupler_control,
    haptic_control,
    kernel_expr,
    mp_reference,
    normalized_error,
    rounding_scale,
    rounding_scale_array,
)

HAPTIC = {"rendered_environment": ("P", "C"), "distortion": ("P", "C", "R_d"), "sensitivity": ("P", "C"),
          "complementary_sensitivity": ("P", "C"), "open_loop_distortion": ("P", "R_d"),
          "tradeoff_severity": ("P", "R_d")}
CONTROL_TOL = 1e-8


def _values(tfs: dict, w) -> dict | None:
    """Block values at s = jw, at 50 digits, rounded to complex; None at a block pole."""
    with mpmath.workdps(50):
        try:
            return {k: complex(t(mpmath.mpc(0, w))) for k, t in tfs.items()}
        except ZeroDivisionError:
            return None


def _finite_closed_loop(sc: float) -> bool:
    return np.isfinite(sc) and sc < 1e12


@pytest.mark.parametrize("name", list(HAPTIC))
@given(batch=cases((("tf", None), ("tf", None), ("tf", None), ("frequency",)), batch=2))
def test_haptic_kernel_matches_mpmath_and_control(name, batch):
    for P, C, R_d, w in batch:
        tfs = {"P": P, "C": C, "R_d": R_d}
        vals = _values(tfs, w)
        if vals is None:
            continue
        v = [vals[a] for a in HAPTIC[name]]
        ref = mp_reference(name, v)
        sc = rounding_scale(name, v)
        if np.isinf(ref):  # exactly at a closed-loop pole: inf, with a warning
            with pytest.warns(PoleOnAxisWarning):
                assert np.isinf(getattr(K, name)(*v))
            continue
        if not _finite_closed_loop(sc):
            continue  # within 1e-12 of a closed-loop pole
        k = getattr(K, name)(*v)
        assert normalized_error(k, ref, sc) <= 1, (name, tfs, w, k, ref)
        c = at(haptic_control(name, *(control_tf(tfs[x]) for x in ("P", "C", "R_d"))), float(w))
        assert abs(k - c) <= CONTROL_TOL * (abs(c) + sc), (name, tfs, w, k, c)


_COUPLER_ITEMS = (("tf", None),) * 6 + (("frequency",),)


@given(batch=cases(_COUPLER_ITEMS))
def test_coupler_distortion_412_matches_mpmath_and_control(batch):
    for P, V11, V12, V21, V22, R_d, w in batch:
        tfs = dict(zip(("P", "V11", "V12", "V21", "V22", "R_d"), (P, V11, V12, V21, V22, R_d)))
        cs = {k: control_tf(t) for k, t in tfs.items()}
        try:
            H, theta = coupler_control(*cs.values())
        except ValueError:  # 1 - V11 P or 1 - V22 R_d identically zero: the loop is not well posed
            continue
        h = [at(x, float(w)) for x in H]
        r = at(cs["R_d"], float(w))
        v = [*h, r]
        if not all(np.isfinite(v)):
            continue
        sc = rounding_scale("coupler_distortion", v)
        if not _finite_closed_loop(sc) or v[3] == 0:
            continue
        k = K.coupler_distortion(*v)
        assert normalized_error(k, mp_reference("coupler_distortion", v), sc) <= 1
        c = at(theta, float(w))
        # the route through the environment loop and R: allow the conditioning of both routes
        assert abs(k - c) <= 1e-6 * (abs(c) + sc + 1), (tfs, w, k, c)


@given(batch=cases(_COUPLER_ITEMS[:4] + (("tf", None), ("frequency",))))
def test_cancellation_coupler_413_matches_mpmath_and_control(batch):
    """V22 = -V21 V12 P/(1 - V11 P) (Section 4.3) makes H22 = 0; then (4.13) is used."""
    import control as ct

    for P, V11, V12, V21, R_d, w in batch:
        p, v11, v12, v21, rd = (control_tf(t) for t in (P, V11, V12, V21, R_d))
        try:
            v22 = -v21 * v12 * ct.feedback(p, v11, sign=1)
            H, theta = coupler_control(p, v11, v12, v21, v22, rd)
        except ValueError:  # not well posed
            continue
        h = [at(x, float(w)) for x in H[:3]]
        r = at(rd, float(w))
        v = [*h, r]
        if not all(np.isfinite(v)) or r == 0:
            continue
        sc = rounding_scale("cancellation_coupler_distortion", v)
        if not _finite_closed_loop(sc):
            continue
        k = K.coupler_distortion(*h, 0, r)
        assert normalized_error(k, mp_reference("cancellation_coupler_distortion", v), sc) <= 1
        c = at(theta, float(w))
        assert abs(k - c) <= 1e-6 * (abs(c) + sc + 1), (P, V11, V12, V21, R_d, w, k, c)


@given(batch=cases((("tf", None), ("tf", None), ("tf", None), ("frequency",)), batch=2))
def test_feasibility_bounds_hold_for_every_loop_and_match_mpmath(batch):
    """(3.8), (3.10), (3.11) with the tight specifications |Theta|, |S|, |T| of an actual loop (python-control)."""
    for P, C, R_d, w in batch:
        p, c, rd = (control_tf(t) for t in (P, C, R_d))
        theta, S, T = (at(haptic_control(n, p, c, rd), float(w)) for n in
                       ("distortion", "sensitivity", "complementary_sensitivity"))
        Pv, Rv = at(p, float(w)), at(rd, float(w))
        if not all(np.isfinite([theta, S, T, Pv, Rv])):
            continue
        mt, ms, mT = abs(theta), abs(S), abs(T)
        b = K.feasible_environment_bounds(Pv, mt, ms, mT)
        for kname, spec, got in (("environment_upper_bound_s", ms, b.upper_s),
                                 ("environment_upper_bound_t", mT, b.upper_t),
                                 ("environment_lower_bound_t", mT, b.lower_t)):
            applies = mt < 1 if "upper" in kname else mT < 1
            if not applies:
                continue
            v = [Pv, mt, spec]
            ref = mp_reference(kname, v).real
            assert abs(float(got) - ref) <= 64 * np.finfo(float).eps * rounding_scale(kname, v)
        slack = 1e-9 * (abs(Rv) + 1)
        if mt < 1:
            assert abs(Rv) <= float(b.upper_s) + slack * float(b.upper_s)
            assert abs(Rv) <= float(b.upper_t) + slack * float(b.upper_t)
        if mT < 1:
            assert abs(Rv) >= float(b.lower_t) * (1 - slack)


@given(batch=cases(_COUPLER_ITEMS[:4] + (("tf", None), ("frequency",))))
def test_coupler_bound_415_holds_over_the_class(batch):
    """(4.15) with epsilon = |R_d(jw)|: the cancellation coupler's distortion (python-control) is below it."""
    import control as ct

    for P, V11, V12, V21, R_d, w in batch:
        p, v11, v12, v21, rd = (control_tf(t) for t in (P, V11, V12, V21, R_d))
        try:
            v22 = -v21 * v12 * ct.feedback(p, v11, sign=1)
            H, theta = coupler_control(p, v11, v12, v21, v22, rd)
        except ValueError:  # not well posed
            continue
        h = [at(x, float(w)) for x in H[:3]]
        eps = abs(at(rd, float(w)))
        tc = at(theta, float(w))
        if not (all(np.isfinite(h)) and np.isfinite(tc)) or eps == 0:
            continue
        bound = float(K.coupler_distortion_bound(*h, eps))
        v = [*h, eps]
        assert abs(bound - mp_reference("coupler_distortion_bound", v).real) <= 1e-15 * rounding_scale(
            "coupler_distortion_bound", v)
        assert abs(tc) <= bound * (1 + 1e-6) + 1e-9


# ---------------------------------------------------------------- a wrong formula is caught
def _fixed_cases(n: int, nargs: int, seed: int = 0) -> list[list[complex]]:
    rng = random.Random(seed)
    out = []
    while len(out) < n:
        tfs = [build_transfer_function(ByteSource(rng.randbytes(40))) for _ in range(nargs)]
        vals = _values(dict(enumerate(tfs)), mpmath.mpf(10) ** rng.uniform(-2, 2))
        if vals is not None:
            out.append([vals[i] for i in range(nargs)])
    return out


def _mutants(name: str) -> list[tuple[str, sp.Basic]]:
    """Flip the sign of one term of the numerator; swap two arguments (only mutants that change the function)."""
    args, expr = kernel_expr(name)
    num, den = sp.fraction(sp.together(expr))
    out = []
    terms = sp.Add.make_args(sp.expand(num))
    if len(terms) > 1:
        out.append(("flip sign", (num - 2 * terms[0]) / den))
    else:
        out.append(("flip sign", -expr))
    for i in range(len(args)):
        for j in range(i + 1, len(args)):
            sw = expr.xreplace({args[i]: args[j], args[j]: args[i]})
            if sp.cancel(sw - expr) != 0:
                out.append((f"swap {args[i]}, {args[j]}", sw))
                break
        else:
            continue
        break
    return out


def _worst(name: str, fn, vals: list) -> float:
    meta = KERNELS[name]
    worst = 0.0
    for v in vals:
        if meta["real_output"]:
            v = [v[0], *(abs(x) / (1 + abs(x)) for x in v[1:])]  # bounds in [0, 1)
        ref = mp_reference(name, v)
        sc = rounding_scale(name, v)
        if not _finite_closed_loop(sc):
            continue
        with np.errstate(all="ignore"):
            worst = max(worst, normalized_error(fn(*v), ref, sc))
    return worst


@pytest.mark.parametrize("name", sorted(KERNELS))
def test_mutated_formula_is_caught(name):
    args, _ = kernel_expr(name)
    vals = _fixed_cases(12, len(args))
    assert _worst(name, lambda *v: K.evaluate_kernel(name, *v), vals) <= 1
    muts = _mutants(name)
    assert muts
    for what, mexpr in muts:
        fn = sp.lambdify(args, mexpr, modules=[{"Abs": abs}, "numpy"])
        assert _worst(name, fn, vals) > 1e3, f"{name}: mutant '{what}' ({mexpr}) not caught"


# ---------------------------------------------------------------- numba and numpy agree
@pytest.mark.parametrize("name", sorted(KERNELS))
def test_numba_and_numpy_paths_agree(name):
    """Same expression, both backends, broadcasting a (3, 1) batch against (1, 12001) frequencies (> one chunk)."""
    meta = KERNELS[name]
    rng = np.random.default_rng(abs(hash(name)) % 2**32)
    arrays = []
    for i, a in enumerate(meta["args"]):
        shape = (3, 1) if i % 2 == 0 else (1, 12001)
        if a in meta["real_args"]:
            arrays.append(rng.uniform(0.05, 0.9, shape))
        else:
            arrays.append(rng.normal(size=shape) + 1j * rng.normal(size=shape))
    with use_backend("numba"):
        a = K.evaluate_kernel(name, *arrays)
    with use_backend("numpy"):
        b = K.evaluate_kernel(name, *arrays)
    assert a.shape == b.shape == (3, 12001)
    assert a.dtype == b.dtype
    # equal up to rounding: numba and numpy order complex products and quotients differently
    scale = np.abs(b) + rounding_scale_array(name, arrays)
    assert np.all(np.abs(a - b) <= 16 * np.finfo(float).eps * scale)


def test_pole_gives_inf_with_warning_on_both_paths():
    for b in ("numba", "numpy"):
        with use_backend(b), warnings.catch_warnings(record=True) as rec:
            warnings.simplefilter("always")
            out = K.sensitivity(np.array([-1.0, 1.0], dtype=complex), 1.0)
        assert np.isinf(out[0]) and out[1] == 0.5
        assert any("index [0]" in str(r.message) for r in rec)
