"""The batched explicit path (sra_aug/sim/dopri.py, sra_aug/sim/batch_explicit.py): closed forms,
the single runs, and which structures take it."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from sra_aug.sim import batch_explicit, dopri
from sra_aug.sim.batch import simulate_batch
from sra_aug.sim.compile import compile_model

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "benchmarks"))
from bench_chain import chain_model, exact_last  # noqa: E402


def test_dopri_columns_follow_their_closed_forms_with_the_steps_of_scipys_rk45():
    """x'' = -w^2 x, x(0) = 1 per column: x = cos(w t) on the grid (dense output inside steps);
    each column's error and evaluations are those of scipy's RK45 (the same method and control)."""
    w = np.array([1.0, 2.5, 5.0])
    grid = np.linspace(0.0, 10.0, 301)
    got = np.full((3, grid.size), np.nan)

    def record(cols, t, x):
        got[cols, np.searchsorted(grid, t)] = x[0]

    out = dopri.integrate(lambda c, t, x: np.stack([x[1], -w[c] ** 2 * x[0]]), np.stack([np.ones(3), np.zeros(3)]),
                          0.0, 10.0, grid, record, rtol=1e-6, atol=1e-8)
    assert not out.failed.any() and not np.isnan(got).any()
    for i, wi in enumerate(w):
        ref = solve_ivp(lambda t, x: [x[1], -wi ** 2 * x[0]], (0, 10), [1.0, 0.0], rtol=1e-6, atol=1e-8, t_eval=grid)
        err, err_ref = np.max(np.abs(got[i] - np.cos(wi * grid))), np.max(np.abs(ref.y[0] - np.cos(wi * grid)))
        assert err < 1e-5 and err <= 1.5 * err_ref
        assert out.nfev[i] == pytest.approx(ref.nfev, rel=0.1)


def test_dopri_gives_up_on_a_column_over_its_step_budget_and_finishes_the_others():
    """A stiff column (lambda = -1e6) needs ~3e5 explicit steps for stability: past its budget it
    fails, while the mild one reaches exp(-t)."""
    lam = np.array([-1.0, -1e6])
    grid = np.linspace(0.0, 1.0, 11)
    got = np.full((2, grid.size), np.nan)

    def record(cols, t, x):
        got[cols, np.searchsorted(grid, t)] = x[0]

    out = dopri.integrate(lambda c, t, x: lam[c] * x, np.ones((1, 2)), 0.0, 1.0, grid, record,
                          rtol=1e-6, atol=1e-9, max_steps=2000)
    assert out.failed.tolist() == [False, True]
    assert np.max(np.abs(got[0] - np.exp(-grid))) < 1e-5


def test_chain_sweep_is_batched_explicitly_and_matches_single_runs_and_the_matrix_exponential():
    """10-mass chain, spring S0.c varied: every batched scenario agrees with its single run and
    with the exact solution of the linear chain (x(t) = e^{A t} x0) to a small multiple of rtol."""
    n = 10
    cm = compile_model(chain_model(n))
    cs = [80.0, 100.0, 130.0]
    results = simulate_batch(cm, [{"S0.c": c} for c in cs], mode="batched")
    last = f"M{n - 1}.s"
    for c, res in zip(cs, results):
        assert res.ok and res.stats["batched"] == 1.0 and res.solver["method"] == "RK45 (batched)"
        exact = exact_last(n, res.time, c)
        single = cm.simulate({"S0.c": c})
        assert np.max(np.abs(res[last] - np.interp(res.time, single.time, single[last]))) < 20 * 1e-6 * 0.1
        assert np.max(np.abs(res[last] - exact)) < 20 * 1e-6 * 0.1


def test_structures_with_events_or_stiffness_do_not_take_the_explicit_batch():
    """Relations (events) rule it out structurally; a chain with stiff springs fails the probe."""
    from sra_aug.netlist.io import load
    from sra_aug.netlist.resolve import resolve

    examples = Path(__file__).resolve().parents[1] / "examples" / "models"
    rc = compile_model(resolve(load(examples / "rc_lowpass.yaml")))
    assert not batch_explicit.eligible(rc.structure, rc.settings())
    cm = compile_model(chain_model(3))
    s = cm.settings()
    assert batch_explicit.eligible(cm.structure, s)
    mild = np.stack([cm.parameter_vector({"S0.c": 100.0})[0]] * 2, axis=1)
    stiff = np.stack([cm.parameter_vector({"S0.c": 1e9})[0]] * 2, axis=1)
    tb = cm.parameter_vector(None)[1]
    assert batch_explicit.not_stiff(cm.structure, mild, tb, s)
    assert not batch_explicit.not_stiff(cm.structure, stiff, tb, s)


def test_a_nonlinear_structure_takes_its_rest_rows_on_the_batch():
    """y' = k y^2 (an integrator fed by the square of its output), y(0) = 1: y = 1/(1 - k t) for
    each scenario's k; the derivative is a rest row of the affine split, evaluated on (n, B)."""
    from sra_aug.library import registry
    from sra_aug.netlist.resolved import ResolvedComponent, ResolvedExperiment, ResolvedModel

    reg = registry()
    cs = [ResolvedComponent("I", reg["signal.Integrator"], {"k": -1.0, "y_start": 1.0}, {}, {}),
          ResolvedComponent("P", reg["signal.Product"], {}, {}, {})]
    nodes = [[("I", "y"), ("P", "u1"), ("P", "u2")], [("P", "y"), ("I", "u")]]
    cm = compile_model(ResolvedModel("square", {c.name: c for c in cs}, nodes, ["I.y"],
                                     ResolvedExperiment(t_end=2.0, rtol=1e-6, atol=1e-8)))
    assert cm.structure.rest_rows.size and batch_explicit.eligible(cm.structure, cm.settings())
    ks = [-0.5, -1.0, -2.0]
    for k, res in zip(ks, simulate_batch(cm, [{"I.k": k} for k in ks], mode="batched")):
        assert res.ok and res.solver["method"] == "RK45 (batched)"
        assert np.max(np.abs(res["I.y"] - 1.0 / (1.0 - k * res.time))) < 1e-5
