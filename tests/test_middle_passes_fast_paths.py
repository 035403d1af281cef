"""The middle passes' shortcuts give what their general paths give (issue 18, branch shapes5).

- ``structure._without_reduction``: a system whose highest derivatives match every equation, with
  as many variables as equations, analysed by one matching instead of the regularity check,
  Pantelides' matching and the final one; compared with the general path (the shortcut off) on
  every example, the MSL test models (five of which need index reduction: the shortcut declines
  them) and a chain.
- ``blt._own_term``'s parts made without ``combine`` (``blt._part``: pairs of one sum's own, in its
  order), and a product term's coefficient where its other factor is one symbol (the symbol);
  compared with ``combine`` and with the general path (differentiating, substituting zero) on
  every equation and unknown of the same models, and the blocks sorted both ways.
- ``stages.naming``'s check of the outputs' symbols by a subset test: its error.
"""

from __future__ import annotations

import glob
import sys
from pathlib import Path

import pytest

from sra_aug import expr as ex
from sra_aug.errors import ModelStructureError
from sra_aug.netlist.io import load
from sra_aug.netlist.resolve import resolve
from sra_aug.sim import blt, structure
from sra_aug.sim.build import analyse_model

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "benchmarks"))
from bench_chain import chain_model  # noqa: E402

MODELS = sorted(glob.glob(str(ROOT / "examples/models/*.yaml")) + glob.glob(str(ROOT / "tests/data/msl/*.yaml"))
                + glob.glob(str(ROOT / "tests/data/msl/mechanics/*.yaml")))


@pytest.fixture(scope="module")
def analyses():
    out = {Path(p).name: analyse_model(resolve(load(p)), None) for p in MODELS}
    out["chain"] = analyse_model(chain_model(40), None)
    return out


def _fields(s: structure.IndexOneSystem) -> tuple:
    return (s.equations, s.origins, s.unknowns, s.match, s.states, s.dummies, s.differentiated)


def test_a_system_without_index_reduction_is_analysed_as_the_general_path_does(analyses, monkeypatch):
    cases = [(a.aliases.equations, a.aliases.origins, a.flat.is_parameter) for a in analyses.values()]
    fast = [structure.analyse(e, o, p, repr) for e, o, p in cases]
    direct = [structure._without_reduction(list(e), list(o), *_incidence(e, p)) is not None for e, o, p in cases]
    monkeypatch.setattr(structure, "_without_reduction", lambda *args: None)
    general = [structure.analyse(e, o, p, repr) for e, o, p in cases]
    for name, f, g in zip(analyses, fast, general):
        # the very nodes (hash-consed: identity), in the same order
        assert len(f.equations) == len(g.equations) and all(x is y for x, y in zip(f.equations, g.equations)), name
        assert _fields(f) == _fields(g), name
    assert sum(direct) >= 15 and direct[-1]
    # a model needing index reduction goes the general way
    reduced = [ok for ok, g in zip(direct, general) if g.differentiated]
    assert len(reduced) >= 4 and not any(reduced)


def _incidence(equations, is_parameter) -> tuple:
    """analyse's incidence lists and highest derivatives, computed here the plain way."""
    incid, hmax = [], {}
    for e in equations:
        vs = sorted((s for s in ex.free_symbols(e) if s is not ex.TIME and not is_parameter(s)), key=lambda s: s.args)
        incid.append(vs)
        for s in vs:
            hmax[s.args[0]] = max(hmax.get(s.args[0], 0), s.args[1])
    return incid, hmax


def test_a_singular_system_keeps_its_error():
    """Fewer equations than variables: the shortcut declines and the regularity check reports."""
    x, y = ex.sym("x"), ex.sym("y")
    with pytest.raises(ModelStructureError, match="under-determined"):
        structure.analyse([ex.add(x, y)], ["eq1"], lambda s: False, repr)
    assert structure._without_reduction([ex.add(x, y)], ["eq1"], [[x, y]], {"x": 0, "y": 0}) is None


def test_a_sum_solved_for_its_own_term_builds_the_nodes_of_combine_and_of_the_general_path(analyses, monkeypatch):
    cases = []
    for a in analyses.values():
        for e in a.system.equations:
            cases += [(e, v) for v in sorted(ex.free_symbols(e), key=lambda s: s.args)]
    fast = [blt._linear(e, v) for e, v in cases]
    applies = sum(blt._own_term(e, v) is not None for e, v in cases)
    blocks = [a.blocks for a in analyses.values()]
    monkeypatch.setattr(blt, "_part", ex.combine)
    with_combine = [blt._linear(e, v) for e, v in cases]
    monkeypatch.setattr(blt, "_own_term", lambda e, v: None)
    general = [blt._linear(e, v) for e, v in cases]
    for (e, v), f, c, g in zip(cases, fast, with_combine, general):
        assert (f is None) == (c is None) == (g is None), (e, v)
        if f is not None:
            assert f[0] is c[0] is g[0] and f[1] is c[1] is g[1], (e, v)
    assert applies > 500
    # the blocks sorted with the general paths: the same blocks, each of the same nodes
    for a, before in zip(analyses.values(), blocks):
        s, states = a.system, set(a.system.states)
        is_known = lambda q, a=a: q is ex.TIME or a.flat.is_parameter(q) or q in states  # noqa: E731
        again = blt.sort_blocks(s.equations, s.origins, s.unknowns, s.match, is_known, a.flat.is_parameter)
        assert [type(b) for b in again] == [type(b) for b in before]
        for b, g in zip(before, again):
            if isinstance(b, blt.Explicit):
                assert b.var is g.var and b.value is g.value and b.origin == g.origin
            else:
                assert b.vars == g.vars


def test_a_product_term_solved_for_its_symbol_factor():
    x, m, f, k = ex.sym("x"), ex.sym("m"), ex.sym("f"), ex.sym("k")
    e = ex.add(ex.mul(m, x), f, ex.mul(-2.0, k))
    a, b = blt._own_term(e, x)
    assert a is m and b is ex.add(f, ex.mul(-2.0, k))
    e = ex.add(ex.mul(3.0, m, x), 1.5)  # the coefficient 3 and m: the one-term sum 3*m, the rest 1.5
    a, b = blt._own_term(e, x)
    assert a is ex.mul(3.0, m) and b is ex.const(1.5)
    a, b = blt._own_term(ex.add(x, ex.mul(-1.0, f)), x)  # the rest -f: a one-term sum
    assert a is ex.ONE and b is ex.mul(-1.0, f)
    assert blt._own_term(ex.add(x, ex.mul(-1.0, x, m)), x) is None  # x in two terms


def test_an_output_over_a_symbol_outside_the_system_is_reported(analyses):
    """``stages.naming`` checks the outputs' symbols by one subset test per output; the error
    names the first symbol without a name, in the set's order."""
    import dataclasses

    from sra_aug.sim import stages

    a = analyses["chain"]
    nm = stages.naming(a)
    assert all(ex.free_symbols(e) <= nm.names.keys() for e in a.output_exprs)
    bad = dataclasses.replace(a, output_exprs=[*a.output_exprs, ex.add(ex.sym("M0.s"), ex.sym("nowhere"))])
    with pytest.raises(ModelStructureError, match="cannot compute output: nowhere is not part of the solved system"):
        stages.naming(bad)
