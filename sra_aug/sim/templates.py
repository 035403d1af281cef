"""Component equations instantiated from a per-type template instead of built per instance.

A model of many instances of a few types (a chain of masses, a ladder network) asks each
type's equation functions for the same equations again and again, only under other names.
Calling them builds every intermediate node of every sum and product; renaming the first
instance's finished equations builds only the nodes of the result. The renamed equations are
the very nodes (hash-consed) that the equation functions would have built: the renaming is
injective on names, so every canonical form of :mod:`sra_aug.expr` maps onto the canonical
form of the renamed expression, except for the order of the terms of a sum and the factors of
a product, which follow the structural keys of the new names and are sorted again here.

A template is used only where it is exactly a renaming: every symbol and table it names is the
instance's own (or ``time``). Equations naming anything else (an event action's message,
which rides as a symbol's name) are built per instance, as are those with a ``prefix`` of ``""``.
"""

from __future__ import annotations

from collections.abc import Iterable

from sra_aug import expr as ex


class Template:
    """One instance's equations as a program over their nodes, replayed for another instance's
    name by :meth:`replay`: the instance's symbols first (positions 0..), then the nodes
    that are the same for every instance (numbers, ``time``), then the others, children first.
    ``ports`` says where the replay puts the symbols of ports' variables (:meth:`positions`)."""

    __slots__ = ("_syms", "_leaves", "_steps", "_roots", "plain", "ports")

    def __init__(self, syms: list[tuple[str, int]], leaves: list[ex.Expr], steps: list[tuple],
                 roots: list[int], plain: bool) -> None:
        self._syms = syms
        self._leaves = leaves
        self._steps = steps
        self._roots = roots
        self.plain = plain  # no event action among the equations (a renaming keeps kinds and names)
        self.ports: dict[str, tuple[int, ...]] = {}

    @classmethod
    def of(cls, equations: list[ex.Expr], prefix: str, local_names: frozenset[str]) -> "Template | None":
        """The template of ``equations`` built for instance ``prefix``; None where they name a
        symbol or table that is not the instance's own (then no renaming reproduces them)."""
        head = prefix + "."
        cut = len(head)

        def own(name: str) -> bool:
            return name.startswith(head) and name[cut:] in local_names

        nodes = ex.topological(equations)
        syms, leaves, inner = [], [], []
        for node in nodes:
            k = node.kind
            if k == "sym" and node is not ex.TIME:
                if not own(node.args[0]):
                    return None
                syms.append(node)
            elif k in ("const", "bool", "sym"):
                leaves.append(node)
            elif k in ("table", "tableslope") and not own(node.args[0]):
                return None
            else:
                inner.append(node)
        index = {node: i for i, node in enumerate(syms + leaves + inner)}
        steps = [_step(node, index, cut) for node in inner]
        return cls([(s.args[0][cut - 1:], s.args[1]) for s in syms], leaves, steps, [index[e] for e in equations],
                   not any(ex.is_event_action(e) for e in equations))

    def positions(self, ports: Iterable[tuple[str, tuple[str, ...]]]) -> dict[str, tuple[int, ...]]:
        """For each (port name, local names of its variables) of ``ports`` whose variables all
        appear in the equations, where :meth:`replay` puts their symbols (of order 0)."""
        at = {name[1:]: i for i, (name, order) in enumerate(self._syms) if order == 0}
        found = {name: tuple(at.get(v) for v in variables) for name, variables in ports}
        return {name: where for name, where in found.items() if None not in where}

    def instantiate(self, prefix: str) -> list[ex.Expr]:
        """The equations for instance ``prefix``: what its type's equation functions build."""
        return self.roots(self.replay(prefix))

    def roots(self, out: list[ex.Expr]) -> list[ex.Expr]:
        """The equations among the nodes of a :meth:`replay`."""
        return [out[i] for i in self._roots]

    def replay(self, prefix: str) -> list[ex.Expr]:
        """Every node of the equations for instance ``prefix``, at its position in the program."""
        node = ex.intern_node
        out = [node("sym", (prefix + s, order)) for s, order in self._syms]
        out += self._leaves
        for step in self._steps:
            op = step[0]
            if op is _ADD2:  # sorted_terms of two terms: by one comparison
                _, c0, c1, i, c2, j = step
                a, b = out[i], out[j]
                out.append(node("add", (c0, ((c1, a), (c2, b)) if a.key <= b.key else ((c2, b), (c1, a)))))
            elif op is _ADD:
                out.append(node("add", (step[1], ex.sorted_terms([(c, out[i]) for c, i in step[2]]))))
            elif op is _MUL2:
                a, b = out[step[1]], out[step[2]]
                out.append(node("mul", (a, b) if a.key <= b.key else (b, a)))
            elif op is _MUL:
                out.append(node("mul", tuple(sorted([out[i] for i in step[1]], key=_key))))
            elif op is _TABLE:
                out.append(node(step[1], (prefix + step[2], out[step[3]])))
            else:
                out.append(node(step[1], _rebuilt(step[2], out)))
        return out


