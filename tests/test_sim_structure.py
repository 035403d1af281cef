"""Compiler structure: alias elimination, matching, index reduction, structural errors."""

from __future__ import annotations

import numpy as np
import pytest

from sim_fixtures import (ConstantTorque, ConstantVoltage, IdealGear, Inertia, SineVoltage, comp, model, rc_step)
from sra_aug.errors import ModelStructureError
from sra_aug.library.components import electrical as el
from sra_aug.sim.compile import compile_model


def test_connection_equations_are_eliminated_and_every_variable_is_still_output():
    cm = compile_model(rc_step())
    st = cm.structure
    # 24 flattened equations (4 of them the resistor's unused heat port: its temperature, the
    # port's and the loss power); what remains is one per component law, R, C and the source,
    # and the loss power R.v*R.i
    assert st.stats["equations"] == 24 and st.stats["after_alias"] == 4
    r = cm.simulate()
    np.testing.assert_allclose(r["C1.p.v"], r["C1.v"], rtol=0, atol=1e-15)
    np.testing.assert_allclose(r["R1.n.i"], -r["R1.p.i"], rtol=0, atol=1e-15)
    np.testing.assert_allclose(r["G.p.v"], 0.0)
    # Kirchhoff's current law at the node R1.n, C1.p
    np.testing.assert_allclose(r["R1.n.i"] + r["C1.p.i"], 0.0, atol=1e-15)


def _inertias(gear_ratio=None, tau=2.0, J1=1.0, J2=3.0):
    cs = [comp("tq", ConstantTorque, {"tau": tau}), comp("J1", Inertia, {"J": J1}), comp("J2", Inertia, {"J": J2})]
    if gear_ratio is None:
        nodes = [[("tq", "flange"), ("J1", "flange_a")], [("J1", "flange_b"), ("J2", "flange_a")]]
    else:
        cs.append(comp("gear", IdealGear, {"ratio": gear_ratio}))
        nodes = [[("tq", "flange"), ("J1", "flange_a")], [("J1", "flange_b"), ("gear", "flange_a")],
                 [("gear", "flange_b"), ("J2", "flange_a")]]
    return model(cs, nodes, t_end=2.0)


def test_rigidly_connected_inertias_share_one_state():
    cm = compile_model(_inertias())
    assert cm.state_names == ["J1.phi", "der(J1.phi)"]
    r = cm.simulate()
    t = r.time
    # one body of J1 + J2 = 4 driven by 2 N.m: w = t/2, phi = t^2/4
    np.testing.assert_allclose(r["J2.w"], t / 2, atol=1e-9)
    np.testing.assert_allclose(r["J1.phi"], t ** 2 / 4, atol=1e-6)
    np.testing.assert_allclose(r["J2.a"], 0.5, atol=1e-9)


def test_ideal_gear_needs_index_reduction_and_matches_the_closed_form():
    ratio = 3.0
    cm = compile_model(_inertias(gear_ratio=ratio))
    assert cm.structure.stats["differentiated"] == 2  # the gear constraint, twice
    assert len(cm.state_names) == 2                   # one mechanical degree of freedom
    r = cm.simulate()
    t = r.time
    j_eff = 1.0 + 3.0 / ratio ** 2
    np.testing.assert_allclose(r["J1.w"], 2.0 / j_eff * t, rtol=1e-6, atol=1e-9)
    np.testing.assert_allclose(r["J2.w"], 2.0 / j_eff * t / ratio, rtol=1e-6, atol=1e-9)
    np.testing.assert_allclose(r["J1.phi"], ratio * r["J2.phi"], atol=1e-9)
    # the gear transmits tau_b = -ratio*tau_a
    np.testing.assert_allclose(r["gear.flange_b.tau"], -ratio * r["gear.flange_a.tau"], atol=1e-9)


def test_two_capacitors_in_parallel_act_as_one():
    m = model([comp("src", el.StepVoltage, {"V": 1.0, "t_start": 0.0}), comp("R1", el.Resistor, {"R": 10.0}),
               comp("C1", el.Capacitor, {"C": 0.01}), comp("C2", el.Capacitor, {"C": 0.03}), comp("G", el.Ground)],
              [[("src", "p"), ("R1", "p")], [("R1", "n"), ("C1", "p"), ("C2", "p")],
               [("src", "n"), ("C1", "n"), ("C2", "n"), ("G", "p")]], t_end=2.0, rtol=1e-8, atol=1e-10)
    cm = compile_model(m)
    assert len(cm.state_names) == 1
    r = cm.simulate()
    tau = 10.0 * 0.04
    np.testing.assert_allclose(r["C2.v"], 1 - np.exp(-r.time / tau), atol=1e-6)
    np.testing.assert_allclose(r["C1.i"] * 3, r["C2.i"], atol=1e-9)


def test_capacitor_across_a_voltage_source_has_no_state():
    m = model([comp("src", SineVoltage, {"V": 2.0, "f": 5.0}), comp("C1", el.Capacitor, {"C": 0.1}), comp("G", el.Ground)],
              [[("src", "p"), ("C1", "p")], [("src", "n"), ("C1", "n"), ("G", "p")]])
    cm = compile_model(m)
    assert cm.state_names == []
    r = cm.simulate()
    w = 2 * np.pi * 5.0
    np.testing.assert_allclose(r["C1.i"], 0.1 * 2.0 * w * np.cos(w * r.time), atol=1e-12)


def test_floating_circuit_reports_the_node_without_ground():
    m = model([comp("V", ConstantVoltage), comp("R1", el.Resistor)], [[("V", "p"), ("R1", "p")], [("V", "n"), ("R1", "n")]])
    with pytest.raises(ModelStructureError, match="has no ground"):
        compile_model(m)


def test_parallel_voltage_sources_are_over_determined():
    m = model([comp("V1", ConstantVoltage), comp("V2", ConstantVoltage), comp("G", el.Ground)],
              [[("V1", "p"), ("V2", "p")], [("V1", "n"), ("V2", "n"), ("G", "p")]])
    with pytest.raises(ModelStructureError, match="over-determined") as err:
        compile_model(m)
    assert "V1" in str(err.value) or "V2" in str(err.value)


def test_unconnected_signal_input_without_default_is_an_error():
    from sra_aug.library.types import Port, define

    sink = define("test.Sink", "needs u", ports=(Port("u", "signal", causality="input"),), equations=lambda s: [])
    with pytest.raises(ModelStructureError, match="signal input S.u is not connected"):
        compile_model(model([comp("S", sink)], []))
