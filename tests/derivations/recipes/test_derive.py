"""Derivations: identities come out of elimination, not typing."""

from __future__ import annotations

import pytest
import sympy as sp

from hapticsym.derivations import get
from hapticsym.derivations.algebra.rational import is_identically_zero
from hapticsym.derivations.errors import DerivationError
from hapticsym.derivations.models.context_registry import get_context
from hapticsym.derivations.models.elimination import express, tidy
from hapticsym.derivations.recipes.derive import condition_polynomial
from hapticsym.derivations.recipes.measure import second_order_measures
from hapticsym.derivations.symbols import C, Gamma, K, P, R, R_d, S, T, T_zw, Theta, Theta_o, omega, s

HAPTIC = get_context("haptic")
GCC = get_context("gcc")


def test_express_theta_in_s_is_3_3():
    e = express(HAPTIC, Theta, [P, S, R_d])
    assert is_identically_zero(e - (P * S / R_d - 1))


def test_express_rd_in_t_and_theta_gives_the_corrected_3_9():
    e = express(HAPTIC, R_d, [P, T, Theta])
    assert is_identically_zero(e - P * (1 - T) / (1 + Theta))
    assert not is_identically_zero(e - P * (1 + T) / (1 + Theta))


def test_express_gcc_3_13():
    g = [sp.Symbol(n) for n in ("G_zw",)]
    e = express(GCC, T_zw / g[0], [Gamma, S])
    assert is_identically_zero(e - (1 + Gamma * (S - 1)))


def test_express_gamma_in_theta_o_is_3_16():
    assert is_identically_zero(express(HAPTIC, Gamma, [Theta_o, P]) - (1 + 1 / Theta_o))


def test_express_refuses_impossible_coordinates():
    with pytest.raises(DerivationError):
        express(HAPTIC, Theta, [S])  # Theta also needs P and R_d


def test_derived_forms_of_errata():
    assert get("haptic.controller_sign_convention").derived.given == ((K, -C),)
    d = get("haptic.environment_from_complementary").derived
    assert is_identically_zero(d.rhs - P * (1 - T) / (1 + Theta))


def test_condition_polynomial_of_scattering_and_passivity():
    poly, rel = condition_polynomial(HAPTIC, sp.LessThan(sp.Abs(sp.Symbol("Q")), 1), (R,), True)
    assert rel == ">="
    assert sp.expand(poly - (-4 * omega * sp.im(R))) == 0
    poly2, _ = condition_polynomial(HAPTIC, sp.GreaterThan(sp.re(sp.I * omega * R, evaluate=False), 0), (R,), True)
    assert sp.expand(poly2 - (-omega * sp.im(R))) == 0


def test_second_order_measures_of_3_21():
    m = second_order_measures(1 / (s**2 + sp.Float("0.1") * s + 1))
    assert m["natural_frequency"] == 1
    assert m["damping_ratio"] == sp.Rational(1, 20)
    assert sp.simplify(m["peak_frequency"] - sp.sqrt(sp.Rational(199, 200))) == 0
    with pytest.raises(DerivationError):
        second_order_measures(1 / s**3)


def test_tidy_keeps_value():
    e = (P**2 - R_d**2) / (P - R_d)
    assert is_identically_zero(tidy(e) - (P + R_d))
