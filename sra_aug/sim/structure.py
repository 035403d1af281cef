"""Structural analysis: regularity check, index reduction (Pantelides), dummy derivatives.

States count as known, their highest derivatives as unknown. A system whose highest
derivatives cannot be matched to its equations has a higher index: Pantelides' algorithm
differentiates the offending equations until a matching exists; the dummy-derivative method
(Mattsson & Söderlind) then turns some derivatives into algebraic unknowns, so the result is an
index-1 system with a perfect matching. A structurally singular system (one that no amount of
differentiation makes regular) is reported in the user's words.
"""

from __future__ import annotations

from collections import defaultdict
from dataclasses import dataclass
from operator import attrgetter

from sra_aug import expr as ex
from sra_aug.errors import ModelStructureError


@dataclass
class IndexOneSystem:
    """Equations and unknowns of an index-1 system; ``states`` are (name, order) pairs."""

    equations: list[ex.Expr]
    origins: list[str]
    unknowns: list[ex.Expr]
    match: list[int]          # match[i]: index into unknowns solved by equation i
    states: list[ex.Expr]
    dummies: list[ex.Expr]
    differentiated: int       # number of equations added by differentiation


class _Ids:
    """Graph nodes for the variables of a matching: ``~k`` for the k-th distinct one met (the
    equations are the numbers 0, 1, ...), ints hashing faster than tuples of names."""

    def __init__(self) -> None:
        self.index: dict = {}
        self.items: list = []

    def of(self, item) -> int:
        k = self.index.get(item)
        if k is None:
            k = self.index[item] = ~len(self.items)
            self.items.append(item)
        return k


def _graph(nodes, edges) -> dict:
    """A graph as adjacency dicts: ``nodes`` in order, then the ends of each edge as they come
    (the insertion orders that the matching's searches follow). Nodes are ints: equations
    ``0, 1, ...`` and variables ``~0, ~1, ...`` (:class:`_Ids`)."""
    adj: dict = {n: {} for n in nodes}
    get = adj.get
    for a, b in edges:  # what adj.setdefault(a, {})[b] = None, then for b, does, without a dict per call
        na = get(a)
        if na is None:
            na = adj[a] = {}
        na[b] = None
        nb = get(b)
        if nb is None:
            nb = adj[b] = {}
        nb[a] = None
    return adj


def _max_matching(adj, enodes) -> dict:
    """Maximum matching of the bipartite graph ``adj`` (equations ``enodes`` on one side), both ways.

    Greedy assignment, then an augmenting-path search from each unmatched equation, iterative
    and in insertion order. networkx's Hopcroft-Karp recurses once per step of an augmenting path
    (a 1,000-mass chain exceeds Python's recursion limit) and iterates sets of nodes, whose order
    for tuples of strings depends on PYTHONHASHSEED: the same model must give the same matching
    (and the same generated code) in every process.
    """
    mate = _greedy(adj, enodes)
    for e in enodes:
        if e in mate:
            continue
        # depth-first search for an alternating path ending in a free variable
        seen = set()
        stack = [(e, iter(adj[e]))]
        path: list = []
        while stack:
            node, it = stack[-1]
            step = None
            for v in it:
                if v not in seen:
                    step = v
                    break
            if step is None:
                stack.pop()
                if path:
                    path.pop()
                continue
            seen.add(step)
            path.append(step)
            owner = mate.get(step)
            if owner is None:
                for (eq, _), var in zip(stack, path):
                    mate[var] = eq
                    mate[eq] = var
                break
            stack.append((owner, iter(adj[owner])))
    return mate


def _greedy(adj, enodes) -> dict:
    """Karp–Sipser start: match a vertex with one free neighbour first (that choice is never
    wrong), else the next free equation in order. On causal chains this leaves next to nothing
    for the augmenting searches, which would otherwise each cross half the model."""
    from collections import deque

    mate: dict = {}
    deg = {n: len(adj[n]) for n in adj}
    queue = deque(n for n in adj if deg[n] == 1)

    def take(a, b) -> None:
        mate[a], mate[b] = b, a
        for x in (a, b):
            for y in adj[x]:
                if y not in mate:
                    deg[y] -= 1
                    if deg[y] == 1:
                        queue.append(y)

    def first_free(n):
        for y in adj[n]:
            if y not in mate:
                return y
        return None

    order = iter(enodes)
    while True:
        while queue:
            n = queue.popleft()
            if n in mate:
                continue
            free = first_free(n)
            if free is not None:
                take(n, free)
        e = next((e for e in order if e not in mate), None)
        if e is None:
            return mate
        free = first_free(e)
        if free is not None:
            take(e, free)


#: symbols in a fixed order (by name and derivative order): the order of a set of them follows hashes
_order = attrgetter("args")


def _is_var(s: ex.Expr, is_parameter) -> bool:
    return s is not ex.TIME and not is_parameter(s)


