"""Self-audit: perturb each record's derived form and count how many mutants the checkers reject.

The derived form of a record holds (the verdict machinery proves it).  A
*mutant* changes what the recipe computed -- the right side of an identity, the
bound of an inequality, the value of a limit or of a number, the right
condition of an equivalence, the controller law -- by one of five operators:

* ``flip sign``: one term of a sum changes sign (a lone term: the whole expression);
* ``swap symbols``: two symbols trade places (a lone symbol: replaced by another of the model);
  never a model quantity with the variable ``s`` or ``omega``, nor (integral relations) with a real
  parameter of the cases, nor (claims about given data) for a quantity the data do not determine:
  such a mutant states nothing, like one that divides by zero;
  an inequality mutant with a side that is no longer real (a transfer function outside ``|.|``), and a
  substitution in terms of itself (``K := S_K``), are left out too, for every operator;
* ``reciprocal``: one symbol ``x`` becomes ``1/x``;
* ``drop factor``: one factor of a product is removed;
* ``perturb constant``: one number ``c`` becomes ``11 c/10`` (``1/10`` for 0; an
  infinite limit becomes 1; with no number, the implicit coefficient 1 becomes 11/10).

A mutant that is still a true statement of the model is *equivalent* (no sound
checker may reject it); this is decided exactly, independently of the randomized
checker:

=================  ==============================================================
form               the mutant holds exactly when
=================  ==============================================================
IdentityClaim           its two sides, resolved in the primitives, differ by zero (sympy's
                   together/expand route; the exact checker uses symengine)
LimitClaim              its value equals the derived (exact) value, or both are infinite
ValueClaim         its value is within the tolerance of the exact measure
Equivalence        its right condition's polynomial is a positive (nonzero) multiple
                   of the derived one's
Inequality         it is the derived bound up to a positive factor, or implied by it
                   (the slack grows by a provably non-negative amount), or true on its own
                   or under one specification (``|q| >= a`` read as ``|q| = a + t``,
                   ``t > 0``; the slack provably non-negative); bound-only
                   inequalities: the exact minimum on the box is non-negative
PoleLocation       the law is the derived law, or the exact Hurwitz-factor criterion
                   holds for the new law (the exact checker's own criterion)
FrequencyClaim     the claim holds when measured by real-root isolation (the exact
                   checker's own decision; the numeric sweep is the route audited)
StepClaim          the deviations from the 50-digit partial fractions satisfy the
                   relation (the python-control simulation is the route audited)
IntegralClaim      (either side is mutated: integrands, limits, root sums, bounds) the
                   mutated sides resolve to the derived ones, or the relation holds on
                   every fixed case at 30 digits (mp-quad with its error estimates, limits
                   exact: the exact checker's own decision) -- and, for a relation over
                   classes of plants (``draws``), no random plant of those classes breaks
                   it (a counterexample of the randomized search proves the mutant false,
                   and the fixed cases too weak); a side that is not a finite number (an
                   infinite limit, a divergent integral, found by the endpoint test of
                   :func:`~hapticsym.derivations.algebra.integrals.divergence`) makes the mutant
                   false, and both checkers reject it saying so
=================  ==============================================================

A checker *rejects* a mutant only by deciding that it fails: an exact check that
could not decide, a randomized search that evaluated no valid case, a checker
that raised, or one that ran past the per-mutant time budget (:data:`TIME_BUDGET`
seconds of integral evaluation per checker) leaves the mutant *undecided*.  An
undecided mutant is neither rejected nor equivalent: it is listed under its record
and counted at the end of the summary line (``undecided: U``, printed when U > 0).

Every other mutant is false, and both checkers (:func:`~hapticsym.checks.check_exact`,
:func:`~hapticsym.checks.check_randomized`) should reject it; a mutant one of
them accepts is a finding.  :func:`audit` runs the whole procedure;
``hapticsym check --mutate`` prints it and ends with
``mutants: N, rejected: R, equivalent: E, accepted: A``.
"""

from __future__ import annotations

import dataclasses
import itertools
import multiprocessing as mp
import random
import time
import zlib
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from functools import singledispatch

import sympy as sp

from hapticsym.checks.exact import check_exact
from hapticsym.checks.randomized import RandomSettings, check_randomized
from hapticsym.derivations.algebra.quadrature import time_budget
from hapticsym.derivations.algebra.rational import as_exact, is_identically_zero, is_infinite
from hapticsym.derivations.errors import CyclicDefinition, DerivationError, HapticsymError, NonRationalError
from hapticsym.derivations.recipes.bounds import BoxVertices, box_minimum
from hapticsym.derivations.recipes.derive import condition_polynomial, second_order_measures
from hapticsym.derivations.recipes.triangle import canonical_abs, same_inequality
from hapticsym.derivations.recipes.triangle import positive_under as _positive_under
from hapticsym.derivations.statements.forms import (
    Equivalence,
    FrequencyClaim,
    IdentityClaim,
    Inequality,
    IntegralClaim,
    LimitClaim,
    PoleLocation,
    StepClaim,
    ValueClaim,
)
from hapticsym.derivations.statements.record import Record
from hapticsym.derivations.statements.registry import get
from hapticsym.derivations.symbols import omega as _omega
from hapticsym.derivations.symbols import s as _s

