"""Issue 16 items 3 and 11 for the teleoperation maps: improper hardware refused, improper controllers accepted,
python-control in -> python-control out (2x2 results: a MIMO ``TransferFunction``)."""

from __future__ import annotations

import re

import control as ct
import numpy as np
import pytest
import sympy as sp

from hapticsym.derivations.errors import ImproperTransferFunctionError
from hapticsym.derivations.models.teleoperation import (
    compose_controller,
    decompose_controller,
    free_free,
    output_sensitivity,
    theta_star,
    tracking,
    transparency,
)
from hapticsym.derivations.symbols import s

PM, PS = 1 / (s**2 + s), 1 / (2 * s**2 + s)
CTRL = [[-2, 1], [1, -3]]

# (id: what was passed, call, words of the ImproperTransferFunctionError)
REFUSED = [
    ("free_free P_m=s (improper master)", lambda: free_free(s, PS, CTRL), "P_m = s"),
    ("output_sensitivity P_s=s**2+1", lambda: output_sensitivity(PM, s**2 + 1, CTRL), "P_s = s**2 + 1"),
    ("transparency T_m=s+1", lambda: transparency(s + 1, PS, 1, 10), "T_m = s + 1"),
    ("transparency P_e=s (improper environment)", lambda: transparency(PM, PS, s, 10), "P_e = s"),
    ("tracking P_h=(num, den) s^2/(s+1)", lambda: tracking(PM, PS, ([1, 0, 0], [1, 1]), 1, 10), "P_h"),
    ("theta_star T_s=tf(s^2, 1)", lambda: theta_star(PM, ct.tf([1, 0, 0], [1]), 1), "T_s"),
]


@pytest.mark.parametrize(("call", "words"), [r[1:] for r in REFUSED], ids=[r[0] for r in REFUSED])
def test_improper_hardware_or_environment_is_refused(call, words):
    with pytest.raises(ImproperTransferFunctionError, match=re.escape(words)):
        call()


def test_improper_controllers_and_couplers_are_accepted():
    pd = [[sp.Rational(3, 10) * s - 150, 150], [150, sp.Rational(6, 5) * s - 150]]   # Section 5.5, C'_m = -0.3 s
    T = free_free(PM, PS, pd)
    assert sp.cancel(T[0, 0] - free_free(PM, PS, sp.Matrix(pd))[0, 0]) == 0
    theta_h = transparency(PM, PS, 1, 10 * s + 150)[0]                                # a PD coupler B
    assert theta_h.has(s)


def test_free_free_is_a_2x2_python_control_system_when_python_control_went_in():
    T = free_free(ct.tf([1], [1, 1, 0]), PS, CTRL)
    exact = free_free(PM, PS, CTRL)
    assert isinstance(T, ct.TransferFunction) and (T.noutputs, T.ninputs) == (2, 2)
    w = np.array([0.4, 3.0])
    for i in range(2):
        for j in range(2):
            assert T.den[i][j][0] == 1.0
            np.testing.assert_allclose(T[i, j](1j * w), [complex(exact[i, j].subs(s, 1j * x)) for x in w], rtol=1e-12)
    assert isinstance(exact, sp.MatrixBase)


# (id, call, the kind expected out)
KINDS = [
    ("transparency, tf T_m in -> tf out", lambda: transparency(ct.tf([1], [1, 1, 0]), PS, 1, 10)[1],
     ct.TransferFunction),
    ("tracking, StateSpace P_e in -> tf out",
     lambda: tracking(PM, PS, PM, ct.ss([[-1]], [[1]], [[1]], [[0]]), 150)[0], ct.TransferFunction),
    ("output_sensitivity, 2x2 tf controller in -> 2x2 tf out",
     lambda: output_sensitivity(PM, PS, ct.tf([[[-2], [1]], [[1], [-3]]], [[[1], [1]], [[1], [1]]])),
     ct.TransferFunction),
    ("theta_star, sympy in -> sympy out", lambda: theta_star(PM, PS, 1), sp.Basic),
    ("theta_star, (num, den) pair in -> sympy out", lambda: theta_star((1, [1, 1, 0]), PS, 1), sp.Basic),
    ("compose_controller, tf B in -> 2x2 tf out", lambda: compose_controller(0, 0, 1, ct.tf([150], [1])),
     ct.TransferFunction),
    ("compose_controller, sympy in -> sympy Matrix", lambda: compose_controller(0, 0, 1, 150), sp.MatrixBase),
]


@pytest.mark.parametrize(("call", "kind"), [r[1:] for r in KINDS], ids=[r[0] for r in KINDS])
def test_the_teleoperation_maps_return_the_kind_that_went_in(call, kind):
    assert isinstance(call(), kind)


def test_a_python_control_controller_decomposes_into_python_control_parameters():
    C = compose_controller(ct.tf([-3, 0], [10]), ct.tf([-6, 0], [5]), 1, 150)      # Section 5.5, design (b)
    assert isinstance(C, ct.TransferFunction) and (C.noutputs, C.ninputs) == (2, 2)
    d = decompose_controller(C)
    assert all(isinstance(x, ct.TransferFunction) for x in d)
    np.testing.assert_allclose(d.Cp_m.num[0][0], [-0.3, 0.0])
    np.testing.assert_allclose(d.B.num[0][0], [150.0])
