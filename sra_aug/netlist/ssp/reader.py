"""SSD document -> Netlist, with every model value located in the SSD file.

Reading is hardened like our XML reader (no DOCTYPE, no entities, no network, no XInclude) and
the document is validated against the official schema of its ``version`` before it is mapped.
The mapping is strict: what would change the model's meaning and has no counterpart here
(parameter mappings, connection transformations, non-real connectors, parameter sets in other
files) is an error naming the element and its line; what only concerns drawing (geometry,
notes) and annotations of other tools are skipped with an :class:`SspSkipped` warning.

A nested ``ssd:System`` is flattened: its components are named ``<system>__<component>`` and
its own connectors join the ports connected to them inside and outside (see docs/ssp.md).
"""

from __future__ import annotations

import difflib
import json
import math
import warnings
from dataclasses import dataclass, field
from typing import Any

from lxml import etree

from sra_aug.errors import InputError
from sra_aug.library import registry
from sra_aug.library.types import ComponentType, UnknownTypeError
from sra_aug.netlist.build import to_netlist
from sra_aug.netlist.model import Netlist, SourceMap, SourcePos
from sra_aug.netlist.scalars import resolve_scalar
from sra_aug.netlist.xml_io import refuse_doctype
from sra_aug.netlist.ssp import schema
from sra_aug.netlist.ssp.mapping import (
    ANN_COMPONENT, ANN_MODEL, ANN_PORT, ANN_SUBSYSTEM, ANN_TABLE, ANN_WRITTEN, ANNOTATION_PREFIX, MODEL_SECTIONS, SRA_NS,
    SSC_NS, SSD_NS, SSV_NS, SUBSYSTEM_MIME, VERSIONS, type_of_source,
)
from sra_aug.netlist.ssp.units_map import BASE_ATTRS, UnitDef, describe, from_base_unit, means_the_same
from sra_aug.units import UnitError, parse_unit

NESTED_SEPARATOR = "__"
#: Children without meaning for the model: drawing, metadata, signatures, enumeration declarations.
_SKIPPED = ("ElementGeometry", "ConnectorGeometry", "ConnectionGeometry", "SystemGeometry", "GraphicalElements",
            "MetaData", "Signature", "Enumerations")
_REAL_TYPES = ("Real", "Float64", "Float32")
_PORT_KINDS = ("input", "output", "inout", "unspecified")
_TAG_LINES = 50  # a start tag spread over more lines is located at its end
_XS_SPECIAL = {"INF": math.inf, "-INF": -math.inf, "NaN": math.nan}


class SspSkipped(UserWarning):
    """Something of an SSD that has no meaning for the model (drawing, other tools' annotations)."""


def _tag(el: etree._Element) -> str:
    return etree.QName(el).localname


def _children(el: etree._Element, ns: str, tag: str) -> list[etree._Element]:
    return el.findall(f"{{{ns}}}{tag}")


@dataclass
class _Connector:
    kind: str
    el: etree._Element


@dataclass
class _Element:
    """A component of the flattened model with its declared connectors."""

    name: str
    index: int
    ctype: ComponentType | None  # None for a subsystem (an included model file)
    connectors: dict[str, _Connector] = field(default_factory=dict)


def locate(lines: list[str], file: str, el: etree._Element, attr: str | None = None) -> SourcePos:
    """Where an element (or one of its attributes) is written.

    lxml gives the line where a start tag ends; a tag written over several lines is searched
    upwards from there for the attribute or the tag's opening.
    """
    last = el.sourceline or 1
    opening = f"<{el.prefix}:{_tag(el)}" if el.prefix else f"<{_tag(el)}"
    for line in range(last, max(last - _TAG_LINES, 0), -1):
        text = lines[line - 1] if line <= len(lines) else ""
        found = text.find(f" {attr}=") + 1 if attr else -1
        if found <= 0:
            found = text.find(opening)
            if found < 0:
                continue
        return SourcePos(file=file, line=line, col=found + 1)
    return SourcePos(file=file, line=last, col=1)


