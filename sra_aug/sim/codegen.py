"""Python/numpy source from expressions and blocks, with common subexpressions shared.

The expression DAG is hash-consed, so a node referenced more than once within one generated
function is one object: it becomes a temporary. Every generated function reads states ``x``,
runtime parameters ``p``, tables ``tb``, the mode vector ``m`` of relations and Newton
start values ``g``; all arithmetic is numpy, so ``x`` may carry extra trailing (batch or time)
dimensions and everything broadcasts.
"""

from __future__ import annotations

from sra_aug import expr as ex
from sra_aug.sim.blt import Explicit, Linear, Newton

_FN = {
    "sin": "_np.sin", "cos": "_np.cos", "tan": "_np.tan", "exp": "_np.exp", "log": "_np.log",
    "sqrt": "_np.sqrt", "abs": "_np.abs", "tanh": "_np.tanh", "sinh": "_np.sinh", "cosh": "_np.cosh",
    "atan": "_np.arctan", "asin": "_np.arcsin", "acos": "_np.arccos", "sign": "_np.sign",
    "atan2": "_np.arctan2", "min": "_np.minimum", "max": "_np.maximum",
}
_INLINE_LIMIT = 160
_LEAVES = ("const", "sym", "bool")


def _computed(code: str) -> bool:
    """Whether code names a value computed already: a temporary or a hoisted slot."""
    return (code.startswith("_t") and code[2:].isdigit()) or (code.startswith("p[") and code[2:-1].isdigit())


def _squared(e: ex.Expr) -> bool:
    """Whether e is a square, which the code writes as a product of its base with itself."""
    return e.kind == "pow" and e.args[1].kind == "const" and e.args[1].args[0] == 2.0


def _num(v: float) -> str:
    if v != v:
        return "_nan"
    if v in (float("inf"), float("-inf")):
        return "_inf" if v > 0 else "(-_inf)"
    s = repr(float(v))
    return f"({s})" if v < 0 else s


