"""Functions of the parameters alone, their entries of one shape computed together on arrays.

A model of many like components (a chain of N masses) gives functions of the parameters
(``affine``'s coefficients, ``hoisted``'s slots, ``initial``'s start values) with thousands of
entries of a few shapes, ``(-((p[1] + p[6])*_t1))`` for each mass: written out one at a time
they were most of the source to generate and to compile (the 2,000-mass chain's ``affine``,
16,000 entries, 0.36 s to generate and 0.37 s to compile). Here every entry of a shape is
computed at once by the code the general emitter writes for one of them, each parameter read
as a gathered array (``p[a:b:s]`` where the indices step evenly). A small function, or one with
no shape of :data:`MIN_ENTRIES` entries or more, is written as before (:func:`source` answers None).

**Exact**: a *unit* is an entry or a subexpression the general code makes a temporary (one
referenced more than once in the function: :meth:`codegen.Emitter.count_refs` over all the
function's entries). A unit's code is the text :class:`codegen.Emitter` writes for it, its
parameters and the temporaries it reads replaced by placeholders (so the same operations in
the same order, a factor ``1/x`` read from a temporary multiplied, not divided, as in the
general code); numpy applies ``+ - * /`` elementwise with the rounding of one number, and only
sums, products, reciprocals and squares are admitted. A temporary made for a long text is
ruled out: placeholders are as long as the longest name of the general code, and a unit's
text at most :data:`_LONGEST` characters.
"""

from __future__ import annotations

from operator import itemgetter

from sra_aug import expr as ex
from sra_aug.sim import codegen, runtime

#: entries of one shape (at least) that are computed together: from two, a shape's code costs
#: less to compile than theirs, and to run (a numpy operation on an array of n numbers costs
#: little more than on one)
MIN_ENTRIES = 2
#: entries of a function (at least) for shapes: a smaller one keeps its code on floats
#: (:mod:`sra_aug.sim.scalar`: the augmented vehicle's ``hoisted``, 812 entries, 0.5 ms on floats,
#: 1 ms by shape on numpy) and costs little to compile
MIN_FUNCTION = 1000
#: nodes of one unit's code (a larger one is not a shape)
_MAX_NODES = 48
#: a unit's text with placeholders at most this long: the general code inlines all of it
_LONGEST = codegen._INLINE_LIMIT - 10
_POWERS = (-1.0, 2.0)
#: positions written as a list of numbers (more: a string, :func:`runtime.positions`)
_LISTED = 16


_first = itemgetter(0)  # a sum's pair's coefficient


class _NotAShape(Exception):
    """A node whose code is not computed by shape (an operation not admitted, a large one)."""


