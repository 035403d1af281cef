"""The affine split's and the expression core's fast paths build what the general construction
builds (issue 18, branch affinefast): the very nodes (hash-consed, so compared by identity).

- ``build._linear_in``: a sum's coefficients of a state as one ``combine``, a product by a
  number as a pair of it; compared with the general construction written out here (``ex.add``
  of ``ex.mul`` term by term, with the expression core's general product) on every row of four
  examples and a chain.
- ``build._compose``: one substitution memo over every explicit block; compared with one
  ``ex.subs`` per block.
- ``expr.mul`` of a number and a power or a product the general product rebuilds (``scalable``)
  by ``_scale``, and of two terms over two bases by ``_mul2``; compared with the general
  product, also where a product is not rebuilt so.
- ``expr.substitute``'s walk; compared with a substitution written out here.
- ``flatten``'s check for names that are nothing: still the first in the equations' order;
  ``runtime.positions_text`` in one step: the text of eight hexadecimal digits per index.
"""

from __future__ import annotations

import math
import sys
from pathlib import Path

import pytest

from sra_aug import expr as ex
from sra_aug.errors import ModelStructureError
from sra_aug.library.types import Variable, define
from sra_aug.netlist.io import load
from sra_aug.netlist.resolve import resolve
from sra_aug.netlist.resolved import ResolvedComponent, ResolvedExperiment, ResolvedModel
from sra_aug.sim import build as compiler
from sra_aug.sim.compile import clear_cache, compile_model
from sra_aug.sim.blt import Explicit
from sra_aug.sim.flatten import flatten

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "benchmarks"))
from bench_chain import chain_model  # noqa: E402

MODELS = ["examples/models/drivetrain_brake.yaml", "examples/models/oscillators_fig1.yaml",
          "examples/models/circuit_fig2.yaml", "examples/models/vehicle_dlc.yaml"]
_OLD_SCALABLE = frozenset({"const", "add", "sym", "fn", "if", "table", "tableslope"})


@pytest.fixture(scope="module")
def splits():
    """The arguments of every affine split (and the rows' calls of ``_linear_in``) of the models."""
    calls, rows = [], []
    split, linear = compiler._affine_split, compiler._linear_in

    def record_split(*args, **kwargs):
        calls.append(args)
        return split(*args, **kwargs)

    def record_linear(e, xs, memo, offsets=None):
        rows.append((e, xs))
        return linear(e, xs, memo, offsets)

    compiler._affine_split, compiler._linear_in = record_split, record_linear
    try:
        clear_cache()
        for model in [resolve(load(path)) for path in MODELS] + [chain_model(30)]:
            compile_model(model)
    finally:
        compiler._affine_split, compiler._linear_in = split, linear
        clear_cache()
    return calls, rows


def _use_general_product(monkeypatch) -> None:
    """The expression core's product as before its shortcuts for powers, products and two terms."""
    monkeypatch.setattr(ex, "_SCALABLE", _OLD_SCALABLE)
    monkeypatch.setattr(ex, "scalable", lambda x: False)
    monkeypatch.setattr(ex, "_mul2", lambda a, b: None)


def _general_linear(e: ex.Expr, xs: set, memo: dict):
    """The coefficients of e in xs by the general construction: per node, children first."""
    for node in ex.topological([e], memo):
        free = ex.free_symbols(node)
        if free.isdisjoint(xs):
            memo[node] = {}
        elif node.kind == "sym":
            memo[node] = {node: ex.ONE}
        elif node.kind == "add":
            acc: dict | None = {}
            for c, t in node.args[1]:
                sub = memo[t]
                if sub is None:
                    acc = None
                    break
                for q, a in sub.items():
                    acc[q] = ex.mul(c, a) if q not in acc else ex.add(acc[q], ex.mul(c, a))
            memo[node] = acc
        elif node.kind == "mul":
            dep = [f for f in node.args if not ex.free_symbols(f).isdisjoint(xs)]
            if len(dep) != 1 or memo[dep[0]] is None:
                memo[node] = None
            else:
                scale = ex.mul(*(f for f in node.args if f is not dep[0]))
                memo[node] = {q: ex.mul(scale, a) for q, a in memo[dep[0]].items()}
        else:
            memo[node] = None
    return memo[e]


