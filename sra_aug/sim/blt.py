"""Block lower triangular ordering and the solution method of each block.

The matched equations form a dependency graph (equation i needs the unknown solved by j);
its strongly connected components in topological order are the blocks. A size-1 block linear
in its unknown is solved explicitly from its coefficient; a linear block exactly; a nonlinear
block by Newton on a few tearing variables chosen greedily (Cellier-style), with the other
unknowns computed explicitly from them.

The tearing may divide by a coefficient that is a parameter or a variable outside the loop (a
bridge fault's ``intensity*scale``, 0 while the fault is neutral but kept in place). Where it
does, the block also gets a strict tearing (``Newton.fallback``) that divides only by nonzero
numbers: more tearing variables, but residuals that are finite wherever the equations are. The
runtime solves a block by its strict tearing where the first one fails (codegen.emit_block).
"""

from __future__ import annotations

import math

from dataclasses import dataclass

from sra_aug import expr as ex


@dataclass(frozen=True)
class Explicit:
    """``var = value`` (value free of var)."""

    var: ex.Expr
    value: ex.Expr
    origin: str


@dataclass(frozen=True)
class Linear:
    """``sum_j matrix[i][j]*vars[j] + rhs0[i] = 0``, solved exactly.

    ``solution`` is set where the matrix depends on parameters only (compile.py): each unknown
    as ``-sum_j Q[i][j]*rhs0[j]`` with the entries of the inverse ``Q`` computed once per
    parameter set; otherwise the block is solved by LU at every evaluation.
    """

    vars: tuple[ex.Expr, ...]
    matrix: tuple[tuple[ex.Expr, ...], ...]
    rhs0: tuple[ex.Expr, ...]
    origins: tuple[str, ...]
    solution: tuple[ex.Expr, ...] | None = None


@dataclass(frozen=True)
class Newton:
    """Newton on ``torn``: the ``inner`` assignments, then ``residuals`` with ``jacobian`` (d res/d torn).

    ``fallback``: the same block torn strictly (inner assignments dividing by nonzero numbers
    only), where this tearing divides by anything else; None where it does not."""

    torn: tuple[ex.Expr, ...]
    inner: tuple[Explicit, ...]
    residuals: tuple[ex.Expr, ...]
    jacobian: tuple[tuple[ex.Expr, ...], ...]
    origins: tuple[str, ...]
    fallback: Newton | None = None

    @property
    def vars(self) -> tuple[ex.Expr, ...]:
        return self.torn + tuple(a.var for a in self.inner)


Block = Explicit | Linear | Newton


def strongly_connected(n: int, succ: list[list[int]]) -> list[list[int]]:
    """Tarjan's algorithm, iterative; components come out dependencies first."""
    index = [-1] * n
    low = [0] * n
    on = [False] * n
    stack: list[int] = []
    out: list[list[int]] = []
    counter = 0
    for root in range(n):
        if index[root] >= 0:
            continue
        work = [(root, 0)]
        while work:
            v, pos = work.pop()
            if pos == 0:
                index[v] = low[v] = counter
                counter += 1
                stack.append(v)
                on[v] = True
            recurse = False
            nbrs = succ[v]
            end = len(nbrs)
            while pos < end:
                w = nbrs[pos]
                pos += 1
                iw = index[w]
                if iw < 0:
                    work.append((v, pos))
                    work.append((w, 0))
                    recurse = True
                    break
                if on[w] and iw < low[v]:  # low[v] = min(low[v], index[w])
                    low[v] = iw
            if recurse:
                continue
            if low[v] == index[v]:
                comp = []
                while True:
                    w = stack.pop()
                    on[w] = False
                    comp.append(w)
                    if w == v:
                        break
                out.append(comp)
            if work:
                u = work[-1][0]
                if low[v] < low[u]:  # low[u] = min(low[u], low[v])
                    low[u] = low[v]
    return out


