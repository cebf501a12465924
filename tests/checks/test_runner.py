"""Parallel runs give the same verdicts as serial ones."""

from __future__ import annotations

from hapticsym.checks import RandomSettings, run_records
from hapticsym.derivations import select


def test_parallel_equals_serial():
    recs = select(["(3.1)", "(3.9)", "(3.17)", "Example 3.3.1*", "(2.4)"])
    settings = RandomSettings(max_examples=20)
    a = run_records(recs, settings, jobs=1)
    b = run_records(recs, settings, jobs=2)
    assert [(v.key, v.status, v.examples) for v in a.verdicts] == [(v.key, v.status, v.examples) for v in b.verdicts]
    assert [str(v.counterexample) for v in a.verdicts] == [str(v.counterexample) for v in b.verdicts]
