"""The numeric elimination of the signal equations on raw mpmath tuples: the mpc arithmetic bit for bit."""

import random

import mpmath
import pytest

from hapticsym.derivations.models.signals import _gauss


def _reference(rows, n, m):
    """Elimination with partial pivoting (max(key=abs), first of equals) on mpc objects."""
    rows = [list(r) for r in rows]
    for col in range(n):
        piv = max(range(col, n), key=lambda r: abs(rows[r][col]))
        if not rows[piv][col]:
            raise ZeroDivisionError
        rows[col], rows[piv] = rows[piv], rows[col]
        pr = rows[col]
        inv = 1 / pr[col]
        for r in range(col + 1, n):
            if rows[r][col]:
                fac = rows[r][col] * inv
                for c in range(col + 1, n + m):
                    if pr[c]:
                        rows[r][c] -= fac * pr[c]
                rows[r][col] = mpmath.mpc(0)
    x = [[mpmath.mpc(0)] * m for _ in range(n)]
    for r in range(n - 1, -1, -1):
        inv = 1 / rows[r][r]
        for j in range(m):
            acc = rows[r][n + j]
            for c in range(r + 1, n):
                if rows[r][c]:
                    acc -= rows[r][c] * x[c][j]
            x[r][j] = acc * inv
    return x


def _entry(rng):
    k = rng.random()
    if k < 0.01:  # a non-finite entry: the shortcuts of 1 and -1 must not apply (inf * 0 is nan)
        return mpmath.mpc(rng.choice([mpmath.inf, -mpmath.inf, mpmath.nan]), rng.choice([0, 1]))
    if k < 0.3:
        return mpmath.mpc(0)
    if k < 0.5:  # entries of equal modulus: the pivot must be the first of them
        return mpmath.mpc(rng.choice([1, -1, 1, -1, 2, 0.5]), rng.choice([0, 0, 1, -1]))
    return mpmath.mpc(rng.random() - 0.5, rng.random() - 0.5)


@pytest.mark.parametrize("dps", [30, 70])
def test_gauss_is_bit_for_bit_the_mpc_elimination(dps):
    rng = random.Random(dps)
    singular = solved = 0
    with mpmath.workdps(dps):
        for _ in range(400):
            n, m = rng.randint(1, 7), rng.randint(1, 3)
            rows = [[_entry(rng) for _ in range(n + m)] for _ in range(n)]
            try:
                expected = _reference(rows, n, m)
            except ZeroDivisionError:
                singular += 1
                with pytest.raises(ZeroDivisionError):
                    _gauss([list(r) for r in rows], n, m)
                continue
            got = _gauss([list(r) for r in rows], n, m)
            assert [[v._mpc_ for v in r] for r in got] == [[v._mpc_ for v in r] for r in expected]
            assert all(isinstance(v, mpmath.mpc) for r in got for v in r)
            solved += 1
    assert singular > 0 and solved > 300
