"""The exact checker decides every form type and rejects every wrong form."""

from __future__ import annotations

import pytest

from hapticsym.checks.exact import check_exact
from hapticsym.derivations import get, records

from .mutants import MUTANTS, TRUE_FORMS


@pytest.mark.parametrize(("key", "what", "form"), MUTANTS, ids=[f"{k}-{w}" for k, w, _ in MUTANTS])
def test_exact_rejects_mutant(key, what, form):
    out = check_exact(form, get(key))
    assert not out.holds, (what, out.detail)
    assert out.detail


@pytest.mark.parametrize(("key", "form"), TRUE_FORMS, ids=[k for k, _ in TRUE_FORMS])
def test_exact_accepts_true_forms(key, form):
    assert check_exact(form, get(key)).holds


def test_exact_proves_every_derived_form():
    for r in records():
        if r.derived is not None:
            assert check_exact(r.derived, r).holds, r.key


def test_exact_proposition_names_the_offending_factor():
    r = get("haptic.cancellation_stability")
    out = check_exact(r.printed, r)
    assert not out.holds
    assert "2*D_P*N_R - D_R*N_P" in out.detail
