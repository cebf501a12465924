"""The exact checker decides every form type and rejects every wrong form."""

from __future__ import annotations

import pytest

from hapticsym.checks.exact import check_exact
from hapticsym.derivations import get

from .mutants import MUTANTS, TRUE_FORMS


@pytest.mark.parametrize(("key", "what", "form"), MUTANTS, ids=[f"{k}-{w}" for k, w, _ in MUTANTS])
def test_exact_rejects_mutant(key, what, form):
    out = check_exact(form, get(key))
    assert not out.holds, (what, out.detail)
    assert out.detail


@pytest.mark.parametrize(("key", "form"), TRUE_FORMS, ids=[k for k, _ in TRUE_FORMS])
def test_exact_accepts_true_forms(key, form):
    assert check_exact(form, get(key)).holds


def test_exact_proves_every_derived_form(catalog_run):
    """Every derived form is proven by the exact route (read from the suite's one catalog run)."""
    for v in catalog_run.verdicts:
        if v.record.is_definition:
            continue
        exact = v.derived[0]
        assert exact.holds, (v.key, exact.detail)
        assert exact.method in ("exact", "mp80", "mp50", "mp-quad", "closed-form"), (v.key, exact.method)


def test_exact_proposition_names_the_offending_factor():
    r = get("haptic.cancellation_stability")
    out = check_exact(r.printed, r)
    assert not out.holds
    assert "2*D_P*N_R - D_R*N_P" in out.detail


def test_every_form_has_an_exact_checker():
    """registered_forms() is read off the dispatch registry: every class of the Form union, nothing else."""
    from typing import get_args

    from hapticsym.checks.exact import registered_forms
    from hapticsym.derivations.statements.forms import Form

    forms = registered_forms()
    assert set(forms) == set(get_args(Form))
    assert len(forms) == len(set(forms)) and object not in forms


def test_each_exact_checker_is_its_own_named_implementation():
    from hapticsym.checks.exact import _exact, registered_forms

    impls = [_exact.dispatch(cls) for cls in registered_forms()]
    assert _exact.dispatch(object) not in impls
    assert len(set(impls)) == len(impls)
    assert all(f.__name__.startswith("_exact_") for f in impls), [f.__name__ for f in impls]


def test_a_type_without_an_exact_checker_is_refused():
    from hapticsym.derivations.errors import CheckError

    with pytest.raises(CheckError, match="no exact checker for str"):
        check_exact("not a form", get("haptic.s_plus_t"))
