"""The ``hapticsym`` command line.

``hapticsym check [--only GLOB] [--json PATH] [--max-examples N] [--seed N] [--jobs N] [--explain]``
checks the catalog: one line per record, then ``N verified, M errata, K failed,
D definitions``; exit status 1 if any record failed, 2 for bad arguments.

``hapticsym list [--only GLOB]`` lists the records; ``hapticsym show KEY``
prints one record in full (printed, derived and source LaTeX, hypotheses).
"""

from __future__ import annotations

import argparse
import sys
from collections.abc import Sequence

from hapticsym.derivations.errors import HapticsymError
from hapticsym.derivations.printing import latex_form
from hapticsym.derivations.registry import get, select
from hapticsym.derivations.validation import validate_positive_int, validate_seed

from .randomized import RandomSettings
from .report import record_line, summary_line, write_json
from .runner import default_jobs, run_records

__all__ = ["main", "build_parser"]


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="hapticsym",
                                description="Derive and check the closed-loop identities of haptic rendering "
                                            "(dissertation Chapters 2-3).")
    sub = p.add_subparsers(dest="command", required=True)
    c = sub.add_parser("check", help="check the catalog and print a verdict per record")
    c.add_argument("--only", action="append", metavar="GLOB",
                   help="check only records whose key or label matches (repeatable), e.g. 'haptic.*' or '(3.*'")
    c.add_argument("--json", metavar="PATH", help="also write the results as JSON")
    c.add_argument("--max-examples", default="100", metavar="N",
                   help="random examples per form (default 100)")
    c.add_argument("--seed", default="0", metavar="N",
                   help="seed of the randomized checks (default 0: the reproducible CI run)")
    c.add_argument("--jobs", default=None, metavar="N", help="worker processes (default: CPUs, at most 2)")
    c.add_argument("--explain", action="store_true",
                   help="print the note and counterexample under every record that is not verified")
    ls = sub.add_parser("list", help="list the records of the catalog")
    ls.add_argument("--only", action="append", metavar="GLOB")
    sh = sub.add_parser("show", help="show one record in full")
    sh.add_argument("key")
    return p


def _check(args: argparse.Namespace) -> int:
    recs = select(args.only)
    settings = RandomSettings(max_examples=validate_positive_int(args.max_examples, "--max-examples"),
                              seed=validate_seed(args.seed))
    jobs = default_jobs() if args.jobs is None else validate_positive_int(args.jobs, "--jobs")
    run = run_records(recs, settings, jobs)
    for v in run.verdicts:
        print(record_line(v))
        if args.explain and v.status not in ("verified", "definition"):
            if v.note:
                print(f"    note: {v.note}")
            if v.counterexample:
                print(f"    counterexample: {v.counterexample}")
    if args.json:
        write_json(run, args.json)
    print(summary_line(run))
    return 1 if run.failed else 0


def _list(args: argparse.Namespace) -> int:
    for r in select(args.only):
        print(f"{r.display_label:<46} {r.key:<46} {r.kind}")
    return 0


def _show(args: argparse.Namespace) -> int:
    r = get(args.key)
    print(f"{r.display_label}  ({r.key}, chapter {r.chapter}, {r.kind}, section {r.section})")
    print(f"  statement: {r.statement}")
    if r.source_latex:
        print(f"  source:    {r.source_latex}")
    if r.printed is not None:
        print(f"  printed:   {latex_form(r.printed)}")
    d = r.derived
    if d is not None:
        print(f"  derived:   {latex_form(d)}")
    for step in r.derivation_steps():
        print(f"  derivation: {step}")
    for h in r.hypotheses:
        print(f"  hypothesis: {h.text}")
    for c in r.conventions:
        print(f"  convention: {c}")
    if r.erratum:
        print(f"  erratum:   {r.erratum.explanation}")
        if r.erratum.consequence:
            print(f"  consequence: {r.erratum.consequence}")
    if r.note:
        print(f"  note:      {r.note}")
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    """Entry point of the ``hapticsym`` console script."""
    parser = build_parser()
    args = parser.parse_args(argv)
    try:
        if args.command == "check":
            return _check(args)
        if args.command == "list":
            return _list(args)
        return _show(args)
    except HapticsymError as exc:
        print(f"hapticsym: error: {exc}", file=sys.stderr)
        return 2


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
