"""Benchmark of the catalog check: wall time per chapter, and the exact zero test against the naive route.

Run:  python benchmarks/bench_check.py [--max-examples N] [--jobs N] [--repeat K]

Prints, measured in this one run:

* the wall time of the Chapter 2-3 check (exact + randomized, ``--max-examples``
  random cases per form, ``--jobs`` worker processes), against the 10 s target, then
  of Chapter 4 and of the whole catalog;
* on every identity of the catalog (both sides resolved in the primitives),
  the time of the exact zero test by numerator expansion in symengine (the
  default), by sympy's ``together``/``expand`` (the reference route), by
  ``cancel(together(d))``, and of the naive ``simplify(lhs - rhs) == 0``; and
  the ratios, against the 20x target.
"""

from __future__ import annotations

import argparse
import time

import sympy as sp

from hapticsym.checks import RandomSettings, run_records
from hapticsym.checks.runner import default_jobs
from hapticsym.derivations import IdentityClaim, records
from hapticsym.derivations.algebra.rational import as_exact, is_identically_zero


def identity_differences() -> list[tuple[str, sp.Basic]]:
    out = []
    for r in records():
        if r.is_definition or not isinstance(r.printed, IdentityClaim):
            continue
        env = r.model.env(r.printed.given_map)
        lhs, rhs = env.resolve(r.printed.lhs), env.resolve(r.printed.rhs)
        if isinstance(lhs, sp.MatrixBase):
            out += [(f"{r.key}[{i}]", as_exact(a - b)) for i, (a, b) in enumerate(zip(lhs, rhs))]
        else:
            out.append((r.key, as_exact(lhs - rhs)))
    return out


def time_route(name: str, fn, diffs, repeat: int) -> tuple[float, list[bool]]:
    best = float("inf")
    answers: list[bool] = []
    for _ in range(repeat):
        sp.core.cache.clear_cache()
        t0 = time.perf_counter()
        answers = [fn(d) for _, d in diffs]
        best = min(best, time.perf_counter() - t0)
    return best, answers


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--max-examples", type=int, default=100)
    ap.add_argument("--jobs", type=int, default=default_jobs())
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()

    settings = RandomSettings(max_examples=args.max_examples)
    for title, recs, target in (("Chapter 2-3", records(2) + records(3), " (target < 10 s on 2 cores)"),
                                ("Chapter 4", records(4), ""),
                                ("whole catalog", records(), "")):
        t0 = time.perf_counter()
        run = run_records(recs, settings, args.jobs)
        wall = time.perf_counter() - t0
        print(f"{title} check: {len(run.verdicts)} records, {args.max_examples} random cases per form, "
              f"{args.jobs} jobs: {wall:.2f} s wall{target}")
        print(f"  {run.count('verified')} verified, {run.count('erratum')} errata, {run.failed} failed, "
              f"{run.count('definition')} definitions")

    diffs = identity_differences()
    routes = [
        ("symengine numerator expansion (default)", lambda d: is_identically_zero(d, "symengine")),
        ("sympy together + expand (reference)", lambda d: is_identically_zero(d, "sympy")),
        ("sympy cancel(together(d)) == 0", lambda d: sp.cancel(sp.together(d)) == 0),
        ("naive simplify(d) == 0", lambda d: sp.simplify(d) == 0),
    ]
    results = []
    for name, fn in routes:
        secs, answers = time_route(name, fn, diffs, args.repeat)
        results.append((name, secs, answers))
    naive = results[-1][1]
    print(f"exact zero test on {len(diffs)} identities of the catalog (best of {args.repeat}):")
    for name, secs, answers in results:
        print(f"  {name:<42} {secs * 1e3:9.2f} ms   naive/route = {naive / secs:7.1f}x   "
              f"zero: {sum(answers)}/{len(answers)}")
    agree = all(results[0][2] == r[2] for r in results)
    print(f"  all routes agree on every identity: {agree}")
    ratio = naive / results[0][1]
    print(f"exact zero test vs naive route: {ratio:.1f}x (target >= 20x)")


if __name__ == "__main__":
    main()