class _Reader:
    def __init__(self, file: str, text: str, version: str) -> None:
        self.file = file
        self.lines = text.splitlines()
        self.version = version
        self.smap = SourceMap(file)
        self.registry = registry()
        self.units: dict[str, UnitDef] = {}
        self.components: list[dict[str, Any]] = []
        self.subsystems: list[dict[str, Any]] = []
        self.elements: dict[str, _Element] = {}
        self.system_connectors: dict[tuple[str, str], _Connector] = {}
        self.systems: set[str] = set()  # prefixes of the systems read so far
        self.parent: dict[tuple, tuple] = {}  # union-find over connection endpoints
        self.seen: dict[tuple, int] = {}  # endpoint -> order of first appearance
        self.endpoint_el: dict[tuple, etree._Element] = {}

    # -- positions ----------------------------------------------------------------------------

    def pos(self, el: etree._Element, attr: str | None = None) -> SourcePos:
        return locate(self.lines, self.file, el, attr)

    def error(self, msg: str, el: etree._Element, attr: str | None = None) -> InputError:
        return InputError(msg, self.pos(el, attr))

    def mark(self, path: tuple, el: etree._Element, attr: str | None = None) -> None:
        p = self.pos(el, attr)
        self.smap.positions[path] = (p.line, p.col)
        self.smap.key_positions[path] = (p.line, p.col)

    def skip(self, what: str, el: etree._Element) -> None:
        where = self.pos(el)
        warnings.warn_explicit(f"{what} skipped: it has no meaning for the model", SspSkipped,
                               where.file, where.line)

    def only(self, el: etree._Element, handled: tuple[str, ...]) -> None:
        """Every child of ``el`` is handled, skipped with a warning, or an error naming it."""
        for child in el:
            if not isinstance(child.tag, str):
                continue
            name = _tag(child)
            if name in handled:
                continue
            if name in _SKIPPED:
                self.skip(f"<{name}>", child)
                continue
            raise self.error(f"<{name}> in <{_tag(el)}> is not supported (see docs/ssp.md)", child)

    # -- annotations --------------------------------------------------------------------------

    def ours(self, owner: etree._Element, ns: str = SSD_NS) -> dict[str, etree._Element]:
        """Our annotations of an element (type -> the one element inside); others are skipped."""
        found: dict[str, etree._Element] = {}
        for anns in _children(owner, ns, "Annotations"):
            for ann in _children(anns, SSC_NS, "Annotation"):
                kind = ann.get("type", "")
                inner = [c for c in ann if isinstance(c.tag, str)]
                if not kind.startswith(ANNOTATION_PREFIX + "."):
                    self.skip(f"annotation {kind!r}", ann)
                    continue
                if len(inner) != 1 or etree.QName(inner[0]).namespace != SRA_NS:
                    raise self.error(f"annotation {kind!r} must hold one element of namespace {SRA_NS}", ann)
                found[kind] = inner[0]
        return found

    # -- units --------------------------------------------------------------------------------

    def read_units(self, owner: etree._Element, ns: str) -> dict[str, UnitDef]:
        out: dict[str, UnitDef] = {}
        for units in _children(owner, ns, "Units"):
            for u in _children(units, SSC_NS, "Unit"):
                base = _children(u, SSC_NS, "BaseUnit")[0]
                exps = {a: int(base.get(a, "0")) for a in BASE_ATTRS}
                out[u.get("name")] = from_base_unit(u.get("name"), exps, float(base.get("factor", "1")),
                                                   float(base.get("offset", "0")))
        return out

    def quantity(self, value: str, unit: str, local: dict[str, UnitDef], declared: str | None,
                 el: etree._Element) -> Any:
        """A real value with a unit: as written if the unit means the same to us, else SI."""
        udef = local.get(unit) or self.units.get(unit)
        if udef is None:
            try:
                parse_unit(unit)
            except UnitError as err:
                raise self.error(f"unit {unit!r} is not defined in <Units> and not a known unit: {err}", el, "unit") from None
            return f"{value} {unit}"
        if declared is not None:
            try:
                want = parse_unit(declared).dim
            except UnitError:
                want = udef.dim
            if want != udef.dim:
                raise self.error(f"unit {unit!r} has dimension {describe(udef)}, the parameter needs {declared or '1'}",
                                 el, "unit")
        if means_the_same(udef):
            return f"{value} {unit}"
        return udef.to_si(float(value))

    # -- parameters ---------------------------------------------------------------------------

    def parameter_sets(self, owner: etree._Element) -> list[tuple[str, Any, etree._Element]]:
        """(name, value, element) of the inline parameter sets bound to ``owner``."""
        out = []
        for bindings in _children(owner, SSD_NS, "ParameterBindings"):
            for b in _children(bindings, SSD_NS, "ParameterBinding"):
                if b.get("source") is not None:
                    raise self.error("a parameter set in another file is not supported: inline it as <ssv:ParameterSet>",
                                     b, "source")
                self.only(b, ("ParameterValues", "Annotations"))
                self.ours(b)
                prefix = b.get("prefix", "")
                for values in _children(b, SSD_NS, "ParameterValues"):
                    for pset in values:
                        if not isinstance(pset.tag, str):
                            continue
                        if pset.tag != f"{{{SSV_NS}}}ParameterSet":
                            raise self.error(f"<{_tag(pset)}> in <ParameterValues> is not an ssv:ParameterSet", pset)
                        self.only(pset, ("Parameters", "Units", "Annotations"))
                        local = self.read_units(pset, SSV_NS)
                        self.ours(pset, SSV_NS)
                        for plist in _children(pset, SSV_NS, "Parameters"):
                            for p in _children(plist, SSV_NS, "Parameter"):
                                name = p.get("name")
                                if prefix and name.startswith(prefix):
                                    name = name[len(prefix):]
                                out.append((name, local, p))
        return out

    def value(self, p: etree._Element, local: dict[str, UnitDef], declared: str | None) -> Any:
        anns = self.ours(p, SSV_NS)
        if ANN_WRITTEN in anns:
            return anns[ANN_WRITTEN].text or ""
        v = next(c for c in p if isinstance(c.tag, str) and etree.QName(c).namespace == SSV_NS and _tag(c) != "Annotations")
        kind, text = _tag(v), v.get("value", "")
        if kind in ("Real", "Float64", "Float32"):
            if len(text.split()) != 1:
                raise self.error(f"parameter {p.get('name')!r}: array values are not supported", v)
            unit, text = v.get("unit"), text.strip()
            number = _XS_SPECIAL[text] if text in _XS_SPECIAL else resolve_scalar(text)
            return self.quantity(text, unit, local, declared, v) if unit else number
        if kind.startswith(("Int", "UInt")) or kind == "Integer":
            return int(text)
        if kind == "Boolean":
            return text.strip() in ("true", "1")
        if kind == "String" and ANN_TABLE in anns:
            try:
                return json.loads(text)
            except json.JSONDecodeError as err:
                raise self.error(f"parameter {p.get('name')!r}: a table must be JSON: {err.msg}", v, "value") from None
        if kind == "String":
            return text
        raise self.error(f"parameter {p.get('name')!r}: {kind} values are not supported", v)

    # -- elements -----------------------------------------------------------------------------

    def connectors(self, owner: etree._Element) -> dict[str, _Connector]:
        out: dict[str, _Connector] = {}
        for conns in _children(owner, SSD_NS, "Connectors"):
            for c in _children(conns, SSD_NS, "Connector"):
                name = c.get("name")
                if name in out:
                    raise self.error(f"connector {name!r} declared twice", c, "name")
                self.only(c, _REAL_TYPES + ("Annotations",))
                out[name] = _Connector(c.get("kind"), c)
        return out

    def check_connector(self, comp: str, ctype: ComponentType, conn: _Connector, name: str) -> None:
        el = conn.el
        if conn.kind not in _PORT_KINDS:
            if not (ctype.has_parameter(name) or any(v.name == name for v in ctype.variables)):
                raise self.error(f"component {comp!r} ({ctype.name}) has no parameter or variable {name!r}", el, "name")
            return
        port = next((p for p in ctype.ports if p.name == name), None)
        if port is None:
            known = ", ".join(p.name for p in ctype.ports) or "none"
            raise self.error(f"component {comp!r} ({ctype.name}) has no port {name!r} (ports: {known})", el, "name")
        physical = conn.kind in ("inout", "unspecified")
        if physical != (port.causality is None) or (not physical and conn.kind != port.causality):
            want = port.causality or ("inout" if self.version == "1.0" else "unspecified")
            raise self.error(f"connector {comp}.{name}: kind {conn.kind!r}, but port {name!r} of {ctype.name} is {want}",
                             el, "kind")
        info = self.ours(el).get(ANN_PORT)
        if info is not None and info.get("domain") != port.domain:
            raise self.error(f"connector {comp}.{name}: domain {info.get('domain')!r}, but port {name!r} of "
                             f"{ctype.name} is {port.domain}", info, "domain")

    def component_type(self, el: etree._Element, name: str, info: etree._Element | None) -> ComponentType:
        if info is not None:
            type_name, where, attr = info.get("type", ""), info, "type"
        else:
            source = el.get("source", "")
            type_name, where, attr = type_of_source(source), el, "source"
            if type_name is None:
                raise self.error(
                    f"component {name!r}: cannot map source {source!r} (type {el.get('type', 'application/x-fmu-sharedlibrary')!r}) "
                    f"to a library type: use a Modelica class of the mapping table in docs/ssp.md or an annotation "
                    f"{ANN_COMPONENT!r}", el, "source")
        try:
            return self.registry[type_name]
        except UnknownTypeError as err:
            raise self.error(f"component {name!r}: {err}", where, attr) from None

    def component(self, el: etree._Element, prefix: str) -> None:
        name = prefix + el.get("name")
        if name in self.elements or name + NESTED_SEPARATOR in self.systems:
            raise self.error(f"duplicate element name {name!r}", el, "name")
        self.only(el, ("Connectors", "ParameterBindings", "Annotations"))
        anns = self.ours(el)
        if el.get("type") == SUBSYSTEM_MIME:
            self.subsystem(el, name, anns.get(ANN_SUBSYSTEM))
            return
        info = anns.get(ANN_COMPONENT)
        ctype = self.component_type(el, name, info)
        i = len(self.components)
        path = ("components", i)
        self.mark(path, el)
        self.mark(path + ("name",), el, "name")
        self.mark(path + ("type",), info if info is not None else el, "type" if info is not None else "source")
        record: dict[str, Any] = {"name": name, "type": ctype.name}
        if el.get("description") is not None:
            record["doc"] = el.get("description")
        var_units = {v.name: v.unit for v in ctype.variables}
        for pname, local, p in self.parameter_sets(el):
            section = self.section(name, ctype, pname, p)
            declared = ctype.parameter(pname).unit if section == "params" else var_units.get(pname)
            if pname in record.get("params", {}) or pname in record.get("init", {}):
                raise self.error(f"component {name!r}: parameter {pname!r} bound twice", p, "name")
            record.setdefault(section, {})[pname] = self.value(p, local, declared)
            self.mark(path + (section, pname), p, "name")
        self.components.append(record)
        element = _Element(name, i, ctype, self.connectors(el))
        for cname, conn in element.connectors.items():
            self.check_connector(name, ctype, conn, cname)
        self.elements[name] = element

    def section(self, comp: str, ctype: ComponentType, name: str, p: etree._Element) -> str:
        """'params' for a parameter of the type, 'init' for a start value of one of its variables."""
        if ctype.has_parameter(name):
            return "params"
        if name in ctype.symbol_names():
            return "init"
        hint = difflib.get_close_matches(name, [q.name for q in ctype.parameters] + ctype.symbol_names(), n=1)
        raise self.error(f"component {comp!r} ({ctype.name}) has no parameter or variable {name!r}"
                         + (f" (did you mean {hint[0]!r}?)" if hint else ""), p, "name")

    def subsystem(self, el: etree._Element, name: str, info: etree._Element | None) -> None:
        j = len(self.subsystems)
        path = ("subsystems", j)
        self.mark(path, el)
        self.mark(path + ("file",), el, "source")
        record: dict[str, Any] = {"name": name, "file": el.get("source")}
        for pname, local, p in self.parameter_sets(el):
            record.setdefault("params", {})[pname] = self.value(p, local, None)
            self.mark(path + ("params", pname), p, "name")
        if info is not None:
            for e in info.findall(f"{{{SRA_NS}}}Expose"):
                record.setdefault("expose", {})[e.get("name")] = e.text or ""
                self.mark(path + ("expose", e.get("name")), e)
        self.subsystems.append(record)
        element = _Element(name, j, None, self.connectors(el))
        for conn in element.connectors.values():
            self.ours(conn.el)
        self.elements[name] = element

    def json(self, el: etree._Element) -> Any:
        try:
            return json.loads(el.text or "null")
        except json.JSONDecodeError as err:
            raise self.error(f"<{_tag(el)}> must hold JSON: {err.msg}", el) from None

    # -- systems and connections --------------------------------------------------------------

    def system(self, el: etree._Element, prefix: str) -> None:
        """Read a system's elements, then its connections (all elements are known by then)."""
        self.systems.add(prefix)
        self.only(el, ("Connectors", "ParameterBindings", "Elements", "Connections", "Annotations"))
        self.ours(el)
        for name, conn in self.connectors(el).items():
            if conn.kind not in _PORT_KINDS:
                raise self.error(f"system connector {name!r} of kind {conn.kind!r} is not supported", conn.el, "kind")
            self.ours(conn.el)
            self.system_connectors[(prefix, name)] = conn
        for elements in _children(el, SSD_NS, "Elements"):
            for child in elements:
                if not isinstance(child.tag, str):
                    continue
                kind = _tag(child)
                if kind == "Component":
                    self.component(child, prefix)
                elif kind == "System":
                    inner = prefix + child.get("name")
                    if inner in self.elements or inner + NESTED_SEPARATOR in self.systems:
                        raise self.error(f"duplicate element name {child.get('name')!r}", child, "name")
                    self.system(child, inner + NESTED_SEPARATOR)
                else:
                    raise self.error(f"<{kind}> (signal dictionaries) is not supported", child)
        self.system_bindings(el, prefix)
        for conns in _children(el, SSD_NS, "Connections"):
            for c in _children(conns, SSD_NS, "Connection"):
                self.connection(c, prefix)

    def system_bindings(self, el: etree._Element, prefix: str) -> None:
        """Parameters bound on a system as ``<element>.<parameter>`` go to that component."""
        for pname, local, p in self.parameter_sets(el):
            head, _, rest = pname.partition(".")
            while prefix + head + NESTED_SEPARATOR in self.systems and "." in rest:
                prefix, (head, _, rest) = prefix + head + NESTED_SEPARATOR, rest.partition(".")
            target = self.elements.get(prefix + head)
            if not rest or target is None or target.ctype is None:
                raise self.error(f"system parameter {pname!r} names no component parameter (<component>.<parameter>)",
                                 p, "name")
            ctype = target.ctype
            section = self.section(target.name, ctype, rest, p)
            declared = ctype.parameter(rest).unit if section == "params" else None
            rec = self.components[target.index]
            rec.setdefault(section, {})[rest] = self.value(p, local, declared)
            self.mark(("components", target.index, section, rest), p, "name")

    def endpoint(self, c: etree._Element, prefix: str, side: str) -> tuple:
        elem, conn = c.get(f"{side}Element"), c.get(f"{side}Connector")
        if elem is None:
            if (prefix, conn) not in self.system_connectors:
                raise self.error(f"connection: the system has no connector {conn!r}", c, f"{side}Connector")
            return ("system", prefix, conn)
        name = prefix + elem
        if name + NESTED_SEPARATOR in self.systems:
            if (name + NESTED_SEPARATOR, conn) not in self.system_connectors:
                raise self.error(f"connection: system {elem!r} declares no connector {conn!r}", c, f"{side}Connector")
            return ("system", name + NESTED_SEPARATOR, conn)
        target = self.elements.get(name)
        if target is None:
            raise self.error(f"connection: unknown element {elem!r}", c, f"{side}Element")
        found = target.connectors.get(conn)
        if found is None:
            raise self.error(f"connection: element {elem!r} declares no connector {conn!r}", c, f"{side}Connector")
        if found.kind not in _PORT_KINDS:
            raise self.error(f"connection: connector {elem}.{conn} is a {found.kind}; only ports can be connected",
                             c, f"{side}Connector")
        return ("port", name, conn)

    def connection(self, c: etree._Element, prefix: str) -> None:
        self.only(c, ("Annotations",))  # transformations are errors: connections join ports as they are
        self.ours(c)
        a, b = self.endpoint(c, prefix, "start"), self.endpoint(c, prefix, "end")
        for key in (a, b):
            if key not in self.seen:
                self.seen[key] = len(self.seen)
                self.endpoint_el[key] = c
                self.parent[key] = key
        ra, rb = self.root(a), self.root(b)
        if ra != rb:
            first, second = sorted((ra, rb), key=self.seen.__getitem__)
            self.parent[second] = first

    def root(self, key: tuple) -> tuple:
        while self.parent[key] != key:
            self.parent[key] = self.parent[self.parent[key]]
            key = self.parent[key]
        return key

    def nodes(self) -> list[list[str]]:
        groups: dict[tuple, list[tuple]] = {}
        for key in sorted(self.seen, key=self.seen.__getitem__):
            groups.setdefault(self.root(key), []).append(key)
        out = []
        for members in groups.values():
            ports = [f"{name}.{conn}" for kind, name, conn in members if kind == "port"]
            if len(ports) < 2:
                self.skip(f"a connection of {', '.join(ports) or 'system connectors'} to the model's boundary only",
                          self.endpoint_el[members[0]])
                continue
            k = len(out)
            self.mark(("connections", k), self.endpoint_el[members[0]])
            for j, (kind, name, conn) in enumerate(m for m in members if m[0] == "port"):
                self.mark(("connections", k, j), self.endpoint_el[(kind, name, conn)])
            out.append(ports)
        return out

    def user_types(self, records: list, where: etree._Element) -> None:
        """Register the model's own types (the netlist checks them again with the document)."""
        from pydantic import TypeAdapter, ValidationError

        from sra_aug.netlist.user_types import install
        from sra_aug.netlist.model import UserType

        try:
            types = TypeAdapter(list[UserType]).validate_python(records)
        except ValidationError as err:
            raise self.error(f"annotation {ANN_MODEL!r}: types: {err.errors()[0]['msg']}", where) from None
        pos = self.pos(where, None)
        install(types, lambda _path: pos)

    # -- document -----------------------------------------------------------------------------

    def document(self, root: etree._Element) -> dict[str, Any]:
        self.mark((), root)
        self.only(root, ("System", "Units", "DefaultExperiment", "Annotations"))
        self.units = self.read_units(root, SSD_NS)
        system = _children(root, SSD_NS, "System")[0]
        doc: dict[str, Any] = {"sra": 1, "model": system.get("name")}
        self.mark(("model",), system, "name")
        if system.get("description") is not None:
            doc["description"] = system.get("description")
        model = self.ours(root).get(ANN_MODEL)
        extra = self.json(model) if model is not None else {}
        if isinstance(extra, dict) and isinstance(extra.get("types"), list):
            self.user_types(extra["types"], model)  # before the components that use them
        self.system(system, "")
        if self.components:
            doc["components"] = self.components
        connections = self.nodes()
        if connections:
            doc["connections"] = connections
        if self.subsystems:
            doc["subsystems"] = self.subsystems
        if not isinstance(extra, dict) or set(extra) - set(MODEL_SECTIONS):
            raise self.error(f"annotation {ANN_MODEL!r} holds a JSON object with keys of {', '.join(MODEL_SECTIONS)}", model)
        for key in MODEL_SECTIONS:
            if key in extra:
                doc[key] = extra[key]
                self.mark((key,), model)
        experiment = _children(root, SSD_NS, "DefaultExperiment")
        if experiment and "experiment" not in doc:
            exp = experiment[0]
            doc["experiment"] = {k: resolve_scalar(exp.get(a)) for k, a in (("t_start", "startTime"), ("t_end", "stopTime"))
                                 if exp.get(a) is not None}
            self.mark(("experiment",), exp)
        return doc