def test_linear_coefficients_are_the_general_constructions(splits, monkeypatch):
    _, rows = splits
    fast = [compiler._linear_in(e, xs, {}) for e, xs in rows]  # with the core's shortcuts
    _use_general_product(monkeypatch)
    general = [_general_linear(e, xs, {}) for e, xs in rows]
    coefficients = 0
    for f, g in zip(fast, general):
        assert (f is None) == (g is None)
        if f is not None:
            assert list(f) == list(g) and all(f[q] is g[q] for q in f)
            coefficients += len(f)
    assert len(rows) > 30 and coefficients > 150


def test_the_offsets_made_in_the_walk_are_the_rows_with_the_states_set_to_zero(splits):
    """``_linear_in``'s offsets of every linear row: the very node ``ex.substitute`` makes of it
    with each state zero (rows of one split share both memos, as the split shares them)."""
    _, rows = splits
    checked = 0
    by_states: dict[int, tuple] = {}
    for e, xs in rows:
        memo, offsets = by_states.setdefault(id(xs), ({}, {q: ex.ZERO for q in xs}))
        lin = compiler._linear_in(e, xs, memo, offsets)
        if lin is None:
            continue
        expected = ex.substitute([e], {q: ex.ZERO for q in xs})[0]
        assert offsets.get(e, e) is expected
        checked += expected is not e
    assert checked > 30


def test_composing_in_one_memo_is_one_substitution_per_block(splits):
    calls, _ = splits
    for blocks, *_, names, _rel, _hoist in calls:
        composed, opaque = compiler._compose(blocks, names)
        expected, shut = {}, set()
        for b in blocks:
            if not isinstance(b, Explicit):
                shut.update(b.vars)
                continue
            fs = [s for s in ex.free_symbols(b.value) if s in expected or s in shut]
            if any(s in shut for s in fs):
                shut.add(b.var)
                continue
            value = ex.subs(b.value, {s: expected[s] for s in fs}) if fs else b.value
            free = ex.free_symbols(value)
            if len(free) > compiler._COMPOSE_LIMIT and sum(
                    1 for q in free if not names.get(q, "").startswith("p[")) > compiler._COMPOSE_LIMIT:
                shut.add(b.var)
            else:
                expected[b.var] = value
        assert opaque == shut and list(composed) == list(expected)
        assert all(composed[v] is expected[v] for v in expected)
    assert sum(len(compiler._compose(c[0], c[-3])[0]) for c in calls) > 100


def _nodes(kind: str, splits) -> list[ex.Expr]:
    calls, _ = splits
    roots = [r for blocks, *_ in calls for b in blocks if isinstance(b, Explicit) for r in (b.value,)]
    return [n for n in ex.topological(roots) if n.kind == kind]


