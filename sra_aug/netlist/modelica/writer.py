"""Write a netlist (nominal or fault-augmented) as Modelica source (docs/modelica.md, "Export").

Components whose type the MSL class map lists are instances of that MSL class, with the
parameters its equations use under their MSL names. Every other type (fault-augmented
counterparts, fault elements, user types, types without an MSL class) becomes a generated model
in the same package, written from the type record itself: it extends the MSL partial the type
descends from (or declares MSL connectors for its ports), declares the parameters its equations
use with units and defaults (``R_intensity``, ``R_active``, ``R_scale``, coefficients, profile
times ...) and its variables, and writes its residual equations as ``0 = ...`` — for a
counterpart these hold the fault functions (1)-(4) with the fault's structural choices
(function, profile) applied, exactly the equations the compiler integrates. A generated model is
specific to its structural values (named in its description); a second combination gets a
second model.

Fault records are carried first (:func:`sra_aug.netlist.fault_values.carry_faults`): the
exported model holds each fault's current value (intensity, activity, scale, profile) as
parameter values of its carrier, so it simulates the scenario the file describes; a modifier
(``R1(R_intensity=0.5)``) sets another value.

Subsystems become classes (one per file and set of exposed ports) whose values are parameters
that the instances' overrides modify. Values are SI numbers written with ``repr`` (shortest
exact form); start values become ``start``/``fixed=true`` modifiers of MSL instances and initial
equations of generated ones; the experiment becomes the ``experiment`` annotation. The result is
one ``model``, or a ``package`` holding the classes it needs and the model.
"""

from __future__ import annotations

import math
import os
import re
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np

from sra_aug import expr as ex
from sra_aug.errors import InputError
from sra_aug.library import registry
from sra_aug.library.domains import DOMAINS
from sra_aug.library.types import ComponentType, Parameter, Port
from sra_aug.netlist.expand import split_name, subsystem_file
from sra_aug.netlist.model import Experiment, Netlist
from sra_aug.netlist.resolved import derivative_of
from sra_aug.netlist.modelica import generated
from sra_aug.netlist.modelica.msl_map import MslExport, msl_class

#: Connector classes of the physical domains; hydraulic has none in the MSL (Modelica.Fluid
#: ports carry mass flow and enthalpy), so the package gets a connector of its own.
_CONNECTORS = {
    "electrical": "Modelica.Electrical.Analog.Interfaces.Pin",
    "translational": "Modelica.Mechanics.Translational.Interfaces.Flange_a",
    "rotational": "Modelica.Mechanics.Rotational.Interfaces.Flange_a",
    "thermal": "Modelica.Thermal.HeatTransfer.Interfaces.HeatPort_a",
    "hydraulic": "HydraulicPort",
}
_SIGNAL = {"input": "Modelica.Blocks.Interfaces.RealInput", "output": "Modelica.Blocks.Interfaces.RealOutput"}

_HYDRAULIC_CONNECTOR = """  connector HydraulicPort "pressure and volume flow rate"
    Modelica.Units.SI.Pressure p;
    flow Modelica.Units.SI.VolumeFlowRate q;
  end HydraulicPort;
"""

#: Functions of the expression language that are Modelica built-ins under the same name.
_BUILTINS = frozenset({"sin", "cos", "tan", "exp", "log", "sqrt", "tanh", "sinh", "cosh", "atan", "asin", "acos",
                       "sign", "atan2", "min", "max", "abs"})

_IDENT = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*$")
#: The keywords of Modelica (MLS 3.6 section 2.3.3) and its built-in variable ``time``: no
#: identifier to declare, though a netlist name may be one.
RESERVED = frozenset({"time"}) | frozenset("""algorithm and annotation block break class connect connector constant constrainedby der
    discrete each else elseif elsewhen encapsulated end enumeration equation expandable extends external false
    final flow for function if import impure in initial inner input loop model not operator or outer output
    package parameter partial protected public pure record redeclare replaceable return stream then true type
    when while within""".split())


def is_identifier(name: str) -> bool:
    """True for a name Modelica takes as it is (an IDENT that is no keyword, not ``time``)."""
    return bool(_IDENT.match(name)) and name not in RESERVED