__all__ = [
    "OPERATORS", "Mutant", "MutantResult", "RecordAudit", "Audit",
    "mutate_expression", "mutants", "mutant_holds", "audit_mutant", "audit_record", "audit", "describe_form",
    "record_lines",
    "as_json",
]

OPERATORS = ("flip sign", "swap symbols", "reciprocal", "drop factor", "perturb constant")

#: mutants kept per operator and record (drawn reproducibly when there are more)
PER_OPERATOR = 2
_PERTURB = sp.Rational(11, 10)
#: wall-clock seconds of integral evaluation granted to each checker (and to the equivalence test) per mutant:
#: far above the slowest decision (about 12 s, (8.3) on an idle core), so that only a hang hits it
TIME_BUDGET = 120.0


@dataclass(frozen=True)
class Mutant:
    """One perturbed derived form: the operator, the change in words, and the form."""

    key: str
    operator: str
    change: str
    form: object


@dataclass
class MutantResult:
    """What the audit found for one mutant.

    ``equivalent`` says the mutant still holds (decided exactly, ``reason`` says
    how); otherwise ``exact`` and ``randomized`` tell whether each checker
    rejected it (``True``), accepted it (``False``) or left it undecided (``None``:
    it could not decide, raised, or ran out of time), with the checkers' details.
    """

    mutant: Mutant
    equivalent: bool
    reason: str = ""
    exact: bool | None = None
    exact_detail: str = ""
    randomized: bool | None = None
    randomized_detail: str = ""
    randomized_examples: int = 0
    seconds: float = 0.0

    @property
    def status(self) -> str:
        """``equivalent``, ``rejected`` (by both checkers), ``accepted`` (by at least one) or ``undecided``
        (no checker accepted it, and at least one neither accepted nor rejected it)."""
        if self.equivalent:
            return "equivalent"
        if self.exact and self.randomized:
            return "rejected"
        return "accepted" if self.accepted_by else "undecided"

    @property
    def accepted_by(self) -> list[str]:
        """The checkers that accepted a non-equivalent mutant."""
        if self.equivalent:
            return []
        return [name for name, rej in (("exact", self.exact), ("randomized", self.randomized)) if rej is False]

    @property
    def undecided_by(self) -> list[str]:
        """The checkers that neither accepted nor rejected a non-equivalent mutant."""
        if self.equivalent:
            return []
        return [name for name, rej in (("exact", self.exact), ("randomized", self.randomized)) if rej is None]


@dataclass
class RecordAudit:
    """The mutants of one record and their results (``skipped`` says why there are none)."""

    record: Record
    results: list[MutantResult] = field(default_factory=list)
    skipped: str = ""

    def count(self, status: str) -> int:
        return sum(1 for r in self.results if r.status == status)

    def rejected_by(self, checker: str) -> tuple[int, int]:
        """``(rejected, non-equivalent)`` for ``checker`` (``"exact"`` or ``"randomized"``)."""
        live = [r for r in self.results if not r.equivalent]
        return sum(1 for r in live if getattr(r, checker)), len(live)


@dataclass
class Audit:
    """A whole audit: per-record results and the totals."""

    records: list[RecordAudit]
    seconds: float = 0.0

    @property
    def results(self) -> list[MutantResult]:
        return [r for ra in self.records for r in ra.results]

    def count(self, status: str) -> int:
        return sum(1 for r in self.results if r.status == status)

    @property
    def accepted(self) -> int:
        return self.count("accepted")

    @property
    def undecided(self) -> int:
        return self.count("undecided")

    def summary_line(self) -> str:
        """``mutants: N, rejected: R, equivalent: E, accepted: A`` (and ``, undecided: U`` when U > 0)."""
        line = (f"mutants: {len(self.results)}, rejected: {self.count('rejected')}, "
                f"equivalent: {self.count('equivalent')}, accepted: {self.accepted}")
        return line + (f", undecided: {self.undecided}" if self.undecided else "")


# ---------------------------------------------------------------- operators on expressions
def _unique(nodes) -> list:
    seen, out = set(), []
    for n in nodes:
        if n not in seen:
            seen.add(n)
            out.append(n)
    return out


def _flip_sign(e: sp.Basic, _others) -> list[tuple[str, sp.Basic]]:
    adds = _unique(n for n in sp.preorder_traversal(e) if n.is_Add)
    if not adds:
        return [(f"{sp.sstr(e)} -> {sp.sstr(-e)}", -e)]
    out = []
    for a in adds:
        for t in a.args:
            new = sp.Add(*[-x if x is t else x for x in a.args])
            out.append((f"term {sp.sstr(t)} -> {sp.sstr(-t)}", e.xreplace({a: new})))
    return out


def _symbols(e: sp.Basic) -> list[sp.Symbol]:
    return sorted(e.free_symbols, key=sp.default_sort_key)


def _swap(e: sp.Basic, others, compatible=None) -> list[tuple[str, sp.Basic]]:
    ok = compatible or (lambda a, b: True)
    syms = _symbols(e)
    if len(syms) >= 2:
        return [(f"{a} <-> {b}", e.xreplace({a: b, b: a})) for a, b in itertools.combinations(syms, 2) if ok(a, b)]
    if len(syms) == 1:
        a = syms[0]
        return [(f"{a} -> {b}", e.xreplace({a: b})) for b in others if b != a and ok(a, b)]
    return []


