"""Frequency-response data of the teleoperation tools: what is taken as a response and what is refused (issue 16.5).

A real-valued array where a complex response is expected is most often a magnitude with its phase lost;
the tools refuse it and name the way out.  Numbers are constant gains, complex arrays pass, values real on
purpose pass as a complex array, and the magnitudes ``m`` of Proposition 6.2.1 may be real.
"""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

from hapticsym.derivations.errors import InvalidArgument, InvalidValue, ShapeMismatchError
from hapticsym.numeric.teleoperation import (
    on_grid,
    sensitivity_lower_bound,
    transparency_diagram,
    worst_case_distortion,
)

s = sp.Symbol("s")
W = np.array([1.0, 2.0, 4.0])
MASS = -1 / W**2                          # 1/s^2 at s = jw: a response that is real on the axis


@pytest.mark.parametrize(("call", "error", "match"), [
    pytest.param(lambda: on_grid(np.abs(MASS), W, "T_m"), InvalidArgument,
                 r"T_m is a real array \(float64, \[1.0, 0.25, 0.0625\]\) where a complex frequency response",
                 id="on_grid-magnitudes-float64"),
    pytest.param(lambda: on_grid(MASS, W, "T_m"), InvalidArgument, r"dtype=complex", id="on_grid-real-on-purpose"),
    pytest.param(lambda: on_grid([1, 2, 3], W, "B"), InvalidArgument, r"B is a real array \(int64",
                 id="on_grid-int-list"),
    pytest.param(lambda: on_grid((1.0, 2.0, 3.0), W, "B"), InvalidArgument, "B is a real array",
                 id="on_grid-float-tuple"),
    pytest.param(lambda: on_grid(np.ones(2), W, "B"), InvalidValue, r"B has \(2,\) values for \(3,\) frequencies",
                 id="on_grid-length-before-kind"),
    pytest.param(lambda: transparency_diagram(np.abs(MASS), 1 / s**2, 100, None, W), InvalidArgument,
                 "T_m is a real array", id="diagram-T_m-magnitudes"),
    pytest.param(lambda: transparency_diagram(1 / s**2, 1 / s**2, 100, np.ones(3), W), InvalidArgument,
                 "P_e is a real array", id="diagram-P_e-magnitudes"),
    pytest.param(lambda: sensitivity_lower_bound(np.abs(MASS), 1 / s, 1.0, 0.5, W), InvalidArgument,
                 "P_m is a real array", id="bound-P_m-magnitudes"),
    pytest.param(lambda: sensitivity_lower_bound(1 / s, 1 / s, np.array([1.0, -1.0, 1.0]), 0.5, W), InvalidValue,
                 "m must be positive .* got .*-1.0.* at index 1", id="bound-m-negative-magnitude"),
    pytest.param(lambda: sensitivity_lower_bound(1 / s, 1 / s, -1.0, 0.5, W), InvalidValue, "m must be positive",
                 id="bound-m-negative-number"),
    pytest.param(lambda: sensitivity_lower_bound(1 / s, 1 / s, [1.0, 2.0], 0.5, W), InvalidValue,
                 r"m has \(2,\) values for \(3,\)", id="bound-m-wrong-length"),
    pytest.param(lambda: worst_case_distortion(np.ones(1), np.ones(1, complex), np.ones(1, complex), [1.0]),
                 InvalidArgument, "T_m is a real array", id="worst-T_m-real"),
    pytest.param(lambda: worst_case_distortion(np.ones(2, complex), np.ones(1, complex), np.ones(1, complex), [1.0]),
                 ShapeMismatchError, r"T_m \(2,\), T_s \(1,\)", id="worst-shapes-differ"),
])
def test_bad_response_data(call, error, match):
    with pytest.raises(error, match=match):
        call()


def test_what_stays_accepted_gives_the_systems_numbers():
    """A number is a constant gain; values real on purpose pass as complex; m may be real magnitudes."""
    np.testing.assert_array_equal(on_grid(2.0, W, "B"), [2, 2, 2])
    np.testing.assert_array_equal(on_grid(np.float64(2.0), W, "B"), [2, 2, 2])
    np.testing.assert_array_equal(on_grid(MASS.astype(complex), W, "T_m"), on_grid(1 / s**2, W, "T_m"))
    a = transparency_diagram(MASS.astype(complex), 1 / s**2, 100, None, W, magnitudes=[0.1, 1.0])
    b = transparency_diagram(1 / s**2, 1 / s**2, 100, None, W, magnitudes=[0.1, 1.0])
    np.testing.assert_array_equal(a.worst, b.worst)
    Pm = 1 / (s**2 + s)
    m_real = np.array([0.5, 1.0, 2.0])
    by_values = sensitivity_lower_bound(Pm, 1 / s, m_real, 0.5, W)
    by_complex = sensitivity_lower_bound(Pm, 1 / s, m_real * np.exp(1j * W), 0.5, W)     # |m| is what counts
    np.testing.assert_allclose(by_values, by_complex, rtol=1e-15)
    # (6.8): |S*_11| >= m (1 + eps)/(eps |P_m|) at each frequency, in the layout (2, 2, n)
    np.testing.assert_allclose(by_values[0, 0], m_real * 3 / np.abs(1 / ((1j * W) ** 2 + 1j * W)), rtol=1e-12)
    trailing = sensitivity_lower_bound(Pm, 1 / s, m_real, 0.5, W, layout="trailing")
    np.testing.assert_array_equal(trailing, np.moveaxis(by_values, -1, 0))
