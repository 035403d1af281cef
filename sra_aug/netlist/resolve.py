"""Check a netlist against the registry and turn it into a :class:`ResolvedModel`.

Every semantic error is reported at the key or value it is about: unknown types, ports,
parameters and variables (with a "did you mean"), wrong unit dimensions, values out of bounds,
duplicate names, a port connected twice, mixed domains or two signal outputs in one node,
required ports and signal inputs left unconnected, unknown outputs, include cycles.

Subsystems are flattened: the components of an included file are named ``<sub>.<component>``,
``expose`` makes an inner port reachable as ``<sub>.<name>``, and ``params`` overrides inner
parameter values (``{R1.R: "2 kOhm"}``). An exposed port that is connected inside its file and
outside joins both nodes into one, as a Modelica connect would.

``ResolvedComponent.init`` holds the start values the netlist gives (all of them fixed),
``ResolvedComponent.guess`` the guesses (``guess:``, a state's start only where the initial
values leave it free); other variables start at their type's ``Variable.start``.
"""

from __future__ import annotations

import difflib
import math
import os
import re
import warnings
from collections.abc import Iterable
from dataclasses import dataclass, field
from typing import Any, NamedTuple

from sra_aug.errors import InputError
from sra_aug.library import registry
from sra_aug.library.domains import DOMAINS
from sra_aug.library.types import ComponentType, Parameter, UnknownTypeError
from sra_aug.netlist.expand import split_name
from sra_aug.netlist.io import format_of, load
from sra_aug.netlist.model import Netlist, SourceMap, SourcePos
from sra_aug.netlist.resolved import ResolvedComponent, ResolvedExperiment, ResolvedModel, derivative_of
from sra_aug.netlist.scalars import int_from_text
from sra_aug.units import UnitError, parse_quantity

PortKey = tuple[str, str]

#: Deeper include chains are refused (a cycle is reported as such before this bound matters).
MAX_INCLUDE_DEPTH = 32
#: Most components of a flattened model. Each file is bounded by its node ceiling, but a file
#: that includes another many times, nested, multiplies them (a chain of 10 000 resistors
#: resolves in seconds; fifty thousand components are far beyond any model of this tool).
MAX_COMPONENTS = 50_000


def _hint(name: str, known: Iterable[str]) -> str:
    known = list(known)
    found = [k for k in known if k.lower() == name.lower()] or difflib.get_close_matches(name, known, n=1, cutoff=0.5)
    return f" (did you mean {found[0]!r}?)" if found else ""


def resolve_value(parameter: Parameter, raw: Any) -> Any:
    """The SI value of a raw parameter value (as written in a netlist or given by ``--set``).

    Real parameters take numbers or quantities in their declared unit; tables take rows of
    numbers; boolean, integer and choice parameters take their kind (or its text, as from the
    command line). Bounds are checked. Raises InputError without a position.
    """
    kind = parameter.kind
    try:
        if kind == "real":
            if isinstance(raw, (list, tuple)):
                raise InputError(f"parameter '{parameter.name}' takes a number, not a list")
            value: Any = parse_quantity(raw, parameter.unit)
        elif kind == "table":
            return _table(parameter, raw)
        elif kind == "matrix":
            return _matrix(parameter, raw)
        elif kind == "bool":
            if isinstance(raw, str) and raw.strip().lower() in ("true", "false"):
                return raw.strip().lower() == "true"
            if not isinstance(raw, bool):
                raise InputError(f"parameter '{parameter.name}' takes true or false, got {raw!r}")
            return raw
        elif kind == "integer":
            value = int_from_text(raw.strip()) if isinstance(raw, str) else raw
            if isinstance(value, bool) or not isinstance(value, int):
                if isinstance(value, float) and value.is_integer():
                    value = int(value)
                else:
                    raise InputError(f"parameter '{parameter.name}' takes an integer, got {raw!r}")
            if abs(value) > 2**53:  # the compiled model computes in floats, exact only up to 2**53
                raise InputError(f"parameter '{parameter.name}': integer out of range (at most 2**53 in size)")
        else:  # choice
            if raw not in parameter.choices:
                choices = ", ".join(parameter.choices)
                raise InputError(f"parameter '{parameter.name}' takes one of {choices}, got {raw!r}{_hint(str(raw), parameter.choices)}")
            return raw
    except UnitError as err:
        raise InputError(f"parameter '{parameter.name}': {err}") from None
    except ValueError:
        raise InputError(f"parameter '{parameter.name}' takes an integer, got {raw!r}") from None
    problem = parameter.check_bounds(value)
    if problem is not None:
        raise InputError(problem)
    return value


