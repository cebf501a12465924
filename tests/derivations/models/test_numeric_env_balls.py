"""NumericEnv keeps the acb balls of its cached values: the same numbers as converting at every evaluation."""

from __future__ import annotations

import mpmath
from hypothesis import given

from hapticsym.checks.strategies import cases
from hapticsym.derivations.errors import DerivationError
from hapticsym.derivations.models import numeric_env
from hapticsym.derivations.models.context_registry import get_context
from hapticsym.derivations.models.numeric_env import NumericEnv
from hapticsym.derivations.symbols import K_C, C, P, R, R_d, S, T, Theta, s

HAPTIC = get_context("haptic")
_QUANTITIES = (R, Theta, S, T, K_C, P * C + R_d / (1 + s * P))


def _values(env):
    return [env.evaluate(q) for q in _QUANTITIES]


def _unkept(monkeypatch):
    """The route without kept balls: every argument converted at every call (the balls argument ignored)."""
    plain = numeric_env._acb_call
    monkeypatch.setattr(numeric_env, "_acb_call", lambda fn, args, balls=None: plain(fn, args))


@given(cases((("tf", None), ("tf", None), ("tf", None), ("point",), ("point",)), 1))
def test_kept_balls_give_the_same_numbers_bit_for_bit(batch):
    (p, c, r, pt, moved), = batch
    with mpmath.workdps(30):
        try:
            vals = {P: p(pt), C: c(pt), R_d: r(pt), s: pt}
            env = NumericEnv(HAPTIC, vals)
            first = _values(env)
            again = _values(env)  # from the cache and the kept balls
            child = env.with_values({C: moved})  # balls of values not depending on C are carried over
            got_child = _values(child)
            fresh_child = _values(NumericEnv(HAPTIC, {**vals, C: moved}))
        except (ZeroDivisionError, DerivationError):
            return
    assert [x._mpc_ for x in first] == [x._mpc_ for x in again]
    assert [x._mpc_ for x in got_child] == [x._mpc_ for x in fresh_child]
    assert set(child._acb) <= set(child._cache)


def test_kept_balls_match_the_route_converting_every_time(monkeypatch):
    pt = mpmath.mpc("0.25", "1.5")
    with mpmath.workdps(30):
        vals = {P: 1 / (pt + 2), C: 3 + pt, R_d: 2 / (pt * pt + pt + 1), s: pt}
        env = NumericEnv(HAPTIC, vals)
        kept = _values(env) + _values(env.with_values({C: mpmath.mpc(1, -2)}))
        assert env._acb  # the balls were kept
        _unkept(monkeypatch)
        env2 = NumericEnv(HAPTIC, vals)
        plain = _values(env2) + _values(env2.with_values({C: mpmath.mpc(1, -2)}))
    assert [x._mpc_ for x in kept] == [x._mpc_ for x in plain]
