"""The numeric layer's one validation module: what each validator accepts, refuses, and what it says."""

from __future__ import annotations

import subprocess
import sys

import numpy as np
import pytest

from hapticsym.derivations.errors import InvalidArgument, InvalidValue, ShapeMismatchError
from hapticsym.numeric import validation as V


@pytest.mark.parametrize(("call", "error", "match"), [
    pytest.param(lambda: V.as_array(None, "P"), InvalidArgument, "P = None is not a number", id="as_array-None"),
    pytest.param(lambda: V.as_array("1", "P"), InvalidArgument, "P = '1' is not a number", id="as_array-str"),
    pytest.param(lambda: V.as_array([[1], [1, 2]], "P"), InvalidArgument, "cannot be read", id="as_array-ragged"),
    pytest.param(lambda: V.as_array(np.array([object()]), "P"), InvalidArgument, "dtype object",
                 id="as_array-object-array"),
    pytest.param(lambda: V.as_array([], "P"), InvalidValue, r"P is empty \(shape \(0,\)\)", id="as_array-empty"),
    pytest.param(lambda: V.as_array([1, 2j], "M", real=True), InvalidValue, "M must be real", id="as_array-complex"),
    pytest.param(lambda: V.broadcast_shape([np.ones(2), np.ones(3)], ("P", "C")), ShapeMismatchError,
                 r"P \(2,\), C \(3,\)", id="broadcast-2-vs-3"),
    pytest.param(lambda: V.nonnegative_bound([1, -2], "M_S"), InvalidValue,
                 "M_S must be a non-negative magnitude bound, got np.float64.-2.0. at index 1", id="bound-negative"),
    pytest.param(lambda: V.nonnegative_bound(np.nan, "M_T"), InvalidValue, "M_T is NaN$", id="bound-nan-scalar"),
    pytest.param(lambda: V.positive_values([[1, 0]], "m", "Proposition 6.2.1"), InvalidValue,
                 r"m must be positive \(Proposition 6.2.1\), got .* at index \(0, 1\)", id="positive-zero-2d"),
    pytest.param(lambda: V.check_out([0j], (1,), np.complex128), InvalidArgument, "out must be a C-contiguous",
                 id="out-list"),
    pytest.param(lambda: V.check_out(np.empty((4, 2))[:, 0], (4,), np.float64), InvalidArgument,
                 "C-contiguous float64 array of shape", id="out-strided"),
    pytest.param(lambda: V.as_frequencies(1j), InvalidArgument, "pass w, not 1j", id="frequencies-complex"),
    pytest.param(lambda: V.as_frequencies([]), InvalidValue, "w is empty", id="frequencies-empty"),
    pytest.param(lambda: V.as_frequencies([1, np.nan]), InvalidValue, r"w\[1\] = nan", id="frequencies-nan"),
    pytest.param(lambda: V.as_frequencies([-1.0], allow_negative=False), InvalidValue, "negative frequencies",
                 id="frequencies-negative"),
    pytest.param(lambda: V.as_frequencies([1, 1], one_dimensional=True), InvalidValue, "strictly increasing",
                 id="frequencies-repeated"),
    pytest.param(lambda: V.as_frequencies([0, 1], positive=True), InvalidValue, r"w\[0\] = 0: a Bode plot",
                 id="frequencies-zero-positive"),
    pytest.param(lambda: V.as_frequencies([-1, 1], positive=True), InvalidValue, "negative frequencies",
                 id="frequencies-negative-positive"),
    pytest.param(lambda: V.grid_frequencies([[1.0]]), InvalidValue, "non-empty 1-D", id="grid-2d"),
    pytest.param(lambda: V.grid_frequencies([0.0, 1.0]), InvalidValue, "finite, positive", id="grid-zero"),
    pytest.param(lambda: V.positive_magnitudes([1, -1]), InvalidValue, "magnitudes must be a non-empty 1-D",
                 id="magnitudes-negative"),
    pytest.param(lambda: V.response_on_grid([1, 2], np.ones(3), "B"), InvalidValue, r"B has \(2,\) values for \(3,\)",
                 id="response-length"),
    pytest.param(lambda: V.response_on_grid([1j, np.inf], np.array([1.0, 2.0]), "B"), InvalidValue,
                 r"B is not finite at w = \[2.\] rad/s", id="response-inf"),
    pytest.param(lambda: V.bound_on_grid(-1, np.ones(2), "M_S"), InvalidValue, "M_S must be a non-negative bound",
                 id="bound-on-grid-negative"),
    pytest.param(lambda: V.real_number("x", "omega0"), InvalidValue, "omega0 = 'x' is not a real number",
                 id="real-str"),
    pytest.param(lambda: V.real_number(float("inf"), "l"), InvalidValue, "l = inf is not finite", id="real-inf"),
    pytest.param(lambda: V.positive_number(True, "epsilon"), InvalidValue, "epsilon must be a positive number",
                 id="positive-number-bool"),
    pytest.param(lambda: V.positive_number(np.ones(1), "epsilon"), InvalidValue, "positive number",
                 id="positive-number-array"),
    pytest.param(lambda: V.coefficient_pair(([1j], [1]), "P"), InvalidArgument, "num must be a 1-D sequence of real",
                 id="pair-complex-num"),
    pytest.param(lambda: V.coefficient_pair(([1], [np.inf]), "P"), InvalidValue, "den has non-finite",
                 id="pair-inf-den"),
    pytest.param(lambda: V.coefficient_pair(([1], [0, 0]), "P"), InvalidValue, "the denominator .* is zero",
                 id="pair-zero-den"),
    pytest.param(lambda: V.matrix_entries([[1, 2, 3], [4, 5, 6]], "C", "the 2x2 controller"), InvalidArgument,
                 r"C must be the 2x2 controller: .* got shape \(2, 3\)", id="matrix-2x3"),
    pytest.param(lambda: V.matrix_entries(3.0, "C", "the 2x2 controller"), InvalidArgument, "2x2 controller",
                 id="matrix-scalar"),
    pytest.param(lambda: V.matrix_entries(np.ones((2, 2, 2)), "C", "2x2"), InvalidArgument, "reads both as",
                 id="matrix-(2,2,2)-no-layout"),
    pytest.param(lambda: V.matrix_entries(np.ones((4, 2, 2)), "C", "2x2"), InvalidArgument, "pass layout='trailing'",
                 id="matrix-(4,2,2)-default"),
    pytest.param(lambda: V.matrix_layout("stack"), InvalidValue, "layout = 'stack'", id="layout-unknown"),
    pytest.param(lambda: V.matrix_result([np.ones(2), np.ones(3), 1, 1]), ShapeMismatchError, r"\(2,\), \(3,\)",
                 id="matrix-result-entries-do-not-broadcast"),
    pytest.param(lambda: V.complex_response(np.array([1.0, 2.0]), "P"), InvalidArgument,
                 r"P is a real array \(float64, \[1.0, 2.0\]\) where a complex frequency response is expected",
                 id="response-float-array"),
    pytest.param(lambda: V.complex_response([1, 2, 3], "P"), InvalidArgument, r"P is a real array \(int64",
                 id="response-int-list"),
    pytest.param(lambda: V.complex_response((0.5,), "B"), InvalidArgument, "np.asarray.x, dtype=complex.",
                 id="response-float-tuple-names-the-way-out"),
    pytest.param(lambda: V.response_on_grid(np.ones(2), np.array([1.0, 2.0]), "T_m"), InvalidArgument,
                 "T_m is a real array", id="response-on-grid-real"),
])
def test_bad_input(call, error, match):
    with pytest.raises(error, match=match):
        call()


