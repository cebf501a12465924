"""The 3 x 3 solve of mobius_root (acb, else bit for bit mpmath.lu_solve) and the rational plans in acb."""

import random

import mpmath
import pytest
import sympy as sp
from hypothesis import given
from hypothesis import strategies as st

from hapticsym.derivations.models import numeric_env
from hapticsym.derivations.models.numeric_env import _acb_call, _lu_solve, _plan, _solve, mobius_root


def _systems(count):
    rng = random.Random(3)
    for t in range(count):
        v = [mpmath.mpc(rng.random() - 0.5, rng.random() - 0.5) * 10 ** rng.randint(-5, 5) for _ in range(3)]
        h = [mpmath.mpc(rng.random() - 0.5, rng.random() - 0.5) * 10 ** rng.randint(-5, 5)
             if rng.random() < 0.9 else mpmath.mpc(0) for _ in range(3)]
        if t % 25 == 0:
            v[1], h[1] = v[0], h[0]  # a repeated point and value: singular
        yield [[a, 1, -a * b] for a, b in zip(v, h)], h


def _raw(values):
    # unrounded: the values at 10 more bits, as lu_solve leaves them (a real entry as (re, 0))
    return [x._mpc_ if hasattr(x, "_mpc_") else (x._mpf_, mpmath.libmp.fzero) for x in values]


def got_types(rows, rhs):
    return list(mpmath.lu_solve(mpmath.matrix(rows), mpmath.matrix(rhs)))


def test_lu_solve_is_bit_for_bit_mpmath():
    singular = 0
    with mpmath.workdps(30):
        for rows, rhs in _systems(600):
            try:
                expected = _raw(mpmath.lu_solve(mpmath.matrix(rows), mpmath.matrix(rhs)))
            except ZeroDivisionError:
                singular += 1
                with pytest.raises(ZeroDivisionError):
                    _lu_solve(rows, rhs)
                continue
            got = _lu_solve(rows, rhs)
            assert _raw(got) == expected
            assert [type(x) for x in got] == [type(x) for x in got_types(rows, rhs)]  # an exact 0 is real
    assert singular >= 20  # the repeated points were met and refused like mpmath refuses them


def test_lu_solve_leaves_the_inputs_and_precision_alone():
    rows = [[mpmath.mpc(2), 1, mpmath.mpc(0, 1)], [mpmath.mpc(1), 1, 0], [mpmath.mpc(0, 3), 1, 5]]
    before = [list(r) for r in rows]
    prec = mpmath.mp.prec
    x = _lu_solve(rows, [1, 2, 3])
    assert rows == before and mpmath.mp.prec == prec
    for r, b in zip(rows, [1, 2, 3]):
        assert abs(sum(a * xi for a, xi in zip(r, x)) - b) < mpmath.mpf(10) ** -14


def test_mobius_root_finds_the_root_of_a_linear_fractional_map():
    with mpmath.workdps(30):
        root = mobius_root(lambda v: (3 * v - 2) / (v + 5), mpmath.mpc("0.3", "0.2"))
        assert abs(root - mpmath.mpf(2) / 3) < mpmath.mpf(10) ** -25


def test_mobius_root_with_the_known_first_value_saves_one_evaluation_and_gives_the_same_root():
    calls = []

    def g(v):
        calls.append(v)
        return (3 * v - 2) / (v + 5)

    with mpmath.workdps(30):
        x0 = mpmath.mpc("0.3", "0.2")
        plain = mobius_root(g, x0)
        n_plain = len(calls)
        calls.clear()
        known = mobius_root(g, x0, g0=g(x0))
        n_known = len(calls) - 1  # the call that computed g0
    assert known._mpc_ == plain._mpc_
    assert n_known == n_plain - 1
    assert all(v != x0 for v in calls[1:])  # the first point was not evaluated again


def test_the_acb_solve_agrees_with_lu_solve_to_the_working_precision():
    certified = 0
    with mpmath.workdps(30):
        for rows, rhs in _systems(200):
            try:
                expected = list(mpmath.lu_solve(mpmath.matrix(rows), mpmath.matrix(rhs)))
            except ZeroDivisionError:
                with pytest.raises(ZeroDivisionError):  # a singular system is left to _lu_solve, which raises
                    _solve(rows, rhs)
                continue
            got = _solve(rows, rhs)
            scale = max(abs(v) for v in expected)
            # normwise: to the working precision relative to the largest coefficient (lu_solve's own accuracy)
            cond = mpmath.norm(mpmath.matrix(rows), 1) * mpmath.norm(mpmath.inverse(mpmath.matrix(rows)), 1)
            assert all(abs(a - b) <= scale * cond * mpmath.mpf(2) ** (4 - mpmath.mp.prec)
                       for a, b in zip(got, expected))
            certified += numeric_env.acb_solve(rows, [[h] for h in rhs], normwise=True) is not None
    assert certified > 120


