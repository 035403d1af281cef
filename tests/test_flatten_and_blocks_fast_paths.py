"""The shorter constructions of the flattener, BLT and the stages build what the general ones
build (issue 18, branch flat3).

- ``blt._solution``: ``-b/a`` of a block's equation ``a*v + b = 0`` without the general product
  where b is a sum; compared node for node with ``ex.mul(-1.0, b, ex.power(a, -1.0))`` on every
  explicit equation of every example and a chain, and on constructed edge cases (zero, infinite
  and tiny numbers, products the general product takes apart or leaves alone).
- ``flatten`` with the runtime values it is given (``compile_model`` computes them once): a
  parameter without a value is the same located error as before, and the values are those that
  flatten computes itself; node equations made directly for distinct ports, by ``combine`` for a
  port listed twice; the errors of a bad connection.
- ``stages._relations``: the relations in the order of the topological walk.
- ``expr._new_add``'s written-out sums of one to three terms: the key and operands that the general
  construction computes.
- ``stages.start_expr``: a start parameter linked with coefficient 1 and no offset is itself.
"""

from __future__ import annotations

import glob
import math
import sys
from pathlib import Path

import pytest

from sra_aug import expr as ex
from sra_aug.errors import ModelStructureError
from sra_aug.library.types import Parameter, Variable, define
from sra_aug.netlist.io import load
from sra_aug.netlist.resolve import resolve
from sra_aug.netlist.resolved import ResolvedComponent, ResolvedExperiment, ResolvedModel
from sra_aug.sim import blt
from sra_aug.sim.build import analyse_model
from sra_aug.sim.compile import clear_cache, compile_model
from sra_aug.sim.flatten import flatten, runtime_values

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "benchmarks"))
from bench_chain import chain_model  # noqa: E402

MODELS = sorted(glob.glob(str(Path(__file__).resolve().parent.parent / "examples/models/*.yaml")))


def _general(a: ex.Expr, b: ex.Expr) -> ex.Expr:
    return ex.mul(-1.0, b, ex.power(a, -1.0))


def _same(f: ex.Expr, g: ex.Expr) -> bool:
    """The same node; or, where a NaN was folded (a NaN number is a new node each time, since it
    is not equal to itself), the same structural key and text."""
    return f is g or ("nan" in ex.to_str(f) and f.key == g.key and ex.to_str(f) == ex.to_str(g))


def test_a_block_solved_for_its_unknown_is_what_the_general_product_gives(monkeypatch):
    seen: list[tuple[ex.Expr, ex.Expr]] = []
    real = blt._solution
    monkeypatch.setattr(blt, "_solution", lambda a, b: seen.append((a, b)) or real(a, b))
    for p in MODELS:
        analyse_model(resolve(load(p)), None)
    analyse_model(chain_model(5), None)
    monkeypatch.setattr(blt, "_solution", real)
    numbers = symbols = 0
    for a, b in seen:
        assert blt._solution(a, b) is _general(a, b), (a, b)
        numbers += b.kind == "add" and a.kind == "const"
        symbols += b.kind == "add" and a.kind == "sym"
    assert len(seen) > 100 and numbers > 80 and symbols > 4


def test_edge_cases_of_the_solution_are_those_of_the_general_product():
    x, y, p, w = (ex.sym(n) for n in ("fx", "fy", "fp", "fw"))
    half = ex.power(ex.power(y, 2.0), 0.5)
    unscalable = ex.mul(ex.power(ex.power(y, 2.0), 0.5), ex.power(ex.power(y, 2.0), 1.5), y)  # y^4 and y
    assert unscalable.kind == "mul" and not ex.scalable(unscalable)
    terms = [x, ex.mul(p, x), ex.power(x, 2.0), ex.sin(y), half, unscalable, ex.mul(p, ex.add(x, y))]
    bs = [ex.add(x, ex.mul(-2.0, y)), ex.add(3.0, x), ex.add(-1.5, ex.mul(4.0, x), ex.mul(p, y)),
          ex.add(ex.mul(math.inf, x), y), ex.add(ex.mul(1e-300, x), ex.mul(1e300, y), 7.0), x, ex.const(2.0)]
    bs += [ex.mul(c, t) for t in terms for c in (-1.0, 2.5, 1e-310)]
    bs += [ex.add(t, w) for t in terms] + [ex.add(2.0, ex.mul(-3.0, t)) for t in terms]
    as_ = [ex.const(c) for c in (1.0, -1.0, 2.0, 0.3, 1e-310, 1e308, math.inf, -math.inf)]
    as_ += [p, x, ex.add(p, 1.0), ex.mul(2.0, p), ex.power(p, 2.0), ex.mul(p, w)]
    for a in as_:
        for b in bs:
            assert _same(blt._solution(a, b), _general(a, b)), (a, b)