def _reciprocal(e: sp.Basic, _others) -> list[tuple[str, sp.Basic]]:
    return [(f"{x} -> 1/{x}", e.xreplace({x: 1 / x})) for x in _symbols(e)]


def _drop_factor(e: sp.Basic, _others) -> list[tuple[str, sp.Basic]]:
    out = []
    for m in _unique(n for n in sp.preorder_traversal(e) if n.is_Mul):
        for i, a in enumerate(m.args):
            rest = sp.Mul(*(m.args[:i] + m.args[i + 1:]))
            out.append((f"drop {sp.sstr(a)} from {sp.sstr(m)}", e.xreplace({m: rest})))
    return out


def _perturbed(c: sp.Number) -> sp.Number:
    if c == 0:
        return sp.Rational(1, 10)
    if isinstance(c, sp.Float):
        return sp.Float(c * sp.Float("1.1"), 15)
    return c * _PERTURB


def _perturb_constant(e: sp.Basic, _others) -> list[tuple[str, sp.Basic]]:
    if is_infinite(e):
        return [(f"{e} -> 1", sp.Integer(1))]
    if e.is_Number:
        c = _perturbed(e)
        return [(f"{sp.sstr(e)} -> {sp.sstr(c)}", c)]
    out = []
    for parent in _unique(n for n in sp.preorder_traversal(e) if n.is_Add or n.is_Mul):
        for i, c in enumerate(parent.args):
            if c.is_Number and c.is_finite:
                args = list(parent.args)
                args[i] = _perturbed(c)
                out.append((f"constant {sp.sstr(c)} -> {sp.sstr(args[i])} in {sp.sstr(parent)}",
                            e.xreplace({parent: parent.func(*args)})))
    if not out and not any(a.is_Float for a in e.atoms(sp.Number)):
        out.append((f"implicit coefficient 1 -> {_PERTURB}", _PERTURB * e))
    return out


_OPERATOR_FUNCS: dict[str, Callable] = {
    "flip sign": _flip_sign, "swap symbols": _swap, "reciprocal": _reciprocal,
    "drop factor": _drop_factor, "perturb constant": _perturb_constant,
}


def mutate_expression(expr: sp.Basic, others: Sequence[sp.Symbol] = (),
                      compatible: Callable[[sp.Symbol, sp.Symbol], bool] | None = None,
                      ) -> dict[str, list[tuple[str, sp.Basic]]]:
    """Every single-step mutant of ``expr``, per operator, as ``(change, new expression)`` pairs.

    ``others`` are the symbols a lone symbol may be replaced by (``swap symbols``);
    ``compatible(a, b)``, if given, says which symbols may trade places (a swap of a
    transfer function with a real parameter states nothing).
    Matrices are mutated one entry at a time.  Mutants equal to ``expr`` are left out; the
    rest are sorted by their description.

    Examples
    --------
    >>> import sympy as sp
    >>> P, S, R_d = sp.symbols("P S R_d")
    >>> mutate_expression(P*S/R_d - 1)["flip sign"]
    [('term -1 -> 1', P*S/R_d + 1), ('term P*S/R_d -> -P*S/R_d', -P*S/R_d - 1)]
    >>> [change for change, _ in mutate_expression(P*S/R_d - 1)["swap symbols"]]  # P <-> S changes nothing
    ['P <-> R_d', 'R_d <-> S']
    """
    expr = sp.sympify(expr)
    out: dict[str, list] = {}
    if isinstance(expr, sp.MatrixBase):
        m = sp.ImmutableMatrix(expr)
        for op in OPERATORS:
            out[op] = []
            for i, j in itertools.product(range(m.rows), range(m.cols)):
                for change, new in mutate_expression(m[i, j], others, compatible)[op]:
                    mm = sp.Matrix(m)
                    mm[i, j] = new
                    out[op].append((f"entry ({i + 1},{j + 1}): {change}", sp.ImmutableMatrix(mm)))
        return out
    for op in OPERATORS:
        try:
            cands = _swap(expr, others, compatible) if op == "swap symbols" else _OPERATOR_FUNCS[op](expr, others)
        except (TypeError, ValueError, ZeroDivisionError):  # pragma: no cover - sympy refusing an odd node
            cands = []
        # a mutant that divides by zero states nothing: leave it out
        bad = (sp.zoo, sp.nan) if not expr.has(sp.zoo, sp.nan) else ()
        kept = [(c, new) for c, new in cands if new != expr and not (bad and new.has(*bad))]
        # sympy's order of arguments depends on its cache: sort, so that the mutants are reproducible
        out[op] = sorted(kept, key=lambda cn: (cn[0], sp.srepr(cn[1])))
    return out


# ---------------------------------------------------------------- mutants of forms
def _relational(template: sp.Basic, lhs: sp.Basic) -> sp.Basic:
    return type(template)(lhs, template.rhs, evaluate=False)


_MUTABLE = (IdentityClaim, Inequality, LimitClaim, ValueClaim, Equivalence, PoleLocation, FrequencyClaim, StepClaim,
            IntegralClaim)


