"""Modelica models -> netlists: MSL instances, modifiers, connect equations, the experiment.

The reader maps one model class of a parsed source (see docs/modelica.md for the subset):

- instances of the MSL classes of :data:`classmap.CLASSES` become components of their registry
  type, MSL names kept (parameters, connectors and variables that the registry names differently
  are renamed by the class map);
- modifiers give parameter values (evaluated, with the model's own ``parameter`` declarations,
  checked against the parameter's unit), ``x(fixed=true, start=v)`` gives the start value of a
  variable, structural flags are accepted where the registry type has the same behaviour;
- ``connect`` equations become nodes; a ``support`` connector enabled by ``useSupport=true``
  must be connected to a fixed flange at 0, which the registry type assumes without one;
- ``annotation(experiment(...))`` becomes the experiment;
- models in the same source that extend an MSL partial (:data:`classmap.PARTIALS`) with their
  own parameters, variables and equations become user-defined types (the ``types:`` records).

Anything else is an InputError ``unsupported: <what>`` at its position: nothing is dropped.
The result is a netlist document validated by the same path as YAML and XML.
"""

from __future__ import annotations

import re
from typing import Any

from sra_aug.errors import InputError, file_pos, option_pos
from sra_aug.library import registry
from sra_aug.library.domains import DOMAINS
from sra_aug.netlist.build import to_netlist
from sra_aug.netlist.model import FORMAT_VERSION, Netlist, SourceMap, SourcePos
from sra_aug.netlist.modelica import classmap as cm
from sra_aug.netlist.modelica.expressions import Unsupported, dotted, evaluate, split_ref, subscripted, table
from sra_aug.netlist.modelica.parse import ParsedFile
from sra_aug.units import UnitError, dimension_of

_BUILTIN_TYPES = {"Real", "Integer", "Boolean"}
#: Variable attributes that change nothing in the results (hints to a tool's state selection).
_IGNORED_ATTRIBUTES = {"displayUnit", "nominal", "stateSelect", "min", "max", "quantity"}
#: The literals of Modelica's built-in enumeration StateSelect.
_STATE_SELECT = ("never", "avoid", "default", "prefer", "always")
_FIXED_TYPES = {"rotational.Fixed": "phi0", "translational.Fixed": "s0"}
#: A component name of the netlist (``f1.R1``: a component of an expanded subsystem, quoted in Modelica).
_COMPONENT_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*(\.[A-Za-z_][A-Za-z0-9_]*)*")
_EXPERIMENT = {"StartTime": "t_start", "StopTime": "t_end", "Tolerance": "rtol", "Interval": "interval"}


class _Index:
    """All classes of the parsed files by full name, and the names they can refer to."""

    def __init__(self, files: list[ParsedFile]) -> None:
        self.classes: dict[str, tuple[Any, ParsedFile]] = {}
        for pf in files:
            for name, cls in pf.classes.items():
                if cls.type == "package" and name in self.classes:
                    continue  # a package named again by a file's `within`
                self.classes[name] = (cls, pf)
        self.known = cm.known_prefixes()
        self.root = "<string>"  # the file or package folder the classes were read from
        self.nominal: dict[str, tuple] = {}  # composed class -> (its reader, its document) without overrides

    def imports(self, scope: str) -> dict[str, tuple[str, Any]]:
        out: dict[str, tuple[str, Any]] = {k: (v, None) for k, v in cm.PACKAGE_IMPORTS.get(scope, {}).items()}
        found = self.classes.get(scope)
        if found is None:
            return out
        for key, clause in found[0].imports.items():
            if key == "*" or getattr(clause, "unqualified", getattr(clause, "unqualfied", False)):
                raise unsupported("unqualified import (import A.B.*)", found[1], clause)
            ref = clause.components[0] if hasattr(clause, "components") else clause
            out[key] = (dotted(ref), clause)
        return out

    def lookup(self, name: str, scope: str, pf: ParsedFile, node: Any, fallback: Any = None) -> str:
        """The full name of a class (or constant) named ``name`` inside class ``scope``."""
        first, dot, rest = name.partition(".")
        parts = scope.split(".") if scope else []
        for k in range(len(parts), -1, -1):
            here = ".".join(parts[:k])
            imported = self.imports(here).get(first)
            if imported is not None:
                return imported[0] + dot + rest
            candidate = f"{here}.{first}" if here else first
            if candidate in self.classes or candidate in self.known:
                return candidate + dot + rest
        raise unsupported(f"unknown class {name!r} (not in this source, and not an MSL class sra maps; "
                           f"see docs/modelica.md)", pf, node, fallback)


def unsupported(what: str, pf: ParsedFile, node: Any, fallback: Any = None) -> InputError:
    """The error for a construct outside the subset, at ``node`` (else ``fallback``)."""
    return InputError(f"unsupported: {what}", pf.pos(node, fallback))


def _type_name(sym) -> str:
    """The type of a declaration as written (``Rotational.Components.Inertia``)."""
    return dotted(sym.type) if not isinstance(sym.type, str) else sym.type


def arguments(mod) -> list:
    """The arguments of a class modification (none for None)."""
    return list(mod.arguments) if mod is not None else []


def split_modifier(arg, pf: ParsedFile) -> tuple[str, Any, list]:
    """(name, value expression or None, nested arguments) of one modification argument."""
    if getattr(arg, "redeclare", False):
        raise unsupported("redeclare", pf, arg)
    em = arg.value
    if type(em).__name__ != "ElementModification":
        raise unsupported(f"modification of kind {type(em).__name__}", pf, arg)
    name = dotted(em.component)
    if name.startswith("'") and name.endswith("'") and name.count("'") == 2:
        name = name[1:-1]  # a dotted parameter name written as a quoted identifier ('tyre_fl.LMUY')
    value, nested = None, []
    for m in em.modifications:
        if type(m).__name__ == "ClassModification":
            nested += arguments(m)
        else:
            value = m
    return name, value, nested


