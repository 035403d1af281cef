"""BridgeFaults: an intensity-driven connection between two nodes of one domain.

Candidate pairs are given explicitly (pairs of port references, each naming the node it is on),
or proposed: nodes of the same physical domain at most ``bridge-hops`` nominal consuming
components apart in the model graph, never both terminals of an ideal source. All pairs are never proposed blindly: that would be quadratic in the model
size and mostly meaningless. A fault is named ``<prefix><n>`` by the catalogue's prefix (e.g.
``short1``); its target is ``a~b``, the first nominal port of each node.
"""

from __future__ import annotations

from dataclasses import dataclass

from sra_aug.rules.acting import consuming, fixed_nets, source_spans
from sra_aug.errors import InputError
from sra_aug.rules.base import connected_port, register_rule
from sra_aug.rules.editor import GraphEditor
from sra_aug.rules.graph import COMPONENT, ModelGraph, split_ref
from sra_aug.rules.kinds import FaultKind, element_ports, fault_record, placeable
from sra_aug.rules.selection import Selection


@dataclass(frozen=True)
class BridgeCandidate:
    """A bridge of ``kind`` between the connections of ports ``a`` and ``b`` (on their first nets)."""

    a: str
    b: str
    nets: tuple[int, int]
    kind: FaultKind

    @property
    def target(self) -> str:
        return f"{self.a}~{self.b}"


def _group_index(graph: ModelGraph) -> tuple[list[list[int]], dict[int, int]]:
    groups = graph.connections()
    return groups, {n: i for i, g in enumerate(groups) for n in g}


def proposed_pairs(graph: ModelGraph, selection: Selection) -> list[tuple[int, int]]:
    """Pairs of connections (indices into graph.connections()) within ``bridge_hops`` components.

    A breadth-first search from each connection through nominal *consuming* components (no
    source, sensor or reference: :func:`sra_aug.rules.acting.consuming`), so the two ends are
    junctions separated by at least one consumer, as the paper's Figure 2 bridge; a pair
    qualifies when both ends have the same selected physical domain and one end touches a picked
    component, and not when it spans an ideal across source or joins two fixed nodes (a bridge
    there short-circuits the source or links two references and changes nothing else).
    """
    groups, index = _group_index(graph)
    comps_of = [
        {split_ref(r)[0] for r in graph.nominal_ports(g) if graph.kind(split_ref(r)[0]) == COMPONENT}
        for g in groups
    ]
    picked = [any(selection.picks(graph, c) for c in comps) for comps in comps_of]
    consumers = [{c for c in comps if consuming(graph, c)} for comps in comps_of]
    fixed = [fixed_nets(graph, g) for g in groups]
    spans = source_spans(graph, index)
    domains = [graph.net_domain(g[0]) for g in groups]
    pairs: set[tuple[int, int]] = set()
    for start, group in enumerate(groups):
        if not selection.covers_physical(domains[start]):
            continue
        frontier, seen = {start}, {start}
        for _ in range(selection.bridge_hops):
            if not frontier:
                break  # the connected part is exhausted: more hops reach nothing new
            nxt = set()
            for gi in frontier:
                for comp in consumers[gi]:
                    nxt.update(index[n] for n in graph.ports(comp).values())
            frontier = nxt - seen
            seen |= nxt
        for other in seen - {start}:
            pair = (min(start, other), max(start, other))
            if domains[other] != domains[start] or not (picked[start] or picked[other]):
                continue
            if pair not in spans and not (fixed[start] and fixed[other]):
                pairs.add(pair)
    return sorted(pairs)


def _check_pairs(graph: ModelGraph, selection: Selection) -> list[str]:
    """Explicit bridges join two different nodes of one domain."""
    for t in selection.bridges or ():
        a, b = (connected_port(graph, ref, t) for ref in t.value)
        if a == b:
            raise InputError(f"bridge between {t.value[0]} and {t.value[1]}: both are on one node", t.pos)
        da, db = graph.net_domain(a), graph.net_domain(b)
        if da != db:
            raise InputError(
                f"bridge between nodes of different domains: {t.value[0]} is {da}, {t.value[1]} is {db}", t.pos
            )
    return []


@register_rule
@dataclass(frozen=True)
class NodePair:
    """A bridge fault between two nodes of the same domain (given, or proposed within k hops)."""

    name = "bridge.node-pair"
    fault_class = "bridge"
    check_targets = staticmethod(_check_pairs)
    selection: Selection

    def _pairs(self, graph: ModelGraph) -> list[tuple[str, str, tuple[int, int]]]:
        groups, index = _group_index(graph)
        if self.selection.bridges is not None:
            out = []
            for t in self.selection.bridges:
                a, b = t.value
                ga, gb = index[graph.resolve_net(a)], index[graph.resolve_net(b)]
                out.append((a, b, (min(ga, gb), max(ga, gb))))
            return out
        return [
            (graph.nominal_ports(groups[i])[0], graph.nominal_ports(groups[j])[0], (i, j))
            for i, j in proposed_pairs(graph, self.selection)
        ]

    def candidates(self, graph: ModelGraph) -> list[BridgeCandidate]:
        groups, index = _group_index(graph)
        bridged: set[tuple[str, tuple[int, int]]] = set()
        for f in graph.faults:
            if f.fault_class == "bridge" and graph.has_component(f.element):
                ga, gb = (index[n] for n in graph.ports(f.element).values())
                bridged.add((f.kind, (min(ga, gb), max(ga, gb))))
        out = []
        for a, b, pair in self._pairs(graph):
            domain = graph.net_domain(groups[pair[0]][0])
            if not self.selection.covers_physical(domain):
                continue
            for kind in placeable("bridge", domain, None, self.selection.kinds):
                if (kind.kind, pair) not in bridged:
                    bridged.add((kind.kind, pair))
                    out.append(BridgeCandidate(a, b, (groups[pair[0]][0], groups[pair[1]][0]), kind))
        return out

    def rewrite(self, candidate: BridgeCandidate, editor: GraphEditor) -> None:
        graph = editor.graph
        name = graph.fresh_name(candidate.kind.prefix)
        ports = element_ports(candidate.kind, graph.registry[candidate.kind.element])
        editor.add_bridge(*candidate.nets, name, candidate.kind.element, ports=(ports[0], ports[1]))
        editor.add_fault(fault_record(candidate.kind, name, candidate.target, name))
