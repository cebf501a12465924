"""Packaging: one import package ``hapticsym`` (derivations, checks, numeric, cli); no stray top-level modules."""

from __future__ import annotations

import re
import subprocess
import sys
import tomllib
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def test_every_subpackage_is_listed_in_pyproject():
    conf = tomllib.loads((ROOT / "pyproject.toml").read_text())
    listed = set(conf["tool"]["setuptools"]["packages"])
    mapping = conf["tool"]["setuptools"]["package-dir"]
    found = set()
    for name, folder in mapping.items():
        for init in (ROOT / folder).rglob("__init__.py"):
            rel = init.parent.relative_to(ROOT / folder)
            found.add(".".join([name, *rel.parts]) if rel.parts else name)
    assert found == listed


def test_wheel_installs_only_the_hapticsym_package(tmp_path):
    proc = subprocess.run([sys.executable, "-m", "pip", "wheel", "--no-deps", "-q", "-w", str(tmp_path), str(ROOT)],
                          capture_output=True, text=True, check=False)
    if proc.returncode != 0:
        pytest.skip(f"could not build a wheel here: {proc.stderr[-300:]}")
    wheel = next(tmp_path.glob("hapticsym-*.whl"))
    names = zipfile.ZipFile(wheel).namelist()
    tops = {n.split("/")[0] for n in names if not n.split("/")[0].endswith(".dist-info")}
    assert tops == {"hapticsym"}
    assert "hapticsym/derivations/statements/data/equations.tsv" in names
    assert any(n.startswith("hapticsym/checks/") for n in names)
    assert any(n.startswith("hapticsym/numeric/") for n in names)
    assert any(n.startswith("hapticsym/cli/") for n in names)
    assert not any(n.startswith("hapticsym/__init__") for n in names)  # a namespace package


def test_ci_runs_the_readme_test_command_verbatim():
    root = ROOT
    readme = (root / "README.md").read_text(encoding="utf-8")
    blocks = re.findall(r"```sh\n(.*?)```", readme, re.S)
    test_cmd = next(b for b in blocks if "pytest" in b and b.startswith("python3 -m venv"))
    assert test_cmd.strip() in (root / ".ci" / "run").read_text(encoding="utf-8")
    main_cmd = next(b for b in blocks if b.strip().endswith("hapticsym check"))
    assert main_cmd.startswith("python3 -m venv .venv && .venv/bin/pip install . ")
