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
from sra_aug.sim.events import VIOLATION_TOLERANCE, EventIteration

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


class _Structure:
    """Stand-in for a compiled structure whose crossing functions depend on the modes and the
    parameters only: ``crossing(m, p)`` returns one value (or array over scenarios) per relation."""

    def __init__(self, crossing, ops):
        self.state_relations, self.rel_ops = list(range(len(ops))), list(ops)
        self.fns = {"crossings": lambda t, x, p, tb, m, g: crossing(m, p)}


def _single_modes(st, p) -> tuple[np.ndarray, bool]:
    """(settled modes, failed) of the single run's event iteration for parameters p."""
    from sra_aug.errors import SimulationError
    from sra_aug.sim import solve

    run = solve._Run.__new__(solve._Run)
    run.st, run.p, run.tb, run.g = st, np.asarray(p, dtype=float), {}, []
    run.m = np.zeros(len(st.rel_ops), dtype=bool)
    run.iteration = EventIteration(st.state_relations, st.rel_ops)
    run._cross_key = None
    run.fast = {"crossings": lambda t, x, m, g: np.array(st.fns["crossings"](t, x, run.p, {}, m, g), dtype=float)}
    try:
        run.settle_modes(0.0, np.zeros(0))
    except SimulationError:
        return run.m, True
    return run.m, False


def _batch_modes(st, P) -> tuple[np.ndarray, np.ndarray]:
    """(settled modes (relations, B), failed (B,)) of the batched integrator's event iteration."""
    from sra_aug.sim.batch import _Batch

    b = _Batch.__new__(_Batch)
    B = P.shape[1]
    b.st, b.P, b.tb, b.g, b.n, b.B, b._p_for, b._fixed = st, P, {}, [], 0, B, None, {}
    b.t, b.x = np.zeros(B), np.zeros((0, B))
    b.m = np.zeros((len(st.rel_ops), B), dtype=bool)
    b.failed = np.zeros(B, dtype=bool)
    b.iteration = EventIteration(st.state_relations, st.rel_ops)
    b.settle(np.arange(B))
    return b.m, b.failed


def _cycle(m, p):
    # relation 0 wants on unless 1 is on, relation 1 wants on unless 0 is on: switching both at once
    # alternates (off, off) <-> (on, on) forever; one at a time reaches (on, off); relation 2 wants
    # the sign of p[0] throughout, though its crossing value never moves
    return [np.where(m[1], -1.0, 1.0), np.where(m[0], -1.0, 1.0), p[0] + 0.0 * m[0]]


def test_a_back_and_forth_cycle_is_broken_by_switching_one_relation_at_a_time():
    st = _Structure(_cycle, [">"] * 3)
    m, failed = _single_modes(st, [1.0])
    assert not failed and m[2] and m[0] != m[1]
    g = _cycle(m, [1.0])
    assert all((gj > 0) == mj for gj, mj in zip(g, m))  # every relation on its mode's side


def test_the_batch_switches_one_relation_at_a_time_in_every_scenario():
    # the same cycle in four scenarios at once (relation 2 on or off by scenario): each must end on
    # a consistent branch; a batch that switched every relation in every round never settles
    st = _Structure(_cycle, [">"] * 3)
    P = np.array([[1.0, -1.0, 2.0, -0.5]])
    m, failed = _batch_modes(st, P)
    assert not failed.any()
    assert np.all(m[0] != m[1]) and np.array_equal(m[2], P[0] > 0)
    g = np.array([np.broadcast_to(v, (4,)) for v in _cycle(m, P)])
    assert np.array_equal(g > 0, m)


def test_batch_and_single_event_iterations_agree_on_random_mode_couplings():
    # g_j = c_j + sum_k W_jk m_k per scenario: the batch's settled modes (or failure) equal the single
    # run's for each scenario, cycles, the one-at-a-time rounds and the fallback included
    rng = np.random.default_rng(7)
    n, B = 4, 300
    W = rng.normal(size=(B, n, n))
    c = rng.normal(size=(B, n))
    P = np.concatenate([W.reshape(B, -1), c], axis=1).T  # (n*n + n, B)
    ops = [">", ">=", "latch", ">"]

    def crossing(m, p):
        w = np.asarray(p[: n * n]).reshape((n, n) + np.shape(p)[1:])
        mm = np.asarray(m, dtype=float)
        return list(np.asarray(p[n * n:]) + np.einsum("jk...,k...->j...", w, mm))

    st = _Structure(crossing, ops)
    mb, fb = _batch_modes(st, P)
    outcomes = set()
    for b in range(B):
        ms, fs = _single_modes(st, P[:, b])
        assert fs == fb[b] and np.array_equal(ms, mb[:, b]), b
        outcomes.add(fs)
    assert outcomes == {True, False}  # both kinds of case occur among them


def test_a_relation_whose_crossing_value_did_not_move_keeps_its_mode():
    # a brake force resting at exactly 0 while another relation fires: re-deciding it from its value
    # would flip a '>' relation that the integration tracked as true
    it = EventIteration([0, 1], [">", ">"])
    m = np.array([[True, True], [False, False]])  # relation 1 just fired in both scenarios
    g = np.array([[0.0, 0.0], [1.0, 1.0]])
    failed = it.settle(m, lambda cols: g[:, cols], skip=np.array([[False] * 2, [True] * 2]),
                       before=np.array([[0.0, np.nan], [-1.0, -1.0]]))
    assert not failed.any()
    assert m[0].tolist() == [True, False]  # kept where before is known; re-decided where it is not


def test_a_cycle_ends_on_the_least_violating_modes_only_when_the_violation_is_a_rounding():
    # relation 0 follows relation 1, relation 1 opposes relation 0: no modes are consistent, and
    # one switch at a time cycles through all four; where relation 1 is wrong it is wrong by p[0]
    def crossing(m, p):
        return [np.where(m[1], 1.0, -1.0), np.where(m[0], -1.0, 1.0) * p[0]]

    st = _Structure(crossing, [">", ">"])
    for eps, ok in ((1e-9, True), (1e-3, False)):
        m, failed = _single_modes(st, [eps])
        mb, fb = _batch_modes(st, np.array([[eps]]))
        assert failed == (not ok) and fb[0] == (not ok) and np.array_equal(m, mb[:, 0])
        if ok:  # relation 0 consistent, relation 1 a rounding past its threshold
            assert m[0] == m[1]
