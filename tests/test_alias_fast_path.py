"""Alias elimination's fast path leaves the table the general path leaves (issue 18, branch
aliasfast).

- ``alias._try_sum``: a sum substituted and decided without making the substituted sum a node,
  its rest, offsets and combinations made in one ``combine``. Against the pass without any
  shortcut (every equation substituted by ``ex.subs`` and decided with the general
  constructors, written out here) every model must leave the very same table as it is stored,
  before any later ``find``: the links to the bit (their path compression included), bindings,
  combinations, the value cache, and the same remaining equations in the same order.
- The order of ``value`` calls between two eliminations does not change a link: compression
  folds each path from its root outwards, so a link compressed early or late in that interval
  gets the same product.
- ``alias._time_derivative``: a combination's time derivative directly; compared with
  ``ex.time_derivative``.
- Branch alias3: a symbol linked to a root is substituted from its link (``alias._linked``),
  its value neither made a node nor cached (the value cache is a memo: what it holds must be
  the general path's; every variable's value afterwards is the same node); offsets and
  combinations of a rest of symbols made without the rest (``_scaled_rest``,
  ``_try_combine``); three terms sorted by key comparisons (``_sorted_terms``). Each is also
  compared with the general construction on numbers that round, vanish or are not finite.
"""

from __future__ import annotations

import itertools
import math
import sys
from pathlib import Path

import pytest

from sra_aug import expr as ex
from sra_aug.netlist.io import load
from sra_aug.netlist.resolve import resolve
from sra_aug.sim import alias
from sra_aug.sim.flatten import flatten

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "benchmarks"))
from bench_chain import chain_model  # noqa: E402

MODELS = ["examples/models/drivetrain_brake.yaml", "examples/models/vehicle_dlc.yaml",
          "examples/models/circuit_fig2.yaml", "tests/data/msl/TwoMasses.yaml",
          "tests/data/msl/CauerLowPassAnalog.yaml", "tests/data/msl/HeatingRectifier.yaml"]


def _reference_eliminate(e, table, known, prefer, hint, allow_combo):
    """The decision as the formulas state it (rest ``c0 + sum(c*t)`` as a sum of products,
    ``a = -(cb/ca)*der^n(b) - rest/ca``, a combination as a sum of products), built with the
    general constructors: what every shortcut of the pass must reproduce."""
    c0, items = (0.0, ((1.0, e),)) if e.kind == "sym" else e.args if e.kind == "add" else (None, None)
    if items is None:
        return alias._NEVER
    unknown = [ct for ct in items if ct[1].kind == "sym" and not known[ct[1]]]
    rest_items = [ct for ct in items if ct not in unknown]
    if not unknown or len(unknown) > 3:
        return alias._NEVER
    if len(unknown) == 3 and not allow_combo:
        return alias._SUM
    if not all(known[s] for _, t in rest_items for s in ex.free_symbols(t)):
        return alias._NEVER
    rest = ex.add(c0, *(ex.mul(c, t) for c, t in rest_items)) if rest_items else ex.const(c0)
    if len(unknown) == 1:
        (c, t), = unknown
        if t.args[1] != 0:
            return alias._NEVER
        table.bind(t.args[0], ex.mul(-1.0 / c, rest))
        return alias._DONE
    if ex.TIME in ex.free_symbols(rest) or ex.contains_relation(rest):
        return alias._NEVER
    key = lambda t: (-hint.get(t.args[0], 0),) + prefer[t.args[0]]  # noqa: E731
    if len(unknown) == 3:
        if any(abs(c) != 1.0 for c, _ in unknown):
            return alias._NEVER
        options = [(hint.get(t.args[0], 0), tuple(-k for k in prefer[t.args[0]]), i)
                   for i, (c, t) in enumerate(unknown) if t.args[1] == 0]
        if not options:
            return alias._NEVER
        i = min(options)[2]
        c, t = unknown[i]
        others = [ex.mul(-cc / c, tt) for j, (cc, tt) in enumerate(unknown) if j != i]
        table.combine(t.args[0], ex.add(ex.mul(-1.0 / c, rest), *others))
        return alias._DONE
    (ca, a), (cb, b) = unknown
    if a.args[1] != 0 and b.args[1] != 0:
        return alias._NEVER
    if (a.args[1] == 0 and b.args[1] == 0 and key(a) < key(b)) or a.args[1] != 0:
        (ca, a), (cb, b) = (cb, b), (ca, a)
    table.attach(a.args[0], alias.Link(b.args[0], -cb / ca, b.args[1], ex.mul(-1.0 / ca, rest)))
    return alias._DONE


