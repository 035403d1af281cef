"""The GraphEditor: the only way to change a ModelGraph, and the writer of its change log.

Every operation appends one :class:`sra_aug.netlist.model.Change` (op, rule, target, before,
after) to ``graph.changes``; the log travels in the netlist's ``changes:`` section and is what
``sra diff`` reads, so provenance is kept rather than reconstructed. Nets in the records are
given as their port lists, which stay meaningful after a save and a reload (net ids do not).

The editor checks what it can check locally (names unique, ports declared, domains of a new
element matching the nets it joins); the pipeline checks the whole graph after each rule.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from sra_aug.errors import InputError
from sra_aug.library.types import ComponentType
from sra_aug.netlist.model import Change, Component, Fault
from sra_aug.rules.graph import COMPONENT, ModelGraph


class GraphEditor:
    """Edits one graph on behalf of a rule (``rule`` names it in the change records)."""

    def __init__(self, graph: ModelGraph, rule: str | None = None) -> None:
        self.graph = graph
        self.rule = rule

    # helpers ---------------------------------------------------------------------------------
    def _record(self, op: str, target: str, before: dict | None, after: dict | None) -> None:
        self.graph.changes.append(Change(op=op, rule=self.rule, target=target, before=before, after=after))

    def _type(self, type_name: str) -> ComponentType:
        try:
            return self.graph.registry[type_name]
        except KeyError as err:
            raise InputError(str(err)) from None

    def _new_component(self, name: str, type_name: str, params: Mapping[str, Any] | None) -> ComponentType:
        if self.graph.has_component(name):
            raise InputError(f"a component named {name!r} exists already")
        ctype = self._type(type_name)
        for p in params or {}:
            if not ctype.has_parameter(p):
                raise InputError(f"{type_name} has no parameter {p!r}")
        comp = Component(name=name, type=type_name, params=dict(params or {}))
        self.graph._add_component(comp, ctype)
        return ctype

    def _check_port(self, ctype: ComponentType, port: str, domain: str | None, where: str) -> None:
        try:
            declared = ctype.port(port)
        except KeyError:
            raise InputError(f"{ctype.name} has no port {port!r}") from None
        if domain is not None and declared.domain != domain:
            raise InputError(f"{ctype.name}.{port} is {declared.domain}, but the node of {where} is {domain}")

    def _existing(self, name: str) -> Component:
        if not self.graph.has_component(name) or self.graph.kind(name) != COMPONENT:
            raise InputError(f"no component named {name!r}")
        return self.graph.component(name)

    # operations ------------------------------------------------------------------------------
    def replace_component(self, name: str, new_type: str) -> None:
        """Give a component another type, keeping its name, parameters, start values and nets."""
        old = self._existing(name)
        ctype = self._type(new_type)
        for port in self.graph.ports(name):
            self._check_port(ctype, port, self.graph.port(f"{name}.{port}").domain, f"{name}.{port}")
        for p in old.params:
            if not ctype.has_parameter(p):
                raise InputError(f"{new_type} has no parameter {p!r} of {name}")
        self.graph._set_component(old.model_copy(update={"type": new_type}), ctype)
        self._record("replace_component", name, {"type": old.type}, {"type": new_type})

    def split_off(self, ref: str) -> int:
        """Move a connected port to a fresh net of its own; returns the new net."""
        old_net = self.graph.resolve_net(ref)
        before = self.graph.net_ports(old_net)
        self.graph._leave(ref)
        net = self.graph._new_net()
        self.graph._join(ref, net)
        self._record("split_off", ref, {"node": before}, {"node": self.graph.net_ports(old_net), "split": [ref]})
        return net

    def insert_between(
        self,
        ref: str,
        name: str,
        type_name: str,
        *,
        node_port: str,
        port_port: str,
        params: Mapping[str, Any] | None = None,
    ) -> None:
        """Put a new two-port element between a port and the rest of its net.

        The port leaves its net; ``name.node_port`` takes its place on the net and
        ``name.port_port`` joins the port on a fresh net.
        """
        old_net = self.graph.resolve_net(ref)
        declared = self.graph.port(ref)
        if declared is None:
            raise InputError(f"{ref} is a port of a subsystem: augment inside the subsystem's own model")
        domain = declared.domain
        before = self.graph.net_ports(old_net)
        ctype = self._new_component(name, type_name, params)
        try:
            self._check_port(ctype, node_port, domain, ref)
            self._check_port(ctype, port_port, domain, ref)
        except InputError:
            self.graph._remove_component(name)
            raise
        self.graph._leave(ref)
        self.graph._join(f"{name}.{node_port}", old_net)
        net = self.graph._new_net()
        self.graph._join(f"{name}.{port_port}", net)
        self.graph._join(ref, net)
        self._record(
            "insert_between",
            ref,
            {"node": before},
            {"element": name, "type": type_name, "node": self.graph.net_ports(old_net), "split": self.graph.net_ports(net)},
        )

    def attach(
        self, where: int | str, name: str, type_name: str, *, port: str, params: Mapping[str, Any] | None = None
    ) -> None:
        """Connect a new one-port element to a net (given by id or by a port reference on it)."""
        net = self.graph.resolve_net(where)
        before = self.graph.net_ports(net)
        ctype = self._new_component(name, type_name, params)
        try:
            self._check_port(ctype, port, self.graph.net_domain(net), self.graph.net_label(net))
        except InputError:
            self.graph._remove_component(name)
            raise
        self.graph._join(f"{name}.{port}", net)
        self._record("attach", self.graph.net_label(net), {"node": before},
                     {"element": name, "type": type_name, "node": self.graph.net_ports(net)})

    def add_bridge(
        self,
        a: int | str,
        b: int | str,
        name: str,
        type_name: str,
        *,
        ports: tuple[str, str],
        params: Mapping[str, Any] | None = None,
    ) -> None:
        """Connect a new two-port element between two distinct nets of the same domain."""
        net_a, net_b = self.graph.resolve_net(a), self.graph.resolve_net(b)
        label_a, label_b = self.graph.net_label(net_a), self.graph.net_label(net_b)
        if net_a == net_b:
            raise InputError(f"a bridge needs two different nodes, but {a} and {b} are on one node")
        dom_a, dom_b = self.graph.net_domain(net_a), self.graph.net_domain(net_b)
        if dom_a != dom_b:
            raise InputError(
                f"bridge between nodes of different domains: {label_a} is {dom_a}, {label_b} is {dom_b}"
            )
        before = {"nodes": [self.graph.net_ports(net_a), self.graph.net_ports(net_b)]}
        ctype = self._new_component(name, type_name, params)
        try:
            for port in ports:
                self._check_port(ctype, port, dom_a, label_a)
        except InputError:
            self.graph._remove_component(name)
            raise
        self.graph._join(f"{name}.{ports[0]}", net_a)
        self.graph._join(f"{name}.{ports[1]}", net_b)
        after = {"element": name, "type": type_name,
                 "nodes": [self.graph.net_ports(net_a), self.graph.net_ports(net_b)]}
        self._record("add_bridge", f"{label_a}~{label_b}", before, after)

    def set_parameter(self, name: str, parameter: str, value: Any) -> None:
        """Set one parameter value of a component (as written: a number or a quantity string)."""
        comp = self._existing(name)
        if not self.graph.ctype(name).has_parameter(parameter):
            raise InputError(f"component {name!r} ({comp.type}) has no parameter {parameter!r}")
        old = comp.params.get(parameter)
        self.graph._set_component(
            comp.model_copy(update={"params": {**comp.params, parameter: value}}), self.graph.ctype(name)
        )
        self._record("set_parameter", f"{name}.{parameter}", {"value": old}, {"value": value})

    def remove(self, name: str) -> None:
        """Remove a component with its connections (nets left empty disappear)."""
        comp = self._existing(name)
        ports = {port: self.graph.net_ports(net) for port, net in self.graph.ports(name).items()}
        for net in self.graph._remove_component(name):
            self.graph._drop_net_if_empty(net)
        dropped = self.graph._drop_faults_of(name)
        before = {"type": comp.type, "params": dict(comp.params), "ports": ports, "faults": dropped}
        self._record("remove", name, before, None)

    def join_through(self, name: str) -> None:
        """Remove an element that sits in the place of a connection (a two-pin connector or
        signal fault element) and join the nets it connected into one.

        The joined net is the lowest of them, the others' ports following its own in their order,
        so the connections the element had split come back as the netlist first wrote them."""
        comp = self._existing(name)
        ports = {port: self.graph.net_ports(net) for port, net in self.graph.ports(name).items()}
        nets = self.graph._remove_component(name)
        for net in nets[1:]:
            for ref in self.graph.net_ports(net):
                self.graph._leave(ref)
                self.graph._join(ref, nets[0])
        for net in nets:
            self.graph._drop_net_if_empty(net)
        dropped = self.graph._drop_faults_of(name)
        joined = self.graph.net_ports(nets[0]) if nets and nets[0] in self.graph.nets() else []
        self._record("join_through", name, {"type": comp.type, "params": dict(comp.params), "ports": ports,
                                            "faults": dropped}, {"node": joined})

    def restore_nominal(self, name: str, nominal_type: str) -> None:
        """Give a fault-augmented counterpart its nominal type back, keeping only the parameters
        the nominal type declares (the fault parameters go)."""
        old = self._existing(name)
        ctype = self._type(nominal_type)
        for port in self.graph.ports(name):
            self._check_port(ctype, port, self.graph.port(f"{name}.{port}").domain, f"{name}.{port}")
        params = {k: v for k, v in old.params.items() if ctype.has_parameter(k)}
        self.graph._set_component(old.model_copy(update={"type": nominal_type, "params": params}), ctype)
        self._record("restore_nominal", name, {"type": old.type, "params": dict(old.params)},
                     {"type": nominal_type, "params": params})

    def drop_fault(self, name: str) -> None:
        """Remove a fault record (its element, if any, stays)."""
        if not self.graph.has_fault(name):
            raise InputError(f"no fault named {name!r}")
        fault = next(f for f in self.graph.faults if f.name == name)
        self.graph._drop_fault(name)
        self._record("drop_fault", name, fault.model_dump(mode="json", by_alias=True, exclude_defaults=True), None)

    def add_fault(self, fault: Fault) -> None:
        """Add a fault record (the fault is data; its element was placed by an operation above)."""
        if self.graph.has_fault(fault.name):
            raise InputError(f"a fault named {fault.name!r} exists already")
        if not self.graph.has_component(fault.element):
            raise InputError(f"fault {fault.name!r}: no element named {fault.element!r}")
        self.graph._add_fault(fault)