class _Ragged(ValueError):
    """Rows of a table that are not all of one length (or hold something other than numbers)."""


def _rows(raw: Any) -> tuple[tuple, tuple]:
    """(shape, values) of nested lists of numbers: the values as floats in the same nesting, as
    tuples; raises _Ragged where the nesting is uneven or an entry is not a number."""
    if isinstance(raw, (list, tuple)):
        parts = [_rows(item) for item in raw]
        shapes = {shape for shape, _ in parts}
        if len(shapes) > 1:
            raise _Ragged
        return (len(parts), *(shapes.pop() if shapes else ())), tuple(v for _, v in parts)
    try:
        return (), float(raw)
    except (TypeError, ValueError):
        raise _Ragged from None


def _table(parameter: Parameter, raw: Any) -> tuple:
    """A table as a tuple of row tuples of floats (a flat list: a tuple of floats), checked in
    plain Python: validating a model needs no numpy (the compiler makes the arrays)."""
    if isinstance(raw, (str, bool)) or not isinstance(raw, (list, tuple)):
        raise InputError(f"parameter '{parameter.name}' takes a table: rows of numbers")
    try:
        shape, table = _rows(raw)
    except _Ragged:
        raise InputError(f"parameter '{parameter.name}': table rows must all have the same length") from None
    if len(shape) == 2 and (shape[0] < 1 or shape[1] < 2):
        raise InputError(f"parameter '{parameter.name}': a table needs at least one row of two columns")
    flat = table if len(shape) == 1 else [v for row in table for v in row] if len(shape) == 2 else ()
    if len(shape) not in (1, 2) or not all(math.isfinite(v) for v in flat):
        raise InputError(f"parameter '{parameter.name}': a table holds finite numbers in rows")
    if len(shape) == 2 and any(b[0] < a[0] for a, b in zip(table, table[1:])):
        raise InputError(f"parameter '{parameter.name}': the first column of a table must not decrease")
    return table


#: Most entries of a structural matrix parameter: each becomes constants and (a table's
#: breakpoints) relations of the compiled equations.
MAX_MATRIX_ENTRIES = 10_000


def _matrix(parameter: Parameter, raw: Any) -> tuple:
    """A structural table: checked as a table, bounded in size, as a tuple of row tuples (a flat
    list is one row)."""
    if isinstance(raw, (list, tuple)) and len(raw) == 0:
        return ()
    if isinstance(raw, (list, tuple)) and sum(len(r) if isinstance(r, (list, tuple)) else 1 for r in raw) \
            > MAX_MATRIX_ENTRIES:
        raise InputError(f"parameter '{parameter.name}': more than {MAX_MATRIX_ENTRIES} entries")
    table = _table(parameter, raw)
    return (table,) if table and not isinstance(table[0], tuple) else table


def _start_value(flat: str, info, smap: SourceMap, ipath: tuple, raw) -> float:
    """One start value (an ``init`` or a ``guess``, the key before the name in ``ipath``) in SI,
    checked against the variable's unit."""
    key, name = ipath[-2:]
    inner = derivative_of(name)
    unit = info.init_units.get(name if inner is None or key != "init" else inner)
    if inner is not None and unit is not None:  # an initial equation der(x) = value: x's unit per second
        unit = f"{unit}/s" if unit else "1/s"
    if unit is None:
        raise InputError(f"component {flat!r}: unknown variable {name!r} in {key}{_hint(name, info.init_units)}",
                         smap.lookup_key(ipath))
    try:
        return parse_quantity(raw, unit)
    except UnitError as err:
        raise InputError(f"component {flat!r}: {key} {name!r}: {err}", smap.lookup(ipath)) from None


class _At(NamedTuple):
    """A place in a source file, looked up only when an error needs it (lookups cost)."""

    smap: SourceMap
    path: tuple

    def pos(self) -> SourcePos:
        return self.smap.lookup(self.path)


@dataclass
class _TypeInfo:
    """What resolution needs of a type, computed once per type per call."""

    type: ComponentType
    params: dict[str, Parameter]
    defaults: dict[str, Any]
    structural_defaults: dict[str, Any]
    missing: tuple[str, ...]
    init_units: dict[str, str]
    ports: dict[str, Any]
    outputs: frozenset[str]