def _general(m) -> None:
    """Alias elimination without any of its shortcuts: every equation substituted by
    ``ex.subs`` and decided by :func:`_reference_eliminate`, time derivatives and the value
    cache's names by the general functions."""
    m.setattr(alias, "_try_sum", _reference_sum)
    m.setattr(alias, "_try_eliminate", _reference_eliminate)
    # a sum tried as it is (not stale) is decided from its terms: the reference decides its node
    m.setattr(alias, "_try_eliminate_terms",
              lambda c0, items, *a: _reference_eliminate(ex.intern_node("add", (c0, items)), *a))
    m.setattr(alias, "_substitute", ex.subs)
    m.setattr(alias, "_time_derivative", ex.time_derivative)
    m.setattr(alias, "_names", lambda v: tuple([q.args[0] for q in ex.free_symbols(v)]))
    m.setattr(alias.AliasTable, "fresh", _reference_fresh)


def _reference_sum(c0, items, table, known, prefer, hint, allow_combo):
    """A stale sum (kept as its args) made a node, substituted by ``ex.subs`` with the value
    of each of its eliminated symbols and decided by :func:`_reference_eliminate`; left as its
    args where it is still a sum."""
    e = ex.intern_node("add", (c0, items))
    mapping = {s: table.value(s) for s in ex.free_symbols(e) if s.args[0] in table.eliminated}
    e = ex.subs(e, {s: v for s, v in mapping.items() if v is not s})
    return _reference_eliminate(e, table, known, prefer, hint, allow_combo), e.args if e.kind == "add" else e


def _reference_fresh(table, s):
    """A value-cache miss without the linked-value shortcut: the general value, the names of
    all its symbols."""
    v = table._value(s, table.find(s.args[0]))
    table._vcache[s] = (v, tuple([q.args[0] for q in ex.free_symbols(v)]))
    return v


def _state(flat):
    """Everything alias elimination leaves, as it is stored (no find, no value asked)."""
    ar = alias.eliminate_aliases(flat.equations, flat.origins, flat.variables, flat.is_parameter)
    t = ar.table
    links = [(n, l.root, l.coef.hex(), l.shift, l.offset) for n, l in t.parent.items()]
    # a cached value stays valid while none of its names is eliminated: names of time and
    # parameters (never eliminated) may be left out
    cache = {s: (v, frozenset(n for n in names if n != "time" and not flat.is_parameter(ex.sym(n))))
             for s, (v, names) in t._vcache.items()}
    return (ar.equations, ar.origins, ar.removed, links, list(t.bound.items()), list(t.combo.items()),
            cache, dict(t._dcache), set(t.eliminated)), t


def _same(a, b) -> None:
    assert len(a[0]) == len(b[0]) and all(x is y for x, y in zip(a[0], b[0]))
    assert a[1:3] == b[1:3]
    assert len(a[3]) == len(b[3])
    for la, lb in zip(a[3], b[3]):  # the same order of attachment, coefficients to the bit
        assert la[:4] == lb[:4] and la[4] is lb[4], la[0]
    for i in (4, 5):
        assert [k for k, _ in a[i]] == [k for k, _ in b[i]] and all(x is y for (_, x), (_, y) in zip(a[i], b[i]))
    # the value cache is a memo: the fast path leaves out the values it read from links to roots
    # (the later value of such a symbol is the same node, the link unchanged while its root is
    # not eliminated); what it holds is the general path's
    assert a[6].keys() <= b[6].keys()
    assert all(a[6][s][0] is b[6][s][0] and a[6][s][1] == b[6][s][1] for s in a[6])
    assert a[7].keys() == b[7].keys() and all(a[7][k] is b[7][k] for k in a[7])
    assert a[8] == b[8]


@pytest.mark.parametrize("source", MODELS + ["chain40"])
def test_the_fast_path_leaves_the_table_the_general_path_leaves(source, monkeypatch):
    model = chain_model(40) if source == "chain40" else resolve(load(source))
    flat = flatten(model)
    fast, tf = _state(flat)
    with monkeypatch.context() as m:
        _general(m)
        general, tg = _state(flat)
    _same(fast, general)
    # and a later pass's values from either table, compressing it the same way
    for name in sorted(flat.variables):
        assert tf.value(ex.sym(name)) is tg.value(ex.sym(name)), name
    assert [(n, l.coef.hex(), l.offset) for n, l in tf.parent.items()] == \
        [(n, l.coef.hex(), l.offset) for n, l in tg.parent.items()]


