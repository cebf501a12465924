"""Verdicts as data: verdict_to_data / verdict_from_data is a lossless round trip, and judge() carries the forms."""

from __future__ import annotations

import json

import pytest
import sympy as sp

from hapticsym.checks.outcome import Counterexample, Outcome, outcome_from_data, outcome_to_data
from hapticsym.checks.randomized import RandomSettings
from hapticsym.checks.verdict import FormTex, Rendering, Verdict, judge, render, verdict_from_data, verdict_to_data
from hapticsym.derivations import IdentityClaim, Kind, Record, get
from hapticsym.derivations.errors import DerivationError, InvalidValue
from hapticsym.derivations.printing import latex_form
from hapticsym.derivations.recipes.derive import Express
from hapticsym.derivations.symbols import S, T

SETTINGS = RandomSettings(max_examples=8)
#: a verified identity, an erratum (counterexample), a definition with a consistency form, a definition
#: without one, an inequality, a limit, a value claim that is an erratum, a claim on chosen data
SAMPLE = ["haptic.s_plus_t", "haptic.environment_from_complementary", "haptic.sensitivity", "haptic.device",
          "haptic.theta_s_feasibility", "example.3_3_1.spring_gamma_low", "example.3_3_1.damping_ratio",
          "teleop.sbw_unity_a"]


class _Broken(Express):
    def derive(self, record):
        raise DerivationError("this recipe always fails")


def _broken_record() -> Record:
    return Record(key="test.broken", label="(0.0)", chapter=3, kind=Kind.IDENTITY, statement="test",
                  context="haptic", printed=IdentityClaim(S + T, sp.Integer(1)), recipe=_Broken(), section="test")


@pytest.fixture(scope="module")
def verdicts() -> list[Verdict]:
    return [judge(get(key), SETTINGS) for key in SAMPLE] + [judge(_broken_record(), SETTINGS)]


def _roundtrip(v: Verdict) -> Verdict:
    return verdict_from_data(v.record, json.loads(json.dumps(verdict_to_data(v))))


def test_sample_covers_the_statuses_and_a_counterexample(verdicts):
    assert {"verified", "erratum", "definition", "failed", "unprinted-data"} <= {v.status for v in verdicts}
    assert any(v.counterexample is not None for v in verdicts)
    assert any(o.counterexample is not None for v in verdicts for o in v.printed + v.derived)


def test_roundtrip_is_lossless_field_by_field(verdicts):
    for v in verdicts:
        back = _roundtrip(v)
        for name in v.__dataclass_fields__:
            assert getattr(back, name) == getattr(v, name), (v.key, name)
        assert back == v
        assert (back.derived is back.printed) == (v.derived is v.printed), v.key
        # the seconds survive unrounded, the counterexample prints the same
        assert back.seconds == v.seconds
        assert str(back.counterexample) == str(v.counterexample)


def test_a_changed_field_breaks_equality(verdicts):
    v = verdicts[0]
    back = _roundtrip(v)
    back.note = v.note + " (edited)"
    assert back != v


def test_judge_carries_the_latex_of_printed_and_derived(verdicts):
    by_key = {v.key: v for v in verdicts}
    v = by_key["haptic.environment_from_complementary"]
    assert v.rendering is not None
    assert v.rendering.printed == FormTex("IdentityClaim", latex_form(v.record.printed))
    assert v.rendering.derived.latex == r"R_d = \frac{- P T + P}{\Theta + 1}"
    assert v.rendering.derivation == tuple(v.record.derivation_steps())
    d = by_key["haptic.sensitivity"]
    assert d.record.consistency is not None
    assert d.rendering.consistency.latex == latex_form(d.record.consistency)


def test_a_failed_derivation_is_carried_without_a_derived_form(verdicts):
    v = verdicts[-1]
    assert v.status == "failed" and "this recipe always fails" in v.note
    assert v.internal_error
    assert v.rendering.derived is None and v.rendering.printed.latex == "S + T = 1"
    assert _roundtrip(v) == v


def test_a_hand_built_verdict_is_rendered_on_demand():
    v = Verdict(get("haptic.s_plus_t"), "verified")
    assert v.rendering is None
    assert v.rendered() == render(v.record)
    assert v.rendering is not None  # kept


@pytest.mark.parametrize(("change", "message"), [
    (lambda d: d.update(key="haptic.device"), "not on 'haptic.s_plus_t'"),
    (lambda d: d.update(status="interrupted"), "'interrupted'"),
    (lambda d: d.pop("rendering"), "rendering"),
    (lambda d: d["printed"][0].update(holds="yes"), "wrong type"),
    (lambda d: d.update(counterexample={"plants": 1}), "counterexample"),
], ids=["other-record", "unknown-status", "no-rendering", "outcome-holds-not-bool", "bad-counterexample"])
def test_from_data_rejects_malformed_data(verdicts, change, message):
    v = verdicts[0]
    assert v.key == "haptic.s_plus_t"
    data = json.loads(json.dumps(verdict_to_data(v)))
    change(data)
    with pytest.raises(InvalidValue, match=message):
        verdict_from_data(v.record, data)


def test_outcome_and_counterexample_roundtrip():
    cex = Counterexample({"P": "1/s"}, "s = 1j", {"lhs": "(1.0 + 0.0j)"}, "detail")
    o = Outcome("randomized", False, 7, cex, "found", 0.25)
    assert outcome_from_data(json.loads(json.dumps(outcome_to_data(o)))) == o
    assert Counterexample.from_data(cex.to_data()) == cex
    assert cex != Counterexample({"P": "2/s"}, "s = 1j", {"lhs": "(1.0 + 0.0j)"}, "detail")


def test_rendering_of_a_form_without_a_printer():
    class Unknown:
        pass

    assert FormTex.of(None) is None
    assert FormTex.of(Unknown()) == FormTex("Unknown", None)
    assert Rendering().derivation == ()