def analyse(equations, origins, is_parameter, describe) -> IndexOneSystem:
    """Index-reduce and match; ``describe(name)`` gives the user's words for a variable."""
    eqs = list(equations)
    origins = list(origins)
    hmax: dict[str, int] = defaultdict(int)
    incid: list[list[ex.Expr]] = []
    time = ex.TIME
    frees = [ex.free_symbols(e) for e in eqs]
    # each distinct symbol asked once (_is_var); an equation's in a set, which the sort orders
    variables = {s for s in set().union(*frees) if s is not time and not is_parameter(s)}
    for fs in frees:
        vs = sorted(fs & variables, key=_order)
        incid.append(vs)
        for s in vs:
            name, order = s.args
            if order > hmax[name]:  # the read enters a new name with 0, as max(hmax[name], order) did
                hmax[name] = order
    direct = _without_reduction(eqs, origins, incid, hmax)
    if direct is not None:  # most models: no index reduction
        return direct
    _check_regular(eqs, origins, incid, list(hmax), describe)

    parent: list[int | None] = [None] * len(eqs)
    deriv: list[int | None] = [None] * len(eqs)
    assign: dict[tuple[str, int], int] = {}

    def highest(i: int) -> list[tuple[str, int]]:
        # incid[i] is sorted by (name, order) and has no symbol twice: the pairs come sorted and distinct
        return [s.args for s in incid[i] if s.args[1] == hmax[s.args[0]]]

    # maximum matching first (fast, linear-ish); Pantelides only for what stays unmatched
    enodes = list(range(len(eqs)))
    top = _Ids()
    g = _graph(enodes, ((i, top.of(v)) for i in enodes for v in highest(i)))
    m = _max_matching(g, enodes)
    for i in enodes:
        v = m.get(i)
        if v is not None:
            assign[top.items[~v]] = i
    matched_eqs = set(assign.values())
    added = 0
    for k0 in range(len(eqs)):
        if k0 in matched_eqs:
            continue
        k = k0
        for _round in range(4 * len(eqs) + 10):
            ce: set[int] = set()
            cv: set[tuple[str, int]] = set()
            if _augment(k, highest, assign, ce, cv):
                break
            for name, order in cv:
                hmax[name] = max(hmax[name], order + 1)
            for i in sorted(ce):
                d = ex.time_derivative(eqs[i], is_parameter)
                eqs.append(d)
                origins.append(f"derivative of ({origins[i]})")
                vs = sorted((s for s in ex.free_symbols(d) if _is_var(s, is_parameter)), key=_order)
                incid.append(vs)
                for s in vs:
                    hmax[s.args[0]] = max(hmax[s.args[0]], s.args[1])
                parent.append(i)
                deriv.append(None)
                deriv[i] = len(eqs) - 1
                added += 1
            for name, order in cv:
                assign[(name, order + 1)] = deriv[assign[(name, order)]]
                del assign[(name, order)]
            k = deriv[k]
        else:
            raise ModelStructureError(f"index reduction does not terminate at: {origins[k0]}")

    dummies = _dummy_derivatives(eqs, incid, parent, deriv, hmax, is_parameter) if added else set()
    states: list[ex.Expr] = []
    unknowns: list[ex.Expr] = []
    for name in sorted(hmax, key=lambda n: n):
        top = hmax[name]
        for j in range(top):
            (unknowns if (name, j + 1) in dummies else states).append(ex.sym(name, j))
        unknowns.append(ex.sym(name, top))
    system = list(range(len(eqs)))  # original equations and all their derivatives
    uindex = {u: ~k for k, u in enumerate(unknowns)}
    g = _graph(system + list(uindex.values()),
               ((i, uindex[s]) for i in system for s in incid[i] if s in uindex))
    m = _max_matching(g, system)
    match = []
    for i in system:
        u = m.get(i)
        if u is None:
            raise ModelStructureError(
                "no consistent choice of states: the constraint " + origins[i] + " cannot be solved")
        match.append(~u)
    if len(system) != len(unknowns):
        raise ModelStructureError("index reduction left a non-square system (a bug; please report the model)")
    return IndexOneSystem([eqs[i] for i in system], [origins[i] for i in system], unknowns, match,
                          states, [ex.sym(n, o) for n, o in sorted(dummies)], added)


def _without_reduction(eqs, origins, incid, hmax) -> IndexOneSystem | None:
    """The system :func:`analyse` returns where the highest derivatives can be matched to all
    equations and there are as many variables as equations, by one matching instead of three;
    None elsewhere (the general path then runs, its errors in its order).

    Exact: such a matching makes the regularity check pass (it gives each equation a distinct
    variable, every one of them matched as there are as many), leaves no equation for
    Pantelides (a maximum matching of the highest derivatives has the size of this one), so no
    dummy derivative; the final matching's graph (the equations, the unknowns in name order,
    each equation's edges to its highest derivatives in its incidence order) is then the very
    graph built here, and the matching of one graph is one result."""
    n = len(eqs)
    if len(hmax) != n:
        return None
    states: list[ex.Expr] = []
    unknowns: list[ex.Expr] = []
    for name in sorted(hmax):  # analyse's loop without dummies: the symbols made in its order
        top = hmax[name]
        for j in range(top):
            states.append(ex.sym(name, j))
        unknowns.append(ex.sym(name, top))
    uindex = {u: ~k for k, u in enumerate(unknowns)}
    system = list(range(n))
    g = _graph(system + list(uindex.values()),
               ((i, uindex[s]) for i in system for s in incid[i] if s in uindex))
    m = _max_matching(g, system)
    if len(m) != 2 * n:  # m holds each pair both ways
        return None
    return IndexOneSystem(eqs, origins, unknowns, [~m[i] for i in system], states, [], 0)


