"""hapticsym.checks: exact and randomized verification of the catalog, and the command line.

* :func:`check_exact` -- decides a form by exact arithmetic on its model;
* :func:`check_randomized` -- falsification search with hypothesis on random
  exact plants, evaluated in mpmath;
* :func:`judge` -- the verdict of one record (verified, erratum, failed, definition);
* :func:`run_records` -- a whole run, in parallel worker processes;
* :mod:`.strategies` -- the one source of random plants, shared with the tests.
"""

from .exact import check_exact
from .outcome import Counterexample, Outcome
from .randomized import RandomSettings, check_randomized, necessity_witnesses
from .report import as_json, record_line, summary_line
from .runner import Run, run_records
from .verdict import STATUSES, Verdict, judge

__all__ = [
    "check_exact", "check_randomized", "necessity_witnesses", "RandomSettings", "Outcome", "Counterexample",
    "judge", "Verdict", "STATUSES", "run_records", "Run", "as_json", "record_line", "summary_line",
]
