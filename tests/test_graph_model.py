"""ModelGraph: construction from a netlist, the way back, and the invariants."""

from __future__ import annotations

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from rules_models import controlled_mass, netlist, rc

from sra_aug.errors import InputError
from sra_aug.netlist.io import loads
from sra_aug.rules.editor import GraphEditor
from sra_aug.rules.graph import GraphInvariantError, ModelGraph


def test_bipartite_structure_and_port_labels():
    g = ModelGraph.from_netlist(rc())
    assert g.components() == ["V1", "R1", "C1", "G"]
    assert [g.net_ports(n) for n in g.nets()] == [["V1.p", "R1.p"], ["R1.n", "C1.p"], ["C1.n", "V1.n", "G.p"]]
    assert g.ports("R1") == {"p": 0, "n": 1}
    assert g.net_of("G.p") == 2 and g.net_domain(2) == "electrical"
    # bipartite: every edge joins a component node to a net node
    assert all({u[0], v[0]} == {"c", "n"} for u, v in g.g.edges())


def test_round_trip_keeps_every_section():
    n = rc().model_copy(update={"description": "kept", "outputs": ["C1.v", "R1.i"]})
    back = ModelGraph.from_netlist(n).to_netlist()
    assert back == n


def test_two_ports_of_one_component_on_one_net():
    # a shorted resistor: the multigraph keeps both edges
    n = netlist([("R1", "electrical.Resistor"), ("G", "electrical.Ground")], [["R1.p", "R1.n", "G.p"]])
    g = ModelGraph.from_netlist(n)
    assert g.net_ports(0) == ["R1.p", "R1.n", "G.p"]
    assert g.to_netlist().connections == [["R1.p", "R1.n", "G.p"]]


def test_port_connected_twice_is_located():
    text = "sra: 1\nmodel: t\ncomponents:\n  - {name: R1, type: electrical.Resistor}\n  - {name: G, type: electrical.Ground}\n" \
           "connections:\n  - [R1.p, G.p]\n  - [R1.n, R1.p]\n"
    with pytest.raises(InputError) as err:
        ModelGraph.from_netlist(loads(text, "yaml", "m.yaml"))
    assert "connected twice" in err.value.message
    assert (err.value.pos.line, err.value.pos.col) == (8, 12)


def test_unknown_port_and_component_are_located():
    text = "sra: 1\nmodel: t\ncomponents:\n  - {name: R1, type: electrical.Resistor}\nconnections:\n  - [R1.x, R2.p]\n"
    with pytest.raises(InputError) as err:
        ModelGraph.from_netlist(loads(text, "yaml", "m.yaml"))
    assert "no port 'x'" in err.value.message and err.value.pos.line == 6


def test_mixed_domains_violate_an_invariant():
    n = netlist([("R1", "electrical.Resistor"), ("m", "translational.Mass")], [["R1.p", "m.flange_a"]])
    with pytest.raises(GraphInvariantError, match="different domains"):
        ModelGraph.from_netlist(n)


def test_two_signal_outputs_violate_an_invariant():
    n = netlist([("a", "signal.Constant"), ("b", "signal.Constant"), ("g", "signal.Gain")],
                [["a.y", "b.y", "g.u"]])
    with pytest.raises(GraphInvariantError, match="two outputs"):
        ModelGraph.from_netlist(n)


def test_check_finds_a_port_on_two_nets():
    g = ModelGraph.from_netlist(rc())
    g._join("R1.p", g.net_of("R1.n"))  # bypass the editor on purpose: the check must notice
    with pytest.raises(GraphInvariantError, match="R1.p is on more than one node"):
        g.check()


def test_new_nets_come_after_the_nominal_ones():
    g = ModelGraph.from_netlist(rc())
    GraphEditor(g).split_off("R1.n")
    conns = g.to_netlist().connections
    # the R1.n net is now a single port: not written; the nominal order of the others is kept
    assert conns == [["V1.p", "R1.p"], ["C1.n", "V1.n", "G.p"]]


def test_copy_is_independent():
    g = ModelGraph.from_netlist(controlled_mass())
    h = g.copy()
    GraphEditor(h).split_off("m.flange_b")
    assert g.net_ports(g.net_of("m.flange_b")) == ["m.flange_b", "spring.flange_a"]
    assert g.changes == [] and len(h.changes) == 1


@st.composite
def resistor_networks(draw):
    """Random resistor networks: k nets, each resistor between two of them, one ground."""
    k = draw(st.integers(2, 6))
    pairs = draw(st.lists(st.tuples(st.integers(0, k - 1), st.integers(0, k - 1)), min_size=1, max_size=10))
    nets: list[list[str]] = [[] for _ in range(k)]
    comps = []
    for i, (a, b) in enumerate(pairs):
        comps.append((f"R{i}", "electrical.Resistor", {"R": float(i + 1)}))
        nets[a].append(f"R{i}.p")
        nets[b].append(f"R{i}.n")
    comps.append(("G", "electrical.Ground"))
    nets[0].append("G.p")
    return netlist(comps, [n for n in nets if len(n) >= 2])


@settings(max_examples=40, deadline=None)
@given(resistor_networks())
def test_netlist_graph_netlist_is_identity(n):
    g = ModelGraph.from_netlist(n)
    assert g.to_netlist() == n
    assert ModelGraph.from_netlist(g.to_netlist()).to_netlist() == n
    # every written port appears on exactly one net
    refs = [r for conn in n.connections for r in conn]
    assert sorted(refs) == sorted(r for net in g.nets() for r in g.net_ports(net))


def test_subsystem_ports_are_kept_and_never_augmented():
    from sra_aug.rules.pipeline import augment
    from sra_aug.rules.selection import Selection

    n = netlist([("V1", "electrical.ConstantVoltage"), ("G", "electrical.Ground")],
                [["V1.p", "load.pin_in"], ["V1.n", "G.p", "load.pin_out"]],
                subsystems=[{"name": "load", "file": "load.yaml", "expose": {"pin_in": "R.p", "pin_out": "R.n"}}])
    g = ModelGraph.from_netlist(n)
    assert g.components() == ["V1", "G"] and g.net_ports(0) == ["V1.p", "load.pin_in"]
    assert g.to_netlist() == n
    out = augment(n, Selection(classes=("connector",), kinds=("open",))).netlist
    placed = {f.target for f in out.faults}
    assert placed == {"V1.p", "V1.n"}  # never at the subsystem's exposed ports, nor in the grounding pin
    assert any("load.pin_in" in conn for conn in out.connections)
