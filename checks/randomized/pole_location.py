"""Randomized check of a pole location, for random plants of the hypothesis classes.

With the controller law, every closed-loop map has its poles in the open left half plane (exact arithmetic
in QQ(s)).

:func:`necessity_witnesses` flips each transfer-function hypothesis in turn and searches for a plant
that breaks the statement: a witness that the hypothesis is needed.
"""

from __future__ import annotations

import numpy as np

from hapticsym.checks.outcome import Counterexample, ShownValue
from hapticsym.checks.randomized.driver import SHRINK_BUDGET, RandomSettings, _Degenerate, _search, randomized
from hapticsym.checks.randomized.helpers import _LazyReport, _strategy
from hapticsym.derivations.algebra.field import field_coeffs, to_field
from hapticsym.derivations.algebra.rational import as_exact
from hapticsym.derivations.statements.forms import PoleLocation
from hapticsym.derivations.statements.record import Record, TFClass
from hapticsym.derivations.symbols import P, R_d

__all__ = ["necessity_witnesses"]


def _pole_location_search(form: PoleLocation, record, settings, classes: dict | None, key: str,
                          shrink: bool = True):
    ctx = record.model
    env = ctx.env()
    law_p = as_exact(env.resolve(form.law))
    maps_p = [as_exact(env.resolve(m)) for m in form.maps]
    prims = [p for p in ctx.primitives if p != form.controller]
    strategy = _strategy(record, (), classes, prims)

    def predicate(example):
        plants, = example
        fv = {p: tf.to_field() for p, tf in plants.items()}
        if fv.get(P) is not None and fv.get(R_d) is not None and fv[P] == fv[R_d]:
            raise _Degenerate("P = R_d")
        law = to_field(law_p, fv)
        fv[form.controller] = law
        memo: dict = {}
        for name, mp in zip(form.maps, maps_p):
            val = to_field(mp, fv, memo)
            den = field_coeffs(val.denom)
            from hapticsym.derivations.algebra.polynomials import is_hurwitz

            if len(den) > 1 and not is_hurwitz(den):
                poles = np.roots([float(c) for c in den])
                bad = [p for p in poles if p.real >= -1e-12]
                return Counterexample(_LazyReport(plants, {}), "",
                                      {"map": str(name), "controller": str(law.as_expr()),
                                       "CRHP pole": ShownValue(f"{complex(bad[0]) if bad else poles[0]:.6g}",
                                                                complex(bad[0] if bad else poles[0]))})
        return None

    # exact QQ(s) arithmetic costs ~10 ms a case: a smaller shrink budget
    return _search(strategy, predicate, settings, key, shrink, budget=SHRINK_BUDGET // 2)


@randomized.register
def _randomized_pole_location(form: PoleLocation, record, settings):
    n, cex, detail = _pole_location_search(form, record, settings, None, record.key)
    return "randomized", n, cex, detail


def necessity_witnesses(record: Record,
                        settings: RandomSettings | None = None) -> list[tuple[str, Counterexample | None]]:
    """Witnesses that each transfer-function hypothesis of a pole-location record is needed.

    For each hypothesis, a plant violating it that breaks the (derived) statement, or None if the search
    found none.

    Each class is flipped in turn (stable to unstable, minimum phase to nonminimum phase) and the
    derived :class:`~hapticsym.derivations.statements.forms.PoleLocation` is searched for a
    counterexample, without shrinking.

    Parameters
    ----------
    record : Record
        A record whose derived form is a ``PoleLocation``; its hypotheses name the classes.
    settings : RandomSettings, optional
        Number of examples, seed and precision of each search (default ``RandomSettings()``).

    Returns
    -------
    list of (str, Counterexample or None)
        One pair per transfer-function class of every hypothesis: the hypothesis' text and the plant
        that breaks the statement once the class is flipped (None if the search found none).
    """
    settings = settings or RandomSettings()
    form = record.derived
    out = []
    for h in record.hypotheses:
        for sym, cls in h.classes:
            flipped = TFClass(unstable=cls.stable, nonminimum_phase=cls.minimum_phase)
            _, cex, _ = _pole_location_search(form, record, settings, {sym: flipped}, record.key + "/" + h.text,
                                              shrink=False)
            out.append((h.text, cex))
    return out
