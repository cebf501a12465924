"""The verdict cache and ``--from-json`` from the command line: a second run reads the cache, an edited
record alone is checked again, ``--no-cache`` and ``cache clear``, documents built from a saved report."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from hapticsym.cli import main

USER_EXAMPLE = Path(__file__).resolve().parents[1] / "data" / "user_example"


def _hapticsym(cwd: Path, *args: str) -> subprocess.CompletedProcess:
    env = {**os.environ, "PYTHONPATH": str(cwd)}
    return subprocess.run([sys.executable, "-m", "hapticsym.cli", *args], cwd=cwd, env=env, capture_output=True,
                          text=True, timeout=300)


def _lines(out: str) -> dict[str, str]:
    """Record key -> its line (the key is the second column)."""
    return {line.split()[1]: line for line in out.splitlines() if "user_example." in line}


@pytest.fixture
def user_module(tmp_path: Path) -> Path:
    shutil.copytree(USER_EXAMPLE, tmp_path / "user_example")
    return tmp_path


def test_second_run_reads_the_cache_and_an_edited_record_alone_is_checked_again(user_module):
    args = ("check", "--module", "user_example.coupler", "--max-examples", "10", "--jobs", "1")
    first = _hapticsym(user_module, *args)
    assert first.returncode == 0, first.stderr
    fresh = _lines(first.stdout)
    assert fresh and not any(line.endswith("cached") for line in fresh.values())
    assert "from the cache" not in first.stdout

    second = _hapticsym(user_module, *args)
    assert second.returncode == 0, second.stderr
    again = _lines(second.stdout)
    assert set(again) == set(fresh) and all(line.endswith("cached") for line in again.values())
    assert f"({len(fresh)} from the cache)" in second.stdout
    # the cached lines say the same as the fresh ones, but for the time
    assert {k: v.rsplit(maxsplit=1)[0] for k, v in again.items()} == \
        {k: v.rsplit(maxsplit=1)[0] for k, v in fresh.items()}

    module = user_module / "user_example" / "coupler.py"
    text = module.read_text(encoding="utf-8")
    edited = text.replace("a rigid coupler (k -> oo) joins device and environment",
                          "a rigid coupler (k -> oo) joins the device and the environment")
    assert edited != text
    module.write_text(edited, encoding="utf-8")
    third = _hapticsym(user_module, *args)
    assert third.returncode == 0, third.stderr
    after = _lines(third.stdout)
    assert not after["user_example.rigid_coupler"].endswith("cached")
    assert after["user_example.felt_admittance"].endswith("cached")
    assert f"({len(fresh) - 1} from the cache)" in third.stdout

    bypass = _hapticsym(user_module, *args, "--no-cache")
    assert bypass.returncode == 0 and "from the cache" not in bypass.stdout
    assert not any(line.endswith("cached") for line in _lines(bypass.stdout).values())

    info = _hapticsym(user_module, "cache", "info")
    assert info.returncode == 0 and f": {len(fresh) + 1} cached verdicts" in info.stdout
    cleared = _hapticsym(user_module, "cache", "clear")
    assert cleared.returncode == 0 and f"removed {len(fresh) + 1} cached verdicts" in cleared.stdout
    assert "from the cache" not in _hapticsym(user_module, *args).stdout


def test_cache_folder_is_the_one_the_environment_names(tmp_path, monkeypatch, capsys):
    monkeypatch.setenv("HAPTICSYM_CACHE_DIR", str(tmp_path / "elsewhere"))
    assert main(["cache", "info"]) == 0
    assert capsys.readouterr().out.startswith(str(tmp_path / "elsewhere"))


@pytest.mark.parametrize("command", ["latex", "errata"])
def test_document_from_a_saved_report_equals_the_one_from_the_cache(tmp_path, command, capsys):
    sel = ["--only", "haptic.s_plus_t", "--only", "(3.9)", "--max-examples", "10", "--jobs", "1"]
    report = tmp_path / "run.json"
    assert main(["check", *sel, "--json", str(report), "--quiet"]) == 0
    capsys.readouterr()
    assert main([command, *sel]) == 0  # the verdicts of the check, from the cache (the timings in them too)
    live = capsys.readouterr().out
    assert main([command, "--from-json", str(report)]) == 0
    saved = capsys.readouterr().out
    assert saved == live
    assert "3.9" in saved  # the erratum (3.9) is in both outputs
    # --only selects among the saved records
    assert main([command, "--from-json", str(report), "--only", "haptic.s_plus_t"]) == 0
    only = capsys.readouterr().out
    assert "3.9" not in only and "over 1 record" in only if command == "errata" else "3.9" not in only


@pytest.mark.parametrize(("content", "message"), [
    (None, "no such file"),
    ("not json at all", "not"),
    (json.dumps({"rows": [1, 2]}), "is not a hapticsym report"),
    (json.dumps({"summary": {}, "records": []}), "older hapticsym, without the verdict data"),
], ids=["missing-file", "not-json", "not-a-hapticsym-report", "report-of-an-older-hapticsym"])
def test_from_json_refuses_what_is_not_a_report(tmp_path, capsys, content, message):
    path = tmp_path / "report.json"
    if content is not None:
        path.write_text(content, encoding="utf-8")
    assert main(["latex", "--from-json", str(path)]) == 2
    err = capsys.readouterr().err
    assert "--from-json" in err or str(path) in err, err
    assert message in err and "Traceback" not in err


def test_from_json_with_an_only_that_matches_nothing_is_refused(tmp_path, capsys):
    report = tmp_path / "run.json"
    assert main(["check", "--only", "haptic.s_plus_t", "--max-examples", "5", "--json", str(report), "-q"]) == 0
    capsys.readouterr()
    assert main(["errata", "--from-json", str(report), "--only", "no.such.*"]) == 2
    assert "no record" in capsys.readouterr().err


@pytest.mark.parametrize("option", [["--seed", "3"], ["--max-examples", "10"], ["--jobs", "1"], ["--no-cache"]],
                         ids=["seed", "max-examples", "jobs", "no-cache"])
def test_from_json_refuses_check_options_it_would_ignore(tmp_path, capsys, option):
    report = tmp_path / "run.json"
    assert main(["check", "--only", "haptic.s_plus_t", "--max-examples", "5", "--json", str(report), "-q"]) == 0
    capsys.readouterr()
    assert main(["latex", "--from-json", str(report), *option]) == 2
    err = capsys.readouterr().err
    assert option[0] in err and "--from-json" in err