class ModelReader:
    """Reads one model class of an index into a netlist document and its SourceMap."""

    def __init__(self, index: _Index, full: str) -> None:
        self.index = index
        self.full = full
        self.cls, self.pf = index.classes[full]
        self.scope = full
        self.registry = registry()
        self.smap = SourceMap(self.pf.file)
        self.params: dict[str, Any] = {}  # the model's parameters: name -> (symbol, value node)
        self.values: dict[str, tuple] = {}
        self.overrides: dict[str, tuple] = {}  # parameter values given by the instance of a subsystem
        self.initial_params: set[str] = set()  # parameters with fixed=false
        self.connectors: dict[str, Any] = {}  # the model's own connectors
        self.exposed: dict[str, str] = {}  # connector -> the inner port it stands for
        self.stack: tuple[str, ...] = (full,)  # the classes being read, outermost first
        self.user_types: dict[str, str] = {}  # full class name -> type name
        self.aliases: dict[str, str] = {}  # MSL signal names the registry names differently

    def pos(self, node: Any, fallback: Any = None) -> SourcePos:
        return self.pf.pos(node, fallback)

    def mark(self, path: tuple, node: Any, fallback: Any = None) -> None:
        p = self.pos(node, fallback)
        self.smap.positions[path] = (p.line, p.col)
        self.smap.key_positions[path] = (p.line, p.col)

    # -- model parameters ------------------------------------------------------------------

    def unit_of(self, sym, scope: str) -> str | None:
        """The declared unit of a Real declaration (its SI type or a unit="..." modifier)."""
        unit = None
        tname = _type_name(sym)
        if tname not in _BUILTIN_TYPES:
            full = self.index.lookup(tname, scope, self.pf, sym.type, sym)
            pkg, _, short = full.rpartition(".")
            if pkg != cm.SI_PACKAGE or short not in cm.SI_UNITS:
                raise unsupported(f"declaration of type {tname!r} (Real, Integer, Boolean or "
                                   f"Modelica.Units.SI types)", self.pf, sym.type, sym)
            unit = cm.SI_UNITS[short]
        for arg in arguments(sym.class_modification):
            name, value, _ = split_modifier(arg, self.pf)
            if name != "unit":
                continue
            if not isinstance(getattr(value, "value", None), str):
                raise InputError(f"the unit of {sym.name!r} must be a string (unit=\"m/s\")", self.pos(value, arg))
            unit = value.value
            try:
                dimension_of(unit)
            except UnitError as err:
                raise InputError(f"unit of {sym.name!r}: {err}", self.pos(value, arg)) from None
        return None if unit in (None, "1") and tname in _BUILTIN_TYPES else unit

    def lookup_value(self, name: str, node: Any) -> tuple:
        if name in self.overrides:
            return self.overrides[name]
        imported = self.index.imports(self.scope).get(name)
        full = imported[0] if imported is not None else name
        if full in cm.CONSTANTS:
            value, unit = cm.CONSTANTS[full]
            return value, _dim(unit)
        if name in self.values:
            if self.values[name] is None:
                raise Unsupported(f"parameter {name!r} depends on itself", node)
            return self.values[name]
        if name not in self.params:
            raise Unsupported(f"reference to {name!r} (only the model's parameters and Modelica.Constants)", node)
        if name in self.initial_params:
            raise Unsupported(f"parameter {name!r} is computed at initialization and cannot be used here", node)
        sym, expr = self.params[name]
        if expr is None:
            raise Unsupported(f"parameter {name!r} without a value", sym)
        self.values[name] = None
        value, dim = evaluate(expr, self.lookup_value)
        unit = self.unit_of(sym, self.scope)
        declared = dimension_of(unit) if unit else None
        if declared is not None and dim is not None and dim != declared:
            raise Unsupported(f"unit mismatch: parameter {name!r} is declared in {unit} but its value is not", expr)
        self.values[name] = (value, declared if declared is not None else dim)
        return self.values[name]

    def param_value(self, name: str, node: Any) -> tuple:
        try:
            return self.lookup_value(name, node)
        except Unsupported as err:
            raise unsupported(err.message, self.pf, err.node, node) from None

    def value(self, expr: Any) -> tuple:
        try:
            return evaluate(expr, self.lookup_value)
        except Unsupported as err:
            raise unsupported(err.message, self.pf, err.node, expr) from None

    # -- the model -------------------------------------------------------------------------

    def read(self) -> Netlist:
        return to_netlist(self.document(), self.smap)

    def document(self) -> dict[str, Any]:
        """The netlist document of the class (positions go into ``self.smap``)."""
        cls = self.cls
        self.refuse_sections(cls, "model", initial=True)
        for ext in cls.extends:
            name = self.index.lookup(dotted(ext.component), self.scope, self.pf, ext.component)
            if not name.startswith(cm.ICON_PREFIX):
                raise unsupported(f"extends {name} in a model (only Modelica.Icons.* here; a component "
                                   f"type extends an MSL partial)", self.pf, ext.component, ext)
        components, instances, observed = [], [], []
        for sym in cls.symbols.values():
            if "output" in sym.prefixes and not self.connector_domain(sym):
                observed.append(sym)  # checked once the components are known
                continue
            self.refuse_symbol(sym)
            if "parameter" in sym.prefixes or "constant" in sym.prefixes:
                value = None
                for arg in arguments(sym.class_modification):
                    name, v, _ = split_modifier(arg, self.pf)
                    if name == "value":
                        value = v
                    elif name == "fixed" and v is not None and getattr(v, "value", True) is False:
                        self.initial_params.add(sym.name)  # computed by an initial equation
                self.params[sym.name] = (sym, value)
            elif self.connector_domain(sym) is not None:
                self.connectors[sym.name] = sym  # the model's own connector: exposed by a subsystem
            else:
                instances.append(sym)
        for name, (sym, expr) in self.params.items():
            if expr is not None:  # every parameter is checked, used or not
                self.param_value(name, sym)
        types: list[dict] = []
        subsystems: list[dict] = []
        for sym in instances:
            full = self.class_of(sym)
            if full in self.index.classes and is_composed(self.index, full):
                subsystems.append(self.subsystem(sym, full, len(subsystems)))
            else:
                components.append(self.component(sym, len(components), types))
        doc: dict[str, Any] = {"sra": FORMAT_VERSION, "model": self.full.rpartition(".")[2]}
        if cls.comment:
            doc["description"] = cls.comment
        if types:
            doc["types"] = types
        doc["components"] = [c for c, _ in components]
        self.initial_equations(cls, components)
        from sra_aug.netlist.modelica.outputs import Outputs

        infos = {c["name"]: info for c, info in components}
        outputs = Outputs(self, observed)
        own = [eq for eq in cls.equations if outputs.equation(eq)]  # the equations defining the outputs
        self.aliases.update(outputs.aliases(infos))
        for comp, info in components:
            self.msl_names(comp["name"], info)
        infos.update({sub["name"]: {"subsystem": sub} for sub in subsystems})
        doc["connections"] = self.connections(cls, infos, {id(eq) for eq in own})
        if subsystems:
            doc["subsystems"] = subsystems
        experiment = self.experiment(cls)
        outputs = self.recorded(cls, experiment)
        if experiment:
            doc["experiment"] = experiment
        if outputs:
            doc["outputs"] = outputs
        if self.aliases:
            doc["aliases"] = dict(self.aliases)
        self.mark((), cls)
        return doc

    def class_of(self, sym) -> str | None:
        """The full class name of an instance (None for a built-in type)."""
        tname = _type_name(sym)
        return None if tname in _BUILTIN_TYPES else self.index.lookup(tname, self.scope, self.pf, sym.type, sym)

    def connector_domain(self, sym) -> str | None:
        full = self.class_of(sym)
        return cm.CONNECTORS.get(full) if full is not None else None

    def subsystem(self, sym, full: str, j: int) -> dict[str, Any]:
        from sra_aug.netlist.modelica.composed import read_subsystem

        return read_subsystem(self, sym, full, ("subsystems", j))

    def refuse_sections(self, cls, what: str, initial: bool = False) -> None:
        if cls.statements or cls.initial_statements:
            raise unsupported(f"algorithm section in {what} {cls.name!r}", self.pf, cls)
        if cls.initial_equations and not initial:
            raise unsupported(f"initial equation section in {what} {cls.name!r}", self.pf,
                               cls.initial_equations[0], cls)
        if cls.functions:
            raise unsupported(f"functions ({', '.join(cls.functions)})", self.pf, cls)
        for name, inner in cls.classes.items():
            raise unsupported(f"class {name!r} declared inside {what} {cls.name!r}", self.pf, inner, cls)

    def refuse_symbol(self, sym) -> None:
        if any(d is not None and getattr(d, "value", None) is not None for row in sym.dimensions for d in row):
            raise unsupported(f"array declaration {sym.name!r}", self.pf, sym)
        if sym.replaceable:
            raise unsupported(f"replaceable {sym.name!r}", self.pf, sym)
        if id(sym) in self.pf.conditional:
            raise unsupported(f"conditional declaration {sym.name!r} (... if condition)", self.pf, sym)
        if sym.inner or sym.outer:
            raise unsupported(f"inner/outer {sym.name!r}", self.pf, sym)
        for prefix in ("input", "output", "flow", "stream", "discrete"):
            if prefix in sym.prefixes:
                raise unsupported(f"{prefix} declaration {sym.name!r} in a model", self.pf, sym)

    def declare_user_type(self, full: str, types: list[dict], sym) -> None:
        """Read the user type of class ``full`` and register it now, with its counterpart (the
        type an instance of a marked counterpart class needs; the netlist load registers it again)."""
        from sra_aug.netlist.model import UserType
        from sra_aug.netlist.user_types import install

        name = self.user_type(full, types)
        install([UserType(**next(t for t in types if t["name"] == name))], lambda path: self.pos(sym))

    def table_call(self, call) -> list[list[float]]:
        """The rows a table function of :data:`msl_functions.FUNCTIONS` returns for this call
        (arguments by position and by name, each checked against the input's unit)."""
        from sra_aug.netlist.modelica.msl_functions import FUNCTIONS

        name = dotted(call.operator)
        full = self.index.lookup(name, self.scope, self.pf, call)
        fn = FUNCTIONS.get(full)
        if fn is None:
            raise Unsupported(f"function call {name}(...) (the reader evaluates no Modelica functions but "
                              f"{', '.join(FUNCTIONS)})", call)
        given = list(zip((n for n, _ in fn.inputs), call.operands)) + self.pf.named.get(id(call), [])
        units = dict(fn.inputs)
        args = dict(fn.defaults)
        seen: set[str] = set()
        for arg, node in given:
            if arg not in units or arg in seen:
                raise Unsupported(f"argument {arg!r} of {name} (its inputs, each once: {', '.join(units)})", node)
            seen.add(arg)
            value, dim = evaluate(node, self.lookup_value)
            if not isinstance(value, float) or (dim is not None and units[arg] and dim != dimension_of(units[arg])):
                raise Unsupported(f"argument {arg!r} of {name}: a number in {units[arg] or '1'}", node)
            args[arg] = value
        missing = [n for n in units if n not in args]
        if missing:
            raise Unsupported(f"{name} without its input {missing[0]!r}", call)
        try:
            return fn.rows(**args)
        except ValueError as err:
            raise Unsupported(f"{name}: {err}", call) from None

    def msl_names(self, name: str, info: dict) -> None:
        """Aliases for the signals of an MSL instance that the registry type names differently
        (``speedSensor.w`` -> ``speedSensor.y``, ``wheel.flangeR.phi`` -> ``wheel.flange_a.phi``),
        so that results carry the names a Modelica tool writes."""
        mapping: cm.MslClass = info["mapping"]
        rtype = info["rtype"]
        for msl, lib in mapping.ports.items():
            port = next((p for p in rtype.ports if p.name == lib), None)
            if port is None:
                continue
            if DOMAINS[port.domain].is_signal:
                if not any(v.name == msl for v in rtype.variables):  # SignalCurrent's input i is its current i
                    self.aliases[f"{name}.{msl}"] = f"{name}.{lib}"
            else:
                for var in port.variables():
                    self.aliases[f"{name}.{msl}.{var.partition('.')[2]}"] = f"{name}.{var}"
        for msl, lib in mapping.variables.items():
            self.aliases[f"{name}.{msl}"] = f"{name}.{lib}"
        ports = {p.name for p in rtype.ports}
        for msl in mapping.vectors:  # the elements of an array connector: lossTable.y[1] -> lossTable.y1
            k = 1
            while mapping.element(msl, k) in ports:
                self.aliases[f"{name}.{msl}[{k}]"] = f"{name}.{mapping.element(msl, k)}"
                k += 1

    # -- components ------------------------------------------------------------------------

    def component(self, sym, i: int, types: list[dict]) -> tuple[dict, dict]:
        tname = _type_name(sym)
        path = ("components", i)
        self.mark(path, sym)
        self.mark(path + ("name",), sym)
        self.mark(path + ("type",), sym.type, sym)
        if tname in _BUILTIN_TYPES:
            raise unsupported(f"variable {sym.name!r} in a model (equations belong in a component type)",
                               self.pf, sym)
        full = self.index.lookup(tname, self.scope, self.pf, sym.type, sym)
        marked = generated_type(self.index, full, self.registry) if full in self.index.classes else None
        if full in cm.CLASSES:
            mapping = cm.CLASSES[full]
            rtype = self.registry[mapping.type]
        elif marked is not None:
            mapping, base = marked
            if base is not None:  # the counterpart of a user type: declared with it
                self.declare_user_type(self.index.lookup(base, self.scope, self.pf, sym.type, sym), types, sym)
            rtype = self.registry[mapping.type]
        elif full in self.index.classes:
            mapping = cm.MslClass(self.user_type(full, types))
            rtype = _PendingType(next(t for t in types if t["name"] == mapping.type))
        else:
            raise unsupported(f"class {full} (sra has no counterpart; see docs/modelica.md)", self.pf, sym.type, sym)
        name = split_ref(sym.name)[0]
        if not _COMPONENT_NAME.fullmatch(name) or sym.name == "time":
            raise unsupported(f"component name {sym.name!r} (a name, or a quoted dotted path of names as sra writes "
                              f"them; not time, Modelica's built-in variable, which 'time' is not)", self.pf, sym)
        comp: dict[str, Any] = {"name": name, "type": mapping.type}
        params: dict[str, Any] = dict(mapping.fixed)
        starts: dict[str, dict] = {}  # "init" and "guess": start values by variable
        info = {"mapping": mapping, "support": False, "sym": sym, "params": params, "rtype": rtype}
        chosen = {name: c.default for name, c in mapping.choices.items()}
        for arg in arguments(sym.class_modification):
            name, value, nested = split_modifier(arg, self.pf)
            if name in mapping.choices:
                chosen[name] = self.choice(sym, mapping, name, value, arg)
                continue
            self.modifier(sym, info, name, value, nested, arg, starts, path)
        for name, literal in chosen.items():
            for var, v in mapping.choices[name].starts[literal].items():
                starts.setdefault("init", {}).setdefault(var, v)
        for target, (source, factor) in mapping.derived.items():
            if source in params and target not in params:
                params[target] = factor * params[source]
        if params:
            comp["params"] = params
        comp.update(starts)
        return comp, info

    def modifier(self, sym, info: dict, name: str, value, nested: list, arg, starts: dict, path: tuple) -> None:
        mapping: cm.MslClass = info["mapping"]
        rtype = info["rtype"]
        if mapping.support is not None and name == "useSupport":
            flag, _ = self.value(value)
            if not isinstance(flag, bool):
                raise unsupported(f"{name} takes true or false", self.pf, value, arg)
            info["support"] = flag
            if not rtype.has_parameter("useSupport"):
                return
        if name in mapping.flags:
            flag, _ = self.value(value)
            if flag != mapping.flags[name]:
                raise unsupported(f"{name}={str(flag).lower()} on {sym.name!r} ({rtype.name} has the behaviour of "
                                   f"{name}={str(mapping.flags[name]).lower()})", self.pf, arg, sym)
            return
        if name in mapping.vectors and type(value).__name__ == "Array":
            name, value = self.vector_element(sym, mapping, name, value)
        local = mapping.params.get(name, name)
        if rtype.has_parameter(local):
            p = rtype.parameter(local)
            if nested and p.kind in ("table", "matrix", "choice"):
                raise unsupported(f"attributes of parameter {name!r}", self.pf, arg, sym)
            if p.kind in ("table", "matrix"):
                try:
                    rows = (self.table_call(value) if type(value).__name__ == "Expression"
                            and not isinstance(value.operator, str) else table(value, self.lookup_value))
                except Unsupported as err:
                    raise unsupported(err.message, self.pf, err.node, value) from None
                info["params"][local] = rows
                self.mark(path + ("params", local), value, arg)
                return
            if p.kind == "choice" and type(value).__name__ == "ComponentRef":  # an enumeration literal
                enum, _, literal = self.index.lookup(dotted(value), self.scope, self.pf, value, arg).rpartition(".")
                if literal not in cm.ENUMERATIONS.get(enum, ()) or literal not in p.choices:
                    raise unsupported(f"{name}={dotted(value)} ({rtype.name} takes {', '.join(p.choices)} of "
                                      f"{enum or 'an MSL enumeration'})", self.pf, value, arg)
                info["params"][local] = literal
                self.mark(path + ("params", local), value, arg)
                return
            v, dim = self.value(value)
            if nested:
                self.parameter_bounds(sym, name, v, nested, arg)
            if p.kind == "real" and not isinstance(v, float):
                raise InputError(f"component {sym.name!r}: parameter {name!r} takes a number, got {v!r}",
                                 self.pos(value, arg))
            # A parameter without a unit takes any value, as an MSL Real does (Blocks are unit-free).
            if p.kind == "real" and dim is not None and p.unit and dim != dimension_of(p.unit):
                raise InputError(f"component {sym.name!r}: unit mismatch: parameter {name!r} is in "
                                 f"{p.unit or '1'}, the value given is not", self.pos(value, arg))
            if p.kind == "integer" and isinstance(v, float) and v.is_integer():
                v = int(v)
            info["params"][local] = v
            self.mark(path + ("params", local), value, arg)
            return
        var = mapping.variables.get(name, name)
        if var in _init_units(rtype):
            if value is not None:
                raise unsupported(f"a binding equation for variable {name!r}", self.pf, value, arg)
            self.start(sym, rtype, var, nested, arg, starts, path)
            return
        if value is None and nested and not rtype.has_parameter(name.partition(".")[0]):
            # ``limiter(u(start=0))``: modifiers of an inner block are those of its names
            # (``limiter.u``), which the registry type has where it keeps the inner variable
            for sub in nested:
                inner, v, deeper = split_modifier(sub, self.pf)
                self.modifier(sym, info, f"{name}.{inner}", v, deeper, sub, starts, path)
            return
        if "." in name:
            raise unsupported(f"modifier {name!r} of an inner block of {sym.name!r} ({rtype.name} has no "
                              f"parameter or variable {name!r})", self.pf, arg, sym)
        if name == "stateSelect" and type(value).__name__ == "ComponentRef" \
                and dotted(value) in {f"StateSelect.{s}" for s in _STATE_SELECT}:
            return  # MSL's hint to a tool's state selection (PartialCompliantWithRelativeStates): changes no result
        known = sorted({*(k for k, v in mapping.params.items()), *(p.name for p in rtype.parameters
                                                                  if p.name not in mapping.params.values())})
        raise InputError(f"component {sym.name!r}: unknown modifier {name!r} ({rtype.name} has parameters "
                         f"{', '.join(known) or 'none'})", self.pos(arg, sym))

    def choice(self, sym, mapping: cm.MslClass, name: str, value, arg) -> str:
        """The literal of an MSL enumeration parameter that the class map turns into start values
        (:attr:`classmap.MslClass.choices`)."""
        choice = mapping.choices[name]
        literals = choice.starts
        if type(value).__name__ != "ComponentRef":
            raise unsupported(f"{name} on {sym.name!r} takes an enumeration literal", self.pf, arg, sym)
        enum, _, literal = self.index.lookup(dotted(value), self.scope, self.pf, value, arg).rpartition(".")
        if enum != choice.enumeration or literal not in literals:
            raise unsupported(f"{name}={dotted(value)} on {sym.name!r} ({mapping.type} takes "
                              f"{', '.join(literals)})", self.pf, value, arg)
        return literal

    def vector_element(self, sym, mapping: cm.MslClass, name: str, value) -> tuple[str, Any]:
        """``deltaq={driveAngle}``: the one element of an MSL array parameter that the registry
        type has as a scalar, (its registry name, its expression)."""
        if any(type(v).__name__ == "Array" for v in value.values) or len(value.values) != 1 \
                or mapping.element(name, 1) is None:
            raise unsupported(f"{name} with {len(value.values)} elements on {sym.name!r} ({mapping.type} takes "
                              f"one)", self.pf, value)
        return mapping.element(name, 1), value.values[0]

    def parameter_bounds(self, sym, name: str, value, nested: list, arg) -> None:
        """``p(min=a, max=b) = v``: the bounds a modifier puts on a parameter's declaration
        (MSL's ChuaCircuit: ``Ga(min=-1) = -0.757576``) are checked on the value, not kept."""
        for sub in nested:
            attr, bound, _ = split_modifier(sub, self.pf)
            if attr not in ("min", "max"):
                raise unsupported(f"attribute {attr!r} of parameter {name!r}", self.pf, sub, arg)
            limit, _ = self.value(bound)
            if not isinstance(limit, float) or not isinstance(value, float):
                raise InputError(f"component {sym.name!r}: {name}({attr}=...) takes numbers", self.pos(sub, arg))
            if (value < limit) if attr == "min" else (value > limit):
                raise InputError(f"component {sym.name!r}: parameter {name!r} = {value:g} violates its "
                                 f"{attr}={limit:g}", self.pos(sub, arg))

    def start(self, sym, rtype, var: str, nested: list, arg, starts: dict, path: tuple) -> None:
        """``x(start=v, fixed=true)``: a start value (``init``); ``x(start=v)``: a guess, which the
        engine uses as a Modelica tool does (docs/modelica.md); ``x(fixed=true)``: the default."""
        start, fixed = None, False
        for sub in nested:
            attr, v, _ = split_modifier(sub, self.pf)
            if attr == "start":
                start = self.value(v)
                if not isinstance(start[0], float):
                    raise InputError(f"component {sym.name!r}: the start value of {var!r} takes a number, got "
                                     f"{start[0]!r}", self.pos(v, sub))
            elif attr == "fixed":
                fixed, _ = self.value(v)
                if not isinstance(fixed, bool):
                    raise InputError(f"component {sym.name!r}: fixed takes true or false", self.pos(v, sub))
            elif attr not in _IGNORED_ATTRIBUTES:
                raise unsupported(f"attribute {attr!r} of {sym.name}.{var}", self.pf, sub, arg)
        default = _start_of(rtype, var)
        value, dim = start if start is not None else (default, None)
        unit = _init_units(rtype)[var]
        if dim is not None and unit and dim != dimension_of(unit):
            raise InputError(f"component {sym.name!r}: unit mismatch: start value of {var!r} is not in {unit}",
                             self.pos(arg, sym))
        if fixed or value != default:
            key = "init" if fixed else "guess"
            starts.setdefault(key, {})[var] = value
            self.mark(path + (key, var), arg, sym)

    # -- initial equations -----------------------------------------------------------------

    def initial_equations(self, cls, components: list[tuple[dict, dict]]) -> None:
        """``comp.x = expr`` gives a fixed start value; ``p = expr`` computes a fixed=false
        parameter from parameters and fixed start values. Nothing else is mapped."""
        by_name = {c["name"]: (c, info) for c, info in components}
        done: set[str] = set()

        def known(name: str, node: Any) -> tuple:
            head, dot, rest = split_ref(name)
            if dot and head in by_name:
                comp, info = by_name[head]
                mapping, rtype = info["mapping"], info["rtype"]
                local = mapping.params.get(rest, rest)
                if local in comp.get("params", {}):
                    return comp["params"][local], _dim(rtype.parameter(local).unit)
                if rtype.has_parameter(local) and rtype.parameter(local).default is not None:
                    return rtype.parameter(local).default, _dim(rtype.parameter(local).unit)
                var = mapping.variables.get(rest, rest)
                if var in comp.get("init", {}):
                    return comp["init"][var], _dim(_init_units(rtype)[var])
                raise Unsupported(f"{name!r} is not a parameter or a fixed start value", node)
            if name in done:
                return self.values[name]
            return self.lookup_value(name, node)

        for k, eq in enumerate(cls.initial_equations):
            left = eq.left if type(eq).__name__ == "Equation" else None
            derivative = type(left).__name__ == "Expression" and left.operator == "der" and len(left.operands) == 1
            if derivative:
                left = left.operands[0]  # der(comp.x) = expr: the start value of x's derivative
            if type(left).__name__ != "ComponentRef":
                raise unsupported("initial equation other than name = expression or der(name) = expression",
                                  self.pf, eq)
            target = dotted(left)
            try:
                value, dim = evaluate(eq.right, known)
            except Unsupported as err:
                raise unsupported(f"initial equation: {err.message}", self.pf, err.node, eq) from None
            head, dot, rest = split_ref(target)
            if not dot and target in self.initial_params and target not in done and not derivative:
                unit = self.unit_of(self.params[target][0], self.scope)
                if unit and dim is not None and dim != dimension_of(unit):
                    raise unsupported(f"unit mismatch: {target!r} is in {unit}", self.pf, eq.right, eq)
                self.values[target] = (value, dim)
                done.add(target)
                continue
            if dot and head in by_name:
                comp, info = by_name[head]
                var = info["mapping"].variables.get(rest, rest)
                units = _init_units(info["rtype"])
                key = f"der({var})" if derivative else var
                if var in units and key not in comp.get("init", {}):
                    unit = (f"{units[var]}/s" if units[var] else "1/s") if derivative else units[var]
                    if dim is not None and unit and dim != dimension_of(unit):
                        raise unsupported(f"unit mismatch: {key} of {head} is in {unit}", self.pf, eq.right, eq)
                    comp.setdefault("init", {})[key] = value
                    self.mark(("components", list(by_name).index(head), "init", key), eq)
                    continue
            raise unsupported(f"initial equation for {target!r} (a start value of a component variable not "
                               f"fixed already, or a parameter with fixed=false)", self.pf, eq)
        left = sorted(self.initial_params - done)
        if left:
            raise unsupported(f"parameter {left[0]!r} has fixed=false but no initial equation",
                               self.pf, self.params[left[0]][0])

    # -- connections -----------------------------------------------------------------------

    def connections(self, cls, infos: dict[str, dict], taken: set[int]) -> list[list[str]]:
        """The nodes of the connect equations (``taken``: the ids of the equations read already,
        those of the model's outputs)."""
        parent: dict[str, str] = {}
        order: list[str] = []
        where: dict[str, Any] = {}
        supports: set[str] = set()
        defaults: list = []  # `blk.u = default` equations of unconnected inputs

        def find(x: str) -> str:
            while parent[x] != x:
                parent[x] = parent[parent[x]]
                x = parent[x]
            return x

        for eq in cls.equations:
            kind = type(eq).__name__
            if id(eq) in taken:
                continue
            if kind == "Equation" and self.input_default(eq, infos):
                defaults.append(eq)
                continue
            if kind != "ConnectClause":
                what = {"Equation": "equation other than connect in a model (a law belongs in a component type)",
                        "ForEquation": "for loop", "WhenEquation": "when clause", "IfEquation": "if equation"}
                raise unsupported(what.get(kind, f"{kind} in a model"), self.pf, eq)
            ends = []
            for ref in (eq.left, eq.right):
                text, is_support = self.port_ref(ref, infos, eq)
                if is_support:
                    supports.add(text)
                if text not in parent:
                    parent[text] = text
                    order.append(text)
                    where[text] = eq
                ends.append(text)
            if ends[0] == ends[1]:
                raise InputError(f"connect: {dotted(eq.left)!r} is connected to itself", self.pos(eq))
            parent[find(ends[0])] = find(ends[1])
        for eq in defaults:
            head, _, port = split_ref(dotted(eq.left))
            if f"{head}.{infos[head]['mapping'].ports.get(port, port)}" in parent:
                raise unsupported(f"input {dotted(eq.left)} given by an equation and by a connection", self.pf, eq)
        groups: dict[str, list[str]] = {}
        for ref in order:
            groups.setdefault(find(ref), []).append(ref)
        out = []
        for refs in groups.values():
            # A connect to a disabled conditional connector (useSupport=false) is removed, as
            # Modelica says; an enabled one must sit on a fixed flange at 0.
            if any(r in supports and infos[r.rpartition(".")[0]]["support"] and not _moving(infos, r) for r in refs):
                self.check_support_node(refs, supports, infos, where)
            refs = [r for r in refs
                    if r not in supports or (infos[r.rpartition(".")[0]]["support"] and _moving(infos, r))]
            own = [r for r in refs if r in self.connectors]
            if own:
                inner = [r for r in refs if r not in self.connectors]
                if not inner:
                    raise unsupported(f"connector {own[0]!r} joined to no component", self.pf, where[own[0]])
                for r in own:
                    self.exposed[r] = inner[0]
                refs = inner
            if len(refs) >= 2:
                k = len(out)
                self.mark(("connections", k), where[refs[0]])
                for j, r in enumerate(refs):
                    self.mark(("connections", k, j), where[r])
                out.append(refs)
        return out

    def input_default(self, eq, infos: dict[str, dict]) -> bool:
        """True for ``blk.u = <its default>`` on a signal input that has a default: what a netlist
        means by leaving that input unconnected (Modelica inputs have no defaults, so the writer
        writes it). Connected as well, the input is given twice (refused in connections())."""
        if type(eq.left).__name__ != "ComponentRef":
            return False
        head, _, port = split_ref(dotted(eq.left))
        info = infos.get(head)
        if info is None or "mapping" not in info or not hasattr(info["rtype"], "port"):
            return False
        found = next((p for p in info["rtype"].ports if p.name == info["mapping"].ports.get(port, port)), None)
        if found is None or found.causality != "input" or found.default is None:
            return False
        value, _ = self.value(eq.right)
        return value == found.default

    def port_ref(self, ref, infos: dict[str, dict], eq) -> tuple[str, bool]:
        try:
            text, subscripts = subscripted(ref)
        except Unsupported as err:
            raise unsupported(f"connect: {err.message}", self.pf, eq) from None
        head, dot, port = split_ref(text)
        if subscripts:
            return self.element_ref(text, subscripts, infos, eq), False
        if not dot:
            if text in self.connectors:
                return text, False
            raise InputError(f"connect: unknown connector {text!r}", self.pos(eq))
        if "." in port:
            raise unsupported(f"connection to {text!r} (a connector inside a component's connector)", self.pf, eq)
        info = infos.get(head)
        if info is None:
            raise InputError(f"connect: unknown component {head!r} in {text!r}", self.pos(eq))
        if "subsystem" in info:
            exposed = info["subsystem"].get("expose", {})
            if port not in exposed:
                raise InputError(f"connect: {head!r} has no connector {port!r} (it has {', '.join(exposed) or 'none'})",
                                 self.pos(eq))
            return text, False
        mapping: cm.MslClass = info["mapping"]
        if mapping.support is not None and port == mapping.support:
            return text, True
        local = mapping.ports.get(port, port)
        names = [p.name for p in info["rtype"].ports]
        if local not in names:
            msl = [next((k for k, v in mapping.ports.items() if v == n), n) for n in names]
            raise InputError(f"connect: {head!r} has no connector {port!r} (it has {', '.join(msl)})", self.pos(eq))
        return f"{head}.{local}", False

    def element_ref(self, text: str, subscripts: tuple[int, ...], infos: dict[str, dict], eq) -> str:
        """``lossTable.y[1]``: an element of an MSL array connector, the registry port that the
        class map names for it (:attr:`classmap.MslClass.vectors`)."""
        head, _, port = split_ref(text)
        info = infos.get(head)
        where = f"{text}[{', '.join(map(str, subscripts))}]"
        if info is None or "mapping" not in info:
            raise InputError(f"connect: unknown component {head!r} in {where!r}", self.pos(eq))
        mapping, ports = info["mapping"], {p.name for p in info["rtype"].ports}
        local = mapping.element(port, subscripts[0]) if len(subscripts) == 1 else None
        if local is None or local not in ports:
            arrays = [n for n in mapping.vectors if mapping.element(n, 1) in ports]
            raise unsupported(f"connection to {where!r} ({info['rtype'].name} has no such element; its array "
                              f"connectors: {', '.join(arrays) or 'none'})", self.pf, eq)
        return f"{head}.{local}"

    def check_support_node(self, refs: list[str], supports: set[str], infos: dict[str, dict], where) -> None:
        for r in refs:
            if r in supports:
                continue
            head = r.rpartition(".")[0]
            info = infos[head]
            offset_name = _FIXED_TYPES.get(info["mapping"].type)
            if offset_name is not None and float(info["params"].get(offset_name, 0.0)) == 0.0:
                return
        first = next(r for r in refs if r in supports)
        raise unsupported(f"support connector {first!r} not connected to a fixed flange at position 0 "
                           f"(sra's types have their support fixed at 0)", self.pf, where[first])

    # -- experiment ------------------------------------------------------------------------

    def experiment(self, cls) -> dict[str, Any]:
        out: dict[str, Any] = {}
        for arg in arguments(cls.annotation):
            em = arg.value
            if type(em).__name__ != "ElementModification" or dotted(em.component) != "experiment":
                continue
            for m in em.modifications:
                for sub in arguments(m) if type(m).__name__ == "ClassModification" else []:
                    name, value, _ = split_modifier(sub, self.pf)
                    key = _EXPERIMENT.get(name)
                    if key is None:
                        continue  # tool-specific settings (__Dymola_Algorithm ...)
                    v, _ = self.value(value)
                    if not isinstance(v, float):
                        raise InputError(f"experiment({name}=...) takes a number, got {v!r}", self.pos(value, sub))
                    out[key] = v
                    self.mark(("experiment", key), sub, cls)
        return out

    def recorded(self, cls, experiment: dict[str, Any]) -> list[str]:
        """The signals to record, from ``annotation(__sra(outputs={"C1.v", ...}))``, and into
        ``experiment`` the settings of ``__sra(solver="LSODA", atol=1e-6, maxStep=0.01,
        init="steady")`` (the export of a netlist with them); any other entry is refused."""
        from sra_aug.netlist.modelica.generated import EXPERIMENT, VENDOR

        out: list[str] = []
        for arg in arguments(cls.annotation):
            em = arg.value
            if type(em).__name__ != "ElementModification" or dotted(em.component) != VENDOR:
                continue
            for m in em.modifications:
                for sub in arguments(m) if type(m).__name__ == "ClassModification" else []:
                    name, value, _ = split_modifier(sub, self.pf)
                    if name in EXPERIMENT:
                        experiment[EXPERIMENT[name]], _ = self.value(value)
                        self.mark(("experiment", EXPERIMENT[name]), sub, cls)
                        continue
                    items = getattr(value, "values", None)
                    if name != "outputs" or items is None or not all(isinstance(getattr(v, "value", None), str)
                                                                     for v in items):
                        raise unsupported(f"{VENDOR}({name}=...) on a model (only outputs={{\"name\", ...}}, "
                                          f"{', '.join(EXPERIMENT)})",
                                          self.pf, sub, cls)
                    out += [v.value for v in items]
                    self.mark(("outputs",), sub, cls)
        return out

    # -- user-defined types ----------------------------------------------------------------

    def user_type(self, full: str, types: list[dict]) -> str:
        from sra_aug.netlist.modelica.usertype import read_user_type

        if full in self.user_types:
            return self.user_types[full]
        name = full.rpartition(".")[2]
        if any(t["name"] == name for t in types):
            raise unsupported(f"two component models named {name!r}", *self.index.classes[full][::-1])
        rec = read_user_type(self.index, full, len(types), self.smap)
        types.append(rec)
        self.user_types[full] = name
        return name