def _sites(form, record: Record) -> list[tuple[str, sp.Basic, Callable]]:
    """The derived parts of a form: ``(name, expression, rebuild)`` with ``rebuild(new) -> form``."""
    rep = dataclasses.replace
    if isinstance(form, IdentityClaim):
        sites = [("rhs", form.rhs, lambda e: rep(form, rhs=e))]
        printed = dict(record.printed.given) if isinstance(record.printed, IdentityClaim) else {}
        for i, (k, v) in enumerate(form.given):
            if printed.get(k) != v:  # a value the recipe solved for

                def rebuild(e, i=i, k=k):
                    return rep(form, given=form.given[:i] + ((k, e),) + form.given[i + 1:])

                sites.append((f"given {k}", v, rebuild))
        return sites
    if isinstance(form, Inequality | IntegralClaim):
        return [("lhs", form.lhs, lambda e: rep(form, lhs=e)), ("rhs", form.rhs, lambda e: rep(form, rhs=e))]
    if isinstance(form, LimitClaim):
        return [("value", form.value, lambda e: rep(form, value=e))]
    if isinstance(form, ValueClaim):
        return [("value", form.value, lambda e: rep(form, value=e))]
    if isinstance(form, Equivalence):
        return [("right", form.right.lhs, lambda e: rep(form, right=_relational(form.right, e)))]
    if isinstance(form, PoleLocation):
        return [("law", form.law, lambda e: rep(form, law=e))]
    if isinstance(form, FrequencyClaim):
        sites = [("quantity", form.quantity, lambda e: rep(form, quantity=e))]
        if isinstance(form.value, sp.Basic) and form.value.is_number:
            sites.append(("value", form.value, lambda e: rep(form, value=e)))
        return sites
    if isinstance(form, StepClaim) and not isinstance(form.second, tuple):
        return [("bound", sp.sympify(form.second), lambda e: rep(form, second=e))]
    return []


def mutants(record: Record, per_operator: int = PER_OPERATOR, seed: int = 0) -> list[Mutant]:
    """The mutants of ``record``'s derived form: at most ``per_operator`` per operator.

    When an operator offers more candidates, ``per_operator`` of them are drawn
    with a generator seeded by ``crc32(key/operator) ^ seed`` (reproducible).
    Definitions, records without a derived form and form types without mutation
    sites have no mutants.

    Examples
    --------
    >>> from hapticsym.derivations import get
    >>> sorted({m.operator for m in mutants(get("haptic.distortion_from_sensitivity"))})
    ['drop factor', 'flip sign', 'perturb constant', 'reciprocal', 'swap symbols']
    """
    if record.is_definition:
        return []
    form = record.derived
    if form is None:
        return []
    ctx = record.model
    others = sorted(ctx.symbols, key=sp.default_sort_key)
    compatible = _same_kind(form, record)
    seen = {_fingerprint(form)}
    out = []
    for op in OPERATORS:
        cands = []
        for name, expr, rebuild in _sites(form, record):
            for change, new in mutate_expression(expr, others, compatible)[op]:
                try:
                    mform = rebuild(new)
                except (ValueError, TypeError):  # pragma: no cover - a form refusing the new part
                    continue
                fp = _fingerprint(mform)
                if fp in seen or not _well_formed(mform, record):
                    continue
                seen.add(fp)
                cands.append(Mutant(record.key, op, f"{name}: {change}", mform))
        if len(cands) > per_operator:
            rng = random.Random(zlib.crc32(f"{record.key}/{op}".encode()) ^ seed)
            cands = [cands[i] for i in sorted(rng.sample(range(len(cands)), per_operator))]
        out += cands
    return out


def _complex_symbols(e: sp.Basic) -> list[sp.Symbol]:
    """The symbols of ``e`` not declared real once every ``|.|``, ``re``, ``im`` is read as a real number."""
    e = sp.sympify(e)
    parts = {a: sp.Dummy(positive=True) for a in e.atoms(sp.Abs)}
    parts.update({a: sp.Dummy(real=True) for a in e.atoms(sp.re, sp.im)})
    return sorted((x for x in e.xreplace(parts).free_symbols if not x.is_real), key=sp.default_sort_key)


def _well_formed(form, record: Record | None = None) -> bool:
    """A mutant that states nothing, like one that divides by zero: an inequality with a transfer function
    outside ``|.|`` on one side (``m <-> B`` makes ``1/(m |B|)`` the complex ``1/(B |m|)``: an inequality
    compares real numbers), or a substitution in terms of itself (``K := S_K``, and ``S_K`` depends on ``K``)."""
    if isinstance(form, Inequality) and (_complex_symbols(form.lhs) or _complex_symbols(form.rhs)):
        return False
    given = getattr(form, "given", ())
    if record is not None and given:
        env = record.model.env(dict(given))
        for k, _v in given:
            try:
                env.expr(k)
            except CyclicDefinition:
                return False
            except HapticsymError:  # another refusal: the checkers report it
                pass
    return True


#: the independent variables: never traded for a quantity of the model (the statement would change type)
_VARIABLES = frozenset({sp.Symbol("s"), sp.Symbol("omega"), _s, _omega})


