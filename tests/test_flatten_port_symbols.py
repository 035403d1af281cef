"""The flattener's shorter lookups give what the general ones give (issue 18, branch flat5).

- Node equations take a port's variables from its component's template replay
  (``Instantiator.placed``): the equations, origins and across-node labels are those of a
  flatten that looks every port variable up by name, on every example and test model and a chain.
- ``FlatSystem.is_parameter`` (the membership test of the parameters' symbols) answers as the
  rule "a symbol of order 0 named by a runtime parameter or a table" on every symbol of those
  models and on derivatives of parameters.
- ``compile._values``: the same mapping, in the same order, as the dictionary it was merged from.
"""

from __future__ import annotations

import glob
import sys
from pathlib import Path

from sra_aug import expr as ex
from sra_aug.netlist.io import load
from sra_aug.netlist.resolve import resolve
from sra_aug.sim import compile as compiling
from sra_aug.sim import flatten as flattening
from sra_aug.sim.flatten import flatten, runtime_values

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "benchmarks"))
from bench_chain import chain_model  # noqa: E402


def _models():
    files = sorted(glob.glob(str(ROOT / "examples/models/*.yaml"))) + sorted(glob.glob(str(ROOT / "tests/data/sim/*.yaml")))
    models = [chain_model(6)]
    for f in files:
        try:
            models.append(resolve(load(f)))
        except Exception:  # noqa: BLE001 - a test model that is an error case
            continue
    return models


MODELS = _models()


def test_node_equations_from_the_placed_symbols_are_those_looked_up_by_name(monkeypatch):
    real = flattening._node_equations
    placed_ports = 0
    for model in MODELS:
        fast = flatten(model)
        with monkeypatch.context() as m:
            m.setattr(flattening, "_node_equations", lambda *args: real(*args[:-1], {}))
            general = flatten(model)
        assert len(fast.equations) == len(general.equations)
        assert all(a is b for a, b in zip(fast.equations, general.equations)), model.name
        assert fast.origins == general.origins and fast.across_node == general.across_node
        assert list(fast.variables) == list(general.variables)
        inst = flattening.Instantiator()
        for c in model.components.values():
            inst.equations(c.type, c.name, c.structural)
        for name, (out, ports) in inst.placed.items():
            for port, where in ports.items():  # each position holds the symbol of that port variable
                variables = next(p for p in model.components[name].type.ports if p.name == port).variables()
                assert [out[i] for i in where] == [ex.sym(f"{name}.{v}") for v in variables]
                placed_ports += 1
    assert placed_ports > 50


def test_is_parameter_is_the_rule_on_names_and_orders():
    checked = 0
    for model in MODELS:
        flat = flatten(model)
        names = set(flat.params) | set(flat.tables)
        symbols = {s for e in flat.equations for s in ex.free_symbols(e)}
        symbols |= {ex.sym(n, 1) for n in names} | {ex.sym(n) for n in names} | {ex.ZERO, ex.TIME}
        for s in symbols:
            rule = s.kind == "sym" and s.args[1] == 0 and s.args[0] in names
            assert flat.is_parameter(s) is rule, s
            checked += rule
    assert checked > 100


def test_the_runtime_values_by_name_are_the_merged_dictionaries():
    for model in MODELS:
        v = runtime_values(model, strict=False)
        merged = {**v.params, **v.tables, **{f"{name}.start": x for name, x in v.starts.items()}}
        got = compiling._values(v)
        assert list(got) == list(merged) and all(got[k] is merged[k] for k in merged)
