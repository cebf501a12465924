"""Run the checkers over (part of) the catalog, in parallel worker processes.

Workers are forked after the catalog is loaded, so they share the records;
each returns plain data for one record at a time, and the parent rebuilds the
verdicts in catalog order.  ``jobs=1`` runs in-process.
"""

from __future__ import annotations

import multiprocessing as mp
import os
import time
from collections.abc import Sequence
from dataclasses import dataclass

from hapticsym.checks.randomized import RandomSettings
from hapticsym.checks.verdict import Verdict, judge
from hapticsym.derivations.statements.record import Record
from hapticsym.derivations.statements.registry import get

__all__ = ["Run", "run_records", "default_jobs"]


@dataclass
class Run:
    """The verdicts of one run and its wall time.

    Attributes
    ----------
    verdicts : list of Verdict
        One per record, in the order the records were given.
    seconds : float
        Wall time of the run.
    """

    verdicts: list[Verdict]
    seconds: float

    def count(self, status: str) -> int:
        """Count the verdicts with a status.

        Parameters
        ----------
        status : str
            One of :data:`~hapticsym.checks.verdict.STATUSES` (``"verified"``, ``"failed"``, ...).

        Returns
        -------
        int
            The number of records with that verdict.
        """
        return sum(1 for v in self.verdicts if v.status == status)

    @property
    def failed(self) -> int:
        """The number of records that failed."""
        return self.count("failed")


def default_jobs() -> int:
    """Worker processes by default: the CPUs available, at most 2 (the CI machine has 2).

    Returns
    -------
    int
        Between 1 and 2.
    """
    try:
        n = len(os.sched_getaffinity(0))
    except AttributeError:  # pragma: no cover - not Linux
        n = os.cpu_count() or 1
    return max(1, min(2, n))


def _work(args: tuple) -> tuple:
    key, settings = args
    v = judge(get(key), settings)
    return (key, v.status, v.methods, v.examples, v.seconds, v.counterexample, v.note, v.printed, v.derived)


# rough relative cost, so the slow records start first (randomized searches dominate)
def _cost(rec: Record) -> int:
    if rec.is_definition:
        return 1 if rec.consistency is None else 10
    if rec.erratum is not None or rec.kind.value == "proposition":
        return 50
    return 30 if rec.kind.value in ("inequality", "limit") else 20


def run_records(records: Sequence[Record], settings: RandomSettings | None = None, jobs: int = 1) -> Run:
    """Check ``records`` and return their verdicts in the given order.

    Parameters
    ----------
    records : sequence of Record
        The records to check.
    settings : RandomSettings, optional
        Examples per form and seed of the randomized checks (default ``RandomSettings()``).
    jobs : int
        Worker processes (1: in this process).  Records are handed out one at a
        time, slowest first.

    Returns
    -------
    Run
        The verdicts, in the order of ``records``, and the wall time.
    """
    settings = settings or RandomSettings()
    t0 = time.perf_counter()
    if jobs <= 1 or len(records) < 2 or "fork" not in mp.get_all_start_methods():
        verdicts = [judge(r, settings) for r in records]
        return Run(verdicts, time.perf_counter() - t0)
    order = sorted(records, key=_cost, reverse=True)
    ctx = mp.get_context("fork")
    by_key = {}
    with ctx.Pool(jobs) as pool:
        for key, status, methods, examples, secs, cex, note, p_out, d_out in pool.imap_unordered(
                _work, [(r.key, settings) for r in order], chunksize=1):
            by_key[key] = Verdict(get(key), status, methods, examples, secs, cex, note, p_out, d_out)
        # let the workers exit normally: Pool.__exit__ terminates them, and a worker killed while it holds the
        # task queue's lock leaves another blocked on it, and the join of terminate() hangs (seen under coverage)
        pool.close()
        pool.join()
    verdicts = [by_key[r.key] for r in records]
    return Run(verdicts, time.perf_counter() - t0)
