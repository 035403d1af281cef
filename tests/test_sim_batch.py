"""Batched simulation (sra_aug/sim/batch.py): every scenario of a batch equals its single run
within the solver tolerance, and closed forms where the physics has one."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from sra_aug.netlist.io import load
from sra_aug.netlist.resolve import resolve
from sra_aug.scenario import simulate_scenarios
from sra_aug.sim.batch import simulate_batch
from sra_aug.sim.compile import compile_model

EXAMPLES = Path(__file__).resolve().parents[1] / "examples" / "models"
RTOL, ATOL = 1e-6, 1e-8


def _close(batch, single, names, rtol=RTOL, atol=ATOL, factor=50.0):
    """Batch and single run agree on the output grid to a small multiple of the (local, per
    step) tolerance: both solvers' global errors against the closed forms below are of that size."""
    assert batch.ok and single.ok
    grid = np.linspace(batch.time[0], batch.time[-1], 501)
    for n in names:
        a, b = np.interp(grid, batch.time, batch[n]), np.interp(grid, single.time, single[n])
        bound = factor * (rtol * np.max(np.abs(b)) + atol)
        assert np.max(np.abs(a - b)) <= bound, (n, np.max(np.abs(a - b)), bound)


def _drivetrain():
    from sra_aug.rules.pipeline import augment
    from sra_aug.rules.selection import Selection

    sel = Selection(domains=("rotational",), classes=("component",), kinds=("pad_friction_loss",), include=("brake",))
    aug = augment(load(EXAMPLES / "drivetrain_brake.yaml"), sel)
    (fault,) = [f.name for f in aug.netlist.faults]
    return aug.netlist, fault


def test_rc_steps_at_different_times_match_the_closed_form_and_single_runs():
    """RC low-pass, step of V at t_s per scenario: v_C = V (1 - exp(-(t - t_s)/RC)) after t_s."""
    cm = compile_model(resolve(load(EXAMPLES / "rc_lowpass.yaml")))
    cases = [{"V1.t_start": ts, "V1.V": v, "R1.R": r} for ts, v, r in
             [(0.1, 10.0, 1e3), (0.35, 5.0, 2e3), (0.02, -3.0, 500.0), (0.8, 1.0, 1e3), (0.5, 10.0, 4e2)]]
    results = simulate_batch(cm, cases)
    for case, res in zip(cases, results):
        ts, v, tau = case["V1.t_start"], case["V1.V"], case["R1.R"] * 100e-6
        t = res.time
        exact = np.where(t >= ts, v * (1.0 - np.exp(-np.clip(t - ts, 0.0, None) / tau)), 0.0)
        after = t > ts + 1e-9
        assert np.max(np.abs(res["C1.v"][after] - exact[after])) < 1e-4 * abs(v)
        assert [e[0] for e in res.events] == pytest.approx([ts], abs=1e-12)
        _close(res, cm.simulate(case), ["C1.v", "R1.i"])


def test_drivetrain_brake_locks_at_the_closed_form_time_in_every_scenario():
    """Constant deceleration a = tau_brake / r / (m + J/r^2) from the pedal step t_p; the hub
    leaves the slip regime when its speed reaches w_eps: t = t_p + (v0 - r w_eps)/a."""
    netlist, fault = _drivetrain()
    from sra_aug.scenario import compiled_scenario

    cm, base = compiled_scenario(netlist, {f"{fault}.intensity": 0.3})
    cases = []
    for k, (i, tp) in enumerate([(0.05, 1.0), (0.3, 0.5), (0.6, 1.7), (0.9, 0.2), (0.45, 2.5), (1.0, 1.0)]):
        cases.append({**base, "brake.pad_friction_loss_intensity": i, "pedal.start_time": tp})
    results = simulate_batch(cm, cases)
    v0, r, m, J, w_eps = 100 / 3.6, 0.3, 1200.0, 1.0, 1e-3
    scale = cm.values["brake.pad_friction_loss_scale"]
    for case, res in zip(cases, results):
        i, tp = case["brake.pad_friction_loss_intensity"], case["pedal.start_time"]
        a = 0.4 * (1 - scale * i) * 0.1 * 2 * 28e3 / r / (m + J / r**2)
        t_lock = tp + (v0 - r * w_eps) / a
        single = cm.simulate(case)
        assert [e[0] for e in res.events] == pytest.approx([e[0] for e in single.events], abs=1e-7)
        if t_lock < 8.0:
            assert res.events[-1][0] == pytest.approx(t_lock, rel=1e-7)
            assert "became False" in res.events[-1][1]
        else:
            assert len(res.events) == 1
        _close(res, single, ["vehicle.v", "brake.tau"])