def sort_blocks(equations, origins, unknowns, match, is_known, is_param=None) -> list[Block]:
    """BLT-order the matched system and choose how to solve each block (``is_param``: the
    parameters, whose coefficients the tearing of a nonlinear block prefers)."""
    n = len(equations)
    solver_of = {unknowns[match[i]]: i for i in range(n)}
    succ = []
    get = solver_of.get
    for i, e in enumerate(equations):
        deps = [j for j in map(get, ex.free_symbols(e)) if j is not None and j != i]
        deps.sort()
        succ.append(deps)
    blocks: list[Block] = []
    for comp in strongly_connected(n, succ):
        if len(comp) == 1:  # most blocks: one equation
            i = comp[0]
            blocks.append(_solve_one(equations[i], unknowns[match[i]], origins[i], is_param))
            continue
        comp.sort()
        vs = [unknowns[match[i]] for i in comp]
        es = [equations[i] for i in comp]
        os_ = [origins[i] for i in comp]
        blocks.append(_solve_block(es, vs, os_, is_param))
    return blocks


def _free_outside_relations(e: ex.Expr) -> frozenset:
    """The symbols of e outside its relations: a relation is a mode, held while a block is solved
    (an ideal diode's conduction state in its own loop), so what it compares is no unknown there."""
    if not ex.contains_relation(e):
        return ex.free_symbols(e)
    out, seen, stack = set(), set(), [e]
    while stack:
        node = stack.pop()
        if node in seen or node.kind == "rel":
            continue
        seen.add(node)
        if node.kind == "sym":
            out.add(node)
        stack.extend(ex.children(node))
    return frozenset(out)


def _compared(e: ex.Expr) -> frozenset:
    """The symbols that e's relations compare (a mode's switching variables)."""
    if not ex.contains_relation(e):
        return frozenset()
    out, seen, stack = set(), set(), [e]
    while stack:
        node = stack.pop()
        if node in seen:
            continue
        seen.add(node)
        if node.kind == "rel":
            out |= ex.free_symbols(node)
        else:
            stack.extend(ex.children(node))
    return frozenset(out)


def _linear(e: ex.Expr, v: ex.Expr) -> tuple[ex.Expr, ex.Expr] | None:
    """(a, b) with e == a*v + b with the modes of e's relations held; None if nonlinear in v."""
    if v not in ex.free_symbols(e):
        return ex.ZERO, e
    direct = _own_term(e, v)
    if direct is not None:
        return direct
    a = ex.diff(e, v)
    if v in _free_outside_relations(a):
        return None
    return a, ex.substitute([e], {v: ex.ZERO}, keep_relations=True)[0]


def _own_term(e: ex.Expr, v: ex.Expr) -> tuple[ex.Expr, ex.Expr] | None:
    """:func:`_linear` of a sum in which v occurs in one term only, as the term itself or as a
    plain factor of a product (most equations after alias elimination: ``f - c*(s2 - s1)``
    solved for f, ``m*a - f1 - f2`` for a), without walking e: the derivative is v's coefficient
    (times the product of the other factors, as the product rule builds it), the rest is the
    sum without that term. The very nodes that differentiating and substituting zero build:
    those add ``c*0.0`` (a signed zero, exact) for every other term and for v's, which only a
    coefficient that is not finite would change, so such a sum goes the general way. None where
    this does not apply."""
    if e.kind != "add":
        return None
    c0, items = e.args
    found = None
    others = []
    for c, t in items:
        if not math.isfinite(c) or c == 0.0 or t.kind == "add" or t.kind == "const":
            return None  # (and a sum's own terms are never these: _part's condition)
        if v not in ex.free_symbols(t):
            others.append((c, t))
        elif found is not None:
            return None  # v in two terms
        elif t is v:
            found = (c, ex.ONE)
        else:
            if t.kind != "mul" or v not in t.args:
                return None
            rest = [f for f in t.args if f is not v]
            if any(v in ex.free_symbols(f) or not math.isfinite(_number_of(f)) for f in rest):
                return None  # v elsewhere in it, or a factor k*u whose inf/NaN k times zero is NaN
            # d(t)/dv as the product rule of ex.diff builds it: the other factors times one
            # (of a symbol alone: the symbol, as the product and sum of one term give it back)
            f = rest[0]
            found = (c, f if len(rest) == 1 and f.kind == "sym" else ex.add(ex.mul(ex.ONE, *rest)))
    if found is None:
        return None
    c, d = found
    if d is ex.ONE:
        return ex.const(c), _part(c0, others)
    return (_part(0.0, [found]) if d.kind != "add" and d.kind != "const" else ex.combine(0.0, (found,))), \
        _part(c0, others)


