"""python-control in and out of the derivations (issue 16, items 10-12)."""

import control as ct
import numpy as np
import pytest
import sympy as sp

import hapticsym.derivations as hd
from hapticsym.derivations.errors import InvalidArgument
from hapticsym.derivations.models import coupler, interop
from hapticsym.derivations.models.coupler import coupler_from_hybrid, hybrid_from_coupler, spring_damper_coupler
from hapticsym.derivations.symbols import s


def test_conversions_are_public_in_derivations_and_still_in_coupler():
    assert hd.to_control is interop.to_control is coupler.to_control
    assert hd.from_control is interop.from_control is coupler.from_control


def test_from_control_reads_decimals_by_default_and_binary_on_request():
    G = ct.tf([1], [0.05, 0.8, 0])
    assert hd.from_control(G) == 1 / (s**2 / 20 + 4 * s / 5)
    assert hd.from_control(G, exact=True) == 1 / (sp.Rational(0.05) * s**2 + sp.Rational(0.8) * s)


def test_from_control_reads_state_space_exactly():
    G = ct.ss([[0, 1], [-2, -3]], [[0], [1]], [[1, 0]], [[0]])
    assert sp.cancel(hd.from_control(G) - 1 / (s**2 + 3 * s + 2)) == 0


ROUND = [("1/(2s+4)", 1 / (2 * s + 4), [0.5], [1.0, 2.0]),
         ("(3s+3)/(3s^2+6s)", (3 * s + 3) / (3 * s**2 + 6 * s), [1.0, 1.0], [1.0, 2.0, 0.0]),
         ("tf([2],[4,2]) in", ct.tf([2], [4, 2]), [0.5], [1.0, 0.5])]


@pytest.mark.parametrize(("given", "num", "den"), [r[1:] for r in ROUND], ids=[r[0] for r in ROUND])
def test_to_control_gives_a_monic_denominator(given, num, den):
    G = hd.to_control(given)
    np.testing.assert_array_equal(G.num[0][0], num)
    np.testing.assert_array_equal(G.den[0][0], den)


def test_a_state_space_device_goes_in_and_a_transfer_function_comes_out():
    P_ss = ct.ss([[0, 1], [0, -1]], [[0], [1]], [[1, 0]], [[0]])        # 1/(s^2 + s)
    H = hybrid_from_coupler(spring_damper_coupler(17, 1, 0), P_ss)
    exact = hybrid_from_coupler(spring_damper_coupler(17, 1, 0), 1 / (s**2 + s))
    assert isinstance(H, ct.TransferFunction) and (H.noutputs, H.ninputs) == (2, 2)
    np.testing.assert_allclose(H.num[0][0], [1.0])
    np.testing.assert_allclose(H.den[0][0], [1.0, 2.0, 17.0])            # monic: s^2 + 2 s + 17
    assert sp.cancel(exact[0, 0] - 1 / (s**2 + 2 * s + 17)) == 0
    assert isinstance(exact, sp.MatrixBase)                                # sympy in, sympy out


def test_a_transfer_function_coupler_round_trips_through_the_hybrid_matrix():
    P = ct.tf([1], [1, 1, 0])
    V = [[ct.tf([-1, -17], [1]), ct.tf([1, 17], [1])], [ct.tf([1, 17], [1]), ct.tf([-1, -17], [1])]]
    V_back = coupler_from_hybrid(hybrid_from_coupler(V, P), P)
    assert isinstance(V_back, ct.TransferFunction)
    np.testing.assert_allclose(V_back.num[0][1], [1.0, 17.0])
    np.testing.assert_allclose(V_back.den[0][1], [1.0])


LIKE = [("sympy in -> sympy out", (1 / s,), 1 / (2 * s + 2), sp.Basic),
        ("(num, den) in -> sympy out", ((1, [1, 0]),), 1 / (2 * s + 2), sp.Basic),
        ("tf in, parametric result -> sympy out", (ct.tf([1], [1, 0]),), sp.Symbol("k") / (s + 1), sp.Basic),
        ("tf in nested rows -> tf out", ([[ct.tf([1], [1, 0])]],), 1 / (2 * s + 2), ct.TransferFunction),
        ("ss in -> tf out", (ct.ss([[-1]], [[1]], [[1]], [[0]]),), 1 / (2 * s + 2), ct.TransferFunction)]


@pytest.mark.parametrize(("inputs", "result", "kind"), [r[1:] for r in LIKE], ids=[r[0] for r in LIKE])
def test_like_inputs_returns_the_kind_that_went_in(inputs, result, kind):
    assert isinstance(interop.like_inputs(result, *inputs), kind)


def test_a_python_control_coupler_of_the_wrong_shape_is_named():
    with pytest.raises(InvalidArgument, match="must be 2x2, got a python-control TransferFunction with 1 outputs"):
        hybrid_from_coupler(ct.tf([[[1], [1]]], [[[1, 1], [1, 2]]]), 1 / s)


BAD = [("MIMO StateSpace as P", ct.ss([[-1]], [[1, 1]], [[1]], [[0, 0]]), "SISO"),
       ("FRD as P", ct.frd([1, 2], [1, 2]), "not a rational system")]


@pytest.mark.parametrize(("P", "words"), [r[1:] for r in BAD], ids=[r[0] for r in BAD])
def test_bad_python_control_devices_raise_invalid_argument(P, words):
    with pytest.raises(InvalidArgument, match=words):
        hybrid_from_coupler(spring_damper_coupler(17, 1, 0), P)