def test_the_fast_path_decides_most_equations_of_a_chain(monkeypatch):
    # a sum is decided from its terms (as it is, or substituted by ``_try_sum``); the general
    # ``_try_eliminate`` is left the equations that are no sums
    calls = {"terms": 0, "general": 0}
    terms, general = alias._try_eliminate_terms, alias._try_eliminate

    def counted_terms(*a):
        calls["terms"] += 1
        return terms(*a)

    def counted_general(*a):
        calls["general"] += 1
        return general(*a)

    monkeypatch.setattr(alias, "_try_eliminate_terms", counted_terms)
    monkeypatch.setattr(alias, "_try_eliminate", counted_general)
    flat = flatten(chain_model(10))
    alias.eliminate_aliases(flat.equations, flat.origins, flat.variables, flat.is_parameter)
    assert calls["general"] < 0.1 * calls["terms"] and calls["terms"] > len(flat.equations)


def _chain_table(order):
    """x0 <- x1 <- ... <- x5 with coefficients whose products round (1/3, 0.1, ...), asked for
    the values of x5, x3 and x4 in the given order, then x0 attached to a new root."""
    t = alias.AliasTable(lambda s: s.args[0].startswith("p"))
    p = ex.sym("p")
    coefs = [1 / 3, 0.1, 7 / 11, 1.3, 0.7]
    for i, k in enumerate(coefs):
        t.attach(f"x{i + 1}", alias.Link(f"x{i}", k, 0, ex.mul(k * 2.0, p)))
    for name in order:
        t.value(ex.sym(name))
    t.attach("x0", alias.Link("r", 0.3, 0, ex.mul(0.9, p)))
    t.value(ex.sym("x5"))
    return [(n, l.root, l.coef.hex(), l.offset) for n, l in sorted(t.parent.items())]


def test_the_order_of_value_calls_between_eliminations_does_not_change_a_link():
    reference = _chain_table(["x5", "x3", "x4"])
    assert _chain_table(["x4", "x3", "x5"]) == reference
    assert _chain_table(["x3", "x5", "x4"]) == reference
    # but the moment does: the same values asked for after x0's attachment fold otherwise
    t = alias.AliasTable(lambda s: s.args[0].startswith("p"))
    for i, k in enumerate([1 / 3, 0.1, 7 / 11, 1.3, 0.7]):
        t.attach(f"x{i + 1}", alias.Link(f"x{i}", k, 0, ex.mul(k * 2.0, ex.sym("p"))))
    t.attach("x0", alias.Link("r", 0.3, 0, ex.mul(0.9, ex.sym("p"))))
    t.value(ex.sym("x5"))
    assert [(n, l.root, l.coef.hex(), l.offset) for n, l in sorted(t.parent.items())] != reference


def test_a_combinations_time_derivative_is_the_general_one():
    a, b, c, p = (ex.sym(n) for n in ("a", "b", "c", "p"))
    is_parameter = lambda s: s.args[0] == "p" and s.args[1] == 0  # noqa: E731
    cases = [ex.add(a, ex.mul(-1.0, b), ex.mul(0.5, p), 2.0), ex.add(ex.mul(-1.0, a), ex.mul(1 / 3, ex.der(b))),
             ex.add(ex.mul(-1.0, a), p), ex.add(ex.mul(math.inf, a), b), ex.add(a, ex.TIME),
             ex.add(a, ex.mul(p, b)), ex.mul(2.0, c), c]
    checked = 0
    for e in cases:
        for _ in range(3):
            fast, general = alias._time_derivative(e, is_parameter), ex.time_derivative(e, is_parameter)
            # an infinite coefficient goes the general way (whose NaN coefficients make a new
            # node each time: NaN is not equal to itself)
            assert fast is general or ex.to_str(fast) == ex.to_str(general) and "nan" in ex.to_str(fast), e
            e = fast
            checked += 1
    # the combinations of a chain, derived twice
    flat = flatten(chain_model(5))
    ar = alias.eliminate_aliases(flat.equations, flat.origins, flat.variables, flat.is_parameter)
    for e in ar.table.combo.values():
        d1 = alias._time_derivative(e, flat.is_parameter)
        assert d1 is ex.time_derivative(e, flat.is_parameter)
        assert alias._time_derivative(d1, flat.is_parameter) is ex.time_derivative(d1, flat.is_parameter)
        checked += 1
    assert checked > 30


# numbers that round, vanish or are not finite, for the constructions below
NUMBERS = [0.0, -0.0, 1.0, -1.0, 0.5, -2.0, 1 / 3, 1e-300, 1e300, math.inf, -math.inf, math.nan]


def _params(n):
    return [ex.sym(f"p{i}") for i in range(n)]


def _same_node(a, b) -> bool:
    """The same node; for one with a NaN coefficient (never found again by interning: NaN is
    not equal to itself) the same kind, structural key and text."""
    return a is b or (a.kind == b.kind and a.key == b.key and ex.to_str(a) == ex.to_str(b)
                      and "nan" in ex.to_str(a))


