"""The code base stays ruff-clean (the linter is part of the test command) and its rooms small."""

from __future__ import annotations

import ast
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


#: generated code is excepted from the size limits (``hapticsym kernels`` writes it)
GENERATED = {"numeric/_generated_kernels.py"}
MAX_MODULE_LINES = 600
MAX_FUNCTION_LINES = 80


def _package_sources() -> list[Path]:
    return sorted(p for d in ("derivations", "checks", "numeric", "cli") for p in (ROOT / d).rglob("*.py")
                  if p.relative_to(ROOT).as_posix() not in GENERATED)


def long_functions(source: str, limit: int = MAX_FUNCTION_LINES) -> list[tuple[str, int]]:
    """``(name, lines)`` of every function or method of ``source`` longer than ``limit`` lines."""
    out = []
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            n = node.end_lineno - node.lineno + 1
            if n > limit:
                out.append((node.name, n))
    return out


def test_size_limits_catch_a_long_function():
    body = "\n".join(f"    x{i} = {i}" for i in range(MAX_FUNCTION_LINES))
    assert long_functions(f"def f():\n{body}\n") == [("f", MAX_FUNCTION_LINES + 1)]
    assert long_functions("def g():\n    return 1\n") == []


def test_no_module_above_600_lines_and_no_function_above_80():
    sources = _package_sources()
    assert len(sources) > 60
    big = [(p.relative_to(ROOT).as_posix(), n) for p in sources
           if (n := len(p.read_text(encoding="utf-8").splitlines())) > MAX_MODULE_LINES]
    assert not big, f"hand-written modules above {MAX_MODULE_LINES} lines (split them by job): {big}"
    long = [(p.relative_to(ROOT).as_posix(), name, n) for p in sources
            for name, n in long_functions(p.read_text(encoding="utf-8"))]
    assert not long, f"functions above {MAX_FUNCTION_LINES} lines (extract named helpers): {long}"