def test_an_uncertified_moebius_system_falls_back_to_lu_solve(monkeypatch):
    calls = []
    monkeypatch.setattr(numeric_env, "_lu_solve", lambda r, h: calls.append(r) or _lu_solve(r, h))
    with mpmath.workdps(30):
        a = mpmath.mpc(1, 1) / 3
        near = [[a, 1, a], [a * (1 + mpmath.mpf(10) ** -25), 1, a], [mpmath.mpc(0, 1), 1, 2]]
        got = _solve(near, [1, 2, 3])
        assert calls and [x._mpc_ for x in got] == [x._mpc_ for x in _lu_solve(near, [1, 2, 3])]
        calls.clear()
        _solve([[mpmath.mpc(2), 1, 0], [mpmath.mpc(1), 1, 0], [mpmath.mpc(0), 0, 1]], [1, 2, 3])
        assert not calls


def test_the_moebius_solve_follows_workdps():
    rows = [[mpmath.mpc(2), 1, mpmath.mpc(0, 1)], [mpmath.mpc(1), 1, 0], [mpmath.mpc(0, 3), 1, 5]]
    for dps in (15, 40):
        with mpmath.workdps(dps):
            x = _solve(rows, [1, 2, 3])
            with mpmath.workdps(2 * dps):
                exact = mpmath.lu_solve(mpmath.matrix(rows), mpmath.matrix([1, 2, 3]))
            assert all(abs(a - b) <= abs(b) * mpmath.mpf(2) ** (4 - mpmath.mp.prec) for a, b in zip(x, exact))
            assert all(x_.real.man.bit_length() <= mpmath.mp.prec for x_ in x)


@given(st.lists(st.complex_numbers(max_magnitude=3, allow_nan=False, allow_infinity=False), min_size=3,
                max_size=3), st.sampled_from([30, 45]))
def test_a_rational_plan_in_acb_agrees_with_mpmath(vals, dps):
    x, y, z = sp.symbols("x y z")
    expr = (x**2 - sp.Rational(1, 3) * y + sp.I * z) / (1 + x * y + z**2) + (y - 2 * z) ** -1 * x
    plan = _plan(expr)
    _syms, _derivs, fn, acb_fn = plan
    assert acb_fn is not None
    with mpmath.workdps(dps):
        args = [mpmath.mpc(v) + k for k, v in enumerate(vals)]
        try:
            expected = fn(*args)
        except ZeroDivisionError:
            assert _acb_call(acb_fn, args) is None
            return
        got = _acb_call(acb_fn, args)
        with mpmath.workdps(3 * dps):
            exact = fn(*args)
        if got is None:  # not certified (a value lost to cancellation): the mpmath route takes it
            return
        # the midpoint, rounded to the working precision: within an ulp or two of the exact value
        assert abs(got - exact) <= abs(exact) * mpmath.mpf(2) ** (1 - mpmath.mp.prec)
        assert isinstance(got, mpmath.mpc) and isinstance(expected, mpmath.mpc)


def test_only_rational_plans_at_complex_points_take_the_acb_route():
    x, y = sp.symbols("x y")
    assert _plan(sp.sqrt(x) + y)[3] is None and _plan(sp.Abs(x) * y)[3] is None
    assert _plan(sp.exp(x) * y)[3] is None and _plan(sp.Float(0.5) * y)[3] is None
    acb_fn = _plan(x / (1 + y))[3]
    with mpmath.workdps(30):
        assert _acb_call(acb_fn, [mpmath.mpf(2), mpmath.mpf(3)]) is None  # real: the mpmath route, an mpf
        assert _acb_call(acb_fn, [mpmath.mpc(2, 1), mpmath.mpc(-1)]) is None  # division by zero: nan
        assert _acb_call(acb_fn, [mpmath.mpc(1, 1), mpmath.mpc(-1, 1e-300)]) is not None
        # a value that is zero by cancellation is not certified: the mpmath route takes it
        third = mpmath.mpc(1, 1) / 3
        assert _acb_call(_plan(x - y)[3], [third, third]) == 0  # an exact 0 is certified
        assert _acb_call(_plan((x + y) * 3 - 3 * x - 3 * y)[3], [third, mpmath.mpc(0.1, 2)]) is None