def instance_name(name: str) -> str:
    """The Modelica name of a component or variable: itself, or for a dotted one (a component
    of an expanded subsystem ``f1.R1``, an inner block's output ``I.y``) or a keyword (``end``)
    the quoted identifier ``'f1.R1'`` (Modelica's Q-IDENT, distinct from any IDENT), so names
    stay the same."""
    return name if is_identifier(name) else f"'{name}'"


def number(v: float | int | bool) -> str:
    """A Modelica literal of a number, exact (``repr`` of the float)."""
    if isinstance(v, (bool, np.bool_)):
        return "true" if v else "false"
    v = float(v)
    if not math.isfinite(v):
        raise InputError(f"Modelica export: the value {v} has no Modelica literal")
    return repr(int(v)) if v.is_integer() and abs(v) < 1e15 else repr(v)


def _same(a: Any, b: Any) -> bool:
    """Equal values, tables compared entry by entry."""
    if isinstance(a, (list, tuple, np.ndarray)) or isinstance(b, (list, tuple, np.ndarray)):
        return b is not None and np.array_equal(np.asarray(a, dtype=float), np.asarray(b, dtype=float))
    return a == b


def literal(v: Any) -> str:
    """A Modelica literal of a number, Boolean, string or matrix (a structural table)."""
    if isinstance(v, (list, tuple, np.ndarray)):
        if np.size(v) == 0:
            raise InputError("Modelica export: an empty table has no Modelica literal here")
        return _table(v)
    return _quote(v) if isinstance(v, str) else number(v)


def _table(rows: Any) -> str:
    a = np.asarray(rows, dtype=float)
    if a.ndim == 1:
        return "{" + ", ".join(number(x) for x in a) + "}"
    return "[" + "; ".join(", ".join(number(x) for x in row) for row in a) + "]"


# expressions ----------------------------------------------------------------------------------
def expression(e: ex.Expr, prec: int = 0, latches: dict[ex.Expr, str] | None = None) -> str:
    """Modelica text of an expression of the library's expression language.

    ``prec`` is the binding strength the context needs (1 a term of a sum, 2 a factor of a
    product, 3 a power's operand); a sum is parenthesised as a term or factor, a product as a
    power's operand, a negative number anywhere inside (Modelica allows neither ``a*-b`` nor
    ``a^-1``); relations and ``if`` expressions always. A latch (a relation with memory) is a
    Boolean variable of the model: its name from ``latches``, where a new one is entered.
    """
    k = e.kind
    if k == "const":
        s = number(e.args[0])
        return f"({s})" if s.startswith("-") and prec >= 1 else s
    if k == "sym":
        name, order = e.args
        for _ in range(order):
            name = f"der({name})"
        return name
    if k == "add":
        c0, items = e.args
        parts: list[tuple[str, str]] = []
        for c, t in items:
            body = (expression(t, 1, latches=latches) if c in (1.0, -1.0)
                    else f"{number(abs(c))}*{expression(t, 2, latches=latches)}")
            parts.append(("-" if c < 0 else "+", body))
        if c0 != 0.0:
            parts.append(("-" if c0 < 0 else "+", number(abs(c0))))
        s = ("-" if parts[0][0] == "-" else "") + parts[0][1] + "".join(f" {sg} {p}" for sg, p in parts[1:])
        return f"({s})" if prec >= 1 else s
    if k == "mul":
        s = "*".join(expression(f, 2, latches=latches) for f in e.args)
        return f"({s})" if prec >= 3 else s
    if k == "pow":
        base, n = e.args
        if n.kind == "const" and n.args[0] == -1.0:
            s = f"1/{expression(base, 3, latches=latches)}"
            return f"({s})" if prec >= 2 else s
        s = f"{expression(base, 3, latches=latches)}^{expression(n, 3, latches=latches)}"
        return f"({s})" if prec >= 3 else s
    if k == "fn":
        name, args = e.args
        if name not in _BUILTINS:
            raise InputError(f"Modelica export: the function {name!r} has no Modelica counterpart")
        return f"{name}({', '.join(expression(a, latches=latches) for a in args)})"
    if k == "rel" and e.args[0] == "latch":
        if latches is None:
            raise InputError("Modelica export: a relation with memory (latch) outside a component model")
        return latches.setdefault(e, f"latch{len(latches) + 1}")
    if k == "rel":
        op, g = e.args
        return f"({expression(g, latches=latches)} {op} 0)"
    if k == "bool":
        return "true" if e.args[0] else "false"
    if k in ("and", "or"):
        return f"({expression(e.args[0], latches=latches)} {k} {expression(e.args[1], latches=latches)})"
    if k == "not":
        return f"(not {expression(e.args[0], latches=latches)})"
    if k == "if":
        cond, a, b = (expression(x, latches=latches) for x in e.args)
        return f"(if {cond} then {a} else {b})"
    if k == "table":
        # the compiler's tables hold their end values beyond the first and last row
        t, x = e.args
        first, last = f"{t}[1, 1]", f"{t}[size({t}, 1), 1]"
        return (f"Modelica.Math.Vectors.interpolate({t}[:, 1], {t}[:, 2], "
                f"min(max({expression(x, latches=latches)}, {first}), {last}))")
    raise InputError(f"Modelica export: an expression of kind {k!r} has no Modelica form")


