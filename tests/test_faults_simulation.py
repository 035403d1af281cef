"""Fault kinds at full effect against hand calculations, and neutral faults against the
nominal model, simulated end to end (fault values -> neutral elision -> compiler -> solver)."""

import math

import numpy as np
import pytest

from sra_aug.netlist.model import Netlist
from sra_aug.scenario.prepare import prepare
from sra_aug.sim.compile import compile_model
from test_faults_values import faulty_rc


def simulate(netlist, values=None):
    model, runtime = prepare(netlist, values)
    return compile_model(model).simulate(runtime)


def at(result, name, t):
    return float(np.interp(t, result.time, result[name]))


def nominal_rc() -> Netlist:
    data = faulty_rc().model_dump(by_alias=True)
    data["components"] = [c for c in data["components"] if not c["name"].startswith(("loose", "short"))]
    data["components"][1]["type"] = "electrical.Resistor"
    data["connections"] = [["V1.p", "R1.p"], ["R1.n", "C1.p"], ["C1.n", "V1.n", "G.p"]]
    data["outputs"] = ["C1.v", "R1.i"]
    data["faults"] = []
    return Netlist.model_validate(data)


def rc_closed_form(t, tau):
    return np.where(t >= 0.1, 10.0 * (1 - np.exp(-(t - 0.1) / tau)), 0.0)


def test_neutral_faults_reproduce_the_nominal_result_exactly():
    nominal, neutral = simulate(nominal_rc()), simulate(faulty_rc())
    span = np.ptp(nominal["C1.v"])
    assert np.array_equal(nominal.time, neutral.time)
    assert np.max(np.abs(nominal["C1.v"] - neutral["C1.v"])) <= 1e-9 * span
    assert np.max(np.abs(rc_closed_form(nominal.time, 0.1) - nominal["C1.v"])) < 1e-4 * span


def test_short_to_ground_pulls_the_node_below_one_percent():
    r = simulate(faulty_rc(), {"shortToGround1.intensity": 1.0})
    # steady state of the divider R1 = 1 kOhm, short 1/(1000 S): 10 V/(1 + 1e6)
    assert r["C1.v"][-1] == pytest.approx(10.0 / (1 + 1e3 * 1e3), rel=1e-3)
    assert np.max(np.abs(r["C1.v"])) < 0.01 * 10.0


def test_a_short_switched_on_later_leaves_the_run_before_it_untouched():
    nominal = simulate(nominal_rc())
    r = simulate(faulty_rc(), {"shortToGround1.intensity": 1.0, "shortToGround1.profile": "step",
                               "shortToGround1.t_on": 0.5})
    before = r.time < 0.5
    ref = np.interp(r.time[before], nominal.time, nominal["C1.v"])
    assert np.max(np.abs(r["C1.v"][before] - ref)) <= 1e-4 * 10.0
    assert any(abs(t - 0.5) < 1e-9 for t, _ in r.events)
    assert r["C1.v"][-1] < 0.01 * 10.0


def test_open_resistor_stops_the_current():
    r = simulate(faulty_rc(), {"R1.open.active": True})
    # only the insulation conductance G_open = 1 nS conducts: at most 10 V * 1 nS, and the
    # capacitor charges by at most that current over the 0.9 s after the step
    assert np.max(np.abs(r["R1.i"])) <= 10.0 * 1e-9 * (1 + 1e-9)
    assert np.max(np.abs(r["C1.v"])) <= 10.0 * 1e-9 * 0.9 / 100e-6


def test_parametric_fault_doubles_the_time_constant():
    r = simulate(faulty_rc(), {"R1.R.intensity": 1.0, "R1.R.c0": 1.0})
    assert np.max(np.abs(r["C1.v"] - rc_closed_form(r.time, 0.2))) < 1e-4 * 10.0


