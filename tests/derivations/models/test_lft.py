"""The general control configuration: the LFT is solved, not typed."""

from __future__ import annotations

import pytest
import sympy as sp
from hypothesis import given
from hypothesis import strategies as st

from hapticsym.derivations.errors import InvalidArgument
from hapticsym.derivations.models.haptic import MODEL_MATCHING_PLANT
from hapticsym.derivations.models.lft import generalized_plant, lft
from hapticsym.derivations.symbols import P, R_d, f, u, y, z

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
