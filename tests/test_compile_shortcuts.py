"""The compiler's shortcuts give what the general path gives (issue 18, branch compile15).

- The full right-hand side ``derivatives`` is compiled where it is first asked for: it must be
  the function that compiling the whole generated source makes, also for a structure loaded
  from the disk cache, and compute the same values.
- Expressions hash to their structural key (set orders, and with them the generated code, do
  not depend on memory addresses).
"""

from __future__ import annotations

import types

import numpy as np

from sra_aug import expr as ex
from sra_aug.netlist.io import load
from sra_aug.netlist.resolve import resolve
from sra_aug.sim import runtime
from sra_aug.sim.compile import clear_cache, compile_model
from sra_aug.sim.solve import bind_parameters

MODELS = ["examples/models/drivetrain_brake.yaml", "examples/models/oscillators_fig1.yaml",
          "examples/models/circuit_fig2.yaml", "examples/models/vehicle_dlc.yaml"]


def _whole_source_derivatives(st):
    ns = runtime.namespace()
    exec(compile(st.source, st.code.co_filename, "exec"), ns)
    return ns["derivatives"]


def _code(c: types.CodeType) -> tuple:
    return c.co_code, c.co_consts, c.co_names, c.co_varnames, c.co_firstlineno, c.co_filename


def _check_derivatives(cm) -> None:
    """The lazily compiled derivatives are the whole source's, once compiled, and compute the
    same values at a state away from the start."""
    st = cm.structure
    assert "derivatives" not in dict(st.fns)  # not compiled with the others
    lazy = st.fns["derivatives"]
    whole = _whole_source_derivatives(st)
    assert _code(lazy.__code__) == _code(whole.__code__)
    assert st.fns["derivatives"] is lazy
    p, tb = cm.parameter_vector()
    bound, _ = bind_parameters(st, p, tb)
    x = np.random.default_rng(1).normal(size=len(st.states))
    m = np.zeros(len(st.relations))
    g = [np.zeros(0)] * st.n_newton
    np.testing.assert_array_equal(np.asarray(lazy(0.3, x, bound, tb, m, g), dtype=float),
                                  np.asarray(whole(0.3, x, bound, tb, m, g), dtype=float))


def test_the_derivatives_compiled_on_first_use_are_those_of_the_whole_source(tmp_path, monkeypatch):
    model = resolve(load("examples/models/drivetrain_brake.yaml"))
    clear_cache()
    _check_derivatives(compile_model(model))
    # loaded from the disk cache: the entry holds the source, the derivatives come from it
    monkeypatch.setenv("SRA_CACHE", "on")
    monkeypatch.setenv("SRA_CACHE_DIR", str(tmp_path))
    clear_cache()
    compile_model(model)
    clear_cache()
    loaded = compile_model(model)
    assert loaded.structure.stats.get("disk_cache") == 1
    _check_derivatives(loaded)
    clear_cache()


def test_an_expression_hashes_to_its_structural_key():
    e = ex.add(ex.sym("a"), ex.mul(2.0, ex.sym("b")), ex.sin(ex.sym("c")))
    for node in ex.topological([e]):
        assert hash(node) == node.key or (node.key == -1 and hash(node) == -2)
    assert {e: 1}[ex.add(ex.sin(ex.sym("c")), ex.mul(2.0, ex.sym("b")), ex.sym("a"))] == 1


def test_linear_coefficients_by_the_number_shortcut_are_the_general_products(monkeypatch):
    """The affine split's coefficients (``build._linear_in``) with ``_times`` are the very
    nodes that ``ex.mul`` in the factors' order gives, on the examples and a chain."""
    import sys
    from pathlib import Path

    from sra_aug.sim import build as compiler

    sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "benchmarks"))
    from bench_chain import chain_model

    seen = []
    original = compiler._linear_in

    def record(e, xs, memo, offsets=None):
        seen.append((e, xs))
        return original(e, xs, memo, offsets)

    monkeypatch.setattr(compiler, "_linear_in", record)
    clear_cache()
    for model in [resolve(load(path)) for path in MODELS] + [chain_model(30)]:
        compile_model(model)
    clear_cache()
    fast = [original(e, xs, {}) for e, xs in seen]
    monkeypatch.setattr(compiler, "_times", lambda scale, a: ex.mul(scale, a))
    general = [original(e, xs, {}) for e, xs in seen]
    assert len(seen) > 30 and len(fast) == len(general)
    for f, g in zip(fast, general):
        assert (f is None) == (g is None)
        if f is not None:
            assert f.keys() == g.keys() and all(f[q] is g[q] for q in f)
