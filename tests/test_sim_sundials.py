"""CVODE (sra_aug/sim/sundials.py): a linear chain against its matrix exponential with the band,
sparse and dense LU, the RC low-pass's and the braking drivetrain's closed forms through a time
event and a state event, and ``solver: auto`` choosing it (Adams where the probe finds the run
non-stiff, BDF where it is stiff or an Adams segment crawls)."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest
from scipy.linalg import expm

pytest.importorskip("sksundae")

from sra_aug.netlist.io import load  # noqa: E402
from sra_aug.netlist.resolve import resolve  # noqa: E402
from sra_aug.sim import stiffness, sundials  # noqa: E402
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


@pytest.mark.parametrize("seed", [0, 1, 2, 3])
def test_a_layout_is_the_one_scipys_sparse_matrices_give(seed, monkeypatch):
    """Order, bands and solver from index arrays equal those computed with scipy's matrices
    (the pattern plus the diagonal, symmetrised, reverse Cuthill-McKee of scipy's csgraph)."""
    from scipy.sparse import csr_matrix
    from scipy.sparse.csgraph import reverse_cuthill_mckee

    monkeypatch.setenv("SRA_CACHE", "off")
    rng = np.random.default_rng(seed)
    n = 40
    offsets = rng.integers(-4, 5, 160)  # a scattered band: a narrow order exists
    rows = rng.integers(0, n, 160)
    cols = np.clip(rows + offsets, 0, n - 1)
    lay = sundials.Layout((np.concatenate([rows, rows[:20]]), np.concatenate([cols, cols[:20]])), n)
    p = csr_matrix((np.ones(rows.size), (rows, cols)), shape=(n, n))
    p.data[:] = 1.0
    p = p + csr_matrix(np.eye(n))
    perm = reverse_cuthill_mckee((p + p.T).tocsr(), symmetric_mode=True)
    np.testing.assert_array_equal(lay.perm, perm)
    q = p.tocoo()
    pos = np.empty(n, dtype=int)
    pos[perm] = np.arange(n)
    assert (lay.lband, lay.uband) == (np.max(pos[q.row] - pos[q.col]), np.max(pos[q.col] - pos[q.row]))
    mask = np.zeros((n, n), dtype=bool)
    mask[pos[q.row], pos[q.col]] = True
    assert np.array_equal(lay.pattern.toarray() != 0, mask) and lay.pattern.nnz == q.nnz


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
    """The chain's spectral radius (about 2 sqrt(c/m) = 20 1/s) over 2 s is far below ADAMS_LIMIT:
    Adams, as accurate as BDF at the same tolerances."""
    r = chain.simulate(t_end=2.0)
    assert r.solver["method"] == "CVODE" and "CVODE" in r.solver["reason"]
    assert r.solver["cvode_method"] == "Adams" and r.solver["stiffness_index"] == pytest.approx(40.0, rel=0.05)
    t = r.time[::50]
    np.testing.assert_allclose(r["M11.s"][::50], _chain_exact(12, t), atol=1e-5 * S0)


def test_auto_runs_bdf_where_the_probe_finds_the_run_stiff(chain):
    """Dampers of d = 1e4 N s/m on masses of 1 kg: the fast eigenvalues are -d/m lambda_k (K's
    eigenvalues lambda_k = 4 sin^2((2k-1) pi / (2(2n+1))) for the fixed-free chain), the
    largest times the 10 s horizon far above ADAMS_LIMIT."""
    stiff = {f"D{i}.d": 1e4 for i in range(12)}
    choice = chain.solver_choice(stiff)
    assert choice["method"] == "CVODE" and choice["cvode_method"] == "BDF"
    lam = 4.0 * np.sin(23 * np.pi / 50) ** 2
    assert choice["stiffness_index"] == pytest.approx(1e4 * lam * 10.0, rel=1e-3)
    assert choice["stiffness_index"] > stiffness.ADAMS_LIMIT


def test_an_adams_segment_past_its_budget_is_finished_by_cvode_bdf(chain, monkeypatch):
    """Stiffness that appears after the start: the segment is redone from its start with BDF."""
    from sra_aug.sim import solve

    monkeypatch.setattr(solve.stiffness, "explicit_budget", lambda choice, span: 60)
    r = chain.simulate(t_end=2.0)
    assert r.ok and r.solver["method"] == "CVODE" and r.solver["cvode_method"] == "BDF"
    assert "Adams segment ran past its evaluation budget): BDF from t = 0 on" in r.solver["reason"]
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


def test_fused_cvode_callback_with_a_sparse_a_and_rest_rows():
    """The renumbered sparse ``A`` (``solve._renumbered``) with the rest rows added in CVODE's
    numbering: the drivetrain with its A made sparse, bit for bit against ``_Run.rhs``."""
    from scipy.sparse import csr_matrix

    from sra_aug.sim import solve

    cm = compile_model(resolve(load(ROOT / "examples" / "models" / "drivetrain_brake.yaml")))
    p, tb = cm.parameter_vector()
    run = solve._Run(cm.structure, p, tb)
    assert run.st.rest_rows.size
    run.sparse, run.A = True, csr_matrix(run.A)
    rng = np.random.default_rng(3)
    perm = rng.permutation(run.n)
    f = run.rhs_into(perm)
    for _ in range(10):
        x = rng.normal(size=run.n)
        out = np.empty(run.n)
        f(0.3, x[perm], out)
        assert np.array_equal(out, run.rhs(0.3, x)[perm], equal_nan=True)


def test_the_band_jacobian_is_written_at_the_pattern_only(chain):
    """The filler writes the renumbered Jacobian into scikit-sundae's n x n array: a constant
    one once (a second call on the same array writes nothing), a varying one at its pattern's
    entries (stale values there are cleared, the rest of the array is never touched)."""
    from sra_aug.sim import solve

    p, tb = chain.parameter_vector()
    run = solve._Run(chain.structure, p, tb)
    lay = sundials.layout(chain.structure)
    assert lay.linsolver == "band"
    dense = np.asarray(run.A.toarray() if hasattr(run.A, "toarray") else run.A)
    want = dense[np.ix_(lay.perm, lay.perm)]
    y = np.zeros(run.n)
    jj = np.zeros((run.n, run.n))
    fill = lay.jacobian_filler(run.jac())
    fill(0.0, y, None, jj)
    assert np.array_equal(jj, want)
    jj[lay.perm[0], lay.perm[0]] = 7.0  # a constant Jacobian is not written again into the same array
    fill(0.0, y, None, jj)
    assert jj[lay.perm[0], lay.perm[0]] == 7.0
    varying = lay.jacobian_filler(lambda t, x: run.A)
    jj = np.full((run.n, run.n), np.nan)
    varying(0.0, y, None, jj)
    inside = lay.pattern.toarray() != 0  # the band's pattern, as the sparse LU would get it
    assert np.array_equal(jj[inside], want[inside]) and np.isnan(jj[~inside]).all()


def test_output_points_are_read_from_cvodes_nodes():
    """At the nodes their states (consecutive ones as a view), between them linear as np.interp."""
    t = np.array([0.0, 0.5, 1.0, 2.0])
    y = np.arange(8.0).reshape(2, 4) ** 2
    nodes = sundials._Nodes(t, y)
    at = nodes(t[1:3])
    assert np.array_equal(at, y[:, 1:3]) and np.shares_memory(at, y)
    assert np.array_equal(nodes(np.array([0.0, 2.0])), y[:, [0, 3]])
    between = np.array([0.25, 1.5])
    assert np.array_equal(nodes(between), np.array([np.interp(between, t, row) for row in y]))
    assert np.array_equal(nodes(1.0), y[:, 2])