def _same_kind(form, record: Record) -> Callable[[sp.Symbol, sp.Symbol], bool]:
    """Which symbols may trade places (``swap symbols``): the variables ``s``, ``omega`` only with each other;
    in an integral relation, the real parameters of its cases (``omega_0``, ``M_Theta``) only with each other;
    in a claim about given data (integral and frequency claims), only symbols the data (cases, random
    draws, ``given``) determine: ``P -> U_F`` with no ``C`` given states nothing."""
    from hapticsym.derivations.algebra.integrals import case_substitution

    params: set = set()
    determined = None
    if isinstance(form, FrequencyClaim) and form.given:  # a claim about one example: its data
        determined = [set(dict(form.given)) | set(_VARIABLES)]
    if isinstance(form, IntegralClaim):
        params = {p[0] for p in form.parameters}
        known = []
        for case in form.cases:
            try:
                prims, pars = case_substitution(form, dict(case))
            except HapticsymError:  # pragma: no cover - a case the checkers reject anyway
                continue
            params |= set(pars)
            known.append(set(prims) | set(pars))
        if form.draws or form.youla:
            known.append({d[0] for d in form.draws} | set(form.youla[:1]) | {p[0] for p in form.parameters})
        base = set(dict(form.given)) | set(_VARIABLES)
        determined = [k | base for k in known] or [base]

    def kind(x: sp.Symbol) -> int:
        return 2 if x in _VARIABLES else int(x in params)

    def ok(x: sp.Symbol) -> bool:
        return determined is None or x in params or all(
            x in k or record.model.dependencies(x) <= k for k in determined)

    return lambda a, b: kind(a) == kind(b) and ok(a) and ok(b)


def _fingerprint(form) -> str:
    return sp.srepr(tuple(getattr(form, f.name) for f in dataclasses.fields(form)))


# ---------------------------------------------------------------- does the mutant still hold?
def _zero(expr: sp.Basic) -> bool:
    return is_identically_zero(as_exact(expr), method="sympy")


@singledispatch
def _holds(form, record: Record, derived) -> tuple[bool, str]:
    return False, f"no exact test for {type(form).__name__}"


@_holds.register
def _(form: IdentityClaim, record, derived) -> tuple[bool, str]:
    if form.given == derived.given:
        env = record.model.env(form.given_map)
        a, b = env.resolve(form.rhs), env.resolve(derived.rhs)
        what = "the new right side minus the derived one"
    else:
        env = record.model.env(form.given_map)
        a, b = env.resolve(form.lhs), env.resolve(form.rhs)
        what = "lhs - rhs under the new substitution"
    if isinstance(a, sp.MatrixBase) or isinstance(b, sp.MatrixBase):
        diff = sp.Matrix(a) - sp.Matrix(b)
        ok = all(_zero(x) for x in diff)
    else:
        ok = _zero(a - b)
    return ok, f"{what} is {'' if ok else 'not '}identically zero"


@_holds.register
def _(form: LimitClaim, record, derived) -> tuple[bool, str]:
    if is_infinite(form.value) or is_infinite(derived.value):
        ok = is_infinite(form.value) and is_infinite(derived.value)
        return ok, "both limits infinite" if ok else "one limit is infinite, the other finite"
    env = record.model.env(form.given_map)
    ok = _zero(env.resolve(form.value) - env.resolve(derived.value))
    return ok, f"the value {'equals' if ok else 'differs from'} the exact limit {sp.sstr(derived.value)}"


@_holds.register
def _(form: ValueClaim, record, derived) -> tuple[bool, str]:
    m = second_order_measures(form.of)
    names = ("natural_frequency", "damped_frequency", "peak_frequency") if form.measure == "resonant_frequency" \
        else (form.measure,)
    value, tol = as_exact(form.value), as_exact(form.tolerance)
    hits = [n for n in names if n in m and bool(sp.Abs(m[n] - value) <= tol)]
    return bool(hits), (f"equals the exact {hits[0]}" if hits else "no exact measure has this value")


def _positive(expr: sp.Basic, conditions) -> bool:
    return _positive_under(expr, conditions)


@_holds.register
def _(form: Equivalence, record, derived) -> tuple[bool, str]:
    ctx = record.model
    f1, r1 = condition_polynomial(ctx, form.right, form.coordinates, form.on_axis, form.given_map)
    f2, r2 = condition_polynomial(ctx, derived.right, derived.coordinates, derived.on_axis, derived.given_map)
    # the polynomials are written in re(x), im(x) of complex symbols: real variables
    parts = {a: sp.Dummy(str(a), real=True) for a in (f1.atoms(sp.re, sp.im) | f2.atoms(sp.re, sp.im))}
    f1, f2 = f1.xreplace(parts), f2.xreplace(parts)
    if r1 != r2:
        return False, "the relation changed"
    if _zero(f1) or _zero(f2):
        ok = _zero(f1) and _zero(f2)
        return ok, "both conditions trivial" if ok else "one condition became trivial"
    ratio = sp.cancel(sp.together(f1 / f2))
    if r1 == ">=":
        ok = _positive(ratio, ())
        return ok, f"ratio to the derived condition {sp.sstr(ratio)} is {'' if ok else 'not provably '}positive"
    rn, rd = sp.fraction(ratio)
    nonzero = [sp.sympify(x) for x in form.nonzero]
    factors = list(sp.factor_list(rn)[1]) + list(sp.factor_list(rd)[1])
    ok = all(any(sp.cancel(fac / nz).is_number for nz in nonzero if nz != 0) for fac, _k in factors)
    return ok, f"ratio to the derived condition {sp.sstr(ratio)} is {'' if ok else 'not provably '}nonzero"