Needy = define(
    "test.Needy", "a variable equal to a parameter that has no default",
    parameters=(Parameter("k", "m", None, "a length without a default"),),
    variables=(Variable("x", "m", "a length"),),
    equations=lambda s: [s.x - s.k],
)


def test_a_parameter_without_a_value_is_the_same_error_with_the_values_given():
    comps = {n: ResolvedComponent(n, Needy, dict(params), {}, {}) for n, params in
             (("A", {"k": 1.0}), ("B", {}), ("C", {}))}
    model = ResolvedModel("needy", comps, [], ["A.x"], ResolvedExperiment(t_end=1.0))
    message = "component 'B': parameter 'k' has no value"
    with pytest.raises(ModelStructureError, match=message):
        flatten(model)
    with pytest.raises(ModelStructureError, match=message):
        flatten(model, runtime_values(model, strict=False))
    clear_cache()
    with pytest.raises(ModelStructureError, match=message):
        compile_model(model)
    assert math.isnan(runtime_values(model, strict=False).params["B.k"])


def test_flatten_with_the_values_given_is_flatten_alone():
    model = resolve(load(MODELS[0]))
    own, given = flatten(model), flatten(model, runtime_values(model, strict=False))
    assert own.equations == given.equations and own.origins == given.origins
    assert own.params == given.params and own.starts == given.starts
    assert own.tables.keys() == given.tables.keys()
    assert all((own.tables[k] == given.tables[k]).all() for k in own.tables)


def test_the_relations_of_the_blocks_come_in_the_order_of_the_topological_walk():
    from sra_aug.sim import codegen, stages

    checked = 0
    data = Path(__file__).resolve().parent / "data"
    for p in MODELS + sorted(glob.glob(str(data / "sim/*.yaml"))) + sorted(glob.glob(str(data / "msl/*.yaml"))):
        try:
            a = analyse_model(resolve(load(p)), None)
        except Exception:  # noqa: BLE001 - a test model that does not compile (an error case)
            continue
        roots = [r for b in a.blocks for r in codegen.block_roots(b)] + a.output_exprs
        want = [n for n in ex.topological(roots) if n.kind == "rel"]
        assert stages._relations(roots) == want, p
        checked += len(want)
    x, y = ex.sym("rx"), ex.sym("ry")
    shared = ex.rel(">", x, y)
    roots = [ex.ifelse(shared, x, y), x, ex.const(1.0), ex.ifelse(ex.rel(">=", ex.ifelse(shared, y, 2.0), 0.0), y, x)]
    assert stages._relations(roots) == [n for n in ex.topological(roots) if n.kind == "rel"]
    assert checked > 30