def parse(data: bytes, file: str) -> etree._Element:
    """The root element of an SSD file, hardened; XML syntax errors are located."""
    refuse_doctype(data, file)
    parser = etree.XMLParser(resolve_entities=False, no_network=True, load_dtd=False, dtd_validation=False,
                             huge_tree=False, remove_comments=True, remove_pis=True)
    try:
        root = etree.fromstring(data, parser)
    except etree.XMLSyntaxError as err:
        line, col = err.position if err.position else (1, 1)
        raise InputError(f"malformed XML: {err.msg}", SourcePos(file=file, line=line or 1, col=max(col, 1))) from None
    for el in root.iter():
        if not isinstance(el.tag, str) and not isinstance(el, (etree._Comment, etree._ProcessingInstruction)):
            raise InputError("entity references are not supported", SourcePos(file=file, line=el.sourceline or 1, col=1))
        if isinstance(el.tag, str) and el.tag.startswith("{http://www.w3.org/2001/XInclude}"):
            raise InputError("XInclude is not supported", SourcePos(file=file, line=el.sourceline or 1, col=1))
    return root


def version_of(root: etree._Element, file: str, lines: list[str]) -> str:
    """The SSP version of a parsed SSD ('1.0' or '2.0'), from the root's ``version``."""
    where = locate(lines, file, root, "version")
    if root.tag != f"{{{SSD_NS}}}SystemStructureDescription":
        raise InputError(f"not an SSD: the root element must be ssd:SystemStructureDescription in namespace {SSD_NS}", where)
    version = root.get("version", "")
    if version not in VERSIONS:
        raise InputError(f"unknown SSP version {version!r} (known: {', '.join(VERSIONS)})", where)
    return version


def read_ssd(data: bytes, file: str) -> Netlist:
    """Parse, validate and map an SSD document to a Netlist whose SourceMap points into it."""
    root = parse(data, file)
    text = data.decode("utf-8", errors="replace")
    version = version_of(root, file, text.splitlines())
    schema.validate(root, version, file)
    reader = _Reader(file, text, version)
    return to_netlist(reader.document(root), reader.smap)
