"""The catalog registry: one mechanism, unique keys and labels, glob selection."""

from __future__ import annotations

import pytest
import sympy as sp

from hapticsym.derivations import IdentityClaim, Kind, Record, get, records, register, select
from hapticsym.derivations.errors import DuplicateRecordError, InvalidArgument, PatternError, UnknownRecordError


def test_duplicate_key_and_label_are_refused():
    existing = get("haptic.s_plus_t")
    clone = Record(key="haptic.s_plus_t", label="(99.1)", chapter=9, kind=Kind.IDENTITY, statement="x",
                   context="haptic", printed=IdentityClaim(sp.Integer(1), sp.Integer(1)))
    with pytest.raises(DuplicateRecordError, match=r"key 'haptic\.s_plus_t'"):
        register(clone)
    same_label = Record(key="test.other", label=existing.label, chapter=3, kind=Kind.IDENTITY, statement="x",
                        context="haptic", printed=IdentityClaim(sp.Integer(1), sp.Integer(1)))
    with pytest.raises(DuplicateRecordError, match=r"label '\(3.1\)'"):
        register(same_label)
    with pytest.raises(InvalidArgument):
        register("not a record")


def test_unknown_key():
    with pytest.raises(UnknownRecordError, match=r"no record with key 'haptic\.nope'"):
        get("haptic.nope")


def test_select_by_key_and_label():
    assert [r.key for r in select(["(3.9)"])] == ["haptic.environment_from_complementary"]
    assert all(r.key.startswith("gcc.") for r in select(["gcc.*"]))
    assert len(select(["Example 3.3.1*"])) > 5
    with pytest.raises(PatternError, match="matches no record"):
        select(["zzz*"])


def test_records_in_registration_order_and_by_chapter():
    rs = records()
    assert rs[0].label == "(2.1)"
    assert {r.chapter for r in records(3)} == {3}