def _oscillator(d_values, c=100.0):
    from sra_aug.library import registry
    from sra_aug.netlist.resolved import ResolvedComponent, ResolvedExperiment, ResolvedModel

    reg = registry()
    cs = [ResolvedComponent("fixed", reg["translational.Fixed"], {}, {}, {}),
          ResolvedComponent("S", reg["translational.Spring"], {"c": c}, {}, {}),
          ResolvedComponent("D", reg["translational.Damper"], {"d": 0.5}, {}, {}),
          ResolvedComponent("M", reg["translational.Mass"], {"m": 1.0}, {}, {"s": 0.1})]
    nodes = [[("fixed", "flange"), ("S", "flange_a"), ("D", "flange_a")],
             [("S", "flange_b"), ("D", "flange_b"), ("M", "flange_a")]]
    model = ResolvedModel("osc", {x.name: x for x in cs}, nodes, ["M.s"],
                          ResolvedExperiment(t_end=1.0, rtol=RTOL, atol=ATOL, solver="BDF"))
    return compile_model(model), [{"D.d": d} for d in d_values]


def test_a_failing_scenario_does_not_spoil_the_others():
    """m s'' + d s' + c s = 0, s(0) = s0: the damped closed form. A massless body (m = 0) has no
    finite derivative: that scenario fails alone, as its single run does."""
    from sra_aug.errors import SimulationError

    cm, cases = _oscillator([0.5, 2.0, 1.0, 8.0])
    cases[2]["M.m"] = 0.0
    results = simulate_batch(cm, cases)
    assert [r.status for r in results] == ["ok", "ok", "failed", "ok"]
    assert results[2].message
    with pytest.raises((SimulationError, ValueError)), np.errstate(all="ignore"):
        cm.simulate(cases[2])
    for case, res in zip(cases, results):
        if case.get("M.m") == 0.0:
            continue
        d, c, m, s0 = case["D.d"], 100.0, 1.0, 0.1
        zeta_w = d / (2 * m)
        wd = np.sqrt(c / m - zeta_w**2)
        t = res.time
        exact = s0 * np.exp(-zeta_w * t) * (np.cos(wd * t) + zeta_w / wd * np.sin(wd * t))
        assert np.max(np.abs(res["M.s"] - exact)) < 2e-5 * s0
        _close(res, cm.simulate(case), ["M.s"])


def test_scenarios_are_grouped_by_structure_and_equal_single_runs():
    """Intensity 0 elides the fault (another structure) and intensity > 0 does not: one call,
    both kinds, every result equal to sra_aug.scenario.run of that scenario."""
    from sra_aug.scenario import run

    netlist, fault = _drivetrain()
    overrides = [{f"{fault}.intensity": i} for i in (0.0, 0.2, 0.0, 0.7, 1.0)]
    results = simulate_scenarios(netlist, overrides, mode="batched")
    for ov, res in zip(overrides, results):
        single = run(netlist, ov)
        assert res.stats["batched"] == 1.0
        _close(res, single, ["vehicle.v", "brake.tau", "pedal.y"])
    assert results[0]["vehicle.v"][-1] == pytest.approx(results[2]["vehicle.v"][-1], abs=1e-12)