def start_units(t: ComponentType) -> dict[str, str]:
    """The unit of each quantity of a type that takes a start value (``init``, ``guess``,
    ``--set NAME.start``): its variables, the across and through variables of its physical ports,
    and its signal ports themselves (a signal is unitless here)."""
    units = {v.name: v.unit for v in t.variables}
    for port in t.ports:
        d = DOMAINS[port.domain]
        if d.is_signal:
            units[port.name] = ""
        else:
            units[f"{port.name}.{d.across}"] = d.across_unit
            units[f"{port.name}.{d.through}"] = d.through_unit
    return units


def _type_info(t: ComponentType) -> _TypeInfo:
    params = {p.name: p for p in t.parameters}
    defaults: dict[str, Any] = {}
    structural: dict[str, Any] = {}
    missing = []
    for p in t.parameters:
        if p.default is None:
            missing.append(p.name)
        elif p.structural:
            structural[p.name] = p.default
        else:
            defaults[p.name] = resolve_value(p, list(p.default) if isinstance(p.default, tuple) else p.default)
    init_units = start_units(t)
    outputs = frozenset(t.symbol_names()) | frozenset(structural)
    return _TypeInfo(
        t, params, defaults, structural, tuple(missing), init_units, {p.name: p for p in t.ports}, outputs,
    )


@dataclass
class _Level:
    """One model file in the include tree, as seen by references written in that file."""

    prefix: str
    smap: SourceMap
    components: dict[str, str] = field(default_factory=dict)  # local name -> flat name
    subsystems: dict[str, "_Level"] = field(default_factory=dict)
    exposed: dict[str, PortKey] = field(default_factory=dict)
    connected: dict[PortKey, _At] = field(default_factory=dict)  # ports joined in this file


#: A plain signal name (an alias's value that names one signal) and an alias's own name.
_SIGNAL_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*(\.[A-Za-z_][A-Za-z0-9_]*)*")
_ALIAS_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_]*(\.[A-Za-z_][A-Za-z0-9_]*)*(\[[1-9][0-9]{0,5}\])?")