@_holds.register
def _(form: Inequality, record, derived) -> tuple[bool, str]:
    conds = record.hypothesis_conditions()
    if isinstance(record.recipe, BoxVertices):
        _, low = box_minimum(form.slack().xreplace(form.given_map), record.recipe.variables, conds)
        ok = bool(low >= 0)
        return ok, f"exact minimum of the slack on the box is {low}"
    if same_inequality(form, derived, conds):
        return True, "the derived bound up to a positive factor"
    grow = canonical_abs(sp.sympify(form.slack()).xreplace(form.given_map)) - canonical_abs(
        sp.sympify(derived.slack()).xreplace(derived.given_map))
    grow = sp.cancel(sp.together(grow))
    if _zero(grow) or _positive(grow, conds):
        return True, f"implied by the derived bound: the slack grows by {sp.sstr(grow)} >= 0"
    slack = sp.sympify(form.slack()).xreplace(form.given_map)
    own = sp.cancel(sp.together(canonical_abs(slack)))
    if _zero(own) or _positive(own, conds):
        return True, f"true on its own: the slack {sp.sstr(own)} is provably non-negative"
    for what, sub in _spec_substitutions(form):
        spec = sp.cancel(sp.together(canonical_abs(slack.xreplace(sub))))
        if _zero(spec) or _positive(spec, conds):
            return True, f"true under the specification {what}: the slack {sp.sstr(spec)} is provably non-negative"
    if _same_when_resolved(form, derived, record):
        return True, "the derived inequality once the compared quantities are resolved in the primitives"
    return False, "neither the derived bound, nor implied by it, nor provably true on its own or under a specification"


def _same_when_resolved(form: Inequality, derived: Inequality, record: Record) -> bool:
    """Both slacks with every ``|q|`` of a quantity ``q`` resolved in the primitives differ by zero (with
    ``A := 1``, ``S^*_21`` is ``S^*_11``)."""
    if form.rel != derived.rel or form.specs != derived.specs:
        return False

    def resolved(f: Inequality) -> sp.Basic:
        env = record.model.env(f.given_map)
        slack = sp.sympify(f.slack()).xreplace(f.given_map)
        quantities = {a: sp.Abs(env.resolve(a.args[0])) for a in slack.atoms(sp.Abs)
                      if a.args[0].is_Symbol and a.args[0] in record.model.quantities}
        return canonical_abs(slack.xreplace(quantities))

    try:
        return _zero(sp.cancel(sp.together(resolved(form) - resolved(derived))))
    except (HapticsymError, sp.PolynomialError, TypeError, ValueError):
        return False


def _spec_substitutions(form: Inequality) -> list[tuple[str, dict]]:
    """``|q| >= a`` as ``|q| = a + t`` and ``|q| <= M`` as ``|q| = M/(1 + t)`` (``t > 0``), one specification
    at a time: a slack non-negative for every ``t`` holds under that specification (hence under all)."""
    t = sp.Dummy("t", positive=True)
    out = []
    for m, q in form.lower_spec_map.items():
        out.append((f"|{q}| >= {m}", {sp.Abs(q): m + t}))
    for m, q in form.spec_map.items():
        out.append((f"|{q}| <= {m}", {sp.Abs(q): m / (1 + t)}))
    return out


@_holds.register
def _(form: PoleLocation, record, derived) -> tuple[bool, str]:
    if _zero(record.model.to_primitives(form.law) - record.model.to_primitives(derived.law)):
        return True, "the derived law"
    out = check_exact(form, record)
    return out.holds, ("another law that also stabilizes every map: " + out.detail) if out.holds else \
        "the new law breaks the Hurwitz-factor criterion"


@_holds.register
def _(form: FrequencyClaim, record, derived) -> tuple[bool, str]:
    from hapticsym.derivations.statements.measures import measure_claim

    ok, detail, _, _ = measure_claim(form, record.model)
    return ok, f"measured by root isolation: {detail}"


@_holds.register
def _(form: StepClaim, record, derived) -> tuple[bool, str]:
    from hapticsym.derivations.algebra.timeresp import step_deviations

    d1, d2 = step_deviations(form, record.model)
    ok = bool(d1 < d2 if form.relation == "<" else d1 > d2)
    return ok, f"deviations {float(d1):.4g} {form.relation} {float(d2):.4g}"


#: the exact checker's outcome on integral mutants: the equivalence test and the exact column share it
_INTEGRAL_EXACT: dict = {}


def _exact_integral(form: IntegralClaim, record: Record):
    """``check_exact`` on an integral mutant, computed once per mutant (the audit asks twice; the cache is
    cleared for every mutant, so each decision is made under that mutant's time budget)."""
    key = (record.key, _fingerprint(form))
    if key not in _INTEGRAL_EXACT:
        _INTEGRAL_EXACT[key] = check_exact(form, record)
    return _INTEGRAL_EXACT[key]


def _same_side(env, a: sp.Basic, b: sp.Basic) -> bool:
    ra, rb = env.resolve(a), env.resolve(b)
    if ra == rb:
        return True
    if ra.has(sp.Integral, sp.Limit, sp.Function) or rb.has(sp.Integral, sp.Limit, sp.Function):
        return False  # functionals compare structurally only; their values are compared on the fixed cases
    return _zero(ra - rb)