def test_unknown_output_is_an_input_error():
    from sra_aug.errors import InputError

    cm, cases = _oscillator([0.5])
    with pytest.raises(InputError, match="unknown variable 'M.x'"):
        simulate_batch(cm, cases, outputs=["M.x"])


def test_a_batched_sweep_gives_the_checks_of_the_unbatched_one(tmp_path):
    """run_sweep with NetlistModel(batch=True) (chunks simulated as batches) against the plain
    loop: the same requirement outcomes for every scenario, margins equal within tolerance."""
    from sra_aug.sweep.evaluate import NetlistModel
    from sra_aug.sweep.execute import run_sweep
    from sra_aug.sweep.plan import Axis, make_plan
    from sra_aug.sweep.runner_local import LocalRunner

    netlist, fault = _drivetrain()
    plan = make_plan([Axis(fault, "intensity", tuple(k / 15 for k in range(16)))], "one-at-a-time")
    tables = {}
    for batch in (False, True):
        with LocalRunner(1, chunk_size=8) as runner:
            out = run_sweep(NetlistModel(netlist, batch=batch), plan, tmp_path / f"{batch}.csv", runner)
        tables[batch] = {r.scenario: r for r in out.rows}
    assert tables[True].keys() == tables[False].keys()
    flips = 0
    for sid, row in tables[False].items():
        other = tables[True][sid]
        assert other.status == row.status == "ok"
        assert other.checks == row.checks
        flips += row.checks[0][1] == 0
        for (_, a), (_, b) in zip(row.margins, other.margins):
            assert (a is None) == (b is None) and (a is None or abs(a - b) <= 1e-4 * (1 + abs(a)))
    assert 0 < flips < len(tables[False])  # the plan crosses the requirement's threshold


def test_cli_sweep_batch_gives_the_unbatched_table_checks(tmp_path):
    from typer.testing import CliRunner

    from sra_aug.cli import app
    from sra_aug.netlist.io import save
    from sra_aug.sweep.table import read_table

    netlist, fault = _drivetrain()
    path = tmp_path / "aug.yaml"
    save(netlist, path)
    runner = CliRunner()
    tables = {}
    for extra in ([], ["--batch", "8"]):
        out = tmp_path / f"s{len(extra)}.csv"
        res = runner.invoke(app, ["sweep", str(path), "--fault", f"{fault}=0:1:0.1", "-j", "1", "-q", "--json",
                                  "-o", str(out), *extra])
        assert res.exit_code == 0, res.output
        json.loads(res.stdout)
        tables[len(extra)] = {r.scenario: r.checks for r in read_table(out).rows}
    assert tables[0] == tables[2] and len(tables[0]) == 11
    bad = runner.invoke(app, ["sweep", str(path), "--fault", f"{fault}=0:1:0.5", "--batch", "-1", "-o",
                              str(tmp_path / "bad.csv")])
    assert bad.exit_code == 2 and "--batch" in bad.stderr and not bad.stdout
    assert not (tmp_path / "bad.csv").exists()


def _closed_form(case, res):
    zeta_w = case["D.d"] / 2.0
    wd = np.sqrt(100.0 - zeta_w**2)
    t = res.time
    exact = 0.1 * np.exp(-zeta_w * t) * (np.cos(wd * t) + zeta_w / wd * np.sin(wd * t))
    assert np.max(np.abs(res["M.s"] - exact)) < 2e-5 * 0.1


def test_auto_mode_loops_for_few_scenarios_or_large_models(monkeypatch):
    """mode='auto': a group under BATCH_MIN_SCENARIOS (or a model over BATCH_MAX_STATES) runs
    scenario by scenario; each result is the damped oscillator's closed form."""
    import sra_aug.sim.batch as batch

    cm, cases = _oscillator([0.5, 2.0, 1.0])
    for res in simulate_batch(cm, cases, mode="auto"):
        assert "batched" not in res.stats
    monkeypatch.setattr(batch, "BATCH_MIN_SCENARIOS", 3)
    monkeypatch.setattr(batch, "BATCH_MAX_STATES", 1)
    for case, res in zip(cases, simulate_batch(cm, cases, mode="auto")):
        assert "batched" not in res.stats
        _closed_form(case, res)
    with pytest.raises(ValueError, match="unknown batch mode"):
        simulate_batch(cm, cases, mode="sometimes")


