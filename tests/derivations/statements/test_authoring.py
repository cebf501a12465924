"""User-declared models and records: the builders, module loading, the selection rule and bad input."""

from __future__ import annotations

import sys
import textwrap
from pathlib import Path

import pytest
import sympy as sp

from hapticsym.checks import RandomSettings, judge
from hapticsym.derivations import IdentityClaim, Inequality, Kind, Record, authoring, records
from hapticsym.derivations.errors import (
    DerivationError,
    DuplicateRecordError,
    HapticsymError,
    InvalidArgument,
    InvalidValue,
    RegistryError,
)
from hapticsym.derivations.models.context_registry import context_names, get_context
from hapticsym.derivations.statements import registry
from hapticsym.derivations.symbols import M_S, S, T

DATA = Path(__file__).resolve().parents[2] / "data"

y, u, x, f, s = sp.symbols("y u x f s")
P, E, k, b, R = sp.symbols("P E k b R")


@pytest.fixture
def scratch():
    """Registrations made by the test are undone afterwards."""
    with authoring.scratch():
        yield


@pytest.fixture
def example_path(monkeypatch):
    monkeypatch.syspath_prepend(str(DATA))


@pytest.fixture
def module_dir(tmp_path, monkeypatch):
    """A directory on sys.path for throwaway user modules: ``write(name, source)``."""
    monkeypatch.syspath_prepend(str(tmp_path))

    def write(name: str, source: str) -> str:
        (tmp_path / f"{name}.py").write_text(textwrap.dedent(source), encoding="utf-8")
        return name

    return write


def _coupler_context(name: str = "test.coupler"):
    loop = authoring.model("coupling", [sp.Eq(y, P * (f - u)), sp.Eq(u, (k + b * s) * (y - x)), sp.Eq(x, E * u)],
                      signals=[y, u, x], inputs=[f])
    return authoring.context(name, {R: authoring.response(loop, y, f)})


def test_declared_identity_is_derived_and_verified(scratch):
    ctx = _coupler_context()
    assert ctx.primitives == (E, P, b, k)  # inferred: the blocks, without s
    rec = authoring.identity("test.admittance", "(T.1)", 1 / R, 1 / P + 1 / (E + 1 / (k + b * s)),
                             context="test.coupler")
    assert rec.kind is Kind.IDENTITY and rec.chapter == 0 and rec.source_latex == ""
    assert registry.get("test.admittance") is rec
    assert registry.origin("test.admittance") == __name__
    v = judge(rec, RandomSettings(max_examples=20))
    assert v.status == "verified", v.note


def test_declared_wrong_identity_fails_with_a_counterexample(scratch):
    _coupler_context()
    rec = authoring.identity("test.wrong", "(T.2)", 1 / R, 1 / P + E + 1 / (k + b * s), context="test.coupler")
    v = judge(rec, RandomSettings(max_examples=20))
    assert v.status == "failed"
    assert v.counterexample is not None and "printed form does not hold" in v.note


def test_limit_and_claim_builders(scratch):
    _coupler_context()
    lim = authoring.limit("test.rigid", "(T.3)", R, k, sp.oo, P * E / (P + E), context="test.coupler")
    assert lim.kind is Kind.LIMIT
    assert sp.cancel(lim.derived.value - P * E / (P + E)) == 0
    assert judge(lim, RandomSettings(max_examples=20)).status == "verified"
    c = authoring.claim("test.s_plus_t", "(T.4)", IdentityClaim(S + T, sp.Integer(1)), context="haptic", kind="claim",
                   register=False)
    assert c.kind is Kind.CLAIM and "test.s_plus_t" not in {r.key for r in records()}


def test_primitives_can_be_given_and_quantities_of_every_kind(scratch):
    loop = authoring.model("open", [(y, P * f)], [y], [f])
    Rd, Th, Th2, C0 = sp.symbols("R_dd Th Th2 C0")
    ctx = authoring.context("test.kinds", {
        R: authoring.response(loop, y, f),
        Th: authoring.definition((R - Rd) / Rd, "distortion"),
        Th2: authoring.alias(Th),
        C0: authoring.solution(sp.Eq(Th, 0), P, "matching device"),
    }, primitives=(P, Rd))
    assert ctx.primitives == (P, Rd)
    assert ctx.expr(Th2) == ctx.expr(Th)
    assert ctx.expr(C0) == Rd


def test_load_module_returns_the_records_of_the_example(scratch, example_path):
    recs = authoring.load_module("user_example.coupler")
    assert [r.key for r in recs] == ["user_example.felt_admittance", "user_example.rigid_coupler"]
    assert all(registry.origin(r.key) == "user_example.coupler" for r in recs)
    assert not any(registry.is_builtin(r) for r in recs)
    assert authoring.load_module("user_example.coupler") == recs  # imported once: found by origin
    assert authoring.load_module("user_example") == recs  # a package: its submodules' records
    assert "user_example.coupler" in context_names()


