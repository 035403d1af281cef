"""Moving supports (MSL useSupport = true) of sources and friction elements, against hand values:
the element's motion is relative to its support and the support takes the reaction."""

from __future__ import annotations

import numpy as np
import pytest

from sra_aug.netlist.io import loads
from sra_aug.scenario import run


def _run(components: str, connections: str, t_end: float = 1.0):
    text = (f"sra: 1\nmodel: supports\ncomponents:\n{components}connections:\n{connections}"
            f"experiment: {{t_end: {t_end}, interval: 0.01}}\n")
    return run(loads(text, "yaml", "supports.yaml"), {})


def _at(r, name: str, t: float) -> float:
    return float(np.interp(t, r.time, r[name]))


def test_torque_between_two_free_inertias_turns_them_apart():
    # 1 N.m on J1 = 1 and its reaction on J2 = 2: w1 = t, w2 = -t/2, no net angular momentum
    r = _run("  - {name: k, type: signal.Constant, params: {k: 1}}\n"
             "  - {name: t, type: rotational.Torque, params: {useSupport: true}}\n"
             "  - {name: j1, type: rotational.Inertia, params: {J: 1}, init: {phi: 0, w: 0}}\n"
             "  - {name: j2, type: rotational.Inertia, params: {J: 2}, init: {phi: 0, w: 0}}\n",
             "  - [k.y, t.u]\n  - [t.flange, j1.flange_a]\n  - [t.support, j2.flange_a]\n")
    assert r["j1.w"][-1] == pytest.approx(1.0, rel=1e-9)
    assert r["j2.w"][-1] == pytest.approx(-0.5, rel=1e-9)
    assert np.allclose(r["j1.w"] + 2.0 * r["j2.w"], 0.0, atol=1e-9)
    assert r["t.phi_support"][-1] == pytest.approx(-0.25, rel=1e-6)  # an integrated angle: solver tolerance


def test_acceleration_relative_to_a_support_moving_at_constant_speed():
    # the support turns at 2 rad/s (an exact speed source); relative acceleration 1 rad/s2 from
    # rest: the load's w = 2 + t, its angle 2t + t^2/2; the support takes the reaction J*a = 1 N.m
    r = _run("  - {name: w2, type: signal.Constant, params: {k: 2}}\n"
             "  - {name: one, type: signal.Constant, params: {k: 1}}\n"
             "  - {name: carrier, type: rotational.Speed, params: {exact: true}, init: {phi: 0}}\n"
             "  - {name: acc, type: rotational.Accelerate, params: {useSupport: true}, init: {phi: 0, w: 0}}\n"
             "  - {name: load, type: rotational.Inertia, params: {J: 1}}\n",
             "  - [w2.y, carrier.w_ref]\n  - [one.y, acc.a_ref]\n  - [carrier.flange, acc.support]\n"
             "  - [acc.flange, load.flange_a]\n")
    assert _at(r, "load.w", 1.0) == pytest.approx(3.0, rel=1e-9)
    assert _at(r, "load.phi", 1.0) == pytest.approx(2.5, rel=1e-6)
    assert _at(r, "acc.phi", 1.0) == pytest.approx(0.5, rel=1e-6)  # relative to the support
    assert np.allclose(r["acc.support.tau"], 1.0, atol=1e-9)


def test_move_offsets_a_mass_from_its_moving_support():
    # MSL Move with u = (0.5 m, 0, 0) on a support moved at 1 m/s: the mass is at 0.5 + t
    r = _run("  - {name: u1, type: signal.Constant, params: {k: 0.5}}\n"
             "  - {name: u2, type: signal.Constant, params: {k: 0}}\n"
             "  - {name: u3, type: signal.Constant, params: {k: 0}}\n"
             "  - {name: v1, type: signal.Constant, params: {k: 1}}\n"
             "  - {name: belt, type: translational.Speed, params: {exact: true}, init: {s: 0}}\n"
             "  - {name: move, type: translational.Move, params: {useSupport: true}}\n"
             "  - {name: m, type: translational.Mass, params: {m: 3}}\n",
             "  - [u1.y, move.u1]\n  - [u2.y, move.u2]\n  - [u3.y, move.u3]\n  - [v1.y, belt.v_ref]\n"
             "  - [belt.flange, move.support]\n  - [move.flange, m.flange_a]\n")
    assert np.allclose(r["m.s"], 0.5 + r.time, atol=1e-6)
    assert np.allclose(r["move.s"], 0.5, atol=1e-12)
    assert np.allclose(r["move.support.f"], 0.0, atol=1e-9)  # no acceleration, no force


@pytest.mark.parametrize("kind,element,table,pos,speed", [
    ("translational", "SupportFriction", "f_pos", "s", "v"),
    ("rotational", "BearingFriction", "tau_pos", "phi", "w"),
])
def test_friction_on_a_moving_support_drags_the_body_until_it_sticks(kind, element, table, pos, speed):
    # the housing moves at 1 (m/s or rad/s); the body (mass or inertia 1) starts at rest, slides
    # backward relative to the housing and is pulled forward by the sliding force 2: speed 2t
    # until it reaches the housing's at t = 0.5, then it sticks and rides along (position t^2,
    # then 0.25 + (t - 0.5))
    body = "translational.Mass, params: {m: 1}" if kind == "translational" else "rotational.Inertia, params: {J: 1}"
    ref = f"{speed}_ref"
    r = _run("  - {name: one, type: signal.Constant, params: {k: 1}}\n"
             f"  - {{name: housing, type: {kind}.Speed, params: {{exact: true}}, init: {{{pos}: 0}}}}\n"
             f"  - {{name: fr, type: {kind}.{element}, params: {{useSupport: true, {table}: [[0, 2]]}}}}\n"
             f"  - {{name: body, type: {body}, init: {{{pos}: 0, {speed}: 0}}}}\n",
             f"  - [one.y, housing.{ref}]\n  - [housing.flange, fr.support]\n  - [fr.flange_a, body.flange_a]\n")
    assert _at(r, f"body.{speed}", 0.25) == pytest.approx(0.5, rel=1e-6)
    assert _at(r, f"fr.{speed}", 0.25) == pytest.approx(-0.5, rel=1e-6)  # relative to the housing
    assert _at(r, f"body.{pos}", 1.0) == pytest.approx(0.75, rel=1e-6)
    assert _at(r, f"body.{speed}", 1.0) == pytest.approx(1.0, rel=1e-9)
    assert r["fr.locked"][-1] == 1.0 and r["fr.mode"][-1] == 0.0
    assert _at(r, "fr.mode", 0.25) == -1.0  # sliding backward relative to the housing


def test_modelica_torque_with_a_moving_support_imports(tmp_path):
    rot = "Modelica.Mechanics.Rotational"
    source = tmp_path / "M.mo"
    source.write_text(
        f"model M\n  {rot}.Sources.Torque t(useSupport=true);\n  {rot}.Components.Inertia j(J=1, phi(start=0, "
        f"fixed=true), w(start=0, fixed=true));\n  {rot}.Components.Inertia h(J=4, phi(start=0, fixed=true), "
        "w(start=0, fixed=true));\n  Modelica.Blocks.Sources.Constant k(k=2);\nequation\n  connect(k.y, t.tau);\n"
        "  connect(t.flange, j.flange_a);\n  connect(t.support, h.flange_a);\n  annotation(experiment(StopTime=1));\n"
        "end M;\n")
    from sra_aug.netlist.io import load

    r = run(load(source), {})
    assert r["j.w"][-1] == pytest.approx(2.0, rel=1e-9)
    assert r["h.w"][-1] == pytest.approx(-0.5, rel=1e-9)
