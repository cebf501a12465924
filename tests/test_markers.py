"""The ``slow`` marker: carried by at least one test, and deselected by the suite's default options."""

from __future__ import annotations

import ast
import os
import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DESELECTED = re.compile(r"\((\d+) deselected\)")


def _is_slow_marker(node: ast.expr) -> bool:
    return ast.unparse(node) in ("pytest.mark.slow", "mark.slow")


def _slow_tests() -> dict[str, set[str]]:
    """Test file (relative to the root) -> names of its test functions decorated with ``pytest.mark.slow``."""
    found: dict[str, set[str]] = {}
    for path in sorted((ROOT / "tests").rglob("test_*.py")):
        tree = ast.parse(path.read_text(encoding="utf-8"))
        names = {node.name for node in ast.walk(tree) if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef)
                 and any(_is_slow_marker(d) for d in node.decorator_list)}
        if names:
            found[path.relative_to(ROOT).as_posix()] = names
    return found


def test_slow_tests_exist_and_are_deselected_by_default():
    slow = _slow_tests()
    assert slow, "no test carries @pytest.mark.slow"
    env = {k: v for k, v in os.environ.items() if k != "PYTEST_ADDOPTS"}
    proc = subprocess.run([sys.executable, "-m", "pytest", "--collect-only", "-q", "-p", "no:cacheprovider", *slow],
                          cwd=ROOT, env=env, capture_output=True, text=True, check=False)
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-2000:]
    lines = proc.stdout.strip().splitlines()
    collected = [line.split("[")[0] for line in lines if "::" in line]
    assert collected, "the default collection of these files came out empty"
    for file, names in slow.items():
        assert not {f"{file}::{name}" for name in names} & set(collected), (file, names)
    deselected = DESELECTED.search(lines[-1])
    assert deselected and int(deselected.group(1)) >= sum(map(len, slow.values())), lines[-1]