def test_a_number_times_a_power_or_a_rebuilt_product_is_the_general_product(splits, monkeypatch):
    y, z = ex.sym("y"), ex.sym("z")
    # merged exponents: (y^2)^0.5 * (y^2)^1.5 * y has the factors y^4 and y, which the product rebuilds as y^5
    odd = ex.mul(ex.power(ex.power(y, 2.0), 0.5), ex.power(ex.power(y, 2.0), 1.5), y)
    assert odd.kind == "mul" and not ex.scalable(odd)
    nested = ex.mul(ex.power(ex.mul(y, z), 2.0), ex.power(ex.mul(y, z), -1.0), ex.sin(y))  # y*z as a factor
    assert nested.kind == "mul" and not ex.scalable(nested)
    cases = _nodes("pow", splits)[:400] + _nodes("mul", splits)[:400] + [odd, nested]
    numbers = (-1.0, 2.5, 1.0, 0.0, -0.0, math.inf, 1e-300)
    fast = [ex.mul(c, x) for x in cases for c in numbers]
    rebuilt = sum(ex.scalable(x) for x in cases)
    monkeypatch.setattr(ex, "_SCALABLE", _OLD_SCALABLE)
    monkeypatch.setattr(ex, "scalable", lambda x: False)
    general = [ex.mul(c, x) for x in cases for c in numbers]
    assert all(f is g for f, g in zip(fast, general))
    assert ex.mul(3.0, odd) is ex.mul(3.0, ex.power(y, 5.0))
    assert 400 < rebuilt < len(cases)


def test_a_product_of_two_terms_is_the_general_product(splits, monkeypatch):
    m, k = ex.sym("m"), ex.sym("k")
    terms = [m, k, ex.power(m, -1.0), ex.power(m, 2.0), ex.mul(2.0, m), ex.mul(-3.0, ex.power(m, -1.0)),
             ex.mul(-1.0, k), ex.power(m, 0.5), ex.add(m, k), ex.add(1.0, ex.mul(2.0, k)), ex.mul(m, k),
             ex.mul(-2.0, m, k), ex.sin(m), ex.const(0.0), ex.const(2.0), ex.mul(math.inf, k)]
    terms += _nodes("pow", splits)[:30] + _nodes("sym", splits)[:30] + _nodes("add", splits)[:40] + _nodes("mul", splits)[:20]
    pairs = [(a, b) for a in terms for b in terms]
    fast = [ex.mul(a, b) for a, b in pairs]
    direct = sum(ex._mul2(a, b) is not None for a, b in pairs)
    monkeypatch.setattr(ex, "_mul2", lambda a, b: None)
    general = [ex.mul(a, b) for a, b in pairs]
    same = [f is g or (f.kind == g.kind == "add" and math.isnan(f.args[1][0][0])) for f, g in zip(fast, general)]
    assert all(same), [p for p, ok in zip(pairs, same) if not ok][:3]
    assert 5000 < direct < len(pairs)


def _reference_subs(e: ex.Expr, mapping: dict, keep_relations: bool, memo: dict) -> ex.Expr:
    if e in memo:
        return memo[e]
    if e.kind == "sym":
        out = mapping.get(e, e)
    elif ex.free_symbols(e).isdisjoint(mapping) or (keep_relations and e.kind == "rel"):
        out = e
    else:
        out = ex.rebuild(e, [_reference_subs(c, mapping, keep_relations, memo) for c in ex.children(e)])
    memo[e] = out
    return out


@pytest.mark.parametrize("keep_relations", [False, True])
def test_substitution_is_the_substitution_written_out(splits, keep_relations):
    calls, _ = splits
    roots = [b.value for blocks, *_ in calls for b in blocks if isinstance(b, Explicit)]
    symbols = sorted({s for r in roots for s in ex.free_symbols(r)}, key=lambda s: s.args)
    # no constants: a NaN folded from one (zero put into 1/R, times zero) is a new node each time
    mapping = {s: (ex.mul(s, ex.sym("w")) if k % 3 == 0 else ex.add(ex.mul(2.0, s), 1.0) if k % 3 == 1 else ex.sin(s))
               for k, s in enumerate(symbols[::2])}
    got = ex.substitute(roots, mapping, keep_relations=keep_relations)
    memo: dict = {}
    assert all(g is _reference_subs(r, mapping, keep_relations, memo) for g, r in zip(got, roots))
    assert sum(g is not r for g, r in zip(got, roots)) > 50


Stray = define(
    "test.Stray", "x equals a name that is nothing",
    variables=(Variable("x", "m", "a length"),),
    equations=lambda s: [s.x - ex.sym(f"nowhere.{s.x.args[0].split('.')[0]}")],
)


