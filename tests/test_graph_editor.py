"""GraphEditor: every operation, its effect on the graph, and its change record."""

from __future__ import annotations

import pytest
from rules_models import controlled_mass, rc

from sra_aug.errors import InputError
from sra_aug.netlist.model import Change
from sra_aug.rules.editor import GraphEditor
from sra_aug.rules.graph import ModelGraph


def edit(netlist=None, rule="test.rule"):
    g = ModelGraph.from_netlist(netlist or rc())
    return g, GraphEditor(g, rule)


def test_replace_component_keeps_parameters_and_nets():
    g, ed = edit()
    ed.replace_component("R1", "faults.electrical.Resistor")
    assert g.component("R1").type == "faults.electrical.Resistor"
    assert g.component("R1").params == {"R": "1 kOhm"}
    assert g.ports("R1") == {"p": 0, "n": 1}
    assert g.changes == [Change(op="replace_component", rule="test.rule", target="R1",
                                before={"type": "electrical.Resistor"}, after={"type": "faults.electrical.Resistor"})]


def test_replace_component_refuses_a_type_without_the_ports():
    g, ed = edit()
    with pytest.raises(InputError, match="has no port 'n'"):
        ed.replace_component("R1", "electrical.Ground")
    assert g.component("R1").type == "electrical.Resistor" and g.changes == []


def test_split_off_moves_the_port_to_a_fresh_net():
    g, ed = edit()
    net = ed.split_off("C1.n")
    assert g.net_ports(net) == ["C1.n"]
    assert g.net_ports(g.net_of("V1.n")) == ["V1.n", "G.p"]
    (c,) = g.changes
    assert (c.op, c.target, c.before, c.after) == (
        "split_off", "C1.n", {"node": ["C1.n", "V1.n", "G.p"]}, {"node": ["V1.n", "G.p"], "split": ["C1.n"]})


def test_insert_between_puts_the_element_in_series():
    g, ed = edit()
    ed.insert_between("R1.n", "lc", "faults.electrical.LooseContact", node_port="p", port_port="n")
    assert g.net_ports(g.net_of("C1.p")) == ["C1.p", "lc.p"]
    assert g.net_ports(g.net_of("R1.n")) == ["lc.n", "R1.n"]
    (c,) = g.changes
    assert c.op == "insert_between" and c.target == "R1.n"
    assert c.before == {"node": ["R1.n", "C1.p"]}
    assert c.after["split"] == ["lc.n", "R1.n"] and c.after["element"] == "lc"
    g.check()


def test_attach_adds_a_one_port_element():
    g, ed = edit()
    ed.attach("C1.p", "stg", "faults.electrical.ShortToGround", port="p")
    assert g.net_ports(g.net_of("C1.p")) == ["R1.n", "C1.p", "stg.p"]
    (c,) = g.changes
    assert (c.op, c.target, c.before) == ("attach", "R1.n", {"node": ["R1.n", "C1.p"]})


def test_attach_of_the_wrong_domain_is_refused_and_leaves_no_trace():
    g, ed = edit()
    with pytest.raises(InputError, match="translational"):
        ed.attach("C1.p", "st", "faults.translational.Sticking", port="flange")
    assert not g.has_component("st") and g.changes == []


def test_add_bridge_joins_two_nets():
    g, ed = edit()
    ed.add_bridge("V1.p", "C1.p", "sh", "faults.electrical.Short", ports=("p", "n"))
    assert g.ports("sh") == {"p": g.net_of("V1.p"), "n": g.net_of("C1.p")}
    (c,) = g.changes
    assert c.op == "add_bridge" and c.target == "V1.p~R1.n"
    assert c.before == {"nodes": [["V1.p", "R1.p"], ["R1.n", "C1.p"]]}


def test_bridge_between_domains_or_on_one_node_is_refused():
    g, ed = edit(controlled_mass())
    with pytest.raises(InputError, match="different domains"):
        ed.add_bridge("m.flange_a", "amp.y", "b", "faults.translational.Coupling", ports=("flange_a", "flange_b"))
    with pytest.raises(InputError, match="two different nodes"):
        ed.add_bridge("m.flange_a", "F.flange", "b", "faults.translational.Coupling", ports=("flange_a", "flange_b"))
    assert g.changes == []


def test_set_parameter_records_old_and_new_value():
    g, ed = edit()
    ed.set_parameter("R1", "R", "2 kOhm")
    assert g.component("R1").params["R"] == "2 kOhm"
    (c,) = g.changes
    assert (c.op, c.target, c.before, c.after) == ("set_parameter", "R1.R", {"value": "1 kOhm"}, {"value": "2 kOhm"})
    with pytest.raises(InputError, match="no parameter 'X'"):
        ed.set_parameter("R1", "X", 1)


def test_remove_drops_component_empty_nets_and_its_faults():
    g, ed = edit()
    ed.attach("C1.p", "stg", "faults.electrical.ShortToGround", port="p")
    ed.remove("V1")
    assert not g.has_component("V1")
    assert [g.net_ports(n) for n in g.nets()] == [["R1.p"], ["R1.n", "C1.p", "stg.p"], ["C1.n", "G.p"]]
    c = g.changes[-1]
    assert c.op == "remove" and c.before["type"] == "electrical.ConstantVoltage"
    assert c.before["ports"] == {"p": ["V1.p", "R1.p"], "n": ["C1.n", "V1.n", "G.p"]}


def test_names_must_be_new():
    g, ed = edit()
    with pytest.raises(InputError, match="exists already"):
        ed.attach("C1.p", "R1", "faults.electrical.ShortToGround", port="p")


def test_change_log_survives_netlist_round_trip():
    g, ed = edit()
    ed.split_off("C1.n")
    ed.set_parameter("R1", "R", 5.0)
    again = ModelGraph.from_netlist(g.to_netlist())
    assert again.changes == g.changes
    GraphEditor(again, "second").replace_component("R1", "faults.electrical.Resistor")
    assert [c.op for c in again.to_netlist().changes] == ["split_off", "set_parameter", "replace_component"]


def test_no_insertion_at_a_subsystem_port():
    from rules_models import netlist

    n = netlist([("V1", "electrical.ConstantVoltage")], [["V1.p", "load.pin_in"]],
                subsystems=[{"name": "load", "file": "load.yaml", "expose": {"pin_in": "R.p"}}])
    g, ed = edit(n)
    with pytest.raises(InputError, match="port of a subsystem"):
        ed.insert_between("load.pin_in", "lc", "faults.electrical.LooseContact", node_port="p", port_port="n")
    assert not g.has_component("lc") and g.changes == []