def _part(c0: float, items: list) -> ex.Expr:
    """``ex.combine(c0, items)`` of pairs in a sum's order, each a nonzero finite number and a
    term that is neither a number nor a sum (part of one sum's own pairs, distinct, keys in
    order): combine adds each to 0.0 (the same nonzero number), sorts them stably (already
    sorted) and makes the sum as this does."""
    if not items:
        return ex.const(c0)
    if c0 == 0.0 and len(items) == 1 and items[0][0] == 1.0:
        return items[0][1]
    return ex.intern_node("add", (0.0 if c0 == 0.0 else c0, tuple(items)))


def _number_of(f: ex.Expr) -> float:
    """The number that a product's factor ``f`` brings into it: k for a one-term sum ``k*u``
    (which a product keeps as a factor where exponents merged: ``(k*u)^0.5 * (k*u)^0.5``), else 1."""
    if f.kind == "add" and f.args[0] == 0.0 and len(f.args[1]) == 1:
        return f.args[1][0][0]
    return 1.0


def _solve_one(e: ex.Expr, v: ex.Expr, origin: str, is_param=None) -> Block:
    """The block of one equation e for its unknown v: explicit where linear in it with a
    coefficient that is not a literal zero, else Newton."""
    lc = _linear(e, v)
    if lc is not None and lc[0] is not ex.ZERO:
        return Explicit(v, _solution(*lc), origin)
    return _newton([e], [v], [origin], is_param)


def _solve_block(es, vs, os_, is_param=None) -> Block:
    """The block of several equations: linear where every equation is linear in every unknown
    with coefficients free of them, else Newton."""
    vset = frozenset(vs)
    matrix, rhs0 = [], []
    for e in es:
        row = []
        for v in vs:
            lc = _linear(e, v)
            if lc is None or (_free_outside_relations(lc[0]) & vset):
                return _newton(es, vs, os_, is_param)
            row.append(lc[0])
        matrix.append(tuple(row))
        rhs0.append(ex.substitute([e], {v: ex.ZERO for v in vs}, keep_relations=True)[0])
    return Linear(tuple(vs), tuple(matrix), tuple(rhs0), tuple(os_))


def _solvable(e: ex.Expr, v: ex.Expr, block_vars: frozenset) -> ex.Expr | None:
    """The explicit solution of e for v when e is linear in v with a coefficient free of the
    block's unknowns (modes held) and not a literal zero; else None."""
    lc = _linear(e, v)
    if lc is None or lc[0] is ex.ZERO or (_free_outside_relations(lc[0]) & block_vars):
        return None
    return _solution(lc[0], lc[1])


def _solution(a: ex.Expr, b: ex.Expr) -> ex.Expr:
    """``-b/a``, the v of ``a*v + b = 0``: what ``ex.mul(-1.0, b, ex.power(a, -1.0))`` makes, by
    shorter ways where b is a sum (most block equations are: ``f - c*(s2 - s1)`` solved for f,
    ``m*a - f1 - f2`` for a). The general product takes the numbers of its arguments into one
    coefficient, ``((1.0 * -1.0) * c) * k``, and its factors from the rest:

    - 1/a a number k, b a one-term sum ``c*t``: the factors are t's, as in ``mul(-c*k, t)``;
    - 1/a a number k, b any other sum of terms that a number scales: the product distributes
      ``-k`` over b as ``add(mul(-k, b0), *(mul(-k*c, t) ...))``, the same float products, each
      ``mul(-k*c, t)`` a one-term sum (nothing for a zero) added to 0.0 as ``combine`` adds it,
      here without making those one-term sums as nodes;
    - a a symbol, b any other sum: the factors b and ``a^-1``, as in ``mul(-1.0, mul(b, 1/a))``
      (a product of two bases, then scaled)."""
    k = ex.power(a, -1.0)
    if b.kind == "add":
        b0, items = b.args
        one_term = b0 == 0.0 and len(items) == 1
        if k.kind == "const":
            if one_term:
                (c, t), = items
                return ex.mul(-c * k.args[0], t)
            if all(ex.scalable(t) for _, t in items):
                coef = -1.0 * k.args[0]
                if coef == 0.0:
                    return ex.ZERO
                return ex.combine(coef * b0 + 0.0, [(coef * c, t) for c, t in items])
        elif a.kind == "sym" and not one_term:
            return ex.mul(-1.0, ex.mul(b, k))
    return ex.mul(-1.0, b, k)


