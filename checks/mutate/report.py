"""The audit in words: one line per record (and per finding), and the JSON report.

``hapticsym check --mutate`` prints :func:`record_lines` for every record, then
:meth:`~hapticsym.checks.mutate.auditing.Audit.summary_line`; ``--json`` writes :func:`as_json`.
"""

from __future__ import annotations

from hapticsym.checks.mutate.auditing import Audit, MutantResult, RecordAudit
from hapticsym.derivations.printing import text_form

__all__ = ["describe_form", "record_lines", "as_json"]


#: the one-line plain-text rendering of a form in mutant listings: the printer's own (one rendering, not two)
describe_form = text_form


def _finding_lines(r: MutantResult) -> list[str]:
    """An undecided, accepted or equivalent mutant with the checkers' details (a rejected one: nothing)."""
    m = r.mutant
    lines = []
    if r.status == "undecided":
        lines.append(f"    UNDECIDED by {' and '.join(r.undecided_by)}: [{m.operator}: {m.change}] "
                     f"{text_form(m.form)}")
        for name in r.undecided_by:
            lines.append(f"        {name}: {getattr(r, name + '_detail') or 'no decision'}")
    elif r.status == "accepted":
        lines.append(f"    ACCEPTED by {' and '.join(r.accepted_by)}: [{m.operator}: {m.change}] "
                     f"{text_form(m.form)}")
        for name in r.accepted_by:
            detail = getattr(r, name + "_detail") or (
                f"no counterexample in {r.randomized_examples} random cases" if name == "randomized" else "holds")
            lines.append(f"        {name}: {detail}")
    elif r.status == "equivalent":
        lines.append(f"    equivalent: [{m.operator}: {m.change}] {r.reason}")
    return lines


def record_lines(ra: RecordAudit, label_width: int = 34, key_width: int = 44) -> list[str]:
    """The audit of one record: a summary line, then every undecided, accepted and equivalent mutant.

    Parameters
    ----------
    ra : RecordAudit
        The record's audit.
    label_width : int
        Width of the label column (the minimum: the label is printed whole, never cut, so that it can be
        copied into ``--only``; a longer one widens its own line).
    key_width : int
        Width of the key column.

    Returns
    -------
    list of str
        The summary line first (``not mutated: why`` for a skipped record).
    """
    head = f"{ra.record.display_label:<{label_width}} {ra.record.key:<{key_width}}"
    if ra.skipped:
        return [f"{head} not mutated: {ra.skipped}"]
    ex, n = ra.rejected_by("exact")
    rx, _ = ra.rejected_by("randomized")
    secs = sum(r.seconds for r in ra.results)
    und = ra.count("undecided")
    lines = [f"{head} {len(ra.results):>3} mutants  {ra.count('equivalent'):>2} equivalent  "
             f"exact {ex:>2}/{n:<2} randomized {rx:>2}/{n:<2} rejected {secs:6.2f}s"
             + (f"  {und} undecided" if und else "")]
    for r in ra.results:
        lines += _finding_lines(r)
    return lines


def as_json(a: Audit) -> dict:
    """The audit as a JSON-serializable dict.

    Parameters
    ----------
    a : Audit
        The audit.

    Returns
    -------
    dict
        ``summary`` (the totals and the seconds) and ``records`` (per record its key, label, why it
        was skipped, and every mutant with its status, reason and the checkers' verdicts).
    """
    return {
        "summary": {"mutants": len(a.results), "rejected": a.count("rejected"),
                    "equivalent": a.count("equivalent"), "accepted": a.accepted, "undecided": a.undecided,
                    "seconds": round(a.seconds, 3)},
        "records": [{
            "key": ra.record.key, "label": ra.record.display_label, "skipped": ra.skipped,
            "mutants": [{"operator": r.mutant.operator, "change": r.mutant.change,
                         "form": text_form(r.mutant.form), "status": r.status, "reason": r.reason,
                         "exact_rejected": r.exact, "exact_detail": r.exact_detail,
                         "randomized_rejected": r.randomized, "randomized_detail": r.randomized_detail,
                         "randomized_examples": r.randomized_examples, "seconds": round(r.seconds, 4)}
                        for r in ra.results],
        } for ra in a.records],
    }
