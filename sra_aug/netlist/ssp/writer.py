"""Netlist -> SSD document (SSP 1.0 or 2.0).

Components become ``ssd:Component`` elements with one ``ssd:Connector`` per port of their type
(signal ports as input/output with ``ssc:Real``, physical ports as ``inout`` in SSP 1.0 and
``unspecified`` in 2.0, their domain in an annotation of ours), parameters and start values an
inline ``ssv:ParameterSet``, each node a star of ``ssd:Connection`` elements from its first
port (from its output for a signal node). What SSP has no place for (library type, outputs,
experiment settings, faults, requirements, the change log) is kept in annotations of type
``org.sra-aug.*`` that other tools ignore. The result is validated against the official schema.
"""

from __future__ import annotations

import json
import math
import re
from typing import Any

from lxml import etree

from sra_aug.errors import InputError
from sra_aug.library import registry
from sra_aug.library.types import ComponentType
from sra_aug.netlist.model import Component, Netlist, Subsystem
from sra_aug.netlist.scalars import format_number
from sra_aug.netlist.ssp import schema
from sra_aug.netlist.ssp.mapping import (
    ANN_COMPONENT, ANN_MODEL, ANN_PORT, ANN_SUBSYSTEM, ANN_TABLE, ANN_WRITTEN, COMPONENT_MIME, MODEL_SECTIONS, NSMAP,
    SRA_NS, SSC_NS, SSD_NS, SSV_NS, SUBSYSTEM_MIME, VERSIONS, source_uri,
)
from sra_aug.netlist.ssp.units_map import UnitDef, base_unit_attrs, definition
from sra_aug.units import UnitError, parse_quantity

_XS_DOUBLE = r"[-+]?(?:[0-9]+(?:\.[0-9]*)?|\.[0-9]+)(?:[eE][-+]?[0-9]+)?"
_QUANTITY = re.compile(rf"({_XS_DOUBLE}) (\S+)")


def _q(ns: str, tag: str) -> str:
    return f"{{{ns}}}{tag}"


def _sub(parent: etree._Element, ns: str, tag: str, **attrs: str) -> etree._Element:
    return etree.SubElement(parent, _q(ns, tag), {k: v for k, v in attrs.items() if v is not None})


def _annotation(annotations: etree._Element, kind: str, tag: str, **attrs: str) -> etree._Element:
    """One ``ssc:Annotation`` of ours holding one element in our namespace; returns that element."""
    ann = _sub(annotations, SSC_NS, "Annotation", type=kind)
    return _sub(ann, SRA_NS, tag, **attrs)