def test_auto_mode_keeps_the_path_that_is_faster_here(monkeypatch):
    """mode='auto' on an eligible group: PILOT_LOOP scenarios run singly, then a trial batch
    of the first chunk and the rest the faster way; a batch projected slower than the loop is
    stopped at TRIAL_SHARE of the loop's time, and its scenarios run singly."""
    import time

    import sra_aug.sim.batch as batch

    cm, cases = _oscillator([0.5 + 0.25 * k for k in range(10)])
    monkeypatch.setattr(batch, "BATCH_MIN_SCENARIOS", 10)
    monkeypatch.setattr(batch, "SMALL_CHUNK", 6)  # a trial of 6 scenarios, then a chunk of 2
    real_single, real_step = batch._single, batch._Batch._step

    def slow_single(*args):  # a loop that costs 1 s per scenario: the batch wins
        time.sleep(1.0)
        return real_single(*args)

    monkeypatch.setattr(batch, "_single", slow_single)
    results = simulate_batch(cm, cases, mode="auto", t_end=0.2)
    assert ["batched" in r.stats for r in results] == [False] * 2 + [True] * 8
    for case, res in zip(cases, results):
        _closed_form(case, res)
    monkeypatch.setattr(batch, "_single", real_single)

    def slow_step(self, idx):  # a batch step that costs more than a whole single run: the loop wins
        time.sleep(0.5)
        return real_step(self, idx)

    monkeypatch.setattr(batch._Batch, "_step", slow_step)
    t0 = time.perf_counter()
    results = simulate_batch(cm, cases, mode="auto", t_end=0.2)
    assert not any("batched" in r.stats for r in results)
    loop = time.perf_counter() - t0
    t0 = time.perf_counter()
    simulate_batch(cm, cases, mode="loop", t_end=0.2)
    assert loop < time.perf_counter() - t0 + 2.0  # the trial batch was cut off after about one step
    for case, res in zip(cases, results):
        _closed_form(case, res)


def test_a_sweeps_verdict_is_kept_per_structure_so_later_chunks_skip_the_trial(monkeypatch):
    """simulate_vectors with a ``decisions`` dict: the first group pays the pilot runs and the
    trial, records the verdict, and a second call of the same structure and settings follows it
    without running any scenario singly."""
    import sra_aug.sim.batch as batch
    from sra_aug.sim.batch import simulate_vectors

    cm, cases = _oscillator([0.5 + 0.25 * k for k in range(10)])
    monkeypatch.setattr(batch, "BATCH_MIN_SCENARIOS", 10)
    singles = []
    real_single = batch._single

    def counted(*args):
        singles.append(1)
        return real_single(*args)

    monkeypatch.setattr(batch, "_single", counted)
    s = cm.settings(t_end=0.2)
    vectors = [cm.parameter_vector(c) for c in cases]
    decisions: dict = {}
    first = simulate_vectors(cm.structure, vectors, s, None, decisions=decisions)
    assert len(decisions) == 1 and len(singles) >= batch.PILOT_LOOP
    verdict = next(iter(decisions.values()))
    singles.clear()
    second = simulate_vectors(cm.structure, vectors, s, None, decisions=decisions)
    assert len(singles) == (0 if verdict else len(cases))
    for case, a, b in zip(cases, first, second):
        _closed_form(case, a)
        _closed_form(case, b)


ROLLING = """sra: 1
model: rolling
components:
  - {name: vehicle, type: translational.Mass, params: {m: 1200 kg}, init: {v: 10}}
  - {name: wheel, type: rotational.IdealRollingWheel, params: {radius: 0.3 m}}
  - {name: hub, type: rotational.Inertia, params: {J: 1 kg.m2}, init: {w: HUB}}
connections:
  - [vehicle.flange_a, wheel.flange_b]
  - [wheel.flange_a, hub.flange_a]
experiment: {t_end: 1.0}
"""


