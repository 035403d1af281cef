"""The analysis passes' fast paths build what the general construction builds (issue 18, branch
compilealias): the same nodes, and free-symbol sets in the same iteration order (set orders
decide the order of value calls in alias elimination, and with it the generated code).

- ``blt._own_term``: a sum solved for a term of its own, or for a plain factor of one product
  term (``m*a - f`` for a), without differentiating and substituting zero; compared with the
  general path on every block equation of four models.
- ``AliasTable._value``: ``k*root + offset`` built in one sum; compared with
  ``add(mul(k, root), offset)`` for every link with an offset.
- ``expr.free_symbols``: a node's set made as ``a | b`` for two children; compared with the
  documented construction (an only child's set, else the union of the children's) rebuilt here.
- ``alias._substitute``: a sum's symbols replaced in one ``combine``; compared with ``ex.subs``.
- ``expr.sorted_terms``: two terms ordered by one comparison, stable like ``sorted``; a name's
  code is its BLAKE2b digest (the hasher copied, not made anew).
- ``expr._make_add`` (branch alias5): two terms written out; compared with its definition.
"""

from __future__ import annotations

import math

import pytest

from sra_aug import expr as ex
from sra_aug.netlist.io import load
from sra_aug.netlist.resolve import resolve
from sra_aug.sim import blt
from sra_aug.sim.build import analyse_model

MODELS = ["examples/models/drivetrain_brake.yaml", "examples/models/oscillators_fig1.yaml",
          "examples/models/circuit_fig2.yaml", "examples/models/vehicle_dlc.yaml"]


@pytest.fixture(scope="module")
def analyses():
    return {p: analyse_model(resolve(load(p)), None) for p in MODELS}


def test_a_sum_solved_for_its_own_term_is_what_the_general_path_gives(analyses, monkeypatch):
    cases = []
    for a in analyses.values():
        for e in a.system.equations:
            cases += [(e, v) for v in sorted(ex.free_symbols(e), key=lambda s: s.args)]
    applies = sum(blt._own_term(e, v) is not None for e, v in cases)
    products = sum(blt._own_term(e, v) is not None and v not in dict(e.args[1]).values() for e, v in cases)
    fast = [blt._linear(e, v) for e, v in cases]
    monkeypatch.setattr(blt, "_own_term", lambda e, v: None)
    general = [blt._linear(e, v) for e, v in cases]
    for (e, v), f, g in zip(cases, fast, general):
        assert (f is None) == (g is None)
        if f is not None:
            assert f[0] is g[0] and f[1] is g[1], (e, v)
    assert applies > 100 and len(cases) > applies and products > 20


def test_own_term_applies_where_expected_and_leaves_non_finite_coefficients_alone():
    x, y, p = ex.sym("x"), ex.sym("y"), ex.sym("p")
    a, b = blt._own_term(ex.add(2.0, ex.mul(3.0, x), ex.mul(p, y)), x)
    assert a is ex.const(3.0) and b is ex.add(2.0, ex.mul(p, y))
    assert blt._own_term(ex.add(x, ex.mul(x, y)), x) is None  # x also inside another term
    assert blt._own_term(ex.add(ex.mul(math.inf, y), x), x) is None  # inf*0 is NaN
    assert blt._own_term(ex.mul(x, y), x) is None
    # x as a plain factor of a product: d/dx (2 + 3*p*x + y) = 3*p, the rest 2 + y
    a, b = blt._own_term(ex.add(2.0, ex.mul(3.0, p, x), y), x)
    assert a is ex.mul(3.0, p) and b is ex.add(2.0, y)
    assert blt._own_term(ex.add(ex.mul(p, x, ex.sin(x)), y), x) is None  # x in another factor too
    assert blt._own_term(ex.add(ex.mul(p, ex.power(x, 2.0)), y), x) is None  # not a plain factor
    # a factor inf*y (kept where exponents merged): substituting x = 0 gives inf*0 = NaN there
    half = ex.power(ex.mul(math.inf, y), 0.5)
    f = ex.mul(half, half, p)
    e = ex.add(ex.mul(f, x), ex.sym("w"))
    assert any(g.kind == "add" and not math.isfinite(g.args[1][0][0]) for g in f.args)
    assert blt._own_term(e, x) is None
    assert blt._linear(e, x)[1] is not ex.sym("w")  # the general path keeps the NaN term


def test_a_linked_value_with_an_offset_is_the_sum_of_the_scaled_root_and_the_offset(analyses):
    checked = 0
    for a in analyses.values():
        t = a.aliases.table
        for name in sorted(t.parent):
            link = t.find(name)
            if link.offset is ex.ZERO or link.root in t.bound or link.root in t.combo:
                continue
            core = ex.sym(link.root, link.shift)
            assert t.value(ex.sym(name)) is ex.add(ex.mul(link.coef, core), link.offset), name
            checked += 1
    assert checked > 10


