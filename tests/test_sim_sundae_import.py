"""scikit-sundae imported without scipy.optimize and scipy.sparse (sra_aug.sim.sundae_import)
and reverse Cuthill-McKee orders kept in the compile cache (sra_aug.sim.band_order): the
stand-ins are gone after the import, the sparse difference-quotient path that calls
``group_columns`` and converts its pattern through scipy.sparse gives the closed-form solution, a
later ``import scipy.optimize`` is the complete package; a cached order equals scipy's and a
damaged one is recomputed; a warm band run of the vehicle loads neither package."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("sksundae")

from scipy.sparse import csr_matrix, random as sparse_random  # noqa: E402
from scipy.sparse.csgraph import reverse_cuthill_mckee as scipy_rcm  # noqa: E402

from sra_aug.sim import band_order, cache  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]

# y' = A y with A the diffusion matrix of a line of 12 cells: CVODE with the sparse direct solver
# and no Jacobian function builds its own grouped difference quotients (group_columns).
_SPARSE_DQ = r"""
import sys
import numpy as np
from sra_aug import import_window
from sra_aug.sim import sundae_import
cvode = sundae_import.cvode()
assert "scipy.optimize" not in sys.modules and sundae_import.NUMDIFF not in sys.modules, "stand-in left"
assert sundae_import.SPARSE not in sys.modules and "sparse" not in vars(sys.modules["scipy"]), "stand-in left"
import sksundae._cy_cvode
assert sksundae._cy_cvode.group_columns is sundae_import.group_columns  # what the sparse path calls
assert isinstance(sksundae._cy_cvode.sp, import_window.StandIn)  # what converts the pattern
from scipy.sparse import diags
n = 12
A = diags([np.ones(n - 1), -2.0 * np.ones(n), np.ones(n - 1)], [-1, 0, 1]).toarray()
def rhs(t, y, yp):
    yp[:] = A @ y
y0 = np.sin(np.pi * np.arange(1, n + 1) / (n + 1))  # an eigenvector: y(t) = exp(lam t) y0
lam = -2.0 + 2.0 * np.cos(np.pi / (n + 1))
solver = cvode.CVODE(rhs, linsolver="sparse", sparsity=(A != 0).astype(float), rtol=1e-10, atol=1e-12)
res = solver.solve(np.array([0.0, 0.5, 1.0, 2.0]), y0)
assert res.success, res.message
exact = np.exp(lam * np.asarray(res.t))[:, None] * y0
err = float(np.max(np.abs(np.asarray(res.y) - exact)))
assert err < 1e-7, err
assert "scipy.optimize" in sys.modules  # loaded by the first call of group_columns
real = sys.modules[sundae_import.NUMDIFF]
assert not isinstance(real, import_window.StandIn) and hasattr(real, "approx_derivative")
import scipy.sparse
assert not isinstance(scipy.sparse, import_window.StandIn) and sksundae._cy_cvode.sp.csc_matrix is scipy.sparse.csc_matrix
import scipy.optimize
assert scipy.optimize._numdiff is real
x = scipy.optimize.minimize(lambda v: (v[0] - 3.0) ** 2, [0.0]).x[0]
assert abs(x - 3.0) < 1e-5, x
print("ok", err)
"""


def _python(code: str) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)


def test_sparse_difference_quotients_after_the_light_import_and_scipy_optimize_complete_afterwards():
    done = _python(_SPARSE_DQ)
    assert done.returncode == 0, done.stderr
    assert done.stdout.startswith("ok")


def test_where_scikit_sundae_is_missing_the_import_fails_and_leaves_no_stand_in():
    done = _python("import sys\nsys.modules['sksundae'] = None\n"
                   "from sra_aug.sim import sundae_import, sundials\n"
                   "try:\n    sundae_import.cvode()\nexcept ImportError:\n    print('ImportError')\n"
                   "print(sundae_import.NUMDIFF in sys.modules, sundials.available())")
    assert done.returncode == 0, done.stderr
    assert done.stdout.split() == ["ImportError", "False", "False"]


def test_a_stand_in_answers_every_name_from_the_real_module():
    """Whatever scikit-sundae (or anything importing in the window) asks for is scipy's own."""
    from scipy.optimize import _numdiff

    from sra_aug import import_window
    from sra_aug.sim import sundae_import

    stand_in = import_window.StandIn(sundae_import.NUMDIFF)
    assert stand_in.approx_derivative is _numdiff.approx_derivative
    with pytest.raises(AttributeError):
        stand_in.__path__  # a plain module to the import system
    pattern = csr_matrix(np.eye(4) + np.eye(4, k=1))
    assert list(sundae_import.group_columns(pattern)) == list(_numdiff.group_columns(pattern))


@pytest.fixture
def cache_on(tmp_path, monkeypatch):
    monkeypatch.setenv("SRA_CACHE", "on")
    monkeypatch.setenv("SRA_CACHE_DIR", str(tmp_path))
    return tmp_path


def _pattern(n: int, seed: int) -> csr_matrix:
    p = sparse_random(n, n, density=3.0 / n, random_state=seed, format="csr") + csr_matrix(np.eye(n))
    p = (p + p.T).tocsr()
    p.sum_duplicates()  # canonical: each entry once, each row's columns ascending
    p.sort_indices()
    return p