def _augment(k, highest, assign, ce, cv) -> bool:
    """Pantelides' augmenting path search from equation k (iterative depth-first search)."""
    stack = [(k, iter(highest(k)))]
    ce.add(k)
    path: list[tuple[str, int]] = []
    while stack:
        i, it = stack[-1]
        advanced = False
        for v in it:
            if v in cv:
                continue
            cv.add(v)
            j = assign.get(v)
            if j is None:
                path.append(v)
                # flip the alternating path: each variable on it goes to the equation that reached it
                for (eq, _), var in zip(stack, path):
                    assign[var] = eq
                return True
            path.append(v)
            ce.add(j)
            stack.append((j, iter(highest(j))))
            advanced = True
            break
        if not advanced:
            stack.pop()
            if path:
                path.pop()
    return False


def _dummy_derivatives(eqs, incid, parent, deriv, hmax, is_parameter) -> set[tuple[str, int]]:
    """Mattsson–Söderlind selection, structural, preferring derivatives with constant coefficients."""
    dummies: set[tuple[str, int]] = set()
    level = [i for i in range(len(eqs)) if deriv[i] is None and parent[i] is not None]
    candidates = {(n, h) for n, h in hmax.items() if h >= 1}
    while level:
        cand_of = {}
        for i in level:
            opts = []
            for s in incid[i]:
                key = (s.args[0], s.args[1])
                if key in candidates and key[1] >= 1:
                    coef = ex.diff(eqs[i], s)
                    opts.append((0 if coef.kind == "const" else 1, key))
            cand_of[i] = [k for _, k in sorted(opts)]
        chosen = _match_small(level, cand_of)
        if chosen is None:
            raise ModelStructureError("cannot select states: the differentiated constraints "
                                      "do not determine any of their derivatives")
        dummies.update(chosen.values())
        candidates = {(n, o - 1) for n, o in chosen.values()}
        level = [parent[i] for i in level if parent[parent[i]] is not None]
        candidates = {c for c in candidates if c[1] >= 1}
    return dummies


def _match_small(eqs: list[int], cand_of: dict[int, list]) -> dict[int, tuple] | None:
    """Kuhn's matching in the given preference order (the sets here are small)."""
    owner: dict[tuple, int] = {}

    def try_eq(i, seen) -> bool:
        for v in cand_of[i]:
            if v in seen:
                continue
            seen.add(v)
            if v not in owner or try_eq(owner[v], seen):
                owner[v] = i
                return True
        return False

    for i in eqs:
        if not try_eq(i, set()):
            return None
    return {i: v for v, i in owner.items()}


def _check_regular(eqs, origins, incid, names, describe) -> None:
    """Each equation must determine a distinct variable (derivatives merged into their variable)."""
    enodes = list(range(len(eqs)))
    ids = _Ids()
    vnodes = [ids.of(n) for n in names]
    g = _graph(enodes + vnodes, ((i, ids.of(s.args[0])) for i, vs in enumerate(incid) for s in vs))
    m = _max_matching(g, enodes)
    free_e = [i for i in enodes if i not in m]
    free_v = [n for n, k in zip(names, vnodes) if k not in m]
    if not free_e and not free_v:
        return
    parts = []
    if free_e:
        # equations reachable by alternating paths from a free equation form the over-determined part
        over = _alternating(g, m, free_e)
        over_eqs = sorted(i for i in over if i >= 0)
        over_vars = sorted(ids.items[~k] for k in over if k < 0)
        lines = "\n  ".join(f"{origins[i]}: 0 = {ex.to_str(eqs[i])}" for i in over_eqs[:12])
        vs = ", ".join(describe(n) for n in over_vars[:12]) or "no unknowns"
        parts.append(f"over-determined: {len(over_eqs)} equations for {len(over_vars)} unknowns ({vs}):\n  {lines}")
    if free_v:
        under = _alternating(g, m, [ids.index[n] for n in free_v])
        under_vars = sorted(ids.items[~k] for k in under if k < 0)
        parts.append("under-determined: no equation left to determine " +
                     ", ".join(describe(n) for n in under_vars[:12]) +
                     (f" (and {len(under_vars) - 12} more)" if len(under_vars) > 12 else ""))
    raise ModelStructureError("the model is structurally singular; " + "; ".join(parts))


def _alternating(g, m, starts) -> set:
    seen = set(starts)
    todo = list(starts)
    while todo:
        node = todo.pop()
        for nb in g[node]:
            mate = m.get(nb)
            if nb not in seen:
                seen.add(nb)
                if mate is not None and mate not in seen:
                    seen.add(mate)
                    todo.append(mate)
    return seen
