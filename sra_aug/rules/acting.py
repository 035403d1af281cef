"""Which faults can act: nodes whose across variable is imposed, and the components that consume.

A fault only matters where it can change something. A one-pin fault (short to ground, sticking,
leakage, heat loss) on a node whose across variable a reference imposes (a ground, a fixed
flange, a fixed temperature, an ideal pressure source) carries a flow and changes nothing else;
an open contact in the grounding pin itself leaves the circuit floating (singular); a bridge across
an ideal across source (both terminals of a voltage source) short-circuits the source — a 12 kA
flow in the paper's Figure 2 circuit with nothing else changed — instead of connecting "two
junctions of consuming components" as the paper's bridge does.

The imposition is read off each type's equations, not off a list of names: the equations that
hold no through variable of a physical port relate the across variables and the component's own
unknowns. When there are more of them than own unknowns they can take up (a maximum matching), the
rest constrain the across variables alone: ``p.v = 0`` of a ground, ``flange.phi = phi0`` of a
fixed flange, ``v = V`` with ``v = p.v - n.v`` of a voltage source. A resistor, capacitor or
current source has no such surplus (its own current takes up its second equation).
"""

from __future__ import annotations

from functools import lru_cache

import networkx as nx

from sra_aug import expr as ex
from sra_aug.library.domains import DOMAINS
from sra_aug.library.types import ComponentType
from sra_aug.rules.graph import COMPONENT, ModelGraph, split_ref

#: Tags of components that do not consume: they drive or observe (see the library's tags).
NOT_CONSUMING = frozenset({"source", "sensor"})


def _physical_ports(t: ComponentType):
    return [p for p in t.ports if not DOMAINS[p.domain].is_signal]


@lru_cache(maxsize=None)
def imposes_across(t: ComponentType) -> bool:
    """Whether the type's equations constrain its ports' across variables by themselves."""
    try:
        eqs = t.equations("")
    except (ValueError, KeyError):  # a type that cannot stand alone with its defaults imposes nothing known
        return False
    physical = _physical_ports(t)
    through = {f"{p.name}.{DOMAINS[p.domain].through}" for p in physical}
    across = {f"{p.name}.{DOMAINS[p.domain].across}" for p in physical}
    known = {p.name for p in t.parameters} | {ex.TIME.args[0]}
    known |= {p.name for p in t.ports if DOMAINS[p.domain].is_signal and p.causality == "input"}
    g = nx.Graph()
    rows = []
    for k, e in enumerate(eqs):
        names = {s.args[0] for s in ex.free_symbols(e)}
        if names & through or not names & (across | {v.name for v in t.variables} | _outputs(t)):
            continue
        rows.append(("eq", k))
        g.add_node(("eq", k))
        for n in names - known - across:
            g.add_edge(("eq", k), ("var", n))
    if not rows:
        return False
    matching = nx.bipartite.maximum_matching(g, top_nodes=rows) if g.number_of_edges() else {}
    return any(r not in matching for r in rows)


def _outputs(t: ComponentType) -> set[str]:
    return {p.name for p in t.ports if DOMAINS[p.domain].is_signal and p.causality == "output"}


def fixes_node(t: ComponentType) -> bool:
    """A one-port reference: its single physical port's across variable is imposed (ground, fixed
    flange, fixed or prescribed temperature, ideal pressure source)."""
    return len(_physical_ports(t)) == 1 and imposes_across(t)


def is_ground(t: ComponentType) -> bool:
    """A potential reference: only differences of its domain's across variable count, so the
    reference itself is no physical part that could come loose (the electrical ground)."""
    ports = _physical_ports(t)
    return len(ports) == 1 and ports[0].domain == "electrical" and fixes_node(t)


def ideal_across_source(t: ComponentType) -> bool:
    """A source between two nodes that imposes their difference (an ideal voltage source)."""
    ports = _physical_ports(t)
    return "source" in t.tags and len(ports) == 2 and ports[0].domain == ports[1].domain and imposes_across(t)


def consuming(graph: ModelGraph, name: str) -> bool:
    """A nominal component that takes up a flow: no source, sensor, reference or fault element."""
    if graph.kind(name) != COMPONENT or graph.is_fault_element(name):
        return False
    t = graph.ctype(name)
    return not (t.tags & NOT_CONSUMING) and not fixes_node(t)


def fixed_nets(graph: ModelGraph, nets: list[int]) -> bool:
    """Whether a reference on any of the nets imposes their across variable."""
    for net in nets:
        for ref in graph.net_ports(net):
            comp = split_ref(ref)[0]
            if graph.kind(comp) == COMPONENT and not graph.is_fault_element(comp) and fixes_node(graph.ctype(comp)):
                return True
    return False


def source_spans(graph: ModelGraph, group_of: dict[int, int]) -> set[tuple[int, int]]:
    """Pairs of connections (group indices, sorted) that are the two terminals of an ideal across source."""
    out = set()
    for comp in graph.components():
        if graph.is_fault_element(comp) or not ideal_across_source(graph.ctype(comp)):
            continue
        groups = sorted({group_of[n] for n in graph.ports(comp).values()})
        if len(groups) == 2:
            out.add((groups[0], groups[1]))
    return out


def explicit_warnings(graph: ModelGraph, one_pin, two_pin, bridges) -> list[str]:
    """Warnings for targets a selection names explicitly that cannot act (placed as asked)."""
    out = []
    groups = graph.connections()
    group_of = {n: i for i, g in enumerate(groups) for n in g}
    for t in one_pin or ():
        net = graph.net_of(str(t.value))
        if net is not None and fixed_nets(graph, groups[group_of[net]]):
            out.append(f"one-pin: {t.value} is on a node a reference fixes; a fault there changes nothing")
    for t in two_pin or ():
        comp = split_ref(str(t.value))[0]
        if graph.kind(comp) == COMPONENT and is_ground(graph.ctype(comp)):
            out.append(f"two-pin: {t.value} is the grounding pin; opened, the circuit floats")
    spans = source_spans(graph, group_of)
    for t in bridges or ():
        a, b = (group_of[graph.net_of(ref)] for ref in t.value)
        if (min(a, b), max(a, b)) in spans:
            out.append(f"bridge {t.value[0]}~{t.value[1]} spans an ideal source; it only short-circuits the source")
    return out
