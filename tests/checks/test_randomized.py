"""The randomized checker, independently of the exact one, rejects every wrong form."""

from __future__ import annotations

import pytest

from hapticsym.checks.randomized import RandomSettings, check_randomized, necessity_witnesses
from hapticsym.derivations import get

from .mutants import MUTANTS, TRUE_FORMS

SETTINGS = RandomSettings(max_examples=60)


@pytest.mark.parametrize(("key", "what", "form"), MUTANTS, ids=[f"{k}-{w}" for k, w, _ in MUTANTS])
def test_randomized_rejects_mutant(key, what, form):
    out = check_randomized(form, get(key), SETTINGS)
    assert not out.holds, what
    assert out.counterexample is not None
    assert str(out.counterexample)


@pytest.mark.parametrize(("key", "form"), TRUE_FORMS, ids=[k for k, _ in TRUE_FORMS])
def test_randomized_accepts_true_forms(key, form):
    out = check_randomized(form, get(key), SETTINGS)
    assert out.holds, out.counterexample
    assert out.examples >= 1


def test_counterexample_is_shrunk_to_small_plants():
    r = get("haptic.environment_from_complementary")  # (3.9)
    cex = check_randomized(r.printed, r, SETTINGS).counterexample
    assert cex is not None
    plants = cex.plant_strings()
    assert all(len(v) <= 12 for v in plants.values()), plants
    assert {"lhs", "rhs"} <= set(cex.values)


def test_runs_are_reproducible_and_seeded():
    r = get("haptic.controller_sign_convention")
    a = check_randomized(r.printed, r, RandomSettings(max_examples=30, seed=0))
    b = check_randomized(r.printed, r, RandomSettings(max_examples=30, seed=0))
    assert str(a.counterexample) == str(b.counterexample)
    assert a.examples == b.examples


def test_examples_are_counted():
    r = get("haptic.s_plus_t")
    out = check_randomized(r.printed, r, RandomSettings(max_examples=40))
    assert out.holds and 40 <= out.examples <= 50


def test_proposition_hypotheses_are_needed():
    r = get("haptic.cancellation_stability")
    wit = necessity_witnesses(r, RandomSettings(max_examples=60))
    assert len(wit) == 2
    assert all(c is not None for _, c in wit)


def test_a_limit_in_a_quantity_draws_what_the_quantity_depends_on():
    """S -> 1/P as Theta_c/Theta_o -> 0: R_d enters only through the limit variable; it is drawn (the search
    had no valid case before), and the wrong value is rejected."""
    from dataclasses import replace

    from hapticsym.derivations.symbols import P

    rec = get("haptic.sensitivity_limit_gamma")
    out = check_randomized(replace(rec.derived, value=1 / P), rec, RandomSettings(max_examples=20))
    assert not out.holds and out.counterexample is not None, out.detail


def test_every_form_has_a_randomized_checker():
    """registered_forms() is read off the dispatch registry: every class of the Form union, nothing else."""
    from typing import get_args

    from hapticsym.checks.randomized import registered_forms
    from hapticsym.derivations.statements.forms import Form

    forms = registered_forms()
    assert set(forms) == set(get_args(Form))
    assert len(forms) == len(set(forms)) and object not in forms


def test_each_randomized_checker_is_its_own_named_implementation():
    from hapticsym.checks.randomized import registered_forms
    from hapticsym.checks.randomized.driver import randomized

    impls = [randomized.dispatch(cls) for cls in registered_forms()]
    assert randomized.dispatch(object) not in impls
    assert len(set(impls)) == len(impls)
    assert all(f.__name__.startswith("_randomized_") for f in impls), [f.__name__ for f in impls]


def test_a_type_without_a_randomized_checker_is_refused():
    from hapticsym.derivations.errors import CheckError

    with pytest.raises(CheckError, match="no randomized checker for str"):
        check_randomized("not a form", get("haptic.s_plus_t"), SETTINGS)