def test_select_records_rule(scratch, example_path):
    builtin = authoring.select_records()
    assert builtin and all(registry.is_builtin(r) for r in builtin)
    mine = authoring.select_records(["user_example.coupler"])
    assert [r.label for r in mine] == ["(C.1)", "(C.2)"]
    both = authoring.select_records(["user_example.coupler"], with_catalog=True)
    assert both == builtin + mine
    assert [r.label for r in authoring.select_records(["user_example.coupler"], only="(C.2)")] == ["(C.2)"]
    assert authoring.select_records() == builtin  # the user's records stay out of the built-in catalog


def test_scratch_undoes_records_contexts_and_modules(example_path):
    n, names = len(records()), context_names()
    with authoring.scratch():
        authoring.load_module("user_example.coupler")
        assert len(records()) == n + 2
        assert get_context("user_example.coupler").name == "user_example.coupler"
    assert len(records()) == n
    assert context_names() == names
    assert "user_example.coupler" not in sys.modules
    with pytest.raises(RegistryError, match=r"no model context named 'user_example\.coupler'"):
        get_context("user_example.coupler")


# ---------------------------------------------------------------- bad input
MODULES = [
    ("raises", "raise RuntimeError('boom')\n", RegistryError,
     r"user module 'raises' failed to import: RuntimeError: boom \(at .*raises\.py:1\)"),
    ("broken_syntax", "def f(:\n", RegistryError, r"user module 'broken_syntax' failed to import: SyntaxError"),
    ("imports_missing", "import no_such_dependency_xyz\n", RegistryError,
     r"user module 'imports_missing' failed to import: ModuleNotFoundError: No module named "
     r"'no_such_dependency_xyz'"),
    ("empty", "x = 1\n", RegistryError, r"user module 'empty' registers no records"),
    ("dup_key", """
        from hapticsym.derivations import authoring
        authoring.identity("haptic.s_plus_t", "(U.1)", 1, 1, context="haptic")
     """, DuplicateRecordError,
     r"user module 'dup_key': .*dup_key\.py:3: record key 'haptic\.s_plus_t' \(module 'dup_key'\) is already "
     r"registered by module "
     r"'hapticsym\.derivations\.catalog\.ch3'"),
    ("dup_label", """
        from hapticsym.derivations import authoring
        authoring.identity("mine.one", "(3.1)", 1, 1, context="haptic")
     """, DuplicateRecordError,
     r"user module 'dup_label': .*dup_label\.py:3: "
     r"label '\(3\.1\)' of 'mine\.one' \(module 'dup_label'\) is already used by "
     r"'haptic\.s_plus_t' \(module 'hapticsym\.derivations\.catalog\.ch3'\)"),
    ("no_recipe", """
        import sympy as sp
        from hapticsym.derivations import Inequality, authoring
        from hapticsym.derivations.symbols import M_S, S
        authoring.claim("mine.bound", "(U.2)", Inequality(M_S, ">=", sp.Integer(1), specs=((M_S, S),)),
                        context="haptic")
     """, InvalidValue,
     r"user module 'no_recipe': InvalidValue: .*no_recipe\.py:5: "
     r"record 'mine\.bound' \(module 'no_recipe'\): an Inequality has no "
     r"default derivation recipe"),
    ("no_printed", """
        from hapticsym.derivations import Kind, Record, register
        register(Record("mine.nothing", "(U.3)", 0, Kind.IDENTITY, "nothing", "haptic"))
     """, RegistryError,
     r"user module 'no_printed': record 'mine\.nothing' has no derived form: a record that is not a definition "
     r"needs a printed form"),
    ("bad_context", """
        from hapticsym.derivations import authoring
        authoring.identity("mine.x", "(U.4)", 1, 1, context="nowhere")
     """, RegistryError, r"record 'mine\.x' \(module 'bad_context'\): no model context named 'nowhere'"),
]


@pytest.mark.parametrize(("name", "source", "error", "message"), MODULES, ids=[m[0] for m in MODULES])
def test_load_module_bad_input(scratch, module_dir, name, source, error, message):
    module_dir(name, source)
    with pytest.raises(error, match=message) as info:
        authoring.load_module(name)
    assert isinstance(info.value, HapticsymError)
    assert not [r for r in records() if registry.origin(r.key) == name]


def test_load_module_not_found_and_bad_names(scratch):
    with pytest.raises(RegistryError, match=r"cannot import user module 'no_such_pkg_xyz\.mod': no module named "
                                            r"'no_such_pkg_xyz'"):
        authoring.load_module("no_such_pkg_xyz.mod")
    for bad in ("", "1abc", "a..b", 3, "a b"):
        with pytest.raises(InvalidArgument, match="is not a dotted module name"):
            authoring.load_module(bad)


