"""The general control configuration: the LFT is solved, not typed."""

from __future__ import annotations

import control as ct
import numpy as np
import pytest
import sympy as sp
from hypothesis import given
from hypothesis import strategies as st

from hapticsym.derivations.errors import InvalidArgument
from hapticsym.derivations.models.haptic import MODEL_MATCHING_PLANT
from hapticsym.derivations.models.lft import generalized_plant, lft
from hapticsym.derivations.symbols import P, R_d, f, s, u, y, z

a, b, c, d, k = sp.symbols("a b c d k")


def test_scalar_lft_is_2_7():
    assert sp.simplify(lft(sp.Matrix([[a, b], [c, d]]), k) - (a + b * k * c / (1 - d * k))) == 0


def test_scalar_lft_rejects_wrong_formula():
    assert sp.simplify(lft(sp.Matrix([[a, b], [c, d]]), k) - (a + b * k * c / (1 + d * k))) != 0


_ints = st.integers(-4, 4)


@given(st.lists(_ints, min_size=16, max_size=16), st.lists(_ints, min_size=4, max_size=4))
def test_matrix_lft_matches_closed_formula(g, kk):
    G = sp.Matrix(4, 4, g)
    Km = sp.Matrix(2, 2, kk)
    G11, G12, G21, G22 = G[:2, :2], G[:2, 2:], G[2:, :2], G[2:, 2:]
    M = sp.eye(2) - G22 * Km
    if M.det() == 0:
        return
    expected = G11 + G12 * Km * M.inv() * G21
    assert (lft(G, Km) - expected).applyfunc(sp.simplify) == sp.zeros(2, 2)


def test_lft_shape_errors():
    with pytest.raises(InvalidArgument, match="partition"):
        lft(sp.Matrix([[a, b, c]]), k)
    with pytest.raises(InvalidArgument):
        lft("not a matrix", k)


def test_generalized_plant_of_fig_2_3_is_2_9():
    G = generalized_plant(MODEL_MATCHING_PLANT, [f], [u], [z], [y])
    expected = sp.Matrix([[P / R_d - 1, P / R_d], [P, P]])
    assert (G - expected).applyfunc(sp.simplify) == sp.zeros(2, 2)


# ---------------------------------------------------------------- issue 16 item 11: foreign blocks in, their kind out
_G_TF = ct.tf([[[1], [1]], [[1], [1]]], [[[1, 1], [1, 0]], [[1, 0], [1, 0, 0]]])     # [[1/(s+1), 1/s], [1/s, 1/s^2]]
_G_SYM = sp.Matrix([[1 / (s + 1), 1 / s], [1 / s, 1 / s**2]])

# (id, G, K, the kind expected out)
LFT_KINDS = [
    ("sympy G, sympy K -> sympy", _G_SYM, 2, sp.Basic),
    ("2x2 python-control G, integer K -> tf", _G_TF, 2, ct.TransferFunction),
    ("sympy G, python-control K -> tf", _G_SYM, ct.tf([2], [1]), ct.TransferFunction),
    ("rows with (num, den) pair entries -> sympy", [[(1, [1, 1]), (1, [1, 0])], [(1, [1, 0]), (1, [1, 0, 0])]], 2,
     sp.Basic),
    ("python-control G, symbolic K -> sympy (parametric)", _G_TF, k, sp.Basic),
]


@pytest.mark.parametrize(("G", "K", "kind"), [r[1:] for r in LFT_KINDS], ids=[r[0] for r in LFT_KINDS])
def test_lft_returns_the_kind_that_went_in(G, K, kind):
    got = lft(G, K)
    Kx = K if isinstance(K, sp.Basic) else sp.Integer(2)
    exact = sp.cancel(1 / (s + 1) + (1 / s) * Kx * (1 / s) / (1 - Kx / s**2))
    assert isinstance(got, kind)
    if isinstance(got, ct.TransferFunction):
        w = np.array([0.5, 3.0])
        np.testing.assert_allclose(got(1j * w), [complex(exact.subs(s, 1j * x)) for x in w], rtol=1e-12)
        assert got.den[0][0][0] == 1.0
    else:
        assert sp.cancel(got - exact) == 0


LFT_BAD = [
    ("an FRD entry", [[ct.frd([1, 2], [1, 2]), 1], [1, 1]], "not a rational system"),
    ("a MIMO tf entry", [[_G_TF, 1], [1, 1]], "SISO"),
    ("ragged rows [[a, b], [c]]", [[a, b], [c]], "rows of different lengths"),
    ("an empty list", [], "empty"),
    ("an unparsable string entry", [["1/(s", 1], [1, 1]], "must be a sympy expression"),
]


@pytest.mark.parametrize(("G", "words"), [r[1:] for r in LFT_BAD], ids=[r[0] for r in LFT_BAD])
def test_lft_bad_blocks_raise_invalid_argument(G, words):
    with pytest.raises(InvalidArgument, match=words):
        lft(G, k)