def _equation(e: ex.Expr, latches: dict[ex.Expr, str]) -> str:
    """One line of an equation section: a residual ``0 = ...``, or an event action
    (:func:`sra_aug.expr.reinit`) as Modelica's ``when ... then reinit(x, v); end when``."""
    if ex.is_reinit(e):
        when, target, value = e.args[1]
        return (f"    when {expression(when, latches=latches)} then reinit({expression(target)}, "
                f"{expression(value, latches=latches)}); end when;")
    if ex.is_halt(e):  # at the start or where the relation becomes true, stop where the guard > 0
        when, guard, message = e.args[1]
        rel = expression(when, latches=latches)
        return (f"    when {{initial(), {rel}}} then assert(not ({rel} and {expression(guard, latches=latches)} > 0), "
                f"{_quote(message.args[0])}); end when;")
    return f"    0 = {expression(e, latches=latches)};"


def _condition(c: ex.Expr, latches: dict[ex.Expr, str]) -> str:
    """A latch's set or reset condition: alternatives (or) of terms that must all be > 0 (and)."""
    return " or ".join("(" + " and ".join(f"{expression(t, latches=latches)} > 0" for t in alt.args[1]) + ")"
                       for alt in c.args[1])


# generated classes ----------------------------------------------------------------------------
@dataclass
class _Generated:
    """The generated model of one (type, structural values) pair."""

    name: str
    text: str
    params: set[str]  # the parameters an instance may modify