BUILDERS = [
    (lambda: authoring.model("m", [sp.Eq(y, y)], [y], [f]), InvalidArgument, r"model 'm': equation 1 is True"),
    (lambda: authoring.model("m", [(y, P * f)], ["y"], [f]), InvalidArgument,
     r"model 'm': signal 'y' is not a sympy Symbol"),
    (lambda: authoring.model("", [(y, P * f)], [y], [f]), InvalidArgument, "model name must be a non-empty string"),
    (lambda: authoring.model("m", [(y, P * f), (u, y)], [y], [f]), InvalidArgument, "2 equations for 1 signals"),
    (lambda: authoring.response(authoring.model("m", [(y, P * f)], [y], [f]), u, f), InvalidArgument,
     r"u is not a signal of model 'm'|'u' is not a signal"),
    (lambda: authoring.response("not a model", y, f), InvalidArgument, "takes a SignalModel"),
    (lambda: authoring.solution(y, P), InvalidArgument, r"solution\(\) takes sympy\.Eq"),
    (lambda: authoring.alias("Theta"), InvalidArgument, r"alias\(\) takes a Symbol"),
    (lambda: authoring.context("haptic", {}), RegistryError,
     r"context 'haptic' \(module '.*test_authoring'\) is already registered"),
    (lambda: authoring.context("test.bad", {R: P}), InvalidArgument, r"context 'test\.bad': the meaning of R is P"),
    (lambda: authoring.identity("bad key!", "(1)", 1, 1, context="haptic"), InvalidValue,
     r"record key 'bad key!' \(module '.*test_authoring'\) is not dotted identifiers"),
    (lambda: authoring.identity("mine.ok", "", 1, 1, context="haptic"), InvalidArgument, "label of record 'mine.ok'"),
    (lambda: authoring.claim("mine.ok", "(1)", "S = T", context="haptic"), InvalidArgument,
     r"record 'mine\.ok' \(module '.*test_authoring'\): the printed form is 'S = T'"),
    (lambda: authoring.identity("mine.ok", "(1)", 1, 1, context="haptic", hypotheses=["P stable"]), InvalidArgument,
     "hypothesis 'P stable' is not"),
    (lambda: authoring.claim("mine.ok", "(1)", Inequality(M_S, ">=", sp.Integer(1), specs=((M_S, S),)),
                             context="haptic"),
     InvalidValue, "has no default derivation recipe"),
    (lambda: authoring.identity("mine.ok", "(1)", 1, 1, context="haptic", erratum="wrong"), InvalidArgument,
     "erratum must be a KnownErratum"),
    (lambda: authoring.identity("mine.ok", "(1)", 1, 1, context="haptic", recipe=object()), InvalidValue,
     "has no derive"),
]


@pytest.mark.parametrize(("build", "error", "message"), BUILDERS, ids=[
    "model-equation-is-True", "model-signal-is-a-string", "model-empty-name", "model-more-equations-than-signals",
    "response-unknown-signal", "response-not-a-model", "solution-not-an-Eq", "alias-of-a-string",
    "context-name-taken", "context-meaning-not-declared", "identity-bad-key", "identity-empty-label",
    "claim-printed-form-is-a-string", "identity-unknown-hypothesis", "claim-inequality-without-recipe",
    "identity-erratum-is-a-string", "identity-recipe-without-derive"])
def test_builders_bad_input(scratch, build, error, message):
    with pytest.raises(error, match=message):
        build()


def test_duplicate_record_in_a_test_names_both_modules(scratch):
    authoring.identity("mine.first", "(U.9)", 1, 1, context="haptic")
    with pytest.raises(DuplicateRecordError, match=r"record key 'mine\.first' \(module '.*test_authoring'\) is already "
                                                   r"registered by module '.*test_authoring'"):
        authoring.identity("mine.first", "(U.10)", 1, 1, context="haptic")


def test_missing_derivation_reasons():
    rec = Record("x.def", "(D)", 0, Kind.DEFINITION, "d", "haptic")
    assert authoring.missing_derivation(rec) == ""
    ok = Record("x.id", "(I)", 0, Kind.IDENTITY, "i", "haptic", printed=IdentityClaim(S + T, sp.Integer(1)))
    assert authoring.missing_derivation(ok) == ""


def test_derivation_failure_names_the_record(scratch):
    _coupler_context()
    rec = authoring.identity("test.undecidable", "(T.5)", R, 2 * P, context="test.coupler",
                        recipe=_FailingRecipe())
    with pytest.raises(DerivationError, match=r"test\.undecidable"):
        _ = rec.derived
    assert judge(rec, RandomSettings(max_examples=10)).status == "failed"


class _FailingRecipe:
    def derive(self, record):
        raise ValueError("cannot")