def _moving(infos: dict[str, dict], ref: str) -> bool:
    """The support connector ``ref`` is a port of its registry type (which then has useSupport):
    enabled, it is connected as it stands and may move."""
    info = infos[ref.rpartition(".")[0]]
    return info["rtype"].has_parameter("useSupport")


def generated_type(index: _Index, full: str, reg) -> tuple[cm.MslClass, str | None] | None:
    """(the library type and structural values a class written by sra stands for, the class of
    the user type it is the counterpart of), from its vendor annotation ``__sra(typeName=...,
    structural(...), digest=...)`` (:mod:`.generated`); None for a class without one. A class
    changed after it was written is refused."""
    from sra_aug.netlist.modelica import generated

    cls, pf = index.classes[full]
    mark = next((arg for arg in arguments(cls.annotation) if type(arg.value).__name__ == "ElementModification"
                 and dotted(arg.value.component) == generated.VENDOR), None)
    if mark is None:
        return None
    entries: dict[str, Any] = {}
    structural: dict[str, Any] = {}
    for sub in arguments(next((m for m in mark.value.modifications if type(m).__name__ == "ClassModification"), None)):
        name, value, nested = split_modifier(sub, pf)
        if name in generated.MODEL_ENTRIES:
            entries[name] = None
        elif name == "structural":
            for arg in nested:
                key, v, _ = split_modifier(arg, pf)
                try:  # a structural matrix (a table that selects equations), else a literal
                    structural[key] = table(v, _no_names) if type(v).__name__ == "Array" else getattr(v, "value", None)
                except Unsupported as err:
                    raise unsupported(err.message, pf, err.node, arg) from None
        else:
            entries[name] = getattr(value, "value", None)
    if not structural and set(entries) <= generated.MODEL_ENTRIES:
        return None  # the mark of a model (its recorded signals), not of a generated class
    type_name, written, base = entries.get("typeName"), entries.get("digest"), entries.get("userType")
    if not isinstance(type_name, str) or not isinstance(written, str):
        raise unsupported(f"{generated.VENDOR} annotation of {cls.name!r} without typeName and digest", pf, mark)
    if base is None and type_name not in reg.names():
        raise unsupported(f"class {cls.name!r} stands for {type_name}, which sra does not have here", pf, mark)
    start = pf.positions.get(id(cls))
    lines = generated.class_lines(pf.text, start[0], cls.name) if start is not None else None
    if lines is None or generated.digest(*lines) != written:
        raise unsupported(f"class {cls.name!r} was changed after sra wrote it as {type_name} (its digest differs); "
                          f"a law of your own belongs in a model extending an MSL partial", pf, mark)
    return cm.MslClass(type_name, fixed=structural), base if isinstance(base, str) else None


