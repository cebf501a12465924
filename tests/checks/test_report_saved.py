"""The JSON report: written from what the verdicts carry (nothing derived), and read back into the same run."""

from __future__ import annotations

import dataclasses
import json
import re

import pytest
import sympy as sp

from hapticsym.checks import RandomSettings, run_records
from hapticsym.checks.report import (
    REPORT_FORMAT,
    as_json,
    label_width_of,
    package_version,
    record_json,
    record_line,
    write_json,
)
from hapticsym.checks.saved import load_report, run_from_json, settings_from_json
from hapticsym.checks.verdict import judge
from hapticsym.derivations import IdentityClaim, Kind, Record, get
from hapticsym.derivations.errors import DerivationError, InvalidArgument, InvalidValue
from hapticsym.derivations.recipes.derive import Express
from hapticsym.derivations.symbols import S, T

SETTINGS = RandomSettings(max_examples=6, seed=3)
KEYS = ["haptic.s_plus_t", "haptic.environment_from_complementary", "haptic.sensitivity", "haptic.device",
        "haptic.theta_s_feasibility"]


@pytest.fixture(scope="module")
def run():
    return run_records([get(k) for k in KEYS], SETTINGS, jobs=1)


def _forbid_derivation(monkeypatch) -> None:
    """Make deriving a record (or asking its derivation steps) an error, for the rest of a test."""
    def boom(self, *args):
        raise AssertionError(f"{self.key} was derived")

    monkeypatch.setattr(Record, "derived", property(boom))
    monkeypatch.setattr(Record, "derivation_steps", boom)


@pytest.fixture
def no_derivation(monkeypatch):
    _forbid_derivation(monkeypatch)


def test_report_is_written_without_deriving(run, no_derivation):
    doc = json.loads(json.dumps(as_json(run, SETTINGS)))
    rec = doc["records"][1]
    assert rec["key"] == "haptic.environment_from_complementary"
    assert rec["derived"] == r"R_d = \frac{- P T + P}{\Theta + 1}"
    assert rec["erratum"]["corrected"] == rec["derived"]
    assert rec["derivation"] and rec["derivation"][0].startswith("express the left side")


def test_the_record_objects_keep_their_keys(run):
    doc = as_json(run, SETTINGS)
    assert list(doc["records"][0]) == ["key", "label", "part", "chapter", "kind", "status", "methods", "examples",
                                       "seconds", "hypotheses", "conventions", "printed", "derived",
                                       "source_latex", "derivation", "note", "counterexample", "checks"]
    assert doc["format"] == REPORT_FORMAT and doc["settings"] == {"max_examples": 6, "seed": 3, "dps": 30,
                                                                   "shrink": True}
    assert [v["key"] for v in doc["verdicts"]] == KEYS


class _Broken(Express):
    def derive(self, record):
        raise DerivationError("this recipe always fails")


def test_a_failed_derivation_is_reported(monkeypatch):
    rec = Record(key="test.broken", label="(0.0)", chapter=3, kind=Kind.IDENTITY, statement="t", context="haptic",
                 printed=IdentityClaim(S + T, sp.Integer(1)), recipe=_Broken(), section="test")
    v = judge(rec, SETTINGS)
    _forbid_derivation(monkeypatch)
    out = record_json(v)
    assert out["status"] == "failed" and "this recipe always fails" in out["note"]
    assert out["printed"] == "S + T = 1" and out["derived"] is None
    assert out["derivation"] == ["express the left side in the symbols of the right side (sympy solve + cancel)"]


def test_saved_report_reads_back_into_the_same_run(run, tmp_path, no_derivation):
    path = tmp_path / "r.json"
    write_json(run, path, SETTINGS)
    saved = load_report(path)
    assert saved.run.verdicts == run.verdicts
    assert all(a.record is b.record for a, b in zip(saved.run.verdicts, run.verdicts))
    assert saved.run.seconds == run.seconds
    assert saved.settings == SETTINGS and settings_from_json(path) == SETTINGS
    assert saved.source == str(path) and saved.version
    assert run_from_json(json.loads(path.read_text(encoding="utf-8"))).verdicts == run.verdicts
    # and writes the same report again
    assert json.loads(json.dumps(as_json(saved.run, saved.settings))) == json.loads(path.read_text(encoding="utf-8"))


