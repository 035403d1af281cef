"""ConnectorFaults: two-pin elements at connected ports, one-pin elements on connections.

``connector.two-pin`` splits a connected port off its node and puts the element between the port
and the node (loose contact, breakage, obstruction...): one per connected port of each candidate
component, as the paper's Figure 4 adds "a fault with two pins for each connected connector".
``connector.one-pin`` attaches an element to a connection as a whole (short to ground, sticking,
leakage, heat loss): one per connection, on the net the nominal model wrote, so that two-pin
faults placed on the same connection do not multiply it. Proposed faults can act
(:mod:`sra_aug.rules.acting`): no one-pin fault on a node a reference fixes, no two-pin fault in
the grounding pin; targets named in a selection file are placed as given.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

from sra_aug.rules.acting import fixed_nets, is_ground
from sra_aug.errors import InputError
from sra_aug.rules.base import connected_port, register_rule
from sra_aug.rules.editor import GraphEditor
from sra_aug.rules.graph import ModelGraph, split_ref
from sra_aug.rules.kinds import FaultKind, element_ports, fault_record, placeable
from sra_aug.rules.selection import Selection


@dataclass(frozen=True)
class PortCandidate:
    """A two-pin fault of ``kind`` at the port ``target``."""

    target: str
    kind: FaultKind


@dataclass(frozen=True)
class NodeCandidate:
    """A one-pin fault of ``kind`` on ``net``, the first net of the connection of ``target``."""

    target: str
    net: int
    kind: FaultKind


def _check_physical_ports(targets) -> Callable[[ModelGraph, Selection], list[str]]:
    """The check of explicit connector ports (``targets(selection)``): connected, not signal ports."""
    def check(graph: ModelGraph, selection: Selection) -> list[str]:
        for t in targets(selection) or ():
            if graph.net_domain(connected_port(graph, str(t.value), t)) == "signal":
                raise InputError(f"connectors: {t.value} is a signal port (signal faults go under signals:)", t.pos)
        return []
    return check


@register_rule
@dataclass(frozen=True)
class TwoPin:
    """A two-pin connector fault at each connected port of the candidate components."""

    name = "connector.two-pin"
    fault_class = "connector"
    check_targets = staticmethod(_check_physical_ports(lambda selection: selection.two_pin))
    selection: Selection

    def _ports(self, graph: ModelGraph) -> list[str]:
        if self.selection.two_pin is not None:
            return [str(t.value) for t in self.selection.two_pin]
        out = []
        for comp in graph.components():
            # the grounding pin is no contact that could come loose: opened, the circuit floats
            if not self.selection.picks(graph, comp) or is_ground(graph.ctype(comp)):
                continue
            for port, net in graph.ports(comp).items():
                if len(graph.net_ports(net)) >= 2:
                    out.append(f"{comp}.{port}")
        return out

    def candidates(self, graph: ModelGraph) -> list[PortCandidate]:
        placed = graph.placed("connector")
        out = []
        for ref in self._ports(graph):
            domain = graph.port(ref).domain
            if not self.selection.covers_physical(domain):
                continue
            for kind in placeable("connector", domain, 2, self.selection.kinds):
                if (kind.kind, ref) not in placed:
                    out.append(PortCandidate(ref, kind))
        return out

    def rewrite(self, candidate: PortCandidate, editor: GraphEditor) -> None:
        name = editor.graph.fresh_name(candidate.kind.prefix)
        node_port, port_port = element_ports(candidate.kind, editor.graph.registry[candidate.kind.element])
        editor.insert_between(candidate.target, name, candidate.kind.element, node_port=node_port, port_port=port_port)
        editor.add_fault(fault_record(candidate.kind, name, candidate.target, name))


@register_rule
@dataclass(frozen=True)
class OnePin:
    """A one-pin connector fault on each connection that touches a candidate component."""

    name = "connector.one-pin"
    fault_class = "connector"
    check_targets = staticmethod(_check_physical_ports(lambda selection: selection.one_pin))
    selection: Selection

    def _connections(self, graph: ModelGraph) -> list[tuple[str, list[int]]]:
        """(target port, nets of the connection) pairs."""
        groups = graph.connections()
        if self.selection.one_pin is not None:
            by_net = {n: g for g in groups for n in g}
            return [(str(t.value), by_net[graph.resolve_net(str(t.value))]) for t in self.selection.one_pin]
        out = []
        for group in groups:
            nominal = graph.nominal_ports(group)
            picked = any(self.selection.picks(graph, split_ref(r)[0]) for r in nominal)
            # on a node a reference holds (ground, fixed flange, fixed temperature) a one-pin
            # fault only carries a flow into the reference: it changes nothing
            if picked and len(nominal) >= 2 and not fixed_nets(graph, group):
                out.append((nominal[0], group))
        return out

    def candidates(self, graph: ModelGraph) -> list[NodeCandidate]:
        placed = graph.placed("connector")
        out = []
        for target, group in self._connections(graph):
            domain = graph.net_domain(group[0])
            if not self.selection.covers_physical(domain):
                continue
            on_connection = [r for n in group for r in graph.net_ports(n)]
            for kind in placeable("connector", domain, 1, self.selection.kinds):
                if not any((kind.kind, r) in placed for r in on_connection):
                    out.append(NodeCandidate(target, group[0], kind))
        return out

    def rewrite(self, candidate: NodeCandidate, editor: GraphEditor) -> None:
        graph = editor.graph
        name = graph.fresh_name(candidate.kind.prefix)
        (port,) = element_ports(candidate.kind, graph.registry[candidate.kind.element])
        editor.attach(candidate.net, name, candidate.kind.element, port=port)
        editor.add_fault(fault_record(candidate.kind, name, candidate.target, name))
