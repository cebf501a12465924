"""The generated module is exactly what the current derivations produce; ``hapticsym kernels [--check]``."""

from __future__ import annotations

import sympy as sp

from hapticsym.cli import main
from hapticsym.numeric import _generated_kernels as gen
from hapticsym.numeric.generate import KernelPrinter, check_kernels, generate_source, generated_path, specs


def test_generated_module_is_current(tmp_path, capsys):
    """The proof that the kernels on disk are the derivations' expressions (regenerated once, compared)."""
    fresh = generate_source()
    assert generated_path().read_text(encoding="utf-8") == fresh
    # the CLI: --check passes on the current file, fails with a diff on a drifted copy, regenerates
    assert main(["kernels", "--check"]) == 0
    drifted = tmp_path / "k.py"
    drifted.write_text(fresh.replace("return 1/(C*P + 1)", "return 1/(C*P - 1)"), encoding="utf-8")
    capsys.readouterr()
    assert main(["kernels", "--check", "-o", str(drifted)]) == 1
    out, err = capsys.readouterr()
    assert "-    return 1/(C*P - 1)" in out and "+    return 1/(C*P + 1)" in out
    assert "out of date" in err
    assert main(["kernels", "-o", str(drifted)]) == 0
    assert drifted.read_text(encoding="utf-8") == fresh
    assert main(["kernels", "-o", str(tmp_path / "missing" / "k.py")]) == 2


def test_check_kernels_reports_a_missing_file(tmp_path):
    assert check_kernels(tmp_path / "none.py")


def test_every_kernel_has_metadata_and_reads_back_exactly():
    names = {spec.name for spec in specs()}
    assert names == set(gen.KERNELS)
    for name, meta in gen.KERNELS.items():
        args = [sp.Symbol(a) for a in meta["args"]]
        expr = sp.sympify(meta["expr"], locals={a.name: a for a in args})
        assert expr.free_symbols <= set(args), name
        assert meta["label"].startswith("("), name
        if not meta["real_output"]:
            assert meta["den"] is None or callable(getattr(gen, meta["den"]))
        # the printed body evaluates the exact expression (rational values, exact arithmetic)
        vals = [sp.Rational(k + 2, 7) + sp.I * sp.Rational(k, 5) for k in range(len(args))]
        vals = [sp.re(v) if a.name in meta["real_args"] else v for a, v in zip(args, vals)]
        exact = complex(expr.subs(dict(zip(args, vals))))
        got = complex(getattr(gen, name)(*[complex(v) if a.name not in meta["real_args"] else float(v)
                                          for a, v in zip(args, vals)]))
        assert abs(got - exact) <= 1e-13 * (1 + abs(exact)), name


def test_printer_writes_products_and_abs_only():
    P, C = sp.symbols("P C")
    pr = KernelPrinter({P: "P", C: "C"})
    assert pr.doprint(P**3 / C**2) == "(P*P*P)/(C*C)"
    assert pr.doprint(sp.Abs(P) / 3) == "(1/3)*abs(P)"
    assert pr.doprint(1 / P) == "1/P"


def test_magnitude_args_are_the_arguments_read_only_as_their_modulus():
    """The generator marks an argument magnitude-only exactly when it enters as |x| alone: the bounds' P,
    H11 of (4.15) and P_m, P_s of (6.8); no kernel that reads a phase (a closed loop) is marked, and a
    modulus of a compound (|H12 H21 - 1|) does not count."""
    from hapticsym.numeric.generate import magnitude_args

    marked = {k: m["magnitude_args"] for k, m in gen.KERNELS.items() if m["magnitude_args"]}
    assert marked == {
        "environment_upper_bound_s": ("P",), "environment_upper_bound_t": ("P",),
        "environment_lower_bound_t": ("P",), "coupler_distortion_bound": ("H11",),
        "sensitivity_bound_11": ("P_m",), "sensitivity_bound_12": ("P_s",),
        "sensitivity_bound_21": ("P_m",), "sensitivity_bound_22": ("P_s",)}
    P, C, R = sp.symbols("P C R_d")
    assert magnitude_args(sp.Abs(P) * sp.Abs(C - R), ["P", "C", "R_d"]) == ("P",)
    assert magnitude_args(sp.Abs(P) + P, ["P"]) == ()              # the phase is read too