class Emitter:
    """Writes the statements of one function body; ``names`` maps symbols to code."""

    def __init__(self, names: dict, rels: dict, roots, indent: str = "    ", parent: "Emitter | None" = None,
                 hoist: "Hoist | None" = None):
        self.names = names
        self.rels = rels
        self.indent = indent
        self.hoist = hoist if parent is None else parent.hoist
        self.lines: list[str] = [] if parent is None else parent.lines
        self.cache: dict = {} if parent is None else dict(parent.cache)
        self.refs: dict = {} if parent is None else parent.refs
        self._count = [0] if parent is None else parent._count
        self._splits: dict = {} if parent is None else parent._splits  # node -> _pure_part's answer
        if parent is None:
            self.count_refs(roots)

    def count_refs(self, roots) -> None:
        refs = self.refs
        get = refs.get
        seen = set()
        stack = list(roots)
        for r in roots:
            refs[r] = get(r, 0) + 1
        while stack:
            node = stack.pop()
            if node in seen:
                continue
            seen.add(node)
            for c in node._kids:
                refs[c] = get(c, 0) + 1
                if c._kids and c not in seen:  # a node without operands adds no counts
                    stack.append(c)
            if node.kind == "pow" and _squared(node):
                # written b*b (_node): its base is read twice, so a compound base is a temporary
                refs[node.args[0]] += 1

    def line(self, text: str) -> None:
        self.lines.append(self.indent + text)

    def temp(self) -> str:
        self._count[0] += 1
        return f"_t{self._count[0]}"

    def expr(self, root: ex.Expr) -> str:
        """Code for root; emits temporaries for shared or long subexpressions first."""
        cache = self.cache
        if root in cache:
            return cache[root]
        hoist, refs = self.hoist, self.refs
        stack = [(root, False)]
        while stack:
            node, ready = stack.pop()
            if node in cache:
                continue
            if node.kind in _LEAVES:  # its code at once: never a temporary, nor a slot
                cache[node] = self._node(node)
                continue
            if not ready:
                if hoist is not None and hoist.pure(node):
                    cache[node] = hoist.slot(node)
                    continue
                split = self._pure_part(node)
                stack.append((node, (split,)))  # ready, with its split (computed once)
                for c in self._operands(node, split):
                    if c not in cache:
                        stack.append((c, False))
                continue
            split = ready[0]
            code = self._node(node) if split is None else self._grouped(node, split)
            if refs.get(node, 0) > 1 or len(code) > _INLINE_LIMIT:
                name = self.temp()
                self.line(f"{name} = {code}")
                code = name
            cache[node] = code
        return cache[root]

    def _pure_part(self, e: ex.Expr):
        """(the parameter-only part of a sum or product that is not, as one node; the other
        operands) where the part costs an operation (else None): it becomes one slot."""
        if self.hoist is None or e.kind not in ("add", "mul"):
            return None
        found = self._splits.get(e, False)
        if found is False:
            found = self._splits[e] = self._split(e)
        return found

    def _split(self, e: ex.Expr):
        """What :meth:`_pure_part` answers for e, computed (once per node and function)."""
        pure = self.hoist.pure
        flags = [pure(c) for c in e._kids]  # per factor, or per term of a sum
        if True not in flags:  # no operand pure (most nodes): no part, as below
            return None
        if e.kind == "mul":
            fixed = [f for f, is_pure in zip(e.args, flags) if is_pure]
            return (ex.mul(*fixed), [f for f, is_pure in zip(e.args, flags) if not is_pure]) if len(fixed) >= 2 else None
        c0, items = e.args
        fixed = [ct for ct, is_pure in zip(items, flags) if is_pure]
        if len(fixed) + (c0 != 0.0) < 2 and not (len(fixed) == 1 and fixed[0][0] != 1.0):
            return None
        # ex.add(c0, *(ex.mul(c, t) ...)) is ex.combine(c0, fixed) where each product by a number is
        # ex._scale's (a scalable term): without the one-term sums of the products
        if all(ex.scalable(t) for _, t in fixed):
            part = ex.combine(c0, fixed)
        else:
            part = ex.add(c0, *(ex.mul(c, t) for c, t in fixed))
        return part, [ct for ct, is_pure in zip(items, flags) if not is_pure]

    @staticmethod
    def _operands(e: ex.Expr, split):
        """The operands of e whose code its code reads (``split``: :meth:`_pure_part`'s answer)."""
        if split is None:
            return ex.children(e)
        return split[1] if e.kind == "mul" else [t for _, t in split[1]]

    def _grouped(self, e: ex.Expr, split) -> str:
        """Code of a sum or product with its parameter-only part (``split``) read from one slot."""
        part, rest = split
        slot = self.hoist.slot(part)
        return self._product(rest, slot) if e.kind == "mul" else self._sum(0.0, rest, slot)

    def _sum(self, c0: float, items, first: str | None = None) -> str:
        c = self.cache
        parts = [f"+ {first}"] if first is not None else []
        for coef, t in items:
            tc = c[t]
            if coef == 1.0:
                parts.append(f"+ {tc}")
            elif coef == -1.0:
                parts.append(f"- {tc}")
            elif coef < 0:
                parts.append(f"- {repr(-coef)}*{tc}")
            else:
                parts.append(f"+ {repr(coef)}*{tc}")
        if c0 != 0.0:
            parts.append(f"+ {repr(c0)}" if c0 > 0 else f"- {repr(-c0)}")
        s = " ".join(parts)
        s = s[2:] if s.startswith("+ ") else "-" + s[2:]
        return f"({s})"

    def _product(self, factors, first: str | None = None) -> str:
        c = self.cache
        num, den = ([first] if first is not None else []), []
        for f in factors:
            # a divisor unless the power is computed already (a temporary, or a hoisted slot whose
            # base was not emitted): then a factor, its base not computed twice
            if f.kind == "pow" and f.args[1].kind == "const" and f.args[1].args[0] < 0 and f.args[0] in c \
                    and not _computed(c[f]):
                n = -f.args[1].args[0]
                b = c[f.args[0]]
                den.append(b if n == 1.0 else (f"_np.sqrt({b})" if n == 0.5 else f"{b}**{repr(n)}"))
            else:
                num.append(c[f])
        s = "*".join(num) if num else "1.0"
        if den:
            s += "/" + (den[0] if len(den) == 1 else "(" + "*".join(den) + ")")
        return f"({s})"

    def _node(self, e: ex.Expr) -> str:
        k = e.kind
        c = self.cache
        if k == "const":
            return _num(e.args[0])
        if k == "sym":
            try:
                return self.names[e]
            except KeyError:
                raise KeyError(f"code generation: no value for {ex.to_str(e)}") from None
        if k == "bool":
            return "True" if e.args[0] else "False"
        if k == "add":
            return self._sum(*e.args)
        if k == "mul":
            return self._product(e.args)
        if k == "pow":
            b, n = e.args
            if n.kind == "const":
                v = n.args[0]
                if v == 0.5:
                    return f"_np.sqrt({c[b]})"
                if v == -1.0:
                    return f"(1.0/{c[b]})"
                if _squared(e):
                    return f"({c[b]}*{c[b]})"
                return f"({c[b]}**{repr(v)})"
            return f"({c[b]}**{c[n]})"
        if k == "fn":
            name, xs = e.args
            return f"{_FN[name]}({', '.join(c[x] for x in xs)})"
        if k == "rel":
            if e in self.rels:
                return f"m[{self.rels[e]}]"
            # a relation made by differentiation (of min/max) inside a Jacobian: evaluated directly
            return f"({c[e.args[1]]} {e.args[0]} 0.0)"
        if k == "and":
            return f"_np.logical_and({c[e.args[0]]}, {c[e.args[1]]})"
        if k == "or":
            return f"_np.logical_or({c[e.args[0]]}, {c[e.args[1]]})"
        if k == "not":
            return f"_np.logical_not({c[e.args[0]]})"
        if k == "if":
            return f"_where({c[e.args[0]]}, {c[e.args[1]]}, {c[e.args[2]]})"
        if k == "table":
            return f"_interp({c[e.args[1]]}, tb[{e.args[0]!r}])"
        if k == "tableslope":
            return f"_slope({c[e.args[1]]}, tb[{e.args[0]!r}])"
        raise TypeError(f"code generation: unknown node {k}")

    def assign(self, target: str, e: ex.Expr) -> None:
        self.line(f"{target} = {self.expr(e)}")


