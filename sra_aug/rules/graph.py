"""The model graph: a bipartite networkx multigraph of components and nets.

A component node is joined to a net node by one edge per connected port, keyed by the port name
(a multigraph, so a component may put two of its ports on one net). Splitting a connection or
adding a bridge is then a local edit, and parallel elements need no dummy nodes.

Nets carry integer ids in the order in which the netlist first writes them; new nets get the next
id, so :meth:`ModelGraph.to_netlist` writes the nominal connections first and in their original
order, which keeps nominal-versus-augmented diffs small. Ports within a net keep the order in
which they joined it. Outside this module a net is named by any port reference on it.

The graph is mutated only through :class:`sra_aug.rules.editor.GraphEditor`.
"""

from __future__ import annotations

import itertools
import networkx as nx

from sra_aug.errors import InputError
from sra_aug.library.domains import DOMAINS
from sra_aug.library.types import ComponentType, Port, Registry, UnknownTypeError
from sra_aug.netlist.model import Change, Component, Fault, Netlist, SourcePos

#: Tags of fault element types (set by sra_aug.library.faults).
_ELEMENT_TAGS = frozenset({"fault.connector", "fault.bridge", "fault.signal"})

#: Node kinds of the bipartite graph.
COMPONENT, SUBSYSTEM, NET = "component", "subsystem", "net"


class GraphInvariantError(InputError):
    """The graph breaks an invariant: a port on two nets, mixed domains, two signal outputs."""


def split_ref(ref: str) -> tuple[str, str]:
    """'R1.p' -> ('R1', 'p'); a subsystem reference 'brakes.p_in' -> ('brakes', 'p_in'); a port of
    an expanded subsystem's component 'f1.R1.p' -> ('f1.R1', 'p') (port names have no dots)."""
    comp, dot, port = ref.rpartition(".")
    if not dot or not comp or not port:
        raise InputError(f"port reference {ref!r} is not of the form component.port")
    return comp, port


def _cnode(name: str) -> tuple[str, str]:
    return ("c", name)


def _nnode(net: int) -> tuple[str, int]:
    return ("n", net)


