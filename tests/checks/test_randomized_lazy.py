"""A failure raised through hypothesis does not format its counterexample (the report stays lazy)."""

from hapticsym.checks.outcome import Counterexample
from hapticsym.checks.randomized.driver import _Falsified


class _CountingReport:
    def __init__(self):
        self.calls = 0

    def materialize(self):
        self.calls += 1
        return {"P": "1/s"}


def test_falsified_keeps_the_report_lazy():
    report = _CountingReport()
    cex = Counterexample(report, "s = 1j", {"lhs": "1"})
    exc = _Falsified(cex)
    assert exc.counterexample is cex
    assert report.calls == 0
    assert cex.plant_strings() == {"P": "1/s"} and report.calls == 1  # formatted when shown, once