def _newton(es, vs, os_, is_param=None) -> Newton:
    """The block torn as :func:`_tear` does it, with its strict tearing as the fallback where the
    first divides by a coefficient that is not a number (a parameter that may be 0, a variable)."""
    b, numeric = _tear(es, vs, os_, is_param)
    if numeric:
        return b
    strict, _ = _tear(es, vs, os_, is_param, strict=True)
    return Newton(b.torn, b.inner, b.residuals, b.jacobian, b.origins, strict)


def _number(coef: ex.Expr) -> bool:
    """Whether a pivot is a nonzero number (the only one no parameter value makes zero)."""
    return coef.kind == "const" and coef.args[0] != 0.0


def _tear(es, vs, os_, is_param=None, strict: bool = False) -> tuple[Newton, bool]:
    """Newton on tearing variables: equations with one open unknown are solved for it, first
    those whose coefficient is a constant or made of parameters (a loss power v*i solved for i
    divides by a voltage that is zero at the start), then any but for an unknown the equation's
    relations compare; else the unknown in most open equations is torn. ``strict``: an equation
    is solved only for an unknown whose coefficient is a nonzero number. Returns the block and
    whether every inner assignment divides by a nonzero number."""
    vset = frozenset(vs)
    remaining = list(range(len(es)))
    unassigned = set(vs)
    torn: list[ex.Expr] = []
    inner: list[Explicit] = []
    used: set[int] = set()
    numeric = True

    def steady(coef: ex.Expr) -> bool:
        if strict:
            return _number(coef)
        return is_param is None or all(is_param(s) for s in ex.free_symbols(coef))

    while unassigned:
        progress = False
        for careful in (True,) if strict else (True, False):
            for i in remaining:
                if i in used:
                    continue
                free = [v for v in ex.free_symbols(es[i]) if v in unassigned]
                if len(free) == 1:
                    lc = _linear(es[i], free[0])
                    if careful and (lc is None or not steady(lc[0])):
                        continue
                    # an unknown that the equation's own modes compare has a coefficient that
                    # vanishes in some mode (a brake's sat(w/w_eps) is flat while slipping, and all
                    # of it is zero without a normal force): tear rather than divide by it
                    if not careful and free[0] in _compared(es[i]):
                        continue
                    sol = _solvable(es[i], free[0], vset)
                    if sol is not None:
                        numeric = numeric and _number(lc[0])
                        inner.append(Explicit(free[0], sol, os_[i]))
                        unassigned.discard(free[0])
                        used.add(i)
                        progress = True
                        break
            if progress:
                break
        if progress:
            continue
        # tear the unknown that occurs in most open equations
        counts = {v: 0 for v in unassigned}
        for i in remaining:
            if i not in used:
                for v in ex.free_symbols(es[i]):
                    if v in counts:
                        counts[v] += 1
        best = max(sorted(counts, key=lambda v: ex.to_str(v)), key=lambda v: counts[v])
        torn.append(best)
        unassigned.discard(best)
    residual_idx = [i for i in remaining if i not in used]
    # residuals as functions of the tearing variables only: substitute the inner assignments
    # (not into relations: a mode is held while Newton iterates, and a relation rebuilt over the
    # substituted arguments would be a second mode for the same condition, free to disagree)
    mapping: dict[ex.Expr, ex.Expr] = {}
    for a in inner:
        mapping[a.var] = ex.substitute([a.value], mapping, keep_relations=True)[0] if mapping else a.value
    res_torn = ex.substitute([es[i] for i in residual_idx], mapping, keep_relations=True)
    jac = tuple(tuple(ex.diff(r, z) for z in torn) for r in res_torn)
    return Newton(tuple(torn), tuple(inner), tuple(es[i] for i in residual_idx), jac,
                  tuple(os_[i] for i in residual_idx)), numeric