def _no_names(name: str, node: Any) -> tuple:
    raise Unsupported(f"a name ({name!r}) in a value written by sra", node)


def is_composed(index: _Index, full: str) -> bool:
    """True for a user model that is not a component type (it extends no MSL partial and is
    not a class sra generated for a library type)."""
    cls, pf = index.classes[full]
    if generated_type(index, full, registry()) is not None:
        return False
    for ext in cls.extends:
        try:
            if index.lookup(dotted(ext.component), full, pf, ext.component) in cm.PARTIALS:
                return False
        except InputError:
            return False  # reported where the class is read as a type
    return True


def _dim(unit: str):
    """The dimension of a registry unit, None (free) for a unit-less one."""
    return dimension_of(unit) if unit else None


class _PendingType:
    """What modifier checks need of a user type not built yet: its declared names and units."""

    def __init__(self, rec: dict) -> None:
        from sra_aug.netlist.user_types import partials

        self.rec = rec
        self.name = rec["name"]
        base = partials().get(rec["extends"])
        self.ports = base.ports if base is not None else ()

    def has_parameter(self, name: str) -> bool:
        return name in self.rec.get("parameters", {})

    def parameter(self, name: str):
        from sra_aug.library.types import Parameter

        p = self.rec["parameters"][name]
        return Parameter(name, p.get("unit", ""), p.get("default"), name)

    @property
    def parameters(self):
        return [self.parameter(n) for n in self.rec.get("parameters", {})]


