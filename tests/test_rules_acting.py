"""Augmentation proposes only faults that can act: each kind of pointless candidate, left out.

Before: a short to ground on the ground node, an open contact in the grounding pin, sticking on
a fixed flange, heat loss on a fixed-temperature node and a bridge across the ideal source were
all proposed (each either changes nothing or makes the model singular)."""

from pathlib import Path

import pytest

from sra_aug.library import registry
from sra_aug.netlist.io import loads
from sra_aug.rules.acting import fixes_node, ideal_across_source, imposes_across, is_ground
from sra_aug.rules.bridge import BridgeOptions
from sra_aug.rules.connector import ConnectorOptions
from sra_aug.rules.pipeline import augment
from sra_aug.rules.selection import Selection

ROOT = Path(__file__).resolve().parents[1]

CIRCUIT = """
sra: 1
model: divider
components:
  - {name: V1, type: electrical.ConstantVoltage, params: {V: 10 V}}
  - {name: R1, type: electrical.Resistor, params: {R: 1 kOhm}}
  - {name: R2, type: electrical.Resistor, params: {R: 1 kOhm}}
  - {name: G, type: electrical.Ground}
connections:
  - [V1.p, R1.p]
  - [R1.n, R2.p]
  - [R2.n, V1.n, G.p]
outputs: [R2.v]
"""

ROTOR = """
sra: 1
model: rotor
components:
  - {name: housing, type: rotational.Fixed}
  - {name: spring, type: rotational.Spring, params: {c: 100 N.m/rad}}
  - {name: rotor, type: rotational.Inertia, params: {J: 1 kg.m2}, init: {phi: 0.1}}
connections:
  - [housing.flange, spring.flange_a]
  - [spring.flange_b, rotor.flange_a]
outputs: [rotor.phi]
"""

WALL = """
sra: 1
model: wall
components:
  - {name: ambient, type: thermal.FixedTemperature, params: {T: 293.15 K}}
  - {name: wall, type: thermal.ThermalConductor, params: {G: 10 W/K}}
  - {name: room, type: thermal.HeatCapacitor, params: {C: 1000 J/K}, init: {T: 303.15}}
connections:
  - [ambient.port, wall.port_a]
  - [wall.port_b, room.port]
outputs: [room.T]
"""


def _targets(text, kinds, classes=("connector",)):
    out = augment(loads(text, "yaml", "m.yaml"), Selection(classes=classes, kinds=kinds)).netlist
    return sorted(f.target for f in out.faults)


def test_no_short_to_ground_on_the_ground_node():
    # the connections are V1.p-R1.p, R1.n-R2.p and the grounded R2.n-V1.n-G.p: only the first two
    assert _targets(CIRCUIT, ("short_to_ground",)) == ["R1.n", "V1.p"]


def test_no_open_contact_in_the_grounding_pin():
    targets = _targets(CIRCUIT, ("loose_contact",))
    assert "G.p" not in targets and {"R2.n", "V1.n"} <= set(targets)  # the pins at the ground node stay


def test_no_sticking_on_the_fixed_flange():
    targets = _targets(ROTOR, ("sticking",))
    assert targets == ["spring.flange_b"]  # the housing node is held at phi0 already


def test_no_heat_loss_on_the_fixed_temperature_node():
    targets = _targets(WALL, ("heat_loss",))
    assert targets == ["wall.port_b"]


def test_no_bridge_across_the_ideal_source():
    out = augment(loads(CIRCUIT, "yaml", "m.yaml"), Selection(classes=("bridge",), kinds=("short",), options=(BridgeOptions(hops=2),))).netlist
    # junctions: J1 (V1.p, R1.p), B (R1.n, R2.p), J0 (ground). J1-J0 spans V1: left out
    assert sorted(f.target for f in out.faults) == ["R1.n~R2.n", "V1.p~R1.n"]


def test_a_bridge_needs_a_consumer_between_its_ends():
    # a current sensor is no consumer: the node pair it alone separates is not bridged
    text = CIRCUIT.replace("  - [R1.n, R2.p]\n", "  - [R1.n, A1.p]\n  - [A1.n, R2.p]\n").replace(
        "  - {name: G,", "  - {name: A1, type: electrical.CurrentSensor}\n  - {name: G,")
    out = augment(loads(text, "yaml", "m.yaml"), Selection(classes=("bridge",), kinds=("short",))).netlist
    assert "R1.n~R2.p" not in {f.target for f in out.faults}


@pytest.mark.parametrize(
    ("name", "fixes", "ideal", "ground"),
    [("electrical.Ground", True, False, True), ("rotational.Fixed", True, False, False),
     ("translational.Fixed", True, False, False), ("thermal.FixedTemperature", True, False, False),
     ("hydraulic.PressureSource", True, False, False), ("electrical.ConstantVoltage", False, True, False),
     ("electrical.ConstantCurrent", False, False, False), ("electrical.Resistor", False, False, False),
     ("electrical.Capacitor", False, False, False), ("hydraulic.Tank", False, False, False),
     ("thermal.HeatCapacitor", False, False, False)],
)
def test_which_types_impose_their_across_variables(name, fixes, ideal, ground):
    t = registry()[name]
    assert (fixes_node(t), ideal_across_source(t), is_ground(t)) == (fixes, ideal, ground)
    assert imposes_across(t) or not (fixes or ideal)  # (a resistor's unused heat port is held at T_ref)


def test_explicit_targets_that_cannot_act_are_placed_with_a_warning():
    from sra_aug.rules.selection import Target

    sel = Selection(classes=("connector", "bridge"), kinds=("short_to_ground", "loose_contact", "short"),
                    options=(ConnectorOptions(one_pin=(Target("R2.n"),), two_pin=(Target("G.p"),)),
                             BridgeOptions(bridges=(Target(("V1.p", "V1.n")),))))
    result = augment(loads(CIRCUIT, "yaml", "m.yaml"), sel)
    assert len(result.added) == 3  # as asked
    text = " | ".join(result.warnings)
    assert "R2.n is on a node a reference fixes" in text and "G.p is the grounding pin" in text
    assert "V1.p~V1.n spans an ideal source" in text