def test_batched_runs_keep_inits_that_are_initial_equations(tmp_path):
    # the wheel's angle is the state: vehicle.v = 10 is an initial equation, so hub.w starts at
    # v/r, and with no force both keep their speed (a batch that skipped it started both at 0)
    p = tmp_path / "rolling.yaml"
    p.write_text(ROLLING.replace(", init: {w: HUB}", ""))
    for res in simulate_scenarios(load(p), [None, None], mode="batched"):
        np.testing.assert_allclose(res["vehicle.v"], 10.0, rtol=1e-9)
        np.testing.assert_allclose(res["hub.w"], 10.0 / 0.3, rtol=1e-9)
    # and contradicting inits are refused there as in a single run, naming both components
    from sra_aug.sim.solve import OverSpecified

    p.write_text(ROLLING.replace("HUB", "1"))
    with pytest.raises(OverSpecified) as err:
        simulate_scenarios(load(p), [None, None], mode="batched")
    assert str(err.value).startswith(f"{p}:4:5: the initial values are over-specified")
    assert f"'hub' at {p}:6:5" in str(err.value)


def _numeric_jacobian(b, idx, x) -> np.ndarray:
    """(B, n, n) central differences of the batch's right-hand side, state by state."""
    J = np.zeros((idx.size, b.n, b.n))
    for j in range(b.n):
        d = 1e-6 * np.maximum(np.abs(x[j]), 1.0)
        up, down = x.copy(), x.copy()
        up[j] += d
        down[j] -= d
        J[:, :, j] = ((b.rhs(idx, b.t, up, b.m) - b.rhs(idx, b.t, down, b.m)) / (2 * d)).T
    return J


def test_the_batch_uses_the_compilers_analytic_jacobian():
    """MSL Thermal Motor (affine rows plus generated derivatives of the others): the batch's Jacobian is
    A(p) plus jac_rest, equal to central differences of its right-hand side, per scenario."""
    from sra_aug.netlist.resolve import resolve
    from sra_aug.sim.batch import _Batch

    cm = compile_model(resolve(load(Path(__file__).resolve().parent / "data" / "msl" / "Thermal.HeatTransfer.Examples.Motor" / "Motor.mo")))
    st = cm.structure
    assert st.analytic_jac and st.jac_rows.size
    vecs = [cm.parameter_vector({"winding2core.G": g})[0] for g in (5.0, 10.0, 40.0)]
    b = _Batch(st, np.stack(vecs, axis=1), cm.parameter_vector()[1], cm.settings())
    idx = np.arange(3)
    x = b.x + np.array([[3.0], [-2.0], [5.0]])[: b.n]
    analytic = b.jacobian(idx, b.t, x)
    numeric = _numeric_jacobian(b, idx, x)
    assert np.allclose(analytic, numeric, rtol=1e-5, atol=1e-6 * np.max(np.abs(numeric)))
    assert not np.allclose(analytic[0], analytic[2])  # each scenario its own conductance


def test_the_batch_differentiates_only_the_rest_rows_where_no_analytic_jacobian_exists():
    """The drivetrain (its brake's friction row is no affine row and has no analytic derivative):
    the Jacobian is A(p) on the affine rows exactly, the rest row by finite differences; both
    agree with central differences of the whole right-hand side, per scenario."""
    from sra_aug.sim.batch import _Batch

    cm = compile_model(resolve(load("examples/models/drivetrain_brake.yaml")))
    st = cm.structure
    assert not st.analytic_jac and st.rest_rows.size
    vecs = [cm.parameter_vector({"hub.J": v})[0] for v in (0.5, 1.0, 2.0)]
    b = _Batch(st, np.stack(vecs, axis=1), cm.parameter_vector()[1], cm.settings())
    idx = np.arange(3)
    x = b.x + np.array([[0.3], [-0.2]])[: b.n]
    J = b.jacobian(idx, b.t, x)
    numeric = _numeric_jacobian(b, idx, x)
    assert np.allclose(J, numeric, rtol=1e-5, atol=1e-7 * np.max(np.abs(numeric)))
    affine_only = np.setdiff1d(np.arange(b.n), st.rest_rows)
    np.testing.assert_array_equal(J[:, affine_only, :], b.A[:, affine_only, :])