def test_node_equations_and_their_errors():
    model = chain_model(2)
    comps, nodes = model.components, model.nodes
    flat = flatten(model)
    # the node of S0, D0 and M0: two equal positions, the sum of the forces
    k = flat.origins.index("node S0.flange_b, D0.flange_b, M0.flange_a: sum of f = 0")
    s, f = (lambda n: ex.sym(f"{n}.s")), (lambda n: ex.sym(f"{n}.f"))
    assert flat.equations[k] is ex.add(f("S0.flange_b"), f("D0.flange_b"), f("M0.flange_a"))
    assert flat.equations[k - 1] is ex.add(s("M0.flange_a"), ex.mul(-1.0, s("S0.flange_b")))
    # a port listed twice: the general sums (an equation 0 = 0, the force counted twice)
    twice = ResolvedModel("twice", comps, [nodes[0] + [nodes[0][0]]] + nodes[1:], [], model.experiment)
    flat = flatten(twice)
    k = flat.origins.index("node fixed.flange, S0.flange_a, D0.flange_a, fixed.flange: sum of f = 0")
    assert flat.equations[k] is ex.add(ex.mul(2.0, f("fixed.flange")), f("S0.flange_a"), f("D0.flange_a"))
    assert flat.equations[k - 1] is ex.ZERO
    for node, message in (([("S0", "flange_b"), ("nobody", "p")], "connection names unknown component 'nobody'"),
                          ([("S0", "flange_b"), ("D0", "q")], "component 'D0' has no port 'q'")):
        with pytest.raises(ModelStructureError, match=message):
            flatten(ResolvedModel("bad", comps, nodes + [node], [], model.experiment))


def test_a_new_sum_has_the_key_and_operands_of_the_general_construction():
    """``_new_add`` writes out sums of one to three terms: their key and operands are those that
    ``_structural_key`` and ``_children_of`` compute from the arguments (NaN coefficients enter
    the key by code), as for longer sums; the same arguments then give the same node again."""
    syms = [ex.sym(f"isum{k}") for k in range(12)]
    cases = []
    for c0 in (0.0, 2.5, math.nan):
        for n in (1, 2, 3, 4):
            for coefs in ((1.0, -1.0, 0.5, 3.0), (math.nan, math.inf, -2.0, 1e-300)):
                terms = sorted(syms[n:2 * n], key=lambda t: t.key)
                cases.append((c0, tuple(zip(coefs[:n], terms))))
    for c0, items in cases:
        made = ex.intern_node("add", (c0, items))
        assert made.kind == "add" and made.args == (c0, items)  # the very floats: a NaN is equal to itself here
        assert made.key == ex._structural_key("add", made.args)
        assert made._kids == ex._children_of("add", made.args) and made._free is None
        assert hash(made) == made.key
        if not (math.isnan(c0) or any(math.isnan(c) for c, _ in items)):
            assert ex.intern_node("add", (c0, items)) is made


def test_a_new_product_or_power_has_the_key_of_its_operands_keys():
    """Branch alias5: ``_structural_key`` of two operands (most products, every power) builds the
    tuple ``(kind code, key, key)`` directly: the key that the general ``(code, *keys)`` gives,
    as for three operands and for the other kinds."""
    a, b, c = (ex.sym(f"ikey{k}") for k in range(3))
    nodes = [ex.mul(a, b), ex.mul(a, b, c), ex.power(a, 2.0), ex.power(a, b), ex.ifelse(ex.rel(">", a, b), b, c),
             ex.logical_and(ex.rel(">", a, 0.0), ex.rel(">", b, 0.0)), ex.logical_not(ex.rel(">", c, 0.0))]
    for node in nodes:
        assert node.kind in ("mul", "pow", "if", "and", "not")
        assert node.key == hash((ex._KIND_CODE[node.kind], *[x.key for x in node.args])), node


def test_a_start_value_is_the_general_form_over_its_start_parameter():
    from sra_aug.sim import stages

    checked = 0
    for model in [resolve(load(p)) for p in MODELS] + [chain_model(3)]:
        a = analyse_model(model, None)
        nm = stages.naming(a)
        torn = [z for b in a.blocks if isinstance(b, blt.Newton) for z in b.torn]
        for s in list(nm.states) + torn:
            pn = nm.start_params.get(ex.to_str(s))
            if pn is None:
                continue
            link = a.table.find(pn[: -len(".start")])
            general = ex.mul(1.0 / link.coef, ex.add(ex.sym(pn), ex.mul(-1.0, link.offset)))
            assert stages.start_expr(a.table, s, nm.start_params) is general, (model.name, s)
            checked += 1
    assert checked > 50
