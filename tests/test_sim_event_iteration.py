"""Event iteration at a massless flange between a compliant connection and a regularised brake.

The drivetrain example with a loose coupling inserted at the hub's brake side: the brake's flange
has no mass, so its speed is algebraic, solved in one nonlinear block with the brake torque. Two
failures this guards against: the tearing rebuilt the brake's creep-band relations over the solved
speed, so one condition had two modes that could disagree (Newton then diverged); and the
simultaneous mode update cycled between the brake's two sliding branches, each of whose solution
lies on the other.
"""

from __future__ import annotations

import numpy as np
import pytest

from sra_aug.library.faults.scenario import prepare
from sra_aug.netlist.io import load
from sra_aug.netlist.resolve import resolve
from sra_aug.rules.pipeline import augment
from sra_aug.rules.selection import Selection
from sra_aug.scenario import run
from sra_aug.sim.compile import compile_model

T_BRAKE = 0.4 * 0.1 * 2 * 28000.0  # N.m: mu * r_eff * nSurfaces * pedal force
DECEL = T_BRAKE / 0.3 / (1200.0 + 1.0 / 0.3**2)  # m/s2 at the vehicle, hub inertia included
V0 = 100 / 3.6


@pytest.fixture(scope="module")
def drivetrain():
    nominal = load("examples/models/drivetrain_brake.yaml")
    return augment(nominal, Selection(classes=("connector",), kinds=("loose_coupling",))).netlist


def _coupling_at_the_brake(netlist) -> str:
    return next(f.name for f in netlist.faults if f.target == "hub.flange_b")


def test_a_condition_keeps_one_mode_through_tearing(drivetrain):
    name = _coupling_at_the_brake(drivetrain)
    model, _ = prepare(drivetrain, {f"{name}.intensity": 1.0})
    relations = compile_model(resolve(model)).structure.relations
    creep = [r for r in relations if "brake.w_eps" in r]
    # the two edges of the creep band, each once, over the brake's relative speed itself
    assert len(creep) == 2 and all("der(brake.phi_rel)" in r for r in creep)


def test_the_brake_decelerates_through_a_loose_coupling(drivetrain):
    name = _coupling_at_the_brake(drivetrain)
    r = run(drivetrain, {f"{name}.intensity": 1.0})  # 1 % of the stiffness left: 1e4 N.m/rad
    t, v = r.time, r["vehicle.v"]
    assert np.interp(0.9, t, v) == pytest.approx(V0, rel=1e-9)  # nothing brakes before the pedal
    # the compliant shaft rocks, but on average the vehicle decelerates as with a rigid one
    a = (np.interp(1.5, t, v) - np.interp(3.5, t, v)) / 2.0
    assert a == pytest.approx(DECEL, rel=0.05)
    assert np.max(np.abs(r["brake.tau"])) <= T_BRAKE * (1 + 1e-9)


def test_a_crossing_located_past_the_creep_band_settles(drivetrain):
    # a very soft coupling: the brake holds while the vehicle winds it up; the crossing into
    # backward sliding is located a hair past its threshold, where neither branch is consistent
    name = _coupling_at_the_brake(drivetrain)
    r = run(drivetrain, {f"{name}.intensity": 1.0, f"{name}.scale": 7.437e-6})
    assert r.status == "ok"
    assert np.max(np.abs(r["brake.tau"])) <= T_BRAKE * (1 + 1e-9)
