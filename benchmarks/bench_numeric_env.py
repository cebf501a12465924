"""Benchmark of the per-case numeric evaluation of the randomized route, against the routes replaced.

Run:  python benchmarks/bench_numeric_env.py [--repeat K] [--skip-chapters]

Prints, measured in this one run, at 30 digits, the FLINT (Arb ball arithmetic) route against the
mpmath route it replaces (which stays as the fallback):

* the numeric solve of the signal equations of every model of the catalog at random block values
  (``signals._gauss``: :func:`~hapticsym.derivations.algebra.flint_backend.acb_solve`, against the
  elimination on mpmath's raw tuples), per call, the ratio, and the largest difference in units of the
  working precision; and that elimination against the same one on ``mpmath.mpc`` objects (bit for bit);
* the 3 x 3 solve of :func:`~hapticsym.derivations.models.numeric_env.mobius_root` (``_solve`` in acb,
  against ``_lu_solve``, itself bit for bit ``mpmath.lu_solve``);
* a random plant at a complex point (``RationalTF.value_and_denominator``: acb against Horner in mpmath);
* a rational plan of the numeric environment (acb against the mpmath lambdification);
* the Chapter 2-3 check (100 random cases per form, 1 job): the sum of the records' seconds with the
  FLINT routes and with all of them switched to mpmath, interleaved (twice each), and the statuses.
"""

from __future__ import annotations

import argparse
import contextlib
import random
import sys
import time
from pathlib import Path

import mpmath
import sympy as sp

from hapticsym.checks import RandomSettings
from hapticsym.checks import strategies as hst
from hapticsym.checks.plants import RationalTF
from hapticsym.checks.runner import run_records
from hapticsym.derivations import records
from hapticsym.derivations.models import numeric_env, signals
from hapticsym.derivations.models.numeric_env import _lu_solve, _plan, _solve

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "tests" / "derivations" / "models"))
from test_signals_gauss import _reference  # the mpc-object elimination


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


def _ulps(new, old) -> float:
    """The largest difference, in units of 2^-prec of the largest modulus of the same solution."""
    worst = 0.0
    for a, b in zip(new, old):
        a, b = [v for r in a for v in (r if isinstance(r, list) else [r])], \
            [v for r in b for v in (r if isinstance(r, list) else [r])]
        scale = max(abs(v) for v in b) or 1
        worst = max(worst, max(float(abs(x - y) / scale * 2 ** mpmath.mp.prec) for x, y in zip(a, b)))
    return worst


def _line(what, count, t_new, t_old, extra=""):
    print(f"{what}: FLINT {t_new / count * 1e6:7.1f} us/call, mpmath {t_old / count * 1e6:7.1f} us/call, "
          f"ratio {t_old / t_new:4.1f}x{extra}")


@contextlib.contextmanager
def mpmath_route():
    """Every FLINT kernel of the randomized route switched off: the mpmath fallbacks answer."""
    saved = (signals.acb_solve, numeric_env.acb_solve, RationalTF._acb_value, numeric_env._acb_call)
    signals.acb_solve = numeric_env.acb_solve = lambda *a, **k: None
    RationalTF._acb_value = lambda self, x: None
    numeric_env._acb_call = lambda *a: None
    try:
        yield
    finally:
        signals.acb_solve, numeric_env.acb_solve, RationalTF._acb_value, numeric_env._acb_call = saved


def _kernels(rng, repeat):
    systems = [_rows(model, rng) for model in _models() for _ in range(20)]
    t_new, new = _clock(lambda r, n, m: signals._gauss([list(x) for x in r], n, m), systems, repeat)
    t_old, old = _clock(lambda r, n, m: signals._gauss_mpmath([list(x) for x in r], n, m), systems, repeat)
    _line(f"signal equations ({len(systems)} solves, {len(_models())} models)", len(systems), t_new, t_old,
          f", largest difference {_ulps(new, old):.1f} x 2^-prec")
    t_ref, ref = _clock(lambda r, n, m: _reference(r, n, m), systems, repeat)
    same = all([[v._mpc_ for v in r] for r in a] == [[v._mpc_ for v in r] for r in b] for a, b in zip(old, ref))
    print(f"  (mpmath fallback: raw tuples {t_old:.3f} s against mpc objects {t_ref:.3f} s, bit for bit: {same})")
    threes = []
    for _ in range(2000):
        v = [mpmath.mpc(rng.random() - 0.5, rng.random() - 0.5) for _ in range(3)]
        h = [mpmath.mpc(rng.random() - 0.5, rng.random() - 0.5) for _ in range(3)]
        threes.append(([[a, 1, -a * b] for a, b in zip(v, h)], h))
    t_new, new = _clock(_solve, threes, repeat)
    t_old, old = _clock(_lu_solve, threes, repeat)
    _line(f"mobius_root 3x3 solves ({len(threes)})", len(threes), t_new, t_old,
          f", largest difference {_ulps(new, old):.1f} x 2^-prec")
    tfs = [hst.transfer_functions(max_degree=4).example() for _ in range(200)]
    pts = [(tf, mpmath.mpc(rng.random() - 0.5, 3 * rng.random())) for tf in tfs]
    t_new, new = _clock(lambda tf, x: tf.value_and_denominator(x), pts, repeat)
    with mpmath_route():
        t_old, old = _clock(lambda tf, x: tf.value_and_denominator(x), pts, repeat)
    _line(f"random plant values ({len(pts)})", len(pts), t_new, t_old,
          f", largest difference {_ulps([[a[0]] for a in new], [[b[0]] for b in old]):.1f} x 2^-prec")
    x, y, z = sp.symbols("x y z")
    _s, _d, fn, acb_fn = _plan((x * y - z) / (1 + x * z) + y ** 2 / (x - 3 * z) - sp.Rational(1, 3) * z)
    args = [[mpmath.mpc(rng.random(), rng.random()) for _ in range(3)] for _ in range(2000)]
    t_new, new = _clock(lambda *a: numeric_env._acb_call(acb_fn, list(a)), args, repeat)
    t_old, old = _clock(fn, args, repeat)
    _line(f"rational plan ({len(args)})", len(args), t_new, t_old,
          f", largest difference {_ulps([[a] for a in new], [[b] for b in old]):.1f} x 2^-prec")


def _chapters():
    recs = list(records(2)) + list(records(3))
    sums = {"FLINT": [], "mpmath": []}
    statuses = {}
    for _ in range(2):
        for route in ("mpmath", "FLINT"):
            with mpmath_route() if route == "mpmath" else contextlib.nullcontext():
                run = run_records(recs, RandomSettings(max_examples=100), 1)
            sums[route].append(sum(v.seconds for v in run.verdicts))
            statuses[route] = [v.status for v in run.verdicts]
    f, m = min(sums["FLINT"]), min(sums["mpmath"])
    print(f"Chapter 2-3 check ({len(recs)} records, 100 cases per form, 1 job), sum of record seconds, best of 2:"
          f" FLINT {f:.2f} s, mpmath {m:.2f} s, ratio {m / f:.2f}x (-{(1 - f / m) * 100:.0f}%); "
          f"same statuses: {statuses['FLINT'] == statuses['mpmath']}")


def main() -> None:
    """Run the benchmark and print the ratios."""
    ap = argparse.ArgumentParser()
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--skip-chapters", action="store_true", help="only the kernels (no Chapter 2-3 check)")
    args = ap.parse_args()
    rng = random.Random(0)
    with mpmath.workdps(30):
        _kernels(rng, args.repeat)
    if not args.skip_chapters:
        _chapters()


if __name__ == "__main__":
    main()