def hydraulic_line() -> Netlist:
    return Netlist.model_validate({
        "sra": 1, "model": "leaky_line",
        "components": [
            {"name": "src", "type": "hydraulic.PressureSource", "params": {"p": 1e7}},
            {"name": "line", "type": "hydraulic.LaminarResistance", "params": {"R": 1e10}},
            {"name": "vol", "type": "hydraulic.Volume", "params": {"V": 1e-4, "K": 1e9}, "init": {"p": 1e7}},
            {"name": "leakage1", "type": "faults.hydraulic.Leakage"},
        ],
        "connections": [["src.port", "line.port_a"], ["line.port_b", "vol.port", "leakage1.port"]],
        "outputs": ["vol.p"],
        "experiment": {"t_end": 2.0},
        "faults": [{"name": "leakage1", "class": "connector", "kind": "leakage", "domain": "hydraulic",
                    "target": "vol.port", "element": "leakage1", "scale": 1e-10, "intensity": 0.0}],
    })


def test_leakage_drops_the_pressure_to_the_flow_balance():
    r = simulate(hydraulic_line(), {"leakage1.intensity": 0.5})
    # (p_src - p)/R = a*scale*p  =>  p = p_src/(1 + R*a*scale); time constant V/K*R/(1 + R*a*scale) = 0.5 ms
    assert r["vol.p"][-1] == pytest.approx(1e7 / (1 + 1e10 * 0.5e-10), rel=1e-5)
    assert simulate(hydraulic_line())["vol.p"][-1] == pytest.approx(1e7, rel=1e-9)


def pushed_mass(scale: float) -> Netlist:
    return Netlist.model_validate({
        "sra": 1, "model": "pushed_mass",
        "components": [
            {"name": "force", "type": "translational.ConstantForce", "params": {"F": 10.0}},
            {"name": "mass", "type": "translational.Mass", "params": {"m": 2.0}},
            {"name": "sticking1", "type": "faults.translational.Sticking"},
        ],
        "connections": [["force.flange", "mass.flange_a", "sticking1.flange"]],
        "outputs": ["mass.v", "mass.s"],
        "experiment": {"t_end": 2.0},
        "faults": [{"name": "sticking1", "class": "connector", "kind": "sticking", "domain": "translational",
                    "target": "mass.flange_a", "element": "sticking1", "scale": scale, "intensity": 0.0,
                    "profile": {"type": "step", "t_on": 1.0}}],
    })


def test_sticking_with_a_large_scale_stops_the_motion():
    r = simulate(pushed_mass(100.0), {"sticking1.intensity": 1.0})
    v_on = 10.0 / 2.0 * 1.0  # free acceleration F/m until t_on
    assert at(r, "mass.v", 0.999) == pytest.approx(v_on * 0.999, rel=1e-4)
    late = r.time > 1.5
    assert np.max(np.abs(r["mass.v"][late])) < 0.01 * v_on
    # the mass decelerates at (F_stick - F)/m = 45 m/s^2: stopped 1/9 s after t_on, then held
    assert np.ptp(r["mass.s"][late]) < 1e-3


def test_sticking_below_the_driving_force_only_slows_the_mass():
    r = simulate(pushed_mass(4.0), {"sticking1.intensity": 1.0})
    # sliding friction 4 N against 10 N: a = 3 m/s^2 after t_on
    assert at(r, "mass.v", 2.0) == pytest.approx(5.0 + 3.0 * 1.0, rel=2e-3)


def two_sources() -> Netlist:
    return Netlist.model_validate({
        "sra": 1, "model": "two_nets",
        "components": [
            {"name": "V1", "type": "electrical.ConstantVoltage", "params": {"V": 10.0}},
            {"name": "V2", "type": "electrical.ConstantVoltage", "params": {"V": 2.0}},
            {"name": "R1", "type": "electrical.Resistor", "params": {"R": 100.0}},
            {"name": "R2", "type": "electrical.Resistor", "params": {"R": 300.0}},
            {"name": "L1", "type": "electrical.Resistor", "params": {"R": 1e3}},
            {"name": "L2", "type": "electrical.Resistor", "params": {"R": 1e3}},
            {"name": "G", "type": "electrical.Ground"},
            {"name": "short1", "type": "faults.electrical.Short"},
        ],
        "connections": [["V1.p", "R1.p"], ["R1.n", "L1.p", "short1.p"], ["V2.p", "R2.p"], ["R2.n", "L2.p", "short1.n"],
                        ["V1.n", "V2.n", "L1.n", "L2.n", "G.p"]],
        "outputs": ["L1.v", "L2.v"],
        "experiment": {"t_end": 0.1},
        "faults": [{"name": "short1", "class": "bridge", "kind": "short", "domain": "electrical",
                    "target": "R1.n|R2.n", "element": "short1", "scale": 1e3, "intensity": 0.0}],
    })


