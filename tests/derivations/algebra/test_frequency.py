"""Algebraic frequency analysis against dense numeric sampling; both routes judge claims alike."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
import sympy as sp
from hypothesis import given, settings
from hypothesis import strategies as st

from hapticsym.checks.frequency_numeric import NumericBackend
from hapticsym.derivations.algebra.frequency import (
    analyze,
    crossings,
    extremum,
    level_set,
    magnitude_polynomials,
    phase_margin,
    zeros_at_origin,
)
from hapticsym.derivations.algebra.measurement import AlgebraicBackend, MeasurementBackend
from hapticsym.derivations.errors import DerivationError, InvalidValue
from hapticsym.derivations.statements.forms import FrequencyClaim, ValueClaim
from hapticsym.derivations.statements.measures import (
    MEASURES,
    VALUE_MEASURES,
    Measure,
    ValueMeasure,
    decide_frequency_claim,
)

s = sp.Symbol("s")


def test_magnitude_polynomials():
    A, B = magnitude_polynomials(1 / (s + 1))
    x = A.gens[0]
    assert sp.expand(A.as_expr() - 1) == 0 and sp.expand(B.as_expr() - (x + 1)) == 0
    with pytest.raises(DerivationError):
        magnitude_polynomials(sp.Symbol("q") / (s + 1))


def test_crossing_of_first_order_is_exact():
    an = analyze(10 / (s + 1))
    (w,), exact = crossings(an, 1)
    assert exact and abs(float(w) - math.sqrt(99)) < 1e-20


@settings(max_examples=25)
@given(st.integers(1, 30), st.integers(1, 40), st.integers(1, 60))
def test_algebraic_and_numeric_crossings_agree(a, b, c):
    G = c / (s**2 + sp.Rational(a, 10) * s + b)
    alg = [float(w) for w in crossings(analyze(G), 1)[0]]
    num = NumericBackend(G).crossings(1, 0, None)
    assert len(alg) == len(num)
    for x, y in zip(alg, num):
        assert abs(x - y) <= 1e-6 * x


def test_extremum_and_level_set_of_a_resonance():
    G = 1 / (s**2 + sp.Rational(1, 10) * s + 1)
    w, exact = extremum(analyze(G), "max", 0.1, 10)
    assert exact and abs(float(w) - math.sqrt(1 - 2 * 0.05**2)) < 1e-15
    iv, _ = level_set(analyze(G), ">", 1)
    (a, b), = iv  # |G(0)| = 1 and |G| > 1 up to w^2 = 1.99
    assert float(a) == 0 and abs(float(b) - math.sqrt(1.99)) < 1e-20


def test_phase_margin_with_pi_uses_high_precision_roots():
    tau = 1 / (2 * sp.pi * 185)
    F = (sp.Rational(203, 1000) * s + sp.Rational(171, 10)) / (tau * s + 1)
    L = 1550 / (s**2 + sp.Rational(31, 40) * s) * F
    pm, wc, exact = phase_margin(L)
    assert not exact
    assert abs(float(pm) - 60.0073) < 1e-3 and abs(float(wc) / (2 * math.pi) - 50.045) < 1e-2
    npm, nwc = NumericBackend(L).phase_margin()
    assert abs(npm - float(pm)) < 1e-6 and abs(nwc - float(wc)) < 1e-6 * float(wc)


def test_zeros_at_origin():
    assert zeros_at_origin(s**2 / (s + 1)) == 2
    assert zeros_at_origin(1 / s) == -1
    N = 808500 * s + 127000000
    D = s**3 + 1608 * s**2 + 808500 * s + 127000000
    assert zeros_at_origin(1 - (N / D) ** 2) == 2
    assert NumericBackend(1 - (N / D) ** 2).zeros_at_origin() == 2


def test_backends_agree_on_level_sets():
    G = 5 * 474 / (s**2 + sp.Rational(503, 100) * s + 158) / (1550 / (s**2 + sp.Rational(31, 40) * s))
    alg = AlgebraicBackend(G).level_set(">", 1, 0, None)
    num = NumericBackend(G).level_set(">", 1, 0, None)
    assert len(alg) == len(num) == 1
    assert abs(float(alg[0][0]) - num[0][0]) < 1e-8 * num[0][0]
    assert np.isinf(num[0][1]) and str(alg[0][1]) == "+inf"


@settings(max_examples=40)
@given(st.lists(st.fractions(min_value=-20, max_value=20, max_denominator=50), min_size=1, max_size=7),
       st.integers(0, 3))
def test_certified_roots_agree_with_exact_isolation(roots, n_complex):
    """The 80-digit roots certified by sign changes and a Sturm count are sympy's isolated roots."""
    from hapticsym.derivations.algebra.roots import X as _x
    from hapticsym.derivations.algebra.roots import certified_positive_roots as _certified_positive_roots

    poly = sp.Poly(sp.prod([_x - sp.Rational(r.numerator, r.denominator) for r in roots])
                   * sp.prod([_x**2 + k + 1 for k in range(n_complex)]), _x).sqf_part()
    exact = sorted(float((a + b) / 2) for (a, b), _ in poly.intervals(eps=sp.Rational(1, 10**12)) if (a + b) > 0)
    certified = _certified_positive_roots(poly)
    assert certified is not None
    assert _certified_positive_roots(poly, "mpmath") is not None
    assert len(certified) == len(exact)
    assert all(abs(float(c) - e) <= 1e-10 * (1 + abs(e)) for c, e in zip(certified, exact))