def test_an_unknown_name_is_reported_for_the_first_equation_naming_one():
    comps = {n: ResolvedComponent(n, Stray, {}, {}, {}) for n in ("B", "A")}
    model = ResolvedModel("stray", comps, [], [], ResolvedExperiment(t_end=1.0))
    with pytest.raises(ModelStructureError, match=r"component 'B' \(test.Stray\) equation 1: unknown symbol 'nowhere.B'"):
        flatten(model)


def test_positions_as_text_are_eight_hexadecimal_digits_each_and_read_back():
    from sra_aug.sim import runtime

    idx = [0, 1, 255, 4096, 123456789, 2**31, 2**32 - 1] + list(range(7, 7000, 7))
    text = runtime.positions_text(idx)
    assert text == "".join(f"{i:08x}" for i in idx)
    assert runtime.positions(text).tolist() == idx


def test_a_row_over_states_and_parameters_has_coefficients_and_offset_over_parameters(splits):
    """The affine split asks no coefficient's symbols of a row whose symbols are states and
    parameters alone (branch gen4): each coefficient and the state-free part are over parameters."""
    calls, _ = splits
    rows = 0
    for blocks, states, sidx, der_expr, flat, names, *_ in calls:
        params = frozenset(ex.sym(n) for n in (*flat.params, *flat.tables))
        state_set = set(states)
        composed, _opaque = compiler._compose(blocks, names)
        memo, offsets = {}, {q: ex.ZERO for q in states}
        for d in der_expr:
            r = composed.get(d)
            if r is None or not ex.free_symbols(r) <= params | state_set:
                continue
            lin = compiler._linear_in(r, state_set, memo, offsets)
            if lin is None:
                continue
            assert all(ex.free_symbols(c) <= params for c in lin.values())
            assert ex.free_symbols(offsets.get(r, r)) <= params
            rows += 1
    assert rows > 30


def test_purity_by_symbol_sets_is_the_walk(splits):
    """``codegen.Hoist.pure`` where no relation is a mode (a subset test of the node's symbols,
    branch gen4) answers as the walk over its nodes, on every node of every block."""
    from sra_aug.sim import codegen

    calls, _ = splits
    answers = set()
    for blocks, *_, names, _rel, _hoist in calls:
        fast, walked = codegen.Hoist(names, {}, 0), codegen.Hoist(names, {}, 0)
        roots = [r for b in blocks for r in codegen.block_roots(b)]
        for node in ex.topological(roots):
            assert fast.pure(node) is walked.walk(node)
            answers.add(fast.pure(node))
    assert answers == {True, False}


def test_needed_blocks_are_those_the_block_roots_reach(splits):
    """``build._needed_blocks`` (an explicit block's value read directly, branch gen4): the blocks
    whose variables the derivatives reach through every block's ``codegen.block_roots``, in BLT order."""
    from sra_aug.sim import codegen
    from sra_aug.sim.blt import Linear

    calls, _ = splits
    checked = 0
    for blocks, _states, _sidx, der_expr, *_ in calls:
        owner = {v: k for k, b in enumerate(blocks) for v in ([b.var] if isinstance(b, Explicit) else b.vars)}
        reached, todo = set(), [s for d in der_expr for s in ex.free_symbols(d) if s in owner]
        while todo:
            k = owner[todo.pop()]
            if k in reached:
                continue
            reached.add(k)
            todo += [s for r in codegen.block_roots(blocks[k]) for s in ex.free_symbols(r) if s in owner]
        if any(isinstance(blocks[k], Linear) and blocks[k].solution is not None for k in reached):
            continue  # those yield only the unknowns needed: not the whole block
        needed = compiler._needed_blocks(blocks, der_expr)
        assert needed == [blocks[k] for k in sorted(reached)]
        checked += 1
    assert checked >= 4