class ModelGraph:
    """Components and nets of one model, with the netlist's other sections kept beside them."""

    def __init__(self, base: Netlist, registry: Registry, share: bool = False) -> None:
        self.g = nx.MultiGraph()
        self.registry = registry
        self.base = base  # the sections the graph does not model (experiment, outputs, ...)
        self.share = share  # records shared with ``base`` and the netlist written, not copied
        self.faults: list[Fault] = []  # read freely; added and dropped through the editor only
        self.changes: list[Change] = [self._own(c) for c in base.changes]
        self._fault_names: set[str] = set()
        self._record_elements: set[str] = set()
        self._name_hint: dict[str, int] = {}
        self._next_net = 0
        self._seq = itertools.count()
        for f in base.faults:
            self._add_fault(self._own(f))

    def _own(self, record):
        """A record as the graph keeps it: a deep copy, or with ``share`` the record itself (the
        editor replaces records, never changes one, so sharing is safe for a caller that reads
        the written netlist only, as the scenario stage does with one graph per run)."""
        return record if self.share else record.model_copy(deep=True)

    # construction ---------------------------------------------------------------------------
    @classmethod
    def from_netlist(cls, netlist: Netlist, registry: Registry | None = None, *, share: bool = False,
                     check: bool = True) -> ModelGraph:
        """Build the graph; unknown types, components or ports and a port on two nets are errors.

        ``share``: keep the netlist's records instead of deep copies (see :meth:`_own`);
        ``check``: False skips the invariants of :meth:`check` (domains, signal outputs), for a
        caller that resolves the netlist it writes, which checks them with its own messages."""
        if registry is None:
            from sra_aug.library import registry as load_registry

            registry = load_registry()
        graph = cls(netlist, registry, share)
        for i, comp in enumerate(netlist.components):
            if graph.g.has_node(_cnode(comp.name)):
                raise InputError(f"duplicate component name {comp.name!r}", graph.pos(("components", i, "name")))
            try:
                ctype = registry[comp.type]
            except (UnknownTypeError, KeyError) as err:
                raise InputError(f"component {comp.name!r}: {err}", graph.pos(("components", i, "type"))) from None
            graph.g.add_node(_cnode(comp.name), kind=COMPONENT, component=graph._own(comp), ctype=ctype)
        for sub in netlist.subsystems:
            graph.g.add_node(_cnode(sub.name), kind=SUBSYSTEM, component=None, ctype=None)
        joined: set[str] = set()
        port_names: dict[str, set[str]] = {}  # by component type
        for i, conn in enumerate(netlist.connections):
            net = graph._new_net()
            for j, ref in enumerate(conn):
                try:
                    comp, port = split_ref(ref)
                except InputError as err:
                    raise InputError(err.message, graph.pos(("connections", i, j))) from None
                if not graph.g.has_node(_cnode(comp)):
                    raise InputError(f"connection names unknown component {comp!r}", graph.pos(("connections", i, j)))
                ctype = graph.g.nodes[_cnode(comp)]["ctype"]
                if ctype is not None and port not in port_names.setdefault(ctype.name, {p.name for p in ctype.ports}):
                    known = ", ".join(p.name for p in ctype.ports)
                    raise InputError(f"component {comp!r} has no port {port!r} (ports: {known})",
                                     graph.pos(("connections", i, j)))
                if ref in joined:
                    raise InputError(f"port {ref!r} is connected twice", graph.pos(("connections", i, j)))
                joined.add(ref)
                graph._join(ref, net)
        if check:
            graph.check()
        return graph

    def pos(self, path: tuple) -> SourcePos | None:
        """Source position of a netlist path, when the netlist was loaded from a file."""
        source = self.base.source
        return source.lookup(path) if source is not None else None

    def copy(self) -> ModelGraph:
        """An independent copy (the pipeline never edits its input).

        Attribute values are shared, not copied: the editor replaces Component and Fault
        records instead of mutating them, and types and the registry are immutable.
        """
        new = ModelGraph.__new__(ModelGraph)
        new.g = self.g.copy()
        new.registry = self.registry
        new.base = self.base
        new.share = self.share
        new.faults = list(self.faults)
        new.changes = list(self.changes)
        new._fault_names = set(self._fault_names)
        new._record_elements = set(self._record_elements)
        new._name_hint = dict(self._name_hint)
        new._next_net = self._next_net
        new._seq = itertools.count(next(self._seq))
        return new

    def to_netlist(self) -> Netlist:
        """The netlist of the graph: components in order, one connection per net of 2+ ports."""
        components = [
            self._own(data["component"])
            for _, data in self.g.nodes(data=True)
            if data["kind"] == COMPONENT
        ]
        on_net: dict[int, list[tuple[int, str]]] = {}
        for a, b, port, seq in self.g.edges(keys=True, data="seq"):
            comp, net = (a, b) if b[0] == "n" else (b, a)
            on_net.setdefault(net[1], []).append((seq, f"{comp[1]}.{port}"))
        connections = [[ref for _, ref in sorted(on_net[n])] for n in sorted(on_net) if len(on_net[n]) >= 2]
        out = self.base.model_copy(
            deep=not self.share,
            update={
                "components": components,
                "connections": connections,
                "faults": [self._own(f) for f in self.faults],
                "changes": [self._own(c) for c in self.changes],
            },
        )
        out._source = None  # positions of the input file do not describe the new model
        return out

    # queries ---------------------------------------------------------------------------------
    def kind(self, name: str) -> str:
        return self.g.nodes[_cnode(name)]["kind"]

    def has_component(self, name: str) -> bool:
        return self.g.has_node(_cnode(name))

    def components(self) -> list[str]:
        """Names of the component instances (not subsystems), in netlist order."""
        return [n[1] for n, d in self.g.nodes(data=True) if d["kind"] == COMPONENT]

    def component(self, name: str) -> Component:
        return self.g.nodes[_cnode(name)]["component"]

    def ctype(self, name: str) -> ComponentType:
        return self.g.nodes[_cnode(name)]["ctype"]

    def nets(self) -> list[int]:
        return sorted(n[1] for n, d in self.g.nodes(data=True) if d["kind"] == NET)

    def net_ports(self, net: int) -> list[str]:
        """Port references on a net, in the order they joined it."""
        edges = sorted(self.g.edges(_nnode(net), keys=True, data="seq"), key=lambda e: e[3])
        return [f"{comp[1]}.{port}" for _, comp, port, _ in edges]

    def ports(self, name: str) -> dict[str, int]:
        """Connected ports of a component: port name -> net id."""
        return {port: net[1] for _, net, port in self.g.edges(_cnode(name), keys=True)}

    def net_of(self, ref: str) -> int | None:
        """The net of a port reference, or None when the port is unconnected."""
        comp, port = split_ref(ref)
        if not self.has_component(comp):
            return None
        return self.ports(comp).get(port)

    def port(self, ref: str) -> Port | None:
        """The declared port of a reference (None for a subsystem's exposed port)."""
        comp, port = split_ref(ref)
        if self.kind(comp) != COMPONENT:
            return None
        return self.ctype(comp).port(port)

    def net_domain(self, net: int) -> str | None:
        """The domain of a net (from the first typed port on it)."""
        for ref in self.net_ports(net):
            p = self.port(ref)
            if p is not None:
                return p.domain
        return None

    def resolve_net(self, where: int | str) -> int:
        """A net given by id or by a port reference on it."""
        if isinstance(where, int):
            if not self.g.has_node(_nnode(where)):
                raise KeyError(f"no net {where}")
            return where
        net = self.net_of(where)
        if net is None:
            raise InputError(f"port {where!r} is not connected to any node")
        return net

    def net_label(self, net: int) -> str:
        """A readable, stable name of a net: its first port reference."""
        ports = self.net_ports(net)
        return ports[0] if ports else f"net{net}"

    def is_fault_element(self, name: str) -> bool:
        """Whether a component exists only to carry a fault (a connector, bridge or signal element).

        Known from the fault records and from the element types' tags, so an element placed by
        hand is never taken for a nominal component.
        """
        if name in self._record_elements:
            return True
        return self.kind(name) == COMPONENT and bool(self.ctype(name).tags & _ELEMENT_TAGS)

    def fault_elements(self) -> set[str]:
        return {c for c in self.components() if self.is_fault_element(c)}

    def has_fault(self, name: str) -> bool:
        return name in self._fault_names

    def placed(self, fault_class: str) -> set[tuple[str, str]]:
        """(kind, target) of every fault of a class: what a rule must not place again."""
        return {(f.kind, f.target) for f in self.faults if f.fault_class == fault_class}

    def fresh_name(self, prefix: str) -> str:
        """The catalogue's naming rule: ``<prefix><n>``, the smallest n >= 1 not used by a
        component or a fault (see sra_aug.library.faults.catalogue).

        Names are only added between removals, so the search resumes where the last one ended.
        """
        n = self._name_hint.get(prefix, 1)
        while self.has_component(f"{prefix}{n}") or f"{prefix}{n}" in self._fault_names:
            n += 1
        self._name_hint[prefix] = n + 1
        return f"{prefix}{n}"

    def connections(self) -> list[list[int]]:
        """The nominal connections: nets joined through two-pin connector fault elements.

        A two-pin fault cuts a connection into several nets; one-pin and bridge faults still
        belong to the connection as a whole. Each group is sorted by net id, so its first net is
        the one the nominal model wrote; groups come in the order of their first net.
        """
        uf = nx.utils.UnionFind(self.nets())
        for f in self.faults:
            if f.fault_class == "connector" and self.has_component(f.element):
                nets = list(self.ports(f.element).values())
                if len(nets) == 2:
                    uf.union(*nets)
        return sorted((sorted(s) for s in uf.to_sets()), key=lambda group: group[0])

    def nominal_ports(self, nets: list[int]) -> list[str]:
        """Port references of nominal components (not fault elements) on the given nets."""
        return [r for n in nets for r in self.net_ports(n) if not self.is_fault_element(split_ref(r)[0])]

    # invariants ------------------------------------------------------------------------------
    def check(self) -> None:
        """Raise GraphInvariantError unless every invariant holds.

        A port is on at most one net (the multigraph keys a component's edges by port name, so
        the check is that no key repeats); a net has one domain; a signal net has at most one
        output.
        """
        for node, data in self.g.nodes(data=True):
            if data["kind"] == NET:
                self._check_net(node[1])
            else:
                keys = [k for _, _, k in self.g.edges(node, keys=True)]
                if len(keys) != len(set(keys)):
                    twice = sorted({k for k in keys if keys.count(k) > 1})
                    raise GraphInvariantError(f"port {node[1]}.{twice[0]} is on more than one node")

    def _check_net(self, net: int) -> None:
        domains: dict[str, str] = {}
        outputs = []
        for ref in self.net_ports(net):
            p = self.port(ref)
            if p is None:
                continue
            domains.setdefault(p.domain, ref)
            if DOMAINS[p.domain].is_signal and p.causality == "output":
                outputs.append(ref)
        if len(domains) > 1:
            parts = ", ".join(f"{ref} ({dom})" for dom, ref in domains.items())
            raise GraphInvariantError(f"node of {self.net_label(net)} joins ports of different domains: {parts}")
        if len(outputs) > 1:
            raise GraphInvariantError(f"signal node joins two outputs: {outputs[0]} and {outputs[1]}")

    # low-level mutation, used only by the editor -----------------------------------------------
    def _new_net(self) -> int:
        net = self._next_net
        self._next_net += 1
        self.g.add_node(_nnode(net), kind=NET)
        return net

    def _join(self, ref: str, net: int) -> None:
        comp, port = split_ref(ref)
        self.g.add_edge(_cnode(comp), _nnode(net), key=port, seq=next(self._seq))

    def _leave(self, ref: str) -> int:
        comp, port = split_ref(ref)
        net = self.ports(comp)[port]
        self.g.remove_edge(_cnode(comp), _nnode(net), key=port)
        return net

    def _drop_net_if_empty(self, net: int) -> None:
        if self.g.degree(_nnode(net)) == 0:
            self.g.remove_node(_nnode(net))

    def _add_component(self, comp: Component, ctype: ComponentType) -> None:
        self.g.add_node(_cnode(comp.name), kind=COMPONENT, component=comp, ctype=ctype)

    def _remove_component(self, name: str) -> list[int]:
        nets = sorted(set(self.ports(name).values()))
        self.g.remove_node(_cnode(name))
        self._name_hint.clear()  # the name is free again
        return nets

    def _add_fault(self, fault: Fault) -> None:
        self.faults.append(fault)
        self._fault_names.add(fault.name)
        if fault.fault_class != "component":
            self._record_elements.add(fault.element)

    def _drop_faults_of(self, element: str) -> list[str]:
        dropped = [f.name for f in self.faults if f.element == element]
        self._keep_faults([f for f in self.faults if f.element != element])
        return dropped

    def _drop_fault(self, name: str) -> None:
        self._keep_faults([f for f in self.faults if f.name != name])

    def _keep_faults(self, faults: list[Fault]) -> None:
        self.faults = faults
        self._fault_names = {f.name for f in self.faults}
        self._record_elements = {f.element for f in self.faults if f.fault_class != "component"}
        self._name_hint.clear()

    def _set_component(self, comp: Component, ctype: ComponentType) -> None:
        self.g.nodes[_cnode(comp.name)].update(component=comp, ctype=ctype)

