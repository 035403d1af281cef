"""Small models written as YAML, simulated end to end (load -> resolve -> faults -> compiler ->
solver), against values computed by hand from the component laws: steady states of networks,
power balances, signs of converters, and the fault functions (1)-(4) at chosen values."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sra_aug.netlist.io import loads
from sra_aug.scenario import run


def model(components: str, connections: str, t_end: float = 1.0, extra: str = "") -> str:
    return (f"sra: 1\nmodel: hand\ncomponents:\n{components}connections:\n{connections}"
            f"experiment: {{t_end: {t_end}}}\n{extra}")


def simulate(text: str, overrides=None):
    return run(loads(text, "yaml", "hand.yaml"), overrides)


def final(result, name: str) -> float:
    return float(result[name][-1])


def test_orifice_flow_at_one_megapascal_follows_the_turbulent_law():
    # q = Cd*A*sqrt(2/rho)*dp/(dp^2 + dp_tr^2)^(1/4): 0.7e-6*sqrt(2e6/850)*(1 + 1e-6)^(-1/4)
    text = model(
        "  - {name: hi, type: hydraulic.PressureSource, params: {p: 11 bar}}\n"
        "  - {name: o, type: hydraulic.Orifice, params: {Cd: 0.7, A: 1 mm2, rho: 850, dp_tr: 1 kPa}}\n"
        "  - {name: vol, type: hydraulic.Volume, params: {V: 1 l, K: 1.5e9}, init: {p: 1 bar}}\n"
        "  - {name: lo, type: hydraulic.PressureSource, params: {p: 1 bar}}\n"
        "  - {name: r, type: hydraulic.LaminarResistance, params: {R: 1e-3}}\n",
        "  - [hi.port, o.port_a]\n  - [o.port_b, vol.port, r.port_a]\n  - [r.port_b, lo.port]\n", t_end=1e-3)
    r = simulate(text)
    expected = 0.7e-6 * math.sqrt(2 * 1e6 / 850.0) * (1 + 1e-6) ** -0.25
    assert final(r, "o.q") == pytest.approx(expected, rel=1e-6)
    assert final(r, "o.q") == pytest.approx(3.3955e-5, rel=1e-4)


def test_thermal_conductor_network_settles_at_the_conductance_weighted_mean():
    # node T = (2*400 + 3*300 + 5*300)/(2 + 3 + 5) = 320 K; 160 W flow in through G1
    text = model(
        "  - {name: hot, type: thermal.FixedTemperature, params: {T: 400}}\n"
        "  - {name: cold, type: thermal.FixedTemperature, params: {T: 300}}\n"
        "  - {name: G1, type: thermal.ThermalConductor, params: {G: 2}}\n"
        "  - {name: G2, type: thermal.ThermalConductor, params: {G: 3}}\n"
        "  - {name: G3, type: thermal.Convection}\n"
        "  - {name: G3_gc, type: signal.Constant, params: {k: 5}}\n"
        "  - {name: mass, type: thermal.HeatCapacitor, params: {C: 10}, init: {T: 293.15}}\n",
        "  - [hot.port, G1.port_a]\n  - [G1.port_b, G2.port_a, G3.solid, mass.port]\n"
        "  - [G2.port_b, G3.fluid, cold.port]\n  - [G3_gc.y, G3.Gc]\n", t_end=30.0)  # tau = C/G = 1 s
    r = simulate(text)
    assert final(r, "mass.T") == pytest.approx(320.0, rel=1e-6)
    assert final(r, "G1.Q_flow") == pytest.approx(160.0, rel=1e-5)
    assert final(r, "G2.Q_flow") + final(r, "G3.Q_flow") == pytest.approx(160.0, rel=1e-5)
    assert final(r, "G3.Q_flow") == pytest.approx(5.0 * 20.0, rel=1e-5)  # Gc*(320 - 300)


def test_dc_motor_steady_state_and_power_balance():
    # V = R*i + k*w, k*i = d*w: w = V*k/(R*d + k^2) = 40/3 rad/s, i = d*w/k = 8/3 A;
    # the electric power V*i = 32 W splits into R*i^2 and d*w^2
    text = model(
        "  - {name: src, type: electrical.ConstantVoltage, params: {V: 12}}\n"
        "  - {name: R, type: electrical.Resistor, params: {R: 2}}\n"
        "  - {name: emf, type: electrical.EMF, params: {k: 0.5}}\n"
        "  - {name: gnd, type: electrical.Ground}\n"
        "  - {name: J, type: rotational.Inertia, params: {J: 0.01}, init: {w: 0}}\n"
        "  - {name: d, type: rotational.Damper, params: {d: 0.1}}\n"
        "  - {name: fix, type: rotational.Fixed}\n",
        "  - [src.p, R.p]\n  - [R.n, emf.p]\n  - [emf.n, src.n, gnd.p]\n  - [emf.flange, J.flange_a]\n"
        "  - [J.flange_b, d.flange_a]\n  - [d.flange_b, fix.flange]\n", t_end=2.0)
    r = simulate(text)
    w, i = final(r, "J.w"), final(r, "R.i")
    assert w == pytest.approx(40.0 / 3.0, rel=1e-6)
    assert i == pytest.approx(8.0 / 3.0, rel=1e-6)
    assert 12.0 * i == pytest.approx(2.0 * i**2 + 0.1 * w**2, rel=1e-6)


def test_ideal_gear_multiplies_the_torque_by_its_ratio():
    # 10 N.m on the fast side of a 3:1 gear against a damper d = 2 on the slow side:
    # slow side torque 30 N.m, w_b = 15 rad/s, w_a = 45 rad/s
    text = model(
        "  - {name: tau, type: rotational.ConstantTorque, params: {tau: 10}}\n"
        "  - {name: fix, type: rotational.Fixed}\n"
        "  - {name: Ja, type: rotational.Inertia, params: {J: 0.001}, init: {w: 0}}\n"
        "  - {name: gear, type: rotational.IdealGear, params: {ratio: 3}}\n"
        "  - {name: d, type: rotational.Damper, params: {d: 2}}\n",
        "  - [tau.flange, Ja.flange_a]\n  - [Ja.flange_b, gear.flange_a]\n  - [gear.flange_b, d.flange_a]\n"
        "  - [d.flange_b, fix.flange]\n", t_end=1.0)  # tau = J*9/d = 4.5 ms
    r = simulate(text)
    assert final(r, "Ja.w") == pytest.approx(45.0, rel=1e-6)
    # MSL sign: the damper's tau = d*(w_b - w_a) with flange_b fixed
    assert final(r, "d.tau") == pytest.approx(-30.0, rel=1e-6)


def test_cylinder_pushes_with_pressure_times_area_against_a_spring():
    # p*A = 20 bar * 10 cm2 = 2000 N against c = 1e5 N/m: s = 2 cm, in the positive direction
    text = model(
        "  - {name: src, type: hydraulic.PressureSource, params: {p: 20 bar}}\n"
        "  - {name: cyl, type: hydraulic.Cylinder, params: {A: 10 cm2}}\n"
        "  - {name: m, type: translational.Mass, params: {m: 1}, init: {s: 0, v: 0}}\n"
        "  - {name: sd, type: translational.SpringDamper, params: {c: 1e5, d: 2000}}\n"
        "  - {name: fix, type: translational.Fixed}\n",
        "  - [src.port, cyl.port]\n  - [cyl.flange, m.flange_a]\n  - [m.flange_b, sd.flange_b]\n"
        "  - [sd.flange_a, fix.flange]\n", t_end=1.0)
    r = simulate(text)
    assert final(r, "m.s") == pytest.approx(0.02, rel=1e-6)
    assert final(r, "cyl.flange.f") == pytest.approx(-2000.0, rel=1e-6)
    assert final(r, "src.port.q") == pytest.approx(0.0, abs=1e-9)


FAULTY_R = (
    "  - {name: I, type: electrical.ConstantCurrent, params: {I: 1}}\n"
    "  - {name: R1, type: faults.electrical.Resistor, params: {R: 100}}\n"
    "  - {name: C, type: electrical.Capacitor, params: {C: 1 uF}, init: {v: 0}}\n"
    "  - {name: gnd, type: electrical.Ground}\n"
)
FAULTY_R_NODES = "  - [I.n, R1.p, C.p]\n  - [I.p, R1.n, C.n, gnd.p]\n"


def faulty_resistor(function: str, value: str, coefficients: str) -> str:
    record = ("  - {name: R1.R, class: component, kind: parametric, domain: electrical, target: R1, element: R1, "
              f"parameter: R, function: {function}, coefficients: {{{coefficients}}}, scale: 2.0, {value}}}\n")
    return model(FAULTY_R, FAULTY_R_NODES, t_end=0.02, extra="faults:\n" + record)


@pytest.mark.parametrize("function, value, coefficients, expected", [
    ("multiplicative", "intensity: 0.25", "c0: 0.6, n: 2", 100 * (1 + 0.6 * 0.5**2)),   # (1): 115 Ohm
    ("exponential", "intensity: 0.25", "c0: 0.6, n: 2", 100 * math.exp(0.6 * 0.5**2)),  # (2): 116.18 Ohm
    ("proportional", "active: true", "d0: 3", 100 * 3 * 2.0),                              # (3): 600 Ohm
    ("alternative", "active: true", "p1: 7", 7 * 2.0),                                      # (4): 14 Ohm
    ("exponential", "intensity: 0.0", "c0: 0.6, n: 2", 100.0),
    ("alternative", "active: false", "p1: 7", 100.0),
])
def test_fault_functions_set_the_resistance_a_current_source_sees(function, value, coefficients, expected):
    # 1 A into R1 || C: after 33 time constants (tau <= 0.6 ms) the voltage is R*1 A
    r = simulate(faulty_resistor(function, value, coefficients))
    assert final(r, "R1.v") == pytest.approx(expected, rel=1e-6)


def test_crossflow_bridge_conducts_intensity_times_scale_times_the_pressure_difference():
    text = model(
        "  - {name: a, type: hydraulic.PressureSource, params: {p: 50 bar}}\n"
        "  - {name: b, type: hydraulic.PressureSource, params: {p: 10 bar}}\n"
        "  - {name: x, type: faults.hydraulic.Crossflow}\n",
        "  - [a.port, x.port_a]\n  - [b.port, x.port_b]\n", t_end=0.1,
        extra="faults:\n  - {name: x, class: bridge, kind: crossflow, domain: hydraulic, target: a.port, "
              "element: x, scale: 1e-9, intensity: 0.3}\n")
    r = simulate(text)
    assert np.allclose(r["x.port_a.q"], 0.3 * 1e-9 * 40e5, rtol=1e-9)
    assert np.allclose(r["a.port.q"], -0.3 * 1e-9 * 40e5, rtol=1e-9)


def test_loose_contact_at_half_intensity_in_a_voltage_divider():
    # R_contact = (R_closed + scale*a)/(1 - a) = (1e-6 + 50)/0.5 = 100.000002 Ohm in series with 100 Ohm:
    # the load sees 10 V * 100/(100 + 100.000002)
    text = model(
        "  - {name: src, type: electrical.ConstantVoltage, params: {V: 10}}\n"
        "  - {name: load, type: electrical.Resistor, params: {R: 100}}\n"
        "  - {name: gnd, type: electrical.Ground}\n"
        "  - {name: lc, type: faults.electrical.LooseContact}\n"
        "  - {name: C, type: electrical.Capacitor, params: {C: 1 nF}, init: {v: 0}}\n",
        "  - [src.p, lc.p]\n  - [lc.n, load.p, C.p]\n  - [load.n, src.n, gnd.p, C.n]\n", t_end=1e-5,
        extra="faults:\n  - {name: lc, class: connector, kind: loose_contact, domain: electrical, target: load.p, "
              "element: lc, scale: 100.0, intensity: 0.5}\n")
    r = simulate(text)
    r_contact = (1e-6 + 100.0 * 0.5) / 0.5
    assert final(r, "load.v") == pytest.approx(10.0 * 100.0 / (100.0 + r_contact), rel=1e-6)
    assert final(r, "lc.p.i") == pytest.approx(final(r, "load.i"), rel=1e-6)


def test_leak_balances_the_inflow_at_the_pressure_it_drains_against():
    # q_in = a*scale*(p - p_tank): p = 1 bar + 2e-5/(0.5*4e-11) = 1e5 + 1e6 Pa
    text = model(
        "  - {name: q, type: hydraulic.FlowSource, params: {q: 2e-5}}\n"
        "  - {name: vol, type: hydraulic.Volume, params: {V: 1e-4, K: 1e9}, init: {p: 1e5}}\n"
        "  - {name: leak, type: faults.hydraulic.Leakage, params: {p_tank: 1 bar}}\n",
        "  - [q.port, vol.port, leak.port]\n", t_end=0.1,  # tau = V/(K*a*scale) = 5 ms
        extra="faults:\n  - {name: leak, class: connector, kind: leakage, domain: hydraulic, target: vol.port, "
              "element: leak, scale: 4e-11, intensity: 0.5}\n")
    r = simulate(text)
    assert final(r, "vol.p") == pytest.approx(1.1e6, rel=1e-6)
    assert final(r, "leak.port.q") == pytest.approx(2e-5, rel=1e-6)


def test_two_capacitors_share_their_charge():
    # charge is conserved: v = C1*V0/(C1 + C2) = 4 V on both; tau = R*C1*C2/(C1 + C2) = 1.2 ms
    text = model(
        "  - {name: C1, type: electrical.Capacitor, params: {C: 2 uF}, init: {v: 10}}\n"
        "  - {name: C2, type: electrical.Capacitor, params: {C: 3 uF}, init: {v: 0}}\n"
        "  - {name: R, type: electrical.Resistor, params: {R: 1 kOhm}}\n"
        "  - {name: G, type: electrical.Ground}\n",
        "  - [C1.p, R.p]\n  - [R.n, C2.p]\n  - [C1.n, C2.n, G.p]\n", t_end=0.05)
    r = simulate(text)
    charge = 2e-6 * r["C1.v"] + 3e-6 * r["C2.v"]
    assert np.allclose(charge, 2e-5, rtol=1e-6)
    assert final(r, "C1.v") == pytest.approx(4.0, rel=1e-6) and final(r, "C2.v") == pytest.approx(4.0, rel=1e-6)


def test_rigidly_joined_masses_share_one_acceleration_and_pass_on_the_force():
    # a = F/(m1 + m2) = 2 m/s2; the joint carries m2*a = 8 N
    text = model(
        "  - {name: F, type: translational.ConstantForce, params: {F: 10}}\n"
        "  - {name: m1, type: translational.Mass, params: {m: 1}, init: {s: 0, v: 0}}\n"
        "  - {name: m2, type: translational.Mass, params: {m: 4}}\n",
        "  - [F.flange, m1.flange_a]\n  - [m1.flange_b, m2.flange_a]\n", t_end=1.0)
    r = simulate(text)
    assert np.allclose(r["m2.v"], 2.0 * r.time, rtol=1e-6, atol=1e-9)
    assert np.allclose(r["m2.flange_a.f"], 8.0, rtol=1e-9)
