"""Randomized check of an identity ``lhs = rhs``: both sides solved numerically at a random complex ``s``."""

from __future__ import annotations

from hapticsym.checks.outcome import Counterexample
from hapticsym.checks.randomized.driver import _Degenerate, _search, randomized
from hapticsym.checks.randomized.helpers import (
    _close,
    _explicit_side,
    _finite,
    _fmt,
    _free_parameters,
    _LazyReport,
    _parameter_items,
    _parameter_values,
    _point_report,
    _strategy,
    _tol,
    _values,
)
from hapticsym.derivations.models.numeric_env import NumericEnv
from hapticsym.derivations.statements.forms import IdentityClaim

__all__: list[str] = []


@randomized.register
def _randomized_identity(form: IdentityClaim, record, settings):
    ctx = record.model
    given = form.given_map
    params = _free_parameters(form, record)
    strategy = _strategy(record, [("point",)] + _parameter_items(params), form=form)
    tol = _tol(settings)
    lhs_e, rhs_e = _explicit_side(form.lhs), _explicit_side(form.rhs)

    def predicate(example):
        plants, point, *drawn = example
        env = NumericEnv(ctx, {**_values(plants, point), **_parameter_values(params, drawn)}, given)
        lhs, rhs = env.evaluate(lhs_e), env.evaluate(rhs_e)
        if not (_finite(lhs) and _finite(rhs)):
            raise _Degenerate("infinite value")
        if _close(lhs, rhs, tol):
            return None
        return Counterexample(_LazyReport(plants, given), _point_report(point, False),
                              {"lhs": _fmt(lhs), "rhs": _fmt(rhs)})

    n, cex, detail = _search(strategy, predicate, settings, record.key)
    return "randomized", n, cex, detail
