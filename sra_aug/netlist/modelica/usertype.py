"""A Modelica component model that extends an MSL partial -> a ``types:`` record of the netlist.

``model CubicSpring extends Modelica.Mechanics.Translational.Interfaces.PartialCompliant;
parameter SI.TranslationalSpringConstant c = 1; ... equation f = c*s_rel + ...; end CubicSpring;``
becomes ``{name: CubicSpring, extends: translational.PartialCompliant, parameters: {c: {unit: N/m,
default: 1}}, equations: ["f = c*s_rel + ..."]}``; the netlist load then checks its names, units
and balance like any YAML-declared type, at the positions recorded here.
"""

from __future__ import annotations

from typing import Any

from sra_aug.netlist.model import SourceMap
from sra_aug.netlist.modelica import classmap as cm
from sra_aug.netlist.modelica.expressions import Unsupported, dotted, to_text


def read_user_type(index, full: str, i: int, smap: SourceMap) -> dict[str, Any]:
    """The type record of class ``full``; positions go into ``smap`` under ("types", i, ...)."""
    from sra_aug.netlist.modelica.reader import ModelReader, split_modifier, unsupported

    cls, pf = index.classes[full]
    reader = ModelReader(index, full)  # parameter evaluation and checks in the type's own scope
    path = ("types", i)

    def mark(p: tuple, node: Any, fallback: Any = None) -> None:
        pos = pf.pos(node, fallback)
        if pos.file == smap.file:
            smap.positions[p] = smap.key_positions[p] = (pos.line, pos.col)

    mark(path, cls)
    mark(path + ("name",), cls)
    if cls.type not in ("model", "block"):
        raise unsupported(f"a {cls.type} {cls.name!r} used as a component", pf, cls)
    reader.refuse_sections(cls, "component model")
    partial = None
    for ext in cls.extends:
        name = index.lookup(dotted(ext.component), full, pf, ext.component)
        if name.startswith(cm.ICON_PREFIX):
            continue
        if name not in cm.PARTIALS or partial is not None:
            raise unsupported(f"component model {cls.name!r} extends {name} (one MSL partial of: "
                               f"{', '.join(sorted(cm.PARTIALS))})", pf, ext.component, ext)
        if ext.class_modification is not None and ext.class_modification.arguments:
            raise unsupported("modifiers on an extends clause", pf, ext.class_modification, ext)
        partial = cm.PARTIALS[name]
        mark(path + ("extends",), ext.component, ext)
    if partial is None:
        raise unsupported(f"component model {cls.name!r} extends no MSL partial", pf, cls)
    rec: dict[str, Any] = {"name": cls.name, "extends": partial}
    if cls.comment:
        rec["doc"] = cls.comment
    params: dict[str, Any] = {}
    variables: dict[str, Any] = {}
    for sym in cls.symbols.values():
        reader.refuse_symbol(sym)
        attrs = {}
        for arg in sym.class_modification.arguments if sym.class_modification is not None else []:
            name, value, _ = split_modifier(arg, pf)
            attrs[name] = (value, arg)
        unit = reader.unit_of(sym, full) or ""
        if "parameter" in sym.prefixes or "constant" in sym.prefixes:
            reader.params[sym.name] = (sym, attrs.get("value", (None, None))[0])
            entry: dict[str, Any] = {"unit": unit}
            if attrs.get("value", (None,))[0] is not None:
                entry["default"], _ = reader.param_value(sym.name, sym)
            if sym.comment:
                entry["doc"] = sym.comment
            params[sym.name] = entry
            mark(path + ("parameters", sym.name), sym)
            mark(path + ("parameters", sym.name, "unit"), sym)
        else:
            if "value" in attrs:
                raise unsupported(f"a binding equation for {sym.name!r} (write it in the equation section)",
                                   pf, attrs["value"][1], sym)
            entry = {"unit": unit}
            if "start" in attrs:
                entry["start"], _ = reader.value(attrs["start"][0])
            if sym.comment:
                entry["doc"] = sym.comment
            variables[sym.name] = entry
            mark(path + ("variables", sym.name), sym)
    if params:
        rec["parameters"] = params
    if variables:
        rec["variables"] = variables
    equations = []
    for k, eq in enumerate(cls.equations):
        kind = type(eq).__name__
        if kind != "Equation":
            what = {"ConnectClause": "connect in a component model", "ForEquation": "for loop",
                    "WhenEquation": "when clause", "IfEquation": "if equation (use an if expression)"}
            raise unsupported(what.get(kind, kind), pf, eq, cls)
        try:
            equations.append(f"{to_text(eq.left)} = {to_text(eq.right)}")
        except Unsupported as err:
            raise unsupported(err.message, pf, err.node, eq) from None
        mark(path + ("equations", k), eq, cls)
    mark(path + ("equations",), cls)
    rec["equations"] = equations
    return rec