def _init_units(t) -> dict[str, str]:
    """Unit of every variable a start value may be given for (variables and port variables)."""
    if isinstance(t, _PendingType):
        return {n: v.get("unit", "") for n, v in t.rec.get("variables", {}).items()}
    out = {v.name: v.unit for v in t.variables}
    for port in t.ports:
        d = DOMAINS[port.domain]
        if d.is_signal:
            out[port.name] = ""  # a signal's start (the vehicle's speed output vx), as the netlist has it
        else:
            out[f"{port.name}.{d.across}"] = d.across_unit
            out[f"{port.name}.{d.through}"] = d.through_unit
    return out


def _start_of(t, var: str) -> float:
    if isinstance(t, _PendingType):
        return float(t.rec["variables"][var].get("start", 0.0))
    return next((v.start for v in t.variables if v.name == var), 0.0)


def _listing(names: list[str], most: int = 10) -> str:
    """Names for a message, the first ``most`` of them."""
    more = f" and {len(names) - most} more" if len(names) > most else ""
    return (", ".join(names[:most]) or "none") + more


def select(index: _Index, model: str | None, file: str) -> str:
    """The full name of the model class to read: ``model`` (full or trailing name) or the only one."""
    models = [n for n, (c, _) in index.classes.items() if c.type in ("model", "block") and not c.partial]
    if model is not None:
        found = [n for n in models if n == model or n.endswith("." + model)]
        other = next((c for n, (c, _) in index.classes.items() if n == model or n.endswith("." + model)), None)
        if not found and other is not None:
            raise InputError(f"{file}: {model!r} is a {'partial ' if other.partial else ''}{other.type}, not a model "
                             f"(models here: {_listing(models)})", option_pos("--model"))
        if len(found) != 1:
            what = "no" if not found else "more than one"
            raise InputError(f"{file}: {what} model class {model!r} (models here: {_listing(models)})",
                             option_pos("--model"))
        return found[0]
    used = set()
    for n in models:
        cls, pf = index.classes[n]
        marked = generated_type(index, n, registry())
        if marked is not None and marked[1] is not None:  # a user type read with its counterpart
            used.add(index.lookup(marked[1], n, pf, cls))
        for sym in cls.symbols.values():
            if not isinstance(sym.type, str) and _type_name(sym) not in _BUILTIN_TYPES:
                try:
                    used.add(index.lookup(_type_name(sym), n, pf, sym.type))
                except InputError:
                    continue
    top = [n for n in models if n not in used]
    if not models:
        raise InputError("no model class in this source", file_pos(file))
    if len(top) != 1:
        raise InputError(f"choose the model to read with --model (candidates: {_listing(top or models)})",
                         file_pos(file))
    return top[0]