def test_a_record_the_catalog_no_longer_has_is_named(run):
    doc = json.loads(json.dumps(as_json(run, SETTINGS)))
    doc["verdicts"][2]["key"] = "haptic.gone_since"
    with pytest.raises(InvalidValue, match=re.escape("'haptic.gone_since', a record the catalog no longer has")):
        run_from_json(doc)


@pytest.mark.parametrize(("content", "message"), [
    ("not json at all", "is not a hapticsym report: not JSON"),
    ('{"records": [], "summary": {}}', "is a report of an older hapticsym, without the verdict data"),
    ('{"format": "hapticsym-report", "format_version": 99, "verdicts": []}', "format version 99"),
    ('{"format": "hapticsym-report", "format_version": 1, "records": []}', "holds no verdict data"),
    ('{"format": "hapticsym-report", "format_version": 1, "verdicts": [{"status": "verified"}]}',
     "names no record"),
    ('{"format": "hapticsym-report", "format_version": 1, "verdicts": [], "settings": {"seed": 1}}',
     "settings"),
], ids=["not-json", "old-report-without-format", "newer-format", "no-verdicts", "verdict-without-key",
        "bad-settings"])
def test_a_file_that_is_not_a_report_is_named(tmp_path, content, message):
    path = tmp_path / "x.json"
    path.write_text(content, encoding="utf-8")
    with pytest.raises(InvalidValue, match=message) as info:
        run_from_json(path)
    assert str(path) in str(info.value) or "names no record" in message


def test_a_missing_file_and_a_wrong_argument():
    with pytest.raises(InvalidValue, match=re.escape("cannot read the report '/nonexistent/r.json'")):
        run_from_json("/nonexistent/r.json")
    with pytest.raises(InvalidArgument, match="int"):
        run_from_json(3)


# ---------------------------------------------------------------- issue 16: how the run was made, whole labels
@pytest.mark.parametrize(("kwargs", "expected"), [
    ({}, {"seed": None, "max_examples": None, "jobs": None, "command_line": None}),
    ({"settings": SETTINGS}, {"seed": 3, "max_examples": 6, "jobs": None, "command_line": None}),
    ({"settings": SETTINGS, "jobs": 2, "command_line": "hapticsym check --seed 3"},
     {"seed": 3, "max_examples": 6, "jobs": 2, "command_line": "hapticsym check --seed 3"}),
], ids=["nothing-said-null", "settings-give-seed-and-examples", "jobs-and-command-line"])
def test_the_summary_says_how_the_run_was_made(run, kwargs, expected):
    summary = as_json(run, **kwargs)["summary"]
    assert {k: summary[k] for k in expected} == expected
    assert summary["version"] == package_version() != ""


def test_jobs_and_command_line_are_read_back(run, tmp_path):
    path = tmp_path / "r.json"
    write_json(run, path, SETTINGS, jobs=2, command_line="hapticsym check --jobs 2")
    saved = load_report(path)
    assert (saved.jobs, saved.command_line) == (2, "hapticsym check --jobs 2")


@pytest.mark.parametrize(("summary", "jobs", "command_line"), [
    ({"verified": 1, "complete": True}, None, None),
    ({"jobs": "two", "command_line": 3}, None, None),
    (None, None, None),
], ids=["older-report-without-the-fields", "fields-of-the-wrong-type-ignored", "no-summary"])
def test_older_or_odd_summaries_still_load(run, summary, jobs, command_line):
    doc = json.loads(json.dumps(as_json(run, SETTINGS)))
    if summary is None:
        del doc["summary"]
    else:
        doc["summary"] = summary
    saved = load_report(doc)
    assert saved.run.verdicts == run.verdicts
    assert (saved.jobs, saved.command_line) == (jobs, command_line)


def test_record_line_prints_a_long_label_whole(run):
    v = run.verdicts[0]
    long = Record(key="test.long", label="Section 9.9.9", part="a part long enough to pass the old column width",
                  chapter=9, kind=Kind.IDENTITY, statement="t", context="haptic", printed=IdentityClaim(S, S))
    assert len(long.display_label) > 34
    line = record_line(dataclasses.replace(v, record=long))
    assert line.startswith(long.display_label + " ") and "…" not in line
    width = label_width_of([long, v.record])
    assert width == len(long.display_label)
    assert record_line(v, width).index(v.key) == width + 1  # the key column after the widest label
    assert label_width_of([v.record]) == 34