def test_certificate_refuses_a_cluster_it_cannot_separate_and_isolation_takes_over():
    """Two roots 1e-40 apart: the reference route's brackets overlap, its certificate fails, isolation counts two.

    (The default route, Arb's isolation, separates them: tests/derivations/algebra/test_flint_backend.py.)
    """
    from hapticsym.derivations.algebra.roots import X as _x
    from hapticsym.derivations.algebra.roots import certified_positive_roots as _certified_positive_roots
    from hapticsym.derivations.algebra.roots import positive_roots as _positive_roots

    a = sp.Integer(3)
    poly = sp.Poly((_x - a) * (_x - a - sp.Rational(1, 10**40)) * (_x + 1), _x)
    assert _certified_positive_roots(poly, "mpmath") is None
    roots, exact = _positive_roots(poly)
    assert exact and len(roots) == 2 and all(abs(float(r) - 3) < 1e-30 for r in roots)


def test_bad_arguments_raise_the_packages_own_errors():
    from hapticsym.derivations.errors import HapticsymError

    an = analyze(1 / (s + 1))
    with pytest.raises(InvalidValue, match="rel must be"):
        level_set(an, "<=", 1)
    with pytest.raises(InvalidValue, match="kind must be"):
        extremum(an, "peak", 1, 2)
    with pytest.raises(InvalidValue, match="measure must be one of"):
        FrequencyClaim(1 / (s + 1), "bogus", "<", 1)
    with pytest.raises(HapticsymError, match="not a rational function"):
        magnitude_polynomials(sp.exp(s))


# ---------------------------------------------------------------- the measure table
_ALL_RELATIONS = ("<", ">", "approx", "==", "in", "<=", ">=")


def test_every_measure_has_one_row():
    assert set(MEASURES) == set(Measure) and len(MEASURES) == 13
    assert set(VALUE_MEASURES) == set(ValueMeasure) and len(VALUE_MEASURES) == 4
    for m, row in MEASURES.items():
        assert row.relations and set(row.relations) <= set(_ALL_RELATIONS), m
        assert m.row is row


@pytest.mark.parametrize("measure", list(Measure), ids=str)
def test_relations_of_a_measure_are_its_rows(measure):
    value = (sp.Integer(1), sp.Integer(2))
    for rel in _ALL_RELATIONS:
        if rel in measure.row.relations:
            form = FrequencyClaim(1 / (s + 1), str(measure), rel, value)
            assert form.measure is measure  # the name became the enum
        else:
            with pytest.raises(InvalidValue, match=f"relation for {measure} must be one of"):
                FrequencyClaim(1 / (s + 1), str(measure), rel, value)


def test_unknown_measures_are_refused_with_the_known_ones():
    with pytest.raises(InvalidValue, match=r"measure must be one of .*'band'.*'stable'.*got 'bogus'"):
        FrequencyClaim(1 / (s + 1), "bogus", "<", 1)
    with pytest.raises(InvalidValue, match=r"measure must be one of .*'damping_ratio'.*got 'damped_frequency'"):
        ValueClaim("damped_frequency", 1 / (s**2 + s + 1), sp.Integer(1), sp.Integer(0))
    assert ValueClaim("damping_ratio", 1 / (s**2 + s + 1), sp.Integer(1), sp.Integer(0)).measure \
        is ValueMeasure.DAMPING_RATIO
    assert VALUE_MEASURES[ValueMeasure.RESONANT_FREQUENCY].reads[0] == "natural_frequency"


_R = sp.Rational
_RESONANCE = 1 / (s**2 + _R(1, 10) * s + 1)   # peak 10.0125 at 0.15876 Hz
_NOTCH = (s**2 + _R(1, 100) * s + 1) / (s**2 + s + 1)  # minimum at 1/(2 pi) Hz
_LOOP = 1 / (s * (s + 1))                        # crossover 0.786 rad/s, phase margin 51.8 deg