def test_a_bridge_at_full_intensity_equalises_the_two_nodes():
    open_ = simulate(two_sources())
    assert open_["L1.v"][-1] == pytest.approx(10.0 * 1e3 / 1.1e3) and open_["L2.v"][-1] == pytest.approx(2.0 * 1e3 / 1.3e3)
    r = simulate(two_sources(), {"short1.intensity": 1.0})
    # nodal analysis: (10 - v1)/100 = v1/1e3 + g(v1 - v2), (2 - v2)/300 = v2/1e3 - g(v1 - v2), g = 1e3 S
    g = 1e3
    a = np.array([[1 / 100 + 1 / 1e3 + g, -g], [-g, 1 / 300 + 1 / 1e3 + g]])
    v1, v2 = np.linalg.solve(a, [10 / 100, 2 / 300])
    assert r["L1.v"][-1] == pytest.approx(v1, rel=1e-9) and r["L2.v"][-1] == pytest.approx(v2, rel=1e-9)
    assert abs(v1 - v2) < 1e-4 * abs(open_["L1.v"][-1] - open_["L2.v"][-1])


def signal_chain(kind: str, element: str) -> Netlist:
    return Netlist.model_validate({
        "sra": 1, "model": "signal_chain",
        "components": [
            {"name": "src", "type": "signal.Constant", "params": {"k": 2.0}},
            {"name": "amp", "type": "signal.Gain", "params": {"k": 3.0}},
            {"name": "err1", "type": element},
        ],
        "connections": [["src.y", "err1.u"], ["err1.y", "amp.u"]],
        "outputs": ["amp.y"],
        "experiment": {"t_end": 1.0},
        "faults": [{"name": "err1", "class": "signal", "kind": kind, "domain": "signal", "target": "src.y",
                    "element": "err1", "scale": 0.25, "intensity": 0.0}],
    })


@pytest.mark.parametrize("kind,element,expected", [
    ("gain_error", "faults.signal.GainError", 3.0 * 2.0 * 1.25),
    ("offset", "faults.signal.Offset", 3.0 * (2.0 + 0.25)),
])
def test_accuracy_loss_biases_the_signal_by_the_declared_amount(kind, element, expected):
    assert simulate(signal_chain(kind, element))["amp.y"][-1] == pytest.approx(6.0, abs=0.0)
    r = simulate(signal_chain(kind, element), {"err1.intensity": 1.0})
    assert np.max(np.abs(r["amp.y"] - expected)) <= 1e-12 * expected


@pytest.mark.parametrize("example", ["circuit_fig2", "oscillators_fig1"])
def test_augmented_example_with_every_fault_neutral_is_the_nominal_model(example):
    from pathlib import Path

    from sra_aug.netlist.io import load
    from sra_aug.rules.pipeline import augment
    from sra_aug.rules.selection import Selection

    nominal = load(Path(__file__).parent.parent / "examples" / "models" / f"{example}.yaml")
    augmented = augment(nominal, Selection()).netlist
    assert len(augmented.faults) > 10
    a, b = simulate(nominal), simulate(augmented)
    assert np.array_equal(a.time, b.time)
    for name in a.names:
        assert np.max(np.abs(a[name] - b[name])) <= 1e-9 * max(np.ptp(a[name]), 1e-300), name


