"""Each rule on hand-written before/expected pairs, with the number of edits of each kind."""

from __future__ import annotations

from collections import Counter

import pytest
from hypothesis import given, settings
from rules_models import DATA, assert_matches, netlist
from test_graph_model import resistor_networks

from sra_aug.netlist.io import load
from sra_aug.rules.bridge import BridgeOptions, proposed_pairs
from sra_aug.rules.graph import ModelGraph
from sra_aug.rules.pipeline import augment
from sra_aug.rules.selection import Selection, parse_domains


def ops(n) -> Counter:
    return Counter(c.op for c in n.changes)


def test_connector_faults_figure4():
    sel = Selection(domains=parse_domains("mech"), classes=("connector",), kinds=("breakage", "sticking"),
                    include=("m1", "spring"))
    result = augment(load(DATA / "fig4" / "before.yaml"), sel)
    assert_matches(result.netlist, load(DATA / "fig4" / "expected.yaml"))
    assert ops(result.netlist) == {"insert_between": 4, "attach": 3}
    assert [c.rule for c in result.netlist.changes] == ["connector.two-pin"] * 4 + ["connector.one-pin"] * 3


def test_signal_accuracy_loss():
    sel = Selection(classes=("signal",), kinds=("gain_error",), include=("k",))
    result = augment(load(DATA / "signal" / "before.yaml"), sel)
    assert_matches(result.netlist, load(DATA / "signal" / "expected.yaml"))
    assert ops(result.netlist) == {"insert_between": 1}


def test_signal_faults_stack_in_declared_kind_order():
    sel = Selection(classes=("signal",), kinds=("offset", "gain_error"), include=("amp",))
    n = augment(load(DATA / "signal" / "before.yaml"), sel).netlist
    # both signals touch amp: two nets times two kinds
    assert ops(n) == {"insert_between": 4}
    assert sorted(f.kind for f in n.faults) == ["gain_error", "gain_error", "offset", "offset"]


def test_component_faults_parametric_and_behavioural():
    n = netlist([("V1", "electrical.ConstantVoltage"), ("R1", "electrical.Resistor", {"R": 5.0}),
                 ("C1", "electrical.Capacitor"), ("G", "electrical.Ground")],
                [["V1.p", "R1.p"], ["R1.n", "C1.p"], ["C1.n", "V1.n", "G.p"]])
    sel = Selection(classes=("component",), include=("R*", "C*"))
    out = augment(n, sel).netlist
    faults = {f.name: f for f in out.faults}
    assert set(faults) == {"R1.R", "R1.open", "R1.short", "C1.C", "C1.leakage"}
    assert faults["R1.R"].parameter == "R" and faults["R1.R"].function == "multiplicative"
    assert faults["R1.open"].active is False and faults["C1.leakage"].intensity == 0.0
    # one replacement per component, however many faults it carries; parameters kept
    assert ops(out) == {"replace_component": 2}
    assert out.component("R1").type == "faults.electrical.Resistor" and out.component("R1").params == {"R": 5.0}
    assert out.connections == n.connections


def test_kinds_select_component_faults():
    n = load(DATA / "fig2" / "before.yaml")
    out = augment(n, Selection(classes=("component",), kinds=("open",))).netlist
    assert sorted(f.name for f in out.faults) == ["R1.open", "R2.open"]


def fig2_graph():
    return ModelGraph.from_netlist(load(DATA / "fig2" / "before.yaml"))


def test_bridge_proposals_within_one_and_two_hops():
    g = fig2_graph()
    groups = g.connections()
    label = {i: g.net_ports(grp[0])[0] for i, grp in enumerate(groups)}
    one = {(label[a], label[b]) for a, b in proposed_pairs(g, Selection(options=(BridgeOptions(hops=1),)))}
    # by hand: R1 joins J1-B, L1 J1-C, R2 B-J2, C1 C-J2 (G has one port); V1 joins J1-J2 too, but
    # it is an ideal source (no consumer), and a bridge across its terminals only short-circuits it
    assert one == {("V1.p", "R1.n"), ("V1.p", "L1.n"), ("R1.n", "R2.n"), ("L1.n", "R2.n")}
    two = {(label[a], label[b]) for a, b in proposed_pairs(g, Selection(options=(BridgeOptions(hops=2),)))}
    assert two == one | {("R1.n", "L1.n")}


