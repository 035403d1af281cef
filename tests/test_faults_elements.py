"""Fault elements: each law against a hand calculation at given port values, and exact
vanishing (one-pin, bridge) or exact identity (signal) at zero intensity."""

import math

import pytest

from faults_evaluate import defaults, latch_conditions, solve_for
from sra_aug import expr as ex
from sra_aug.library import registry
from sra_aug.library.domains import DOMAINS
from sra_aug.library.faults import catalogue


def residuals(type_name, structural=None):
    t = registry()[type_name]
    return t, t.equations("E", structural or {})


def values_for(type_name, **params):
    t = registry()[type_name]
    values, tables = defaults(t, "E")
    values.update({f"E.{k}": v for k, v in params.items()})
    values["time"] = 0.5
    return values, tables


@pytest.mark.parametrize("kind", [k for k in catalogue.kinds() if k.pins == 1 or k.fault_class == "bridge"],
                         ids=lambda k: f"{k.domain}.{k.kind}")
def test_one_pin_and_bridge_elements_carry_exactly_nothing_at_zero(kind):
    t, eqs = residuals(kind.element)
    values, tables = values_for(kind.element, intensity=0.0, scale=kind.scale_default * 7.0)
    d = DOMAINS[kind.domain]
    first = t.ports[0].name
    for port in t.ports:
        if port.domain != "signal":
            values[f"E.{port.name}.{d.across}"] = 3.7 if port.name == first else -1.2
            values[(f"E.{port.name}.{d.across}", 1)] = 0.8 if port.name == first else -0.3
    values.update({"E.w": 0.4, "E.w_dot": 2.0, "E.u_fault": 1.0})
    if d.mechanics is not None and kind.pins == 2:
        # a mechanical bridge is the compliant partial: its through variable acts on the flanges
        values[f"E.{d.speed_rel}"] = 1.1
        values[f"E.{d.through}"] = solve_for(eqs, f"E.{d.through}", values, tables)
    assert solve_for(eqs, f"E.{first}.{d.through}", values, tables) == 0.0


def test_short_to_ground_full_intensity_is_the_scale_conductance():
    _, eqs = residuals("faults.electrical.ShortToGround")
    values, _ = values_for("faults.electrical.ShortToGround", intensity=1.0, scale=250.0)
    values["E.p.v"] = 2.0
    assert solve_for(eqs, "E.p.i", values) == pytest.approx(500.0)


def test_leakage_flows_to_the_tank_pressure():
    _, eqs = residuals("faults.hydraulic.Leakage")
    values, _ = values_for("faults.hydraulic.Leakage", intensity=0.5, scale=2e-11, p_tank=1e5)
    values["E.port.p"] = 1.01e7
    assert solve_for(eqs, "E.port.q", values) == pytest.approx(0.5 * 2e-11 * 1e7)


@pytest.mark.parametrize("type_name,a_port,b_port,across,through", [
    ("faults.electrical.LooseContact", "p", "n", "v", "i"),
    ("faults.hydraulic.Obstruction", "port_a", "port_b", "p", "q"),
    ("faults.thermal.ContactLoss", "port_a", "port_b", "T", "Q_flow"),
])
def test_two_pin_contacts_follow_their_resistance_law(type_name, a_port, b_port, across, through):
    _, eqs = residuals(type_name)
    for a in (0.0, 0.5, 1.0):
        values, _ = values_for(type_name, intensity=a, scale=4.0, R_closed=1e-3, G_open=1e-9)
        values[f"E.{a_port}.{across}"], values[f"E.{b_port}.{across}"] = 5.0, 3.0
        flow = solve_for(eqs, f"E.{a_port}.{through}", values)
        conductance = (1 - a) / (1e-3 + 4.0 * a) + a * 1e-9
        assert flow == pytest.approx(2.0 * conductance, rel=1e-12)
    assert flow == pytest.approx(2.0 * 1e-9, rel=1e-12)  # fully open: only the open-circuit conductance


def test_open_contact_leaves_only_its_open_circuit_conductance():
    _, eqs = residuals("faults.electrical.OpenContact")
    values, _ = values_for("faults.electrical.OpenContact", active=1.0, G_open=1e-9)
    values["E.p.v"], values["E.n.v"] = 12.0, 0.0
    assert solve_for(eqs, "E.p.i", values) == pytest.approx(12.0 * 1e-9, rel=1e-2)  # the helper solves to an absolute tolerance
    values["E.active"] = 0.0
    assert solve_for(eqs, "E.p.i", values) == pytest.approx(12.0 / 1e-6)


@pytest.mark.parametrize("domain,rel,vrel,thr", [("translational", "s_rel", "v_rel", "f"),
                                                 ("rotational", "phi_rel", "w_rel", "tau")])
