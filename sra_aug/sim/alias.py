"""Alias elimination: remove ``a = k*der^n(b) + c`` and ``a = g(time, parameters)`` equations.

Most flattened equations are connection equations of this form. Each is removed by
substitution, exactly (numeric coefficients only), and recorded in an alias table so every
eliminated variable can still be output. Aliases compose with time derivatives: from
``J1.w = der(J1.phi)`` and ``J2.phi = J1.phi`` follows ``J2.w = der(J1.phi)``, so two rigidly
connected inertias share one state. A relation is only used where it loses no integration
constant: the eliminated variable must appear underived in the equation.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

from sra_aug import expr as ex


class Link(NamedTuple):
    """``name = coef * der^shift(root) + offset`` (offset only at order 0; parameters only)."""

    root: str
    coef: float
    shift: int
    offset: ex.Expr


_new_tuple = tuple.__new__  # _new_tuple(Link, fields) is Link(*fields) without the named tuple's __new__


@dataclass
class AliasResult:
    """Remaining equations, their origins, and how to compute every eliminated variable."""

    equations: list[ex.Expr]
    origins: list[str]
    table: "AliasTable"
    removed: list[str]


class AliasTable:
    """Union-find of variables with coefficients, derivative shifts and parameter offsets;
    a root may be bound to an expression of time and parameters."""

    def __init__(self, is_parameter) -> None:
        self.parent: dict[str, Link] = {}
        self.bound: dict[str, ex.Expr] = {}
        self.combo: dict[str, ex.Expr] = {}
        self.eliminated: set[str] = set()
        self._vcache: dict[ex.Expr, tuple[ex.Expr, tuple[str, ...]]] = {}
        self.is_parameter = is_parameter
        self._dcache: dict[tuple[str, int], ex.Expr] = {}

    def find(self, name: str) -> Link:
        """The link of name to its root, compressing the path (iteratively: chains can be long)."""
        parent = self.parent
        link = parent.get(name)
        if link is None:
            return _new_tuple(Link, (name, 1.0, 0, ex.ZERO))  # a root: Link(name, 1.0, 0, 0)
        if link.root not in parent:  # a link to a root: nothing to compress (most finds)
            return link
        path = []
        cur = name
        while cur in self.parent:
            path.append(cur)
            cur = self.parent[cur].root
        # fold from the node nearest the root outwards: each link then points at the root
        up = Link(cur, 1.0, 0, ex.ZERO)
        for n in reversed(path):
            link = self.parent[n]
            offset = ex.add(link.offset, ex.mul(link.coef, up.offset)) if link.shift == 0 else link.offset
            up = _new_tuple(Link, (cur, link.coef * up.coef, link.shift + up.shift, offset))
            self.parent[n] = up
        return up

    def _bound_derivative(self, root: str, order: int) -> ex.Expr:
        key = (root, order)
        found = self._dcache.get(key)
        if found is None:
            found = self.bound[root] if order == 0 else ex.time_derivative(
                self._bound_derivative(root, order - 1), self.is_parameter)
            self._dcache[key] = found
        return found

    def value(self, s: ex.Expr) -> ex.Expr:
        """The symbol s (a variable, possibly derived) in terms of roots, time and parameters."""
        name = s.args[0]
        if name not in self.eliminated:
            return s
        hit = self._vcache.get(s)
        if hit is not None and self.eliminated.isdisjoint(hit[1]):
            return hit[0]
        return self.fresh(s)

    def fresh(self, s: ex.Expr) -> ex.Expr:
        """:meth:`value` of an eliminated symbol whose cached value is missing or stale: computed
        and cached with the names it depends on (valid while none of them is eliminated).

        A link to a root neither bound nor combined with a coefficient other than zero is
        ``coef * der^(order+shift)(root) + offset``, made here as :meth:`_value` makes it
        (``ex.mul`` of a number and a symbol is ``_scale``'s one-term sum); its offset holds
        parameters only (never eliminated), so its one name that can be eliminated is the
        root's, cached alone."""
        name, order = s.args
        link = self.find(name)
        root, coef, shift, offset = link
        if coef != 0.0 and root not in self.combo and root not in self.bound:
            v = _linked(coef, ex.intern_node("sym", (root, order + shift)), offset, order)  # ex.sym
            if type(v) is tuple:
                v = ex.intern_node("add", v)
            self._vcache[s] = (v, (root,))
            return v
        v = self._value(s, link)
        self._vcache[s] = (v, _names(v))
        return v

    def _value(self, s: ex.Expr, link: Link) -> ex.Expr:
        """The value of s from its (compressed) link."""
        name, order = s.args
        if link.root in self.combo:
            core = self._combo_value(link.root, order + link.shift)
        elif link.root in self.bound:
            core = self._bound_derivative(link.root, order + link.shift)
        else:
            if link.root == name and order + link.shift == order:
                core = s
            else:
                core = ex.sym(link.root, order + link.shift)
        if order == 0 and link.offset is not ex.ZERO:
            if core.kind == "sym" and link.coef != 0.0:
                # ex.add(ex.mul(coef, core), offset) in one step: the same sums (0.0 + c for
                # every term, the offset's constant added to 0.0), without the one-term sum
                return ex.combine(0.0, ((link.coef, core), (1.0, link.offset)))
            return ex.add(ex.mul(link.coef, core), link.offset)
        if link.coef == 1.0 and core.kind == "sym":
            return core  # what ex.mul(1.0, symbol) gives
        return ex.mul(link.coef, core)

    def _combo_value(self, name: str, order: int) -> ex.Expr:
        e = self.combo[name]
        # value(s) is s itself for a symbol whose name is not eliminated (time, a parameter, a root)
        eliminated = self.eliminated
        mapping = {}
        for s in ex.free_symbols(e):
            if s.args[0] in eliminated:
                mapping[s] = self.value(s)
        e = _substitute(e, mapping) if mapping else e
        for _ in range(order):
            e = _time_derivative(e, self.is_parameter)
        return e

    def combine(self, name: str, e: ex.Expr) -> None:
        """``name = e`` with e a sum of other variables (exact integer-linear elimination)."""
        self.combo[name] = e
        self.eliminated.add(name)

    def attach(self, name: str, link: Link) -> None:
        self.parent[name] = link
        self.eliminated.add(name)

    def bind(self, root: str, e: ex.Expr) -> None:
        self.bound[root] = e
        self.eliminated.add(root)


def _names(v: ex.Expr) -> tuple:
    """The names of the symbols of v (as a set: a value's cache is checked with ``isdisjoint``),
    a sum's from its terms (a symbol's own, another term's from its free-symbol set) without
    making its free-symbol set; a name in several terms is listed for each."""
    if v.kind == "sym":
        return (v.args[0],)
    names = []
    for t in (v.args[1] if v.kind == "add" else ((1.0, v),)):
        t = t[1]
        if t.kind == "sym":
            names.append(t.args[0])
        else:
            for q in ex.free_symbols(t):
                names.append(q.args[0])
    return tuple(names)


def _linked(coef: float, core: ex.Expr, offset: ex.Expr, order: int):
    """The value ``coef * core + offset`` (the offset at order 0 only) of a link with a
    coefficient other than zero, as :meth:`AliasTable._value` makes it, not made a node: the
    symbol ``core`` itself, or the args ``(c0, items)`` of the sum it is; a node where the
    offset is neither a number nor a sum.

    ``ex.mul(coef, core)`` is ``_scale``'s one-term sum (or core for 1.0); with an offset the
    value is ``ex.combine(0.0, ((coef, core), (1.0, offset)))``, whose float operations are
    done here as there (each coefficient added to 0.0, the offset's scaled by 1.0): core is
    no term of the offset (parameters only), the offset's terms are in key order and none is
    zero, so the sum's are those with core placed before the first whose key is not lower
    (where a stable sort by key puts the term inserted first)."""
    if order == 0 and offset is not ex.ZERO:
        k = offset.kind
        if k == "add":
            c0, items = offset.args
            key = core.key
            out = []
            for ct, tt in items:
                if core is not None and tt.key >= key:
                    out.append((0.0 + coef, core))
                    core = None
                out.append((0.0 + 1.0 * ct, tt))
            if core is not None:
                out.append((0.0 + coef, core))
            c0 = 0.0 + 1.0 * c0
            return (0.0 if c0 == 0.0 else c0, tuple(out))
        if k == "const":
            c0 = 0.0 + 1.0 * offset.args[0]
            if c0 == 0.0 and coef == 1.0:
                return core
            return (0.0 if c0 == 0.0 else c0, ((0.0 + coef, core),))
        return ex.combine(0.0, ((coef, core), (1.0, offset)))
    if coef == 1.0:
        return core
    return (0.0, ((coef, core),))


class _Known(dict):
    """Whether a symbol is known (time or a parameter), or a term all of whose symbols are, by
    node, memoised: a node asked for again is a plain dict lookup."""

    def __init__(self, is_parameter) -> None:
        super().__init__()
        self.is_parameter = is_parameter

    def __missing__(self, s: ex.Expr) -> bool:
        if s.kind == "sym":
            found = s is _TIME or self.is_parameter(s)
        else:  # a term other than a symbol is known where all its symbols are (each memoised)
            found = True
            for q in ex.free_symbols(s):
                if not self[q]:
                    found = False
        self[s] = found
        return found


class _Preference(dict):
    """How good a variable is to keep, by name (lower is better: component variables before port
    variables, then declaration order), memoised."""

    def __init__(self, variables: dict[str, str]) -> None:
        # (dots in the name within its component, position), made at once for every variable
        super().__init__((n, (n.count(".", len(c) + 1) if c else n.count("."), i))
                         for i, (n, c) in enumerate(variables.items()))

    def __missing__(self, name: str) -> tuple:
        found = self[name] = (name.count("."), 0)  # no variable's: no component, position 0
        return found


def eliminate_aliases(equations, origins, variables: dict[str, str], is_parameter) -> AliasResult:
    """Remove alias and binding equations until none is left; returns the reduced system."""
    table = AliasTable(is_parameter)
    prefer = _Preference(variables)
    eliminated = table.eliminated
    known = _Known(is_parameter)

    def substituted(e: ex.Expr) -> ex.Expr:
        mapping = {}
        for s in ex.free_symbols(e):
            if s.args[0] in eliminated:
                v = table.value(s)
                if v is not s:
                    mapping[s] = v
        return _substitute(e, mapping) if mapping else e

    # entries: [equation, origin, how its last try failed (None: not tried), the names of its
    # symbols, the (name, order) pairs of its derived symbols]; a sum is kept as its args
    # ``(c0, items)``: substituted, it is not made a node (it is substituted again at a later
    # round or eliminated: only the sums that remain at the end are made nodes)
    pending = [_entry(e.args if e.kind == "add" else e, o, None) for e, o in zip(equations, origins)]
    removed: list[str] = []
    # pairs and bindings to a fixpoint first, then one round of three-term eliminations, repeat:
    # a ground or a fixed flange then reaches every node before sums are eliminated
    allow_combo = False
    while True:
        kept = []
        hint = None  # the derivative hints of the round's equations, made at its first try
        changed = False
        for item in pending:
            e, o, failed, names, _ = item
            stale = not eliminated.isdisjoint(names)
            if not stale and (failed is _NEVER or (failed is _SUM and not allow_combo)):
                kept.append(item)  # it would fail again: nothing it depends on has changed
                continue
            if hint is None:
                hint = _hints(pending)
            if type(e) is tuple:  # a sum's args
                if stale:
                    outcome, e = _try_sum(e[0], e[1], table, known, prefer, hint, allow_combo)
                else:
                    outcome = _try_eliminate_terms(e[0], e[1], table, known, prefer, hint, allow_combo)
            else:
                if stale:
                    e = substituted(e)
                outcome = _try_eliminate(e, table, known, prefer, hint, allow_combo)
            if outcome is _DONE:
                removed.append(o)
                changed = True
            else:
                if stale:
                    item = _entry(e, o, outcome)
                else:
                    item[2] = outcome  # the round's hints, made from the entries, read no outcome
                kept.append(item)
        pending = kept
        if changed:
            allow_combo = False
        elif not allow_combo:
            allow_combo = True
        else:
            break
    equations = [ex.intern_node("add", e) if type(e) is tuple else e for e, *_ in pending]
    return AliasResult(equations, [o for _, o, *_ in pending], table, removed)


def _hints(pending: list) -> dict[str, int]:
    """The highest derivative order of each name in the pending equations (a name absent: 0,
    every use's default)."""
    hint: dict[str, int] = {}
    for item in pending:
        for name, order in item[4]:  # order > 0
            if order > hint.get(name, 0):
                hint[name] = order
    return hint


def _entry(e, origin: str, failed) -> list:
    """A pending equation (a node, or a sum's args) with the names of its symbols and the
    (name, order) pairs of its derived ones (the derivative hints; ``()`` where there are
    none); a sum's from its terms, in one walk, without making its own free-symbol set (an
    eliminated equation never needs it); a name is listed for each term it is in."""
    names = []
    derived: tuple | list = ()
    for t in (e[1] if type(e) is tuple else ((1.0, e),)):
        t = t[1]
        for q in t._free or ex.free_symbols(t):  # a symbol's own set, any other node's (made where not yet)
            pair = q.args
            names.append(pair[0])
            if pair[1]:
                if derived:
                    derived.append(pair)
                else:
                    derived = [pair]
    return [e, origin, failed, names, derived]


#: outcomes of a try: eliminated; fails whether or not three-term sums are allowed (until a
#: symbol of the equation is eliminated, neither the derivative hints nor the preferences
#: decide success); a three-term sum tried where sums are not allowed
_DONE, _NEVER, _SUM = "done", "never", "sum"


def _substitute(e: ex.Expr, mapping: dict) -> ex.Expr:
    """``ex.subs(e, mapping)`` for symbols. ``ex.subs`` makes each node anew from its children
    substituted (``ex.rebuild``): a sum is one ``combine`` of its terms substituted (a symbol its
    value, a term without a replaced symbol itself, a product its factors substituted and
    multiplied again), so it is made that way here without the general walk."""
    if e.kind == "add":
        pairs = []
        for ct in e.args[1]:
            t = ct[1]
            if t.kind == "sym":
                pairs.append((ct[0], mapping.get(t, t)))
            elif ex.free_symbols(t).isdisjoint(mapping):
                pairs.append(ct)
            else:
                pairs.append((ct[0], _substitute_term(t, mapping)))
        return ex.combine(e.args[0], pairs)  # ex.rebuild of a sum
    return ex.subs(e, mapping)


def _substitute_term(t: ex.Expr, mapping: dict) -> ex.Expr:
    """``ex.subs(t, mapping)`` for a term of a sum other than a symbol: a product is its factors
    substituted and multiplied again (``ex.rebuild`` of a product)."""
    if t.kind == "mul":
        fs = t.args
        if len(fs) == 2:  # the commonest product, without the list
            return ex.mul(_substitute_factor(fs[0], mapping), _substitute_factor(fs[1], mapping))
        return ex.mul(*[_substitute_factor(f, mapping) for f in fs])
    return ex.subs(t, mapping)


def _substitute_factor(f: ex.Expr, mapping: dict) -> ex.Expr:
    """``ex.subs(f, mapping)`` for a factor of a product (``ex.rebuild`` of a product multiplies
    its factors substituted): a symbol, a factor without a replaced symbol, a sum of symbols
    directly."""
    k = f.kind
    if k == "sym":
        return mapping.get(f, f)
    if ex.free_symbols(f).isdisjoint(mapping):
        return f
    if k == "add":
        pairs = []
        for c, t in f.args[1]:
            if t.kind != "sym":
                return ex.subs(f, mapping)
            pairs.append((c, mapping.get(t, t)))
        return ex.combine(f.args[0], pairs)
    return ex.subs(f, mapping)


def _time_derivative(e: ex.Expr, is_parameter) -> ex.Expr:
    """``ex.time_derivative(e, is_parameter)``; a sum of symbols other than time with finite
    coefficients (a combination's value) directly: there ``ex.diff`` by each unknown symbol is
    the number of its coefficient (the others' coefficients times 0.0 add nothing to it), its
    product with the derivative symbol the one-term sum ``c*der(s)`` (or ``der(s)``), and the
    sum over the symbols in key order ``combine(0.0, [(c, der(s)), ...])``. Terms of equal keys
    go the general way (the order of the symbols would then be their set's)."""
    if e.kind == "add":
        pairs = []
        last = None
        for c, t in e.args[1]:
            if t.kind != "sym" or t is ex.TIME or not math.isfinite(c) or t.key == last:
                break
            last = t.key
            if not is_parameter(t):
                name, order = t.args
                pairs.append((c, ex.sym(name, order + 1)))
        else:
            return ex.combine(0.0, pairs)
    return ex.time_derivative(e, is_parameter)


def _try_sum(c0: float, items: tuple, table: AliasTable, known, prefer, hint, allow_combo):
    """What substitution and :func:`_try_eliminate` do with a stale sum of args ``(c0, items)``
    (most flattened equations), without making the substituted sum a node: the outcome and the
    equation as it is left (a sum's args where it is a sum, else a node).

    The substituted sum is ``ex.combine`` of the terms substituted as :func:`_substitute`
    substitutes them, with each eliminated symbol's ``table.value`` (the same values: within
    one equation the order of the calls does not change a link, see docs/decisions.md),
    accumulated as ``combine`` accumulates them. Its canonical form is ``ex._make_add``'s,
    mirrored here step by step (the nonzero terms sorted, a number where none is left, the
    term itself for ``1.0 * t`` alone); ``_make_add`` is not called because it makes the sum
    a node, which a pending equation substituted again later never needs.

    A symbol linked to a root (not bound, not combined, nothing to compress) is substituted
    from its link (:func:`_linked`), its value neither made a node nor cached: ``table.value``
    would only ``find`` a link that points at a root (which changes nothing) and cache the
    value; that entry stays valid exactly while the root is not eliminated, and while it is not
    the link is unchanged, so a later ``value`` makes the same node, and once it is, a later
    call finds and compresses at the same moment as after a stale entry."""
    eliminated = table.eliminated
    parent, combo, bound = table.parent, table.combo, table.bound
    vcache = table._vcache
    value = table.value
    fresh = table.fresh
    terms: dict = {}
    get = terms.get
    for c, t in items:  # ex.combine(c0, [(c, t substituted)])
        if t.kind == "sym":
            name, order = t.args
            if name not in eliminated:
                terms[t] = get(t, 0.0) + c
                continue
            link = parent.get(name)
            if link is not None and link[1] != 0.0 and link[0] not in parent and link[0] not in combo \
                    and link[0] not in bound:
                # a link to a root, nothing to compress: its value from the link, not cached
                v = _linked(link[1], ex.intern_node("sym", (link[0], order + link[2])), link[3], order)
                if type(v) is tuple:  # the args of the sum
                    c0 += c * v[0]
                    for cv, tv in v[1]:
                        terms[tv] = get(tv, 0.0) + c * cv
                    continue
            else:
                hit = vcache.get(t)  # table.value(t), its cache looked up here
                v = hit[0] if hit is not None and eliminated.isdisjoint(hit[1]) else fresh(t)
        else:
            mapping = {}
            for s in ex.free_symbols(t):
                if s.args[0] in eliminated:
                    mapping[s] = value(s)
            if not mapping:
                terms[t] = get(t, 0.0) + c
                continue
            v = _substitute_term(t, mapping)
        k = v.kind
        if k == "add":
            c0 += c * v.args[0]
            for cv, tv in v.args[1]:
                terms[tv] = get(tv, 0.0) + c * cv
        elif k == "const":
            c0 += c * v.args[0]
        else:
            terms[v] = get(v, 0.0) + c
    # ex._make_add(c0, terms), the sum left unmade
    if len(terms) == 1:
        (t, c), = terms.items()
        items = () if c == 0.0 else ((c, t),)
    else:
        items = []
        for t, c in terms.items():
            if c != 0.0:
                items.append((c, t))
        items = _sorted_terms(items)
    if not items:
        return _NEVER, ex.const(c0)
    if c0 == 0.0 and len(items) == 1 and items[0][0] == 1.0:
        e = items[0][1]  # a symbol, or a term of a value
        if e.kind != "sym":
            return _NEVER, e
        c0 = 0.0
    else:
        c0 = 0.0 if c0 == 0.0 else c0
        e = (c0, items)
    return _try_eliminate_terms(c0, items, table, known, prefer, hint, allow_combo), e


def _sorted_terms(items: list) -> tuple:
    """``ex.sorted_terms(items)``: three terms, the commonest substituted sum, by at most three
    key comparisons (the order a stable sort by key gives: of equal keys the earlier first)."""
    if len(items) != 3:
        return ex.sorted_terms(items)
    a, b, c = items
    ka, kb, kc = a[1].key, b[1].key, c[1].key
    if ka <= kb:
        if kb <= kc:
            return a, b, c
        return (a, c, b) if ka <= kc else (c, a, b)
    if ka <= kc:
        return b, a, c
    return (b, c, a) if kb <= kc else (c, b, a)


def _try_eliminate(e: ex.Expr, table: AliasTable, known, prefer, hint, allow_combo) -> str:
    """Eliminate a variable by e = 0 where it is an alias, a binding or (``allow_combo``) a
    three-term sum; the outcome (_DONE, _NEVER, _SUM)."""
    if e.kind == "sym":
        c0, items = 0.0, ((1.0, e),)
    elif e.kind == "add":
        c0, items = e.args
    else:
        return _NEVER
    return _try_eliminate_terms(c0, items, table, known, prefer, hint, allow_combo)


def _try_eliminate_terms(c0: float, items: tuple, table: AliasTable, known, prefer, hint, allow_combo) -> str:
    """:func:`_try_eliminate` of the sum ``c0 + sum(c * t)`` of (c, t) ``items``.

    The rest (the known terms) of a sum whose known terms are symbols is ``ex.combine(c0, rest)``:
    the node ``ex.add(c0, *(ex.mul(c, t) ...))`` makes (each product is ``t`` or the one-term
    sum ``c*t``, whose coefficient the sum adds to 0.0), also without a time term or relation;
    where only a multiple of it is kept (an offset, a combination) that multiple is made from
    the rest's terms without making the rest (:func:`_scaled_rest`, :func:`_try_combine`)."""
    unknown = []
    rest_items = []
    plain = True  # every known term a symbol
    timed = False  # time among them
    for ct in items:
        t = ct[1]
        if t.kind == "sym":
            if known[t]:
                rest_items.append(ct)
                if t is _TIME:
                    timed = True
            else:
                unknown.append(ct)
        else:
            rest_items.append(ct)
            plain = False
    n = len(unknown)
    if not n or n > 3:
        return _NEVER
    if n == 3 and not allow_combo:
        return _SUM  # before the rest is built: most tries end here
    if plain:
        rest = None  # made where needed: ex.combine(c0, rest_items), or the number c0
        if n == 1:
            rest = ex.combine(c0, rest_items) if rest_items else ex.ZERO if c0 == 0.0 else ex.const(c0)
    else:
        for _, t in rest_items:  # a symbol among them is known
            if not known[t]:
                return _NEVER
        rest = ex.add(c0, *(ex.mul(c, t) for c, t in rest_items))
    if n == 1:
        c, t = unknown[0]
        name, order = t.args
        if order != 0:
            return _NEVER
        table.bind(name, ex.mul(-1.0 / c, rest))
        return _DONE
    if timed if plain else ex.TIME in ex.free_symbols(rest) or ex.contains_relation(rest):
        # an offset is evaluated where no mode exists (the start values): parameters only
        return _NEVER
    if n == 3:
        return _DONE if _try_combine(unknown, c0, rest_items, rest, table, prefer, hint) else _NEVER
    (ca, a), (cb, b) = unknown
    (na, oa), (nb, ob) = a.args, b.args
    if oa != 0 and ob != 0:
        return _NEVER
    if oa == 0 and ob == 0:
        # keep the root of lower key (-hint, preference): the tuples' comparison, unrolled
        ha, hb = hint.get(na, 0), hint.get(nb, 0)
        if ha > hb or (ha == hb and prefer[na] < prefer[nb]):
            (ca, a), (cb, b) = (cb, b), (ca, a)
    elif oa != 0:
        (ca, a), (cb, b) = (cb, b), (ca, a)
    # a appears underived: a = -(cb/ca) * der^n(b) - rest/ca
    k = -1.0 / ca
    if rest is not None:
        offset = ex.mul(k, rest)
    elif rest_items:
        offset = _scaled_rest(k, c0, rest_items)
    elif c0 == 0.0 and k * 0.0 == 0.0:
        offset = ex.ZERO  # mul(k, 0) is 0 for a finite k
    else:
        offset = ex.mul(k, ex.ZERO if c0 == 0.0 else ex.const(c0))
    name = a.args[0]  # table.attach(name, Link(...)) without the named tuple's __new__
    table.parent[name] = _new_tuple(Link, (b.args[0], -cb / ca, b.args[1], offset))
    table.eliminated.add(name)
    return _DONE


_TIME = ex.TIME


def _scaled_rest(k: float, c0: float, rest_items: list) -> ex.Expr:
    """``ex.mul(k, ex.combine(c0, rest_items))`` for known symbols of a sum (distinct, in key
    order, no coefficient zero) without making the rest where k is neither 0 nor 1. The rest
    would be the sum of each ``0.0 + c`` in the same order (sorting keeps it) with c0 (0.0 for
    -0.0), or the symbol itself for ``1.0 * t`` alone; ``mul`` of a number and it is
    ``ex._scale``: a one-term sum of the symbol, or each coefficient and c0 times k, zeros
    dropped (the order kept), a number where none is left, a term alone where it is ``1.0 * t``."""
    if k == 0.0:
        return ex.ZERO
    if k == 1.0:
        return ex.combine(c0, rest_items)
    if c0 == 0.0 and len(rest_items) == 1 and 0.0 + rest_items[0][0] == 1.0:
        return ex.intern_node("add", (0.0, ((k, rest_items[0][1]),)))
    c0 = k * (0.0 if c0 == 0.0 else c0)
    out = []
    for c, t in rest_items:
        kc = k * (0.0 + c)
        if kc != 0.0:
            out.append((kc, t))
    if not out:
        return ex.const(c0)
    if c0 == 0.0 and len(out) == 1 and out[0][0] == 1.0:
        return out[0][1]
    return ex.intern_node("add", (0.0 if c0 == 0.0 else c0, tuple(out)))


def _try_combine(unknown, c0: float, rest_items: list, rest, table: AliasTable, prefer, hint) -> bool:
    """Eliminate one variable of ``±a ± b ± c + rest = 0`` (relative positions, 3-port nodes):
    the one of lowest derivative order in the system that appears underived here. ``rest`` is
    the node of the known terms, or None where they are symbols (``rest_items``, with ``c0``).

    The value is ``ex.add(ex.mul(-1/c, rest), *(ex.mul(-cc/c, tt) ...))``, made as one
    ``ex.combine`` where the rest is a number, a sum or a symbol (the products by +-1 are the
    rest scaled or itself and each other term or its one-term sum; the sum adds their
    coefficients to 0.0 as ``combine`` does). A rest of symbols enters that combination as its
    terms would (``combine`` adds ``kr * c`` of each term of the rest sum, ``0.0 + c``, to 0.0
    and ``kr`` times its number to c0; a symbol alone ``kr``), the rest not made."""
    (c1, _), (c2, _), (c3, _) = unknown
    if abs(c1) != 1.0 or abs(c2) != 1.0 or abs(c3) != 1.0:
        return False
    best = None  # min of (hint, the negated preference, position): the tuples, unrolled
    for i, (c, t) in enumerate(unknown):
        if t.args[1] == 0:
            p = prefer[t.args[0]]
            key = (hint.get(t.args[0], 0), -p[0], -p[1], i)
            if best is None or key < best:
                best = key
    if best is None:
        return False
    i = best[3]
    c, t = unknown[i]
    u0, u1, u2 = unknown
    (ca, ta), (cb, tb) = (u1, u2) if i == 0 else (u0, u2) if i == 1 else (u0, u1)  # the others in order
    others = [(-ca / c, ta), (-cb / c, tb)]
    kr = -1.0 / c
    if rest is None:
        if not rest_items:  # the rest ex.ZERO or ex.const(c0)
            value = ex.combine(0.0 + kr * (0.0 if c0 == 0.0 else c0), others)
        elif c0 == 0.0 and len(rest_items) == 1 and 0.0 + rest_items[0][0] == 1.0:  # the symbol
            value = ex.combine(0.0, [(kr, rest_items[0][1])] + others)
        else:
            pairs = []
            for cr, tr in rest_items:
                pairs.append((kr * (0.0 + cr), tr))
            value = ex.combine(0.0 + kr * (0.0 if c0 == 0.0 else c0), pairs + others)
    elif rest.kind in ("const", "add", "sym"):
        value = ex.combine(0.0, [(-1.0 / c, rest)] + others)
    else:
        value = ex.add(ex.mul(-1.0 / c, rest), *(ex.mul(k, tt) for k, tt in others))
    table.combine(t.args[0], value)
    return True
