"""Reports of a run: one text line per record, a summary line, and the JSON document.

The text line shows label, key, verdict, methods, random examples run and
seconds; the summary is ``N verified, M errata, K failed, D definitions``.
"""

from __future__ import annotations

import json
from pathlib import Path

from hapticsym.checks.runner import Run
from hapticsym.checks.verdict import Verdict
from hapticsym.derivations.printing import latex_form

__all__ = ["record_line", "summary_line", "as_json", "write_json"]


def record_line(v: Verdict, label_width: int = 34, key_width: int = 44) -> str:
    """Format one verdict as the line ``label  key  verdict  methods  examples  seconds``.

    Parameters
    ----------
    v : Verdict
        The verdict.
    label_width : int
        Width of the label column (a longer label is cut with an ellipsis).
    key_width : int
        Width of the key column.

    Returns
    -------
    str
        The line, without a newline.
    """
    label = v.record.display_label
    if len(label) > label_width:
        label = label[: label_width - 1] + "…"
    methods = ",".join(v.methods) or "-"
    return f"{label:<{label_width}} {v.key:<{key_width}} {v.status:<14} {methods:<17} {v.examples:>5} {v.seconds:7.2f}s"


def summary_line(run: Run) -> str:
    """``N verified, M errata, K failed, D definitions`` (and ``, U on unprinted data`` when there are any).

    Parameters
    ----------
    run : Run
        The run.

    Returns
    -------
    str
        The summary line.
    """
    unprinted = run.count("unprinted-data")
    return (f"{run.count('verified')} verified, {run.count('erratum')} errata, {run.failed} failed, "
            f"{run.count('definition')} definitions" + (f", {unprinted} on unprinted data" if unprinted else ""))


def _latex_or_none(form) -> str | None:
    if form is None:
        return None
    try:
        return latex_form(form)
    except TypeError:
        return None


def record_json(v: Verdict) -> dict:
    """Build the JSON object of one record.

    Parameters
    ----------
    v : Verdict
        The verdict on the record.

    Returns
    -------
    dict
        Key, label, kind, verdict, methods, examples, seconds, hypotheses, conventions, printed and
        derived forms (LaTeX), the text's source, derivation steps, note, counterexample, the checks of
        each form, and the erratum with its corrected form when one is declared.
    """
    r = v.record
    try:
        derived = r.derived
    except Exception:  # a failed derivation is reported in the note
        derived = None
    out = {
        "key": r.key,
        "label": r.label,
        "part": r.part,
        "chapter": r.chapter,
        "kind": str(r.kind),
        "status": v.status,
        "methods": list(v.methods),
        "examples": v.examples,
        "seconds": round(v.seconds, 4),
        "hypotheses": [h.text for h in r.hypotheses],
        "conventions": list(r.conventions),
        "printed": _latex_or_none(r.printed),
        "derived": _latex_or_none(derived),
        "source_latex": r.source_latex,
        "derivation": r.derivation_steps(),
        "note": v.note,
        "counterexample": v.counterexample.as_dict() if v.counterexample else None,
        "checks": [{"form": which, "method": o.method, "holds": o.holds, "examples": o.examples,
                    "detail": o.detail} for which, outs in (("printed", v.printed), ("derived", v.derived))
                   for o in outs],
    }
    if r.erratum is not None:
        out["erratum"] = {"explanation": r.erratum.explanation, "consequence": r.erratum.consequence,
                          "corrected": _latex_or_none(derived)}
    return out


def as_json(run: Run) -> dict:
    """Build the JSON document of a run: ``summary`` (counts and seconds) and ``records``.

    Parameters
    ----------
    run : Run
        The run.

    Returns
    -------
    dict
        JSON-serializable; ``records`` holds :func:`record_json` of each verdict, in run order.
    """
    return {
        "summary": {"verified": run.count("verified"), "errata": run.count("erratum"), "failed": run.failed,
                    "definitions": run.count("definition"), "unprinted_data": run.count("unprinted-data"),
                    "seconds": round(run.seconds, 3)},
        "records": [record_json(v) for v in run.verdicts],
    }


def write_json(run: Run, path: str | Path) -> None:
    """Write the JSON document of a run (:func:`as_json`), indented, in UTF-8.

    Parameters
    ----------
    run : Run
        The run.
    path : str or Path
        The file to write (replaced).
    """
    Path(path).write_text(json.dumps(as_json(run), indent=2, ensure_ascii=False) + "\n", encoding="utf-8")