class _Writer:
    def __init__(self, netlist: Netlist, version: str) -> None:
        self.netlist = netlist
        self.version = version
        self.units: dict[str, UnitDef] = {}
        self.registry = registry()

    # -- parameters -------------------------------------------------------------------------

    def real(self, pset: etree._Element, name: str, value: Any, declared: str | None) -> None:
        """A real value: a number, or a quantity text written as value + unit."""
        param = _sub(pset, SSV_NS, "Parameter", name=name)
        if isinstance(value, (int, float)):
            _sub(param, SSV_NS, "Real", value=double_text(value))
            return
        m = _QUANTITY.fullmatch(value)
        if m is not None:
            try:
                unit = definition(m.group(2))
            except UnitError:
                unit = None
            if unit is not None and (declared is None or _same_dim(unit, declared)):
                self.units[unit.name] = unit
                _sub(param, SSV_NS, "Real", value=m.group(1), unit=unit.name)
                return
        if declared is None:  # not a quantity, and no declared unit to read it against
            _sub(param, SSV_NS, "String", value=value)
            return
        # Written in a form SSP cannot hold ("2k", "10mm"): the SI value for other tools, the
        # text in our annotation so that it reads back as written.
        try:
            si = parse_quantity(value, declared or "")
        except UnitError as err:
            raise InputError(f"parameter {name!r}: {err}") from None
        attrs = {"value": double_text(si)}
        if declared:
            self.units[declared] = definition(declared)
            attrs["unit"] = declared
        _sub(param, SSV_NS, "Real", **attrs)
        anns = _sub(param, SSV_NS, "Annotations")
        _annotation(anns, ANN_WRITTEN, "Written").text = value

    def value(self, pset: etree._Element, name: str, value: Any, kind: str, declared: str | None) -> None:
        if isinstance(value, list):  # a table or list: SSP 1.0 has no arrays, so JSON text
            param = _sub(pset, SSV_NS, "Parameter", name=name)
            _sub(param, SSV_NS, "String", value=json.dumps(value))
            _annotation(_sub(param, SSV_NS, "Annotations"), ANN_TABLE, "Table")
        elif isinstance(value, bool):
            param = _sub(pset, SSV_NS, "Parameter", name=name)
            _sub(param, SSV_NS, "Boolean", value=format_number(value))
        elif isinstance(value, int) and kind == "integer":
            param = _sub(pset, SSV_NS, "Parameter", name=name)
            _sub(param, SSV_NS, "Integer", value=str(value))
        elif isinstance(value, str) and kind == "choice":
            param = _sub(pset, SSV_NS, "Parameter", name=name)
            _sub(param, SSV_NS, "String", value=value)
        else:
            self.real(pset, name, value, declared)

    def bindings(self, el: etree._Element, set_name: str, items: list[tuple[str, Any, str, str | None]]) -> None:
        """An inline ParameterSet of (name, value, kind, declared unit) items, if any."""
        if not items:
            return
        binding = _sub(_sub(el, SSD_NS, "ParameterBindings"), SSD_NS, "ParameterBinding")
        pset = _sub(_sub(binding, SSD_NS, "ParameterValues"), SSV_NS, "ParameterSet",
                    version=self.version, name=set_name)
        params = _sub(pset, SSV_NS, "Parameters")
        for name, value, kind, declared in items:
            self.value(params, name, value, kind, declared)

    # -- elements -----------------------------------------------------------------------------

    def connector(self, conns: etree._Element, port) -> None:
        if port.causality is not None:
            c = _sub(conns, SSD_NS, "Connector", name=port.name, kind=port.causality)
            _sub(c, SSC_NS, "Real")
            return
        kind = "inout" if self.version == "1.0" else "unspecified"
        c = _sub(conns, SSD_NS, "Connector", name=port.name, kind=kind)
        _annotation(_sub(c, SSD_NS, "Annotations"), ANN_PORT, "Port", domain=port.domain)

    def component(self, elements: etree._Element, comp: Component) -> None:
        try:
            ctype: ComponentType = self.registry[comp.type]
        except KeyError as err:
            raise InputError(f"component {comp.name!r}: {err}") from None
        el = _sub(elements, SSD_NS, "Component", name=comp.name, type=COMPONENT_MIME,
                  source=source_uri(comp.type), description=comp.doc)
        conns = _sub(el, SSD_NS, "Connectors")
        for port in ctype.ports:
            self.connector(conns, port)
        if not ctype.ports:
            el.remove(conns)
        items = []
        for name, value in comp.params.items():
            p = ctype.parameter(name) if ctype.has_parameter(name) else None
            items.append((name, value, p.kind if p else "real", p.unit if p else None))
        units = {v.name: v.unit for v in ctype.variables}
        for name, value in comp.init.items():
            items.append((name, value, "real", units.get(name)))
        self.bindings(el, comp.name, items)
        _annotation(_sub(el, SSD_NS, "Annotations"), ANN_COMPONENT, "Component", type=comp.type)

    def subsystem(self, elements: etree._Element, sub: Subsystem) -> None:
        el = _sub(elements, SSD_NS, "Component", name=sub.name, type=SUBSYSTEM_MIME, source=sub.file)
        if sub.expose:
            conns = _sub(el, SSD_NS, "Connectors")
            kind = "inout" if self.version == "1.0" else "unspecified"
            for name in sub.expose:
                _sub(conns, SSD_NS, "Connector", name=name, kind=kind)
        self.bindings(el, sub.name, [(k, v, "real", None) for k, v in sub.params.items()])
        info = _annotation(_sub(el, SSD_NS, "Annotations"), ANN_SUBSYSTEM, "Subsystem")
        for name, ref in sub.expose.items():
            _sub(info, SRA_NS, "Expose", name=name).text = ref

    def connections(self, system: etree._Element) -> None:
        if not self.netlist.connections:
            return
        out = _sub(system, SSD_NS, "Connections")
        for node in self.netlist.connections:
            hub = self.output_of(node) or node[0]
            for ref in node:
                if ref == hub:
                    continue
                a, b = (hub, ref) if self.is_input(ref) or not self.is_input(hub) else (ref, hub)
                (ea, ca), (eb, cb) = (r.rsplit(".", 1) for r in (a, b))  # components may be dotted (f1.R1)
                _sub(out, SSD_NS, "Connection", startElement=ea, startConnector=ca, endElement=eb, endConnector=cb)

    def port_of(self, ref: str):
        comp, _, port = ref.rpartition(".")
        for c in self.netlist.components:
            if c.name == comp and c.type in self.registry:
                t = self.registry[c.type]
                return t.port(port) if any(p.name == port for p in t.ports) else None
        return None

    def is_input(self, ref: str) -> bool:
        p = self.port_of(ref)
        return p is not None and p.causality == "input"

    def output_of(self, node: list[str]) -> str | None:
        first = node[0]
        p = self.port_of(first)
        if p is None or p.causality != "input":
            return None
        return next((r for r in node if (q := self.port_of(r)) is not None and q.causality == "output"), None)

    # -- document -----------------------------------------------------------------------------

    def document(self) -> etree._Element:
        nl = self.netlist
        if not nl.model:
            raise InputError("an SSD needs a model name (the name of its system)")
        for ref in (r for node in nl.connections for r in node):
            if "." not in ref:
                raise InputError(f"connection {ref!r}: a port reference is <component>.<port>")
        root = etree.Element(_q(SSD_NS, "SystemStructureDescription"), nsmap=NSMAP, version=self.version, name=nl.model)
        system = _sub(root, SSD_NS, "System", name=nl.model, description=nl.description)
        if nl.components or nl.subsystems:
            elements = _sub(system, SSD_NS, "Elements")
            for comp in nl.components:
                self.component(elements, comp)
            for sub in nl.subsystems:
                self.subsystem(elements, sub)
        self.connections(system)
        if self.units:
            units = _sub(root, SSD_NS, "Units")
            for unit in self.units.values():
                u = _sub(units, SSC_NS, "Unit", name=unit.name)
                _sub(u, SSC_NS, "BaseUnit", **base_unit_attrs(unit))
        self.default_experiment(root)
        doc = nl.model_dump(mode="json", by_alias=True, exclude_defaults=True)
        extra = {k: doc[k] for k in MODEL_SECTIONS if k in doc}
        if extra:
            model = _annotation(_sub(root, SSD_NS, "Annotations"), ANN_MODEL, "Model")
            model.text = json.dumps(extra, ensure_ascii=False, sort_keys=False)
        return root

    def default_experiment(self, root: etree._Element) -> None:
        """Start and stop time in SI for other tools (our annotation keeps them as written)."""
        attrs = {}
        for attr, value in (("startTime", self.netlist.experiment.t_start), ("stopTime", self.netlist.experiment.t_end)):
            try:
                si = parse_quantity(value, "s")
            except UnitError:
                continue
            if math.isfinite(si):
                attrs[attr] = format_number(si)
        if attrs:
            _sub(root, SSD_NS, "DefaultExperiment", **attrs)


def double_text(value: int | float) -> str:
    """A number as an xs:double (which spells the infinities INF and -INF, and NaN)."""
    if isinstance(value, float) and not math.isfinite(value):
        return "NaN" if math.isnan(value) else ("INF" if value > 0 else "-INF")
    return format_number(value)


def _same_dim(unit: UnitDef, declared: str) -> bool:
    try:
        return definition(declared).dim == unit.dim
    except UnitError:
        return False


def ssd_bytes(netlist: Netlist, version: str = "1.0") -> bytes:
    """The SSD document of a netlist, validated against the official schema of ``version``."""
    if version not in VERSIONS:
        raise InputError(f"unknown SSP version {version!r} (known: {', '.join(VERSIONS)})")
    try:
        root = _Writer(netlist, version).document()
    except ValueError as err:  # lxml refuses control characters, which XML 1.0 cannot hold
        raise InputError(f"cannot write as SSD: {err}") from None
    errors = schema.schema_errors(root, version)
    if errors:  # a bug of ours, not of the input: say so plainly
        raise RuntimeError(f"written SSD violates the SSP {version} schema: {errors[0][1]}")
    return etree.tostring(root, pretty_print=True, xml_declaration=True, encoding="UTF-8")
