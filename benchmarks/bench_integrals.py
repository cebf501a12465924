"""Benchmark of the integral relations (Chapters 7-8): the planned route against the sympy reference, in one run.

Run:  python benchmarks/bench_integrals.py [--repeat K] [--records GLOB ...]

For every :class:`~hapticsym.derivations.statements.forms.IntegralClaim` record with fixed cases, both
sides of the printed form are evaluated on each fixed case by
:func:`hapticsym.derivations.algebra.integrals.evaluate_claim`:

* the randomized check's arithmetic: ``route="scipy"`` with ``engine="reference"`` (the case resolved in
  sympy, each integrand lambdified: the route of the randomized check before issue 15) against
  ``engine="planned"`` (sides planned once per form, the case in exact flint rational functions, the
  integrand from certified roots; the plan is built in a first, untimed call);
* the exact check's arithmetic: ``route="mp"`` with ``engine="reference"`` (tanh-sinh at 30 digits: the
  exact route before issue 15) against ``route="closed"`` (closed forms from certified roots in arb,
  tanh-sinh where no closed form applies).

Prints the seconds per record (best of ``--repeat``) and the ratios old/new, then the totals.  The
values agree (the script checks both routes decide alike).
"""

from __future__ import annotations

import argparse
import fnmatch
import time

from hapticsym.derivations import records
from hapticsym.derivations.algebra.integrals import evaluate_claim
from hapticsym.derivations.statements.forms import IntegralClaim


def _time(form, record, route: str, engine: str, repeat: int) -> tuple[float, list]:
    best, decisions = float("inf"), []
    for _ in range(repeat):
        t0 = time.perf_counter()
        decisions = [evaluate_claim(form, record.model, dict(c), route, engine=engine)[0] for c in form.cases]
        best = min(best, time.perf_counter() - t0)
    return best, decisions


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=1)
    ap.add_argument("--records", nargs="*", default=["*"], help="globs on keys or labels")
    args = ap.parse_args()
    recs = [r for r in records() if isinstance(r.printed, IntegralClaim) and r.printed.cases
            and any(fnmatch.fnmatchcase(r.key, g) or fnmatch.fnmatchcase(r.label, g) for g in args.records)]
    totals = [0.0, 0.0, 0.0, 0.0]
    print(f"{'record':42s} {'scipy ref':>10s} {'planned':>9s} {'ratio':>7s}   "
          f"{'mp ref':>8s} {'closed':>8s} {'ratio':>7s}")
    for r in recs:
        form = r.printed
        for c in form.cases:  # build the plans (and warm the caches) outside the timings
            evaluate_claim(form, r.model, dict(c), "scipy")
        t = []
        for route, engine in (("scipy", "reference"), ("scipy", "planned"), ("mp", "reference"), ("closed", "planned")):
            sec, dec = _time(form, r, route, engine, args.repeat)
            t.append((sec, dec))
        if t[0][1] != t[1][1] or t[2][1] != t[3][1]:
            raise SystemExit(f"{r.key}: the routes decide differently: {[d for _, d in t]}")
        secs = [x for x, _ in t]
        totals = [a + b for a, b in zip(totals, secs, strict=True)]
        print(f"{r.key:42s} {secs[0]:10.3f} {secs[1]:9.3f} {secs[0] / secs[1]:6.1f}x   "
              f"{secs[2]:8.3f} {secs[3]:8.3f} {secs[2] / secs[3]:6.1f}x")
    print(f"{'total (' + str(len(recs)) + ' records)':42s} {totals[0]:10.3f} {totals[1]:9.3f} "
          f"{totals[0] / totals[1]:6.1f}x   {totals[2]:8.3f} {totals[3]:8.3f} {totals[2] / totals[3]:6.1f}x")


if __name__ == "__main__":
    main()