def test_loose_contact_adds_its_resistance_and_open_contact_stops_the_current():
    r = simulate(faulty_rc(), {"looseContact1.intensity": 0.5, "looseContact1.scale": 1000.0})
    # R = (R_closed + 1000*0.5)/(1 - 0.5) = 1000 Ohm + 2 uOhm in series with R1: tau = 2000 Ohm * 100 uF
    assert np.max(np.abs(r["C1.v"] - rc_closed_form(r.time, 0.2))) < 1e-4 * 10.0
    r = simulate(faulty_rc(), {"looseContact1.intensity": 1.0})
    assert np.max(np.abs(r["R1.i"])) <= 10.0 * 1e-9 * 1.000001  # V * G_open: the open-circuit conductance


def test_regularisation_before_a_later_onset_is_bounded_by_the_closed_contact_resistance():
    """Before t_on the intact contact is R_closed in series: the time constant grows by
    R_closed*C, so |v - v_nominal| <= V*(R_closed/R)/e (the maximum of x*exp(-x))."""
    netlist = faulty_rc()
    netlist.components[4] = netlist.components[4].model_copy(update={"params": {"R_closed": 10.0}})
    r = simulate(netlist, {"looseContact1.intensity": 1.0, "looseContact1.profile": "step", "looseContact1.t_on": 0.6})
    before = r.time < 0.6
    deviation = np.abs(r["C1.v"][before] - rc_closed_form(r.time[before], 0.1))
    assert np.max(deviation) <= 10.0 * (10.0 / 1000.0) / math.e + 1e-4 * 10.0
    assert np.max(np.abs(r["C1.v"][before] - rc_closed_form(r.time[before], 0.101))) < 1e-4 * 10.0
    assert np.max(np.abs(r["R1.i"][r.time > 0.6 + 1e-9])) <= 10.0 * 1e-9 * 1.000001


def test_breakage_separates_two_masses_at_its_onset():
    netlist = Netlist.model_validate({
        "sra": 1, "model": "two_masses",
        "components": [
            {"name": "force", "type": "translational.ConstantForce", "params": {"F": 10.0}},
            {"name": "m1", "type": "translational.Mass", "params": {"m": 1.0}},
            {"name": "m2", "type": "translational.Mass", "params": {"m": 4.0}},
            {"name": "broken1", "type": "faults.translational.Breakage", "params": {"c_reg": 1e6, "d_reg": 4e3}},
        ],
        "connections": [["force.flange", "m1.flange_a"], ["m1.flange_b", "broken1.flange_a"], ["broken1.flange_b", "m2.flange_a"]],
        "outputs": ["m1.v", "m2.v"],
        "experiment": {"t_end": 1.0},
        "faults": [{"name": "broken1", "class": "connector", "kind": "breakage", "domain": "translational",
                    "target": "m2.flange_a", "element": "broken1", "active": True,
                    "profile": {"type": "step", "t_on": 0.5}}],
    })
    r = simulate(netlist)
    # joined: both accelerate at F/(m1 + m2) = 2 m/s^2 (the stiff coupling settles in ms)
    assert at(r, "m2.v", 0.5) == pytest.approx(1.0, rel=1e-3) and at(r, "m1.v", 0.5) == pytest.approx(1.0, rel=1e-3)
    # broken: m2 coasts, m1 alone accelerates at F/m1 = 10 m/s^2; the drag d_open left across the
    # break (1e-6 of the default d_reg, 0.01 N.s/m) pulls m2 by at most d_open*5 m/s*0.5 s/m2
    d_open = 1e-2
    assert 0.0 <= at(r, "m2.v", 1.0) - at(r, "m2.v", 0.5) <= d_open * 5.0 * 0.5 / 4.0
    assert 5.0 - d_open * 5.0 * 0.5 / 1.0 - 1e-3 <= at(r, "m1.v", 1.0) - at(r, "m1.v", 0.5) <= 5.0 + 1e-3


def test_seeded_noise_is_reproducible_and_has_the_declared_amplitude():
    netlist = signal_chain("noise", "faults.signal.Noise")
    values = {"err1.intensity": 1.0, "err1.seed": 4}
    a, b = simulate(netlist, values), simulate(netlist, values)
    c = simulate(netlist, {**values, "err1.seed": 5})
    assert np.array_equal(a["amp.y"], b["amp.y"]) and not np.array_equal(a["amp.y"], c["amp.y"])
    from sra_aug.library.faults.noise import noise_table

    rows = np.array(noise_table(4, 0.0, 1.0))
    expected = 3.0 * (2.0 + 0.25 * np.interp(a.time, rows[:, 0], rows[:, 1]))
    assert np.max(np.abs(a["amp.y"] - expected)) < 1e-9