class Hoist:
    """The parameter-only subexpressions of the functions of the states, each a slot ``p[base + k]``.

    A node is *pure* when every symbol in it is a runtime value of the parameter vector (a
    parameter, a start value, an inverse of a constant linear block: a name ``p[...]``) and it
    holds no relation that is a mode: its value is fixed for the run. An emitter with a hoist
    writes the outermost pure node it meets as its slot instead of its arithmetic; the slots
    are numbered in the order met, ``nodes`` lists them for the function that computes them."""

    def __init__(self, names: dict, rels: dict, base: int) -> None:
        self.names, self.rels, self.base = names, rels, base
        self.nodes: list[ex.Expr] = []
        self._slot: dict[ex.Expr, str] = {}
        self._pure: dict[ex.Expr, bool] = {}
        self._values: frozenset | None = None  # the symbols named ``p[...]``, made on first use

    def pure(self, root: ex.Expr) -> bool:
        if not self.rels:
            # no relation is a mode: pure is "every symbol in it a runtime value", its set of
            # free symbols (made once per node) within those symbols; no walk, no memo
            values = self._values
            if values is None:
                values = self._values = frozenset([s for s, code in self.names.items() if code.startswith("p[")])
            free = root._free
            return (free if free is not None else ex.free_symbols(root)) <= values
        return self.walk(root)

    def walk(self, root: ex.Expr) -> bool:
        """:meth:`pure` by a walk over root's nodes, a mode relation in it making it not pure."""
        memo = self._pure
        found = memo.get(root)
        if found is not None:
            return found
        names, rels = self.names, self.rels
        stack = [(root, False)]
        while stack:
            node, ready = stack.pop()
            if ready:  # its operands are decided
                memo[node] = all([memo[c] for c in node._kids])
                continue
            if node in memo:
                continue
            k = node.kind
            if k == "const" or k == "bool":
                memo[node] = True
            elif k == "sym":
                memo[node] = names.get(node, "").startswith("p[")
            elif k == "rel" and node in rels:
                memo[node] = False
            else:
                stack.append((node, True))
                stack.extend([(c, False) for c in node._kids if c not in memo])
        return memo[root]

    def slot(self, node: ex.Expr) -> str:
        code = self._slot.get(node)
        if code is None:
            code = self._slot[node] = f"p[{self.base + len(self.nodes)}]"
            self.nodes.append(node)
        return code


