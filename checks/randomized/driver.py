"""The driver of the randomized checkers: settings, the hypothesis search and the dispatch on the form.

:func:`check_randomized` times one check and hands the form to :func:`randomized`, a
:func:`functools.singledispatch` function whose implementations (one module per form in this
package) build a predicate on random cases and call :func:`_search`.  The search runs hypothesis
over bytes decoded into cases (:func:`hapticsym.checks.strategies.case_decoder`), evaluates the
predicate in mpmath, confirms a failure at higher precision, and shrinks it to a small
counterexample within a budget.

Runs are reproducible: each record gets the seed ``crc32(key) ^ seed``.
"""

from __future__ import annotations

import time
import zlib
from dataclasses import dataclass
from functools import singledispatch

import hypothesis as hyp
import mpmath
from hypothesis import HealthCheck, Phase

from hapticsym.checks.outcome import Counterexample, Outcome
from hapticsym.derivations.errors import CheckError, DerivationError, InvalidArgument
from hapticsym.derivations.statements.forms import Form
from hapticsym.derivations.statements.record import Record

__all__ = ["RandomSettings", "check_randomized", "randomized", "BATCH", "TOP_UP_ROUNDS", "SHRINK_BUDGET"]


@dataclass(frozen=True)
class RandomSettings:
    """Settings of the randomized checkers.

    Parameters
    ----------
    max_examples : int
        Valid random cases per form (default 100).
    seed : int
        Mixed with a hash of the record key; the default run is reproducible.
    dps : int
        mpmath decimal digits (default 30).
    shrink : bool
        Shrink a counterexample once found (default); the self-audit
        (:mod:`hapticsym.checks.mutate`) only needs to know that one exists.
    """

    max_examples: int = 100
    seed: int = 0
    dps: int = 30
    shrink: bool = True

    def for_derived(self) -> RandomSettings:
        """Settings for the derived form: a fifth of the examples (it is also proven exactly).

        Returns
        -------
        RandomSettings
            The same seed, precision and shrinking, with ``max(10, max_examples // 5)`` examples.
        """
        return RandomSettings(max(10, self.max_examples // 5), self.seed, self.dps, self.shrink)


class _Falsified(Exception):
    def __init__(self, counterexample: Counterexample) -> None:
        # not str(counterexample): that would format (factor) the lazy report of every failure seen
        super().__init__("falsified")
        self.counterexample = counterexample


class _StopShrinking(BaseException):
    """Raised through hypothesis to end shrinking once the budget is spent (not a test failure)."""


class _Degenerate(Exception):
    """The random case sits on a pole or a boundary: reject it."""


_NUMERIC_ERRORS = (ZeroDivisionError, OverflowError, ValueError, TypeError, mpmath.libmp.NoConvergence,
                   DerivationError, InvalidArgument)

#: what :func:`_confirmed_result` returns for a case that is skipped (degenerate, or a failure not confirmed)
_SKIPPED = object()

#: random cases evaluated per hypothesis example (amortizes hypothesis' own cost)
BATCH = 10
#: search rounds to reach max_examples valid cases when many fall outside the hypotheses
TOP_UP_ROUNDS = 4
#: shrinking attempts before the search settles for the smallest failing case found
SHRINK_BUDGET = 80


def _confirmed_result(predicate, case, dps: int):
    """The predicate's verdict on ``case``: None (it holds), a counterexample, or ``_SKIPPED``.

    A case that raises a numeric error (or ``_Degenerate``) is skipped; a failure must persist at
    higher precision (``2 dps + 10`` digits), otherwise the case is ill-conditioned and skipped too.
    """
    try:
        with mpmath.workdps(dps):
            result = predicate(case)
    except (_Degenerate, *_NUMERIC_ERRORS):
        return _SKIPPED
    if result is None:
        return None
    try:
        with mpmath.workdps(2 * dps + 10):
            confirmed = predicate(case)
    except (_Degenerate, *_NUMERIC_ERRORS):
        confirmed = None
    if confirmed is None:
        return _SKIPPED
    return confirmed


def _hypothesis_run(strategy, predicate, settings: RandomSettings, key: str, max_examples: int,
                    shrink: bool, budget: int = 0) -> tuple[dict, Counterexample | None]:
    """One hypothesis search over lists of cases; returns counters and the (shrunk) counterexample.

    ``strategy`` is ``(bytes strategy, decode)``: the bytes are decoded inside the test, so that
    once the shrink budget is spent an attempt costs no decoding.
    """
    raw, decode = strategy
    state = {"valid": 0, "first": None, "after": 0, "last": None}

    @hyp.seed(zlib.crc32(key.encode()) ^ settings.seed)
    @hyp.settings(max_examples=max_examples, deadline=None, database=None, derandomize=False,
                  suppress_health_check=list(HealthCheck), verbosity=hyp.Verbosity.quiet,
                  report_multiple_bugs=False, print_blob=False,
                  phases=[Phase.generate, Phase.shrink] if shrink else [Phase.generate])
    @hyp.given(raw)
    def run(data):
        if state["first"] is not None:
            # shrinking: hypothesis only tries inputs smaller than the best failing one, so the
            # last failure seen is the smallest; after the budget, stop the engine outright
            state["after"] += 1
            if state["after"] > (budget or SHRINK_BUDGET):
                raise _StopShrinking
        valid = 0
        for case in decode(data):
            result = _confirmed_result(predicate, case, settings.dps)
            if result is _SKIPPED:
                continue
            valid += 1
            if state["first"] is None:
                state["valid"] += 1
            if result is not None:
                if state["first"] is None:
                    state["first"] = state["valid"]
                state["last"] = result
                raise _Falsified(result)
        if valid == 0:
            hyp.reject()

    # no example database (database=None): without a key, hypothesis skips hashing the source of `run`
    # (inspect + tokenize, about 2 ms per search; the engine reads this attribute before digesting)
    run._hypothesis_internal_database_key = None
    try:
        run()
    except _Falsified as exc:
        return state, exc.counterexample
    except _StopShrinking:
        return state, state["last"]
    except hyp.errors.Unsatisfiable:
        return state, None
    return state, None


def _search(strategy_of, predicate, settings: RandomSettings, key: str,
            shrink: bool = True, budget: int = 0) -> tuple[int, Counterexample | None, str]:
    """Falsification search in two stages.

    1. *search*: batches of ``BATCH`` cases (one hypothesis draw each, which
       amortizes hypothesis' own cost), no shrinking, until
       ``settings.max_examples`` valid cases were evaluated (in up to
       ``TOP_UP_ROUNDS`` rounds, since cases outside the hypotheses are skipped);
    2. *shrink*, only after a failure: single cases, with hypothesis' shrinker
       (bounded by ``SHRINK_BUDGET`` attempts), for a small counterexample.

    ``strategy_of(batch)`` gives ``(bytes strategy, decode)`` for lists of ``batch`` cases.
    A case on a pole or outside the hypotheses is skipped; a batch with no
    valid case is rejected.
    """
    n = 0
    cex = None
    for rnd in range(TOP_UP_ROUNDS):
        # cases outside the hypotheses are skipped, so top up until max_examples were evaluated
        need = settings.max_examples - n
        batches = max(1, -(-need // BATCH))
        state, cex = _hypothesis_run(strategy_of(BATCH), predicate, settings, key if rnd == 0 else f"{key}/{rnd}",
                                     batches, shrink=False)
        if cex is not None:
            n += state["first"] or state["valid"]
            break
        n += state["valid"]
        if n >= settings.max_examples or state["valid"] == 0:
            break
    if cex is None:
        return n, None, ("" if n else "no valid random case could be generated")
    if not (shrink and settings.shrink):
        return n, cex, ""
    _, small = _hypothesis_run(strategy_of(1), predicate, settings, key + "/shrink", settings.max_examples,
                               shrink=True, budget=budget)
    if small is None:
        return n, cex, "counterexample not shrunk (the failure is rare)"
    return n, small, ""


def check_randomized(form: Form, record: Record, settings: RandomSettings | None = None) -> Outcome:
    """Falsification search for ``form`` in the model of ``record``.

    Parameters
    ----------
    form : Form
        Any form of :data:`hapticsym.derivations.statements.forms.Form` (IdentityClaim, Inequality,
        LimitClaim, Equivalence, ValueClaim, PoleLocation, FrequencyClaim, StepClaim, IntegralClaim),
        printed, derived or a mutant; see :func:`hapticsym.checks.randomized.registered_forms`.
    record : Record
        Supplies the model context and the hypotheses (transfer-function classes, conditions).
    settings : RandomSettings, optional
        Number of examples, seed, precision and shrinking (default ``RandomSettings()``).

    Returns
    -------
    Outcome
        ``holds`` is True when valid random cases were evaluated and none falsified the form;
        otherwise ``counterexample`` holds the (shrunk) failing case.

    Raises
    ------
    CheckError
        When no randomized checker handles the type of ``form``.
    """
    settings = settings or RandomSettings()
    t0 = time.perf_counter()
    method, examples, cex, detail = randomized(form, record, settings)
    holds = cex is None and examples > 0
    if examples == 0 and not detail:
        detail = "no valid random case"
    return Outcome(method, holds, examples, cex, detail, time.perf_counter() - t0)


@singledispatch
def randomized(form, record: Record, settings: RandomSettings) -> tuple[str, int, Counterexample | None, str]:
    """The randomized check of one form, dispatched on its type (one implementation per form module).

    Parameters
    ----------
    form : object
        The form to check; the implementation registered for its type runs.
    record : Record
        Supplies the model context and the hypotheses.
    settings : RandomSettings
        Number of examples, seed, precision and shrinking.

    Returns
    -------
    tuple
        ``(method, examples, counterexample or None, detail)``, the fields of the
        :class:`~hapticsym.checks.outcome.Outcome` that :func:`check_randomized` builds.

    Raises
    ------
    CheckError
        For a type without an implementation (this base case).
    """
    raise CheckError(f"{record.key}: no randomized checker for {type(form).__name__}")
