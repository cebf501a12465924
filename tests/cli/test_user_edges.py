"""User modules at the edges (issue 16): a bad declaration exits 2 naming the user's line; a record whose
check raises gets the verdict ``error`` (counted, in the JSON, not cached), the others are still checked."""

from __future__ import annotations

import json
import textwrap

import pytest

from hapticsym.checks.cache import VerdictCache
from hapticsym.checks.runner import Run
from hapticsym.checks.verdict import Verdict
from hapticsym.cli import main
from hapticsym.derivations import authoring

HEAD = """
import sympy as sp
from hapticsym.derivations import authoring as user
y, u, x, f, s = sp.symbols("y u x f s")
P, E, k, b, R, Q = sp.symbols("P E k b R Q")
loop = user.model("e16", [sp.Eq(y, P*(f - u)), sp.Eq(u, (k + b*s)*(y - x)), sp.Eq(x, E*u)], [y, u, x], [f])
ctx = user.context("e16.coupler", {R: user.response(loop, y, f)})
GOOD = 1/P + 1/(E + 1/(k + b*s))
user.identity("e16.good", "(E.1)", 1/R, GOOD, context="e16.coupler")
"""


class _Broken:
    def derive(self, record):
        return None.free_symbols  # a checker-side bug: AttributeError at run time


@pytest.fixture
def module(tmp_path, monkeypatch):
    """``module(name, body)``: a user module of HEAD + body on sys.path; registrations forgotten after."""
    monkeypatch.syspath_prepend(str(tmp_path))

    def write(name: str, body: str) -> str:
        (tmp_path / f"{name}.py").write_text(HEAD + textwrap.dedent(body), encoding="utf-8")
        return str(tmp_path / f"{name}.py")

    with authoring.scratch():
        yield write


@pytest.mark.parametrize(("name", "body", "message"), [
    ("e16_q", 'user.identity("e16.q", "(E.2)", 1/R, GOOD + Q, context="e16.coupler")\n',
     "Q is not declared by context 'e16.coupler'"),
    ("e16_none", 'user.identity("e16.n", "(E.2)", sp.Eq(R, P), None, context="e16.coupler")\n',
     "the left-hand side is Eq(R, P) (Equality); expected a sympy expression"),
    ("e16_inf", 'user.limit("e16.l", "(E.2)", R, P, "infinity", 0, context="e16.coupler")\n',
     "the limit point is the string 'infinity'"),
    ("e16_sig", 'user.model("e16b", [sp.Eq(y, P*(f - u)), sp.Eq(u, k*y + Q)], [y, u], [f])\n',
     "the term Q is free of the signals [y, u] and inputs [f]"),
], ids=["undeclared-symbol-Q", "identity-rhs-None", "limit-point-infinity-string", "model-undeclared-signal"])
def test_bad_declaration_exits_2_at_the_users_line(capsys, module, name, body, message):
    path = module(name, body)
    assert main(["check", "--module", name, "--no-cache", "--jobs", "1", "--max-examples", "5"]) == 2
    err = capsys.readouterr().err
    assert message in err
    assert f"{path}:10:" in err  # the declaring line of the user's file (HEAD is 9 lines)
    assert err.count(f"{path}:") == 1  # named once (the loader adds no second location)
    assert "authoring.py" not in err and "Traceback" not in err


def test_a_record_whose_check_raises_is_error_and_the_others_are_checked(capsys, module, tmp_path, monkeypatch):
    monkeypatch.setenv("HAPTICSYM_CACHE_DIR", str(tmp_path / "cache"))
    module("e16_raises", 'from tests.cli.test_user_edges import _Broken\n'
                         'user.identity("e16.broken", "(E.3)", 1/R, GOOD, context="e16.coupler", recipe=_Broken())\n')
    report = tmp_path / "run.json"
    assert main(["check", "--module", "e16_raises", "--jobs", "1", "--max-examples", "5",
                 "--json", str(report)]) == 1
    out = capsys.readouterr().out
    assert "e16.good" in out and "verified" in out
    line = next(x for x in out.splitlines() if "e16.broken" in x)
    assert " error " in line
    assert "1 error (the check raised)" in out
    data = json.loads(report.read_text(encoding="utf-8"))
    assert data["summary"]["error"] == 1 and data["summary"]["verified"] == 1
    broken = next(v for v in data["verdicts"] if v["key"] == "e16.broken")
    assert broken["status"] == "error" and "AttributeError" in broken["note"]
    # not cached: the next run checks it again (the verified one comes from the cache)
    assert main(["check", "--module", "e16_raises", "--jobs", "1", "--max-examples", "5"]) == 1
    assert "(1 from the cache)" in capsys.readouterr().out


def test_error_verdict_is_not_cacheable():
    from hapticsym.derivations.statements.registry import records

    rec = records()[0]
    assert not VerdictCache.cacheable(Verdict(rec, "error", note="boom"))
    assert VerdictCache.cacheable(Verdict(rec, "verified"))
    assert Run([Verdict(rec, "error"), Verdict(rec, "failed")], 0.0).errors == 1
