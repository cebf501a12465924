"""The generated point loops ``<kernel>__loop`` (numba, cached) and the complex quotient they divide with."""

from __future__ import annotations

import warnings

import numpy as np
import pytest

from hapticsym.derivations.errors import PoleOnAxisWarning
from hapticsym.numeric import _generated_kernels as G
from hapticsym.numeric import kernels as K
from hapticsym.numeric._backend import use_backend
from hapticsym.numeric._generated_kernels import KERNELS

from .reference import mp_reference, rounding_scale, rounding_scale_array

numba = pytest.importorskip("numba")
L = pytest.importorskip("hapticsym.numeric._loops_numba")


def _arrays(name: str, n: int, seed: int, spread: float = 0.0) -> list[np.ndarray]:
    meta = KERNELS[name]
    rng = np.random.default_rng(seed)
    out = []
    for a in meta["args"]:
        scale = 10.0 ** rng.uniform(-spread, spread, n)
        if a in meta["real_args"]:
            out.append(rng.uniform(0.05, 0.9, n))
        else:
            out.append(scale * (rng.normal(size=n) + 1j * rng.normal(size=n)))
    return out


@pytest.fixture(scope="module", params=sorted(KERNELS))
def name(request):
    return request.param


def test_loop_matches_numpy_body_and_python_loop(name):
    """The compiled loop (fast and careful pass), the generated body on numpy arrays and the generated loop
    run by Python agree to rounding, and the count returned is the number of non-finite values (0)."""
    arrays = _arrays(name, 300, abs(hash(name)) % 2**32)
    dtype = np.float64 if KERNELS[name]["real_output"] else np.complex128
    loop = L.point_loop(name)
    fast, careful, python = (np.empty(300, dtype) for _ in range(3))
    assert loop(*arrays, fast, False) == 0
    assert loop(*arrays, careful, True) == 0
    assert getattr(G, KERNELS[name]["loop"])(*arrays, python, True) == 0
    with np.errstate(all="ignore"):
        body = getattr(G, name)(*arrays)
    scale = np.abs(body) + rounding_scale_array(name, arrays)
    for got in (fast, careful, python):
        assert np.all(np.abs(got - body) <= 16 * np.finfo(float).eps * scale)


@pytest.mark.parametrize("which", ["distortion", "coupler_distortion", "transparency_h", "tracking_e"])
def test_kernel_on_wide_ranges_matches_50_digits(which):
    """Block values over 1e-40..1e40: the fast pass flags the quotients out of range, the careful pass
    (Smith's algorithm there) gives the 50-digit value to 1e-12 relative (against the rounding scale)."""
    arrays = _arrays(which, 400, 7, spread=40.0)
    with use_backend("numba"):
        got = K.evaluate_kernel(which, *arrays)
    with use_backend("numpy"):
        ref_np = K.evaluate_kernel(which, *arrays)
    for k in range(0, 400, 7):
        vals = [complex(a[k]) for a in arrays]
        ref = mp_reference(which, vals)
        scale = abs(ref) + rounding_scale(which, vals)
        assert abs(got[k] - ref) <= 1e-12 * scale
        assert abs(ref_np[k] - ref) <= 1e-12 * scale


def test_quotient_fast_pass_flags_and_careful_pass_divides_like_numpy():
    @numba.njit(error_model="numpy")
    def q(a, b, careful):
        return G._quotient(a, b, careful)

    cases = [(1e300 + 0j, 1e10 + 0j), (1e-200 + 0j, 1e-150 + 1e-150j), (3 + 4j, 1e80 - 2e80j),
             (1e-160 + 1e-160j, 2 + 1j), (0j, 1e-200 + 0j), (1 + 2j, 3 - 1j), (1 + 0j, complex(np.inf, 0))]
    with np.errstate(all="ignore"):
        for a, b in cases[:4]:
            assert np.isnan(q(a, b, False))                       # out of range: flagged for the careful pass
        for a, b in cases:
            want = np.complex128(a) / np.complex128(b)
            assert abs(q(a, b, True) - want) <= 4e-16 * abs(want)
        assert q(1 + 2j, 3 - 1j, False) == pytest.approx((1 + 2j) / (3 - 1j), rel=4e-16)
        z = q(1 + 1j, 0j, True)
        assert np.isinf(z.real) and np.isinf(z.imag)               # numpy's zero divisor: no exception
        assert np.isnan(q(0j, 0j, True))
        assert q(1.0, 2j, True) == -0.5j and q(3 + 4j, 2.0, True) == 1.5 + 2j and np.isinf(q(1.0, 0.0, False))


def test_loop_counts_non_finite_values():
    loop = L.point_loop("sensitivity")
    P = np.array([-1.0 + 0j, 1.0, np.nan])
    out = np.empty(3, complex)
    with np.errstate(all="ignore"):
        assert loop(P, np.ones(3, complex), out, True) == 2
    assert out[1] == 0.5


def test_scalars_and_arrays_mix_in_the_loop():
    P = np.array([-0.5 + 0j, 2.0, 1j])
    with use_backend("numba"):
        a = K.sensitivity(P, 1.0)
        b = K.sensitivity(P, np.ones(3))
        c = K.evaluate_kernel("sensitivity", P.reshape(1, 3), np.ones((1, 3), complex))
    np.testing.assert_allclose(a, 1 / (1 + P), rtol=4e-16)
    np.testing.assert_array_equal(a, b)
    np.testing.assert_array_equal(c[0], a)


def test_out_overlapping_an_input_keeps_the_diagnosis():
    """``out=`` may be an input: the result is computed aside first, so a pole is still found (inf + warning)."""
    for backend in ("numba", "numpy"):
        P = np.array([-1.0 + 0j, 1.0, 3.0])
        C = np.ones(3, complex)
        with use_backend(backend), warnings.catch_warnings(record=True) as rec:
            warnings.simplefilter("always")
            got = K.evaluate_kernel("sensitivity", P, C, out=P)
        assert got is P and np.isinf(P[0]) and P[1] == 0.5 and P[2] == 0.25
        assert any(issubclass(r.category, PoleOnAxisWarning) and "index [0]" in str(r.message) for r in rec)


def test_nan_input_and_overflow_are_diagnosed_by_the_loop_path():
    from hapticsym.derivations.errors import InvalidValue

    with use_backend("numba"), pytest.raises(InvalidValue, match="P is NaN at index 1"):
        K.sensitivity(np.array([1.0, np.nan, 2.0], dtype=complex), np.ones(3))