def test_the_batchs_right_hand_side_is_each_scenarios_single_run_right_hand_side():
    """The batch's A(p) x + b0 + rest on (n, B) states equals the single run's right-hand side
    (sim.solve, the scalar code) of each scenario, on models with and without rest rows."""
    from sra_aug.sim.batch import _Batch
    from sra_aug.sim.solve import _Run

    for path, name, values in (("examples/models/drivetrain_brake.yaml", "hub.J", (0.5, 1.0, 2.0)),
                               ("examples/models/oscillators_fig1.yaml", None, (None,) * 3)):
        cm = compile_model(resolve(load(path)))
        st = cm.structure
        params = [None if v is None else {name: v} for v in values]
        vecs = [cm.parameter_vector(q)[0] for q in params]
        tb = cm.parameter_vector()[1]
        b = _Batch(st, np.stack(vecs, axis=1), tb, cm.settings())
        rng = np.random.default_rng(5)
        x = b.x + rng.normal(size=b.x.shape)
        t = np.full(3, 0.25)
        batched = b.rhs(np.arange(3), t, x, b.m)
        for k, q in enumerate(params):
            run = _Run(st, *cm.parameter_vector(q))
            run.m = b.m[:, k].copy()  # the batch's modes at its start (a source switched on at t = 0)
            np.testing.assert_allclose(batched[:, k], run.rhs(0.25, x[:, k].copy()), rtol=1e-13, atol=1e-13)


def test_merging_grid_and_events_by_their_columns_equals_a_stable_sort():
    """batch._merge places each row's events after the kept grid points at or before them; on rows
    with events between, before, after and at (removed) grid points, both sides of an event and
    two events at one time, that is the stable sort of the concatenated row, value for value."""
    from sra_aug.sim.batch import _merge

    rng = np.random.default_rng(3)
    grid = np.linspace(0.0, 1.0, 11)
    te = np.array([[0.0, 0.0, 0.35, 0.35], [0.5, 0.5, 0.5, 0.5], [0.05, 0.05, 1.0, 1.0], [0.2, 0.2, 0.7, 0.7]])
    keep_all = np.stack([~np.isin(grid, row) for row in te])  # a grid point at an event is dropped
    for kept in np.unique(keep_all.sum(axis=1)):  # one call per group of as many kept points
        rows = np.flatnonzero(keep_all.sum(axis=1) == kept)
        keep, times = keep_all[rows], te[rows]
        on_grid, at_events = [rng.random((rows.size, 11))], [rng.random(times.shape)]
        tt, (values,) = _merge(grid, keep, times, on_grid, at_events)
        for r in range(rows.size):
            t_all = np.concatenate([grid[keep[r]], times[r]])
            v_all = np.concatenate([on_grid[0][r][keep[r]], at_events[0][r]])
            order = np.argsort(t_all, kind="stable")
            assert np.array_equal(tt[r], t_all[order]) and np.array_equal(values[r], v_all[order])


def test_grid_points_at_events_are_found_by_search_as_by_comparing_all():
    """batch._off_events drops exactly the grid points equal to one of the row's event times."""
    from sra_aug.sim.batch import _off_events

    grid = np.round(np.linspace(0.0, 2.0, 21), 15)
    at = np.round(np.array([[0.0, 0.0, 0.35, 0.35], [0.5, 0.5, 2.0, 2.0], [0.05, 0.05, 0.05, 0.05]]), 15)
    assert np.array_equal(_off_events(grid, at), ~(grid[None, None, :] == at[:, :, None]).any(axis=1))
    assert _off_events(grid, at).sum(axis=1).tolist() == [20, 19, 21]
