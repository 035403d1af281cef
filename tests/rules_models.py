"""Small hand-built netlists shared by the graph, rules and diff tests."""

from __future__ import annotations

from pathlib import Path

from sra_aug.netlist.model import Netlist

DATA = Path(__file__).parent / "data" / "rules"


def netlist(components: list[tuple], connections: list[list[str]], **extra) -> Netlist:
    """A netlist from (name, type[, params]) tuples and connection lists."""
    comps = [{"name": c[0], "type": c[1], "params": c[2] if len(c) > 2 else {}} for c in components]
    return Netlist.model_validate({"sra": 1, "model": "t", "components": comps, "connections": connections, **extra})


def rc() -> Netlist:
    """Source, resistor, capacitor, ground: three nets."""
    return netlist(
        [("V1", "electrical.ConstantVoltage", {"V": 10}), ("R1", "electrical.Resistor", {"R": "1 kOhm"}),
         ("C1", "electrical.Capacitor", {"C": "100 uF"}), ("G", "electrical.Ground")],
        [["V1.p", "R1.p"], ["R1.n", "C1.p"], ["C1.n", "V1.n", "G.p"]],
        outputs=["C1.v"],
    )


def controlled_mass() -> Netlist:
    """A signal chain (Constant -> Gain -> Force) pushing a mass on a spring against a wall."""
    return netlist(
        [("k", "signal.Constant", {"k": 2.0}), ("amp", "signal.Gain", {"k": 5.0}),
         ("F", "translational.Force"), ("m", "translational.Mass", {"m": 3.0}),
         ("spring", "translational.Spring", {"c": 100.0}), ("wall", "translational.Fixed")],
        [["k.y", "amp.u"], ["amp.y", "F.u"], ["F.flange", "m.flange_a"],
         ["m.flange_b", "spring.flange_a"], ["spring.flange_b", "wall.flange"]],
    )


def assert_matches(got: Netlist, expected: Netlist) -> None:
    """Structure equal; each fault record agrees on every field the expected file writes."""
    assert [(c.name, c.type, c.params) for c in got.components] == \
           [(c.name, c.type, c.params) for c in expected.components]
    assert got.connections == expected.connections
    assert got.outputs == expected.outputs and got.experiment == expected.experiment
    assert [f.name for f in got.faults] == [f.name for f in expected.faults]
    for g, e in zip(got.faults, expected.faults):
        written = e.model_dump(by_alias=True, exclude_unset=True)
        assert {k: v for k, v in g.model_dump(by_alias=True).items() if k in written} == written


def open_conductance(element_type: str) -> float:
    """The conductance a fully open two-pin contact keeps (its G_open parameter; 0 without one)."""
    from sra_aug.library import registry

    return next((float(p.default) for p in registry()[element_type].parameters if p.name == "G_open"), 0.0)