@_holds.register
def _(form: IntegralClaim, record, derived) -> tuple[bool, str]:
    if form.rel == derived.rel and form.given == derived.given:
        env = record.model.env(form.given_map)
        if _same_side(env, form.lhs, derived.lhs) and _same_side(env, form.rhs, derived.rhs):
            return True, "both sides resolve to the derived ones"
    out = _exact_integral(form, record)
    if out.detail.startswith("exact check could not decide"):
        return False, out.detail.replace("exact check could not decide", "could not decide on the fixed cases", 1)
    if out.holds:
        return True, f"the relation holds on the fixed cases ({out.detail})"
    return False, f"the relation fails on a fixed case ({out.detail})"


def mutant_holds(mutant: Mutant, record: Record | None = None) -> tuple[bool, str]:
    """Decide exactly whether ``mutant`` still holds in its record's model (``(holds, reason)``).

    A mutant that cannot be decided is reported as not holding (the checkers then decide it).

    Examples
    --------
    >>> from hapticsym.derivations import get
    >>> rec = get("haptic.s_plus_t")
    >>> [(m.change, mutant_holds(m, rec)[0]) for m in mutants(rec)]
    [('rhs: 1 -> -1', False), ('rhs: 1 -> 11/10', False)]
    """
    record = record if record is not None else get(mutant.key)
    try:
        return _holds(mutant.form, record, record.derived)
    except (HapticsymError, NonRationalError, sp.PolynomialError, TypeError, ValueError, NotImplementedError,
            ArithmeticError) as exc:
        return False, f"could not decide exactly ({type(exc).__name__}: {exc})"


# ---------------------------------------------------------------- the audit
def _rejected(out, exact: bool) -> bool | None:
    """``True`` when the checker decided that the form fails, ``False`` when it decided that it holds, ``None``
    when it did not decide: an exact check that could not decide, a search without a counterexample that
    evaluated no valid case, or a time budget exceeded (``undecided: ...``)."""
    if out.detail.startswith("undecided"):
        return None
    if out.holds:
        return False
    if exact:
        return None if out.detail.startswith("exact check could not decide") else True
    return None if out.counterexample is None else True


def _checker(fn, *args) -> tuple[bool | None, str, int]:
    """``(rejected, detail, examples)``; a checker that raises has neither accepted nor rejected the mutant."""
    try:
        with time_budget(TIME_BUDGET):
            out = fn(*args)
    except (HapticsymError, DerivationError, ArithmeticError, TypeError, ValueError, AttributeError,
            NotImplementedError) as exc:
        return None, f"checker raised {type(exc).__name__}: {exc}", 0
    return _rejected(out, fn is check_exact or fn is _exact_integral), out.detail, out.examples


def audit_mutant(mutant: Mutant, settings: RandomSettings, record: Record | None = None) -> MutantResult:
    """Classify one mutant: equivalent (decided exactly), or run both checkers on it.

    Examples
    --------
    >>> from hapticsym.checks import RandomSettings
    >>> from hapticsym.derivations import get
    >>> rec = get("haptic.s_plus_t")
    >>> res = audit_mutant(mutants(rec)[0], RandomSettings(max_examples=10), rec)
    >>> res.status, res.exact, res.randomized
    ('rejected', True, True)
    """
    record = record if record is not None else get(mutant.key)
    t0 = time.perf_counter()
    _INTEGRAL_EXACT.clear()  # shared by the equivalence test and the exact column of this mutant only
    with time_budget(TIME_BUDGET):
        same, reason = mutant_holds(mutant, record)
    res = MutantResult(mutant, same, reason)
    form = mutant.form
    witness = None
    if same and isinstance(form, IntegralClaim) and (form.draws or form.youla) and reason.startswith(
            "the relation holds on the fixed cases"):
        # a relation over classes of plants, held on its fixed cases only: a random plant of the stated
        # classes that breaks it proves the mutant false (and the fixed cases too weak to reject it)
        witness = _checker(check_randomized, form, record, settings)
        if witness[0]:
            res.equivalent = False
            res.reason = reason.replace("the relation holds on the fixed cases",
                                        "the relation holds on the fixed cases only", 1) + \
                "; a random plant of the stated classes breaks it"
    if not res.equivalent:
        exact = _exact_integral if isinstance(form, IntegralClaim) else check_exact
        res.exact, res.exact_detail, _ = _checker(exact, form, record)
        res.randomized, res.randomized_detail, res.randomized_examples = witness or _checker(
            check_randomized, form, record, settings)
    res.seconds = time.perf_counter() - t0
    return res


def audit_record(record: Record, settings: RandomSettings, per_operator: int = PER_OPERATOR) -> RecordAudit:
    """Derive, mutate and audit one record (definitions are not mutated: they are skipped)."""
    ra = RecordAudit(record)
    if record.is_definition:
        ra.skipped = "a definition"
        return ra
    if not isinstance(record.printed, _MUTABLE):
        ra.skipped = f"no mutation operators for a {type(record.printed).__name__}"
        return ra
    try:
        ms = mutants(record, per_operator, settings.seed)
    except HapticsymError as exc:
        ra.skipped = f"no derived form ({type(exc).__name__}: {exc})"
        return ra
    if not ms:
        ra.skipped = f"no mutation sites in a {type(record.derived).__name__}"
    ra.results = [audit_mutant(m, settings, record) for m in ms]
    return ra


