"""The 3 x 3 solve of mobius_root: bit for bit mpmath.lu_solve, without its matrix objects."""

import random

import mpmath
import pytest

from hapticsym.derivations.models.numeric_env import _lu_solve, mobius_root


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