class _Resolver:
    """One resolution: the flat components and nodes collected over the include tree."""

    def __init__(self) -> None:
        self.registry = registry()
        self.infos: dict[str, _TypeInfo] = {}
        self.components: dict[str, ResolvedComponent] = {}
        self.comp_pos: dict[str, _At] = {}
        self.node_of: dict[PortKey, int] = {}
        self.nodes: dict[int, list[PortKey]] = {}
        self.node_pos: dict[int, _At] = {}
        self.ref_pos: dict[PortKey, _At] = {}
        self.outputs: list[str] = []
        self.aliases: dict[str, str] = {}
        self.computed: dict[str, str] = {}
        self._next_node = 0

    # -- components ---------------------------------------------------------------------------

    def info(self, type_name: str, at: _At, declared: frozenset[str] = frozenset()) -> _TypeInfo:
        base = type_name.removeprefix("faults.")
        if self.registry.is_user(type_name) and base not in declared:  # a user type is its model's own
            raise InputError(f"unknown component type {type_name!r} (a type of another model; declare it under "
                             f"types:)", at.pos())
        found = self.infos.get(type_name)
        if found is None:
            try:
                t = self.registry[type_name]
            except UnknownTypeError as err:
                raise InputError(str(err), at.pos()) from None
            found = self.infos[type_name] = _type_info(t)
        return found

    def level(self, netlist: Netlist, prefix: str, stack: tuple[str, ...],
              overrides: dict[str, dict[str, tuple[Any, SourcePos]]]) -> _Level:
        smap = netlist.source or SourceMap("<model>")
        lv = _Level(prefix, smap)
        declared = frozenset(t.name for t in netlist.types)
        for i, comp in enumerate(netlist.components):
            path = ("components", i)
            if comp.name in lv.components:
                raise InputError(f"duplicate component name {comp.name!r}", smap.lookup(path + ("name",)))
            flat = prefix + comp.name
            if len(self.components) >= MAX_COMPONENTS:
                raise InputError(f"the model has more than {MAX_COMPONENTS} components (subsystems flattened)",
                                 smap.lookup(path + ("name",)))
            lv.components[comp.name] = flat
            self.components[flat] = self.component(comp, flat, path, smap, overrides.pop(flat, {}), declared)
            self.comp_pos[flat] = _At(smap, path)
        for j, sub in enumerate(netlist.subsystems):
            path = ("subsystems", j)
            clash = next((c for c in lv.components if c.startswith(sub.name + ".")), None)
            if clash is not None:
                raise InputError(f"component {clash!r} is named inside subsystem {sub.name!r}, which is not expanded",
                                 smap.lookup(path + ("name",)))
            if sub.name in lv.components or sub.name in lv.subsystems:
                raise InputError(f"duplicate name {sub.name!r} (a component or subsystem has it)", smap.lookup(path + ("name",)))
            lv.subsystems[sub.name] = self.subsystem(sub, path, lv, stack, overrides)
        for k, conn in enumerate(netlist.connections):
            self.connect(lv, conn, ("connections", k))
        for k, ref in enumerate(netlist.outputs):
            self.outputs.append(self.output(lv, ref, _At(smap, ("outputs", k))))
        plain = {a: r for a, r in netlist.aliases.items() if _SIGNAL_NAME.fullmatch(r)}
        for alias, ref in plain.items():
            self.alias(lv, alias, ref, _At(smap, ("aliases", alias)))
        for alias, ref in netlist.aliases.items():  # after the plain ones, which they may use
            if alias not in plain:
                self.computed_signal(lv, alias, ref, _At(smap, ("aliases", alias)))
        return lv

    def component(self, comp, flat: str, path: tuple, smap: SourceMap,
                  overrides: dict[str, tuple[Any, SourcePos]], declared: frozenset[str]) -> ResolvedComponent:
        info = self.info(comp.type, _At(smap, path + ("type",)), declared)
        params = dict(info.defaults)
        structural = dict(info.structural_defaults)
        given = {k: (v, None) for k, v in comp.params.items()}
        given.update(overrides)
        for name, (raw, pos) in given.items():
            ppath = path + ("params", name)
            p = info.params.get(name)
            if p is None:
                where = pos or smap.lookup_key(ppath)
                raise InputError(f"component {flat!r}: unknown parameter {name!r}{_hint(name, info.params)}", where)
            try:
                value = resolve_value(p, raw)
            except InputError as err:
                raise InputError(f"component {flat!r}: {err.message}", pos or smap.lookup(ppath)) from None
            (structural if p.structural else params)[name] = value
        for name in info.missing:
            if name not in given:
                raise InputError(f"component {flat!r}: missing parameter {name!r} ({info.params[name].doc})", smap.lookup(path))
        init, guess = ({name: _start_value(flat, info, smap, path + (key, name), raw) for name, raw in values.items()}
                       for key, values in (("init", comp.init), ("guess", comp.guess)))
        return ResolvedComponent(flat, info.type, params, structural, init, frozenset(comp.init), guess)


    # -- subsystems ---------------------------------------------------------------------------

    def subsystem(self, sub, path: tuple, parent: _Level, stack: tuple[str, ...],
                  overrides: dict[str, dict[str, tuple[Any, SourcePos]]]) -> _Level:
        smap = parent.smap
        base = os.path.dirname(smap.file) if smap.file and not smap.file.startswith("<") else "."
        file = os.path.normpath(os.path.join(base, sub.file))
        real = os.path.realpath(file) + (f"#{sub.model}" if sub.model else "")
        pos = smap.lookup(path + ("file",))
        if real in stack:
            chain = " -> ".join(os.path.basename(s) for s in stack[stack.index(real):] + (real,))
            raise InputError(f"include cycle: {chain}", pos)
        if len(stack) >= MAX_INCLUDE_DEPTH:
            raise InputError(f"subsystems nested deeper than {MAX_INCLUDE_DEPTH}", pos)
        if not (os.path.isfile(file) or (sub.model and os.path.isdir(file))):
            raise InputError(f"subsystem {sub.name!r}: file {sub.file!r} not found", pos)
        try:
            format_of(file)
        except InputError as err:
            raise InputError(f"subsystem {sub.name!r}: {sub.file}: {err.message}", pos) from None
        inner = load(file, sub.model)
        prefix = parent.prefix + sub.name + "."
        mine: dict[str, dict[str, tuple[Any, SourcePos]]] = {}
        key_pos: dict[str, SourcePos] = {}
        for key in sub.params:
            comp, _, pname = key.rpartition(".")
            kpos = smap.lookup_key(path + ("params", key))
            if not comp or not pname:
                raise InputError(f"subsystem {sub.name!r}: override {key!r} must be written <component>.<parameter>", kpos)
            vpos = smap.lookup(path + ("params", key))
            mine.setdefault(prefix + comp, {})[pname] = (sub.params[key], vpos)
            key_pos[prefix + comp] = kpos
        for flat, entries in mine.items():  # an outer override wins over one further in
            target = overrides.setdefault(flat, {})
            for pname, entry in entries.items():
                target.setdefault(pname, entry)
        lv = self.level(inner, prefix, stack + (real,), overrides)
        for flat in list(mine):
            if flat in overrides:
                raise InputError(f"subsystem {sub.name!r} has no component {flat[len(prefix):]!r}", key_pos[flat])
        for name, ref in sub.expose.items():
            lv.exposed[name] = self.port(lv, ref, _At(smap, path + ("expose", name)))
        return lv

    # -- connections --------------------------------------------------------------------------

    def port(self, lv: _Level, ref: str, at: _At) -> PortKey:
        """The flat (component, port) that a reference written in level ``lv`` names."""
        head, dot, rest = ref.partition(".")
        dotted, _, last = ref.rpartition(".")
        if "." in dotted and dotted in lv.components:  # a component of an expanded subsystem
            head, rest = dotted, last
        if not dot or not rest:
            raise InputError(f"port reference {ref!r} must be written <component>.<port>", at.pos())
        if head in lv.components:
            flat = lv.components[head]
            ports = self.infos[self.components[flat].type.name].ports
            if rest not in ports:
                raise InputError(f"component {flat!r} has no port {rest!r}{_hint(rest, ports)}", at.pos())
            return flat, rest
        if head in lv.subsystems:
            sub = lv.subsystems[head]
            if rest not in sub.exposed:
                known = ", ".join(sorted(sub.exposed)) or "none"
                raise InputError(f"subsystem {head!r} exposes no port {rest!r} (exposed: {known})", at.pos())
            return sub.exposed[rest]
        known = list(lv.components) + list(lv.subsystems)
        raise InputError(f"unknown component {head!r} in {ref!r}{_hint(head, known)}", at.pos())

    def connect(self, lv: _Level, refs: list[str], path: tuple) -> None:
        at = _At(lv.smap, path)
        if len(refs) < 2:
            raise InputError("a connection joins at least two ports", at.pos())
        keys = []
        for k, ref in enumerate(refs):
            rat = _At(lv.smap, path + (k,))
            key = self.port(lv, ref, rat)
            if key in lv.connected:
                first = lv.connected[key].pos()
                raise InputError(f"port '{key[0]}.{key[1]}' is connected twice (first at {first})", rat.pos())
            lv.connected[key] = rat
            keys.append(key)
            self.ref_pos.setdefault(key, rat)
        targets = {self.node_of[k] for k in keys if k in self.node_of}
        node = min(targets) if targets else self._new_node(at)
        for other in sorted(targets - {node}):
            for key in self.nodes.pop(other):
                self.node_of[key] = node
                self.nodes[node].append(key)
        for key in keys:
            if key not in self.node_of:
                self.node_of[key] = node
                self.nodes[node].append(key)

    def _new_node(self, at: _At) -> int:
        n = self._next_node
        self._next_node += 1
        self.nodes[n] = []
        self.node_pos[n] = at
        return n

    # -- outputs ------------------------------------------------------------------------------

    def output(self, lv: _Level, ref: str, at: _At) -> str:
        head, rest = split_name(ref, lv.components)
        dot = "." if rest else ""
        if head in lv.subsystems and dot:
            return self.output(lv.subsystems[head], rest, at)
        if head not in lv.components or not dot:
            known = list(lv.components) + list(lv.subsystems)
            raise InputError(f"output {ref!r}: unknown component {head!r}{_hint(head, known)}", at.pos())
        flat = lv.components[head]
        names = self.infos[self.components[flat].type.name].outputs
        if rest not in names:
            raise InputError(f"output {ref!r}: component {flat!r} has no variable {rest!r}{_hint(rest, names)}", at.pos())
        return f"{flat}.{rest}"

    def alias(self, lv: _Level, alias: str, ref: str, at: _At) -> None:
        """``alias: ref``: another name of the signal ``ref`` (checked as an output), which must
        name no component or signal of the model."""
        target = self.output(lv, ref, at)
        self.check_alias_name(lv, alias, at)
        self.aliases[lv.prefix + alias] = target

    def check_alias_name(self, lv: _Level, alias: str, at: _At) -> None:
        """An alias is a new name: a dotted name, possibly an array element (``iAC[1]``, as a
        Modelica tool names the elements of an output array), that names nothing of the model."""
        flat = lv.prefix + alias
        head, rest = split_name(alias, lv.components)
        taken = head in lv.subsystems or (head in lv.components and (
            not rest or rest in self.infos[self.components[lv.components[head]].type.name].outputs))
        if taken or flat in self.aliases or flat in self.computed or not _ALIAS_NAME.fullmatch(alias):
            raise InputError(f"alias {alias!r}: a name of the model already, or no name", at.pos())

    def computed_signal(self, lv: _Level, alias: str, text: str, at: _At) -> None:
        """``alias: "C1.v + C2.v"``: a signal computed from others (Modelica's top-level
        ``output Real uDC = C1.v + C2.v``), an expression of the equation language whose names
        are signals or aliases of the model; it is a result signal like any other."""
        from sra_aug.library import equation_text as et

        self.check_alias_name(lv, alias, at)
        try:
            tree = et.parse_expression(text)
        except et.EquationError as err:
            raise InputError(f"alias {alias!r}: {err.message} (at character {err.offset + 1} of {text!r})",
                             at.pos()) from None
        if "der" in et.calls(tree) or tree[0] in ("rel", "and", "or", "not", "bool"):
            raise InputError(f"alias {alias!r}: a computed signal is a number computed from the model's signals "
                             f"(no der(), no relation)", at.pos())

        def flat(name: str) -> str:
            full = lv.prefix + name
            if full in self.computed:  # a computed signal given before this one
                return f"({self.computed[full]})"
            return self.aliases.get(full) or self.output(lv, name, at)

        self.computed[lv.prefix + alias] = et.rename(text, tree, flat)

    # -- whole-model checks -------------------------------------------------------------------

    def check_nodes(self) -> list[list[PortKey]]:
        out = []
        for n, keys in self.nodes.items():
            first = keys[0]
            dom = self.port_of(first).domain
            drivers = []
            for key in keys:
                p = self.port_of(key)
                if p.domain != dom:
                    raise InputError(
                        f"ports of different domains in one node: '{first[0]}.{first[1]}' is {dom}, "
                        f"'{key[0]}.{key[1]}' is {p.domain}", self.ref_pos[key].pos())
                if p.causality == "output":
                    drivers.append(key)
            if DOMAINS[dom].is_signal:
                if len(drivers) > 1:
                    a, b = drivers[0], drivers[1]
                    raise InputError(f"two signal outputs in one node: '{a[0]}.{a[1]}' and '{b[0]}.{b[1]}'", self.ref_pos[b].pos())
                if not drivers:
                    raise InputError("a signal node needs one output to drive its inputs", self.node_pos[n].pos())
            out.append(list(keys))
        for flat, comp in self.components.items():
            for p in comp.type.ports:
                if (flat, p.name) in self.node_of:
                    continue
                if p.required:
                    raise InputError(f"component {flat!r}: port {p.name!r} must be connected", self.comp_pos[flat].pos())
                if p.causality == "input" and p.default is None:
                    raise InputError(f"component {flat!r}: signal input {p.name!r} is not connected and has no default",
                                     self.comp_pos[flat].pos())
        return out

    def port_of(self, key: PortKey):
        return self.infos[self.components[key[0]].type.name].ports[key[1]]