def _rcm(p: csr_matrix) -> np.ndarray:
    return band_order.reverse_cuthill_mckee(p.indptr, p.indices)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_a_cached_band_order_is_scipys_and_is_read_back(cache_on, seed):
    sym = _pattern(40, seed)
    first = _rcm(sym)
    np.testing.assert_array_equal(first, scipy_rcm(sym, symmetric_mode=True))
    (entry,) = cache_on.glob("rcm-*.json")
    data = json.loads(entry.read_text())
    data["perm"] = data["perm"][::-1]  # another permutation under the same key: the entry is what is read
    entry.write_text(json.dumps(data))
    np.testing.assert_array_equal(_rcm(sym), first[::-1])


@pytest.mark.parametrize("damage", ["garbage", "not_a_permutation", "wrong_length", "other_key"])
def test_a_damaged_band_order_is_recomputed_and_rewritten(cache_on, damage):
    sym = _pattern(30, 5)
    want = scipy_rcm(sym, symmetric_mode=True)
    _rcm(sym)
    (entry,) = cache_on.glob("rcm-*.json")
    data = json.loads(entry.read_text())
    if damage == "garbage":
        entry.write_bytes(b"\x80{not json")
    else:
        if damage == "not_a_permutation":
            data["perm"] = [0] * 30
        elif damage == "wrong_length":
            data["perm"] = data["perm"][:-1]
        else:
            data["key"] = "rcm-0"
        entry.write_text(json.dumps(data))
    np.testing.assert_array_equal(_rcm(sym), want)
    assert json.loads(entry.read_text())["perm"] == want.tolist()


def test_another_pattern_gets_another_entry(cache_on):
    a, b = _pattern(30, 7), _pattern(30, 8)
    _rcm(a)
    np.testing.assert_array_equal(_rcm(b),
                                  scipy_rcm(b, symmetric_mode=True))
    assert len(list(cache_on.glob("rcm-*.json"))) == 2


def test_a_cache_folder_that_cannot_be_written_is_no_error(tmp_path, monkeypatch):
    """A file where the cache folder should be: the order is computed, the command goes on."""
    blocked = tmp_path / "file"
    blocked.write_text("")
    monkeypatch.setenv("SRA_CACHE", "on")
    monkeypatch.setenv("SRA_CACHE_DIR", str(blocked))
    sym = _pattern(20, 3)
    np.testing.assert_array_equal(_rcm(sym),
                                  scipy_rcm(sym, symmetric_mode=True))
    cache.write_entry("x", "f", 1, {})  # no exception


@pytest.mark.parametrize("seed", [0, 3, 4])
def test_canonical_csr_arrays_are_scipys(seed):
    """Entries given with repeats and in any order: scipy's canonical CSR of the same pattern."""
    from sra_aug.sim.sundials import canonical_csr

    rng = np.random.default_rng(seed)
    n = 25
    rows, cols = rng.integers(0, n, 120), rng.integers(0, n, 120)
    rows, cols = np.concatenate([rows, rows[:30]]), np.concatenate([cols, cols[:30]])  # repeats
    want = csr_matrix((np.ones(rows.size), (rows, cols)), shape=(n, n))
    want.sum_duplicates()
    want.sort_indices()
    indptr, indices = canonical_csr(rows, cols, n)
    np.testing.assert_array_equal(indptr, want.indptr)
    np.testing.assert_array_equal(indices, want.indices)


def test_distinct_values_are_those_of_np_unique_to_the_bit():
    """The output grid's times (floats, repeats, both zeros) and pattern keys (integers)."""
    from sra_aug.sim.sundials import distinct

    rng = np.random.default_rng(3)
    times = np.concatenate([np.linspace(0.0, 1.0, 11), rng.choice(np.linspace(0.0, 1.0, 11), 7), [-0.0, 0.3]])
    for a in (times, rng.integers(-5, 50, 200), np.zeros(0), np.array([2.0])):
        got, want = distinct(a), np.unique(a)
        assert got.dtype == want.dtype and got.tobytes() == want.tobytes()


def test_a_warm_band_run_of_the_vehicle_loads_no_scipy_sparse_optimize_or_compiler_pass(tmp_path):
    """The second process of the same structure (compile and band order read from the cache);
    nor numpy.ma (which ``np.unique`` imports), nor the compiler (sra_aug.sim.build and its passes)."""
    code = ("import sys\nfrom sra_aug.netlist.io import load\nfrom sra_aug.netlist.resolve import resolve\n"
            "from sra_aug.sim.compile import compile_model\n"
            "r = compile_model(resolve(load('examples/models/vehicle_dlc.yaml'))).simulate()\n"
            "assert r.ok and r.solver['method'] == 'CVODE', r.solver\n"
            "passes = {'sra_aug.sim.' + p for p in ('build', 'alias', 'blt', 'codegen', 'shapes', 'stages', 'structure')}\n"
            "print(sorted(m for m in sys.modules if m == 'numpy.ma' or m in passes\n"
            "             or m.startswith(('scipy.sparse', 'scipy.optimize'))))")
    env = {**os.environ, "SRA_CACHE": "on", "SRA_CACHE_DIR": str(tmp_path)}
    runs = [subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, cwd=ROOT)
            for _ in range(2)]
    assert all(r.returncode == 0 for r in runs), runs[-1].stderr
    assert runs[1].stdout.strip() == "[]"
