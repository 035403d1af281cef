"""Batched runs of models whose relations switch (diodes, friction) equal their single
runs: the batch integrates them itself (no fallback to the single run) with the same event
iteration, the same events in the same order, and signals within the solver tolerance."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from sra_aug.netlist.io import load
from sra_aug.netlist.resolve import resolve
from sra_aug.rules.pipeline import augment
from sra_aug.rules.selection import Selection
from sra_aug.scenario import run, simulate_scenarios
from sra_aug.sim.batch import simulate_batch
from sra_aug.sim.compile import compile_model

ROOT = Path(__file__).resolve().parents[1]


def _same(batch, single, names, factor=50.0):
    """Batched and single run: both ok, the batch's own, the same event messages at the same
    times (to 1e-6 s), signals within 50x the local tolerance of the largest value."""
    assert batch.ok and single.ok and batch.stats["batched"] == 1.0
    assert [m for _, m in batch.events] == [m for _, m in single.events]
    assert np.allclose([t for t, _ in batch.events], [t for t, _ in single.events], rtol=0, atol=1e-6)
    grid = np.linspace(single.time[0], single.time[-1], 401)
    for n in names:
        a, b = np.interp(grid, batch.time, batch[n]), np.interp(grid, single.time, single[n])
        assert np.max(np.abs(a - b)) <= factor * (1e-6 * np.max(np.abs(b)) + 1e-8), n


def test_diode_rectifier_batched_equals_single_runs():
    cm = compile_model(resolve(load(ROOT / "tests" / "data" / "sim" / "halfwave_rectifier.yaml")))
    cases = [{"RL.R": r, "V.V": v} for r, v in ((1000.0, 10.0), (200.0, 12.0))]
    for case, res in zip(cases, simulate_batch(cm, cases, mode="batched")):
        single = cm.simulate(case)
        assert len(single.events) >= 2  # the diode turns on and off again within the period
        _same(res, single, ["C.v", "D.i"])


@pytest.fixture(scope="module")
def drivetrain():
    return load(ROOT / "examples" / "models" / "drivetrain_brake.yaml")


def test_friction_through_a_loose_coupling_batched_equals_single_runs(drivetrain):
    # the massless brake flange behind a compliant coupling: the event iteration at the brake step
    # cycles under simultaneous switching and settles one relation at a time, in the batch too
    net = augment(drivetrain, Selection(classes=("connector",), kinds=("loose_coupling",))).netlist
    name = next(f.name for f in net.faults if f.target == "hub.flange_b")
    overrides = [{f"{name}.intensity": 1.0, f"{name}.scale": s} for s in (1e-2, 3e-2)]
    for ov, res in zip(overrides, simulate_scenarios(net, overrides, mode="batched", t_end=1.3)):
        _same(res, run(net, ov, t_end=1.3), ["vehicle.v", "brake.tau"])


def test_backlash_scenarios_run_one_by_one_as_their_single_runs(drivetrain):
    """The play of a backlash is a latch (docs/faults.md): a batch of its scenarios runs scenario
    by scenario on the single-run path, as exact friction does, to the single runs' results."""
    net = augment(drivetrain, Selection(classes=("connector",), kinds=("backlash",))).netlist
    name = next(f.name for f in net.faults if f.target == "hub.flange_b")
    overrides = [{f"{name}.intensity": i} for i in (0.3, 1.0)]
    for ov, res in zip(overrides, simulate_scenarios(net, overrides, mode="batched", t_end=1.5)):
        single = run(net, ov, t_end=1.5)
        assert single.events  # contact opens or closes
        assert res.ok and "batched" not in res.stats
        assert [m for _, m in res.events] == [m for _, m in single.events]
        for n in ("vehicle.v", "brake.tau"):
            np.testing.assert_array_equal(res[n], single[n])