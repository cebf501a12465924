"""Publishing from a saved report: the same bytes as from the live run, and no derivation at all."""

from __future__ import annotations

import json

import pytest

from hapticsym.checks import RandomSettings, errata_report, latex_document, run_records
from hapticsym.checks.report import as_json, write_json
from hapticsym.checks.saved import load_report
from hapticsym.derivations import Record, get

SETTINGS = RandomSettings(max_examples=6)
#: a verified identity, two errata (one with a counterexample on a value claim), a definition checked against
#: the model, a plain definition, an inequality with a proof
KEYS = ["haptic.s_plus_t", "haptic.environment_from_complementary", "example.3_3_1.damping_ratio",
        "haptic.sensitivity", "haptic.device", "haptic.s_t_feasibility"]


@pytest.fixture(scope="module")
def live():
    return run_records([get(k) for k in KEYS], SETTINGS, jobs=1)


@pytest.fixture
def saved(live, tmp_path, monkeypatch):
    path = tmp_path / "report.json"
    write_json(live, path, SETTINGS)

    def boom(self, *args):
        raise AssertionError(f"{self.key} was derived")

    monkeypatch.setattr(Record, "derived", property(boom))
    monkeypatch.setattr(Record, "derivation_steps", boom)
    return load_report(path)


def test_document_from_saved_report_is_byte_identical(live, saved):
    doc = latex_document(saved.run, saved.settings)
    assert doc == latex_document(live, SETTINGS)
    assert "\\tag{3.9, corrected}" in doc and "anchor identity" in doc


def test_errata_report_from_saved_report_is_byte_identical(live, saved):
    report = errata_report(saved.run, saved.settings)
    assert report == errata_report(live, SETTINGS)
    assert report.count("\n## ") == 2


def test_saved_report_keeps_the_run_settings_in_the_text(saved):
    assert "seed 0, 6 random cases per form" in latex_document(saved.run, saved.settings)


def test_an_edited_note_shows_in_the_document(live, saved, tmp_path):
    """The document is built from the saved verdicts (not from a new check): an edit of the file shows."""
    path = tmp_path / "edited.json"
    doc = json.loads(json.dumps(as_json(live, SETTINGS)))
    doc["verdicts"][0]["note"] = "edited in the file"
    path.write_text(json.dumps(doc), encoding="utf-8")
    assert "edited in the file" in latex_document(load_report(path).run)