class _Units:
    """The shapes of a function's entries and of the temporaries their code reads."""

    def __init__(self, refs: dict, params: dict) -> None:
        self.refs = refs
        self.keys: dict[tuple, int] = {}  # shape -> its id (a shape's parts have smaller ids)
        self.members: list[list[ex.Expr]] = []  # per shape: its units
        self.leaves: list[list[list[int]]] = []  # per shape and unit: parameter index or unit position per leaf
        self.first_leaves: list[list[ex.Expr]] = []  # per shape: the leaf nodes of its first unit
        self.unit: dict[ex.Expr, tuple[int, int] | None] = {}  # unit -> (shape, position), None: not a shape
        self.max_index = 0
        self._params = params  # :func:`parameter_index` of names

    def parts(self, sid: int) -> list[int]:
        """The shapes of the temporaries that shape ``sid``'s code reads."""
        return [self.unit[n][0] for n in self.first_leaves[sid] if n.kind != "sym"]

    def add(self, root: ex.Expr) -> None:
        """Find the shape of ``root`` and of every temporary its code reads (children first)."""
        if root in self.unit:
            return
        pending: list[ex.Expr] = []
        found = self._inline(root, pending)
        if not pending:  # most roots: every temporary they read has its shape
            self.unit[root] = found and self._place(root, *found)
            return
        stack = [root, *pending]
        while stack:
            u = stack[-1]
            if u in self.unit:
                stack.pop()
                continue
            pending: list[ex.Expr] = []
            found = self._inline(u, pending)
            if pending:
                stack.extend(pending)
                continue
            stack.pop()
            self.unit[u] = found and self._place(u, *found)

    def _place(self, u: ex.Expr, key: tuple, leaves: list, nodes: list) -> tuple[int, int]:
        sid = self.keys.get(key)
        if sid is None:
            sid = self.keys[key] = len(self.members)
            self.members.append([])
            self.leaves.append([])
            self.first_leaves.append(nodes)
        self.members[sid].append(u)
        self.leaves[sid].append(leaves)
        return sid, len(self.members[sid]) - 1

    def _inline(self, u: ex.Expr, pending: list):
        """(shape key, leaf values, leaf nodes) of unit u's code, None where it is not a shape;
        temporaries met that have no shape yet go to ``pending``."""
        refs, unit, params = self.refs, self.unit, self._params
        if u.kind == "const":  # the keys walk gives, without the walk (initial: parameters only)
            return u.args, [], []
        if u.kind == "sym":
            i = params.get(u, -1)
            if i < 0:
                return None
            self.max_index = max(self.max_index, i)
            return ("q", 0), [i], [u]
        slots: dict[ex.Expr, int] = {}  # leaf node -> its position in leaves
        leaves: list[int] = []
        nodes: list[ex.Expr] = []
        size = highest = 0  # the nodes walked; the largest index of a parameter read

        def walk(n: ex.Expr, top: bool):
            """The key of a node that is not a leaf; its leaves' keys are made here (every
            node counts towards the size, only one that is not a leaf is checked against it).
            Keys of distinct kinds never compare equal: a parameter's is its leaf position (an
            int), a number's its ``args`` (a float in a tuple), a temporary's ``("t", shape,
            position)``, a sum's ``("+", c0, its coefficients, *its terms' keys)``, a product's
            and a power's start with ``"*"`` and ``"^"``."""
            nonlocal size, highest
            size += 1
            if size > _MAX_NODES:
                raise _NotAShape
            if not top and refs.get(n, 0) > 1:  # a temporary of the general code
                place = unit.get(n, pending)
                if place is pending:
                    pending.append(n)
                    return None
                if place is None:
                    raise _NotAShape
                j = slots.get(n)
                if j is None:
                    j = slots[n] = len(leaves)
                    leaves.append(place[1])
                    nodes.append(n)
                return ("t", place[0], j)
            k = n.kind
            if k == "add":
                ops = n._kids
            elif k == "mul":
                ops = n.args
            elif k == "pow" and n.args[1].kind == "const" and n.args[1].args[0] in _POWERS:
                ops = n.args[:1]
            else:
                raise _NotAShape
            keys = []
            for t in ops:
                tk = t.kind
                if tk == "sym":
                    size += 1
                    j = slots.get(t)
                    if j is None:
                        i = params.get(t, -1)
                        if i < 0:
                            raise _NotAShape
                        if i > highest:
                            highest = i
                        j = slots[t] = len(leaves)
                        leaves.append(i)
                        nodes.append(t)
                    keys.append(j)  # a parameter's key: its leaf position (the others' are tuples)
                elif tk == "const":
                    size += 1
                    keys.append(t.args)
                else:
                    keys.append(walk(t, False))
            if k == "add":
                return ("+", n.args[0], tuple(map(_first, n.args[1])), *keys)
            if k == "mul":
                return ("*", *keys)
            return ("^", n.args[1].args[0], keys[0])

        try:
            key = walk(u, True)
        except _NotAShape:
            return None
        if pending:
            return None
        if highest > self.max_index:
            self.max_index = highest
        return key, leaves, nodes


def parameter_index(names: dict) -> dict[ex.Expr, int]:
    """The index i of every symbol whose code is ``p[i]``."""
    return {s: int(code[2:-1]) for s, code in names.items() if code.startswith("p[") and code[2:-1].isdigit()}


