"""Derived counterparts over the whole registry, and the behavioural faults' hand calculations."""

import pytest

from faults_evaluate import solve_for
from sra_aug import expr as ex
from sra_aug.library import registry
from sra_aug.library.faults.counterparts import PREFIX, counterpart_name, faultable_parameters
from sra_aug.library.faults.functions import FUNCTIONS

NOMINAL = [n for n in registry().names() if not n.startswith(PREFIX)]


def _neutral_mapping(c, nominal, instance):
    """Fault parameters at their neutral defaults, and the behaviours' internal variables folded
    back onto the nominal ones."""
    own = {p.name for p in nominal.parameters}
    mapping = {}
    for p in c.parameters:
        if p.name in own or p.structural or p.kind == "table":
            continue
        mapping[ex.sym(f"{instance}.{p.name}")] = ex.const(0.0 if p.name.endswith(("_intensity", "_active")) else p.default)
    for law, var in (("i_law", "i"), ("q_law", "q"), ("y_true", "y")):
        if any(v.name == law for v in c.variables):
            mapping[ex.sym(f"{instance}.{law}")] = ex.sym(f"{instance}.{var}")
    return mapping


def _as_set(eqs):
    return {e for e in eqs if e is not ex.ZERO} | {(-1.0 * e) for e in eqs if e is not ex.ZERO}


@pytest.mark.parametrize("name", NOMINAL)
def test_counterpart_keeps_ports_parameters_and_equations(name):
    reg = registry()
    nominal, c = reg[name], reg[counterpart_name(name)]
    assert c.ports == nominal.ports
    assert c.parameters[: len(nominal.parameters)] == nominal.parameters
    assert c.extends == (name,)
    mapping = _neutral_mapping(c, nominal, "X")
    expected = set(nominal.equations("X"))
    got = ex.substitute(c.equations("X"), mapping)
    assert expected <= _as_set(got)
    assert len([e for e in got if e is not ex.ZERO]) == len(expected)
    # every function on every faultable parameter is the nominal model at intensity 0
    for p in faultable_parameters(nominal):
        for fname in FUNCTIONS:
            got = ex.substitute(c.equations("X", {f"{p.name}_function": fname}), mapping)
            assert expected <= _as_set(got), (p.name, fname)


def _values(type_name, **params):
    t = registry()[type_name]
    v = {f"R1.{p.name}": float(p.default) for p in t.parameters if p.kind == "real"}
    v.update({f"R1.{k}": x for k, x in params.items()})
    v["time"] = 1.0
    return v


def test_parametric_resistor_fault_scales_the_resistance():
    t = registry()["faults.electrical.Resistor"]
    eqs = t.equations("R1", {"R_function": "multiplicative"})
    values = _values(t.name, R=100.0, R_intensity=0.5, R_scale=2.0, R_c0=3.0, R_n=2.0)
    values.update({"R1.v": 10.0, "R1.p.v": 10.0, "R1.n.v": 0.0, "R1.T_heatPort": 300.15})
    i_law = solve_for(eqs, "R1.i_law", values)
    assert i_law == pytest.approx(10.0 / (100.0 * (1 + 3.0 * (2.0 * 0.5) ** 2)))


@pytest.mark.parametrize("active_open,active_short,expected", [(1.0, 0.0, 10.0 * 1e-9), (0.0, 1.0, 10.0 / 100.0 + 10.0 * 500.0),
                                                              (0.0, 0.0, 0.1)])
def test_resistor_open_and_short(active_open, active_short, expected):
    t = registry()["faults.electrical.Resistor"]
    eqs = t.equations("R1")
    values = _values(t.name, R=100.0, open_active=active_open, short_active=active_short, short_scale=500.0)
    values.update({"R1.v": 10.0, "R1.T_heatPort": 300.15})  # the device at T_ref (no heat port)
    values["R1.i_law"] = solve_for(eqs, "R1.i_law", values)
    # open: only the insulation conductance G_open = 1 nS is left across the 10 V
    assert solve_for(eqs, "R1.i", values) == pytest.approx(expected, rel=1e-12, abs=1e-21)


def test_capacitor_leakage_adds_a_parallel_conductance():
    t = registry()["faults.electrical.Capacitor"]
    eqs = t.equations("R1")
    values = _values(t.name, C=1e-3, leakage_intensity=0.5, leakage_scale=0.02)
    values.update({"R1.v": 4.0, ("R1.v", 1): 100.0})
    values["R1.i_law"] = solve_for(eqs, "R1.i_law", values)
    assert solve_for(eqs, "R1.i", values) == pytest.approx(1e-3 * 100.0 + 0.5 * 0.02 * 4.0)


def test_brake_pad_friction_loss_halves_the_torque_at_full_intensity():
    t = registry()["faults.rotational.RegularisedBrake"]
    nominal = registry()["rotational.RegularisedBrake"]
    values = _values(t.name, pad_friction_loss_intensity=1.0)
    values.update({"R1.u": 2000.0, "R1.w_rel": 5.0})
    faulty = solve_for(t.equations("R1"), "R1.tau", values)
    intact = solve_for(nominal.equations("R1"), "R1.tau", values)
    assert intact > 0 and faulty == pytest.approx(0.5 * intact)


def test_check_valve_stuck_closed_passes_only_its_leakage():
    t = registry()["faults.hydraulic.CheckValve"]
    values = _values(t.name, stuck_closed_active=1.0, R=1e9, R_leak=1e15)
    values["R1.dp"] = 1e6
    eqs = t.equations("R1")
    values["R1.q_law"] = solve_for(eqs, "R1.q_law", values)
    assert solve_for(eqs, "R1.q", values) == pytest.approx(1e6 / 1e15)
    values.update({"R1.stuck_closed_active": 0.0, "R1.stuck_open_active": 1.0, "R1.dp": -1e6})
    assert solve_for(eqs, "R1.q", values) == pytest.approx(-1e6 / 1e9)


def test_sensor_offset_and_stuck():
    t = registry()["faults.translational.SpeedSensor"]
    eqs = t.equations("R1")
    values = _values(t.name, offset_intensity=0.5, offset_scale=2.0)
    values["R1.y_true"] = 3.0
    noise = {"R1.noise_noise": [[0.0, 1.0], [2.0, 1.0]]}
    assert solve_for(eqs, "R1.y", values, noise) == pytest.approx(4.0)
    values.update({"R1.stuck_active": 1.0, "R1.stuck_stuck_value": -1.0})
    assert solve_for(eqs, "R1.y", values, noise) == pytest.approx(-1.0 + 1.0)  # stuck value, then the offset on top
    values.update({"R1.noise_intensity": 1.0, "R1.noise_scale": 0.3})
    assert solve_for(eqs, "R1.y", values, noise) == pytest.approx(0.3)
