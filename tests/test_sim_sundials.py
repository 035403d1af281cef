"""CVODE (sra_aug/sim/sundials.py): a linear chain against its matrix exponential with the band,
sparse and dense LU, the RC low-pass's and the braking drivetrain's closed forms through a time
event and a state event, and ``solver: auto`` choosing it."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest
from scipy.linalg import expm

pytest.importorskip("sksundae")

from sra_aug.netlist.io import load  # noqa: E402
from sra_aug.netlist.resolve import resolve  # noqa: E402
from sra_aug.sim import sundials  # noqa: E402
from sra_aug.sim.compile import compile_model  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "benchmarks"))
from bench_chain import C, D, M, S0, chain_model  # noqa: E402


def _chain_exact(n: int, t: np.ndarray) -> np.ndarray:
    """Position of the last mass: x' = A x for x = [s, v] (wall, links of c and d), x(t) = e^{At} x0."""
    k = np.diag(np.full(n, 2.0)) - np.diag(np.ones(n - 1), 1) - np.diag(np.ones(n - 1), -1)
    k[-1, -1] = 1.0
    a = np.block([[np.zeros((n, n)), np.eye(n)], [-C / M * k, -D / M * k]])
    x0 = np.zeros(2 * n)
    x0[n - 1] = S0
    return np.array([(expm(a * tt) @ x0)[n - 1] for tt in t])


@pytest.fixture(scope="module")
def chain():
    return compile_model(chain_model(12))


@pytest.mark.parametrize("linsolver", ["band", "sparse", "dense"])
def test_the_chain_follows_its_matrix_exponential_with_each_linear_solver(chain, linsolver, monkeypatch):
    if linsolver == "sparse":
        monkeypatch.setattr(sundials, "BAND_FILL", 0.0)
    if linsolver == "dense":
        monkeypatch.setattr(sundials, "DENSE_LIMIT", 100)
    sundials._LAYOUTS.clear()
    r = chain.simulate(solver="CVODE", t_end=2.0, rtol=1e-8, atol=1e-10)
    assert sundials.layout(chain.structure).linsolver == linsolver
    sundials._LAYOUTS.clear()
    assert r.ok and r.solver["method"] == "CVODE"
    t = r.time[::25]
    np.testing.assert_allclose(r["M11.s"][::25], _chain_exact(12, t), atol=2e-7 * S0 * 10)


def test_reverse_cuthill_mckee_makes_the_chain_a_narrow_band(chain):
    lay = sundials.Layout(sundials.pattern(chain.structure), len(chain.state_names))
    assert lay.linsolver == "band" and lay.lband <= 3 and lay.uband <= 3
    assert sorted(lay.perm) == list(range(24))


def test_rc_time_event_follows_the_closed_form():
    """V = 10 V stepped at 0.1 s into R C = 0.1 s: v = V (1 - exp(-(t - 0.1)/RC)) after the step."""
    cm = compile_model(resolve(load(ROOT / "examples" / "models" / "rc_lowpass.yaml")))
    r = cm.simulate(solver="CVODE")
    exact = np.where(r.time > 0.1, 10.0 * (1.0 - np.exp(-(r.time - 0.1) / 0.1)), 0.0)
    np.testing.assert_allclose(r["C1.v"], exact, atol=1e-4)
    assert [e[0] for e in r.events] == pytest.approx([0.1], abs=1e-12)


def test_brake_state_events_at_the_closed_form_lock_time():
    """Deceleration a = 0.4*0.1*2*28e3 / r / (m + J/r^2) from the pedal step at 1 s; the hub leaves
    the slip regime where its speed reaches w_eps: t = 1 + (v0 - r w_eps)/a (a root CVODE finds)."""
    cm = compile_model(resolve(load(ROOT / "examples" / "models" / "drivetrain_brake.yaml")))
    r = cm.simulate(solver="CVODE")
    v0, rad, m, j = 100 / 3.6, 0.3, 1200.0, 1.0
    w_eps = cm.values["brake.w_eps"]
    a = 0.4 * 0.1 * 2 * 28e3 / rad / (m + j / rad**2)
    assert r.ok and len(r.events) == 2
    assert r.events[0][0] == pytest.approx(1.0, abs=1e-12)
    assert r.events[-1][0] == pytest.approx(1.0 + (v0 - rad * w_eps) / a, rel=1e-6)
    assert "became False" in r.events[-1][1]
    before = r.time < 1.0
    np.testing.assert_allclose(r["vehicle.v"][before], v0, rtol=1e-9)
    mid = (r.time > 1.2) & (r.time < 4.0)
    np.testing.assert_allclose(r["vehicle.v"][mid], v0 - a * (r.time[mid] - 1.0), rtol=1e-4)


def test_auto_chooses_cvode_for_a_larger_model_without_loops(chain):
    r = chain.simulate(t_end=2.0)
    assert r.solver["method"] == "CVODE" and "CVODE" in r.solver["reason"]
    t = r.time[::50]
    np.testing.assert_allclose(r["M11.s"][::50], _chain_exact(12, t), atol=1e-5 * S0)


def test_a_failure_inside_cvode_is_reported_as_with_scipy(chain, monkeypatch):
    """An exception of the right-hand side (here the evaluation bound) leaves CVODE's callback
    and ends the run with the SimulationError that scipy's methods give."""
    from sra_aug.errors import SimulationError
    from sra_aug.sim import solve

    monkeypatch.setattr(solve, "MAX_EVALUATIONS", 50)
    with pytest.raises(SimulationError, match="more than 50 right-hand-side evaluations"):
        chain.simulate(solver="CVODE", t_end=2.0)


def _callbacks_against_the_generic_path(cm, rng, points=20):
    """CVODE's fused callbacks (``_Run.rhs_into``, ``_SegmentEvents.values_into``) on renumbered
    random states give, bit for bit, what ``_Run.rhs`` and ``_SegmentEvents.values`` give."""
    from sra_aug.sim import solve

    p, tb = cm.parameter_vector()
    run = solve._Run(cm.structure, p, tb)
    n = run.n
    perm = rng.permutation(n)
    x0 = np.array(cm.structure.fns["initial"](run.p, tb), dtype=float).reshape(n)
    seg = solve._SegmentEvents(run, 0.0, x0)
    rhs, roots = run.rhs_into(perm), seg.values_into(perm)
    k = len(seg.side)
    for i in range(points):
        t = 0.05 * i
        x = x0 + rng.normal(scale=1.0 + np.abs(x0)) if i else x0  # the segment's start first
        out = np.empty(n)
        rhs(t, x[perm], out)
        assert np.array_equal(out, run.rhs(t, x)[perm], equal_nan=True)
        if k:
            ev = np.empty(k)
            roots(t, x[perm], ev)
            assert np.array_equal(ev, np.asarray(seg.values(t, x), dtype=float), equal_nan=True)


def test_fused_cvode_callbacks_equal_the_generic_path_on_the_brake():
    """The drivetrain: affine part and rest rows (a small model: dense A), state relations."""
    cm = compile_model(resolve(load(ROOT / "examples" / "models" / "drivetrain_brake.yaml")))
    _callbacks_against_the_generic_path(cm, np.random.default_rng(1))


def test_fused_cvode_callbacks_equal_the_generic_path_on_a_sparse_chain():
    """80 states: A kept sparse (more than 64 states)."""
    _callbacks_against_the_generic_path(compile_model(chain_model(40)), np.random.default_rng(2))
