"""Elimination: the one-unknown-at-a-time linear solve agrees with sympy's solve, and declines what it cannot do."""

from __future__ import annotations

import sympy as sp

from hapticsym.derivations.algebra.rational import is_identically_zero
from hapticsym.derivations.models.elimination import _linear_chain, _unique_solution

P, C, S, T, K, R = sp.symbols("P C S T K R")


def _same(sol_a: dict, sol_b: dict) -> bool:
    return set(sol_a) == set(sol_b) and all(is_identically_zero(sol_a[k] - sol_b[k]) for k in sol_a)


def test_linear_chain_solves_a_closed_loop_system_as_solve_does():
    # S = 1/(1 + P C), T = P K/(1 + P K + R): linear-fractional in each of C and K
    eqs = [sp.numer(sp.together(S - 1 / (1 + P * C))), sp.numer(sp.together(T - P * K / (1 + P * K + R * C)))]
    chain = _linear_chain(eqs, [C, K])
    ref = sp.solve(eqs, [C, K], dict=True, simplify=False, check=False)
    assert chain is not None and len(chain) == len(ref) == 1
    assert _same(chain[0], ref[0])


def test_linear_chain_declines_a_system_without_a_linear_path():
    # C^2 P = S has two solutions C: no equation is of degree one in C
    assert _linear_chain([C**2 * P - S], [C]) is None
    # then the unique-solution rule of the elimination refuses it (two roots)
    assert _unique_solution((C**2 * P - S,), (sp.Integer(1),), (C,)) is None


def test_unique_solution_drops_the_root_on_a_denominator_zero():
    # (C - 1)(C - 2) = 0 with the defining denominator C - 1: only C = 2 remains
    sol = _unique_solution(((C - 1) * (C - 2),), (C - 1,), (C,))
    assert sol == {C: 2}