def test_rotational_sticking_stops_a_driven_inertia():
    netlist = Netlist.model_validate({
        "sra": 1, "model": "driven_inertia",
        "components": [
            {"name": "drive", "type": "rotational.ConstantTorque", "params": {"tau": 3.0}},
            {"name": "J1", "type": "rotational.Inertia", "params": {"J": 0.5}},
            {"name": "sticking1", "type": "faults.rotational.Sticking"},
        ],
        "connections": [["drive.flange", "J1.flange_a", "sticking1.flange"]],
        "outputs": ["J1.w"],
        "experiment": {"t_end": 2.0},
        "faults": [{"name": "sticking1", "class": "connector", "kind": "sticking", "domain": "rotational",
                    "target": "J1.flange_a", "element": "sticking1", "scale": 30.0, "intensity": 1.0,
                    "profile": {"type": "step", "t_on": 1.0}}],
    })
    r = simulate(netlist)
    assert at(r, "J1.w", 1.0) == pytest.approx(6.0, rel=1e-3)  # tau/J * t_on
    # decelerates at (30 - 3)/0.5 = 54 rad/s^2: stopped about 0.11 s after t_on, then held
    assert np.max(np.abs(r["J1.w"][r.time > 1.3])) < 0.01 * 6.0


def test_heat_loss_settles_at_the_conductance_balance():
    netlist = Netlist.model_validate({
        "sra": 1, "model": "heated_body",
        "components": [
            {"name": "heater", "type": "thermal.FixedTemperature", "params": {"T": 400.0}},
            {"name": "wall", "type": "thermal.ThermalConductor", "params": {"G": 2.0}},
            {"name": "body", "type": "thermal.HeatCapacitor", "params": {"C": 1.0}, "init": {"T": 400.0}},
            {"name": "heatLoss1", "type": "faults.thermal.HeatLoss"},
        ],
        "connections": [["heater.port", "wall.port_a"], ["wall.port_b", "body.port", "heatLoss1.port"]],
        "outputs": ["body.T"],
        "experiment": {"t_end": 20.0},
        "faults": [{"name": "heatLoss1", "class": "connector", "kind": "heat_loss", "domain": "thermal",
                    "target": "body.port", "element": "heatLoss1", "scale": 6.0, "intensity": 0.0}],
    })
    r = simulate(netlist, {"heatLoss1.intensity": 0.5})
    # 2*(400 - T) = 0.5*6*(T - 293.15)  =>  T = (800 + 3*293.15)/5
    assert r["body.T"][-1] == pytest.approx((800 + 3 * 293.15) / 5, rel=1e-6)


def test_a_signal_driven_fault_follows_its_input():
    netlist = signal_chain("offset", "faults.signal.Offset")
    data = netlist.model_dump(by_alias=True)
    data["components"].append({"name": "drive", "type": "signal.Constant", "params": {"k": 0.4}})
    data["connections"].append(["drive.y", "err1.u_fault"])
    data["faults"][0]["profile"] = {"type": "signal", "signal": "drive.y"}
    r = simulate(Netlist.model_validate(data), {"err1.intensity": 1.0})
    assert r["amp.y"][-1] == pytest.approx(3.0 * (2.0 + 0.4 * 0.25), rel=1e-12)


def test_an_intermittent_short_switches_at_its_time_events():
    r = simulate(faulty_rc(), {"shortToGround1.intensity": 1.0, "shortToGround1.profile": "intermittent",
                               "shortToGround1.t_on": 0.3, "shortToGround1.period": 0.2, "shortToGround1.duty": 0.5})
    switch_times = sorted(t for t, _ in r.events if t > 0.2)
    assert switch_times == pytest.approx([0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9], abs=1e-12)
    for t_off in (0.4, 0.6, 0.8):  # recharging from the shorted ~10 uV with tau = R*C = 0.1 s
        assert at(r, "C1.v", t_off + 0.05) == pytest.approx(10.0 * (1 - math.exp(-0.5)), abs=1e-3)
        assert abs(at(r, "C1.v", t_off + 0.15)) < 0.01 * 10.0