def test_breakage_and_loose_coupling(domain, rel, vrel, thr):
    for name, params, factor in (("Breakage", {"active": 0.0}, 1.0),
                                 ("LooseCoupling", {"intensity": 1.0, "scale": 0.02}, 0.02),
                                 ("LooseCoupling", {"intensity": 0.0, "scale": 0.02}, 1.0),
                                 # the compliance grows linearly: 1 + a*(1/scale - 1) times the intact one
                                 ("LooseCoupling", {"intensity": 0.5, "scale": 0.02}, 1 / 25.5)):
        _, eqs = residuals(f"faults.{domain}.{name}")
        values, _ = values_for(f"faults.{domain}.{name}", c_reg=1e5, d_reg=10.0, **params)
        values.update({f"E.{rel}": 1e-3, f"E.{vrel}": 0.2})
        assert solve_for(eqs, f"E.{thr}", values) == pytest.approx(factor * (1e5 * 1e-3 + 10.0 * 0.2), rel=1e-12)
    # broken: only the drag d_open*v_rel is left
    _, eqs = residuals(f"faults.{domain}.Breakage")
    values, _ = values_for(f"faults.{domain}.Breakage", c_reg=1e5, d_reg=10.0, d_open=0.5, active=1.0)
    values.update({f"E.{rel}": 1e-3, f"E.{vrel}": 0.2})
    assert solve_for(eqs, f"E.{thr}", values) == pytest.approx(0.5 * 0.2, rel=1e-12)


def test_backlash_transmits_nothing_inside_the_play_and_a_spring_force_outside():
    _, eqs = residuals("faults.translational.Backlash")
    values, _ = values_for("faults.translational.Backlash", intensity=1.0, scale=2e-3, c_reg=1e6, d_reg=0.0)
    law = eqs[-1]
    for s_rel, expected in ((0.5e-3, 0.0), (-0.9e-3, 0.0), (1.5e-3, 1e6 * 0.5e-3), (-3e-3, -1e6 * 2e-3)):
        values.update({"E.s_rel": s_rel, "E.v_rel": 0.0, "latch": abs(s_rel) < 1e-3})
        assert solve_for([law], "E.f", values) == pytest.approx(expected, abs=1e-9)
    values["E.intensity"] = 0.0  # no play: the intact spring
    values.update({"E.s_rel": 1e-4, "E.v_rel": 0.0, "latch": False})
    assert solve_for([law], "E.f", values) == pytest.approx(100.0)


def test_the_play_opens_where_the_contact_would_pull_and_never_at_intensity_0():
    """The play is a latch (open = true): a contact at an end stays closed while it pushes, even a
    hair inside the end (a deflection below the solver's tolerance), opens where it would pull,
    and closes where the flanges reach an end moving outwards; at intensity 0 it never opens."""
    _, eqs = residuals("faults.translational.Backlash")
    values, _ = values_for("faults.translational.Backlash", intensity=1.0, scale=2e-3, c_reg=1e6, d_reg=1.0)
    law = eqs[-1]
    d_contact = values["E.d_contact"]
    # at the positive end, 1e-9 m inside it, closing at 1 mm/s: the contact pushes, it stays closed
    values.update({"E.s_rel": 1e-3 - 1e-9, "E.v_rel": 1e-3, "latch": False})
    assert latch_conditions(law, values) == (False, False)
    assert solve_for([law], "E.f", values) == pytest.approx(1e6 * -1e-9 + d_contact * 1e-3)
    values["E.v_rel"] = -1e-3  # the same place opening: the damped contact would pull, the play opens
    assert latch_conditions(law, values)[0]
    values.update({"E.s_rel": -1e-3 - 1e-6, "E.v_rel": -1e-3, "latch": True})  # reaching the other end outwards
    assert latch_conditions(law, values)[1]
    values["E.v_rel"] = 1e-3  # past it but moving back in: no contact
    assert not latch_conditions(law, values)[1]
    values.update({"E.intensity": 0.0, "E.s_rel": 1e-9, "E.v_rel": -1.0, "latch": False})  # pulling, no play
    assert latch_conditions(law, values) == (False, False)
    assert solve_for([law], "E.f", values) == pytest.approx(1e6 * 1e-9 - d_contact)


