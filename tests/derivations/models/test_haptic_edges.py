"""Issue 16 items 3 and 11 for the haptic derivations: one rule on improper blocks, and the kind of the inputs out.

The rule (:func:`hapticsym.derivations.validation.as_block`, as the numeric kernels): the device ``P`` and the
environment ``R_d`` must be proper; a controller ``C`` may be improper; the derived cancellation controller is
returned even when improper, with an ``ImproperControllerWarning`` (``improper="raise"`` / ``"ignore"``).
"""

from __future__ import annotations

import re
import warnings

import control as ct
import numpy as np
import pytest
import sympy as sp
from sympy.physics.control import TransferFunction as SymPyTF

from hapticsym.derivations import (
    cancellation_controller,
    complementary_sensitivity,
    distortion,
    generalized_plant_haptic,
    open_loop_distortion,
    rendered_environment,
    sensitivity,
    tradeoff_severity,
)
from hapticsym.derivations.errors import ImproperControllerWarning, ImproperTransferFunctionError, InvalidValue
from hapticsym.derivations.symbols import s

DEVICE = 1 / (s**2 + s)

# (id: what was passed, call, words the ImproperTransferFunctionError must contain)
REFUSED = [
    ("distortion P=s (improper device)", lambda: distortion(s, 1, 1 / (s + 1)), "P = s has relative degree -1"),
    ("distortion R_d=s+1 (improper environment)", lambda: distortion(DEVICE, 1, s + 1), "R_d = s + 1"),
    ("rendered_environment P=s**2/(s+1)", lambda: rendered_environment(s**2 / (s + 1), 1), "P = s**2/(s + 1)"),
    ("sensitivity P=(num, den) pair s^2/(s+1)", lambda: sensitivity(([1, 0, 0], [1, 1]), 1), "relative degree -1"),
    ("complementary_sensitivity P=tf(s^2+1, s+1)",
     lambda: complementary_sensitivity(ct.tf([1, 0, 1], [1, 1]), 1), "a proper transfer function is required"),
    ("open_loop_distortion R_d=s**2", lambda: open_loop_distortion(DEVICE, s**2), "R_d = s**2"),
    ("tradeoff_severity P=s+2", lambda: tradeoff_severity(s + 2, 1), "P = s + 2"),
    ("cancellation_controller P=s (before solving)", lambda: cancellation_controller(s, 1 / (s + 1)), "P = s"),
    ("generalized_plant_haptic R_d=s", lambda: generalized_plant_haptic(DEVICE, s), "R_d = s"),
]


@pytest.mark.parametrize(("call", "words"), [r[1:] for r in REFUSED], ids=[r[0] for r in REFUSED])
def test_an_improper_device_or_environment_is_refused(call, words):
    with pytest.raises(ImproperTransferFunctionError, match=re.escape(words)):
        call()


# (id, call, exact result): an improper controller C is a controller (a PD term), accepted without comment
ACCEPTED = [
    ("rendered_environment C=s+30 (PD)", lambda: rendered_environment(DEVICE, s + 30), 1 / (s**2 + 2 * s + 30)),
    ("sensitivity C=s**2 (improper)", lambda: sensitivity(DEVICE, s**2), (s**2 + s) / (2 * s**2 + s)),
    ("distortion C=s+30, R_d proper", lambda: distortion(DEVICE, s + 30, 1 / (s + 1)),
     (s + 1) / (s**2 + 2 * s + 30) - 1),
]


@pytest.mark.parametrize(("call", "expected"), [r[1:] for r in ACCEPTED], ids=[r[0] for r in ACCEPTED])
def test_an_improper_controller_is_accepted_silently(call, expected):
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        got = call()
    assert sp.cancel(got - expected) == 0


SECTION_8_3 = (1 / (s**2 + s), 1 / (s + 10))          # C = R_d^-1 - P^-1 = -s^2 + 10, "not practical"


def test_a_proper_cancellation_controller_comes_without_warning():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert cancellation_controller(1 / s**2, 1 / (s**2 + 10)) == 10


def test_the_improper_cancellation_controller_of_section_8_3_is_returned_with_a_warning():
    with pytest.warns(ImproperControllerWarning, match=r"relative degree -2.*Freudenberg") as record:
        C = cancellation_controller(*SECTION_8_3)
    assert sp.expand(C) == 10 - s**2
    w = record[0].message
    assert w.relative_degree == -2 and sp.expand(w.expr) == 10 - s**2
    assert sp.cancel(distortion(*SECTION_8_3[:1], C, SECTION_8_3[1])) == 0    # it does cancel: Theta = 0


