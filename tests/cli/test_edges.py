"""The command line at its edges (issue 16): bad input refused with exit 2 and a message naming it, names
copied from the output accepted back, the version and the run's making in the JSON report, no traceback."""

from __future__ import annotations

import importlib.metadata
import json
import shlex
from pathlib import Path

import pytest

from hapticsym.checks import report
from hapticsym.checks.saved import load_report
from hapticsym.cli import main, version_text
from hapticsym.derivations import authoring
from hapticsym.derivations.statements.registry import records

DATA = Path(__file__).resolve().parents[1] / "data"
SHARED = "Section 3.3.2"  # a label of several records, told apart by their part
SHARED_KEYS = [r.key for r in records() if r.label == SHARED]


@pytest.fixture
def user_module(monkeypatch):
    """The example user package importable, and whatever it registers forgotten after the test."""
    monkeypatch.syspath_prepend(str(DATA))
    with authoring.scratch():
        yield


@pytest.fixture
def a_file(tmp_path):
    path = tmp_path / "taken.txt"
    path.write_text("not a folder\n", encoding="utf-8")
    return path


# ---------------------------------------------------------------- bad input: exit 2, a message naming it
@pytest.mark.parametrize(("args", "message"), [
    (["examples", "--chapter", "3", "--out", "{file}"], "--out '{file}': is an existing file, expected a folder"),
    (["examples", "--chapter", "3", "--out", "{file}/figures"], "'{file}' is a file, expected a folder"),
    (["show", "(3.99)"], "no record with key or label '(3.99)'; closest: '(3.9)'"),
    (["show", "(3.99)"], "(a record of a module of yours: add --module NAME)"),
    (["show", "Secton 2.2 [K = C]"], "closest: 'Section 2.2 [K = C]'"),
    (["show", "haptic.s_plus_tt"], "closest: 'haptic.s_plus_t'"),
    (["show", "(3.*"], "no record with key or label '(3.*'"),
    (["check", "--only", "Secton 2.2 [K = C]"], "matches no record key or label; closest: 'Section 2.2 [K = C]'"),
    (["list", "--only", "(3.99)"], "--only pattern '(3.99)' matches no record key or label; closest: '(3.9)'"),
], ids=["examples-out-is-a-file", "examples-out-under-a-file", "show-unknown-label-suggests-close-label",
        "show-unknown-hints-at-module", "show-label-typo-suggests-label", "show-key-typo-suggests-key",
        "show-glob-is-not-a-name", "check-only-typo-suggests-label", "list-only-unknown-suggests-close"])
def test_bad_input_exits_2_naming_the_value(capsys, a_file, args, message):
    args = [a.format(file=a_file) for a in args]
    assert main(args) == 2
    err = capsys.readouterr().err
    assert message.format(file=a_file) in err
    assert "Traceback" not in err


def test_examples_out_a_file_writes_nothing(capsys, a_file):
    assert main(["examples", "--chapter", "3", "--out", str(a_file)]) == 2
    assert a_file.read_text(encoding="utf-8") == "not a folder\n"
    assert not list(a_file.parent.glob("chapter3*"))


@pytest.mark.parametrize(("args", "message"), [
    (["show", "no.such.record", "--module", "user_example.coupler"],
     "(looked in the catalog and in --module 'user_example.coupler')"),
    (["check", "--module", "user_example.coupler", "--only", "(3.9)"],
     "among the --module records; the built-in catalog has '(3.9)': add --with-catalog"),
    (["list", "--module", "user_example.coupler", "--only", "(C.1)", "--only", "(3.1)"],
     "the built-in catalog has '(3.1)': add --with-catalog"),
], ids=["show-with-module-says-where-it-looked", "check-module-only-catalog-label-hints-with-catalog",
        "list-module-only-catalog-label-hints-with-catalog"])
def test_module_runs_hint_at_what_is_missing(capsys, user_module, args, message):
    assert main(args) == 2
    assert message in capsys.readouterr().err


def test_a_pattern_nobody_matches_gets_no_with_catalog_hint(capsys, user_module):
    assert main(["check", "--module", "user_example.coupler", "--only", "zzz*"]) == 2
    err = capsys.readouterr().err
    assert "matches no record" in err and "--with-catalog" not in err


# ---------------------------------------------------------------- names copied from the output work back
def test_a_label_copied_from_list_selects_its_record(capsys):
    assert main(["list"]) == 0
    line = next(x for x in capsys.readouterr().out.splitlines() if "haptic.controller_sign_convention" in x)
    label = line.split("  ")[0].strip()
    assert label == "Section 2.2 [K = C]"  # brackets included: a glob would read [K = C] as a class
    assert main(["list", "--only", label]) == 0
    out = capsys.readouterr().out.strip().splitlines()
    assert len(out) == 1 and "haptic.controller_sign_convention" in out[0]


def test_check_prints_long_labels_whole_and_aligned(capsys):
    only = ["--only", SHARED, "--only", "(3.1)"]
    assert main(["check", *only, "--max-examples", "3", "--jobs", "1", "--no-cache"]) == 0
    lines = capsys.readouterr().out.strip().splitlines()[:-1]
    labels = {r.key: r.display_label for r in records() if r.label == SHARED or r.label == "(3.1)"}
    assert len(lines) == len(labels) == len(SHARED_KEYS) + 1
    longest = max(map(len, labels.values()))
    assert longest > 34  # the old column width: these labels were cut with an ellipsis
    for line in lines:
        key = line[longest + 1:].split()[0]
        assert line.startswith(labels[key] + " "), line  # the label whole, the key column aligned after it
    assert not any("…" in line for line in lines)


