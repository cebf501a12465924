"""Benchmark of the per-case numeric evaluation of the randomized route, against the routes replaced.

Run:  python benchmarks/bench_numeric_env.py [--repeat K]

Prints, measured in this one run, at 30 digits:

* the numeric solve of the signal equations of every model of the catalog at random block values
  (:meth:`~hapticsym.derivations.models.signals.SignalModel.numeric_solution`): the elimination on
  mpmath's raw tuples (the default) against the same elimination on ``mpmath.mpc`` objects (the route
  replaced), the ratio, and whether the values agree bit for bit;
* the 3 x 3 solve of :func:`~hapticsym.derivations.models.numeric_env.mobius_root` on plain lists (the
  default) against ``mpmath.lu_solve`` (the route replaced), the ratio and the bit-for-bit agreement;
* the randomized check of typical records (``hapticsym.checks.verdict.judge``, CPU seconds).
"""

from __future__ import annotations

import argparse
import random
import sys
import time
from pathlib import Path

import mpmath

from hapticsym.checks.verdict import judge
from hapticsym.derivations import records
from hapticsym.derivations.models import signals
from hapticsym.derivations.models.numeric_env import _lu_solve
from hapticsym.derivations.statements import registry

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests" / "derivations" / "models"))
from test_signals_gauss import _reference  # the mpc-object elimination, the route replaced

TYPICAL = ("gcc.gamma_one_only", "coupler.h11_nonzero", "teleop.phi_e_closed", "teleop.tracking_responses",
           "coupler.distortion_bound", "haptic.cancellation_stability", "tradeoff.prop621_11")


def _models():
    seen = {}
    for rec in records():
        for spec in rec.model.quantities.values():
            model = getattr(spec, "model", None)
            if model is not None:
                seen.setdefault(model.name, model)
    return list(seen.values())


def _rows(model, rng):
    vals = [mpmath.mpc(rng.random() - 0.5, rng.random() - 0.5) * 3 for _ in model.blocks]
    flat = model._numeric_system(*vals)
    n, m = len(model.signals), len(model.inputs)
    return [[mpmath.mpc(flat[r * n + c]) for c in range(n)] + [mpmath.mpc(flat[n * n + r * m + j])
                                                              for j in range(m)] for r in range(n)], n, m


def _clock(fn, items, repeat):
    best = float("inf")
    for _ in range(repeat):
        t = time.process_time()
        out = [fn(*it) for it in items]
        best = min(best, time.process_time() - t)
    return best, out


def main() -> None:
    """Run the benchmark and print the ratios."""
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    rng = random.Random(0)
    with mpmath.workdps(30):
        systems = [_rows(model, rng) for model in _models() for _ in range(20)]
        t_new, new = _clock(lambda r, n, m: signals._gauss([list(x) for x in r], n, m), systems, args.repeat)
        t_old, old = _clock(lambda r, n, m: _reference(r, n, m), systems, args.repeat)
        same = all([[v._mpc_ for v in r] for r in a] == [[v._mpc_ for v in r] for r in b] for a, b in zip(new, old))
        print(f"signal equations ({len(systems)} solves, {len(_models())} models): raw tuples {t_new:.3f} s, "
              f"mpc objects {t_old:.3f} s, ratio {t_old / t_new:.1f}x, bit for bit: {same}")
        threes = []
        for _ in range(2000):
            v = [mpmath.mpc(rng.random() - 0.5, rng.random() - 0.5) for _ in range(3)]
            h = [mpmath.mpc(rng.random() - 0.5, rng.random() - 0.5) for _ in range(3)]
            threes.append(([[a, 1, -a * b] for a, b in zip(v, h)], h))
        t_new, new = _clock(_lu_solve, threes, args.repeat)
        t_old, old = _clock(lambda r, h: list(mpmath.lu_solve(mpmath.matrix(r), mpmath.matrix(h))), threes,
                            args.repeat)
        same = all([x._mpc_ for x in a] == [x._mpc_ for x in b] for a, b in zip(new, old))
        print(f"mobius_root 3x3 solves ({len(threes)}): lists {t_new:.3f} s, mpmath.lu_solve {t_old:.3f} s, "
              f"ratio {t_old / t_new:.1f}x, bit for bit: {same}")
    for key in TYPICAL:
        t = time.process_time()
        verdict = judge(registry.get(key))
        print(f"  {key:32s} {time.process_time() - t:6.2f} s CPU  {verdict.status}")


if __name__ == "__main__":
    main()