#: Output grid points of one run: 1e7 points are 80 MB per signal, beyond that memory runs out.
MAX_OUTPUT_POINTS = 10_000_000
#: Above this many solver steps (the horizon over max_step) a run is warned about: hours of work.
MAX_STEPS_WARNING = 1_000_000


class HorizonWarning(UserWarning):
    """The time horizon needs more solver steps than a run usually takes (it will be slow)."""


def check_horizon(t_start: float, t_end: float, interval: float | None, max_step: float | None,
                  where: str = "experiment", pos: SourcePos | None = None, interval_pos: SourcePos | None = None) -> None:
    """Refuse a horizon that cannot end or cannot be stored; warn about one that takes very long.

    ``t_end`` must be finite and after ``t_start`` (``inf`` would integrate for ever, NaN
    compares false with everything); the output grid is at most :data:`MAX_OUTPUT_POINTS`;
    a horizon of more than :data:`MAX_STEPS_WARNING` steps of ``max_step`` is warned about.
    """
    for name, v in (("t_start", t_start), ("t_end", t_end)):
        if not math.isfinite(v):
            raise InputError(f"{where}: {name} must be a finite time, got {v:g} s", pos)
    if not t_end > t_start:
        raise InputError(f"{where}: t_end ({t_end:g} s) must be after t_start ({t_start:g} s)", pos)
    span = t_end - t_start
    if not math.isfinite(span):
        raise InputError(f"{where}: the span t_end - t_start overflows ({t_start:g} s .. {t_end:g} s)", pos)
    if interval is not None and span / interval > MAX_OUTPUT_POINTS:
        raise InputError(f"{where}: interval {interval:g} s gives {span / interval:.3g} output points "
                         f"over {span:g} s; at most {MAX_OUTPUT_POINTS:.0e} are written", interval_pos or pos)
    if max_step is not None and span / max_step > MAX_STEPS_WARNING:
        at = f"{pos}: " if pos is not None else ""
        warnings.warn(f"{at}{where}: {span:g} s in steps of at most {max_step:g} s are {span / max_step:.3g} solver steps "
                      f"(more than {MAX_STEPS_WARNING:.0e}): the run will be slow", HorizonWarning, stacklevel=2)