def test_a_label_copied_from_check_selects_its_record(capsys):
    assert main(["check", "--only", SHARED, "--max-examples", "3", "--jobs", "1"]) == 0
    first = capsys.readouterr().out.splitlines()[0]
    label = first[:first.index(" haptic.")].rstrip()
    assert main(["show", label]) == 0
    out = capsys.readouterr().out
    assert out.startswith(label + "  (") and out.count("  statement:") == 1


@pytest.mark.parametrize(("name", "key"), [
    ("(3.9)", "haptic.environment_from_complementary"),
    ("haptic.environment_from_complementary", "haptic.environment_from_complementary"),
    ("Section 2.2 [K = C]", "haptic.controller_sign_convention"),
], ids=["label", "key", "label-with-part"])
def test_show_takes_a_key_or_a_label(capsys, name, key):
    assert main(["show", name]) == 0
    out = capsys.readouterr().out
    assert out.splitlines()[0].split("  (")[1].startswith(key + ",")
    assert out.count("  statement:") == 1


def test_show_a_shared_label_shows_every_record_in_full(capsys):
    assert main(["show", SHARED]) == 0
    out = capsys.readouterr().out
    assert out.startswith(f"'{SHARED}' is the label of {len(SHARED_KEYS)} records:")
    assert out.count("  statement:") == len(SHARED_KEYS) > 1
    heads = [line for line in out.splitlines() if line.startswith(SHARED + " [")]
    assert [h.split("  (")[1].split(",")[0] for h in heads] == SHARED_KEYS


def test_show_a_module_record_by_label(capsys, user_module):
    assert main(["show", "(C.1)", "--module", "user_example.coupler"]) == 0
    assert "derived:" in capsys.readouterr().out


# ---------------------------------------------------------------- the version, and how a run was made
def test_version_is_the_installed_metadata(capsys):
    with pytest.raises(SystemExit) as info:
        main(["--version"])
    assert info.value.code == 0
    assert capsys.readouterr().out.strip() == f"hapticsym {importlib.metadata.version('hapticsym')}"


def test_version_of_a_source_checkout_without_metadata(capsys, monkeypatch):
    def missing(name):
        raise importlib.metadata.PackageNotFoundError(name)

    monkeypatch.setattr(report, "version", missing)
    assert report.package_version() == report.UNKNOWN_VERSION == "unknown"
    assert version_text() == "hapticsym unknown (no installed metadata: pip install -e .)"
    with pytest.raises(SystemExit) as info:
        main(["--version"])
    assert info.value.code == 0
    assert capsys.readouterr().out.startswith("hapticsym unknown")


def test_json_summary_says_version_seed_examples_jobs_and_command(capsys, tmp_path):
    path = tmp_path / "r.json"
    argv = ["check", "--only", "Section 2.2 [K = C]", "--max-examples", "7", "--seed", "5", "--jobs", "1",
            "--json", str(path)]
    assert main(argv) == 0
    summary = json.loads(path.read_text(encoding="utf-8"))["summary"]
    assert summary["version"] == importlib.metadata.version("hapticsym")
    assert (summary["seed"], summary["max_examples"], summary["jobs"]) == (5, 7, 1)
    assert shlex.split(summary["command_line"]) == ["hapticsym", *argv]  # copyable into a shell
    saved = load_report(path)
    assert (saved.jobs, saved.command_line) == (1, summary["command_line"])


def test_a_report_without_the_new_summary_fields_still_loads(capsys, tmp_path):
    path = tmp_path / "r.json"
    assert main(["check", "--only", "(3.1)", "--max-examples", "3", "--jobs", "1", "--json", str(path)]) == 0
    doc = json.loads(path.read_text(encoding="utf-8"))
    for field in ("version", "seed", "max_examples", "jobs", "command_line"):
        del doc["summary"][field]  # as a report of the version before issue 16 has it
    older = tmp_path / "older.json"
    older.write_text(json.dumps(doc), encoding="utf-8")
    saved = load_report(older)
    assert [v.key for v in saved.run.verdicts] == ["haptic.s_plus_t"]
    assert (saved.jobs, saved.command_line) == (None, None)
    assert main(["errata", "--from-json", str(older), "-o", str(tmp_path / "e.md")]) == 0


# ---------------------------------------------------------------- a reader that leaves: no traceback
class _ClosedPipe:
    def write(self, text):
        raise BrokenPipeError(32, "Broken pipe")

    def flush(self):
        pass

    def fileno(self):
        raise OSError("not a real file")


def test_a_closed_pipe_ends_quietly(capsys, monkeypatch):
    monkeypatch.setattr("sys.stdout", _ClosedPipe())
    assert main(["show", SHARED]) == 141
    assert "Traceback" not in capsys.readouterr().err


def test_from_json_only_takes_a_copied_label_too(capsys, tmp_path):
    path = tmp_path / "r.json"
    assert main(["check", "--only", "(3.9)", "--only", "Section 2.2 [K = C]", "--max-examples", "3", "--jobs", "1",
                 "--json", str(path)]) == 0
    assert main(["errata", "--from-json", str(path), "--only", "Section 2.2 [K = C]", "-o", str(tmp_path / "e.md")]) \
        == 0
    text = (tmp_path / "e.md").read_text(encoding="utf-8")
    assert "haptic.controller_sign_convention" in text and "haptic.environment_from_complementary" not in text