def test_three_terms_are_sorted_as_by_a_stable_sort_on_the_keys():
    p = _params(3)
    for perm in itertools.permutations(range(3)):
        items = [(float(i + 1), p[j]) for i, j in enumerate(perm)]
        assert alias._sorted_terms(items) == ex.sorted_terms(items)
    for perm in itertools.product(range(2), repeat=3):  # equal keys: the earlier first
        items = [(float(i + 1), p[j]) for i, j in enumerate(perm)]
        assert alias._sorted_terms(items) == ex.sorted_terms(items)


def test_a_multiple_of_a_rest_of_symbols_is_the_product_of_the_made_rest():
    p = _params(3)
    rests = [[(c, p[0])] for c in NUMBERS if c != 0.0] + [[(1.0, p[0]), (0.5, p[1])],
                                                        [(-1.0, p[0]), (1e-300, p[1]), (3.0, p[2])]]
    rests = [list(ex.sorted_terms(r)) for r in rests]  # a rest is in key order, as in its sum
    for k in NUMBERS:
        for c0 in (0.0, -0.0, 1.5, math.inf):
            for rest in rests:
                got = alias._scaled_rest(k, c0, rest)
                want = ex.mul(k, ex.combine(c0, rest))
                assert _same_node(got, want), (k, c0, rest)


def test_a_linked_value_is_the_general_one():
    p, q = _params(2)
    offsets = [ex.ZERO, ex.const(2.5), ex.const(math.nan), p, ex.mul(0.5, p), ex.add(ex.mul(-0.5, p), q, 1.0),
               ex.add(ex.mul(3.0, p), ex.mul(1e-300, q)), ex.mul(p, q), ex.sym("zz"), ex.sym("a")]
    for coef in [c for c in NUMBERS if c != 0.0]:
        for offset in offsets:
            for order in (0, 1):
                got = alias._linked(coef, ex.sym("r", order), offset, order)
                got = ex.intern_node("add", got) if type(got) is tuple else got
                s = ex.sym("r", order)
                if order == 0 and offset is not ex.ZERO:
                    want = ex.combine(0.0, ((coef, s), (1.0, offset)))
                else:
                    want = ex.mul(coef, s)
                assert _same_node(got, want), (coef, offset, order)


def test_a_combination_with_a_rest_of_symbols_is_the_general_one():
    a, b, c = (ex.sym(n) for n in "abc")
    p = _params(3)
    variables = {"a": "", "b": "", "c": ""}
    for c0, rest in [(0.0, []), (2.0, []), (0.0, [(1.0, p[0])]), (0.0, [(0.5, p[0])]),
                     (1.5, [(1.0, p[0])]), (-1.0, [(0.5, p[0]), (-2.0, p[1]), (1e-300, p[2])])]:
        rest = list(ex.sorted_terms(rest))
        for signs in itertools.product((1.0, -1.0), repeat=3):
            unknown = list(zip(signs, (a, b, c)))
            tables = []
            for shortcut in (True, False):
                t = alias.AliasTable(lambda s: s.args[0].startswith("p"))
                node = None if shortcut else (ex.combine(c0, rest) if rest else ex.ZERO if c0 == 0.0
                                              else ex.const(c0))
                assert alias._try_combine(unknown, c0, rest, node, t, alias._Preference(variables), {})
                tables.append(list(t.combo.items()))
            assert tables[0][0][0] == tables[1][0][0], (c0, rest, signs)
            assert _same_node(tables[0][0][1], tables[1][0][1]), (c0, rest, signs)


@pytest.mark.parametrize("source", MODELS[:3] + ["chain40"])
def test_an_entrys_names_and_hints_are_those_of_the_free_symbols(source, monkeypatch):
    """Branch alias5: ``_entry`` walks a sum's terms (or a node) once for the names of its
    symbols and its derived (name, order) pairs; they are those of the equation's free-symbol
    set (as sets: the staleness check and the hints read them so), for every entry the pass
    makes, the stale sums kept as their args included."""
    model = chain_model(40) if source == "chain40" else resolve(load(source))
    flat = flatten(model)
    seen = []
    original = alias._entry

    def checked(e, origin, failed):
        item = original(e, origin, failed)
        seen.append(item)
        return item

    monkeypatch.setattr(alias, "_entry", checked)
    alias.eliminate_aliases(flat.equations, flat.origins, flat.variables, flat.is_parameter)
    assert len(seen) > len(flat.equations)
    for e, _, _, names, derived in seen:
        free = ex.free_symbols(ex.intern_node("add", e) if type(e) is tuple else e)
        assert set(names) == {s.args[0] for s in free}
        assert set(derived) == {s.args for s in free if s.args[1]}