#: Most subsystem instances of a model, nested ones counted at every level: each is read from
#: the source again when the netlist is flattened (a few milliseconds each).
MAX_SUBSYSTEMS = 5_000


def expanded_size(index: _Index, full: str, memo: dict[str, tuple[int, int]],
                  stack: tuple[str, ...] = ()) -> tuple[int, int]:
    """(components, subsystem instances) of class ``full`` once its subsystems are expanded
    (instances of composed models multiply: ten levels of two instances each are 1024
    components), counted on the class tree before anything is read. Names that do not resolve
    count as components (the reading reports them); a class containing itself counts nothing
    (reported as such)."""
    if full in memo:
        return memo[full]
    if full in stack:
        return 0, 0
    cls, pf = index.classes[full]
    components = subsystems = 0
    for sym in cls.symbols.values():
        if isinstance(sym.type, str) or _type_name(sym) in _BUILTIN_TYPES or {"parameter", "constant"} & set(sym.prefixes):
            continue
        try:
            inner = index.lookup(_type_name(sym), full, pf, sym.type)
        except InputError:
            inner = None
        if inner in cm.CONNECTORS:
            continue
        if inner in index.classes and index.classes[inner][0].type in ("model", "block") and is_composed(index, inner):
            c, n = expanded_size(index, inner, memo, stack + (full,))
            components, subsystems = components + c, subsystems + n + 1
        else:
            components += 1
    memo[full] = components, subsystems
    return memo[full]


def read_files(files: list[ParsedFile], model: str | None, file: str) -> Netlist:
    """The netlist of one model class of the parsed files; a model that would expand to more than
    the netlist's :data:`resolve.MAX_COMPONENTS` components or :data:`MAX_SUBSYSTEMS` subsystem
    instances is refused before it is read."""
    from sra_aug.netlist.resolve import MAX_COMPONENTS

    index = _Index(files)
    index.root = file
    full = select(index, model, file)
    components, subsystems = expanded_size(index, full, {})
    if components > MAX_COMPONENTS or subsystems > MAX_SUBSYSTEMS:
        cls, pf = index.classes[full]
        raise InputError(f"model {full} has {components} components in {subsystems} subsystem instances with "
                         f"its subsystems expanded, more than {MAX_COMPONENTS} components or {MAX_SUBSYSTEMS} "
                         f"subsystems", pf.pos(cls))
    return ModelReader(index, full).read()
