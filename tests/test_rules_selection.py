"""Candidate selection: globs, selection files, and located errors for bad selections."""

from __future__ import annotations

import pytest
from rules_models import DATA, controlled_mass

from sra_aug.errors import InputError
from sra_aug.netlist.io import load
from sra_aug.rules.bridge import BridgeOptions
from sra_aug.rules.connector import ConnectorOptions
from sra_aug.rules.graph import ModelGraph
from sra_aug.rules.pipeline import augment
from sra_aug.rules.selection import Selection, load_selection

FIG2 = DATA / "fig2" / "before.yaml"


def write(tmp_path, text):
    p = tmp_path / "select.yaml"
    p.write_text(text)
    return p


def test_include_and_exclude_globs_on_names_and_types():
    g = ModelGraph.from_netlist(load(FIG2))
    picked = [c for c in g.components() if Selection(include=("R*", "electrical.Inductor"), exclude=("R2",)).picks(g, c)]
    assert picked == ["R1", "L1"]


def test_selection_file_fields(tmp_path):
    p = write(tmp_path, "sra-selection: 1\ndomains: [mech, elec]\nclasses: [connector]\nkinds: sticking\n"
                        "include: ['m*']\nconnectors: {two-pin: [m.flange_b]}\nbridge-hops: 2\n")
    sel = load_selection(p)
    assert sel.domains == ("electrical", "translational", "rotational")
    assert sel.classes == ("connector",) and sel.kinds == ("sticking",) and sel.include == ("m*",)
    conn = sel.option(ConnectorOptions)
    assert [t.value for t in conn.two_pin] == ["m.flange_b"] and conn.one_pin == ()
    assert sel.option(BridgeOptions) == BridgeOptions(bridges=None, hops=2)


def test_selection_naming_a_missing_component_is_located(tmp_path):
    p = write(tmp_path, "sra-selection: 1\ncomponents:\n  - R1\n  - R9\n")
    with pytest.raises(InputError) as err:
        augment(load(FIG2), load_selection(p))
    assert "'R9'" in err.value.message
    assert (err.value.pos.file, err.value.pos.line, err.value.pos.col) == (str(p), 4, 5)


def test_selection_port_that_does_not_exist_is_located(tmp_path):
    p = write(tmp_path, "connectors:\n  one-pin: [L1.q]\n")
    with pytest.raises(InputError, match="has no port 'q'") as err:
        augment(load(FIG2), load_selection(p))
    assert (err.value.pos.line, err.value.pos.col) == (2, 13)


def test_bridge_between_domains_is_located(tmp_path):
    model = tmp_path / "m.yaml"
    from sra_aug.netlist.io import save

    save(controlled_mass(), model)
    p = write(tmp_path, "bridges:\n  - [m.flange_b, amp.y]\n")
    with pytest.raises(InputError, match="different domains: m.flange_b is translational, amp.y is signal") as err:
        augment(load(model), load_selection(p))
    assert (err.value.pos.line, err.value.pos.col) == (2, 5)


@pytest.mark.parametrize("text, message, line", [
    ("colour: red\n", "unknown key 'colour'", 1),
    ("domains: [elec, water]\n", "unknown domain 'water'", 1),
    ("classes: [component, wiring]\n", "unknown fault class 'wiring'", 1),
    ("connectors: {three-pin: [R1.p]}\n", "unknown key 'three-pin'", 1),
    ("bridges:\n  - [R1.p]\n", "each entry is a pair", 2),
    ("bridge-hops: many\n", "expected an integer", 1),
    ("sra-selection: 7\n", "unknown selection format version", 1),
    ("components: [R1\n", "malformed YAML", 2),
    ("kinds: [a]\nkinds: [b]\n", "duplicate key", 2),
    ("classes: [connector]\nkinds:\n  - sticking\n  - leakge\n", "unknown fault kind 'leakge'.*did you mean 'leakage'", 4),
    ("rules:\n  - connector.two-pin\n  - connector.three-pin\n", "unknown rule 'connector.three-pin'", 3),
])
def test_bad_selection_files(tmp_path, text, message, line):
    with pytest.raises(InputError, match=message) as err:
        load_selection(write(tmp_path, text))
    assert err.value.pos is not None and err.value.pos.line == line


def test_type_globs_still_match_after_the_counterpart_replaced_the_type():
    sel = Selection(classes=("component",), kinds=("parametric",), include=("electrical.Resistor",))
    once = augment(load(FIG2), sel).netlist
    assert {c.name for c in once.components if c.type == "faults.electrical.Resistor"} == {"R1", "R2"}
    more = augment(once, Selection(classes=("component",), kinds=("open",), include=("electrical.Resistor",)))
    assert sorted(f.name for f in more.added) == ["R1.open", "R2.open"]
    assert not any("--include" in w for w in more.warnings)


@pytest.mark.parametrize("text, message, line, col", [
    ("signals: [m.flange_b]\n", "signals: m.flange_b is not a signal port", 1, 11),
    ("connectors:\n  two-pin: [amp.y]\n", "connectors: amp.y is a signal port", 2, 13),
])
def test_ports_of_the_wrong_class_are_located(tmp_path, text, message, line, col):
    model = tmp_path / "m.yaml"
    from sra_aug.netlist.io import save

    save(controlled_mass(), model)
    with pytest.raises(InputError, match=message) as err:
        augment(load(model), load_selection(write(tmp_path, text)))
    assert (err.value.pos.line, err.value.pos.col) == (line, col)


def test_many_bridge_hops_stop_where_the_model_ends():
    # a hop bound far beyond the model's size proposes exactly the pairs of a bound equal to its size
    g = load(FIG2)
    wide = augment(g, Selection(classes=("bridge",), options=(BridgeOptions(hops=10**9),))).added
    exact = augment(g, Selection(classes=("bridge",), options=(BridgeOptions(hops=len(g.components)),))).added
    assert [f.target for f in wide] == [f.target for f in exact] and wide
