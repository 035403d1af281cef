"""Estimated scales of small models against hand calculations."""

from __future__ import annotations

import math

import pytest

from scale_models import DIVIDER, F_PUSH, LEAKY_VOLUME, MASS, Q0, R1, R2, R_LINE, V0, PUSHED_MASS, augmented
from sra_aug.errors import InputError
from sra_aug.scale import scale_model
from sra_aug.scale.estimate import SHORT_FACTOR, STICK_FACTOR


def _by_name(outcome):
    return {e.fault: e for e in outcome.estimates}


def test_sticking_scale_exceeds_the_driving_force():
    est = _by_name(scale_model(augmented(PUSHED_MASS, ("sticking",)), check=False))["sticking1"]
    assert est.scale >= F_PUSH
    assert est.scale == pytest.approx(STICK_FACTOR * F_PUSH, rel=1e-3)
    # the design (docs/scale.md): at intensity 0.1 the friction is half the peak load, so the
    # flange still moves, and at intensity 1 five times it
    assert 0.1 * est.scale == pytest.approx(0.5 * F_PUSH, rel=1e-3)
    assert est.figures["peak_speed"] == pytest.approx(F_PUSH / MASS * 1.0, rel=1e-2)  # v = F t / m at t = 1 s


def test_power_and_energy_methods_for_a_constant_force():
    """Under a constant force every method sees the same force: P/v = F at every instant."""
    netlist = augmented(PUSHED_MASS, ("sticking",))
    for method in ("power", "energy"):
        est = _by_name(scale_model(netlist, method, check=False))["sticking1"]
        assert est.scale == pytest.approx(STICK_FACTOR * F_PUSH, rel=1e-3), method


def test_base_unit_method_is_one():
    est = _by_name(scale_model(augmented(PUSHED_MASS, ("sticking",)), "base-unit", check=False))["sticking1"]
    assert est.scale == 1.0


def test_short_to_ground_of_a_divider_sees_the_parallel_resistance():
    est = _by_name(scale_model(augmented(DIVIDER, ("short_to_ground",)), check=False))
    node = est["shortToGround2"]  # at R1.n: the divider's middle node
    r_parallel = R1 * R2 / (R1 + R2)
    assert node.figures["resistance"] == pytest.approx(r_parallel, rel=1e-6)
    assert node.scale == pytest.approx(SHORT_FACTOR / r_parallel, rel=1e-3)
    assert node.figures["peak_effort"] == pytest.approx(V0 * R2 / (R1 + R2), rel=1e-6)
    assert sorted(est) == ["shortToGround1", "shortToGround2"]  # none on the ground node: nothing to short there


def test_bridge_across_a_resistor_sees_both_nodes_in_series():
    est = _by_name(scale_model(augmented(DIVIDER, ("short",), ("bridge",)), check=False))
    short = next(e for e in est.values() if e.fault.startswith("short") and e.estimated
                 and set(e.figures) >= {"resistance_1", "resistance_2"} and e.figures["resistance_2"] > 0)
    total = short.figures["resistance_1"] + short.figures["resistance_2"]
    assert short.scale == pytest.approx(SHORT_FACTOR / total, rel=1e-3)


def test_hydraulic_leak_from_pressure_and_flow():
    """Steady state p = q0*R; the ideal flow source adds no path, the volume at rest no flow: the
    leak sees the line's R alone."""
    est = _by_name(scale_model(augmented(LEAKY_VOLUME, ("leakage",)), check=False))["leakage1"]
    assert est.figures["peak_effort"] == pytest.approx(Q0 * R_LINE, rel=1e-6)
    assert est.figures["resistance"] == pytest.approx(R_LINE, rel=1e-6)
    assert est.scale == pytest.approx(SHORT_FACTOR / R_LINE, rel=1e-3)


def test_a_node_held_by_an_ideal_voltage_source_is_not_scaled():
    """No finite conductance pulls down a node that a grounded ideal source holds."""
    est = _by_name(scale_model(augmented(DIVIDER, ("short_to_ground",)), check=False))["shortToGround1"]
    assert not est.estimated and "held" in est.rule
    assert est.figures["resistance"] == 0.0


def test_loose_contact_scale_is_the_loop_resistance():
    est = _by_name(scale_model(augmented(DIVIDER, ("loose_contact",)), check=False))
    assert est["looseContact6"].scale == pytest.approx(R2, rel=1e-3)  # R2.n: R2 to the held ground
    assert est["looseContact4"].scale == pytest.approx(R1 + R2, rel=1e-3)  # R1.n: R1, then R2 beyond
    assert not est["looseContact7"].estimated  # the capacitor at rest carries no current
    assert not math.isnan(est["looseContact1"].scale)


def test_scales_and_their_derivation_are_written_into_the_faults():
    outcome = scale_model(augmented(PUSHED_MASS, ("sticking",)), check=False)
    fault = next(f for f in outcome.netlist.faults if f.name == "sticking1")
    assert fault.scale == pytest.approx(STICK_FACTOR * F_PUSH)
    assert fault.scale_method["method"] == "force"
    assert fault.scale_method["nominal"]["through"] == pytest.approx(F_PUSH)


def test_unknown_method_and_fault_are_input_errors():
    netlist = augmented(PUSHED_MASS, ("sticking",))
    with pytest.raises(InputError, match="unknown scale method"):
        scale_model(netlist, "volts")
    with pytest.raises(InputError, match="did you mean 'sticking1'"):
        scale_model(netlist, faults=["stiking1"])


def test_alternative_parametric_fault_scales_with_the_nominal_value():
    """p = p1*scale: with scale = |p0|, p1 is relative to the nominal value (R2 = 300 Ohm)."""
    netlist = augmented(DIVIDER, ("parametric",), ("component",))
    faults = [f.model_copy(update={"function": "alternative"}) if f.name == "R2.R" else f for f in netlist.faults]
    netlist = netlist.model_copy(update={"faults": faults})
    est = _by_name(scale_model(netlist, check=False))
    assert est["R2.R"].scale == pytest.approx(R2)
    assert est["R1.R"].scale == 1.0  # multiplicative: relative