def _work(args: tuple) -> tuple[str, list[MutantResult], str]:
    key, settings, per_operator = args
    ra = audit_record(get(key), settings, per_operator)
    return key, ra.results, ra.skipped


def audit(records: Sequence[Record], settings: RandomSettings | None = None, jobs: int = 1,
          per_operator: int = PER_OPERATOR) -> Audit:
    """Mutate the derived form of every non-definition record and audit each mutant.

    Parameters
    ----------
    records : sequence of Record
        Definitions among them are left out.
    settings : RandomSettings, optional
        For the randomized checker (default: 100 examples per mutant, as ``hapticsym check``; no shrinking).
    jobs : int
        Worker processes (forked, one record at a time; 1: in this process).
    per_operator : int
        Mutants per operator and record.

    Returns
    -------
    Audit
    """
    settings = settings or RandomSettings(shrink=False)
    t0 = time.perf_counter()
    recs = [r for r in records if not r.is_definition]
    if jobs <= 1 or len(recs) < 2 or "fork" not in mp.get_all_start_methods():
        return Audit([audit_record(r, settings, per_operator) for r in recs], time.perf_counter() - t0)
    by_key: dict[str, RecordAudit] = {}
    with mp.get_context("fork").Pool(jobs) as pool:
        for key, results, skipped in pool.imap_unordered(_work, [(r.key, settings, per_operator) for r in recs],
                                                        chunksize=1):
            by_key[key] = RecordAudit(get(key), results, skipped)
        pool.close()  # let the workers exit normally rather than be terminated
        pool.join()
    return Audit([by_key[r.key] for r in recs], time.perf_counter() - t0)


# ---------------------------------------------------------------- text
def describe_form(form) -> str:
    """A one-line plain-text rendering of a form (for listings of mutants).

    Examples
    --------
    >>> import sympy as sp
    >>> describe_form(IdentityClaim(sp.Symbol("S") + sp.Symbol("T"), sp.Integer(1)))
    'S + T = 1'
    """
    st = sp.sstr
    given = getattr(form, "given", ())
    where = (" with " + ", ".join(f"{k} := {st(v)}" for k, v in given)) if given else ""
    if isinstance(form, IdentityClaim):
        return f"{st(form.lhs)} = {st(form.rhs)}{where}"
    if isinstance(form, Inequality):
        return f"{st(form.lhs)} {form.rel} {st(form.rhs)}{where}"
    if isinstance(form, LimitClaim):
        return f"{st(form.expr)} -> {st(form.value)} as {st(form.var)} -> {st(form.point)}{where}"
    if isinstance(form, Equivalence):
        return f"{st(form.left)} <=> {st(form.right)}{where}"
    if isinstance(form, ValueClaim):
        return f"{form.measure} of {st(form.of)} = {st(form.value)}"
    if isinstance(form, PoleLocation):
        return f"{form.controller} := {st(form.law)} makes {', '.join(map(st, form.maps))} stable"
    if isinstance(form, IntegralClaim):
        return f"{st(form.lhs)} {form.rel} {st(form.rhs)}{where}"
    return repr(form)


def record_lines(ra: RecordAudit, label_width: int = 34, key_width: int = 44) -> list[str]:
    """The audit of one record: a summary line, then every accepted and every equivalent mutant."""
    label = ra.record.display_label
    if len(label) > label_width:
        label = label[: label_width - 1] + "…"
    head = f"{label:<{label_width}} {ra.record.key:<{key_width}}"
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
        m = r.mutant
        if r.status == "undecided":
            lines.append(f"    UNDECIDED by {' and '.join(r.undecided_by)}: [{m.operator}: {m.change}] "
                         f"{describe_form(m.form)}")
            for name in r.undecided_by:
                lines.append(f"        {name}: {getattr(r, name + '_detail') or 'no decision'}")
        elif r.status == "accepted":
            lines.append(f"    ACCEPTED by {' and '.join(r.accepted_by)}: [{m.operator}: {m.change}] "
                         f"{describe_form(m.form)}")
            for name in r.accepted_by:
                detail = getattr(r, name + "_detail") or (
                    f"no counterexample in {r.randomized_examples} random cases" if name == "randomized" else "holds")
                lines.append(f"        {name}: {detail}")
        elif r.status == "equivalent":
            lines.append(f"    equivalent: [{m.operator}: {m.change}] {r.reason}")
    return lines


def as_json(a: Audit) -> dict:
    """The audit as a JSON-serializable dict (``summary`` and ``records``)."""
    return {
        "summary": {"mutants": len(a.results), "rejected": a.count("rejected"),
                    "equivalent": a.count("equivalent"), "accepted": a.accepted, "undecided": a.undecided,
                    "seconds": round(a.seconds, 3)},
        "records": [{
            "key": ra.record.key, "label": ra.record.display_label, "skipped": ra.skipped,
            "mutants": [{"operator": r.mutant.operator, "change": r.mutant.change,
                         "form": describe_form(r.mutant.form), "status": r.status, "reason": r.reason,
                         "exact_rejected": r.exact, "exact_detail": r.exact_detail,
                         "randomized_rejected": r.randomized, "randomized_detail": r.randomized_detail,
                         "randomized_examples": r.randomized_examples, "seconds": round(r.seconds, 4)}
                        for r in ra.results],
        } for ra in a.records],
    }