# a step's operation: a sum of two terms, of more, a product of two factors, of more, a table's
# value or slope, any other node (its kind and _shape)
_ADD2, _ADD, _MUL2, _MUL, _TABLE, _OTHER = "add2", "add", "mul2", "mul", "table", "other"


def _step(node: ex.Expr, index: dict, cut: int) -> tuple:
    """The step that makes ``node`` of another instance from the nodes at ``index``."""
    k = node.kind
    if k == "add":
        terms = node.args[1]
        if len(terms) == 2:
            (c1, t1), (c2, t2) = terms
            return (_ADD2, node.args[0], c1, index[t1], c2, index[t2])
        return (_ADD, node.args[0], tuple((c, index[t]) for c, t in terms))
    if k == "mul":
        if len(node.args) == 2:
            return (_MUL2, index[node.args[0]], index[node.args[1]])
        return (_MUL, tuple(index[f] for f in node.args))
    if k in ("table", "tableslope"):
        return (_TABLE, k, node.args[0][cut - 1:], index[node.args[1]])
    return (_OTHER, k, _shape(node, index))


def _key(e: ex.Expr) -> int:
    return e.key


def _shape(node: ex.Expr, index: dict) -> tuple:
    """A node's arguments with each child replaced by its position in the program (an int);
    everything else (a function's name, a relation's operator) kept as it is."""
    k = node.kind
    if k == "fn":
        return (node.args[0], tuple(index[c] for c in node.args[1]))
    if k == "rel":
        return (node.args[0], index[node.args[1]])
    return tuple(index[c] for c in node.args)  # mul, pow, and, or, not, if


def _rebuilt(shape: tuple, out: list) -> tuple:
    """The arguments of a node of the instance from its template's :func:`_shape`."""
    if len(shape) == 2 and isinstance(shape[0], str):
        head, rest = shape
        return (head, tuple(out[i] for i in rest)) if isinstance(rest, tuple) else (head, out[rest])
    return tuple(out[i] for i in shape)


class Instantiator:
    """The equations of each instance of a model, each (type, structural parameters) built once
    by its equation functions and renamed for every further instance. ``placed`` holds, for each
    instance renamed from a template, the nodes of its replay and the template's ``ports``: where
    the symbols of its ports' variables are (the node equations take them from there)."""

    def __init__(self) -> None:
        self._templates: dict[tuple[int, str], Template | None] = {}
        self.placed: dict[str, tuple[list[ex.Expr], dict[str, tuple[int, ...]]]] = {}

    def equations(self, t, instance: str, structural) -> tuple[list[ex.Expr], bool]:
        """``t.equations(instance, structural)``, from the template where there is one; and
        whether they are plain: residuals only (no event action), every symbol the instance's own
        (or ``time``), as are those of every instance with a template made of no event action."""
        k = (id(t), repr(sorted(structural.items())) if structural else "[]")
        found = self._templates.get(k, False)
        if found is False:
            eqs = t.equations(instance, structural)
            found = self._templates[k] = Template.of(eqs, instance, frozenset(t.symbol_names())) if instance else None
            if found is not None:
                found.ports = found.positions(_port_variables(t))
            return eqs, found is not None and found.plain
        if found is None:
            return t.equations(instance, structural), False
        out = found.replay(instance)
        self.placed[instance] = (out, found.ports)
        return found.roots(out), found.plain


def _port_variables(t) -> list[tuple[str, tuple[str, ...]]]:
    """A type's ports by name, the first of a name (as ``ComponentType.port`` finds it), with
    the local names of their variables."""
    first: dict = {}
    for p in t.ports:
        first.setdefault(p.name, p)
    return [(name, p.variables()) for name, p in first.items()]