def resolve_experiment(netlist: Netlist) -> ResolvedExperiment:
    """The experiment in SI, checked: the one place its times are parsed (a scenario's fault
    profiles default to this horizon, see :mod:`sra_aug.scenario`)."""
    e = netlist.experiment
    smap = netlist.source or SourceMap("<model>")

    def seconds(name: str, raw: Any) -> float | None:
        if raw is None:
            return None
        try:
            return parse_quantity(raw, "s")
        except UnitError as err:
            raise InputError(f"experiment {name}: {err}", smap.lookup(("experiment", name))) from None

    t_start, t_end = seconds("t_start", e.t_start), seconds("t_end", e.t_end)
    for name in ("rtol", "atol"):
        if not getattr(e, name) > 0:
            raise InputError(f"experiment {name} must be positive", smap.lookup(("experiment", name)))
    if not e.rtol < 1:  # a relative error of 100 % or more is no accuracy at all
        raise InputError(f"experiment rtol must be below 1, got {e.rtol:g}", smap.lookup(("experiment", "rtol")))
    max_step, interval = seconds("max_step", e.max_step), seconds("interval", e.interval)
    for name, v in (("max_step", max_step), ("interval", interval)):
        if v is not None and not (v > 0 and math.isfinite(v)):
            raise InputError(f"experiment {name} must be positive", smap.lookup(("experiment", name)))
    check_horizon(t_start, t_end, interval, max_step, pos=smap.lookup(("experiment", "t_end")),
                  interval_pos=smap.lookup(("experiment", "interval")))
    return ResolvedExperiment(t_start, t_end, e.solver, e.rtol, e.atol, max_step, interval, e.init)


def resolve(netlist: Netlist, experiment: ResolvedExperiment | None = None) -> ResolvedModel:
    """Check the netlist and return the flat, SI-valued model the compiler consumes; the
    ``experiment`` resolved already (:func:`resolve_experiment`) is taken as it is."""
    r = _Resolver()
    top_file = netlist.source.file if netlist.source is not None else "<model>"
    stack = (os.path.realpath(top_file),) if not top_file.startswith("<") else ()
    r.level(netlist, "", stack, {})
    nodes = r.check_nodes()
    return ResolvedModel(netlist.model, r.components, nodes, r.outputs, experiment or resolve_experiment(netlist),
                         places=r.comp_pos, aliases=r.aliases, computed=r.computed)


def resolve_component(comp, source: SourceMap | None = None, index: int = 0,
                      declared: frozenset[str] = frozenset()) -> ResolvedComponent:
    """One component's SI parameter, structural and start values, checked as :func:`resolve`
    checks each (errors at ``components[index]`` of ``source``; ``declared``: the user types of
    its model); its connections are not looked at."""
    return _Resolver().component(comp, comp.name, ("components", index), source or SourceMap("<model>"), {},
                                 declared)
