"""Model contexts: symbolic and numeric evaluation agree, overrides and solutions work."""

from __future__ import annotations

import mpmath
import pytest
import sympy as sp
from hypothesis import given

from hapticsym.checks.strategies import cases
from hapticsym.derivations.errors import DerivationError, RegistryError
from hapticsym.derivations.models.context import FREE
from hapticsym.derivations.models.context_registry import get_context
from hapticsym.derivations.models.haptic import C_0
from hapticsym.derivations.models.numeric_env import NumericEnv, mobius_root
from hapticsym.derivations.symbols import K_C, C, Gamma, K, P, R, R_d, S, T, T_zw, Theta, s

HAPTIC = get_context("haptic")


def test_haptic_quantities_are_solved():
    assert sp.simplify(HAPTIC.expr(R) - P / (1 + P * C)) == 0
    assert HAPTIC.expr(K) == -C
    assert sp.simplify(HAPTIC.expr(K_C) - (1 / P - 1 / R_d)) == 0
    assert sp.simplify(HAPTIC.expr(C_0) - (1 / R_d - 1 / P)) == 0
    assert sp.simplify(HAPTIC.expr(Gamma) - P / (P - R_d)) == 0


def test_overrides_and_free():
    env = HAPTIC.env({C: 0})
    assert env.resolve(S) == 1
    env2 = HAPTIC.env().with_overrides({R: FREE})
    assert env2.resolve(sp.Symbol("Q")) == (s * R - 1) / (s * R + 1)


@given(cases((("tf", None), ("tf", None), ("tf", None), ("point",))))
def test_numeric_env_matches_symbolic(batch):
    (p, c, r, pt), = batch
    with mpmath.workdps(30):
        try:
            vals = {P: p(pt), C: c(pt), R_d: r(pt), s: pt}
            env = NumericEnv(HAPTIC, vals)
            got = [env.value(q) for q in (R, Theta, S, T, T_zw, K_C)]
        except (ZeroDivisionError, DerivationError):
            return
        sub = {P: vals[P], C: vals[C], R_d: vals[R_d]}
        for q, g in zip((R, Theta, S, T, T_zw, K_C), got):
            ref = complex(sp.N(HAPTIC.expr(q).subs(sub), 30))
            assert abs(complex(g) - ref) <= 1e-12 * (1 + abs(ref)), q


def test_mobius_root_solves_linear_fractional_and_reports_failure():
    with mpmath.workdps(30):
        r = mobius_root(lambda v: (2 * v + 1) / (v - 3), 0.5, target=1)
        assert abs((2 * r + 1) / (r - 3) - 1) < 1e-20
        with pytest.raises(DerivationError):
            mobius_root(lambda v: mpmath.exp(v), 0.5)  # exp has no zero


def test_unknown_context():
    with pytest.raises(RegistryError, match="no model context"):
        get_context("nope")
