"""Numeric check of a frequency-response claim (a band, a crossing, a minimum, a phase margin) of an example.

No randomness (the claim is about one example): the measure is taken by dense sampling, with the
numeric backend of :mod:`hapticsym.checks.frequency_numeric`.
"""

from __future__ import annotations

from hapticsym.checks.outcome import Counterexample
from hapticsym.checks.randomized.driver import randomized
from hapticsym.derivations.statements.forms import FrequencyClaim

__all__: list[str] = []


@randomized.register
def _randomized_frequency_claim(form: FrequencyClaim, record, settings):
    """Numeric route (no randomness: the claim is about one example): dense sampling."""
    from hapticsym.checks.frequency_numeric import NumericBackend
    from hapticsym.derivations.statements.measures import measure_claim

    holds, detail, _measured, _ = measure_claim(form, record.model, NumericBackend)
    if holds:
        return "numeric", 1, None, detail
    return "numeric", 1, Counterexample({}, "", {"measured (numeric)": detail}), detail