def block_roots(b) -> list[ex.Expr]:
    if isinstance(b, Explicit):
        return [b.value]
    if isinstance(b, Linear):
        if b.solution is not None:
            return list(b.solution)
        return [x for row in b.matrix for x in row] + list(b.rhs0)
    own = [a.value for a in b.inner] + list(b.residuals) + [x for row in b.jacobian for x in row]
    return own + (block_roots(b.fallback) if b.fallback is not None else [])


def emit_block(em: Emitter, b, k: int, kf: int = -1) -> None:
    """Statements solving block b (index k among the Newton blocks for the guesses; kf the
    index of its strict tearing's guesses, where it has one)."""
    if isinstance(b, Explicit):
        em.assign(em.names[b.var], b.value)
        return
    if isinstance(b, Linear) and b.solution is not None:
        for v, value in zip(b.vars, b.solution):
            em.assign(em.names[v], value)
        return
    if isinstance(b, Linear):
        mat = "[" + ", ".join("[" + ", ".join(em.expr(x) for x in row) + "]" for row in b.matrix) + "]"
        rhs = "[" + ", ".join(em.expr(x) for x in b.rhs0) + "]"
        targets = ", ".join(em.names[v] for v in b.vars)
        em.line(f"{targets}, = _linsolve({mat}, {rhs})")
        return
    if b.fallback is None:
        _define_residuals(em, b, f"_block{k}")
        _solve_torn(em, b, f"_block{k}", k, k)
        return
    # the first tearing, and where its Newton fails (a pivot that these parameter values make
    # zero) the strict one; each branch keeps the other's start at the solution it found
    _define_residuals(em, b, f"_block{k}")
    _define_residuals(em, b.fallback, f"_block{k}s")
    em.line("try:")
    first = Emitter(em.names, em.rels, (), em.indent + "    ", parent=em)
    _solve_torn(first, b, f"_block{k}", k, k)
    first.line(f"_store(g, {kf}, [{', '.join(em.names[z] for z in b.fallback.torn)}])")
    em.line("except _BlockFailure:")
    strict = Emitter(em.names, em.rels, (), em.indent + "    ", parent=em)
    _solve_torn(strict, b.fallback, f"_block{k}s", kf, k)
    strict.line(f"_store(g, {k}, [{', '.join(em.names[z] for z in b.torn)}])")


def _define_residuals(em: Emitter, b, name: str) -> None:
    """The block's residuals and Jacobian as a local function of the tearing variables, solved by
    the runtime's damped Newton (its temporaries are local to it; the enclosing ones are read)."""
    torn = ", ".join(em.names[z] for z in b.torn)
    em.line(f"def {name}(_z):")
    inner = Emitter(em.names, em.rels, (), em.indent + "    ", parent=em)
    inner.line(f"{torn}, = _z")
    for a in b.inner:
        inner.assign(em.names[a.var], a.value)
    res = "[" + ", ".join(inner.expr(r) for r in b.residuals) + "]"
    jac = "[" + ", ".join("[" + ", ".join(inner.expr(x) for x in row) + "]" for row in b.jacobian) + "]"
    inner.line(f"return {res}, {jac}")


def _solve_torn(em: Emitter, b, name: str, kg: int, k: int) -> None:
    """Newton on the local function ``name`` from the guesses ``g[kg]`` (a failure is loop k's),
    then the block's variables from its solution."""
    torn = ", ".join(em.names[z] for z in b.torn)
    em.line(f"_z = _newton({name}, _start(g, {kg}), {k}, t)")
    em.line(f"_store(g, {kg}, _z)")
    em.line(f"{torn}, = _z")
    for a in b.inner:
        # recomputed outside the local function: its temporaries are not visible here
        em.line(f"{em.names[a.var]} = {em.expr(a.value)}")


def function_source(name: str, args: str, body_lines: list[str], result: str) -> str:
    return f"def {name}({args}):\n" + "\n".join(body_lines + [f"    return {result}"]) + "\n"