def _spring_play_mass(intensity: float, play: float) -> Netlist:
    """Wall - spring - backlash - mass, with a damper from the wall to the mass; the mass starts 0.1 m out."""
    return Netlist.model_validate({
        "sra": 1, "model": "play",
        "components": [
            {"name": "wall", "type": "translational.Fixed"},
            {"name": "spring", "type": "translational.Spring", "params": {"c": 100.0}},
            {"name": "gap", "type": "faults.translational.Backlash"},
            {"name": "mass", "type": "translational.Mass", "params": {"m": 1.0}, "init": {"s": 0.1, "v": 0.0}},
            {"name": "damper", "type": "translational.Damper", "params": {"d": 4.0}},
        ],
        "connections": [["wall.flange", "spring.flange_a", "damper.flange_a"], ["spring.flange_b", "gap.flange_a"],
                        ["gap.flange_b", "mass.flange_a", "damper.flange_b"]],
        "outputs": ["mass.s", "mass.v"],
        "experiment": {"t_end": 10.0, "rtol": 1e-8, "atol": 1e-10},
        "faults": [{"name": "gap", "class": "connector", "kind": "backlash", "domain": "translational",
                    "target": "mass.flange_a", "element": "gap", "scale": play, "intensity": intensity}],
    })


def test_backlash_between_a_massless_spring_end_and_a_mass_lets_it_rest_inside_the_play():
    # the spring end at the play has no mass: inside the play only the small drag d_gap determines it
    play = 0.02
    nominal = simulate(_spring_play_mass(0.0, play))
    # nominal: damped oscillator m = 1 kg, c = 100 N/m, d = 4 N.s/m from s0 = 0.1 m at rest
    w0, zeta = 10.0, 0.2
    wd = w0 * math.sqrt(1 - zeta ** 2)
    t = nominal.time
    exact = 0.1 * np.exp(-zeta * w0 * t) * (np.cos(wd * t) + zeta * w0 / wd * np.sin(wd * t))
    np.testing.assert_allclose(nominal["mass.s"], exact, atol=1e-6)
    assert not nominal.events
    faulty = simulate(_spring_play_mass(0.5, play))
    half = 0.5 * play * 0.5
    assert faulty.status == "ok" and len(faulty.events) >= 2  # the mass meets the ends of the play
    # it comes to rest inside the play (at rest the play transmits nothing, so the spring is relaxed)
    assert abs(faulty["mass.s"][-1]) <= half * (1 + 1e-6) and abs(faulty["mass.v"][-1]) < 1e-6
    assert abs(faulty["mass.s"][-1]) > 0.1 * half  # not at the nominal rest position
    # the play visibly changes the motion: the drag takes up the play within ~0.5 ms, then while
    # the spring pulls (s > half) the mass swings as the nominal oscillator about +half instead of 0
    t = faulty.time
    pulling = (t > 0.01) & (t < 0.3) & (faulty["mass.s"] > half + 1e-3)
    assert pulling.sum() > 5
    shape = np.exp(-zeta * w0 * t) * (np.cos(wd * t) + zeta * w0 / wd * np.sin(wd * t))
    np.testing.assert_allclose(faulty["mass.s"][pulling], half + (0.1 - half) * shape[pulling], atol=5e-5)