def test_bridge_proposals_respect_include():
    g = fig2_graph()
    pairs = proposed_pairs(g, Selection(include=("L1",)))
    # only pairs with an end on a node of L1: J1-C (via L1), J1-B, C-J2 (J1-J2 spans the source)
    assert len(pairs) == 3


def test_augmenting_twice_adds_nothing_twice():
    n = load(DATA / "fig2" / "before.yaml")
    once = augment(n, Selection())
    assert len(once.added) > 20
    again = augment(once.netlist, Selection())
    assert again.added == [] and again.netlist == once.netlist


def test_bulk_connector_counts_by_hand():
    n = load(DATA / "fig2" / "before.yaml")
    out = augment(n, Selection(classes=("connector",), kinds=("loose_contact", "short_to_ground"))).netlist
    # 11 connected ports (V1, R1, R2, L1, C1 two each, G one) but not the grounding pin G.p,
    # and 4 connections but not the grounded one (a short to ground there shorts ground to ground)
    assert ops(out) == {"insert_between": 10, "attach": 3}


@settings(max_examples=25, deadline=None)
@given(resistor_networks())
def test_augmentation_keeps_invariants_and_nominal_ports(n):
    out = augment(n, Selection()).netlist
    g = ModelGraph.from_netlist(out)  # re-checks every invariant
    nominal = {r for conn in n.connections for r in conn}
    placed = {r for conn in out.connections for r in conn}
    assert nominal <= placed
    added = {f.element for f in out.faults if f.fault_class != "component"}
    assert {c.name for c in out.components} == {c.name for c in n.components} | added
    # every original connection is still one connection (joined through its two-pin faults)
    by_port = {r: i for i, grp in enumerate(g.connections()) for net in grp for r in g.net_ports(net)}
    for conn in n.connections:
        assert len({by_port[r] for r in conn}) == 1
    assert augment(out, Selection()).added == []


def test_unknown_rule_lists_the_known_ones():
    from sra_aug.errors import InputError

    with pytest.raises(InputError, match="did you mean 'connector.two-pin'.*known rules: bridge.node-pair"):
        augment(load(DATA / "fig2" / "before.yaml"), Selection(rules=("connector.twopin",)))


def test_unknown_kind_has_a_hint():
    from sra_aug.errors import InputError

    with pytest.raises(InputError, match="did you mean 'sticking'"):
        augment(load(DATA / "fig2" / "before.yaml"), Selection(kinds=("stiking",)))


def test_selectors_that_match_nothing_warn():
    result = augment(load(DATA / "fig2" / "before.yaml"),
                     Selection(domains=parse_domains("elec,hydr"), include=("brake*",), kinds=("sticking",)))
    text = "\n".join(result.warnings)
    assert "--include 'brake*' matches no component" in text
    assert "domain 'hydraulic'" in text and "kind 'sticking' placed nowhere" in text
    assert "class connector: nothing (new) to augment" in text
    assert result.added == []


def test_named_rules_that_place_nothing_warn_but_classes_that_do_not():
    n = load(DATA / "fig2" / "before.yaml")
    quiet = augment(n, Selection(classes=("connector",), kinds=("short_to_ground",)))
    assert quiet.added and quiet.warnings == []  # two-pin placed nothing, but the class did
    named = augment(n, Selection(rules=("connector.two-pin", "connector.one-pin"), kinds=("short_to_ground",)))
    assert named.warnings == ["rule connector.two-pin: nothing (new) to augment"]