def source(name: str, results: list[ex.Expr], names: dict, rels: dict, params: dict | None = None) -> str | None:
    """The source of ``name(p, tb)`` returning the values of ``results`` as an array, entries
    of a shape with :data:`MIN_ENTRIES` or more computed together; None where none has (or
    the function has fewer than :data:`MIN_FUNCTION` entries). ``params``: a dict the caller
    shares between the functions of one compile, filled with :func:`parameter_index` on first use."""
    if len(results) < MIN_FUNCTION:
        return None
    if params is None:
        params = {}
    if not params:
        params.update(parameter_index(names))
    em = codegen.Emitter(names, rels, results)  # the general code's counts of references
    units = _Units(em.refs, params)
    # the temporaries first, those met last in counting first (mostly parts before the
    # expressions that read them: fewer units walked twice), then the entries
    shared = [n for n, k in em.refs.items() if k > 1 and n.kind not in codegen._LEAVES]
    for r in reversed(shared):
        units.add(r)
    for r in dict.fromkeys(results):
        units.add(r)
    entries: dict[int, list[int]] = {}
    for i, r in enumerate(results):
        place = units.unit[r]
        if place is not None:
            entries.setdefault(place[0], []).append(i)
    # placeholders as long as the general code's longest name of a parameter or a temporary
    width = max(len(str(units.max_index)) + 1, len(str(len(em.refs))))
    texts: dict[int, str | None] = {}
    chosen = {sid for sid, pos in entries.items()
              if len(pos) >= MIN_ENTRIES and _shape_text(units, sid, width, rels, texts) is not None}
    if not chosen:
        return None
    needed: set[int] = set()
    todo = list(chosen)
    while todo:
        sid = todo.pop()
        if sid not in needed:
            needed.add(sid)
            todo += units.parts(sid)
    lines = []
    for sid in sorted(needed):
        lines.append(f"    _u{sid} = {texts[sid]}")
    general = [i for i, r in enumerate(results) if units.unit[r] is None or units.unit[r][0] not in chosen]
    for i in general:
        code = em.expr(results[i])
        lines.append(f"    _r[{i}] = {code}")
    lines = em.lines + [f"    _r = _values({len(results)}, p)"] + lines
    for sid in sorted(chosen):
        pos = entries[sid]
        src = _gather(f"_u{sid}", [units.unit[results[i]][1] for i in pos], len(units.members[sid]))
        lines.append(f"    _r[{_index(pos)}] = {src}")
    return codegen.function_source(name, "p, tb", lines, "_r")


def _shape_text(units: _Units, sid: int, width: int, rels: dict, texts: dict) -> str | None:
    """The code of shape ``sid`` computing all its units, None where it is not computed so (a
    part that is not, or a text too long to be inlined by the general code); memoised in
    ``texts`` with the shapes of its parts (parts first, without recursion)."""
    stack = [sid]
    while stack:
        s = stack[-1]
        if s in texts:
            stack.pop()
            continue
        parts = units.parts(s)
        missing = [q for q in parts if q not in texts]
        if missing:
            stack.extend(missing)
            continue
        stack.pop()
        texts[s] = None if any(texts[q] is None for q in parts) else _text(units, s, width, rels)
    return texts[sid]


def _text(units: _Units, sid: int, width: int, rels: dict) -> str | None:
    """:func:`_shape_text` of a shape whose parts have their code."""
    nodes = units.first_leaves[sid]
    rep_names, seeded, holders = {}, {}, []
    for j, n in enumerate(nodes):
        if n.kind == "sym":
            holder = rep_names[n] = f"_q{j:0{width}d}"
        else:
            holder = seeded[n] = f"_t{j:0{width}d}"  # a temporary of the general code: codegen._computed
        holders.append(holder)
    rep = units.members[sid][0]
    # no references counted: a node the code reads twice is a part (seeded), the rest inline
    em = codegen.Emitter(rep_names, rels, ())
    em.cache.update(seeded)
    text = em.expr(rep)
    if em.lines or len(text) > _LONGEST:
        return None
    for j, (n, holder) in enumerate(zip(nodes, holders)):
        values = [leaves[j] for leaves in units.leaves[sid]]
        if n.kind == "sym":
            code = _gather("p", values, None)
        else:
            part = units.unit[n][0]
            code = _gather(f"_u{part}", values, len(units.members[part]))
        text = text.replace(holder, code)
    return text


def _gather(array: str, idx: list[int], size: int | None) -> str:
    """``array`` read at the indices ``idx`` (``size``: its length, None where longer than any
    index; an array of one unit is that unit's value)."""
    if size == 1:
        return array
    if len(set(idx)) == 1:
        return f"{array}[{idx[0]}]"
    if size is not None and idx == list(range(size)):
        return array
    return f"{array}[{_index(idx)}]"


def _index(idx: list[int]) -> str:
    """An index of the positions ``idx`` on the first axis: a slice where they step evenly, a
    list where short, else :func:`runtime.positions` of their hexadecimal text (one string
    constant: a list of 2,000 numbers costs 5 ms to compile, the string nothing)."""
    if len(idx) == 1:
        return str(idx[0])
    step = idx[1] - idx[0]
    if step > 0 and all(b - a == step for a, b in zip(idx, idx[1:])):
        return f"{idx[0]}:{idx[-1] + 1}" + (f":{step}" if step != 1 else "")
    if len(idx) <= _LISTED:
        return "[" + ", ".join(map(str, idx)) + "]"
    return f"_ix({runtime.positions_text(idx)!r})"
