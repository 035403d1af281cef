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

from sra_aug import expr as ex

_SORTED = frozenset({"add", "mul"})


class Template:
    """One instance's equations as a program over their nodes (children first), replayed for
    another instance's name by :meth:`instantiate`."""

    __slots__ = ("_program", "_roots")

    def __init__(self, program: list[tuple], roots: list[int]) -> None:
        self._program = program
        self._roots = roots

    @classmethod
    def of(cls, equations: list[ex.Expr], prefix: str, local_names: frozenset[str]) -> "Template | None":
        """The template of ``equations`` built for instance ``prefix``; None where they name a
        symbol or table that is not the instance's own (then no renaming reproduces them)."""
        head = prefix + "."
        cut = len(head)

        def own(name: str) -> bool:
            return name.startswith(head) and name[cut:] in local_names

        index: dict[ex.Expr, int] = {}
        program: list[tuple] = []
        for node in ex.topological(equations):
            k = node.kind
            if k == "sym":
                name, order = node.args
                if node is ex.TIME:
                    step = ("leaf", node)
                elif own(name):
                    step = ("sym", name[cut - 1:], order)
                else:
                    return None
            elif k in ("const", "bool"):
                step = ("leaf", node)
            elif k == "add":
                step = ("add", node.args[0], tuple((c, index[t]) for c, t in node.args[1]))
            elif k in ("table", "tableslope"):
                if not own(node.args[0]):
                    return None
                step = ("table", k, node.args[0][cut - 1:], index[node.args[1]])
            else:
                step = (k, _shape(node, index))
            index[node] = len(program)
            program.append(step)
        return cls(program, [index[e] for e in equations])

    def instantiate(self, prefix: str) -> list[ex.Expr]:
        """The equations for instance ``prefix``: what its type's equation functions build."""
        node, key = ex.intern_node, _key
        out: list[ex.Expr] = []
        for step in self._program:
            op = step[0]
            if op == "sym":
                out.append(node("sym", (prefix + step[1], step[2])))
            elif op == "leaf":
                out.append(step[1])
            elif op == "add":
                out.append(node("add", (step[1], ex.sorted_terms([(c, out[i]) for c, i in step[2]]))))
            elif op == "mul":
                out.append(node("mul", tuple(sorted([out[i] for i in step[1]], key=key))))
            elif op == "table":
                out.append(node(step[1], (prefix + step[2], out[step[3]])))
            else:
                out.append(node(op, _rebuilt(step[1], out)))
        return [out[i] for i in self._roots]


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
    by its equation functions and renamed for every further instance."""

    def __init__(self) -> None:
        self._templates: dict[tuple[int, str], Template | None] = {}

    def equations(self, t, instance: str, structural) -> list[ex.Expr]:
        """``t.equations(instance, structural)``, from the template where there is one."""
        k = (id(t), repr(sorted(structural.items())))
        found = self._templates.get(k, False)
        if found is False:
            eqs = t.equations(instance, structural)
            self._templates[k] = Template.of(eqs, instance, frozenset(t.symbol_names())) if instance else None
            return eqs
        if found is None:
            return t.equations(instance, structural)
        return found.instantiate(instance)
