"""From checker outcomes to a record's verdict.

Rules (never hard-coded per record):

* a definition is ``definition``; if it carries a consistency form, that form
  must hold for both checkers, else ``failed``;
* the derived form must hold, else ``failed`` (a derivation bug): it is always
  proven exactly, and, whenever the printed form does not hold, also searched
  randomly (with a fifth of the examples: it is the corrected form of an erratum);
* the exact and randomized checkers must agree on the printed form, else ``failed``;
* printed form holds: ``verified`` -- unless the record declares an erratum,
  then ``failed`` (the declaration is stale);
* printed form fails: ``erratum`` if the record declares one (the corrected
  form is the derived form; the counterexample comes from the randomized
  checker), else ``failed``;
* a claim that depends on data the text does not print (``chosen_data``) is
  ``unprinted-data`` whichever way the agreed checkers decide: the note says
  whether it is reproduced with the chosen values.  It is never verified or an erratum.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

from hapticsym.checks.exact import check_exact
from hapticsym.checks.outcome import Counterexample, Outcome
from hapticsym.checks.randomized import RandomSettings, check_randomized, necessity_witnesses
from hapticsym.derivations.errors import DerivationError, HapticsymError
from hapticsym.derivations.statements.forms import PoleLocation
from hapticsym.derivations.statements.record import Record

__all__ = ["Verdict", "STATUSES", "judge", "check_form"]

STATUSES = ("verified", "erratum", "failed", "definition", "unprinted-data")


@dataclass
class Verdict:
    """The verdict on one record, with the evidence behind it.

    Attributes
    ----------
    record : Record
        The record judged.
    status : str
        One of :data:`STATUSES`.
    methods : list of str
        The checkers that ran on the printed form.
    examples : int
        Random cases evaluated on the printed form.
    seconds : float
        Wall time of the judgement.
    counterexample : Counterexample or None
        A case where the printed form (or the definition's consistency form) fails.
    note : str
        Why the verdict is what it is, and what a reader should know.
    printed, derived : list of Outcome
        The checkers' outcomes on the printed and on the derived form.
    """

    record: Record
    status: str
    methods: list[str] = field(default_factory=list)
    examples: int = 0
    seconds: float = 0.0
    counterexample: Counterexample | None = None
    note: str = ""
    printed: list[Outcome] = field(default_factory=list)
    derived: list[Outcome] = field(default_factory=list)

    @property
    def key(self) -> str:
        """The record's key."""
        return self.record.key


def check_form(form, record: Record, settings: RandomSettings) -> list[Outcome]:
    """Run both checkers on ``form``: ``[exact, randomized-or-numeric]``.

    Parameters
    ----------
    form : Form
        A printed, derived or consistency form of ``record``.
    record : Record
        The record the form belongs to (its model, hypotheses and data).
    settings : RandomSettings
        Examples and seed of the randomized check.

    Returns
    -------
    list of Outcome
        The exact outcome, then the randomized (or numeric) one.
    """
    return [check_exact(form, record), check_randomized(form, record, settings)]


def _summary(outcomes: list[Outcome]) -> str:
    return "; ".join(f"{o.method}: {'holds' if o.holds else 'fails'} ({o.detail})" if o.detail else
                     f"{o.method}: {'holds' if o.holds else 'fails'}" for o in outcomes)


def judge(record: Record, settings: RandomSettings | None = None) -> Verdict:
    """Check ``record`` and return its :class:`Verdict`.

    The rules are those of this module's docstring; a :class:`~hapticsym.derivations.errors.HapticsymError`
    raised while checking makes the verdict ``failed`` with the error in the note.

    Parameters
    ----------
    record : Record
        The record.
    settings : RandomSettings, optional
        Examples per form and seed of the randomized checks (default ``RandomSettings()``).

    Returns
    -------
    Verdict
        The verdict, with the outcomes and the wall time.
    """
    settings = settings or RandomSettings()
    t0 = time.perf_counter()
    try:
        v = _judge(record, settings)
    except HapticsymError as exc:
        v = Verdict(record, "failed", note=f"{type(exc).__name__}: {exc}")
    v.seconds = time.perf_counter() - t0
    return v


def _notes(*parts: str) -> str:
    return " | ".join(p for p in parts if p)


def _judge_definition(record: Record, settings: RandomSettings) -> Verdict:
    if record.consistency is None:
        return Verdict(record, "definition", note=record.note)
    # definitions are not re-checked (the text defines them); the consistency form is proven
    # exactly and confirmed on a fifth of the random cases
    outs = check_form(record.consistency, record, settings.for_derived())
    methods = [o.method for o in outs]
    if all(o.holds for o in outs):
        return Verdict(record, "definition", methods, outs[1].examples, printed=outs,
                       note=_notes("consistent with the model", record.note))
    return Verdict(record, "failed", methods, outs[1].examples, printed=outs,
                   counterexample=outs[1].counterexample,
                   note="definition disagrees with the model: " + _summary(outs))


def _judge(record: Record, settings: RandomSettings) -> Verdict:
    if record.is_definition:
        return _judge_definition(record, settings)
    if record.printed is None:
        return Verdict(record, "failed", note="record has no printed form")
    try:
        derived = record.derived
    except DerivationError as exc:
        return Verdict(record, "failed", note=f"derivation failed: {exc}")
    if derived is None:
        return Verdict(record, "failed", note="record has no derived form")
    same = derived == record.printed
    p_out = check_form(record.printed, record, settings)
    if same:
        d_out = p_out
    else:
        # The derived form is always proven exactly.  When the printed form holds for both
        # checkers, the two forms are equal functions of the model and the randomized
        # evidence on the printed form covers the derived one; otherwise (an erratum) the
        # corrected form gets its own randomized search.
        d_exact = check_exact(derived, record)
        if all(o.holds for o in p_out):
            d_out = [d_exact]
        else:
            d_out = [d_exact, check_randomized(derived, record, settings.for_derived())]
    methods = [o.method for o in p_out]
    examples = p_out[1].examples
    base = dict(methods=methods, examples=examples, printed=p_out, derived=d_out)
    if not all(o.holds for o in d_out):
        return Verdict(record, "failed", note="derived form does not hold: " + _summary(d_out), **base)
    exact_ok, random_ok = p_out[0].holds, p_out[1].holds
    if exact_ok != random_ok:
        return Verdict(record, "failed", counterexample=p_out[1].counterexample,
                       note="checkers disagree on the printed form: " + _summary(p_out), **base)
    if record.chosen_data:
        how = ("reproduced with the chosen data" if exact_ok else
               "not reproduced with the chosen data: " + _summary(p_out))
        return Verdict(record, "unprinted-data", counterexample=None if exact_ok else p_out[1].counterexample,
                       note=_notes(f"{how} ({record.chosen_data})", record.note), **base)
    extra = ""
    if isinstance(derived, PoleLocation):
        wit = necessity_witnesses(record, settings)
        extra = "; ".join(
            (f"hypothesis '{h}' is needed: {c}" if c else f"no plant violating '{h}' broke the statement")
            for h, c in wit)
    if exact_ok:
        if record.erratum is not None:
            return Verdict(record, "failed", note="declared an erratum, but the printed form holds: "
                           + _summary(p_out), **base)
        return Verdict(record, "verified", note=_notes(record.note, extra), **base)
    if record.erratum is None:
        return Verdict(record, "failed", counterexample=p_out[1].counterexample,
                       note="printed form does not hold: " + _summary(p_out), **base)
    return Verdict(record, "erratum", counterexample=p_out[1].counterexample,
                   note=_notes(record.erratum.explanation, record.note, extra), **base)