def _reference_free(node, memo):
    """The free-symbol set as the union of the children's, in the construction documented in expr."""
    found = memo.get(node)
    if found is None:
        kids = ex.children(node)
        if not kids:
            found = frozenset((node,)) if node.kind == "sym" else frozenset()
        elif len(kids) == 1:
            found = _reference_free(kids[0], memo)
        else:
            found = frozenset().union(*[_reference_free(c, memo) for c in kids])
        memo[node] = found
    return found


def test_free_symbol_sets_iterate_in_the_order_of_the_union_of_the_children(analyses):
    memo: dict = {}
    nodes = 0
    for a in analyses.values():
        for node in ex.topological(a.flat.equations + a.system.equations):
            assert list(ex.free_symbols(node)) == list(_reference_free(node, memo))
            nodes += 1
    # names whose hashes collide in small tables: the merge order shows in the iteration order
    syms = [ex.sym(f"q{i}") for i in range(64)]
    for i in range(0, 60, 3):
        e = ex.mul(ex.add(syms[i], syms[i + 1], ex.sin(syms[i + 2])), ex.add(syms[i + 3], syms[i]))
        for node in ex.topological([e]):
            assert list(ex.free_symbols(node)) == list(_reference_free(node, memo))
    # two children sharing one set (a sum and a function of it): merged twice, the set is resized
    for k in (5, 7, 12):
        big = ex.add(*[ex.sym(f"w{k}_{i}") for i in range(k)])
        e = ex.mul(big, ex.sin(big))
        assert list(ex.free_symbols(e)) == list(_reference_free(e, memo))
    assert nodes > 1000


class _Term:
    def __init__(self, key: int) -> None:
        self.key = key


def test_two_terms_are_ordered_as_sorted_orders_them_ties_kept():
    a, b, c = _Term(5), _Term(-3), _Term(5)
    for items in ([(1.0, a), (2.0, b)], [(2.0, b), (1.0, a)], [(1.0, a), (2.0, c)], [(2.0, c), (1.0, a)],
                  [(1.0, a), (2.0, b), (3.0, c)]):
        assert ex.sorted_terms(list(items)) == tuple(sorted(items, key=lambda ct: ct[1].key))


def test_a_canonical_sum_of_a_dict_of_terms_is_its_nonzero_terms_sorted():
    """``expr._make_add`` (branch alias5: two terms written out, longer sums without a
    comprehension) against its definition: the nonzero terms (a NaN coefficient kept, either
    zero dropped) in a stable sort by key, a number where none is left, ``1.0 * t`` alone the
    term itself; every insertion order of up to four terms."""
    import itertools

    syms = [ex.sym(f"mk{k}") for k in range(4)]
    coefs = [0.0, -0.0, 1.0, -2.5, math.nan]
    checked = 0
    for n in range(5):
        for terms in itertools.permutations(syms, n):
            for cs in itertools.product(coefs, repeat=n) if n <= 2 else [coefs[2:2 + n], (0.0, 1.0, 3.0, -0.0)[:n]]:
                for c0 in (0.0, 1.5):
                    got = ex._make_add(c0, dict(zip(terms, cs)))
                    items = tuple(sorted([(c, t) for t, c in zip(terms, cs) if c != 0.0], key=lambda ct: ct[1].key))
                    if not items:
                        assert got is ex.const(c0)
                    elif c0 == 0.0 and len(items) == 1 and items[0][0] == 1.0:
                        assert got is items[0][1]
                    else:
                        assert got.kind == "add" and got.args[0] == c0 and len(got.args[1]) == len(items)
                        assert all(a[1] is b[1] and (a[0] == b[0] or math.isnan(a[0]) and math.isnan(b[0]))
                                   for a, b in zip(got.args[1], items))
                    checked += 1
    assert checked > 300


def test_a_name_code_is_the_blake2b_digest_of_the_name():
    import hashlib

    for name in ("M0.s", "car.tyre_fl.Fz", "ü", "x" * 300, ""):
        assert ex._name_code(name) == int.from_bytes(hashlib.blake2b(name.encode(), digest_size=8).digest(), "little")


def test_alias_substitution_of_a_sum_is_the_general_substitution(analyses):
    from sra_aug.sim import alias

    checked = 0
    for a in analyses.values():
        t = a.aliases.table
        for e in a.flat.equations:
            mapping = {s: t.value(s) for s in ex.free_symbols(e) if s.args[0] in t.eliminated}
            mapping = {s: v for s, v in mapping.items() if v is not s}
            if mapping:
                assert alias._substitute(e, mapping) is ex.subs(e, mapping), e
                checked += 1
    assert checked > 300
