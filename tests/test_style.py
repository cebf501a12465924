"""The code base stays ruff-clean (the linter is part of the test command)."""

from __future__ import annotations

import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def test_ruff_check_is_clean():
    ruff = shutil.which("ruff")
    if ruff is None:
        proc = subprocess.run([sys.executable, "-m", "ruff", "--version"], capture_output=True, check=False)
        if proc.returncode != 0:
            pytest.skip("ruff is not installed (pip install -e '.[test]' installs it)")
        cmd = [sys.executable, "-m", "ruff"]
    else:
        cmd = [ruff]
    proc = subprocess.run(cmd + ["check", str(ROOT)], capture_output=True, text=True, check=False)
    assert proc.returncode == 0, proc.stdout + proc.stderr
