"""A model's own ``output`` variables -> the netlist's aliases and computed signals.

A top-level output of a Modelica model is connected to nothing, so no equation of the system
reads it: it is a result signal defined from others. MSL examples declare them bound
(``output SI.Torque tMotor = torque.tau``, Rotational.Examples.Friction) or defined by
equations, as arrays too (Electrical.Analog.Examples.Rectifier: ``output SI.Current iAC[3]``
with ``iAC = {Inductor1.i, Inductor2.i, Inductor3.i}`` and ``uAC[1] = Inductor1.n.v -
Inductor2.n.v``). Each scalar, or each element (named ``iAC[1]`` as a Modelica tool names it),
becomes an alias of the netlist: the component signal it names (``tMotor: torque.u``), or,
where it is an expression, a computed signal in the equation language over the netlist's signal
names (``uDC: "Capacitor1.v + Capacitor2.v"``). The model's parameters and Modelica.Constants
in such an expression are replaced by their values. Every element must be defined exactly once.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

from sra_aug.errors import InputError
from sra_aug.netlist.modelica.expressions import Unsupported, dotted, split_ref, subscripted, to_text
from sra_aug.netlist.modelica.reader import arguments, split_modifier, unsupported

if TYPE_CHECKING:
    from sra_aug.netlist.modelica.reader import ModelReader

#: The most elements one output array may have (each is a result signal).
MAX_ELEMENTS = 10_000


def _kind(node) -> str:
    return type(node).__name__


class Outputs:
    """The model's output declarations, their definitions gathered from bindings and equations."""

    def __init__(self, reader: ModelReader, syms: list) -> None:
        self.r = reader
        self.sizes: dict[str, int | None] = {}  # output -> its array size (None: a scalar)
        self.defined: dict[str, tuple[Any, Any]] = {}  # element name -> (expression, where)
        self.syms = {sym.name: sym for sym in syms}
        for sym in syms:
            self.declare(sym)

    def declare(self, sym) -> None:
        if sym.replaceable or sym.inner or sym.outer or id(sym) in self.r.pf.conditional:
            raise unsupported(f"output {sym.name!r} declared replaceable, inner/outer or conditional", self.r.pf, sym)
        self.r.unit_of(sym, self.r.scope)  # Real, Integer, Boolean or an SI type (else unsupported)
        given = [d for row in sym.dimensions for d in row
                 if d is not None and not (_kind(d) == "Primary" and d.value is None)]  # [None]: a scalar
        size = None
        if given:
            values = [getattr(d, "value", None) for d in given]
            if len(given) != 1 or not isinstance(values[0], int) or isinstance(values[0], bool) \
                    or not 1 <= values[0] <= MAX_ELEMENTS:
                raise unsupported(f"output array {sym.name!r} other than one dimension of 1 .. {MAX_ELEMENTS} "
                                  f"given as a number", self.r.pf, sym)
            size = values[0]
        self.sizes[sym.name] = size
        for arg in arguments(sym.class_modification):
            name, value, _ = split_modifier(arg, self.r.pf)
            if name == "value":
                self.define(sym.name, (), value, sym)
            elif name not in ("unit", "displayUnit", "quantity", "min", "max", "nominal", "start", "fixed"):
                raise unsupported(f"attribute {name!r} of output {sym.name!r}", self.r.pf, arg, sym)

    def equation(self, eq) -> bool:
        """Take ``y = expr`` or ``y[k] = expr`` for an output ``y``; False for any other equation."""
        if _kind(eq) != "Equation" or _kind(eq.left) != "ComponentRef":
            return False
        try:
            name, subscripts = subscripted(eq.left)
        except Unsupported:
            return False
        if name not in self.sizes:
            return False
        self.define(name, subscripts, eq.right, eq)
        return True

    def define(self, name: str, subscripts: tuple[int, ...], value, where) -> None:
        size = self.sizes[name]
        if size is None:
            if subscripts:
                raise unsupported(f"a subscript of the scalar output {name!r}", self.r.pf, where)
            elements = [(name, value)]
        elif subscripts:
            if len(subscripts) != 1 or not 1 <= subscripts[0] <= size:
                raise InputError(f"output {name!r} has elements 1 .. {size}", self.r.pos(where))
            elements = [(f"{name}[{subscripts[0]}]", value)]
        elif _kind(value) == "Array" and len(value.values) == size \
                and not any(_kind(v) == "Array" for v in value.values):
            elements = [(f"{name}[{k}]", v) for k, v in enumerate(value.values, start=1)]
        else:
            raise unsupported(f"the value of output array {name!r} other than {{e1, ..., e{size}}} or one element "
                              f"{name}[k] = e", self.r.pf, value, where)
        for element, expr in elements:
            if element in self.defined:
                raise InputError(f"output {element!r} is defined twice", self.r.pos(where))
            self.defined[element] = (expr, where)

    def aliases(self, infos: dict[str, dict]) -> dict[str, str]:
        """Each element's alias: a component signal's netlist name, or a computed signal's text."""
        out: dict[str, str] = {}
        for name, size in self.sizes.items():
            for element in [name] if size is None else [f"{name}[{k}]" for k in range(1, size + 1)]:
                if element not in self.defined:
                    raise unsupported(f"output {element!r} without a binding or an equation (an output of a "
                                      f"model is defined from its components' signals)", self.r.pf, self.syms[name])
                expr, where = self.defined[element]
                self.r.mark(("aliases", element), where)
                if _kind(expr) == "ComponentRef":
                    out[element] = self.signal(dotted(expr), infos, expr, where, element)
                    continue
                try:
                    out[element] = to_text(expr, rename=lambda n, node: self.name(n, node, infos, where, element))
                except Unsupported as err:
                    raise unsupported(f"output {element!r}: {err.message}", self.r.pf, err.node, where) from None
        return out

    def name(self, text: str, node, infos: dict[str, dict], where, element: str) -> str:
        """A name inside an output's expression: a component signal, another output of the
        model, or a parameter or constant (its value)."""
        if text in self.sizes:
            if self.sizes[text] is not None:
                raise Unsupported(f"the whole array {text!r} in an expression", node)
            return text
        head = split_ref(text)[0]
        if head in infos:
            return self.signal(text, infos, node, where, element)
        value, _ = self.r.value(node)
        if not isinstance(value, float):
            raise Unsupported(f"{text!r} is not a number", node)
        return repr(value)

    def signal(self, ref: str, infos: dict[str, dict], node, where, element: str) -> str:
        """The netlist name of a component's connector or variable given by its MSL name."""
        comp, _, var = split_ref(ref)
        info = infos.get(comp)
        if info is None or not var or "mapping" not in info:
            raise InputError(f"output {element!r}: {ref!r} is not a variable of a component of the model",
                             self.r.pos(node, where))
        mapping = info["mapping"]
        head, _, rest = var.partition(".")
        head = mapping.ports.get(head, mapping.variables.get(head, head))
        rtype = info["rtype"]
        names = {v.name for v in getattr(rtype, "variables", ())} | {p.name for p in getattr(rtype, "ports", ())}
        if head not in names:
            raise InputError(f"output {element!r}: {rtype.name} has no variable or connector {var!r}",
                             self.r.pos(node, where))
        return f"{comp}.{head}" + (f".{rest}" if rest else "")
