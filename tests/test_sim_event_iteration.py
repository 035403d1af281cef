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

from sra_aug.netlist.io import load
from sra_aug.rules.pipeline import augment
from sra_aug.rules.selection import Selection
from sra_aug.scenario import run
from sra_aug.scenario.prepare import prepare
from sra_aug.sim.compile import compile_model
from sra_aug.sim.solve import VIOLATION_TOLERANCE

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
    relations = compile_model(model).structure.relations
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
    # the modes taken may leave the creep band a rounding past its edge (VIOLATION_TOLERANCE)
    assert np.max(np.abs(r["brake.tau"])) <= T_BRAKE * (1 + VIOLATION_TOLERANCE)


class _Relations:
    """Stand-in for a run: crossing functions that depend on the modes only."""

    def __init__(self, crossing, n):
        from sra_aug.sim import solve

        self.run = solve._Run.__new__(solve._Run)
        self.run.st = type("St", (), {"state_relations": list(range(n)), "rel_ops": [">"] * n})()
        self.run.m = np.zeros(n, dtype=bool)
        self.run.crossing_values = lambda t, x: np.array(crossing(self.run.m), dtype=float)


def test_a_back_and_forth_cycle_is_broken_by_switching_one_relation_at_a_time():
    # relation 0 wants on unless 1 is on, relation 1 wants on unless 0 is on: switching both at once
    # alternates (off, off) <-> (on, on) forever; one at a time reaches (on, off); relation 2 wants
    # on throughout and must end on too, though its crossing value never moves
    stand_in = _Relations(lambda m: [(-1.0 if m[1] else 1.0), (-1.0 if m[0] else 1.0), 1.0], 3)
    stand_in.run.settle_modes(0.0, np.zeros(0))
    m = stand_in.run.m
    assert m[2] and m[0] != m[1]
    g = stand_in.run.crossing_values(0.0, None)
    assert all((gj > 0) == mj for gj, mj in zip(g, m))  # every relation on its mode's side
