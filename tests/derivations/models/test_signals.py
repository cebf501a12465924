"""Signal models: symbolic and numeric solutions agree; bad models are refused."""

from __future__ import annotations

import mpmath
import pytest
import sympy as sp
from hypothesis import given
from hypothesis import strategies as st

from hapticsym.derivations.errors import DerivationError, InvalidArgument
from hapticsym.derivations.models.haptic import HAPTIC_LOOP, MODEL_MATCHING_LOOP, MODEL_MATCHING_PLANT
from hapticsym.derivations.models.signals import SignalModel
from hapticsym.derivations.symbols import C, K, P, R_d, f, n, u, y, z

_val = st.complex_numbers(min_magnitude=0.1, max_magnitude=10, allow_nan=False, allow_infinity=False)


def test_haptic_loop_responses():
    assert sp.simplify(HAPTIC_LOOP.response(y, f) - P / (1 + P * C)) == 0
    assert sp.simplify(HAPTIC_LOOP.response(y, n) + P * C / (1 + P * C)) == 0
    assert sp.simplify(HAPTIC_LOOP.response(u, f) + C * P / (1 + P * C)) == 0


@given(_val, _val, _val, _val)
def test_numeric_solution_matches_symbolic(p, c, r, k):
    vals = {P: mpmath.mpc(p), C: mpmath.mpc(c), R_d: mpmath.mpc(r), K: mpmath.mpc(k)}
    for model in (HAPTIC_LOOP, MODEL_MATCHING_PLANT, MODEL_MATCHING_LOOP):
        num = model.numeric_solution(vals)
        for i, sig in enumerate(model.signals):
            for j, inp in enumerate(model.inputs):
                val = sp.N(model.response(sig, inp).subs({P: p, C: c, R_d: r, K: k}), 30)
                if not val.is_finite:
                    continue
                sym = complex(val)
                assert abs(complex(num[i][j]) - sym) <= 1e-9 * (1 + abs(sym))


def test_singular_numeric_solution_raises():
    with pytest.raises(ZeroDivisionError):
        HAPTIC_LOOP.numeric_solution({P: mpmath.mpc(1), C: mpmath.mpc(-1), R_d: mpmath.mpc(1)})


def test_bad_models_are_refused():
    a, b = sp.symbols("a b")
    with pytest.raises(InvalidArgument, match="equations"):
        SignalModel("bad", [sp.Eq(a, b)], [a, b], [])
    singular = SignalModel("singular", [sp.Eq(a, a + f)], [a], [f])
    with pytest.raises(DerivationError, match="singular"):
        singular.response(a, f)
    with pytest.raises(InvalidArgument, match="not a signal"):
        HAPTIC_LOOP.response(z, f)