def test_a_record_without_scale_keeps_the_elements_own_scale():
    """A hand-written record that gives no scale must not reset the element's `scale: 2e-3 S`:
    at intensity 1 the 10 V step over R1 = 1 kOhm into C1 with the short 2 mS to ground settles at
    V * G_R/(G_R + G_short) = 10 * 1e-3/(1e-3 + 2e-3) = 10/3 V."""
    data = faulty_rc().model_dump(by_alias=True, exclude_none=True)
    data["components"][5]["params"] = {"scale": 2e-3}
    data["faults"][1].pop("scale")
    data["experiment"] = {"t_end": 2.0}
    netlist = Netlist.model_validate(data)
    r = simulate(netlist, {"shortToGround1.intensity": 1.0})
    assert r["C1.v"][-1] == pytest.approx(10.0 / 3.0, rel=1e-4)
    from sra_aug.netlist.fault_values import fault_rows

    assert {row["name"]: row["scale"] for row in fault_rows(netlist)}["shortToGround1"] == 2e-3


@pytest.mark.parametrize("kind, element", [("loose_coupling", "LooseCoupling"), ("backlash", "Backlash")])
def test_an_inserted_connection_starts_undeflected(kind, element):
    # a mass released from 10 mm on a spring (and a weak damper, whose end is then a state of its
    # own, as in examples/models/oscillators_fig1.yaml): the fault element between them must not
    # take over the spring's initial deflection (its s_rel starts at 0, the spring at 10 mm), so a
    # barely faulty connection oscillates like the nominal x0*cos(w t)
    c, m, x0 = 1000.0, 1.0, 0.01
    netlist = Netlist.model_validate({
        "sra": 1, "model": "released_mass",
        "components": [
            {"name": "wall", "type": "translational.Fixed"},
            {"name": "spring", "type": "translational.Spring", "params": {"c": c}},
            {"name": "damper", "type": "translational.Damper", "params": {"d": 1e-3}},
            {"name": "mass", "type": "translational.Mass", "params": {"m": m}, "init": {"s": x0, "v": 0.0}},
            {"name": "f1", "type": f"faults.translational.{element}", "params": {"c_reg": 1e8, "d_reg": 1e3}},
        ],
        "connections": [["wall.flange", "spring.flange_a", "damper.flange_a"],
                        ["spring.flange_b", "damper.flange_b", "f1.flange_a"], ["f1.flange_b", "mass.flange_a"]],
        "outputs": ["mass.s", "spring.s_rel", "f1.s_rel"],
        "experiment": {"t_end": 0.2},
        "faults": [{"name": "f1", "class": "connector", "kind": kind, "domain": "translational",
                    "target": "mass.flange_a", "element": "f1", "intensity": 1e-6, "scale": 1e-6}],
    })
    r = simulate(netlist)
    assert r["f1.s_rel"][0] == pytest.approx(0.0, abs=1e-12)
    assert r["spring.s_rel"][0] == pytest.approx(x0, rel=1e-9)
    w = math.sqrt(c / m)
    for t in (0.05, 0.1, 0.15):
        assert at(r, "mass.s", t) == pytest.approx(x0 * math.cos(w * t), abs=1e-3 * x0)


def test_opening_the_resistor_of_the_series_rlc_of_figure_1_simulates_an_opened_branch():
    """Before: R1.open.active=true stopped at t = 0 with a singular matrix (the open law forced
    the inductor's current, a state, to zero). Opened, R1 keeps its insulation conductance
    G_open = 1 nS: the 1 V step drives 1 nA through the branch, charging C1 by i*t/C."""
    from pathlib import Path

    from sra_aug.netlist.io import load
    from sra_aug.rules.pipeline import augment
    from sra_aug.rules.selection import Selection
    from sra_aug.scenario import run

    fig1 = load(Path(__file__).resolve().parents[1] / "examples/models/oscillators_fig1.yaml")
    aug = augment(fig1, Selection(classes=("component",), kinds=("open",), include=("R1",))).netlist
    res = run(aug, {"R1.open.active": True}, t_end=0.1)
    g_open, volts, cap = 1e-9, 1.0, 100e-6
    assert abs(res["L1.i"][-1] - g_open * volts) <= 1e-3 * g_open * volts
    assert abs(res["C1.v"][-1] - g_open * volts * 0.1 / cap) <= 1e-3 * g_open * volts * 0.1 / cap
    nominal = run(aug, {}, t_end=0.1)
    assert max(abs(nominal["L1.i"])) > 0.05  # closed, the step rings up to about 70 mA
