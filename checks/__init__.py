"""hapticsym.checks: exact and randomized verification of the catalog, and the command line.

* :func:`check_exact` -- decides a form by exact arithmetic on its model;
* :func:`check_randomized` -- falsification search with hypothesis on random
  exact plants, evaluated in mpmath;
* :func:`judge` -- the verdict of one record (verified, erratum, failed, definition);
* :func:`run_records` -- a whole run, in parallel worker processes; :func:`iter_verdicts` streams it,
  each verdict in catalog order as soon as it (and every earlier one) is known;
* :class:`VerdictCache` -- verdicts cached by content (:mod:`.cache`); :func:`run_from_json` -- a run
  read back from the report of ``hapticsym check --json`` (:mod:`.saved`);
* :func:`to_latex`, :func:`latex_document`, :func:`errata_report` -- publishing:
  one record's equation, the LaTeX document of a run, the Markdown errata report;
* :func:`audit` -- the self-audit: mutants of every derived form, rejected or not (:mod:`.mutate`);
* :mod:`.strategies` -- the one source of random plants, shared with the tests;
* :mod:`.pytest_plugin` -- ``pytest --hapticsym`` and the ``hapticsym_records`` marker.
"""

from hapticsym.checks.cache import VerdictCache
from hapticsym.checks.exact import check_exact
from hapticsym.checks.mutate import Audit, audit
from hapticsym.checks.outcome import Counterexample, Outcome
from hapticsym.checks.publish import errata_report, latex_document, to_latex
from hapticsym.checks.randomized import RandomSettings, check_randomized, necessity_witnesses
from hapticsym.checks.report import as_json, record_line, summary_line
from hapticsym.checks.runner import Run, RunInterrupted, iter_verdicts, run_records
from hapticsym.checks.saved import run_from_json
from hapticsym.checks.verdict import STATUSES, Verdict, judge

__all__ = [
    "check_exact", "check_randomized", "necessity_witnesses", "RandomSettings", "Outcome", "Counterexample",
    "judge", "Verdict", "STATUSES", "run_records", "iter_verdicts", "Run", "RunInterrupted",
    "VerdictCache", "run_from_json", "as_json", "record_line", "summary_line",
    "audit", "Audit",
    "to_latex", "latex_document", "errata_report",
]