# (id, improper=..., expected: an exception type, or the result with no warning)
POLICY = [
    ("improper='raise' refuses -s^2+10", "raise", ImproperTransferFunctionError),
    ("improper='ignore' returns -s^2+10 silently", "ignore", 10 - s**2),
    ("improper='loud' is not a policy", "loud", InvalidValue),
    ("improper=None is not a policy", None, InvalidValue),
]


@pytest.mark.parametrize(("policy", "expected"), [r[1:] for r in POLICY], ids=[r[0] for r in POLICY])
def test_the_improper_policy_of_the_cancellation_controller(policy, expected):
    if isinstance(expected, type):
        with pytest.raises(expected, match="relative degree -2" if expected is ImproperTransferFunctionError
                           else "not one of"):
            cancellation_controller(*SECTION_8_3, improper=policy)
        return
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert sp.expand(cancellation_controller(*SECTION_8_3, improper=policy)) == expected


def test_the_improper_controller_comes_out_as_python_control_when_it_went_in():
    C = cancellation_controller(ct.tf([1], [1, 1, 0]), ct.tf([1], [1, 10]), improper="ignore")
    assert isinstance(C, ct.TransferFunction)
    np.testing.assert_allclose(C.num[0][0], [-1.0, 0.0, 10.0])
    np.testing.assert_allclose(C.den[0][0], [1.0])


P_SYM, C_SYM, R_SYM = 1 / (s**2 + s), 3 + s / 10, 1 / (s**2 + 2 * s + 4)
P_SS = ct.ss([[0, 1], [0, -1]], [[0], [1]], [[1, 0]], [[0]])      # 1/(s^2 + s), exactly
FUNCTIONS = [
    ("rendered_environment", rendered_environment, ("P", "C")),
    ("distortion", distortion, ("P", "C", "R_d")),
    ("open_loop_distortion", open_loop_distortion, ("P", "R_d")),
    ("sensitivity", sensitivity, ("P", "C")),
    ("complementary_sensitivity", complementary_sensitivity, ("P", "C")),
    ("tradeoff_severity", tradeoff_severity, ("P", "R_d")),
    ("cancellation_controller", lambda P, R_d: cancellation_controller(P, R_d, improper="ignore"), ("P", "R_d")),
]
# (id, how each block is given, the kind expected out)
KINDS = [
    ("sympy in -> sympy out", {"P": P_SYM, "C": C_SYM, "R_d": R_SYM}, sp.Basic),
    ("tf in -> tf out", {"P": ct.tf([1], [1, 1, 0]), "C": C_SYM, "R_d": R_SYM}, ct.TransferFunction),
    ("StateSpace P in -> tf out", {"P": P_SS, "C": C_SYM, "R_d": R_SYM}, ct.TransferFunction),
    ("sympy.physics.control in -> sympy out",
     {"P": SymPyTF(1, s**2 + s, s), "C": C_SYM, "R_d": SymPyTF(1, s**2 + 2 * s + 4, s)}, sp.Basic),
    ("(num, den) pairs in -> sympy out", {"P": (1, [1, 1, 0]), "C": ([1, 30], [10]), "R_d": (1, [1, 2, 4])}, sp.Basic),
]


@pytest.mark.parametrize("kind", [k[1:] for k in KINDS], ids=[k[0] for k in KINDS])
@pytest.mark.parametrize(("fn", "names"), [f[1:] for f in FUNCTIONS], ids=[f[0] for f in FUNCTIONS])
def test_every_haptic_function_returns_the_kind_that_went_in_with_the_same_value(fn, names, kind):
    given, out_kind = kind
    got = fn(*(given[n] for n in names))
    exact = fn(*({"P": P_SYM, "C": C_SYM, "R_d": R_SYM}[n] for n in names))
    assert isinstance(got, out_kind)
    if isinstance(got, ct.TransferFunction):
        assert got.den[0][0][0] == 1.0                                           # monic denominator
        w = np.array([0.3, 2.0, 17.0])
        ref = np.array([complex(exact.subs(s, 1j * x)) for x in w])
        np.testing.assert_allclose(got(1j * w), ref, rtol=1e-12)
    else:
        assert sp.cancel(got - exact) == 0


def test_the_generalized_plant_is_a_2x2_python_control_system_when_one_went_in():
    G = generalized_plant_haptic(ct.tf([1], [1, 0, 0]), 1)
    assert isinstance(G, ct.TransferFunction) and (G.noutputs, G.ninputs) == (2, 2)
    np.testing.assert_allclose(G.num[0][0], [-1.0, 0.0, 1.0])          # G_zw = 1/s^2 - 1 = -(s^2 - 1)/s^2
    np.testing.assert_allclose(G.den[0][0], [1.0, 0.0, 0.0])
    assert isinstance(generalized_plant_haptic(1 / s**2, 1), sp.MatrixBase)