#: a claim per measure that holds (on 10/(s + 1) unless stated), and a change that makes it fail
DECISIONS = [
    (Measure.BAND, dict(quantity=10 / (s + 1), relation="<", value=sp.Integer(11), band=(None, None)),
     dict(value=sp.Integer(5))),
    (Measure.EXISTS, dict(quantity=10 / (s + 1), relation=">", value=sp.Integer(5), band=(0, sp.Integer(1))),
     dict(value=sp.Integer(11))),
    (Measure.AT, dict(quantity=10 / (s + 1), relation="<", value=sp.Integer(1), band=(sp.Integer(10), None)),
     dict(relation=">")),
    (Measure.CROSSING, dict(quantity=10 / (s + 1), relation="in", value=(_R(3, 2), _R(17, 10))),
     dict(value=(sp.Integer(2), sp.Integer(3)))),
    (Measure.ARGMIN, dict(quantity=_NOTCH, relation="==", value=_R(159, 1000), band=(_R(1, 20), sp.Integer(1)),
                          tolerance=_R(1, 200)), dict(value=_R(3, 10))),
    (Measure.ARGMAX, dict(quantity=_RESONANCE, relation="==", value=_R(159, 1000), band=(_R(1, 20), sp.Integer(1)),
                          tolerance=_R(1, 200)), dict(value=_R(3, 10))),
    (Measure.PHASE_MARGIN, dict(quantity=_LOOP, relation="in", value=(sp.Integer(51), sp.Integer(53))),
     dict(value=(sp.Integer(60), sp.Integer(61)))),
    (Measure.CROSSOVER, dict(quantity=_LOOP, relation="in", value=(_R(12, 100), _R(13, 100))),
     dict(value=(_R(2, 10), _R(3, 10)))),
    (Measure.ZEROS_AT_ORIGIN, dict(quantity=s**2 / (s + 1)**2, relation="==", value=sp.Integer(2)),
     dict(value=sp.Integer(1))),
    (Measure.BANDWIDTH, dict(quantity=s / (s + 1), relation="==", value=_R(919, 10000), level=_R(1, 2),
                             tolerance=_R(1, 1000)), dict(level=_R(1, 10))),
    (Measure.PEAK, dict(quantity=_RESONANCE, relation="==", value=_R(1001, 100), band=(_R(1, 20), sp.Integer(1)),
                        tolerance=_R(1, 100)), dict(value=sp.Integer(5))),
    (Measure.PASSIVE, dict(quantity=1 / s, relation="==", value=True), dict(quantity=-1 / s**2)),
    (Measure.STABLE, dict(quantity=1 / (s + 1), relation="==", value=True), dict(quantity=1 / (s - 1))),
]


def test_every_measure_has_a_decision_case():
    assert {m for m, _, _ in DECISIONS} == set(Measure)


def test_both_backends_implement_the_protocol_the_deciders_use():
    for backend in (AlgebraicBackend, NumericBackend):
        assert isinstance(backend(1 / (s + 1)), MeasurementBackend), backend.__name__
    assert not isinstance(object(), MeasurementBackend)


@pytest.mark.parametrize(("measure", "claim", "wrong"), DECISIONS, ids=[str(m) for m, _, _ in DECISIONS])
def test_each_decider_holds_and_fails_alike_on_both_backends(measure, claim, wrong):
    form = FrequencyClaim(measure=measure, **claim)
    bad = replace(form, **wrong)
    for backend in (AlgebraicBackend, NumericBackend):
        assert decide_frequency_claim(form, backend(form.quantity))[0], (backend.__name__, form)
        assert not decide_frequency_claim(bad, backend(bad.quantity))[0], (backend.__name__, bad)


def test_comparisons_read_the_other_transfer_function():
    wide, narrow = AlgebraicBackend(s / (s + 1)), AlgebraicBackend(s / (s + 10))
    form = FrequencyClaim(s / (s + 10), "bandwidth", ">", None, level=_R(1, 2))
    holds, detail, bw = decide_frequency_claim(form, narrow, wide)
    assert holds and "the other's up to" in detail and abs(bw - 10 / math.sqrt(3) / (2 * math.pi)) < 1e-9
    peak = FrequencyClaim(_RESONANCE, "peak", "<", None, band=(_R(1, 20), sp.Integer(1)))
    assert not decide_frequency_claim(peak, AlgebraicBackend(_RESONANCE), wide)[0]
    with pytest.raises(DerivationError, match="needs the other transfer function"):
        decide_frequency_claim(peak, AlgebraicBackend(_RESONANCE))