def test_sticking_holds_a_load_below_its_friction_at_rest():
    """At rest (v = 0) the Dahl state does not move, and the friction force*w balances any load
    below scale*intensity: the flange stays stopped."""
    _, eqs = residuals("faults.translational.Sticking")
    values, _ = values_for("faults.translational.Sticking", intensity=0.8, scale=1000.0)
    values[("E.flange.s", 1)] = 0.0
    assert solve_for(eqs[:1], "E.w_dot", {**values, "E.w": 0.6}) == 0.0
    assert solve_for(eqs[2:], "E.flange.f", {**values, "E.w": 0.6, "E.w_dot": 0.0}) == pytest.approx(480.0)
    # sliding saturates w at sign(v): dw/dt vanishes at w = 1 for v > 0 and pulls w up below it
    values[("E.flange.s", 1)] = 0.3
    assert solve_for(eqs[:1], "E.w_dot", {**values, "E.w": 1.0}) == 0.0
    assert solve_for(eqs[:1], "E.w_dot", {**values, "E.w": 0.2}) > 0.0


def test_bridges_at_full_intensity_conduct_scale_times_the_difference():
    _, eqs = residuals("faults.hydraulic.Crossflow")
    values, _ = values_for("faults.hydraulic.Crossflow", intensity=1.0, scale=3e-10)
    values["E.port_a.p"], values["E.port_b.p"] = 2e6, 5e5
    assert solve_for(eqs, "E.port_a.q", values) == pytest.approx(3e-10 * 1.5e6)
    _, eqs = residuals("faults.rotational.Coupling")
    values, _ = values_for("faults.rotational.Coupling", intensity=1.0, scale=50.0)
    # flange_a turning 0.4 rad/s faster than flange_b (w_rel = der(flange_b.phi - flange_a.phi))
    values["E.w_rel"] = -0.4
    values["E.tau"] = solve_for(eqs, "E.tau", values)
    assert values["E.tau"] == pytest.approx(-20.0)  # the torque on flange_b drags it forward
    assert solve_for(eqs, "E.flange_a.tau", values) == pytest.approx(20.0)


@pytest.mark.parametrize("type_name,params,u,expected", [
    ("faults.signal.GainError", {"intensity": 1.0, "scale": 0.1}, 2.0, 2.2),
    ("faults.signal.GainError", {"intensity": 0.5, "scale": 0.1}, 2.0, 2.1),
    ("faults.signal.Offset", {"intensity": 1.0, "scale": 0.3}, 2.0, 2.3),
    ("faults.signal.StuckAt", {"active": 1.0, "y_stuck": -4.0}, 2.0, -4.0),
    ("faults.signal.StuckAt", {"active": 0.0, "y_stuck": -4.0}, 2.0, 2.0),
    ("faults.signal.Quantisation", {"intensity": 1.0, "scale": 0.25}, 1.13, 1.25),
    ("faults.signal.Quantisation", {"intensity": 1.0, "scale": 0.25}, -0.37, -0.25),
    ("faults.signal.Quantisation", {"intensity": 0.0, "scale": 0.25}, 1.13, 1.13),
])
def test_accuracy_loss_biases_the_signal_by_exactly_the_declared_amount(type_name, params, u, expected):
    _, eqs = residuals(type_name)
    values, _ = values_for(type_name, **params)
    values["E.u"] = u
    assert solve_for(eqs, "E.y", values) == pytest.approx(expected, rel=1e-12)


@pytest.mark.parametrize("kind", catalogue.kinds(domain="signal"), ids=lambda k: k.kind)
def test_signal_faults_are_the_identity_at_zero(kind):
    t, eqs = residuals(kind.element)
    values, tables = values_for(kind.element, **{kind.value_field: 0.0})
    values.update({"E.u": 0.77, "E.x": 0.1, ("E.x", 1): 0.0})
    tables["E.noise"] = [[0.0, 1.0], [1.0, -2.0]]
    assert solve_for([e for e in eqs if ex.sym("E.y") in ex.free_symbols(e)], "E.y", values, tables) == 0.77


def test_noise_reads_its_table():
    _, eqs = residuals("faults.signal.Noise")
    values, _ = values_for("faults.signal.Noise", intensity=1.0, scale=0.5)
    values["E.u"] = 1.0
    assert solve_for(eqs, "E.y", values, {"E.noise": [[0.0, 0.0], [1.0, 2.0]]}) == pytest.approx(1.5)


def test_every_kind_has_a_registered_element_or_is_a_component_fault():
    reg = registry()
    for k in catalogue.kinds():
        assert (k.element in reg) if k.fault_class != "component" else k.element is None
        assert k.scale_default > 0 and k.scale_doc


def test_every_kind_is_documented_in_docs_faults_md():
    from pathlib import Path

    text = (Path(__file__).parent.parent / "docs" / "faults.md").read_text()
    for k in catalogue.kinds():
        assert f"| {k.fault_class} | {k.domain} | `{k.kind}` |" in text, k