def test_what_the_validators_return():
    assert V.as_array(2, "P").dtype == np.complex128 and V.as_array([1, 2], "M", real=True).dtype == np.float64
    np.testing.assert_array_equal(V.as_array(np.array([1 + 0j]), "M", real=True), [1.0])
    assert V.broadcast_shape([np.ones(3), np.ones((2, 1))], ("P", "C")) == (2, 3)
    assert V.flat_index(4, (2, 3)) == (1, 1) and V.flat_index(4, (6,)) == 4
    assert V.at_index(1, (3,)) == " at index 1" and V.at_index(0, ()) == ""
    np.testing.assert_array_equal(V.nonnegative_bound([0, np.inf], "M_S"), [0, np.inf])
    np.testing.assert_array_equal(V.as_frequencies([-1, 2]), [-1.0, 2.0])   # G(-jw) is meaningful
    np.testing.assert_array_equal(V.as_frequencies([np.inf], check_finite=False), [np.inf])
    assert V.bound_on_grid(None, np.ones(2), "M_S") is None
    np.testing.assert_array_equal(V.bound_on_grid(2, np.ones(3), "M_S"), [2.0, 2.0, 2.0])
    assert V.real_number("2.5", "omega0") == 2.5 and V.positive_number(2, "epsilon") == 2.0
    num, den = V.coefficient_pair((1, [0, 1, 2]), "P")
    np.testing.assert_array_equal(num, [1.0])
    np.testing.assert_array_equal(den, [1.0, 2.0])
    cube = np.arange(8).reshape(2, 2, 2)                        # reads both ways: the keyword decides
    assert [x.tolist() for x in V.matrix_entries(cube, "C", "2x2", "leading")] == [[0, 1], [2, 3], [4, 5], [6, 7]]
    assert [x.tolist() for x in V.matrix_entries(cube, "C", "2x2", "trailing")] == [[0, 4], [1, 5], [2, 6], [3, 7]]
    assert [x.tolist() for x in V.matrix_entries(np.arange(12).reshape(2, 2, 3), "C", "2x2")][1] == [3, 4, 5]
    assert V.matrix_entries([[-1, 1], [2, -3]], "C", "2x2") == [-1, 1, 2, -3]
    assert V.matrix_entries(np.eye(2), "C", "2x2", "trailing")[1] == 0      # one matrix: both layouts agree
    assert V.matrix_layout(None) == "leading"
    assert V.matrix_result([1, 2, 3, 4], "trailing").tolist() == [[1, 2], [3, 4]]
    assert V.matrix_result([np.zeros(3)] * 4).shape == (2, 2, 3)
    assert V.matrix_result([0] * 4, "trailing").shape == (2, 2)
    # frequency-response data: numbers (constant gains) and complex arrays pass; real arrays do not (above)
    for ok in (2.0, 3, np.float64(1.5), np.array(2.0), np.array([1.0, -2.0], dtype=complex), [1j, 2], (1 + 0j,)):
        assert V.complex_response(ok, "P") is ok
    np.testing.assert_array_equal(V.response_on_grid([2.0, 3.0], np.array([1.0, 2.0]), "m", magnitude=True), [2, 3])
    V.check_out(np.empty(3, dtype=complex), (3,), np.complex128)                    # a good buffer passes


def test_the_aliases_are_strings_and_the_module_imports_no_heavy_package():
    assert all(isinstance(a, str) for a in (V.RationalSystemLike, V.SystemLike, V.FrequencyResponseLike))
    code = ("import sys, hapticsym.numeric.validation; "
            "print(sorted(m for m in ('sympy', 'control', 'numba', 'matplotlib', 'hapticsym.derivations') "
            "if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]"


def test_numeric_modules_validate_through_this_module_only():
    """No numeric module keeps its own copy of a validator (the names it used to define are gone)."""
    from hapticsym.numeric import kernels, plot, rational, responses, teleop_kernels, teleoperation, tradeoffs

    for module, old in ((kernels, "_nonnegative"), (responses, "_pair"), (teleoperation, "_frequencies"),
                        (teleop_kernels, "_controller"), (plot, "_spec")):
        assert not hasattr(module, old), (module.__name__, old)
    assert kernels.as_array is V.as_array and responses.as_frequencies is V.as_frequencies
    assert rational.as_frequencies is V.as_frequencies and tradeoffs._number is V.real_number