def _quote(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def _unit(unit: str) -> str:
    return f"(unit={_quote(unit)})" if unit else ""


def _port_decl(p: Port) -> str:
    cls = _SIGNAL[p.causality] if DOMAINS[p.domain].is_signal else _CONNECTORS[p.domain]
    return f"    {cls} {p.name} {_quote(p.doc)};"


def _used(equations: list[ex.Expr]) -> set[str]:
    """The local names the equations use (symbols and tables)."""
    tables = {str(n.args[0]) for n in ex.topological(equations) if n.kind in ("table", "tableslope")}
    return tables | {str(x.args[0]) for e in equations for x in ex.free_symbols(e)}


def _fault_functions(t: ComponentType, structural: dict[str, Any]) -> dict[str, tuple[str, str, ex.Expr]]:
    """``<p>_faulty`` -> (unit, description, value) for each parameter of a counterpart that a
    fault function (1)-(4) moves: the faulty value as an equation of its own, for the reader
    of the model (the law holds the same expression in place of ``p``)."""
    from sra_aug.library.faults.counterparts import fault_level
    from sra_aug.library.faults.functions import FUNCTIONS, fault_function
    from sra_aug.library.types import Scope

    if "fault.component" not in t.tags:
        return {}
    scope = Scope("", t.symbol_names(), {p.name: structural.get(p.name, p.default) for p in t.parameters if p.structural})
    names = set(t.symbol_names())
    out = {}
    for q in t.parameters:
        base = q.name.removesuffix("_function")
        fname = structural.get(q.name, q.default)
        if q.kind != "choice" or base == q.name or fname not in FUNCTIONS or f"{base}_faulty" in names:
            continue
        f = FUNCTIONS[fname]
        pre = f"{base}_"
        value = fault_function(fname, scope[base], fault_level(scope, pre, f.discrete), scope[pre + "scale"],
                               {c: scope[pre + c] for c, _ in f.coefficients})
        out[f"{base}_faulty"] = (t.parameter(base).unit, f"{base} under the {fname} fault, {f.doc}: {f.formula}", value)
    return out


def _msl_partial(t: ComponentType, reg) -> tuple[str, ComponentType] | None:
    """(MSL partial path, library partial) that ``t`` descends from, when the class map has one."""
    from sra_aug.netlist.user_types import partials
    from sra_aug.netlist.modelica.classmap import PARTIALS

    msl_of = {lib: msl for msl, lib in PARTIALS.items()}
    known = partials()
    todo = list(t.extends)
    while todo:
        name = todo.pop(0)
        if name in msl_of:
            return msl_of[name], known[name]
        base = known.get(name) or (reg[name] if name in reg.names() else None)
        if base is not None:
            todo += list(base.extends)
    return None


def _start_modifiers(t: ComponentType, partial: ComponentType) -> str:
    """The modification of the extends clause for inherited variables whose start the type fixes
    (a fault element's relative position starting undeflected): ``(s_rel(start=0, fixed=true))``."""
    mods = [f"{v.name}(start={number(v.start)}, fixed=true)" for v in t.variables
            if v.given and v.name in {p.name for p in partial.variables if not p.given}]
    return f"({', '.join(mods)})" if mods else ""


def _generate(t: ComponentType, structural: dict[str, Any], name: str, mark: bool = True,
              user_type: str | None = None) -> _Generated:
    """The model of one type with these structural values.

    A type descending from an MSL partial of the class map extends it and writes only what it
    adds; others declare their connectors. Parameters that no equation uses (those of other
    profiles or functions) are left out; structural choices are baked into the equations and
    named in the description. A library type's model is ``mark``ed with the vendor annotation
    that maps it back to the type (:mod:`.generated`); a user type's is not (the reader imports
    it as a user type again).
    """
    equations = t.equations("", structural)
    shown = _fault_functions(t, structural)
    # inner blocks' outputs (I.y) and per-part parameters (tyre_fl.LMUY) are quoted identifiers
    dotted = {x.name for x in (*t.variables, *t.parameters) if not is_identifier(x.name)}
    used = _used(equations)
    if dotted:
        quoted = {ex.sym(n, k): ex.sym(instance_name(n), k) for n in dotted for k in (0, 1, 2)}
        equations = ex.substitute(equations, quoted)
        shown = {instance_name(var): (unit, text, ex.substitute([value], quoted)[0])
                 for var, (unit, text, value) in shown.items()}
    found = _msl_partial(t, registry())
    inherited_eqs: set = set()
    inherited: set[str] = set()
    if found is not None:
        partial_eqs = found[1].equations("")
        own_eqs = [e for e in equations if e not in set(partial_eqs)]
        if len(own_eqs) == len(equations) - len(partial_eqs):
            inherited_eqs = set(partial_eqs)
            inherited = {x.name for x in (*found[1].ports, *found[1].parameters, *found[1].variables)}
        else:  # the type changes an equation of its partial: written whole
            found = None
    choices = ", ".join(f"{p.name}={structural.get(p.name, p.default)}" for p in t.parameters if p.structural)
    doc = t.doc + (f" [structural: {choices}]" if choices else "")
    lines = [f"  model {name} {_quote(doc)}"]
    if found is not None:
        lines.append(f"    extends {found[0]}{_start_modifiers(t, found[1])};")
    lines += [_port_decl(p) for p in t.ports if p.name not in inherited]
    for p in t.parameters:
        if p.structural or p.name in inherited or p.name not in used:
            continue
        if p.kind == "table":
            default = f" = {_table(p.default)}" if p.default is not None else ""
            lines.append(f"    parameter Real {instance_name(p.name)}[:, 2]{default} {_quote(p.doc)};")
        else:
            default = f" = {number(p.default)}" if p.default is not None else ""
            lines.append(f"    parameter Real {instance_name(p.name)}{_unit(p.unit)}{default} {_quote(p.doc)};")
    for v in t.variables:
        if v.name in inherited:
            continue
        attrs = [f"unit={_quote(v.unit)}"] if v.unit else []
        attrs.append(f"start={number(v.start)}")
        if v.given:
            attrs.append("fixed=true")
        lines.append(f"    Real {instance_name(v.name)}({', '.join(attrs)}) {_quote(v.doc)};")
    for var, (unit, text, _) in shown.items():
        lines.append(f"    Real {var}{_unit(unit)} {_quote(text)};")
    latches: dict[ex.Expr, str] = {}
    body = [_equation(e, latches) for e in equations if e not in inherited_eqs]
    body += [f"    {var} = {expression(value)};" for var, (_, _, value) in shown.items()]
    for e, var in list(latches.items()):
        set_, reset = (_condition(c, latches) for c in e.args[1].args[1])
        lines.append(f"    Boolean {var}(start=false, fixed=true) \"true from ({set_}) until ({reset})\";")
        body.append(f"    {var} = if pre({var}) then not ({reset}) else ({set_});")
    lines += ["  equation", *body]
    if mark:  # the structural values that are not the defaults (the reader takes those itself)
        values = {p.name: structural[p.name] for p in t.parameters
                  if p.structural and p.name in structural and not _same(structural[p.name], p.default)}
        lines.append(generated.annotation(t.name, values, lines, user_type))
    lines.append(f"  end {name};")
    params = {p.name for p in t.parameters if not p.structural and (p.name in used or p.name in inherited)}
    return _Generated(name, "\n".join(lines) + "\n", params)


# the model ------------------------------------------------------------------------------------
@dataclass
class _Writer:
    """The classes one export needs: generated models by (type, structure), subsystem classes
    by (file, exposed ports)."""

    model: str
    generated: dict[tuple, _Generated] = field(default_factory=dict)
    subsystems: dict[tuple, tuple[str, list[str]]] = field(default_factory=dict)
    taken: set[str] = field(default_factory=set)
    registry: Any = field(default_factory=registry)
    declared: set[str] = field(default_factory=set)  # the user types of the model and its subsystems

    def fresh(self, base: str) -> str:
        """A class name not yet taken (``base``, ``base_2``, ...)."""
        name, n = base, 2
        while name in self.taken or name == self.model:
            name, n = f"{base}_{n}", n + 1
        self.taken.add(name)
        return name

    def subsystem_class(self, parent: Netlist, sub) -> tuple[str, "_Level"]:
        """The class of an included file with the ports this instance exposes (written once)."""
        from sra_aug.netlist.io import load

        file = subsystem_file(parent, sub)
        inner = load(file, sub.model)
        self.declared.update(ut.name for ut in inner.types)
        key = (os.path.realpath(file), sub.model, tuple(sorted(sub.expose.items())))
        level = _Level(self, inner, _values(inner))
        if key not in self.subsystems:
            name = self.fresh(inner.model if is_identifier(inner.model) else "Subsystem")
            self.subsystems[key] = (name, level.lines(name, inner.description, dict(sub.expose), composed=True))
        else:
            level.lines("_", None, dict(sub.expose), composed=True)  # its parameters, for the instance
        return self.subsystems[key][0], level

    def class_of(self, t: ComponentType, structural: dict[str, Any]) -> tuple[str, MslExport | _Generated]:
        """(class name to instantiate, its MSL class or its generated model)."""
        msl = msl_class(t, structural)
        if msl is not None:
            return msl.path, msl
        key = (t.name, tuple(sorted(structural.items())))
        found = self.generated.get(key)
        if found is None:
            if t.name in self.declared and not is_identifier(t.name):  # a user type keeps its name as its class's
                raise InputError(f"Modelica export: the type name {t.name!r} is a Modelica keyword: rename the type")
            base = t.name.removeprefix("faults.")
            user_type = None
            if base != t.name and base in self.declared:  # the counterpart of a user type
                user_type = self.class_of(self.registry[base], {})[0]
            found = self.generated[key] = _generate(t, structural, self.fresh(t.name.replace(".", "_")),
                                                    mark=t.name not in self.declared, user_type=user_type)
        return found.name, found


def _value(raw: Any) -> str:
    if isinstance(raw, (list, tuple, np.ndarray)):
        return _table(raw)
    return number(raw)


def _modifiers(comp, t: ComponentType, cls: MslExport | _Generated, bind=None) -> str:
    """Parameter values and start values of one instance: every parameter of an MSL class that
    its equations use (MSL defaults need not be the library's), the given ones a generated
    model declares. Start values of a generated model's instance are initial equations instead
    (see _Level.lines). ``bind(parameter, value)``, in the class of a subsystem, turns each value
    into a parameter of that class (then a generated model's defaults are written too)."""
    msl = cls if isinstance(cls, MslExport) else None
    rename = msl.name if msl is not None else instance_name
    used = _used(t.equations("", comp.structural)) if msl is not None else cls.params
    mods = []
    for p in t.parameters:
        if p.structural or p.name not in used:
            continue  # baked into a generated model's equations, or the structure of the MSL class
        if msl is None and p.name not in comp.given and bind is None:
            continue
        value = _value(comp.params[p.name])
        if msl is not None and p.name in msl.vectors:
            value = f"{{{value}}}"  # a one-element array of the MSL class
        mods.append(f"{rename(p.name)}={bind(p, value) if bind is not None else value}")
    if msl is not None:
        mods += [f"{k}={str(v).lower()}" for k, v in msl.flags.items()]
        chosen, implied = msl.choice_modifiers(comp.init)
        mods += chosen
        for var, value in comp.init.items():
            if derivative_of(var) is not None or var in implied:
                continue  # an initial equation der(x) = v (_Level.lines), or what a choice means
            head, dot, rest = rename(var).rpartition(".")
            start = f"(start={number(value)}, fixed=true)"
            mods.append(f"{head}({rest}{start})" if dot else f"{rest}{start}")
    for var, value in comp.guess.items():  # a guess is a start value that is not fixed
        head, dot, rest = rename(var).rpartition(".") if msl is not None else ("", "", instance_name(var))
        start = f"(start={number(value)})"
        mods.append(f"{head}({rest}{start})" if dot else f"{rest}{start}")
    return f"({', '.join(mods)})" if mods else ""


@dataclass
class _Instance:
    """What an instance declaration needs: SI values, which were given, structure, start values
    (fixed ones and guesses)."""

    params: dict[str, Any]
    given: set[str]
    structural: dict[str, Any]
    init: dict[str, float]
    guess: dict[str, float]


def _indent(lines: list[str]) -> list[str]:
    return ["  " + line if line else line for line in lines]


class _Level:
    """One model class of the output: the top model or the class of an included file."""

    def __init__(self, w: _Writer, netlist: Netlist, values: dict[str, _Instance]) -> None:
        self.w, self.netlist, self.values = w, netlist, values
        self.types = {c.name: w.registry[c.type] for c in netlist.components}
        self.cls = {n: w.class_of(self.types[n], v.structural) for n, v in values.items()}
        self.inner: dict[str, tuple[str, _Level]] = {}  # subsystem -> (class name, its level)

    def port(self, ref: str) -> str:
        """A port reference as Modelica: MSL port names, quoted component names."""
        comp, _, port = ref.rpartition(".")
        if comp in self.inner:
            return f"{comp}.{port}"
        cls = self.cls[comp][1]
        return f"{instance_name(comp)}.{cls.name(port) if isinstance(cls, MslExport) else port}"

    def domain_port(self, ref: str) -> Port:
        """The library port a reference (possibly through an exposed port) names."""
        comp, _, port = ref.rpartition(".")
        if comp in self.inner:
            level = self.inner[comp][1]
            sub = next(s for s in self.netlist.subsystems if s.name == comp)
            return level.domain_port(sub.expose[port])
        return self.types[comp].port(port)

    def declare(self, name: str, parameter: Parameter, value: str, path: tuple[str, ...]) -> str:
        """A parameter of this (subsystem) class standing for the inner value at ``path``."""
        if name in self.params or name in self.types or name in self.inner:
            raise InputError(f"Modelica export: the parameter {name!r} for {'.'.join(path)} clashes with a name "
                             f"of the model of subsystem file {self.netlist.model!r}")
        self.params[name] = (parameter, value, path)
        return name

    def lines(self, name: str, doc: str | None, exposed: dict[str, str], experiment=None,
              composed: bool = False) -> list[str]:
        """The class text; ``exposed``: connector name -> inner port it stands for. A
        ``composed`` class (of a subsystem) takes its real values as parameters
        ``<component>_<parameter>`` (``low_R_R`` for ``low.R.R``), which instances override."""
        from sra_aug.netlist.resolve import resolve_value

        self.params: dict[str, tuple[Parameter, str, tuple[str, ...]]] = {}
        for sub in self.netlist.subsystems:
            self.inner[sub.name] = self.w.subsystem_class(self.netlist, sub)
        decls, initial, equations = [], [], []
        connected = {r for conn in self.netlist.connections for r in conn} | set(exposed.values())
        for comp in self.netlist.components:
            v, t = self.values[comp.name], self.types[comp.name]
            cls_name, cls = self.cls[comp.name]
            bind = (lambda p, value, c=comp.name: self.declare(f"{c}_{p.name}", p, value, (c, p.name))
                    if p.kind == "real" else value) if composed else None
            text = f" {_quote(comp.doc)}" if comp.doc else ""
            decls.append(f"  {cls_name} {instance_name(comp.name)}{_modifiers(v, t, cls, bind)}{text};")
            names = {x.name for x in t.variables}
            local = cls.name if isinstance(cls, MslExport) else (lambda n: instance_name(n) if n in names else n)
            for var, x in v.init.items():
                inner = derivative_of(var)
                if inner is not None:
                    initial.append(f"  der({instance_name(comp.name)}.{local(inner)}) = {number(x)};")
                elif not isinstance(cls, MslExport):
                    initial.append(f"  {instance_name(comp.name)}.{local(var)} = {number(x)};")
            for p in t.ports:
                if p.causality == "input" and p.default is not None and f"{comp.name}.{p.name}" not in connected:
                    equations.append(f"  {self.port(f'{comp.name}.{p.name}')} = {number(p.default)};")
        for sub in self.netlist.subsystems:
            cls_name, level = self.inner[sub.name]
            own = self.overrides(sub)
            if composed:  # every inner parameter passes through, with this file's override as default
                mods = [f"{q}={self.declare(f'{sub.name}_{q}', par, own.get(q, value), (sub.name, *path))}"
                        for q, (par, value, path) in level.params.items()]
            else:
                mods = [f"{q}={value}" for q, value in own.items()]
            args = f"({', '.join(mods)})" if mods else ""
            decls.append(f"  {cls_name} {sub.name}{args};")
        for conn_name, ref in exposed.items():
            decls.append(f"  {_port_decl(replace(self.domain_port(ref), name=conn_name, doc=f'exposes {ref}'))[4:]}")
            equations.append(f"  connect({conn_name}, {self.port(ref)});")
        for conn in self.netlist.connections:
            refs = [self.port(r) for r in conn]
            equations += [f"  connect({refs[0]}, {other});" for other in refs[1:]]
        decls += self.aliases()
        out = [f"model {name}" + (f" {_quote(doc)}" if doc else "")]
        out += [f"  parameter Real {q}{_unit(par.unit)} = {value};" for q, (par, value, _) in self.params.items()]
        out += decls
        if initial:
            out += ["initial equation", *initial]
        out += ["equation", *equations]
        notes = []
        if experiment is not None:
            e = experiment
            exp = [f"StartTime={number(e.t_start)}", f"StopTime={number(e.t_end)}", f"Tolerance={number(e.rtol)}"]
            if e.interval is not None:
                exp.append(f"Interval={number(e.interval)}")
            notes.append(f"experiment({', '.join(exp)})")
        own = []  # sra's own settings, in its vendor annotation: the recorded signals, the solver's
        if self.netlist.outputs:
            own.append(f"outputs={{{', '.join(_quote(o) for o in self.netlist.outputs)}}}")
        if experiment is not None:
            default = Experiment()
            for entry, key in generated.EXPERIMENT.items():
                value = getattr(experiment, key)
                if value is not None and value != getattr(default, key):
                    own.append(f"{entry}={literal(value)}")
        if own:
            notes.append(f"{generated.VENDOR}({', '.join(own)})")
        if notes:
            out.append(f"  annotation({', '.join(notes)});")
        return [*out, f"end {name};"]

    def aliases(self) -> list[str]:
        """The netlist's aliases: an MSL name of an MSL instance's signal is that instance's own
        (the reader gives it back), a plain name is the model's ``output Real y = comp.x``, a
        computed signal ``output Real y = <its expression>``, the elements ``y[1]`` .. ``y[n]``
        one ``output Real y[n] = {...}``; other aliases have no Modelica form."""
        from sra_aug.library import equation_text as et

        values: dict[str, str] = {}
        for alias, target in self.netlist.aliases.items():
            comp = alias.partition(".")[0]
            if comp in self.cls and not isinstance(self.cls[comp][1], MslExport):
                continue  # the MSL name of a signal of an instance written as a generated class (library names)
            tree = et.parse_expression(target)
            msl = et.rename(target, tree, self.msl_signal)
            if alias != msl:
                values[alias] = msl
        arrays: dict[str, dict[int, str]] = {}
        for alias, value in values.items():
            base, bracket, index = alias.partition("[")
            if bracket:
                arrays.setdefault(base, {})[int(index[:-1])] = value
        out = []
        for alias, value in values.items():
            base = alias.partition("[")[0]
            if not is_identifier(base) or base in self.values or (base in arrays) != (base != alias):
                raise InputError(f"Modelica export: the alias {alias!r} of {value} is neither the MSL name of the "
                                 f"signal nor a plain name (an output of the model)")
            if base == alias:
                out.append(f"  output Real {alias} = {value};")
            elif alias == f"{base}[1]":
                elements = arrays[base]
                if sorted(elements) != list(range(1, len(elements) + 1)):
                    raise InputError(f"Modelica export: the aliases {base}[...] are not the elements 1 .. n of an array")
                out.append(f"  output Real {base}[{len(elements)}] = {{{', '.join(elements[k] for k in sorted(elements))}}};")
        return out

    def msl_signal(self, name: str) -> str:
        """The Modelica name of a netlist signal (its MSL connector or variable name)."""
        comp, _, local = name.partition(".")
        cls = self.cls.get(comp, (None, None))[1]
        return f"{instance_name(comp)}.{cls.name(local) if isinstance(cls, MslExport) else local}"

    def overrides(self, sub) -> dict[str, str]:
        """A subsystem instance's ``params`` as values (SI) of its class's parameters."""
        from sra_aug.netlist.resolve import resolve_value

        level = self.inner[sub.name][1]
        out = {}
        for key, raw in sub.params.items():
            name = key.replace(".", "_")
            if name not in level.params:
                target = level
                for part in key.split(".")[:-2]:
                    target = target.inner[part][1]
                comp, pname = key.split(".")[-2:]
                if target.types[comp].parameter(pname).structural:
                    raise InputError(f"Modelica export: subsystem {sub.name!r} overrides {key}, which selects "
                                     "equations; write the value in the included file instead")
                continue  # a parameter no equation of a generated model uses
            out[name] = _value(resolve_value(level.params[name][0], raw))
        return out


def _values(netlist: Netlist) -> dict[str, _Instance]:
    from sra_aug.netlist.resolve import resolve_component

    out = {}
    declared = frozenset(t.name for t in netlist.types)
    for i, comp in enumerate(netlist.components):
        rc = resolve_component(comp, netlist.source, i, declared)
        out[comp.name] = _Instance(dict(rc.params), set(comp.params), dict(rc.structural), dict(rc.init),
                                   dict(rc.guess))
    return out


def modelica_source(netlist: Netlist) -> str:
    """The Modelica text of a netlist; its faults as they stand (see the module docstring)."""
    from sra_aug.netlist.fault_values import carry_faults
    from sra_aug.netlist.resolve import resolve, resolve_experiment

    if not is_identifier(netlist.model):
        raise InputError(f"Modelica export: the model name {netlist.model!r} is no Modelica identifier (letters, "
                         f"digits and _, not a keyword): rename the model")
    experiment = resolve_experiment(netlist)
    carried, runtime = carry_faults(netlist, experiment)
    carried._source = netlist.source  # subsystem files are found from the model's file
    resolved = resolve(carried, experiment)  # checks the whole include tree first
    values = {}
    for name, v in _values(carried).items():
        for key, value in runtime.items():  # fault values carried into their component
            comp, local = split_name(key, resolved.components)
            if comp == name:
                v.params[local] = value
                v.given.add(local)
        values[name] = v
    w = _Writer(netlist.model, declared={ut.name for ut in netlist.types})
    body = _Level(w, carried, values).lines(netlist.model, netlist.description, {}, resolved.experiment)
    if not w.generated and not w.subsystems:
        return "\n".join(body) + "\n"
    classes = "".join(g.text for g in w.generated.values())
    if any(p.domain == "hydraulic" for g in w.generated for p in w.registry[g[0]].ports):
        classes = _HYDRAULIC_CONNECTOR + classes
    classes += "".join("\n".join(_indent(text)) + "\n" for _, text in w.subsystems.values())
    pkg = f"{netlist.model}_package"
    return (f"package {pkg} {_quote(f'{netlist.model} and the classes it needs (written by sra)')}\n"
            f"{classes}" + "\n".join(_indent(body)) + f"\nend {pkg};\n")
