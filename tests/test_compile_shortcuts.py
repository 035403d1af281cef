"""The compiler's shortcuts give what the general path gives (issue 18, branch compile15).

- Expressions hash to their structural key (set orders, and with them the generated code, do
  not depend on memory addresses).
"""

from __future__ import annotations

from sra_aug import expr as ex
from sra_aug.netlist.io import load
from sra_aug.netlist.resolve import resolve
from sra_aug.sim.compile import clear_cache, compile_model

MODELS = ["examples/models/drivetrain_brake.yaml", "examples/models/oscillators_fig1.yaml",
          "examples/models/circuit_fig2.yaml", "examples/models/vehicle_dlc.yaml"]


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
